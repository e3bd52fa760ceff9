#pragma once
// Test support for --key: key files with given bytes and permissions.

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace wbc::test {

// A file of `bytes` with permissions `mode` in the temporary directory,
// removed with the object.
class KeyFile {
 public:
  KeyFile(const std::string& name, const std::string& bytes, mode_t mode = 0600)
      : path_((std::filesystem::temp_directory_path() /
               ("wbc_key_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_, std::ios::binary) << bytes;
    ::chmod(path_.c_str(), mode);
  }
  ~KeyFile() { std::filesystem::remove(path_); }
  KeyFile(const KeyFile&) = delete;
  KeyFile& operator=(const KeyFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// A 32-byte key, 7 i + seed for byte i: keys of different seeds differ.
inline std::string RawKey(int seed = 0) {
  std::string raw;
  for (int i = 0; i < 32; ++i) raw.push_back(static_cast<char>(7 * i + seed));
  return raw;
}

}  // namespace wbc::test
