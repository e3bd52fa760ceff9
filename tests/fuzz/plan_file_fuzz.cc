// Plan files (planner/plan_config.h) from arbitrary text.

#include "planner/plan_config.h"
#include "tests/fuzz/yaml_files_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wbc::test::ParseOrRefuse(data, size, [](const std::string& text) {
    wbc::planner::ParsePlan(text, "fuzz.yaml", wbc::test::FuzzRobot().description());
  });
  return 0;
}
