#include "inject/garbage_payloads.h"

namespace wbc::inject {

GarbageKind Garbage(FuzzRandom& r, const std::vector<uint8_t>& valid,
                    const std::vector<uint8_t>& other, const std::vector<uint8_t>& negative,
                    std::vector<uint8_t>* out) {
  auto kind = static_cast<GarbageKind>(r.Int(0, kNumGarbageKinds - 1));
  if (kind == GarbageKind::kNegativeCount && negative.empty()) kind = GarbageKind::kFlipped;
  switch (kind) {
    case GarbageKind::kRandomBytes:
      out->resize(static_cast<std::size_t>(r.Int(0, 600)));
      for (uint8_t& b : *out) b = static_cast<uint8_t>(r.Bits());
      break;
    case GarbageKind::kTruncated:
      out->assign(valid.begin(),
                  valid.begin() + r.Int(0, static_cast<int64_t>(valid.size()) - 1));
      break;
    case GarbageKind::kFlipped:
      *out = valid;
      for (int64_t k = r.Int(1, 8); k > 0; --k)
        (*out)[static_cast<std::size_t>(r.Int(0, static_cast<int64_t>(out->size()) - 1))] ^=
            static_cast<uint8_t>(1u << r.Int(0, 7));
      break;
    case GarbageKind::kTrailing:
      *out = valid;
      for (int64_t k = r.Int(1, 64); k > 0; --k) out->push_back(static_cast<uint8_t>(r.Bits()));
      break;
    case GarbageKind::kOtherType: *out = other; break;
    case GarbageKind::kNegativeCount: *out = negative; break;
  }
  return kind;
}

void WriteCount(int offset, int32_t count, std::vector<uint8_t>* payload) {
  const auto bits = static_cast<uint32_t>(count);
  for (int i = 0; i < 4; ++i)
    (*payload)[static_cast<std::size_t>(offset + i)] = static_cast<uint8_t>(bits >> (24 - 8 * i));
}

}  // namespace wbc::inject
