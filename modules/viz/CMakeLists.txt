find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)

# The 3D page's template and the vendored three.js, compiled into the library.
set(page_assets ${CMAKE_CURRENT_BINARY_DIR}/view_page_assets.cpp)
pilepick_embed_text(${page_assets} "kViewPageTemplate=${CMAKE_CURRENT_SOURCE_DIR}/src/view_page.html" "kThreeJs=${PROJECT_SOURCE_DIR}/third_party/three/three.min.js")

pilepick_module(viz
  src/decision_overlay.cpp
  src/graph_overlay.cpp
  src/overlay.cpp
  src/path_drawing.cpp
  src/png.cpp
  src/view_page.cpp
  src/view_sheet.cpp
  ${page_assets}
)
target_link_libraries(pilepick_viz PUBLIC pilepick::core PRIVATE opencv_core opencv_imgproc opencv_imgcodecs nlohmann_json::nlohmann_json)
