find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs photo)

pilepick_module(paste
  src/compose.cpp
  src/extract.cpp
  src/photo.cpp
  src/review_sheet.cpp
)
target_link_libraries(pilepick_paste PUBLIC pilepick::core PRIVATE pilepick::viz opencv_core opencv_imgproc opencv_imgcodecs opencv_photo)
