#pragma once
// Test support for --key: key files with given bytes and permissions.

#include <sys/stat.h>

#include <string>

#include "tests/support/program_run.h"

namespace wbc::test {

// A file of `bytes` with permissions `mode` in the temporary directory,
// removed with the object.
class KeyFile : public TemporaryFile {
 public:
  KeyFile(const std::string& name, const std::string& bytes, mode_t mode = 0600)
      : TemporaryFile(name, bytes) {
    ::chmod(path().c_str(), mode);
  }
};

// A 32-byte key, 7 i + seed for byte i: keys of different seeds differ.
inline std::string RawKey(int seed = 0) {
  std::string raw;
  for (int i = 0; i < 32; ++i) raw.push_back(static_cast<char>(7 * i + seed));
  return raw;
}

}  // namespace wbc::test
