find_package(Bullet REQUIRED)

pilepick_module(physics
  src/arrangements.cpp
  src/path_execution.cpp
  src/pile_simulator.cpp
)
target_include_directories(pilepick_physics SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(pilepick_physics PUBLIC pilepick::scene PRIVATE BulletDynamics BulletCollision LinearMath)
