find_package(nlohmann_json 3 REQUIRED)

pilepick_module(evaluate
  src/decision_eval.cpp
  src/occlusion_eval.cpp
  src/path_truth.cpp
  src/segmentation_eval.cpp
  src/true_shapes.cpp
)
target_link_libraries(pilepick_evaluate PUBLIC pilepick::core PRIVATE nlohmann_json::nlohmann_json)
