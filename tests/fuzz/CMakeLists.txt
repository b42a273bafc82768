# libFuzzer targets, one per reader, built with clang under ASan and UBSan (the `fuzz`
# preset; tools/fuzz.sh TARGET SECONDS runs one). Not part of the default build.
function(pilepick_fuzz_target name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_definitions(fuzz_${name} PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

pilepick_fuzz_target(scene pilepick::scene)
pilepick_fuzz_target(catalog pilepick::scene)
pilepick_fuzz_target(mesh pilepick::scene)
pilepick_fuzz_target(configs pilepick::config)
pilepick_fuzz_target(pcd pilepick::fusion)
pilepick_fuzz_target(coco pilepick::dataset)
pilepick_fuzz_target(png pilepick::viz)
pilepick_fuzz_target(octree pilepick::occupancy)
