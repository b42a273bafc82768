pilepick_test(pipeline_test truth_ablation_test.cpp)
target_link_libraries(pipeline_test PRIVATE pilepick::pipeline)
