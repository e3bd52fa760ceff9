#pragma once
// Payloads that are not one valid message of the channel's type, for every
// receiver's decoder: raw random bytes, a valid encoding truncated, with
// bytes flipped or extra bytes after it, another type's encoding, and an
// encoding whose count is negative (a valid encoding with a count of 0 and
// a negative number written over it: no encoder of ours produces one,
// EncodeMessage refuses negative counts and lcm-gen's encoder, given one,
// computes a negative size).

#include <cstdint>
#include <vector>

#include "inject/fuzz_random.h"

namespace wbc::inject {

// The ways Garbage spoils a payload (GarbageName for the tests).
enum class GarbageKind { kRandomBytes, kTruncated, kFlipped, kTrailing, kOtherType, kNegativeCount };
inline constexpr int kNumGarbageKinds = 6;

// One garbage payload into *out from a valid encoding of the channel's type
// (`valid`, not empty), one of another type (`other`), and one with a
// negative count (`negative`, empty for a type without counts, then
// another kind is drawn). Returns the kind made.
GarbageKind Garbage(FuzzRandom& r, const std::vector<uint8_t>& valid,
                    const std::vector<uint8_t>& other, const std::vector<uint8_t>& negative,
                    std::vector<uint8_t>* out);

// Writes `count` as LCM writes an int32 (big-endian) at bytes [offset,
// offset + 4) of *payload (which has them).
void WriteCount(int offset, int32_t count, std::vector<uint8_t>* payload);

}  // namespace wbc::inject
