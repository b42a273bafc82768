# Filled in as the module lands.
add_library(pilepick_occupancy INTERFACE)
add_library(pilepick::occupancy ALIAS pilepick_occupancy)
