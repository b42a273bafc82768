find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)

# The 3D page's template and the vendored three.js, compiled into the library.
set(page_assets ${CMAKE_CURRENT_BINARY_DIR}/view_page_assets.cpp)
set(page_inputs "kViewPageTemplate=${CMAKE_CURRENT_SOURCE_DIR}/src/view_page.html|kThreeJs=${PROJECT_SOURCE_DIR}/third_party/three/three.min.js")
add_custom_command(
  OUTPUT ${page_assets}
  COMMAND ${CMAKE_COMMAND} -DOUT=${page_assets} "-DINPUTS=${page_inputs}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/view_page.html ${PROJECT_SOURCE_DIR}/third_party/three/three.min.js
          ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the 3D page's template and three.js"
  VERBATIM)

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
