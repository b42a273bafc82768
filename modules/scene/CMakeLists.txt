find_package(yaml-cpp REQUIRED)

pilepick_module(scene
  src/appearance.cpp
  src/catalog.cpp
  src/dataset_config.cpp
  src/decision_eval_config.cpp
  src/gripper_config.cpp
  src/mesh_io.cpp
  src/planner_config.cpp
  src/scene.cpp
  src/shapes.cpp
  src/train_config.cpp
  src/yaml_field.cpp
)
target_link_libraries(pilepick_scene PUBLIC pilepick::core PRIVATE yaml-cpp)
