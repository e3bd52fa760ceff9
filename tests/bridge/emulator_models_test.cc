// wbc-robot-emulator's network-free parts: seeded noise with its mean and
// spread, the encoders' quantisation, the link's delay queue and loss, and
// the servo reference with its watchdog.

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "bridge/emulator/impaired_link.h"
#include "bridge/emulator/noise_source.h"
#include "bridge/emulator/servo_reference.h"

namespace emulator = wbc::bridge::emulator;

TEST_CASE("seeded noise has the configured mean and standard deviation", "[bridge][emulator]") {
  emulator::NoiseSource noise(42);
  const emulator::NoiseSpec spec{0.2, -0.05};
  constexpr int kSamples = 100000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < kSamples; ++k) {
    const double e = noise.Apply(spec, 3.0) - 3.0;
    sum += e;
    sum2 += e * e;
  }
  const double mean = sum / kSamples;
  const double std = std::sqrt(sum2 / kSamples - mean * mean);
  // Within 5 standard errors: 0.2 / sqrt(1e5) = 6.3e-4 for the mean.
  CHECK(mean == Approx(-0.05).margin(5 * 0.2 / std::sqrt(kSamples)));
  CHECK(std == Approx(0.2).epsilon(0.02));
  // The same seed repeats; no noise and no bias is the value itself.
  emulator::NoiseSource a(7), b(7);
  CHECK(a.Apply(spec, 1.0) == b.Apply(spec, 1.0));
  CHECK(a.Apply(emulator::NoiseSpec{}, 1.25) == 1.25);
}

TEST_CASE("Quantize rounds to the nearest step of the encoder's resolution", "[bridge][emulator]") {
  const double step = 2.0 * M_PI / 65536.0;
  for (const double q : {0.0, 0.3, -1.234567, 2.5 * step, 3.49 * step}) {
    const double measured = emulator::Quantize(q, step);
    CHECK(std::abs(measured - q) <= 0.5 * step + 1e-15);
    CHECK(std::abs(measured / step - std::round(measured / step)) < 1e-9);
  }
  CHECK(emulator::Quantize(3.4 * step, step) == Approx(3 * step));
  CHECK(emulator::Quantize(0.123, 0.0) == 0.123);
}

TEST_CASE("the link releases datagrams in order, each after its delay", "[bridge][emulator]") {
  emulator::ImpairedLink link({0.5, 0.2, 0.0}, 3, 64, 8);
  std::vector<int64_t> sent_us;
  for (uint8_t k = 0; k < 40; ++k) {
    sent_us.push_back(1000 * k);
    REQUIRE(link.Push(1000 * k, &k, 1));
  }
  std::vector<uint8_t> order;
  std::vector<int64_t> delays;
  for (int64_t now = 0; now < 60000 && order.size() < 40; now += 10) {
    std::size_t size = 0;
    while (const uint8_t* data = link.Pop(now, &size)) {
      REQUIRE(size == 1);
      order.push_back(*data);
      delays.push_back(now - sent_us[*data]);
    }
  }
  REQUIRE(order.size() == 40);
  double mean = 0.0;
  for (std::size_t k = 0; k < order.size(); ++k) {
    CHECK(order[k] == k);
    CHECK(delays[k] >= 0);
    CHECK(delays[k] < 1500);  // 0.5 ms + 5 jitter standard deviations
    mean += static_cast<double>(delays[k]) / order.size();
  }
  CHECK(mean == Approx(500).margin(100));
  CHECK(link.next_release_us() == LLONG_MAX);
  // Nothing is due before its time.
  uint8_t byte = 9;
  REQUIRE(link.Push(100000, &byte, 1));
  std::size_t size = 0;
  CHECK(link.Pop(100000, &size) == nullptr);
  CHECK(link.next_release_us() > 100000);
}

TEST_CASE("the link loses the configured fraction, a full ring drops, bounded",
          "[bridge][emulator]") {
  emulator::ImpairedLink lossy({0.0, 0.0, 0.1}, 11, 4, 8);
  constexpr int kPackets = 20000;
  int passed = 0;
  std::size_t size = 0;
  for (int k = 0; k < kPackets; ++k) {
    const uint8_t byte = 1;
    if (lossy.Push(k, &byte, 1)) ++passed;
    while (lossy.Pop(k, &size) != nullptr) {
    }
  }
  // Binomial: standard deviation sqrt(n p (1 - p)) = 42 packets.
  CHECK(lossy.lost() == Approx(0.1 * kPackets).margin(5 * 42));
  CHECK(passed + lossy.lost() == kPackets);

  emulator::ImpairedLink slow({10.0, 0.0, 0.0}, 1, 4, 8);
  const uint8_t data[9] = {};
  for (int k = 0; k < 6; ++k) slow.Push(0, data, 1);
  CHECK(slow.queued() == 4);
  CHECK(slow.overflowed() == 2);
  CHECK_FALSE(slow.Push(0, data, 9));  // longer than a slot
  CHECK(slow.overflowed() == 3);
}

TEST_CASE("the servo reference goes on along qd_ref through a gap, not through the usual lag",
          "[bridge][emulator]") {
  emulator::ServoReference reference({0.0}, {50.0}, 100000);
  wbc::bridge::JointTargets targets;
  targets.Resize(1);
  targets.q_ref = {0.5};
  targets.qd_ref = {2.0};
  targets.kp = {100.0};
  targets.tau_limit = {40.0};
  REQUIRE(reference.Accept(targets, 1000));
  reference.Update(1000, 1000);  // fresh
  reference.Update(2000, 1000);  // one period old: the normal lag, held as sent
  CHECK(reference.reference().q_ref[0] == 0.5);
  const int last = 1 + emulator::ServoReference::kExtrapolatedPeriods;
  for (int k = 2; k <= last; ++k) reference.Update(1000 + 1000 * k, 1000);
  CHECK(reference.reference().q_ref[0] == Approx(0.5 + 2.0 * 0.001 * (last - 1)));
  reference.Update(1000 + 1000 * (last + 1), 1000);  // past the window: it stops there
  CHECK(reference.reference().q_ref[0] == Approx(0.5 + 2.0 * 0.001 * (last - 1)));
  CHECK(reference.reference().qd_ref[0] == 0.0);
  CHECK(reference.mode() == emulator::ServoMode::kTracking);
  REQUIRE(reference.Accept(targets, 20000));  // new targets: as sent again
  CHECK(reference.reference().q_ref[0] == 0.5);
  CHECK(reference.reference().qd_ref[0] == 2.0);
}

TEST_CASE("the servo reference: home hold, targets, then the watchdog's hold",
          "[bridge][emulator]") {
  emulator::ServoReference reference({0.1, -0.2}, {50.0, 5.0}, 100000);
  CHECK(reference.mode() == emulator::ServoMode::kStartupHold);
  CHECK(reference.reference().q_ref == std::vector<double>{0.1, -0.2});
  CHECK(reference.reference().kp == std::vector<double>{300.0, 20.0});
  CHECK(reference.reference().kd == std::vector<double>{5.0, 0.5});
  CHECK_FALSE(reference.Update(500000, 1000));  // startup never times out

  wbc::bridge::JointTargets targets;
  targets.Resize(2);
  targets.q_ref = {0.3, 0.4};
  targets.qd_ref = {1.0, -1.0};
  targets.tau_ff = {2.0, 3.0};
  targets.kp = {100.0, 10.0};
  targets.kd = {1.0, 0.1};
  targets.tau_limit = {40.0, 4.0};
  REQUIRE(reference.Accept(targets, 1000));
  CHECK(reference.mode() == emulator::ServoMode::kTracking);
  CHECK(reference.reference().tau_limit == targets.tau_limit);
  CHECK(reference.reference().qd_ref == targets.qd_ref);
  CHECK_FALSE(reference.Update(100999, 1000));
  CHECK(reference.Update(101000, 1000));
  CHECK(reference.mode() == emulator::ServoMode::kWatchdogHold);
  CHECK(reference.reference().q_ref == targets.q_ref);
  CHECK(reference.reference().qd_ref == std::vector<double>{0.0, 0.0});
  CHECK(reference.reference().tau_ff == std::vector<double>{0.0, 0.0});
  CHECK(reference.reference().kp == targets.kp);
  CHECK_FALSE(reference.Update(200000, 1000));  // said once per hold
  CHECK(reference.watchdog_holds() == 1);

  wbc::bridge::JointTargets bad = targets;
  bad.tau_limit[1] = 0.0;
  CHECK_FALSE(reference.Accept(bad, 300000));
  bad = targets;
  bad.kd[0] = -1.0;
  CHECK_FALSE(reference.Accept(bad, 300000));
  CHECK(reference.mode() == emulator::ServoMode::kWatchdogHold);
  REQUIRE(reference.Accept(targets, 300000));
  CHECK(reference.mode() == emulator::ServoMode::kTracking);
}
