find_package(embree 3 REQUIRED)
find_package(OpenMP REQUIRED)

pilepick_module(sensor
  src/depth_camera.cpp
  src/depth_noise.cpp
  src/embree_device.cpp
  src/view_renderer.cpp
)
target_link_libraries(pilepick_sensor PUBLIC pilepick::core pilepick::scene PRIVATE embree OpenMP::OpenMP_CXX)
