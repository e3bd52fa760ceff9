#include "supervisor/message_auth.h"

#include <sodium.h>

#include <stdexcept>


namespace wbc::supervisor {
namespace {

static_assert(MessageAuthenticator::kTagSize == crypto_auth_BYTES, "the tag is crypto_auth's");
static_assert(MessageAuthenticator::kTagSize < 256, "AppendTag writes the count's low byte only");
static_assert(crypto_auth_BYTES == crypto_auth_hmacsha512256_BYTES &&
                  crypto_auth_KEYBYTES == crypto_auth_hmacsha512256_KEYBYTES,
              "crypto_auth is HMAC-SHA512-256");

// auth_tag_size on the wire: a big-endian int32, 0 in the signed bytes.
constexpr uint8_t kEmptyTagCount[4] = {0, 0, 0, 0};

// crypto_auth's tag, with `key`, of the message whose encoding up to
// auth_tag_size is head[0, head_size): HMAC-SHA512-256 of head followed by
// auth_tag_size = 0 (and the empty tag: no bytes). In parts, so that
// neither side copies the encoding.
void TagOf(const CommandKey& key, const uint8_t* head, std::size_t head_size, uint8_t* tag) {
  crypto_auth_hmacsha512256_state state;
  crypto_auth_hmacsha512256_init(&state, key.data(), CommandKey::kSize);
  crypto_auth_hmacsha512256_update(&state, head, head_size);
  crypto_auth_hmacsha512256_update(&state, kEmptyTagCount, sizeof kEmptyTagCount);
  crypto_auth_hmacsha512256_final(&state, tag);
  sodium_memzero(&state, sizeof state);
}

}  // namespace

MessageAuthenticator::MessageAuthenticator(const CommandKey& key) : key_(key) {
  static const int initialised = sodium_init();  // 0, or 1 when already done; -1: failed
  if (initialised < 0) throw std::runtime_error("libsodium cannot be initialised (sodium_init)");
}

void MessageAuthenticator::TagOfEncoding(const uint8_t* encoding, int size, uint8_t* tag) const {
  TagOf(key_, encoding, static_cast<std::size_t>(size) - sizeof kEmptyTagCount, tag);
}

void MessageAuthenticator::AppendTag(std::vector<uint8_t>* encoding) const {
  const std::size_t size = encoding->size();
  uint8_t tag[kTagSize];
  TagOfEncoding(encoding->data(), static_cast<int>(size), tag);
  // auth_tag_size, a big-endian int32, is the encoding's last four bytes.
  (*encoding)[size - 1] = static_cast<uint8_t>(kTagSize);
  encoding->insert(encoding->end(), tag, tag + kTagSize);
}

bool MessageAuthenticator::VerifyTag(int32_t tag_size, const std::vector<uint8_t>& tag,
                                     const void* payload, int size) const {
  constexpr int kTail = static_cast<int>(sizeof kEmptyTagCount) + kTagSize;
  if (tag_size != kTagSize || tag.size() != kTagSize || size < kTail) return false;
  uint8_t expected[kTagSize];
  TagOf(key_, static_cast<const uint8_t*>(payload), static_cast<std::size_t>(size - kTail), expected);
  return sodium_memcmp(expected, tag.data(), kTagSize) == 0;
}

}  // namespace wbc::supervisor
