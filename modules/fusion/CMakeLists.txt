# Filled in as the module lands.
add_library(pilepick_fusion INTERFACE)
add_library(pilepick::fusion ALIAS pilepick_fusion)
