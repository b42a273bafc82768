pilepick_test(physics_test pile_simulator_test.cpp path_execution_test.cpp)
target_link_libraries(physics_test PRIVATE pilepick::physics)
