# Filled in as the module lands.
add_library(pilepick_decision INTERFACE)
add_library(pilepick::decision ALIAS pilepick_decision)
