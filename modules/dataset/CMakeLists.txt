find_package(nlohmann_json 3 REQUIRED)

pilepick_module(dataset
  src/annotation.cpp
  src/bop_reader.cpp
  src/bop_writer.cpp
  src/coco_amodal_reader.cpp
  src/coco_results.cpp
  src/dataset_stats.cpp
)
target_link_libraries(pilepick_dataset PUBLIC pilepick::core pilepick::scene PRIVATE pilepick::viz nlohmann_json::nlohmann_json)
