# wbc_stack_file: the YAML reader (yaml_node.h) and a stack file's YAML with
# its extends chain resolved (also used by the scenario runner, which links
# no controller code).
add_library(wbc_stack_file stack_file.cc yaml_node.cc yaml_values.cc)
target_link_libraries(wbc_stack_file PUBLIC yaml-cpp)

# wbc_config: YAML stack files (CartesI/O style) -> a ready Stack.
add_library(wbc_config stack_loader.cc)
target_link_libraries(wbc_config PUBLIC wbc_tasks wbc_constraints wbc_stack wbc_stack_file)
