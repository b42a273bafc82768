find_package(Torch REQUIRED)

pilepick_module(segment
  src/center_mask_net.cpp
  src/net_segmenter.cpp
  src/on_target.cpp
  src/oracle.cpp
  src/repeats.cpp
  src/trainer.cpp
)
target_link_libraries(pilepick_segment PUBLIC pilepick::core PRIVATE ${TORCH_LIBRARIES})
