find_package(nlohmann_json 3 REQUIRED)
pilepick_test(dataset_test dataset_stats_test.cpp bop_writer_test.cpp)
target_link_libraries(dataset_test PRIVATE pilepick::dataset pilepick::viz nlohmann_json::nlohmann_json)
