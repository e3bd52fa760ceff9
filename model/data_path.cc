#include "model/data_path.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#ifndef WBC_SOURCE_DIR
#error "WBC_SOURCE_DIR must be defined (the repository root)"
#endif
#ifndef WBC_BIN_TO_DATA_DIR
#error "WBC_BIN_TO_DATA_DIR must be defined (the installed data directory relative to bin/)"
#endif

namespace wbc::model {
namespace {

std::string FindDataDirectory() {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n > 0) {
    exe[n] = '\0';
    const std::filesystem::path installed =
        (std::filesystem::path(exe).parent_path() / WBC_BIN_TO_DATA_DIR).lexically_normal();
    std::error_code error;
    if (std::filesystem::is_directory(installed, error)) {
      std::string dir = installed.string();
      if (dir.size() > 1 && dir.back() == '/') dir.pop_back();
      return dir;
    }
  }
  return WBC_SOURCE_DIR;
}

}  // namespace

const std::string& DataDirectory() {
  static const std::string dir = FindDataDirectory();
  return dir;
}

std::string DataPath(const std::string& relative) { return DataDirectory() + "/" + relative; }

std::string DataDirectoryLine() { return "<data> is " + DataDirectory() + "\n"; }

}  // namespace wbc::model
