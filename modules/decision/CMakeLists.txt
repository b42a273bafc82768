# The decision-maker: blocking relation, picking order, grasp and sweep estimation.
# Core value types in, core value types out; no third-party library of its own.
pilepick_module(decision
  src/blocking.cpp
  src/blocking_model.cpp
  src/boosted_trees.cpp
  src/pair_check.cpp
  src/pair_features.cpp
  src/decision_maker.cpp
  src/fitted_grasps.cpp
  src/footprint.cpp
  src/grasp_estimator.cpp
  src/grasp_ways.cpp
  src/jaw_checks.cpp
  src/likely_picks.cpp
  src/pick_features.cpp
  src/picking_order.cpp
  src/shape_fit.cpp
  src/shape_heights.cpp
  src/suction_grasps.cpp
  src/sweep_estimator.cpp
  src/tilted_grasps.cpp
)
target_link_libraries(pilepick_decision PUBLIC pilepick::core)
