# wbc_config: YAML stack files (CartesI/O style) -> a ready Stack.
add_library(wbc_config stack_loader.cc)
target_link_libraries(wbc_config PUBLIC wbc_tasks wbc_constraints wbc_stack PRIVATE yaml-cpp)
