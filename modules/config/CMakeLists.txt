find_package(yaml-cpp REQUIRED)

pilepick_module(config
  src/bench_config.cpp
  src/dataset_config.cpp
  src/extract_config.cpp
  src/decision_eval_config.cpp
  src/gripper_config.cpp
  src/planner_config.cpp
  src/train_config.cpp
  src/yaml_field.cpp
)
# yaml-cpp is public: yaml_field.h, which scene's readers share, is written in its nodes.
target_link_libraries(pilepick_config PUBLIC pilepick::core yaml-cpp)
