pilepick_test(sensor_test depth_camera_test.cpp depth_noise_test.cpp view_renderer_test.cpp)
target_link_libraries(sensor_test PRIVATE pilepick::sensor)
