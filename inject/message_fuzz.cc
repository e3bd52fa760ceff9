#include "inject/message_fuzz.h"

#include <limits>
#include <utility>

namespace wbc::inject {

int32_t JointCount(FuzzRandom& r, const WireNames& names) {
  if (!names.joints.empty() && r.Chance(0.7)) return static_cast<int32_t>(names.joints.size());
  return static_cast<int32_t>(r.Int(0, 40));
}

std::vector<std::string> JointNames(FuzzRandom& r, const WireNames& names, int32_t n) {
  std::vector<std::string> out;
  const bool in_order = r.Chance(0.6);
  for (int32_t i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (in_order && k < names.joints.size()) out.push_back(names.joints[k]);
    else out.push_back(r.Name(names.joints));
  }
  if (!in_order && n > 1) std::swap(out[0], out[static_cast<std::size_t>(r.Int(1, n - 1))]);
  return out;
}

std::vector<double> Values(FuzzRandom& r, int32_t n, double scale) {
  std::vector<double> out;
  for (int32_t i = 0; i < n; ++i) out.push_back(r.Value(scale));
  return out;
}

double GrossFactor(FuzzRandom& r) {
  switch (r.Int(0, 5)) {
    case 0: return 0.0;
    case 1: return -1.0;
    case 2: return 10.0;
    case 3: return 1000.0;
    case 4: return 1e9;
    default: return r.Hostile();
  }
}

int64_t UtimeLeap(FuzzRandom& r) {
  if (r.Chance(0.2)) return -r.Int(int64_t{1} << 30, int64_t{1} << 50);
  const int64_t leap = r.Int(200000, 100000000);
  return r.Chance(0.5) ? leap : -leap;
}

int64_t SeqBump(FuzzRandom& r, int64_t seq) {
  switch (r.Int(0, 3)) {
    case 0: return WrapAdd(seq, -r.Int(1, 10));
    case 1: return WrapAdd(seq, r.Int(2, 1000000));
    case 2: return 0;
    default: return std::numeric_limits<int64_t>::max();
  }
}

void NudgeScale(FuzzRandom& r, double fraction, std::vector<double>* values) {
  for (double& v : *values) v *= 1.0 + r.Uniform(-fraction, fraction);
}

void NudgeShift(FuzzRandom& r, double absolute, std::vector<double>* values) {
  for (double& v : *values) v += r.Uniform(-absolute, absolute);
}


}  // namespace wbc::inject
