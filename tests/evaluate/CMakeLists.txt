find_package(nlohmann_json 3 REQUIRED)

pilepick_test(evaluate_test segmentation_eval_test.cpp true_shapes_test.cpp occlusion_eval_test.cpp report_json_test.cpp path_truth_test.cpp suction_seal_test.cpp)
target_link_libraries(evaluate_test PRIVATE pilepick::evaluate pilepick::scene nlohmann_json::nlohmann_json)
