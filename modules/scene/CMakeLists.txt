find_package(yaml-cpp REQUIRED)

add_library(pilepick_scene
  src/appearance.cpp
  src/catalog.cpp
  src/dataset_config.cpp
  src/mesh_io.cpp
  src/scene.cpp
  src/shapes.cpp
  src/train_config.cpp
  src/yaml_field.cpp
)
add_library(pilepick::scene ALIAS pilepick_scene)
target_include_directories(pilepick_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_scene PUBLIC pilepick::core PRIVATE yaml-cpp)
