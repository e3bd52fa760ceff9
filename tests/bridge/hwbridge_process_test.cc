// wbc-hwbridge as a process, with wbc-robot-emulator below it and real wbcd
// daemons above it over LCM: one owner (a second daemon's commands are
// rejected and the robot does not notice), the daemon killed (the robot
// stands on the supervisor's hold for 10 s), restarted (it takes over
// without a jump), and an e-stop (damping, latched). The emulator's ground
// truth (--truth) says where the robot really is. Ports: LCM 7775, UDP
// 7820-7821; the --key case LCM 7778, UDP 7826-7827; the usage case UDP 7828. Bounded: every wait has a deadline, the children are killed.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/bus_fixtures.h"
#include "tests/support/child.h"
#include "tests/support/key_file.h"
#include "tests/support/program_run.h"

namespace {

using wbc::test::Child;
using Clock = std::chrono::steady_clock;
using S = wbc::supervisor_status_t;

const std::string kUrl = "udpm://239.255.76.67:7775?ttl=0";

std::string LogBase(const std::string& name) {
  return std::string(WBC_BINARY_DIR) + "/tests/bridge/hwbridge_" + name;
}

// What the test hears on the bus.
struct Listener {
  S supervisor{};
  bool have_supervisor = false;
  wbc::bridge_status_t bridge{};
  bool have_bridge = false;
  double max_joint_speed = 0.0;  // since reset to 0 by the test, rad/s
  std::string fastest_joint;
  void OnSupervisor(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &supervisor) ==
        wbc::lcmtypes::DecodeStatus::kOk)
      have_supervisor = true;
  }
  void OnBridge(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &bridge) ==
        wbc::lcmtypes::DecodeStatus::kOk)
      have_bridge = true;
  }
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t state;
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &state) !=
        wbc::lcmtypes::DecodeStatus::kOk)
      return;
    for (int j = 0; j < state.num_joints; ++j) {
      if (std::abs(state.qd[j]) <= max_joint_speed) continue;
      max_joint_speed = std::abs(state.qd[j]);
      fastest_joint = state.joint_name[j];
    }
  }
};

// Handles LCM for `seconds`, or until done() (then true).
template <class Done>
bool PumpFor(lcm::LCM& lcm, double seconds, Done done) {
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    lcm.handleTimeout(10);
    if (done()) return true;
  }
  return done();
}

// The emulator's ground-truth base height at its last whole row, m (0 if
// there is none). Rows: time_us, x, y, z, then 7 more fields.
double LastTrueBaseHeight(const std::string& truth_csv) {
  std::ifstream in(truth_csv);
  std::string line;
  double z = 0.0;
  while (std::getline(in, line)) {
    if (line.empty() || !std::isdigit(static_cast<unsigned char>(line[0])) ||
        std::count(line.begin(), line.end(), ',') != 10)
      continue;
    std::stringstream row(line);
    std::string field;
    for (int column = 0; column < 4; ++column) std::getline(row, field, ',');
    z = std::stod(field);
  }
  return z;
}

std::vector<std::string> Daemon() {
  return {WBCD_EXE, "--stack", std::string(WBC_SOURCE_DIR) + "/controllers/config/coman_squat.yaml",
          "--lcm-url", kUrl};
}

TEST_CASE("wbc-hwbridge: one owner, the daemon killed and restarted, an e-stop",
          "[bridge][process]") {
  lcm::LCM lcm(kUrl);
  REQUIRE(lcm.good());
  Listener bus;
  lcm.subscribe("WBC_SUPERVISOR", &Listener::OnSupervisor, &bus);
  lcm.subscribe("WBC_BRIDGE", &Listener::OnBridge, &bus);
  lcm.subscribe("WBC_STATE", &Listener::OnState, &bus);
  const std::string truth = LogBase("truth.csv");
  Child robot({WBC_ROBOT_EMULATOR_EXE, "--listen", "127.0.0.1:7820", "--bridge", "127.0.0.1:7821",
               "--duration", "60", "--truth", truth},
              LogBase("robot"));
  Child bridge({WBC_HWBRIDGE_EXE, "--lcm-url", kUrl, "--listen", "127.0.0.1:7821", "--robot",
                "127.0.0.1:7820", "--duration", "60"},
               LogBase("bridge"));
  REQUIRE(robot.started());
  REQUIRE(bridge.started());
  Child first(Daemon(), LogBase("daemon_first"));
  INFO("bridge stderr: " << bridge.Err());
  REQUIRE(PumpFor(lcm, 20.0, [&] {
    return bus.have_supervisor && bus.supervisor.mode == S::MODE_TRACK && bus.have_bridge;
  }));
  const double standing = LastTrueBaseHeight(truth);
  CHECK(standing > 0.4);
  CHECK(bus.bridge.link_up == 1);
  CHECK(bus.bridge.feet_in_contact == 2);

  // A joint speed the daemon's own motion stays below (its stack limits
  // joint speeds to 0.6 rad/s; the servos overshoot a little), far below a
  // jump's (a 0.01 rad step in a 1 ms period is 10 rad/s).
  constexpr double kNoJump = 1.0;
  SECTION("a second daemon's commands are rejected and the robot does not notice") {
    // The robot as the first daemon moves it alone (its arms going back to
    // the stack's posture), then with a second daemon on the bus.
    PumpFor(lcm, 1.0, [] { return false; });
    bus.max_joint_speed = 0.0;
    PumpFor(lcm, 1.0, [] { return false; });
    const double alone = bus.max_joint_speed;
    Child second(Daemon(), LogBase("daemon_second"));
    bus.max_joint_speed = 0.0;
    PumpFor(lcm, 3.0, [] { return false; });
    INFO("fastest joint with two daemons: " << bus.fastest_joint << ", alone " << alone << " rad/s");
    CHECK(bus.supervisor.foreign > 100);
    CHECK(bus.supervisor.mode == S::MODE_TRACK);
    CHECK(bus.max_joint_speed < std::max(alone, 0.2));
    CHECK(std::abs(LastTrueBaseHeight(truth) - standing) < 0.01);
  }
  SECTION("the daemon killed: the robot stands for 10 s; restarted: no jump") {
    first.Signal(SIGKILL);
    REQUIRE(PumpFor(lcm, 2.0, [&] { return bus.supervisor.mode == S::MODE_EXPIRED_HOLD; }));
    PumpFor(lcm, 10.0, [] { return false; });
    CHECK(bus.supervisor.mode == S::MODE_EXPIRED_HOLD);
    CHECK(LastTrueBaseHeight(truth) > 0.95 * standing);
    Child again(Daemon(), LogBase("daemon_again"));
    bus.max_joint_speed = 0.0;
    REQUIRE(PumpFor(lcm, 20.0, [&] { return bus.supervisor.mode == S::MODE_TRACK; }));
    PumpFor(lcm, 1.0, [] { return false; });
    INFO("fastest joint after the restart: " << bus.fastest_joint);
    CHECK(bus.max_joint_speed < kNoJump);
    CHECK(std::abs(LastTrueBaseHeight(truth) - standing) < 0.01);
  }
  SECTION("an e-stop damps and stays latched while the daemon keeps commanding") {
    const int rc = std::system((std::string(WBC_ESTOP_EXE) + " --lcm-url '" + kUrl +
                                "' --reason 'bridge process test' > /dev/null")
                                   .c_str());
    CHECK(rc == 0);
    REQUIRE(PumpFor(lcm, 2.0, [&] { return bus.supervisor.mode == S::MODE_ESTOP; }));
    const int64_t ignored = bus.supervisor.ignored;
    PumpFor(lcm, 0.3, [] { return false; });
    CHECK(bus.supervisor.mode == S::MODE_ESTOP);  // or fallen, once damped down: never tracking
    CHECK(bus.supervisor.ignored > ignored);
    CHECK(bus.supervisor.estops == 1);
  }
  bridge.Signal(SIGTERM);
  REQUIRE(bridge.WaitFor(10.0));
  CHECK(bridge.exit_code() == 0);
  CHECK(bridge.Out().find("wbc-hwbridge: robot_time=") != std::string::npos);
}

TEST_CASE("wbc-hwbridge --key: a spoofed command without the key is refused, the daemon drives",
          "[bridge][process]") {
  const wbc::test::KeyFile key("hwbridge_process.key", wbc::test::RawKey(5));
  const std::string url = "udpm://239.255.76.67:7778?ttl=0";  // its own ports
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Listener bus;
  lcm.subscribe("WBC_SUPERVISOR", &Listener::OnSupervisor, &bus);
  Child robot({WBC_ROBOT_EMULATOR_EXE, "--listen", "127.0.0.1:7826", "--bridge", "127.0.0.1:7827",
               "--duration", "30"},
              LogBase("key_robot"));
  Child bridge({WBC_HWBRIDGE_EXE, "--lcm-url", url, "--listen", "127.0.0.1:7827", "--robot",
                "127.0.0.1:7826", "--duration", "30", "--key", key.path()},
               LogBase("key_bridge"));
  std::vector<std::string> daemon = Daemon();
  daemon[4] = url;  // --lcm-url's value
  daemon.insert(daemon.end(), {"--key", key.path()});
  Child signer(daemon, LogBase("key_daemon"));
  INFO("bridge stderr: " << bridge.Err());
  REQUIRE(PumpFor(lcm, 20.0, [&] { return bus.have_supervisor && bus.supervisor.mode == S::MODE_TRACK; }));
  // A spoofer who knows the protocol but not the key: well-formed commands
  // claiming a huge seq, sent between the daemon's.
  wbc::joint_command_t spoof = wbc::test::MakeCommand(wbc::test::UrdfJointNames(), 0.0, 5000.0, 0.0);
  spoof.seq = int64_t{1} << 40;
  spoof.auth_tag_size = 0;
  std::vector<uint8_t> bytes;
  REQUIRE(wbc::lcmtypes::EncodeMessage(spoof, &bytes) > 0);
  const int64_t refused_before = bus.supervisor.unauthenticated;
  const int64_t taken_before = bus.supervisor.commands - bus.supervisor.rejected;
  for (int k = 0; k < 50; ++k) {
    lcm.publish("WBC_COMMAND", bytes.data(), static_cast<unsigned>(bytes.size()));
    PumpFor(lcm, 0.01, [] { return false; });
  }
  PumpFor(lcm, 0.5, [] { return false; });
  CHECK(bus.supervisor.unauthenticated - refused_before >= 45);  // UDP may drop a few
  CHECK(bus.supervisor.mode == S::MODE_TRACK);
  // The daemon's commands taken all along: about one per 1 ms period.
  CHECK(bus.supervisor.commands - bus.supervisor.rejected - taken_before > 500);
}

TEST_CASE("wbc-hwbridge: --help exits 0, bad usage and a bad model exit 2", "[bridge][process]") {
  const auto help = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--help"}, 20.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("Exit status"));
  CHECK_THAT(help.out, Catch::Contains("--torque-limit JOINT=NM"));
  const auto bad = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--no-such-option"}, 20.0);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("unknown option '--no-such-option'"));
  const auto driver = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--driver", "ethercat"}, 20.0);
  CHECK(driver.exit_code == 2);
  CHECK_THAT(driver.err, Catch::Contains("known: udp"));
  const auto foot = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--foot", "l_sole=no_such_ft"}, 20.0);
  CHECK(foot.exit_code == 2);
  CHECK_THAT(foot.err, Catch::Contains("no F/T sensor 'no_such_ft'"));
  const auto limit = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--torque-limit", "Knee=3"}, 20.0);
  CHECK(limit.exit_code == 2);
  CHECK_THAT(limit.err, Catch::Contains("no joint 'Knee'"));
  const auto urdf = wbc::test::RunProgram({WBC_HWBRIDGE_EXE, "--urdf", "/no/such.urdf"}, 20.0);
  CHECK(urdf.exit_code == 2);
  CHECK_THAT(urdf.err, Catch::Contains("/no/such.urdf"));
  const auto silent = wbc::test::RunProgram(
      {WBC_HWBRIDGE_EXE, "--duration", "0.3", "--listen", "127.0.0.1:7828", "--lcm-url", "memq://"},
      20.0);
  CHECK(silent.exit_code == 1);  // no robot answered within --duration
  CHECK_THAT(silent.err, Catch::Contains("before the robot's first sensor frame"));
}

}  // namespace
