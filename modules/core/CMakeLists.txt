find_package(Eigen3 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)

add_library(pilepick_core
  src/atomic_file.cpp
  src/camera.cpp
  src/mask.cpp
  src/mesh.cpp
  src/pcd_writer.cpp
  src/progress.cpp
  src/rle.cpp
)
add_library(pilepick::core ALIAS pilepick_core)
target_include_directories(pilepick_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_core PUBLIC Eigen3::Eigen PRIVATE spdlog::spdlog)
