#pragma once
// The time scalings that task_reference_t.profile names: the fraction s of a
// KIND_TRAJECTORY move done at the normalised time tau = (t - t0) / duration,
// and its first two derivatives in tau. One definition for both ends of the
// protocol: the daemon follows it (daemon/pose_trajectory.h), and a client
// that keeps its own copy of the reference (wbc-scenario's player) computes
// the same curve. Scalar and dependency-free so that any layer may include it.
//
//   kLinear        s = tau                            s' = 1               s'' = 0
//   kMinimumJerk   s = 10 tau^3 - 15 tau^4 + 6 tau^5   s' = 30 tau^2 (1 - tau)^2
//                                                     s'' = 60 tau (1 - tau) (1 - 2 tau)
//
// Minimum jerk (Flash and Hogan, 1985) starts and ends at rest (s' = s'' = 0
// at tau = 0 and 1); its peak rate is s' = 1.875 at tau = 0.5. tau outside
// [0, 1] is clamped (before the start: s = 0, after the end: s = 1; the
// derivatives are those of the clamped tau's polynomial, so the linear
// profile's s' is 1 at both ends).

#include <algorithm>
#include <cstdint>

#include "wbc/task_reference_t.hpp"

namespace wbc::lcmtypes {

enum class TrajectoryProfile : int8_t {
  kLinear = wbc::task_reference_t::PROFILE_LINEAR,
  kMinimumJerk = wbc::task_reference_t::PROFILE_MINIMUM_JERK,
};

// s(tau), ds/dtau, d2s/dtau2.
struct ProfileSample {
  double s = 0.0;
  double ds = 0.0;
  double dds = 0.0;
};

inline ProfileSample SampleProfile(TrajectoryProfile profile, double tau) {
  const double x = std::clamp(tau, 0.0, 1.0);
  switch (profile) {
    case TrajectoryProfile::kMinimumJerk: {
      const double y = 1.0 - x;
      return {x * x * x * (10.0 + x * (-15.0 + 6.0 * x)), 30.0 * x * x * y * y,
              60.0 * x * y * (1.0 - 2.0 * x)};
    }
    case TrajectoryProfile::kLinear:
      break;
  }
  return {x, 1.0, 0.0};
}

// The profile a message's `profile` field names; false (out untouched) for a
// value that is not one of the PROFILE_* constants.
inline bool ProfileFromMessage(int8_t value, TrajectoryProfile* out) {
  switch (value) {
    case wbc::task_reference_t::PROFILE_LINEAR:
      *out = TrajectoryProfile::kLinear;
      return true;
    case wbc::task_reference_t::PROFILE_MINIMUM_JERK:
      *out = TrajectoryProfile::kMinimumJerk;
      return true;
    default:
      return false;
  }
}

// The value of task_reference_t.profile for `profile`.
inline int8_t ProfileToMessage(TrajectoryProfile profile) { return static_cast<int8_t>(profile); }

// "linear", "minimum_jerk": the spelling of scenario files and messages.
inline const char* ProfileName(TrajectoryProfile profile) {
  switch (profile) {
    case TrajectoryProfile::kMinimumJerk: return "minimum_jerk";
    case TrajectoryProfile::kLinear: break;
  }
  return "linear";
}

}  // namespace wbc::lcmtypes
