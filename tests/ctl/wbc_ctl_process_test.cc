// wbc-ctl as a process. Against a real wbc-sim and wbcd (port 7780): a move
// of the left hand is taken and the hand, as measured (forward kinematics of
// WBC_STATE), moves by the commanded displacement; a move of an unknown task
// is refused with the daemon's reason; a torque limit by SRDF group is
// taken; status --once prints a table with the limited joints; estop and
// reset are seen in WBC_SUPERVISOR. With nobody on the bus (port 7781):
// move, status --once and estop exit 3 within the timeout. --help and bad
// command lines without a bus.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "model/robot_model.h"
#include "tests/support/child.h"
#include "tests/support/coman.h"
#include "tests/support/program_run.h"

namespace {

using SteadyClock = std::chrono::steady_clock;

// Ports 7780-7789 are this file's, one per test case (ctest runs them in
// parallel, and LCM 1.3.1 delivers one port's traffic to every group on it).
std::string BusUrl(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::string LogPath(const std::string& name) {
  return std::string(WBC_BINARY_DIR) + "/wbc_ctl_" + name;
}

// The latest state and status on the bus, and the left wrist's measured
// position (forward kinematics of the state with the project's model).
class Watcher {
 public:
  explicit Watcher(const std::string& url) : lcm_(url), robot_(wbc::test::LoadComan(false)) {
    REQUIRE(lcm_.good());
    lcm_.subscribe("WBC_STATE", &Watcher::OnState, this);
    lcm_.subscribe("WBC_STATUS", &Watcher::OnStatus, this);
  }

  // Handles messages until done() or timeout_s (wall); returns done().
  template <class Done>
  bool PumpUntil(Done done, double timeout_s) {
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    while (!done() && SteadyClock::now() < deadline) lcm_.handleTimeout(10);
    return done();
  }

  // Until the simulated time reaches t_s (or timeout_s of wall time).
  bool PumpUntilSimTime(double t_s, double timeout_s) {
    return PumpUntil([&] { return has_state_ && state_.utime >= t_s * 1e6; }, timeout_s);
  }

  // Runs wbc-ctl with args (URL and prefix first) to its end, pumping the
  // bus meanwhile; at most timeout_s.
  wbc::test::ProgramRun Ctl(const std::string& url, const std::vector<std::string>& args,
                            const std::string& name, double timeout_s = 20.0) {
    std::vector<std::string> argv{WBC_CTL_PATH, "--lcm-url", url};
    argv.insert(argv.end(), args.begin(), args.end());
    wbc::test::Child ctl(argv, LogPath(name));
    REQUIRE(ctl.started());
    wbc::test::ProgramRun run;
    run.timed_out = !PumpUntil([&] { return ctl.Poll(); }, timeout_s);
    run.exit_code = run.timed_out ? -1 : ctl.exit_code();
    run.out = ctl.Out();
    run.err = ctl.Err();
    return run;
  }

  Eigen::Vector3d WristPosition() {
    REQUIRE(has_state_);
    Eigen::VectorXd q(robot_->nq());
    q.head<3>() = Eigen::Map<const Eigen::Vector3d>(state_.base_position);
    q.segment<4>(3) = Eigen::Map<const Eigen::Vector4d>(state_.base_orientation);
    for (int j = 0; j < robot_->num_joints(); ++j) q[robot_->qpos_address(j)] = state_.q[j];
    robot_->Update(q, Eigen::VectorXd::Zero(robot_->nv()));
    return robot_->FramePose(robot_->FrameIndex("l_wrist")).translation();
  }

  double sim_time_s() const { return state_.utime * 1e-6; }
  bool has_status() const { return statuses_ > 0; }

 private:
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &state_) ==
        wbc::lcmtypes::DecodeStatus::kOk)
      has_state_ = true;
  }
  void OnStatus(const lcm::ReceiveBuffer*, const std::string&) { ++statuses_; }

  lcm::LCM lcm_;
  std::unique_ptr<wbc::model::RobotModel> robot_;
  wbc::robot_state_t state_{};
  bool has_state_ = false;
  long statuses_ = 0;
};

TEST_CASE("wbc-ctl drives a running wbcd and wbc-sim: move, refusal, limit, status, e-stop",
          "[ctl][process]") {
  const std::string url = BusUrl(7780);
  const std::string log = LogPath("drive");
  std::remove((log + ".daemon.err").c_str());  // a previous run's says it listens
  wbc::test::Child daemon({WBCD_PATH, "--stack",
                           wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
                           "--lcm-url", url},
                          log + ".daemon");
  REQUIRE(daemon.started());
  // wbcd says so once it listens; start the simulator then, so that wbcd
  // answers its first state (the README's order).
  const auto ready_by = SteadyClock::now() + std::chrono::seconds(30);
  while (daemon.Err().find("one tick per state") == std::string::npos && SteadyClock::now() < ready_by)
    usleep(20000);
  wbc::test::Child sim({WBC_SIM_PATH, "--lcm-url", url}, log + ".sim");
  REQUIRE(sim.started());
  Watcher bus(url);
  INFO("wbcd: " << daemon.Err() << "\nwbc-sim: " << sim.Err());
  REQUIRE(bus.PumpUntil([&] { return bus.has_status(); }, 30.0));
  REQUIRE(bus.PumpUntilSimTime(1.0, 10.0));  // standing still

  const Eigen::Vector3d before = bus.WristPosition();
  const wbc::test::ProgramRun move = bus.Ctl(url, {"move", "left_wrist", "0", "0", "-0.05"}, "move");
  INFO("move: exit " << move.exit_code << "\nstdout: " << move.out << "stderr: " << move.err);
  CHECK(move.exit_code == 0);
  CHECK(move.out == "taken\n");
  // The move lasts 1 s from when wbcd took it; 1.5 s more to settle.
  const double taken_s = bus.sim_time_s();
  REQUIRE(bus.PumpUntilSimTime(taken_s + 2.5, 20.0));
  const Eigen::Vector3d moved = bus.WristPosition() - before;
  std::printf("wbc_ctl_process_test: the left wrist moved by (%.4f, %.4f, %.4f) m for (0, 0, -0.05)\n",
              moved.x(), moved.y(), moved.z());
  INFO("measured displacement " << moved.transpose() << " m");
  CHECK((moved - Eigen::Vector3d(0, 0, -0.05)).norm() < 0.005);

  const wbc::test::ProgramRun unknown =
      bus.Ctl(url, {"move", "no_such_task", "0", "0", "-0.05"}, "unknown");
  INFO("unknown: stdout: " << unknown.out << "stderr: " << unknown.err);
  CHECK(unknown.exit_code == 1);
  CHECK(unknown.out == "refused: no task or constraint named 'no_such_task'\n");

  // The stack's own leg limits again, by SRDF group, to the stack file's
  // only torque-limit constraint.
  const wbc::test::ProgramRun limit = bus.Ctl(url, {"limit", "legs=20"}, "limit");
  INFO("limit: stdout: " << limit.out << "stderr: " << limit.err);
  CHECK(limit.exit_code == 0);
  CHECK(limit.out == "taken\n");

  const wbc::test::ProgramRun status = bus.Ctl(url, {"status", "--once"}, "status");
  INFO("status: stdout:\n" << status.out << "stderr: " << status.err);
  CHECK(status.exit_code == 0);
  CHECK_THAT(status.out, Catch::StartsWith("wbcd t = ") && Catch::Contains(" mode track "));
  for (const char* leg : {"LHipSag", "LKneeSag", "LAnkSag", "RHipSag", "RKneeSag", "RAnkSag"})
    CHECK_THAT(status.out, Catch::Contains(std::string("\n") + leg + " ") &&
                               Catch::Contains("[-20.00, 20.00]"));
  CHECK_THAT(status.out, Catch::Contains("left_wrist ") && Catch::Contains("\nconstraints: "));
  CHECK_THAT(status.out, Catch::Contains("references: 2 accepted, 1 refused\n"));

  const wbc::test::ProgramRun estop = bus.Ctl(url, {"estop", "wbc_ctl_process_test"}, "estop");
  INFO("estop: stdout: " << estop.out << "stderr: " << estop.err);
  CHECK(estop.exit_code == 0);
  CHECK(estop.out == "e-stop latched (supervisor mode estop)\n");
  const wbc::test::ProgramRun reset = bus.Ctl(url, {"reset"}, "reset");
  INFO("reset: stdout: " << reset.out << "stderr: " << reset.err);
  CHECK(reset.exit_code == 0);
  CHECK_THAT(reset.out, Catch::StartsWith("e-stop released (supervisor mode "));
  CHECK(daemon.running());
  CHECK(sim.running());
}

TEST_CASE("with nobody on the bus, move, status --once and estop exit 3 within the timeout",
          "[ctl][process]") {
  const std::string url = BusUrl(7781);
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c :
       {Case{{"move", "left_wrist", "0", "0", "-0.1"}, "no answer from the daemon within 1 s"},
        Case{{"status", "--once"}, "no WBC_STATUS within 1 s"},
        Case{{"estop"}, "no WBC_SUPERVISOR showing the e-stop latched within 1 s"}}) {
    std::vector<std::string> args{WBC_CTL_PATH, "--lcm-url", url, "--timeout", "1"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto start = SteadyClock::now();
    const wbc::test::ProgramRun run = wbc::test::RunProgram(args, 20.0);
    const double elapsed_s = std::chrono::duration<double>(SteadyClock::now() - start).count();
    INFO(c.args[0] << ": " << elapsed_s << " s\nstdout: " << run.out << "stderr: " << run.err);
    std::printf("wbc_ctl_process_test: %s with nobody on the bus exited %d after %.2f s (timeout 1 s)\n",
                c.args[0].c_str(), run.exit_code, elapsed_s);
    CHECK(run.exit_code == 3);
    CHECK_THAT(run.err, Catch::Contains(c.message));
    CHECK(run.out.empty());
    CHECK(elapsed_s >= 1.0);
    // The timeout, plus loading the model (move) and starting the process.
    CHECK(elapsed_s < 3.0);
  }
}

TEST_CASE("wbc-ctl --help, bad command lines and a bad stack file, before any bus", "[ctl][process]") {
  const auto help = wbc::test::RunProgram({WBC_CTL_PATH, "--help"}, 20.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::StartsWith("usage: wbc-ctl") && Catch::Contains("Exit status:") &&
                           Catch::Contains("Relative to the MEASURED pose") &&
                           Catch::Contains("3 no answer within the timeout"));
  CHECK(wbc::test::RunProgram({WBC_CTL_PATH, "move", "--help"}, 20.0).exit_code == 0);

  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{}, "a command is required"},
                        Case{{"move", "left_wrist", "0", "0", "nan"}, "dz: expected a finite number"},
                        Case{{"activate", "com_xy", "maybe"}, "expected on or off"},
                        Case{{"status", "--lcm-url", "memq://"}, "--lcm-url is a global option"}}) {
    std::vector<std::string> args{WBC_CTL_PATH};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto run = wbc::test::RunProgram(args, 20.0);
    INFO(c.message << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::StartsWith("wbc-ctl: ") && Catch::Contains(c.message));
    CHECK(std::count(run.err.begin(), run.err.end(), '\n') == 1);  // one line
    CHECK(run.out.empty());
  }
  const auto bad_stack = wbc::test::RunProgram(
      {WBC_CTL_PATH, "--lcm-url", BusUrl(7782), "--stack", "/nonexistent/stack.yaml", "move",
       "left_wrist", "0", "0", "-0.1"},
      20.0);
  INFO("stderr: " << bad_stack.err);
  CHECK(bad_stack.exit_code == 2);
  CHECK_THAT(bad_stack.err, Catch::Contains("/nonexistent/stack.yaml"));
}

}  // namespace
