#include "supervisor/command_key.h"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace wbc::supervisor {
namespace {

static_assert(CommandKey::kSize == crypto_auth_KEYBYTES, "the key is crypto_auth's");

// Upper bound on what is read: a hex key with a newline is 65 bytes.
constexpr std::size_t kMaxFileSize = 2 * CommandKey::kSize + 1;

[[noreturn]] void Refuse(const std::string& path, const std::string& why) {
  throw std::invalid_argument("key file '" + path + "': " + why);
}

// The file's bytes (at most kMaxFileSize + 1, enough to tell it is too
// long), after checking it is a regular file private to its owner.
std::string ReadPrivateFile(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) Refuse(path, std::strerror(errno));
  struct stat info {};
  std::string bytes(kMaxFileSize + 1, '\0');
  ssize_t got = -1;
  std::string problem;
  if (::fstat(fd, &info) != 0) {
    problem = std::strerror(errno);
  } else if (!S_ISREG(info.st_mode)) {
    problem = "not a regular file";
  } else if ((info.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(info.st_mode & 07777));
    problem = std::string("permissions ") + mode +
              " let its group or others read or write it; chmod 600 '" + path + "'";
  } else if ((got = ::read(fd, bytes.data(), bytes.size())) < 0) {
    problem = std::strerror(errno);
  }
  ::close(fd);
  if (!problem.empty()) {
    sodium_memzero(bytes.data(), bytes.size());
    Refuse(path, problem);
  }
  bytes.resize(static_cast<std::size_t>(got));
  return bytes;
}

}  // namespace

CommandKey::~CommandKey() { sodium_memzero(bytes_.data(), bytes_.size()); }

CommandKey LoadCommandKey(const std::string& path) {
  std::string text = ReadPrivateFile(path);
  std::array<uint8_t, CommandKey::kSize> bytes{};
  std::string problem;
  if (text.size() == CommandKey::kSize) {
    std::memcpy(bytes.data(), text.data(), bytes.size());
  } else if (text.size() == 2 * CommandKey::kSize ||
             (text.size() == 2 * CommandKey::kSize + 1 && text.back() == '\n')) {
    std::size_t decoded = 0;
    if (sodium_hex2bin(bytes.data(), bytes.size(), text.data(), 2 * CommandKey::kSize, nullptr,
                       &decoded, nullptr) != 0 ||
        decoded != bytes.size())
      problem = "64 characters but not 64 hex digits";
  } else {
    const std::string size = text.size() > kMaxFileSize ? "more than " + std::to_string(kMaxFileSize)
                                                        : std::to_string(text.size());
    problem = size + " bytes; a key is 32 raw bytes or 64 hex digits (" + kMakeKeyHint + ")";
  }
  sodium_memzero(text.data(), text.size());
  if (!problem.empty()) {
    sodium_memzero(bytes.data(), bytes.size());
    Refuse(path, problem);
  }
  CommandKey key(bytes);
  sodium_memzero(bytes.data(), bytes.size());
  return key;
}

}  // namespace wbc::supervisor
