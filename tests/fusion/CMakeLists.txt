pilepick_test(fusion_test fusion_test.cpp pcd_reader_test.cpp cluster_segmenter_test.cpp principal_box_test.cpp sized_parts_test.cpp ownership_fringe_test.cpp mask_reach_test.cpp recorded_cloud_test.cpp)
target_link_libraries(fusion_test PRIVATE pilepick::fusion pilepick::sensor pilepick::scene)
