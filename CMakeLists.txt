cmake_minimum_required(VERSION 3.20)
# C is enabled because PCL's CMake config pulls in VTK, whose MPI targets need it.
project(pilepick VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(PILEPICK_BUILD_TESTS "Build the GoogleTest suites" ON)
option(PILEPICK_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(PILEPICK_FUZZ "Build the libFuzzer targets (clang; the fuzz preset)" OFF)

add_compile_options(-Wall -Wextra)

# pilepick_module(NAME SOURCES...): the library pilepick::NAME with its public headers
# in modules/NAME/include.
function(pilepick_module name)
  add_library(pilepick_${name} ${ARGN})
  add_library(pilepick::${name} ALIAS pilepick_${name})
  target_include_directories(pilepick_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

# pilepick_embed_text(OUTPUT_CPP NAME=FILE...): a generated source defining one
# std::string_view per file (namespace pilepick::embedded), rebuilt when a file changes.
function(pilepick_embed_text output)
  set(inputs "")
  set(files "")
  foreach(pair ${ARGN})
    string(REPLACE "=" ";" parts "${pair}")
    list(GET parts 1 file)
    list(APPEND files ${file})
    if(inputs)
      string(APPEND inputs "|")
    endif()
    string(APPEND inputs "${pair}")
  endforeach()
  add_custom_command(
    OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DOUT=${output} "-DINPUTS=${inputs}" -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
    COMMENT "Embedding ${ARGN}"
    VERBATIM)
endfunction()

# Modules in floor order: each depends only on floors below it.
foreach(module core config scene viz paste dataset segment evaluate fusion occupancy decision sensor physics planning pipeline loop)
  add_subdirectory(modules/${module})
endforeach()
add_subdirectory(apps/pilepick)

if(PILEPICK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PILEPICK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
