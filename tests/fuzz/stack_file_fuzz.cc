// Stack files (controllers/config/stack_loader.h) from arbitrary text.

#include "controllers/config/stack_loader.h"
#include "tests/fuzz/yaml_files_fuzz.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  wbc::test::ParseOrRefuse(data, size, [](const std::string& text) {
    wbc::controllers::LoadStackFromString(text, "fuzz.yaml", wbc::test::FuzzRobot());
  });
  return 0;
}
