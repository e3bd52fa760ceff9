# Tests of controllers/config/: the YAML stack loader, the YAML reader and
# the value rules.
wbc_add_test(yaml_values_test SOURCES yaml_values_test.cc LIBS wbc_stack_file LABELS controllers)
wbc_add_test(yaml_node_test SOURCES yaml_node_test.cc LIBS wbc_stack_file LABELS controllers)
if(TARGET wbc_config)
  wbc_add_test(stack_loader_test SOURCES stack_loader_test.cc LIBS wbc_config LABELS controllers)
  wbc_add_test(stack_loader_self_collision_test SOURCES stack_loader_self_collision_test.cc
    LIBS wbc_config LABELS controllers)
endif()
