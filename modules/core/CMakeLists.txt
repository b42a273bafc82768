find_package(Eigen3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)

pilepick_module(core
  src/atomic_file.cpp
  src/camera.cpp
  src/camera_fit.cpp
  src/mask.cpp
  src/grasp_check.cpp
  src/mesh.cpp
  src/mesh_sampling.cpp
  src/mesh_stacking.cpp
  src/oriented_box.cpp
  src/parallel.cpp
  src/pcd_writer.cpp
  src/progress.cpp
  src/read_file.cpp
  src/rle.cpp
)
target_link_libraries(pilepick_core PUBLIC Eigen3::Eigen PRIVATE spdlog::spdlog)
