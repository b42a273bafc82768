find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

add_library(pilepick_viz
  src/overlay.cpp
  src/png.cpp
)
add_library(pilepick::viz ALIAS pilepick_viz)
target_include_directories(pilepick_viz PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_viz PUBLIC pilepick::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
