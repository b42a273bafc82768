find_package(Bullet REQUIRED)

add_library(pilepick_physics
  src/pile_simulator.cpp
)
add_library(pilepick::physics ALIAS pilepick_physics)
target_include_directories(pilepick_physics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(pilepick_physics SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
target_link_libraries(pilepick_physics PUBLIC pilepick::scene PRIVATE BulletDynamics BulletCollision LinearMath)
