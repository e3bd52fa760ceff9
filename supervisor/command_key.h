#pragma once
// The command stream's shared secret (--key FILE on wbcd and on the robot
// side): crypto_auth_KEYBYTES = 32 bytes, read from a file only its owner
// may read.

#include <array>
#include <cstdint>
#include <string>

namespace wbc::supervisor {

class CommandKey {
 public:
  static constexpr std::size_t kSize = 32;  // libsodium's crypto_auth_KEYBYTES

  explicit CommandKey(const std::array<uint8_t, kSize>& bytes) : bytes_(bytes) {}
  CommandKey(const CommandKey&) = default;
  CommandKey& operator=(const CommandKey&) = default;
  // Wipes the bytes (sodium_memzero: not optimised away).
  ~CommandKey();

  const uint8_t* data() const { return bytes_.data(); }

 private:
  std::array<uint8_t, kSize> bytes_;
};

// Reads the key file at `path`: exactly 32 raw bytes, or 64 hex digits
// (either case) with one optional trailing newline. Refuses, like ssh, a
// file that its group or others may read or write (any of the mode bits
// 077: chmod 600), and anything but a regular file. Throws
// std::invalid_argument with one line naming the file, what is wrong and
// how to fix it.
CommandKey LoadCommandKey(const std::string& path);

// How to make a key, for --help texts and error messages.
inline constexpr const char* kMakeKeyHint =
    "head -c 32 /dev/urandom > wbc.key && chmod 600 wbc.key";

}  // namespace wbc::supervisor
