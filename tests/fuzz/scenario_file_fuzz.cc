// Scenario files (scenario/scenario_config.h) from arbitrary text.

#include "scenario/scenario_config.h"
#include "tests/fuzz/yaml_files_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wbc::test::ParseOrRefuse(data, size, [](const std::string& text) {
    wbc::scenario::ParseScenario(text, std::string(WBC_SOURCE_DIR) + "/scenarios/fuzz.yaml");
  });
  return 0;
}
