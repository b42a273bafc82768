find_package(nlohmann_json 3 REQUIRED)

pilepick_module(loop
  src/episode.cpp
  src/episode_job.cpp
)
target_link_libraries(pilepick_loop PUBLIC pilepick::pipeline PRIVATE nlohmann_json::nlohmann_json)
