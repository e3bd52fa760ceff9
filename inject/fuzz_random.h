#pragma once
// The fuzzer's one source of randomness: a seeded generator with the draws
// the message generators share (hostile numbers, ids, names), so that one
// --seed and the same messages heard give the same messages sent. The
// distributions are written here on top of the 64-bit engine, not taken
// from <random>, whose distributions differ between standard libraries.

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace wbc::inject {

class FuzzRandom {
 public:
  explicit FuzzRandom(uint64_t seed) : engine_(seed) {}

  uint64_t Bits() { return engine_(); }
  // Uniform in [lo, hi] (lo <= hi).
  int64_t Int(int64_t lo, int64_t hi);
  // Uniform in [lo, hi).
  double Uniform(double lo, double hi);
  bool Chance(double p) { return Uniform(0.0, 1.0) < p; }

  // A number no receiver should take: NaN, +-inf, +-huge (1e300), the
  // largest double, a denormal, -0.
  double Hostile();
  // Mostly uniform in [-scale, scale]; with probability p_hostile Hostile().
  double Value(double scale, double p_hostile = 0.1);
  // Any 64-bit id but 0 (the messages' "none").
  int64_t Id();
  // A utime or seq of any size: small, negative, near the int64 limits.
  int64_t Counter();

  // One of `real` (when not empty) or, with probability p_invented or when
  // `real` is empty, an invented name (letters, digits, sometimes empty or
  // 300 characters long).
  std::string Name(const std::vector<std::string>& real, double p_invented = 0.3);

  template <class T>
  const T& Pick(const std::vector<T>& items) {
    return items[static_cast<std::size_t>(Int(0, static_cast<int64_t>(items.size()) - 1))];
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace wbc::inject
