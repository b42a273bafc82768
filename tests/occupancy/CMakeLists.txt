find_package(octomap REQUIRED)

pilepick_test(occupancy_test occupancy_map_test.cpp octree_file_test.cpp)
target_link_libraries(occupancy_test PRIVATE pilepick::occupancy)
# Trees written by OctoMap itself, as other tools write them.
target_include_directories(occupancy_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(occupancy_test PRIVATE ${OCTOMAP_LIBRARIES})
