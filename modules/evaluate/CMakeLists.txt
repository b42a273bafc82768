find_package(nlohmann_json 3 REQUIRED)

add_library(pilepick_evaluate
  src/segmentation_eval.cpp
)
add_library(pilepick::evaluate ALIAS pilepick_evaluate)
target_include_directories(pilepick_evaluate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_evaluate PUBLIC pilepick::core PRIVATE nlohmann_json::nlohmann_json)
