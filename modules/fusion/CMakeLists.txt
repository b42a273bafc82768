# PCL's CMake config pulls in VTK, whose targets need MPI's C component.
find_package(MPI COMPONENTS C)
find_package(PCL 1.10 REQUIRED COMPONENTS common io search kdtree sample_consensus segmentation surface filters)

pilepick_module(fusion
  src/cluster_segmenter.cpp
  src/fusion.cpp
  src/mask_reach.cpp
  src/occlusion_builder.cpp
  src/pcd_reader.cpp
  src/principal_box.cpp
  src/recorded_cloud.cpp
  src/segment_builder.cpp
  src/sized_parts.cpp
  src/support_plane.cpp
  src/surface_ownership.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(pilepick_fusion PUBLIC pilepick::core PRIVATE Threads::Threads)
# PCL stays private: no public header of this module includes it.
target_include_directories(pilepick_fusion SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pilepick_fusion PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(pilepick_fusion PRIVATE ${PCL_LIBRARIES})
