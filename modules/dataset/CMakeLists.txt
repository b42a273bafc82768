find_package(nlohmann_json 3 REQUIRED)

add_library(pilepick_dataset
  src/annotation.cpp
  src/bop_writer.cpp
  src/coco_amodal_reader.cpp
  src/coco_results.cpp
  src/dataset_stats.cpp
)
add_library(pilepick::dataset ALIAS pilepick_dataset)
target_include_directories(pilepick_dataset PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_dataset PUBLIC pilepick::core pilepick::scene PRIVATE pilepick::viz nlohmann_json::nlohmann_json)
