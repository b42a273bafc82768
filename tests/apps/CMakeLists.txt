# PCL's CMake config needs MPI's C targets (through VTK).
find_package(MPI COMPONENTS C REQUIRED)
find_package(PCL REQUIRED COMPONENTS common io)
find_package(nlohmann_json 3 REQUIRED)

pilepick_wants(cli wanted)
if(wanted)
  pilepick_cli_test(cli_test render_cli_test.cpp bad_input_cli_test.cpp pile_cli_test.cpp dataset_cli_test.cpp segment_cli_test.cpp perceive_cli_test.cpp decide_cli_test.cpp data_folder_cli_test.cpp plan_cli_test.cpp view_cli_test.cpp view_browser_test.cpp episode_cli_test.cpp bench_cli_test.cpp recorded_input_cli_test.cpp crash_safety_test.cpp paste_cli_test.cpp)
  # The segmenter and the renderer make the tests' own fixture model (fixture_model.h).
  target_link_libraries(cli_test PRIVATE pilepick::viz pilepick::fusion pilepick::scene pilepick::segment pilepick::sensor pilepick::core
                        nlohmann_json::nlohmann_json)
endif()

# The bad-input catalogue on its own, so that the sanitizer suite runs it whole.
pilepick_wants(bad_inputs wanted)
if(wanted)
  pilepick_cli_test(bad_inputs_test bad_inputs_test.cpp)
endif()

# The cloud must open in PCL itself, not only in our own reader.
pilepick_wants(pcd_compat wanted)
if(wanted)
  pilepick_cli_test(pcd_compat_test pcd_compat_test.cpp)
  target_include_directories(pcd_compat_test SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
  target_link_libraries(pcd_compat_test PRIVATE ${PCL_LIBRARIES})
endif()
