// JointServo: one Advance is one control period of `substeps` physics steps,
// and the servo it runs at the default 2 kHz holds COMAN standing with leg gains that
// the explicit 1 ms PD cannot hold.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <catch2/catch.hpp>

#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "tests/support/bus_fixtures.h"

namespace wbc::sim {
namespace {

// Home posture hold for 1 s, leg pitch joints at kp 2000 / kd 40 and the
// rest at 1000 / 10; the largest applied |tau| of any joint after the first
// 0.2 s (the landing on the floor).
double PeakTorqueHoldingHome(int substeps) {
  const auto names = test::UrdfJointNames();
  SimScene scene(test::ScenePath(), names);
  JointServo servo(&scene, substeps);
  const int n = scene.num_joints();
  supervisor::JointReference ref;
  ref.Resize(n);
  for (int j = 0; j < n; ++j) {
    ref.q_ref[j] = scene.home_q()[j];
    const bool pitch = names[j].find("Sag") != std::string::npos &&
                       (names[j].find("Hip") != std::string::npos ||
                        names[j].find("Knee") != std::string::npos ||
                        names[j].find("Ank") != std::string::npos);
    ref.kp[j] = pitch ? 2000.0 : 1000.0 * scene.tau_max()[j] / 50.0;
    ref.kd[j] = pitch ? 40.0 : 10.0 * scene.tau_max()[j] / 50.0;
  }
  std::vector<double> tau(n);
  double peak = 0.0;
  for (int k = 0; k < 1000; ++k) {
    servo.Advance(ref);
    if (k < 200) continue;
    scene.ReadAppliedTorque(tau.data());
    for (double t : tau) peak = std::max(peak, std::abs(t));
  }
  return peak;
}

TEST_CASE("one Advance is one control period of substeps physics steps") {
  SimScene scene(test::ScenePath(), test::UrdfJointNames());
  const double period = scene.timestep_s();
  JointServo servo(&scene, 4);  // any count > 1
  CHECK(servo.period_s() == Approx(period));
  CHECK(scene.timestep_s() == Approx(period / 4));
  supervisor::JointReference ref;
  ref.Resize(scene.num_joints());
  const long long t0 = scene.time_us();
  for (int k = 0; k < 10; ++k) servo.Advance(ref);
  CHECK(scene.time_us() - t0 == std::llround(10 * period * 1e6));
}

TEST_CASE("Prepare before Advance gives the same motion, bit for bit") {
  const auto names = test::UrdfJointNames();
  SimScene plain(test::ScenePath(), names);
  SimScene prepared(test::ScenePath(), names);
  JointServo plain_servo(&plain, kDefaultServoSubsteps);
  JointServo prepared_servo(&prepared, kDefaultServoSubsteps);
  const int n = plain.num_joints();
  supervisor::JointReference ref;
  ref.Resize(n);
  for (int j = 0; j < n; ++j) {
    ref.q_ref[j] = plain.home_q()[j] + (j % 2 == 0 ? 0.05 : -0.05);  // a motion, not a rest
    ref.kp[j] = 1000.0 * plain.tau_max()[j] / 50.0;
    ref.kd[j] = 10.0 * plain.tau_max()[j] / 50.0;
  }
  std::vector<double> q_a(n), qd_a(n), q_b(n), qd_b(n);
  for (int k = 0; k < 300; ++k) {
    plain_servo.Advance(ref);
    prepared_servo.Prepare();
    prepared_servo.Prepare();  // a second one does nothing
    prepared_servo.Advance(ref);
  }
  plain.ReadJointState(q_a.data(), qd_a.data());
  prepared.ReadJointState(q_b.data(), qd_b.data());
  CHECK(plain.time_us() == prepared.time_us());
  CHECK(q_a == q_b);
  CHECK(qd_a == qd_b);
  CHECK(q_a != plain.home_q());
}

TEST_CASE("substeps below 1 are refused") {
  SimScene scene(test::ScenePath(), test::UrdfJointNames());
  CHECK_THROWS_AS(JointServo(&scene, 0), std::invalid_argument);
}

TEST_CASE("at the default substeps the stiff leg servos hold the robot, at 1 they chatter") {
  const double peak_default = PeakTorqueHoldingHome(kDefaultServoSubsteps);
  const double peak_1 = PeakTorqueHoldingHome(1);
  INFO("peak |tau| at " << kDefaultServoSubsteps << " substeps " << peak_default << " N m, at 1 substep " << peak_1 << " N m");
  CHECK(peak_default < 25.0);   // standing needs about 12 N m at the knees
  CHECK(peak_1 > 45.0);   // saturating at the 50 N m actuator limit
}

}  // namespace
}  // namespace wbc::sim
