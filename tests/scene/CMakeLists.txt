pilepick_test(scene_test catalog_test.cpp scene_file_test.cpp mesh_io_test.cpp shapes_test.cpp)
target_link_libraries(scene_test PRIVATE pilepick::scene)
