find_package(nlohmann_json 3 REQUIRED)

add_library(pilepick_pipeline
  src/dataset_job.cpp
  src/render_job.cpp
)
add_library(pilepick::pipeline ALIAS pilepick_pipeline)
target_include_directories(pilepick_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_pipeline
  PUBLIC pilepick::core pilepick::scene pilepick::sensor pilepick::viz pilepick::dataset pilepick::physics
  PRIVATE nlohmann_json::nlohmann_json)
