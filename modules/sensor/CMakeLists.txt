find_package(embree 3 REQUIRED)
find_package(OpenMP REQUIRED)

add_library(pilepick_sensor
  src/depth_camera.cpp
  src/depth_noise.cpp
)
add_library(pilepick::sensor ALIAS pilepick_sensor)
target_include_directories(pilepick_sensor PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_sensor PUBLIC pilepick::core pilepick::scene PRIVATE embree OpenMP::OpenMP_CXX)
