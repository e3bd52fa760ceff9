#include "inject/drop_decision.h"

namespace wbc::inject {
namespace {

std::mt19937_64 Generator(std::uint64_t seed, std::uint64_t stream) {
  std::seed_seq sequence{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                         static_cast<std::uint32_t>(stream),
                         static_cast<std::uint32_t>(stream >> 32)};
  return std::mt19937_64(sequence);
}

}  // namespace

DropDecision::DropDecision(double fraction, std::uint64_t seed, std::uint64_t stream)
    : fraction_(fraction), generator_(Generator(seed, stream)) {}

bool DropDecision::Drop() {
  // A uniform draw in [0, 1) from the top 53 bits (std::uniform_real_distribution
  // is not the same on every standard library).
  const double u = static_cast<double>(generator_() >> 11) * 0x1.0p-53;
  return u < fraction_;
}

}  // namespace wbc::inject
