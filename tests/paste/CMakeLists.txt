pilepick_test(paste_test extract_test.cpp compose_test.cpp)
target_link_libraries(paste_test PRIVATE pilepick::paste)
