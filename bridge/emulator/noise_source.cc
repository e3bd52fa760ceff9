#include "bridge/emulator/noise_source.h"

#include <cmath>

namespace wbc::bridge::emulator {

double Quantize(double value, double step) noexcept {
  return step > 0.0 ? step * std::round(value / step) : value;
}

}  // namespace wbc::bridge::emulator
