find_package(Torch REQUIRED)
pilepick_test(segment_test net_test.cpp ensemble_test.cpp oracle_test.cpp repeats_test.cpp seen_head_test.cpp)
target_include_directories(segment_test PRIVATE ${PROJECT_SOURCE_DIR}/modules/segment/src)
target_link_libraries(segment_test PRIVATE pilepick::segment pilepick::sensor ${TORCH_LIBRARIES})
