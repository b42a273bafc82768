find_package(Torch REQUIRED)

add_library(pilepick_segment
  src/center_mask_net.cpp
  src/net_segmenter.cpp
  src/oracle.cpp
  src/trainer.cpp
)
add_library(pilepick::segment ALIAS pilepick_segment)
target_include_directories(pilepick_segment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pilepick_segment PUBLIC pilepick::core PRIVATE ${TORCH_LIBRARIES})
