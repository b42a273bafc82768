find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest program per module; CTest runs each test case on its own.
function(pilepick_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_compile_definitions(${name} PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "PILEPICK_DATA_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(sensor)
add_subdirectory(apps)
if(PILEPICK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
