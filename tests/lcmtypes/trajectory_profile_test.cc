// The time scalings of task_reference_t.profile: endpoints, derivatives
// against finite differences, the message values.

#include "lcmtypes/trajectory_profile.h"

#include <string>

#include <catch2/catch.hpp>

namespace wbc::lcmtypes {
namespace {

constexpr TrajectoryProfile kProfiles[] = {TrajectoryProfile::kLinear,
                                           TrajectoryProfile::kMinimumJerk};

TEST_CASE("each profile goes from 0 to 1, its derivatives those of s", "[lcmtypes]") {
  for (TrajectoryProfile profile : kProfiles) {
    INFO(ProfileName(profile));
    CHECK(SampleProfile(profile, 0.0).s == 0.0);
    CHECK(SampleProfile(profile, 1.0).s == 1.0);
    CHECK(SampleProfile(profile, 0.5).s == Approx(0.5).margin(1e-15));  // both symmetric
    const double h = 1e-6;
    for (double tau : {0.05, 0.2, 0.37, 0.5, 0.81, 0.95}) {
      const ProfileSample p = SampleProfile(profile, tau);
      const ProfileSample before = SampleProfile(profile, tau - h);
      const ProfileSample after = SampleProfile(profile, tau + h);
      CHECK(p.ds == Approx((after.s - before.s) / (2 * h)).margin(1e-8));
      CHECK(p.dds == Approx((after.ds - before.ds) / (2 * h)).margin(1e-6));
      CHECK(SampleProfile(profile, 1.0 - tau).s == Approx(1.0 - p.s).margin(1e-14));
    }
    // Clamped outside [0, 1].
    CHECK(SampleProfile(profile, -0.5).s == 0.0);
    CHECK(SampleProfile(profile, 1.5).s == 1.0);
  }
}

TEST_CASE("linear is constant-rate, minimum jerk starts and ends at rest", "[lcmtypes]") {
  const ProfileSample linear = SampleProfile(TrajectoryProfile::kLinear, 0.3);
  CHECK(linear.s == 0.3);
  CHECK(linear.ds == 1.0);
  CHECK(linear.dds == 0.0);
  CHECK(SampleProfile(TrajectoryProfile::kLinear, 1.0).ds == 1.0);
  for (double tau : {0.0, 1.0}) {
    const ProfileSample p = SampleProfile(TrajectoryProfile::kMinimumJerk, tau);
    CHECK(p.ds == 0.0);
    CHECK(p.dds == 0.0);
  }
  const ProfileSample mid = SampleProfile(TrajectoryProfile::kMinimumJerk, 0.5);
  CHECK(mid.ds == Approx(1.875));  // the peak rate
  CHECK(mid.dds == Approx(0.0).margin(1e-15));
  // s = 10 tau^3 - 15 tau^4 + 6 tau^5.
  const double t = 0.3;
  CHECK(SampleProfile(TrajectoryProfile::kMinimumJerk, t).s ==
        Approx(10 * t * t * t - 15 * t * t * t * t + 6 * t * t * t * t * t));
}

TEST_CASE("profiles to and from the message's profile field", "[lcmtypes]") {
  for (TrajectoryProfile profile : kProfiles) {
    TrajectoryProfile back = TrajectoryProfile::kLinear;
    CHECK(ProfileFromMessage(ProfileToMessage(profile), &back));
    CHECK(back == profile);
  }
  CHECK(ProfileToMessage(TrajectoryProfile::kLinear) == wbc::task_reference_t::PROFILE_LINEAR);
  CHECK(ProfileToMessage(TrajectoryProfile::kMinimumJerk) ==
        wbc::task_reference_t::PROFILE_MINIMUM_JERK);
  TrajectoryProfile untouched = TrajectoryProfile::kMinimumJerk;
  CHECK_FALSE(ProfileFromMessage(2, &untouched));
  CHECK_FALSE(ProfileFromMessage(-1, &untouched));
  CHECK(untouched == TrajectoryProfile::kMinimumJerk);
  CHECK(std::string(ProfileName(TrajectoryProfile::kLinear)) == "linear");
  CHECK(std::string(ProfileName(TrajectoryProfile::kMinimumJerk)) == "minimum_jerk");
}

}  // namespace
}  // namespace wbc::lcmtypes
