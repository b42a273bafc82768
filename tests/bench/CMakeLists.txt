find_package(benchmark REQUIRED)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE pilepick::sensor benchmark::benchmark)
target_include_directories(render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(render_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(dataset_bench dataset_bench.cpp)
target_link_libraries(dataset_bench PRIVATE pilepick::dataset pilepick::physics pilepick::sensor benchmark::benchmark)
target_compile_definitions(dataset_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

find_package(Torch REQUIRED)
add_executable(segment_bench segment_bench.cpp)
target_include_directories(segment_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/modules/segment/src)
target_link_libraries(segment_bench PRIVATE pilepick::segment pilepick::sensor benchmark::benchmark ${TORCH_LIBRARIES})
target_compile_definitions(segment_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(occupancy_bench occupancy_bench.cpp)
target_link_libraries(occupancy_bench PRIVATE pilepick::occupancy pilepick::sensor pilepick::scene benchmark::benchmark)
target_include_directories(occupancy_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(occupancy_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# PCL only for the reference (its k-d tree outlier removal); MPI's C targets come first.
find_package(MPI COMPONENTS C)
find_package(PCL 1.10 REQUIRED COMPONENTS common filters kdtree search)
add_executable(fusion_bench fusion_bench.cpp)
target_include_directories(fusion_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(fusion_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(fusion_bench PRIVATE pilepick::fusion pilepick::decision pilepick::sensor pilepick::scene benchmark::benchmark ${PCL_LIBRARIES})
target_compile_definitions(fusion_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# PCL for the reference only (its normal estimation at the cup's radius).
find_package(PCL 1.10 REQUIRED COMPONENTS common features kdtree search)
add_executable(decision_bench decision_bench.cpp)
target_include_directories(decision_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(decision_bench SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(decision_bench PRIVATE pilepick::pipeline benchmark::benchmark ${PCL_LIBRARIES})
target_compile_definitions(decision_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(planning_bench planning_bench.cpp)
target_include_directories(planning_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(planning_bench PRIVATE pilepick::pipeline benchmark::benchmark)
target_compile_definitions(planning_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Embree and OctoMap for the floor and the large tree only.
find_package(embree 3 REQUIRED)
find_package(octomap REQUIRED)
add_executable(view_bench view_bench.cpp)
target_include_directories(view_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(view_bench SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(view_bench PRIVATE pilepick::pipeline benchmark::benchmark embree ${OCTOMAP_LIBRARIES})
target_compile_definitions(view_bench PRIVATE PILEPICK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
