pilepick_test(config_test dataset_config_test.cpp decision_eval_config_test.cpp gripper_config_test.cpp train_config_test.cpp)
# The shipped presets are checked against the shipped catalog's classes.
target_link_libraries(config_test PRIVATE pilepick::config pilepick::scene)
