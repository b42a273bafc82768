find_package(CLI11 REQUIRED)

add_executable(pilepick
  main.cpp
  dataset_command.cpp
  decide_command.cpp
  eval_decisions_command.cpp
  eval_occlusion_command.cpp
  perceive_command.cpp
  pile_command.cpp
  plan_command.cpp
  render_command.cpp
  segment_command.cpp
  boosting_options.cpp
  train_blocking_command.cpp
  train_picks_command.cpp
  train_command.cpp
  view_command.cpp
  episode_command.cpp
  bench_command.cpp
  paste_command.cpp
)
target_link_libraries(pilepick PRIVATE pilepick::pipeline pilepick::loop CLI11::CLI11)
