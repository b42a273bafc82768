# Motion planning: OMPL for free motions, FCL for the planner's collision checks against
# the pile's OctoMap. Both stay private: the public headers speak pilepick's own types.
find_package(ompl REQUIRED)
find_package(fcl REQUIRED)
find_package(octomap REQUIRED)

pilepick_module(planning
  src/bin_fixtures.cpp
  src/collision_world.cpp
  src/free_gripper.cpp
  src/free_motion.cpp
  src/motion_planner.cpp
  src/path_validator.cpp
)
target_link_libraries(pilepick_planning PUBLIC pilepick::core pilepick::scene pilepick::occupancy)
target_include_directories(pilepick_planning SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(pilepick_planning PRIVATE ${OMPL_LIBRARIES} fcl ${OCTOMAP_LIBRARIES})
