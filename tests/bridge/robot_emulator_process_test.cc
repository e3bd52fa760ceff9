// wbc-robot-emulator as a process, driven over 127.0.0.1 by the bridge's
// udp driver holding the measured position for 1 s, then quiet (the robot's
// watchdog holds): the frame rate, the robot still standing (the --truth
// CSV), the IMU upright, the weight on the F/T sensors; and its command
// line. Ports 7812-7813.

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <Eigen/Geometry>

#include "bridge/udp_driver.h"
#include "model/robot_description.h"
#include "sim/sim_scene.h"
#include "tests/support/program_run.h"

#ifndef WBC_ROBOT_EMULATOR_EXE
#error "WBC_ROBOT_EMULATOR_EXE must be the path of the wbc-robot-emulator executable"
#endif

namespace {

using namespace std::chrono_literals;

std::string SourcePath(const std::string& relative) {
  return std::string(WBC_SOURCE_DIR) + "/" + relative;
}

// The value of `key=` in the summary line, -1 if absent.
long long SummaryCount(const std::string& summary, const std::string& key) {
  const auto at = summary.find(" " + key + "=");
  return at == std::string::npos ? -1 : std::stoll(summary.substr(at + key.size() + 2));
}

// The base heights of the --truth CSV, in order.
std::vector<double> TruthHeights(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<double> z;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int column = 0; column < 4 && std::getline(row, cell, ','); ++column)
      if (column == 3) z.push_back(std::stod(cell));
  }
  return z;
}

}  // namespace

TEST_CASE("wbc-robot-emulator held by the udp driver, then by its watchdog: 1 frame per ms, "
          "standing, upright, its weight on the feet", "[bridge][emulator][process]") {
  wbc::bridge::RobotLayout layout;
  for (const auto& joint :
       wbc::model::LoadRobotDescription(SourcePath("model/coman/coman.urdf")).joints)
    layout.joint_names.push_back(joint.name);
  const wbc::sim::SimScene scene(SourcePath("mjcf/coman_scene.xml"), layout.joint_names);
  for (const auto& sensor : scene.force_torque_sensors()) layout.ft_frames.push_back(sensor.frame);
  layout.imu_frame = "imu_link";
  const int n = scene.num_joints();

  wbc::bridge::UdpDriver driver(layout, "127.0.0.1:7813", "127.0.0.1:7812");
  const wbc::test::TemporaryFile truth("robot_emulator_truth.csv", "");
  std::atomic<bool> done{false};
  wbc::test::ProgramRun run;
  std::thread emulator([&] {
    run = wbc::test::RunProgram({WBC_ROBOT_EMULATOR_EXE, "--duration", "1.5", "--listen",
                                 "127.0.0.1:7812", "--bridge=127.0.0.1:7813", "--truth",
                                 truth.path()},
                                20.0);
    done = true;
  });

  // Hold the first measured position with wbc-sim's default gains.
  wbc::bridge::JointTargets targets;
  targets.Resize(n);
  for (int i = 0; i < n; ++i) {
    const double effort = std::max(-scene.tau_min()[i], scene.tau_max()[i]);
    targets.kp[i] = effort > 10.0 ? 300.0 : 20.0;
    targets.kd[i] = effort > 10.0 ? 5.0 : 0.5;
    targets.tau_limit[i] = effort;
  }
  wbc::bridge::SensorFrame frame;
  frame.Resize(layout);
  // frames: the Reads that returned one (a slow reader finds two queued and
  // takes the newer); written: the targets sent.
  int64_t frames = 0, written = 0, first_time_us = -1, last_time_us = -1;
  std::chrono::steady_clock::time_point first_wall, last_wall;
  // The last 200 frames: F/T normal forces of the legs, the IMU's specific
  // force in the world.
  std::vector<double> leg_force_z;
  std::vector<Eigen::Vector3d> imu_world_acceleration;
  while (!done) {
    if (!driver.Read(&frame, 50ms)) continue;
    const auto now = std::chrono::steady_clock::now();
    if (frames++ == 0) {
      targets.q_ref = frame.q;
      first_time_us = frame.robot_time_us;
      first_wall = now;
    }
    last_time_us = frame.robot_time_us;
    last_wall = now;
    // After 1 s of robot time the bridge goes quiet: the robot's watchdog holds.
    if (frame.robot_time_us - first_time_us < 1000000) {
      driver.Write(targets);
      ++written;
    }
    double force_z = 0.0;
    for (std::size_t k = 0; k < layout.ft_frames.size(); ++k)
      if (layout.ft_frames[k].find("leg") != std::string::npos) force_z += frame.ft[6 * k + 2];
    const Eigen::Quaterniond R(frame.imu_orientation[0], frame.imu_orientation[1],
                               frame.imu_orientation[2], frame.imu_orientation[3]);
    leg_force_z.push_back(force_z);
    imu_world_acceleration.push_back(R * Eigen::Map<const Eigen::Vector3d>(
                                             frame.imu_linear_acceleration));
    if (leg_force_z.size() > 200) {
      leg_force_z.erase(leg_force_z.begin());
      imu_world_acceleration.erase(imu_world_acceleration.begin());
    }
  }
  emulator.join();
  INFO("emulator stdout: " << run.out << "\nstderr: " << run.err);
  REQUIRE_FALSE(run.timed_out);
  CHECK(run.exit_code == 0);
  CHECK(SummaryCount(run.out, "periods") == 1500);
  // Every target sent arrived (no loss configured): applied, or superseded by
  // a newer one within the same period.
  CHECK(written >= 500);  // a loaded machine slows the reader, not the robot
  CHECK(SummaryCount(run.out, "targets") + SummaryCount(run.out, "superseded") == written);
  CHECK(SummaryCount(run.out, "rejected") == 0);
  CHECK(SummaryCount(run.out, "watchdog_holds") == 1);
  CHECK_THAT(run.err, Catch::Contains("no valid targets for 100 ms") &&
                          Catch::Contains("holding the last q_ref"));
  CHECK(SummaryCount(run.out, "sensors_sent") >= 1499);

  // About one frame per millisecond, of robot time and of wall time.
  const auto stats = driver.link_stats();
  INFO("frames " << frames << ", lost " << stats.frames_lost << ", rejected "
                 << stats.frames_rejected << ", latency " << stats.latency_ms << " ms (max "
                 << stats.max_latency_ms << ")");
  CHECK(frames >= 750);
  CHECK(stats.frames_received >= 1490);  // every period sent one
  CHECK(stats.frames_lost == 0);
  CHECK(stats.frames_rejected == 0);
  const double robot_ms = (last_time_us - first_time_us) * 1e-3;
  const double wall_ms = std::chrono::duration<double, std::milli>(last_wall - first_wall).count();
  WARN(stats.frames_received << " frames received over " << wall_ms << " ms of wall time ("
              << stats.frames_received / wall_ms << " per ms; " << frames
              << " reads returned one), lost " << stats.frames_lost << ", round trip " << stats.latency_ms
              << " ms (max " << stats.max_latency_ms << ")");
  CHECK(robot_ms == Approx(1499.0).margin(5.0));
  CHECK(wall_ms == Approx(robot_ms).epsilon(0.1));
  CHECK(stats.latency_ms > 0.0);
  CHECK(stats.max_latency_ms < 50.0);

  // Still standing: the base height stays within 3 cm of its start.
  const std::vector<double> z = TruthHeights(truth.path());
  REQUIRE(z.size() == 1500);
  double drift = 0.0;
  for (const double h : z) drift = std::max(drift, std::abs(h - z.front()));
  WARN("base height " << z.front() << " m, largest drift " << drift * 1000.0 << " mm");
  CHECK(drift < 0.03);

  // Upright and still: the IMU's specific force is +g, up.
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  for (const auto& a : imu_world_acceleration) acceleration += a / imu_world_acceleration.size();
  WARN("IMU specific force in the world " << acceleration.transpose());
  CHECK(acceleration.z() == Approx(9.81).margin(0.3));
  CHECK(acceleration.head<2>().norm() < 0.5);

  // The legs' sensors carry the weight above them: the whole robot's but
  // what hangs below the sensors (their distal masses).
  double distal = 0.0, force = 0.0;
  for (const auto& sensor : scene.force_torque_sensors())
    if (sensor.frame.find("leg") != std::string::npos) distal += sensor.distal_mass;
  for (const double f : leg_force_z) force += f / leg_force_z.size();
  const double weight = (scene.total_mass() - distal) * 9.81;
  WARN("leg F/T normal forces " << force << " N for " << weight << " N above the sensors ("
                                << scene.total_mass() * 9.81 << " N in all)");
  CHECK(force == Approx(weight).epsilon(0.05));
}

TEST_CASE("wbc-robot-emulator --help exits 0, bad options and files exit 2",
          "[bridge][emulator][process]") {
  const auto help = wbc::test::RunProgram({WBC_ROBOT_EMULATOR_EXE, "--help"}, 20.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("--latency-ms") && Catch::Contains("Exit status:") &&
                           Catch::Contains("<data> is "));
  wbc::test::CheckUsageErrors(WBC_ROBOT_EMULATOR_EXE,
                              {{{"--no-such-option"}, "unknown option '--no-such-option'"},
                               {{"--loss", "1.5"}, "--loss"},
                               {{"--jitter-ms=-1"}, "--jitter-ms"},
                               {{"--encoder-bits", "3.5"}, "--encoder-bits"},
                               {{"--ideal=1"}, "--ideal: takes no value"},
                               {{"--duration"}, "--duration: expects a value"}},
                              true);
  wbc::test::CheckUsageErrors(WBC_ROBOT_EMULATOR_EXE,
                              {{{"--listen", "localhost"}, "bad UDP address 'localhost'"},
                               {{"--bridge", "127.0.0.1:0"}, "port"},
                               {{"--imu-frame", "torso"}, "torso_quat"},
                               {{"--urdf", "/no/such.urdf"}, "/no/such.urdf"}},
                              false);
}
