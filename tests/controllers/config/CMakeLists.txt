# Tests of controllers/config/: the YAML stack loader.
if(TARGET wbc_config)
  wbc_add_test(stack_loader_test SOURCES stack_loader_test.cc LIBS wbc_config LABELS controllers)
  wbc_add_test(stack_loader_self_collision_test SOURCES stack_loader_self_collision_test.cc
    LIBS wbc_config LABELS controllers)
endif()
