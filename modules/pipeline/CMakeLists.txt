find_package(nlohmann_json 3 REQUIRED)

add_library(pilepick_pipeline
  src/dataset_job.cpp
  src/render_job.cpp
  src/segment_job.cpp
  src/train_job.cpp
)
add_library(pilepick::pipeline ALIAS pilepick_pipeline)
target_include_directories(pilepick_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_pipeline
  PUBLIC pilepick::core pilepick::scene pilepick::sensor pilepick::viz pilepick::dataset pilepick::physics pilepick::segment pilepick::evaluate
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(pilepick_pipeline PRIVATE PILEPICK_DATA_DIR="${PROJECT_SOURCE_DIR}")
