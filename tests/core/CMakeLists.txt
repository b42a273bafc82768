pilepick_test(core_test mask_test.cpp mesh_test.cpp pcd_writer_test.cpp camera_test.cpp rle_test.cpp)
target_link_libraries(core_test PRIVATE pilepick::core)
