find_package(octomap REQUIRED)
find_package(Threads REQUIRED)

pilepick_module(occupancy
  src/bt_reader.cpp
  src/occupancy_map.cpp
  src/octree_conversion.cpp
  src/octree_file.cpp
  src/octree_format.cpp
  src/projective_update.cpp
  src/ray_insertion.cpp
  src/voxel_grid.cpp
)
target_link_libraries(pilepick_occupancy PUBLIC pilepick::core)
# OctoMap stays private: no public header of this module includes it. No OpenMP flags
# (threads are std::thread): OctoMap's scan insertion is a header template, which
# -fopenmp would compile parallel here, unlike the serial Debian build it is the reference of.
target_include_directories(pilepick_occupancy SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(pilepick_occupancy PRIVATE ${OCTOMAP_LIBRARIES} Threads::Threads)
