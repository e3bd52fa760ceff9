// The udp driver over real sockets on 127.0.0.1, a test socket playing the
// robot: newest-wins, seq gaps, a corrupt datagram, the round trip from the
// echo, the errors of opening. Ports 7802-7811, two per test case.

#include <catch2/catch.hpp>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "bridge/driver_registry.h"
#include "bridge/udp_driver.h"
#include "bridge/udp_protocol.h"
#include "bridge/udp_socket.h"

namespace {

using namespace std::chrono_literals;
using wbc::bridge::PacketInfo;
using wbc::bridge::RobotLayout;
using wbc::bridge::SensorFrame;

RobotLayout TestLayout() {
  RobotLayout layout;
  layout.joint_names = {"hip", "knee"};
  layout.ft_frames = {"l_leg_ft"};
  layout.imu_frame = "imu_link";
  return layout;
}

// The robot's end: a socket on robot_port sending sensors to the driver's port.
struct FakeRobot {
  FakeRobot(int robot_port, int driver_port)
      : socket(wbc::bridge::ParseUdpAddress("127.0.0.1:" + std::to_string(robot_port))),
        driver(wbc::bridge::ParseUdpAddress("127.0.0.1:" + std::to_string(driver_port))) {
    frame.Resize(layout);
  }
  // Sends a sensors packet whose q[0] is its seq (to tell them apart).
  void Send(uint32_t seq, PacketInfo info = {}) {
    info.seq = seq;
    info.time_us = 1000 * seq;
    frame.q[0] = seq;
    wbc::bridge::EncodeSensors(frame, id, info, &packet);
    REQUIRE(socket.SendTo(driver, packet.data(), packet.size()));
  }
  RobotLayout layout = TestLayout();
  uint32_t id = wbc::bridge::LayoutId(layout);
  wbc::bridge::UdpSocket socket;
  wbc::bridge::UdpAddress driver;
  SensorFrame frame;
  std::vector<uint8_t> packet;
};

wbc::bridge::UdpDriver OpenDriver(int robot_port, int driver_port) {
  return wbc::bridge::UdpDriver(TestLayout(), "127.0.0.1:" + std::to_string(driver_port),
                                "127.0.0.1:" + std::to_string(robot_port));
}

}  // namespace

TEST_CASE("udp driver: the newest frame of a burst wins, gaps are lost, older ones stale",
          "[bridge][udp_driver]") {
  auto driver = OpenDriver(7802, 7803);
  FakeRobot robot(7802, 7803);
  for (const uint32_t seq : {1u, 2u, 5u, 3u}) robot.Send(seq);
  std::this_thread::sleep_for(20ms);  // all four queued
  SensorFrame frame;
  frame.Resize(driver.layout());
  REQUIRE(driver.Read(&frame, 100ms));
  CHECK(frame.seq == 5);
  CHECK(frame.q[0] == 5.0);
  CHECK(frame.robot_time_us == 5000);
  auto stats = driver.link_stats();
  CHECK(stats.frames_received == 3);  // 1, 2, 5
  CHECK(stats.frames_lost == 2);      // 3 and 4 skipped by 5
  CHECK(stats.frames_rejected == 1);  // 3, after 5
  CHECK(driver.stale() == 1);
  robot.Send(6);
  REQUIRE(driver.Read(&frame, 100ms));
  CHECK(frame.seq == 6);
  CHECK(driver.link_stats().frames_lost == 2);
}

TEST_CASE("udp driver: a corrupt datagram is rejected and counted, Read times out",
          "[bridge][udp_driver]") {
  auto driver = OpenDriver(7804, 7805);
  FakeRobot robot(7804, 7805);
  robot.Send(1);
  SensorFrame frame;
  frame.Resize(driver.layout());
  REQUIRE(driver.Read(&frame, 100ms));
  robot.packet[40] ^= 0x04;
  REQUIRE(robot.socket.SendTo(robot.driver, robot.packet.data(), robot.packet.size()));
  const uint8_t junk[3] = {1, 2, 3};
  REQUIRE(robot.socket.SendTo(robot.driver, junk, sizeof junk));
  const auto start = std::chrono::steady_clock::now();
  CHECK_FALSE(driver.Read(&frame, 30ms));
  const auto waited = std::chrono::steady_clock::now() - start;
  CHECK(waited >= 25ms);
  CHECK(waited < 500ms);
  CHECK(frame.seq == 1);
  CHECK(driver.rejects().count(wbc::bridge::DecodeResult::kBadCrc) == 1);
  CHECK(driver.rejects().count(wbc::bridge::DecodeResult::kTooShort) == 1);
  CHECK(driver.link_stats().frames_rejected == 2);
  CHECK(driver.link_stats().frames_received == 1);
}

TEST_CASE("udp driver: targets go out with seq +1, the echo gives the round trip once",
          "[bridge][udp_driver]") {
  auto driver = OpenDriver(7806, 7807);
  FakeRobot robot(7806, 7807);
  wbc::bridge::JointTargets targets;
  targets.Resize(2);
  targets.q_ref = {0.5, -0.5};
  std::vector<uint8_t> buffer(wbc::bridge::TargetsPacketBytes(2));
  wbc::bridge::JointTargets received;
  received.Resize(2);
  PacketInfo info;
  for (uint32_t seq = 1; seq <= 2; ++seq) {
    driver.Write(targets);
    REQUIRE(robot.socket.WaitReadable(100ms));
    const long size = robot.socket.Receive(buffer.data(), buffer.size());
    REQUIRE(wbc::bridge::DecodeTargets(buffer.data(), static_cast<std::size_t>(size), robot.id,
                                       &received, &info) == wbc::bridge::DecodeResult::kOk);
    CHECK(info.seq == seq);
  }
  CHECK(received.q_ref == targets.q_ref);
  CHECK(driver.link_stats().targets_sent == 2);

  std::this_thread::sleep_for(5ms);  // a round trip of at least 5 ms
  robot.Send(1, PacketInfo{0, 0, info.seq, info.time_us});
  SensorFrame frame;
  frame.Resize(driver.layout());
  REQUIRE(driver.Read(&frame, 100ms));
  const double latency = driver.link_stats().latency_ms;
  CHECK(latency >= 5.0);
  CHECK(latency < 500.0);
  // The same echo again is not measured again.
  std::this_thread::sleep_for(20ms);
  robot.Send(2, PacketInfo{0, 0, info.seq, info.time_us});
  REQUIRE(driver.Read(&frame, 100ms));
  CHECK(driver.link_stats().latency_ms == latency);
  CHECK(driver.link_stats().max_latency_ms == latency);
}

TEST_CASE("udp driver: a bad or busy address throws naming it, the registry knows udp",
          "[bridge][udp_driver]") {
  const RobotLayout layout = TestLayout();
  CHECK_THROWS_WITH(wbc::bridge::UdpDriver(layout, "127.0.0.1", "127.0.0.1:7808"),
                    Catch::Contains("'127.0.0.1'") && Catch::Contains("HOST:PORT"));
  CHECK_THROWS_WITH(wbc::bridge::UdpDriver(layout, "127.0.0.1:99999", "127.0.0.1:7808"),
                    Catch::Contains("port"));
  CHECK_THROWS_WITH(wbc::bridge::UdpDriver(layout, "no.such.host.invalid:7809", "127.0.0.1:7808"),
                    Catch::Contains("no.such.host.invalid"));
  wbc::bridge::DriverOptions options;
  options.layout = layout;
  options.local_address = "127.0.0.1:7809";
  options.robot_address = "127.0.0.1:7808";
  const auto driver = wbc::bridge::MakeDriver("udp", options);
  CHECK(driver->layout().joint_names == layout.joint_names);
  CHECK_THROWS_WITH(wbc::bridge::MakeDriver("udp", options),
                    Catch::Contains("127.0.0.1:7809") && Catch::Contains("in use"));
  CHECK_THROWS_WITH(wbc::bridge::MakeDriver("ethercat", options),
                    Catch::Contains("'ethercat'") && Catch::Contains("known: udp"));
}
