pilepick_module(scene
  src/appearance.cpp
  src/catalog.cpp
  src/mesh_io.cpp
  src/scene.cpp
  src/shapes.cpp
)
# config gives the validated YAML access (yaml_field.h) that scene and catalog files are read with.
target_link_libraries(pilepick_scene PUBLIC pilepick::core PRIVATE pilepick::config)
