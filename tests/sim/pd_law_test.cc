#include "sim/pd_law.h"

#include <catch2/catch.hpp>

#include <random>
#include <vector>

namespace wbc::sim {
namespace {

TEST_CASE("PD law: unsaturated torque is tau_ff + kp e + kd edot", "[sim][pd]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 8;
  supervisor::JointReference ref;
  ref.Resize(n);
  std::vector<double> q(n), qd(n), lo(n, -1e6), hi(n, 1e6), tau(n);
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 0; i < n; ++i) {
      ref.q_ref[i] = u(rng);
      ref.qd_ref[i] = u(rng);
      ref.tau_ff[i] = 10 * u(rng);
      ref.kp[i] = 100 * (1 + u(rng));
      ref.kd[i] = 5 * (1 + u(rng));
      q[i] = u(rng);
      qd[i] = u(rng);
    }
    ComputePdTorque(ref, q.data(), qd.data(), lo.data(), hi.data(), tau.data());
    for (int i = 0; i < n; ++i) {
      const double expected = ref.tau_ff[i] + ref.kp[i] * (ref.q_ref[i] - q[i]) +
                              ref.kd[i] * (ref.qd_ref[i] - qd[i]);
      REQUIRE(tau[i] == Approx(expected).margin(1e-12));
    }
  }
}

TEST_CASE("PD law: a reference's tau_limit bounds the torque inside the actuator's range",
          "[sim][pd]") {
  supervisor::JointReference ref;
  ref.Resize(3);
  ref.kp = {1000.0, 1000.0, 1000.0};
  ref.q_ref = {1.0, -1.0, 1.0};
  ref.tau_limit = {20.0, 20.0, 80.0};  // the third is wider than its actuator
  const std::vector<double> q(3, 0.0), qd(3, 0.0), lo(3, -50.0), hi(3, 50.0);
  std::vector<double> tau(3);
  ComputePdTorque(ref, q.data(), qd.data(), lo.data(), hi.data(), tau.data());
  CHECK(tau[0] == 20.0);
  CHECK(tau[1] == -20.0);
  CHECK(tau[2] == 50.0);
}

TEST_CASE("PD law: saturates at the actuator limits on both sides", "[sim][pd]") {
  supervisor::JointReference ref;
  ref.Resize(3);
  ref.kp = {300.0, 300.0, 20.0};
  ref.kd = {5.0, 5.0, 0.5};
  ref.q_ref = {1.0, -1.0, 0.01};
  const std::vector<double> q = {0.0, 0.0, 0.0}, qd = {0.0, 0.0, 0.0};
  const std::vector<double> lo = {-50.0, -50.0, -5.0}, hi = {50.0, 50.0, 5.0};
  std::vector<double> tau(3);
  ComputePdTorque(ref, q.data(), qd.data(), lo.data(), hi.data(), tau.data());
  CHECK(tau[0] == 50.0);            // 300 Nm requested
  CHECK(tau[1] == -50.0);           // -300 Nm requested
  CHECK(tau[2] == Approx(0.2));     // inside the 5 Nm limit: unchanged

  // A feed-forward alone beyond the limit saturates too.
  ref.kp = {0.0, 0.0, 0.0};
  ref.kd = {0.0, 0.0, 0.0};
  ref.tau_ff = {80.0, -7.0, -7.0};
  ComputePdTorque(ref, q.data(), qd.data(), lo.data(), hi.data(), tau.data());
  CHECK(tau[0] == 50.0);
  CHECK(tau[1] == -7.0);
  CHECK(tau[2] == -5.0);
}

TEST_CASE("PD law: damping opposes velocity when kp = 0", "[sim][pd]") {
  supervisor::JointReference ref;
  ref.Resize(2);
  ref.kd = {5.0, 0.5};
  const std::vector<double> q = {0.3, -0.2}, qd = {2.0, -4.0};
  const std::vector<double> lo = {-50.0, -5.0}, hi = {50.0, 5.0};
  std::vector<double> tau(2);
  ComputePdTorque(ref, q.data(), qd.data(), lo.data(), hi.data(), tau.data());
  CHECK(tau[0] == Approx(-10.0));
  CHECK(tau[1] == Approx(2.0));
}

}  // namespace
}  // namespace wbc::sim
