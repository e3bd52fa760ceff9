// LoadCommandKey: the key file's forms (32 raw bytes, 64 hex digits with an
// optional newline) and its refusals (size, hex, permissions, kind), each
// with its reason.

#include <catch2/catch.hpp>

#include <cctype>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "supervisor/command_key.h"
#include "tests/support/key_file.h"

namespace {

using wbc::supervisor::CommandKey;
using wbc::supervisor::LoadCommandKey;
using wbc::test::KeyFile;
using wbc::test::RawKey;

// RawKey()'s 64 hex digits.
std::string HexKey() {
  std::string hex;
  const char* digits = "0123456789abcdef";
  for (unsigned char c : RawKey()) {
    hex.push_back(digits[c >> 4]);
    hex.push_back(digits[c & 15]);
  }
  return hex;
}

bool HoldsRawKey(const CommandKey& key) {
  return std::memcmp(key.data(), RawKey().data(), CommandKey::kSize) == 0;
}

// LoadCommandKey(path)'s refusal; fails the test if it loads.
std::string Refusal(const std::string& path) {
  try {
    LoadCommandKey(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  FAIL("the key file was accepted: " << path);
  return "";
}

}  // namespace

TEST_CASE("Key file: 32 raw bytes, or 64 hex digits with an optional newline",
          "[supervisor][auth]") {
  CHECK(HoldsRawKey(LoadCommandKey(KeyFile("raw", RawKey()).path())));
  CHECK(HoldsRawKey(LoadCommandKey(KeyFile("hex", HexKey()).path())));
  CHECK(HoldsRawKey(LoadCommandKey(KeyFile("hex_newline", HexKey() + "\n").path())));
  std::string upper = HexKey();
  for (char& c : upper) c = static_cast<char>(std::toupper(c));
  CHECK(HoldsRawKey(LoadCommandKey(KeyFile("hex_upper", upper, 0400).path())));
}

TEST_CASE("Key file: a wrong size is refused with the sizes a key has", "[supervisor][auth]") {
  for (const std::string& bytes :
       {std::string(), RawKey().substr(1), RawKey() + "x", HexKey() + "\n\n",
        HexKey() + HexKey(), std::string(4096, 'a')}) {
    const KeyFile file("size", bytes);
    const std::string why = Refusal(file.path());
    INFO(why);
    CHECK_THAT(why, Catch::Contains(file.path()));
    CHECK_THAT(why, Catch::Contains("32 raw bytes or 64 hex digits"));
    CHECK_THAT(why, Catch::Contains("head -c 32 /dev/urandom"));
  }
  CHECK_THAT(Refusal(KeyFile("long", std::string(4096, 'a')).path()),
             Catch::Contains("more than 65 bytes"));
  CHECK_THAT(Refusal(KeyFile("short", "abc").path()), Catch::Contains(": 3 bytes"));
}

TEST_CASE("Key file: 64 characters that are not hex digits are refused", "[supervisor][auth]") {
  for (int at : {0, 63}) {
    std::string bad = HexKey();
    bad[at] = 'g';
    CHECK_THAT(Refusal(KeyFile("bad_hex", bad).path()), Catch::Contains("not 64 hex digits"));
  }
  std::string spaced = HexKey();
  spaced[10] = ' ';
  CHECK_THAT(Refusal(KeyFile("spaced_hex", spaced + "\n").path()),
             Catch::Contains("not 64 hex digits"));
}

TEST_CASE("Key file: readable or writable by group or others is refused: chmod 600",
          "[supervisor][auth]") {
  for (mode_t mode : {0644, 0640, 0604, 0620, 0602, 0666}) {
    const KeyFile file("open", RawKey(), mode);
    const std::string why = Refusal(file.path());
    INFO(why);
    CHECK_THAT(why, Catch::Contains("group or others"));
    CHECK_THAT(why, Catch::Contains("chmod 600 '" + file.path() + "'"));
  }
  CHECK_THAT(Refusal(KeyFile("open_mode", RawKey(), 0644).path()),
             Catch::Contains("permissions 0644"));
}

TEST_CASE("Key file: a missing file or a directory is refused naming it", "[supervisor][auth]") {
  const std::string missing = (std::filesystem::temp_directory_path() / "wbc_no_such.key").string();
  CHECK_THAT(Refusal(missing), Catch::Contains(missing) && Catch::Contains("No such file"));
  const std::string dir = std::filesystem::temp_directory_path().string();
  CHECK_THAT(Refusal(dir), Catch::Contains("not a regular file"));
}
