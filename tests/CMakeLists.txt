find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest program per module; CTest runs each test case on its own.
function(pilepick_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../support)
  target_compile_definitions(${name} PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # Labelled by program, so that a preset can pick whole suites (the sanitizer subset).
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT "PILEPICK_DATA_DIR=${PROJECT_SOURCE_DIR}" LABELS ${name})
endfunction()

# A test program that runs the pilepick executable, built before it.
function(pilepick_cli_test name)
  pilepick_test(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE PILEPICK_EXE="$<TARGET_FILE:pilepick>")
  add_dependencies(${name} pilepick)
endfunction()

# PILEPICK_TEST_SUITES, when set (the asan preset sets it), names the only test programs
# built and run, without their _test: the sanitizer subset, named in that one place.
set(PILEPICK_TEST_SUITES "" CACHE STRING "Test programs to build, without _test (empty: all)")
function(pilepick_wants suite out)
  if(NOT PILEPICK_TEST_SUITES OR suite IN_LIST PILEPICK_TEST_SUITES)
    set(${out} TRUE PARENT_SCOPE)
  else()
    set(${out} FALSE PARENT_SCOPE)
  endif()
endfunction()

foreach(suite core config scene sensor physics dataset paste evaluate segment fusion occupancy decision planning pipeline regression)
  pilepick_wants(${suite} wanted)
  if(wanted)
    add_subdirectory(${suite})
  endif()
endforeach()
add_subdirectory(apps)
if(PILEPICK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
