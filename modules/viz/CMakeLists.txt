find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

pilepick_module(viz
  src/decision_overlay.cpp
  src/graph_overlay.cpp
  src/overlay.cpp
  src/path_drawing.cpp
  src/png.cpp
)
target_link_libraries(pilepick_viz PUBLIC pilepick::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
