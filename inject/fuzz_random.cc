#include "inject/fuzz_random.h"

#include <cmath>
#include <limits>

namespace wbc::inject {

int64_t FuzzRandom::Int(int64_t lo, int64_t hi) {
  const uint64_t span = static_cast<uint64_t>(hi) - static_cast<uint64_t>(lo) + 1;
  if (span == 0) return static_cast<int64_t>(Bits());  // the whole int64 range
  return static_cast<int64_t>(static_cast<uint64_t>(lo) + Bits() % span);
}

double FuzzRandom::Uniform(double lo, double hi) {
  const double unit = static_cast<double>(Bits() >> 11) * 0x1.0p-53;  // [0, 1)
  return lo + (hi - lo) * unit;
}

double FuzzRandom::Hostile() {
  using limits = std::numeric_limits<double>;
  switch (Int(0, 7)) {
    case 0: return limits::quiet_NaN();
    case 1: return limits::infinity();
    case 2: return -limits::infinity();
    case 3: return 1e300;
    case 4: return -1e300;
    case 5: return limits::max();
    case 6: return limits::denorm_min();
    default: return -0.0;
  }
}

double FuzzRandom::Value(double scale, double p_hostile) {
  if (Chance(p_hostile)) return Hostile();
  return Uniform(-scale, scale);
}

int64_t FuzzRandom::Id() {
  int64_t id = 0;
  while (id == 0) id = static_cast<int64_t>(Bits());
  return id;
}

int64_t FuzzRandom::Counter() {
  switch (Int(0, 4)) {
    case 0: return Int(0, 1000);
    case 1: return -Int(1, 1000000);
    case 2: return std::numeric_limits<int64_t>::max() - Int(0, 10);
    case 3: return std::numeric_limits<int64_t>::min() + Int(0, 10);
    default: return Int(0, int64_t{1} << 40);
  }
}

std::string FuzzRandom::Name(const std::vector<std::string>& real, double p_invented) {
  if (!real.empty() && !Chance(p_invented)) return Pick(real);
  static const char kLetters[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_";
  const int64_t length = Chance(0.05) ? 300 : Int(0, 16);
  std::string name;
  for (int64_t i = 0; i < length; ++i) name += kLetters[Int(0, sizeof(kLetters) - 2)];
  return name;
}

}  // namespace wbc::inject
