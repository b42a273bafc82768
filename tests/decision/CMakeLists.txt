pilepick_test(decision_test
  blocking_model_test.cpp
  blocking_test.cpp
  decision_maker_test.cpp
  fitted_grasps_test.cpp
  grasp_estimator_test.cpp
  part_grasps_test.cpp
  shape_fit_test.cpp
  shape_heights_test.cpp
  sweep_estimator_test.cpp
)
# Test input: shapes from scene, a rendered view from sensor.
target_link_libraries(decision_test PRIVATE pilepick::decision pilepick::scene pilepick::sensor)
