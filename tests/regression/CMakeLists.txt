find_package(nlohmann_json 3 REQUIRED)

# perceive on the committed frames of datasets/regression/, compared with their golden
# segments.json and occlusion.json within tolerances.
pilepick_cli_test(regression_test perceive_regression_test.cpp)
target_link_libraries(regression_test PRIVATE nlohmann_json::nlohmann_json)
