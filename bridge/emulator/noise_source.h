#pragma once
// The emulator's random numbers: Gaussian sensor noise with a bias, and
// coin flips for packet loss, from one seeded generator, so that a run
// repeats with the same --seed. Also the encoders' quantisation.

#include <cstdint>
#include <random>

namespace wbc::bridge::emulator {

// A sensor channel's error: measured = true + bias + std * N(0, 1), in the
// channel's unit.
struct NoiseSpec {
  double std = 0.0;   // >= 0
  double bias = 0.0;
};

class NoiseSource {
 public:
  explicit NoiseSource(uint64_t seed) : rng_(seed) {}

  // value with spec's bias and a fresh Gaussian sample of its noise.
  double Apply(const NoiseSpec& spec, double value) noexcept {
    return value + spec.bias + (spec.std > 0.0 ? spec.std * normal_(rng_) : 0.0);
  }
  // A standard normal sample.
  double Normal() noexcept { return normal_(rng_); }
  // True with the given probability (in [0, 1]).
  bool Chance(double probability) noexcept {
    return probability > 0.0 && uniform_(rng_) < probability;
  }

 private:
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

// value rounded to the nearest multiple of step (an encoder's resolution);
// value itself for step 0.
double Quantize(double value, double step) noexcept;

}  // namespace wbc::bridge::emulator
