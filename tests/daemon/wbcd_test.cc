// wbcd as a process: it answers states over LCM, its last command after
// SIGTERM is a hold, and a bad stack file or a --rate that is not
// 1 / control_dt is one line and exit status 2; --help, a bad option, an old
// spelling, a bad MJCF and a bad --key file; wbcd --key drives wbc-sim --key
// (port 7757).
// Bad input over LCM (ports 7750-7754, one per test): a stale state stream
// gives a hold at the last q_ref and a resumed stream continues without a
// jump; a malformed, reordered or non-finite WBC_STATE and a malformed or
// refused WBC_REFERENCE are refused with a fault in the next status, nothing
// else changes; every reference is acknowledged once, taken or refused with
// the reason, in the next status (a tick's or the stale hold's); states at
// another period than control_dt are reported once.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "tests/support/coman.h"
#include "supervisor/command_key.h"
#include "supervisor/message_auth.h"
#include "tests/support/key_file.h"
#include "tests/support/program_run.h"
#include "wbc/plan_check_t.hpp"

namespace {

// Each test case gets a UDP port of its own (7720-7722, 7750-7754): ctest
// runs them in parallel, and LCM 1.3.1 delivers one port's traffic to every
// group on it.
std::string BusUrl(int port) {
  return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0";
}

// stdout goes to stdout_path when one is given.
pid_t Spawn(const std::vector<std::string>& args, const std::string& stderr_path,
            const std::string& stdout_path = "") {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen(stderr_path.c_str(), "w", stderr);
    if (!stdout_path.empty()) std::freopen(stdout_path.c_str(), "w", stdout);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// Waits up to timeout_s for the child; kills it after that. Returns the exit
// status, or -1 if it had to be killed.
int WaitFor(pid_t pid, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : -2;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

std::string ReadFile(const std::string& path) {
  std::string text;
  if (FILE* f = std::fopen(path.c_str(), "r")) {
    char buffer[4096];
    size_t n;
    while ((n = std::fread(buffer, 1, sizeof(buffer), f)) > 0) text.append(buffer, n);
    std::fclose(f);
  }
  return text;
}

int Occurrences(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Kills the child if the test ends before it was waited for.
// A reference wbcd takes and that changes nothing: the postural task's own
// gains (coman_squat.yaml), stamped utime.
wbc::task_reference_t PosturalGains(int64_t utime) {
  wbc::task_reference_t gains{};
  gains.utime = utime;
  gains.task = "postural";
  gains.kind = wbc::task_reference_t::KIND_GAINS;
  gains.orientation[0] = 1.0;
  gains.lambda = 0.05;
  gains.weight = 1.0;
  return gains;
}

struct ChildGuard {
  ~ChildGuard() {
    if (pid > 0 && waitpid(pid, nullptr, WNOHANG) == 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
  }
  pid_t pid;
};

struct CommandListener {
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &last) ==
        wbc::lcmtypes::DecodeStatus::kOk) {
      ++received;
    }
  }
  wbc::joint_command_t last{};
  int received = 0;
};

TEST_CASE("wbcd answers states, and its last command after SIGTERM is a hold", "[daemon][process]") {
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd-test.stderr";
  const std::string out = std::string(WBC_BINARY_DIR) + "/wbcd-test.stdout";
  const pid_t pid = Spawn({WBCD_PATH, "--stack", wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
                           "--lcm-url", BusUrl(7720)},
                          log, out);
  ChildGuard guard{pid};
  lcm::LCM lcm(BusUrl(7720));
  REQUIRE(lcm.good());
  CommandListener listener;
  lcm.subscribe("WBC_COMMAND", &CommandListener::OnCommand, &listener);

  auto robot = wbc::test::LoadComan(false);
  wbc::sim::SimScene scene(wbc::test::SourcePath("mjcf/coman_scene.xml"), robot->joint_names());
  scene.ResetToHome();
  wbc::robot_state_t state{};
  wbc::sim::InitRobotState(scene, &state);
  std::vector<uint8_t> buffer;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  for (int seq = 0; listener.received < 20 && std::chrono::steady_clock::now() < deadline; ++seq) {
    wbc::sim::FillRobotState(scene, seq, &state);
    state.utime = seq * 1000;  // a stream's time grows (the scene is not stepped)
    const int size = wbc::lcmtypes::EncodeMessage(state, &buffer);
    lcm.publish("WBC_STATE", buffer.data(), size);
    lcm.handleTimeout(20);
  }
  INFO(ReadFile(log));
  REQUIRE(listener.received >= 20);
  CHECK(listener.last.mode == wbc::joint_command_t::MODE_TRACK);

  kill(pid, SIGTERM);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < until) lcm.handleTimeout(20);
  CHECK(WaitFor(pid, 10.0) == 0);
  CHECK(listener.last.mode == wbc::joint_command_t::MODE_HOLD);
  // An event line for the first state; the summary at exit, on stdout.
  const std::string events = ReadFile(log);
  INFO("stderr: " << events);
  CHECK(Occurrences(events, "wbcd: first state answered: seq ") == 1);
  const std::string summary = ReadFile(out);
  INFO("stdout: " << summary);
  CHECK(std::count(summary.begin(), summary.end(), '\n') == 1);
  CHECK_THAT(summary, Catch::StartsWith("wbcd: ticks=") &&
                          Catch::Contains(" states_refused=0 references_refused=0 stale_periods=0 "
                                          "hold_ticks=0 relaxed_ticks=0 fault_ticks=0 tick_median=") &&
                          Catch::Contains(" us tick_max="));
  const long ticks = std::stol(summary.substr(std::string("wbcd: ticks=").size()));
  CHECK(ticks >= listener.received - 1);  // the last command is the hold at exit
}

TEST_CASE("a missing stack file is one line and exit status 2", "[daemon][process]") {
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd-bad-config.stderr";
  const pid_t pid = Spawn({WBCD_PATH, "--stack", "/nonexistent/stack.yaml", "--lcm-url", BusUrl(7721)}, log);
  ChildGuard guard{pid};
  CHECK(WaitFor(pid, 20.0) == 2);
  const std::string text = ReadFile(log);
  CHECK_THAT(text, Catch::Contains("/nonexistent/stack.yaml"));
  CHECK(std::count(text.begin(), text.end(), '\n') == 1);
}

TEST_CASE("a --rate that is not 1 / control_dt is one line and exit status 2",
          "[daemon][process]") {
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd-bad-rate.stderr";
  const pid_t pid =
      Spawn({WBCD_PATH, "--stack", wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
             "--rate", "50", "--lcm-url", BusUrl(7722)},
            log);
  ChildGuard guard{pid};
  CHECK(WaitFor(pid, 20.0) == 2);
  const std::string text = ReadFile(log);
  CHECK_THAT(text, Catch::Contains("--rate 50 Hz ticks every 20 ms"));
  CHECK_THAT(text, Catch::Contains("control_dt 0.001 s"));
  CHECK(std::count(text.begin(), text.end(), '\n') == 1);
}

TEST_CASE("wbcd --help exits 0 with the usage and the exit status", "[daemon][process]") {
  const auto run = wbc::test::RunProgram({WBCD_PATH, "--help"}, 20.0);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("--stack PATH") && Catch::Contains("Exit status:"));
}

TEST_CASE("wbcd refuses a bad option, an old spelling and a missing value with exit status 2",
          "[daemon][process]") {
  const std::string stack = wbc::test::SourcePath("controllers/config/coman_squat.yaml");
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{"--stack", stack, "--no-such-option"}, "unknown option '--no-such-option'"},
                        Case{{"--config", stack}, "--config is now --stack"},
                        Case{{"--stack", stack, "--stale-ms", "0"}, "--stale-ms: expected a number"},
                        Case{{"--stack"}, "--stack needs a value"},
                        Case{{"--config=" + stack}, "--config is now --stack"},
                        Case{{"--stack=" + stack, "--rate=fast"}, "--rate: expected a number"},
                        Case{{"--stack=" + stack, "--help=1"}, "--help takes no value"},
                        Case{{"--lcm-url", "memq://"}, "--stack is required"}}) {
    std::vector<std::string> args{WBCD_PATH};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto run = wbc::test::RunProgram(args, 20.0);
    INFO(c.message << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(c.message) && Catch::Contains("usage: wbcd"));
  }
}

TEST_CASE("wbcd with an invalid MJCF or URDF exits 2 naming the file", "[daemon][process]") {
  const wbc::test::TemporaryFile bad_xml("wbcd_bad.xml", "<mujoco><worldbody><body>\n");
  const std::string stack = wbc::test::SourcePath("controllers/config/coman_squat.yaml");
  for (const std::string option : {"--mjcf", "--urdf"}) {
    // (--NAME=VALUE as well as --NAME VALUE)
    const auto run = wbc::test::RunProgram(
        {WBCD_PATH, "--stack=" + stack, option + "=" + bad_xml.path(), "--lcm-url", "memq://"}, 20.0);
    INFO(option << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(bad_xml.path()));
  }
}

TEST_CASE("wbcd with a bad --key file exits 2 with the reason", "[daemon][process][auth]") {
  const wbc::test::KeyFile open_key("wbcd_open_key", wbc::test::RawKey(), 0640);
  const auto run = wbc::test::RunProgram(
      {WBCD_PATH, "--stack", wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
       "--key", open_key.path(), "--lcm-url", "memq://"},
      20.0);
  INFO("stderr: " << run.err);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--key: key file '" + open_key.path() + "'") &&
                          Catch::Contains("chmod 600"));
}

// Both sides with the same key: every command wbcd sends is signed, and
// wbc-sim takes every one (in lockstep: one per state).
TEST_CASE("wbcd --key drives wbc-sim --key: every command accepted", "[daemon][process][auth]") {
  const std::string url = BusUrl(7757);
  const wbc::test::KeyFile key("wbcd_sim_key", wbc::test::RawKey(3));
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd_key";
  std::remove((log + ".daemon.err").c_str());  // a previous run's says it is ready
  ChildGuard daemon{Spawn({WBCD_PATH, "--stack",
                           wbc::test::SourcePath("controllers/config/coman_squat.yaml"), "--key",
                           key.path(), "--lcm-url", url},
                          log + ".daemon.err")};
  // wbcd says so once it listens.
  const auto ready_by = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (ReadFile(log + ".daemon.err").find("commands signed (--key)") == std::string::npos &&
         std::chrono::steady_clock::now() < ready_by)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ChildGuard sim{Spawn({WBC_SIM_PATH, "--key", key.path(), "--lockstep", "--duration", "0.5",
                        "--lockstep-timeout-ms", "1000", "--lcm-url", url},
                       log + ".sim.err", log + ".sim.out")};
  const int sim_status = WaitFor(sim.pid, 60.0);
  kill(daemon.pid, SIGTERM);
  const int daemon_status = WaitFor(daemon.pid, 10.0);
  const std::string out = ReadFile(log + ".sim.out");
  INFO("sim: " << out << ReadFile(log + ".sim.err") << "\nwbcd: " << ReadFile(log + ".daemon.err"));
  CHECK(sim_status == 0);
  CHECK(daemon_status == 0);
  using wbc::test::SummaryField;
  CHECK(SummaryField(out, "steps") == 500);
  CHECK(SummaryField(out, "lockstep_timeouts") == 0);
  CHECK(SummaryField(out, "commands") == 500);
  CHECK(SummaryField(out, "rejected") == 0);
  CHECK(SummaryField(out, "unauthenticated") == 0);
  CHECK(SummaryField(out, "replayed") == 0);
}

// ---------------------------------------------------------------------------
// Bad input over LCM, each test on a port of its own (7750-7754).

using SteadyClock = std::chrono::steady_clock;

// Every command and status wbcd publishes, in arrival order.
struct BusRecorder {
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::joint_command_t msg{};
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &msg) ==
        wbc::lcmtypes::DecodeStatus::kOk) {
      commands.push_back(msg);
    }
  }
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::controller_status_t msg{};
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &msg) ==
        wbc::lcmtypes::DecodeStatus::kOk) {
      statuses.push_back(msg);
    }
  }
  const wbc::joint_command_t* CommandFor(int64_t state_seq) const {
    for (const auto& c : commands) {
      if (c.state_seq == state_seq && c.mode == wbc::joint_command_t::MODE_TRACK) return &c;
    }
    return nullptr;
  }
  const wbc::controller_status_t* StatusFor(int64_t state_seq) const {
    for (const auto& s : statuses) {
      if (s.state_seq == state_seq) return &s;
    }
    return nullptr;
  }
  std::vector<wbc::joint_command_t> commands;
  std::vector<wbc::controller_status_t> statuses;
};

double MaxAbsDifference(const std::vector<double>& a, const std::vector<double>& b) {
  REQUIRE(a.size() == b.size());
  double d = 0.0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, std::abs(a[i] - b[i]));
  return d;
}

bool AllFinite(const std::vector<double>& values) {
  return std::all_of(values.begin(), values.end(), [](double x) { return std::isfinite(x); });
}

// A wbcd on UDP port `port`, a bus client, and COMAN standing at home (the
// scene is never stepped: every state is the same posture). With a key,
// wbcd gets --key and Publish signs what it sends (PublishUnsigned not).
class BadInputFixture {
 public:
  BadInputFixture(const std::string& name, double stale_ms, int port, const wbc::test::KeyFile* key = nullptr)
      : log_(std::string(WBC_BINARY_DIR) + "/wbcd-" + name + ".stderr"),
        out_(std::string(WBC_BINARY_DIR) + "/wbcd-" + name + ".stdout"),
        pid_(Spawn(DaemonArgs(port, stale_ms, key), log_, out_)),
        guard_{pid_},
        lcm_(BusUrl(port)),
        robot_(wbc::test::LoadComan(false)),
        scene_(wbc::test::SourcePath("mjcf/coman_scene.xml"), robot_->joint_names()) {
    REQUIRE(lcm_.good());
    lcm_.subscribe("WBC_COMMAND", &BusRecorder::OnCommand, &bus);
    lcm_.subscribe("WBC_STATUS", &BusRecorder::OnStatus, &bus);
    scene_.ResetToHome();
    wbc::sim::InitRobotState(scene_, &state_);
    if (key != nullptr) signer_.emplace(wbc::supervisor::LoadCommandKey(key->path()));
  }

  static std::vector<std::string> DaemonArgs(int port, double stale_ms, const wbc::test::KeyFile* key) {
    std::vector<std::string> args{WBCD_PATH, "--stack",
                                  wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
                                  "--lcm-url", BusUrl(port), "--stale-ms", std::to_string(stale_ms)};
    if (key != nullptr) args.insert(args.end(), {"--key", key->path()});
    return args;
  }

  // Sends states until wbcd answers one (it loads the model and the stack
  // first); at most 20 s. Returns the answered state's seq.
  int64_t WaitUntilUp() {
    const auto deadline = SteadyClock::now() + std::chrono::seconds(20);
    while (SteadyClock::now() < deadline) {
      const int64_t seq = NextState();
      Publish("WBC_STATE", state_);
      if (PumpUntil([&] { return bus.CommandFor(seq) != nullptr; }, 0.05)) return seq;
    }
    FAIL("wbcd did not answer a state within 20 s; its stderr:\n" << ReadFile(log_));
    return -1;
  }

  // Fills state() for the next seq (utime = seq ms) and returns the seq.
  int64_t NextState() {
    ++seq_;
    wbc::sim::FillRobotState(scene_, seq_, &state_);
    state_.utime = seq_ * 1000;
    return seq_;
  }

  // Sends state() and waits (at most 2 s) for its TRACK command.
  const wbc::joint_command_t* SendAndWait() {
    const int64_t seq = state_.seq;
    Publish("WBC_STATE", state_);
    PumpUntil([&] { return bus.CommandFor(seq) != nullptr && bus.StatusFor(seq) != nullptr; }, 2.0);
    return bus.CommandFor(seq);
  }

  // NextState() then SendAndWait(); returns the command (nullptr if none).
  const wbc::joint_command_t* Step() {
    NextState();
    return SendAndWait();
  }

  // Step() after refused input: the answer tracks and its status reports
  // `fault`. Returns the command (never nullptr: REQUIREd).
  const wbc::joint_command_t* StepReportingFault(const std::string& fault) {
    const wbc::joint_command_t* next = Step();
    INFO(Log());
    REQUIRE(next != nullptr);
    CHECK(next->mode == wbc::joint_command_t::MODE_TRACK);
    const wbc::controller_status_t* status = bus.StatusFor(state_.seq);
    REQUIRE(status != nullptr);
    CHECK_THAT(status->fault, Catch::Contains(fault));
    return next;
  }

  // True if some command answered the state `seq`.
  bool Answered(int64_t seq) const {
    for (const auto& c : bus.commands) {
      if (c.state_seq == seq) return true;
    }
    return false;
  }

  template <class Msg>
  void Publish(const std::string& channel, const Msg& msg) {
    Msg copy = msg;
    if (signer_) REQUIRE(signer_->Sign(&copy));
    PublishUnsigned(channel, copy);
  }
  template <class Msg>
  void PublishUnsigned(const std::string& channel, const Msg& msg) {
    std::vector<uint8_t> buffer;
    const int size = wbc::lcmtypes::EncodeMessage(msg, &buffer);
    REQUIRE(size > 0);
    lcm_.publish(channel, buffer.data(), static_cast<unsigned int>(size));
  }
  void PublishBytes(const std::string& channel, const std::vector<uint8_t>& bytes) {
    lcm_.publish(channel, bytes.data(), static_cast<unsigned int>(bytes.size()));
  }

  // Handles bus messages until done() or timeout_s. Returns done().
  template <class Done>
  bool PumpUntil(Done done, double timeout_s) {
    const auto deadline = SteadyClock::now() + std::chrono::duration<double>(timeout_s);
    while (!done()) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - SteadyClock::now()).count();
      if (left <= 0) return done();
      lcm_.handleTimeout(static_cast<int>(std::min<int64_t>(left, 10)));
    }
    return true;
  }
  void Pump(double seconds) {
    PumpUntil([] { return false; }, seconds);
  }

  bool Running() { return waitpid(pid_, nullptr, WNOHANG) == 0; }

  // SIGTERM; wbcd's exit status (-1 if it had to be killed after 10 s).
  int Stop() {
    kill(pid_, SIGTERM);
    return WaitFor(pid_, 10.0);
  }

  std::string Log() const { return ReadFile(log_); }
  std::string Out() const { return ReadFile(out_); }  // the summary, after Stop()
  wbc::robot_state_t& state() { return state_; }
  BusRecorder bus;

 private:
  std::string log_;
  std::string out_;
  pid_t pid_;
  ChildGuard guard_;
  lcm::LCM lcm_;
  std::unique_ptr<wbc::model::RobotModel> robot_;
  wbc::sim::SimScene scene_;
  wbc::robot_state_t state_{};
  int64_t seq_ = -1;
  std::optional<wbc::supervisor::MessageAuthenticator> signer_;
};

TEST_CASE("wbcd holds the last q_ref when the state stream goes stale, and resumes without a jump",
          "[daemon][process]") {
  BadInputFixture f("stale", 100.0, 7750);
  f.WaitUntilUp();
  // Something to hold: the postural task turns LWrj2 (which moves no task
  // frame; l_wrist is at its child's origin) 0.3 rad, at the 0.6 rad/s
  // velocity limit, so the last q_ref differs from the measured posture.
  const std::vector<double> home = f.state().q;
  const auto& names = f.state().joint_name;
  const int wrist = static_cast<int>(std::find(names.begin(), names.end(), "LWrj2") - names.begin());
  REQUIRE(wrist < static_cast<int>(names.size()));
  wbc::task_reference_t posture{};
  posture.task = "postural";
  posture.kind = wbc::task_reference_t::KIND_POSTURE;
  posture.num_joints = 1;
  posture.joint_name = {"LWrj2"};
  posture.value = {home[wrist] + 0.3};
  f.Publish("WBC_REFERENCE", posture);
  for (int k = 0; k < 50; ++k) REQUIRE(f.Step() != nullptr);
  const wbc::joint_command_t last = *f.bus.CommandFor(f.state().seq);
  REQUIRE(f.bus.StatusFor(f.state().seq)->fault.empty());
  REQUIRE(last.q_ref[wrist] - home[wrist] > 0.01);  // it moved
  // A reference after the last tick (the stack's own postural gains: nothing
  // changes) is acknowledged by the stale hold's status.
  f.Publish("WBC_REFERENCE", PosturalGains(201));
  const auto last_answered = SteadyClock::now();
  const size_t commands_before = f.bus.commands.size();
  const size_t statuses_before = f.bus.statuses.size();

  // Silence: within 100 ms (+ a margin) a stale status and a hold command.
  const bool reported = f.PumpUntil(
      [&] {
        return f.bus.commands.size() > commands_before && f.bus.statuses.size() > statuses_before;
      },
      1.5);
  const double silence_ms =
      std::chrono::duration<double, std::milli>(SteadyClock::now() - last_answered).count();
  INFO(f.Log());
  REQUIRE(reported);
  // Not before the stream was stale (the state left wbcd's clock before
  // its answer reached ours).
  CHECK(silence_ms > 50.0);
  const wbc::controller_status_t stale = f.bus.statuses[statuses_before];
  CHECK(stale.mode == wbc::joint_command_t::MODE_HOLD);
  REQUIRE(!stale.level_status.empty());
  for (int8_t s : stale.level_status) CHECK(s == wbc::controller_status_t::STATUS_STALE_STATE);
  CHECK_THAT(stale.fault, Catch::Contains("stale"));
  CHECK_THAT(stale.fault, Catch::Contains("WBC_STATE"));
  REQUIRE(stale.num_references == 1);
  CHECK(stale.reference_utime[0] == 201);
  CHECK(stale.reference_accepted[0]);
  CHECK(stale.references_accepted == 2);  // the posture and the gains
  const wbc::joint_command_t hold = f.bus.commands[commands_before];
  CHECK(hold.mode == wbc::joint_command_t::MODE_HOLD);
  CHECK(hold.seq > last.seq);
  CHECK(hold.q_ref == last.q_ref);  // exactly the last commanded posture
  CHECK(MaxAbsDifference(hold.q_ref, home) > 0.01);  // not the measured one
  CHECK(std::all_of(hold.qd_ref.begin(), hold.qd_ref.end(), [](double v) { return v == 0.0; }));
  // One hold per stale period, not one per loop.
  f.Pump(0.2);
  CHECK(f.bus.commands.size() == commands_before + 1);
  CHECK(f.bus.statuses.size() == statuses_before + 1);

  // Resume: TRACK again, from the measured posture, no jump from the hold.
  // The servos held q_ref, so the measured joints are there (and keep
  // following the commands: the state echoes the last q_ref).
  f.NextState();
  f.state().q = hold.q_ref;
  const wbc::joint_command_t* first = f.SendAndWait();
  REQUIRE(first != nullptr);
  CHECK(first->mode == wbc::joint_command_t::MODE_TRACK);
  const double jump = MaxAbsDifference(first->q_ref, hold.q_ref);
  INFO("max |q_ref change| hold -> first resumed command: " << jump << " rad");
  CHECK(jump < 0.01);
  const wbc::controller_status_t* resumed = f.bus.StatusFor(f.state().seq);
  REQUIRE(resumed != nullptr);
  CHECK(resumed->mode == wbc::joint_command_t::MODE_TRACK);
  CHECK(resumed->num_references == 0);  // acknowledged once, by the hold's
  for (int8_t s : resumed->level_status) CHECK(s != wbc::controller_status_t::STATUS_STALE_STATE);
  std::vector<double> previous = first->q_ref;
  for (int k = 0; k < 10; ++k) {
    f.NextState();
    f.state().q = previous;
    const wbc::joint_command_t* c = f.SendAndWait();
    REQUIRE(c != nullptr);
    CHECK(c->mode == wbc::joint_command_t::MODE_TRACK);
    CHECK(MaxAbsDifference(c->q_ref, previous) < 0.01);
    previous = c->q_ref;
  }
  CHECK(previous[wrist] > hold.q_ref[wrist]);  // the motion goes on from where it held
  CHECK(f.Stop() == 0);
  // A line when the stream went stale and one when it resumed; counted.
  const std::string log = f.Log();
  CHECK(Occurrences(log, "wbcd: first state answered") == 1);
  CHECK(Occurrences(log, "wbcd: state stream stale") == 1);
  CHECK(Occurrences(log, "wbcd: state stream resumed") == 1);
  CHECK_THAT(log, Catch::Contains("wbcd: state stream stale: no WBC_STATE for ") &&
                      Catch::Contains("; holding (stale period 1)\n"));
  CHECK_THAT(log, Catch::Contains("wbcd: state stream resumed at t = ") &&
                      Catch::Contains("restarting from the measured state"));
  CHECK_THAT(f.Out(), Catch::Contains(" stale_periods=1 "));
}

TEST_CASE("wbcd refuses a malformed WBC_STATE with a fault and answers the next one",
          "[daemon][process]") {
  BadInputFixture f("malformed-state", 2000.0, 7751);
  f.WaitUntilUp();
  for (int k = 0; k < 5; ++k) REQUIRE(f.Step() != nullptr);

  std::mt19937 rng(7750);
  std::uniform_int_distribution<int> byte(0, 255);
  std::vector<uint8_t> noise(300);
  for (uint8_t& b : noise) b = static_cast<uint8_t>(byte(rng));
  // A valid encoding cut in half (its seq must never be answered).
  const int64_t truncated_seq = f.NextState();
  std::vector<uint8_t> truncated;
  REQUIRE(wbc::lcmtypes::EncodeMessage(f.state(), &truncated) > 0);
  truncated.resize(truncated.size() / 2);

  for (const auto* bad : {&noise, &truncated}) {
    INFO((bad == &noise ? "random bytes" : "truncated state"));
    const size_t commands_before = f.bus.commands.size();
    const size_t statuses_before = f.bus.statuses.size();
    f.PublishBytes("WBC_STATE", *bad);
    f.Pump(0.15);
    CHECK(f.Running());
    CHECK(f.bus.commands.size() == commands_before);  // no command for it
    CHECK(f.bus.statuses.size() == statuses_before);
    f.StepReportingFault("malformed WBC_STATE");
    CHECK(f.bus.StatusFor(f.state().seq)->mode == wbc::joint_command_t::MODE_TRACK);
  }
  CHECK(f.bus.StatusFor(truncated_seq) == nullptr);
  CHECK_FALSE(f.Answered(truncated_seq));
  // The fault is reported once: the status after is clean.
  REQUIRE(f.Step() != nullptr);
  CHECK(f.bus.StatusFor(f.state().seq)->fault.empty());
  CHECK(f.Stop() == 0);
  CHECK_THAT(f.Out(), Catch::Contains(" states_refused=2 "));
}

TEST_CASE("wbcd refuses a WBC_STATE with a wrong joint order or a non-finite value",
          "[daemon][process]") {
  BadInputFixture f("refused-state", 2000.0, 7752);
  f.WaitUntilUp();
  for (int k = 0; k < 5; ++k) REQUIRE(f.Step() != nullptr);

  struct Case {
    const char* what;
    const char* fault;
  };
  for (const Case& c : {Case{"two joint names swapped", "joint order"},
                        Case{"NaN in q", "non-finite"}}) {
    INFO(c.what);
    const std::vector<double> before = f.bus.commands.back().q_ref;
    const int64_t bad_seq = f.NextState();
    wbc::robot_state_t bad = f.state();
    if (std::string(c.what) == "NaN in q") {
      bad.q[3] = std::numeric_limits<double>::quiet_NaN();
    } else {
      std::swap(bad.joint_name[1], bad.joint_name[2]);
      std::swap(bad.q[1], bad.q[2]);
    }
    f.Publish("WBC_STATE", bad);
    f.Pump(0.15);
    CHECK(f.Running());
    CHECK_FALSE(f.Answered(bad_seq));
    CHECK(f.bus.StatusFor(bad_seq) == nullptr);

    const wbc::joint_command_t* next = f.StepReportingFault(c.fault);
    CHECK(AllFinite(next->q_ref));
    CHECK(MaxAbsDifference(next->q_ref, before) < 0.01);  // nothing of it reached the command
  }
  CHECK_THAT(f.Log(), Catch::Contains("joint order") && Catch::Contains("non-finite"));
  CHECK(f.Stop() == 0);
}

TEST_CASE("wbcd reports states that come at another period than control_dt, and keeps tracking",
          "[daemon][process]") {
  BadInputFixture f("state-period", 2000.0, 7754);
  f.WaitUntilUp();
  // 2 ms apart on the 1 kHz stack, as from a bridge at 500 Hz.
  bool reported = false;
  for (int i = 0; i < 120; ++i) {
    const int64_t seq = f.NextState();
    f.state().utime = seq * 2000;
    const wbc::joint_command_t* next = f.SendAndWait();
    INFO("state " << i << "\n" << f.Log());
    REQUIRE(next != nullptr);
    CHECK(next->mode == wbc::joint_command_t::MODE_TRACK);
    const wbc::controller_status_t* status = f.bus.StatusFor(seq);
    REQUIRE(status != nullptr);
    if (status->fault.find("WBC_STATE period 2 ms") != std::string::npos) {
      CHECK_FALSE(reported);  // once
      CHECK(i >= 99);         // not before 100 such periods
      reported = true;
    }
  }
  CHECK(reported);
  CHECK_THAT(f.Log(), Catch::Contains("control_dt is 1 ms"));
  CHECK(f.Stop() == 0);
}

TEST_CASE("wbcd reports a malformed or refused WBC_REFERENCE and keeps tracking, and acknowledges each",
          "[daemon][process]") {
  BadInputFixture f("bad-reference", 2000.0, 7753);
  f.WaitUntilUp();
  for (int k = 0; k < 5; ++k) REQUIRE(f.Step() != nullptr);

  wbc::task_reference_t unknown{};
  unknown.utime = 101;
  unknown.task = "no_such_task";
  unknown.kind = wbc::task_reference_t::KIND_POSE;
  unknown.orientation[0] = 1.0;
  unknown.num_joints = 0;
  wbc::task_reference_t wrong_kind = unknown;  // a pose for the postural task
  wrong_kind.utime = 102;
  wrong_kind.task = "postural";
  std::vector<uint8_t> malformed;
  REQUIRE(wbc::lcmtypes::EncodeMessage(unknown, &malformed) > 0);
  malformed.push_back(0x42);  // trailing byte

  struct Case {
    const char* what;
    const char* fault;
    int64_t utime;     // acknowledged with this utime and task
    const char* task;
    const char* reason;
  };
  for (const Case& c :
       {Case{"unknown task", "no_such_task", 101, "no_such_task", "no task or constraint named 'no_such_task'"},
        Case{"pose for a postural task", "not a Cartesian task", 102, "postural", "not a Cartesian task"},
        Case{"malformed", "malformed WBC_REFERENCE", 0, "", "malformed WBC_REFERENCE (trailing bytes)"}}) {
    INFO(c.what);
    const std::string what = c.what;
    if (what == "unknown task") f.Publish("WBC_REFERENCE", unknown);
    if (what == "pose for a postural task") f.Publish("WBC_REFERENCE", wrong_kind);
    if (what == "malformed") f.PublishBytes("WBC_REFERENCE", malformed);
    const wbc::joint_command_t* next = f.Step();
    INFO(f.Log());
    REQUIRE(next != nullptr);
    CHECK(next->mode == wbc::joint_command_t::MODE_TRACK);
    const wbc::controller_status_t* status = f.bus.StatusFor(f.state().seq);
    REQUIRE(status != nullptr);
    CHECK(status->mode == wbc::joint_command_t::MODE_TRACK);
    CHECK_THAT(status->fault, Catch::Contains(c.fault));
    if (what != "malformed") CHECK_THAT(status->fault, Catch::Contains("refused"));
    // Acknowledged, refused with the reason, in the status that follows it.
    REQUIRE(status->num_references == 1);
    CHECK(status->reference_utime[0] == c.utime);
    CHECK(status->reference_task[0] == c.task);
    CHECK_FALSE(status->reference_accepted[0]);
    CHECK(status->reference_error[0] == c.reason);
  }
  // A reference taken: acknowledged with an empty reason (the stack's own
  // gains of the postural task: nothing changes).
  f.Publish("WBC_REFERENCE", PosturalGains(103));
  REQUIRE(f.Step() != nullptr);
  const wbc::controller_status_t* taken = f.bus.StatusFor(f.state().seq);
  REQUIRE(taken != nullptr);
  CHECK(taken->fault.empty());
  REQUIRE(taken->num_references == 1);
  CHECK(taken->reference_utime[0] == 103);
  CHECK(taken->reference_task[0] == "postural");
  CHECK(taken->reference_accepted[0]);
  CHECK(taken->reference_error[0].empty());
  CHECK(taken->references_accepted == 1);
  CHECK(taken->references_refused == 3);
  CHECK(taken->references_unreported == 0);
  // Keeps ticking, tracking, with the fault reported once.
  for (int k = 0; k < 10; ++k) {
    const wbc::joint_command_t* c = f.Step();
    REQUIRE(c != nullptr);
    CHECK(c->mode == wbc::joint_command_t::MODE_TRACK);
    CHECK(f.bus.StatusFor(f.state().seq)->fault.empty());
    CHECK(f.bus.StatusFor(f.state().seq)->num_references == 0);  // acknowledged once
    CHECK(f.bus.StatusFor(f.state().seq)->references_refused == 3);
  }
  CHECK(f.Running());
  CHECK(f.Stop() == 0);
}

// With --key wbcd takes only signed states and references (a signed
// reference once: a replay is refused) and signs its statuses.
TEST_CASE("wbcd --key refuses unsigned states and references and replayed references, and signs its statuses",
          "[daemon][process][auth]") {
  const wbc::test::KeyFile key("wbcd_signed_bus_key", wbc::test::RawKey(4));
  BadInputFixture f("signed-bus", 2000.0, 7783, &key);
  f.WaitUntilUp();
  REQUIRE(f.Step() != nullptr);
  // An unsigned state: not answered; the next signed one is.
  const int64_t unsigned_seq = f.NextState();
  f.PublishUnsigned("WBC_STATE", f.state());
  f.Pump(0.2);
  CHECK_FALSE(f.Answered(unsigned_seq));
  REQUIRE(f.Step() != nullptr);
  const wbc::controller_status_t* status = f.bus.StatusFor(f.state().seq);
  REQUIRE(status != nullptr);
  CHECK(status->auth_tag_size == wbc::supervisor::MessageAuthenticator::kTagSize);
  const auto count_of = [&](const wbc::controller_status_t& s, const std::string& kind) -> int64_t {
    for (int i = 0; i < s.num_fault_kinds; ++i)
      if (s.fault_kind[i] == kind) return s.fault_count[i];
    return 0;
  };
  CHECK(count_of(*status, "unauthenticated_state") == 1);
  // References: unsigned, refused; signed, taken; the same again, a replay.
  struct Case {
    bool sign;
    const char* reason;  // "" when taken
  };
  const wbc::task_reference_t gains = PosturalGains(500);
  for (const Case& c : {Case{false, "no valid tag of --key's key"}, Case{true, ""},
                        Case{true, "utime not above the last signed reference's: a replay"}}) {
    INFO("signed " << c.sign << ", expected '" << c.reason << "'\n" << f.Log());
    if (c.sign) f.Publish("WBC_REFERENCE", gains);
    else f.PublishUnsigned("WBC_REFERENCE", gains);
    REQUIRE(f.Step() != nullptr);
    const wbc::controller_status_t* s = f.bus.StatusFor(f.state().seq);
    REQUIRE(s != nullptr);
    REQUIRE(s->num_references == 1);
    CHECK(s->reference_accepted[0] == (std::string(c.reason).empty()));
    CHECK(s->reference_error[0] == c.reason);
  }
  CHECK(f.Stop() == 0);
}

// wbcd on the squat stack (with extra arguments), then, once it listens,
// wbc-sim in real time for duration_s, on url; their output in log.*.
struct DaemonAndSim {
  DaemonAndSim(const std::string& url, const std::string& log, const std::vector<std::string>& daemon_args,
               const std::string& duration_s)
      : daemon{Spawn(Args({WBCD_PATH, "--stack", wbc::test::SourcePath("controllers/config/coman_squat.yaml"),
                           "--lcm-url", url},
                          daemon_args),
                     log + ".daemon.err")},
        sim{(std::this_thread::sleep_for(std::chrono::milliseconds(1500)),  // wbcd loads and listens
             Spawn({WBC_SIM_PATH, "--realtime", "--duration", duration_s, "--lcm-url", url}, log + ".sim.err",
                   log + ".sim.out"))} {}
  static std::vector<std::string> Args(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
  }
  ChildGuard daemon;
  ChildGuard sim;
};

// Where the state puts the frame, X_WF.
Eigen::Isometry3d MeasuredFramePose(wbc::model::RobotModel* robot, const wbc::robot_state_t& s,
                                    const std::string& frame) {
  Eigen::VectorXd q(robot->nq());
  q.head<3>() = Eigen::Map<const Eigen::Vector3d>(s.base_position);
  q.segment<4>(3) = Eigen::Map<const Eigen::Vector4d>(s.base_orientation);
  for (int j = 0; j < robot->num_joints(); ++j) q[robot->qpos_address(j)] = s.q[j];
  robot->UpdateFramePoses(q);
  return robot->FramePose(robot->FrameIndex(frame));
}

// A reference moving the Cartesian task `task` (frame `frame`, world base)
// to where the measured state puts the frame, plus `offset`, keeping its
// measured orientation.
wbc::task_reference_t ReferenceFromState(wbc::model::RobotModel* robot, const wbc::robot_state_t& s,
                                         const std::string& task, const std::string& frame,
                                         const Eigen::Vector3d& offset, int8_t kind, double duration_s) {
  const Eigen::Isometry3d X = MeasuredFramePose(robot, s, frame);
  wbc::task_reference_t r{};
  r.utime = s.utime;
  r.task = task;
  r.kind = kind;
  r.profile = wbc::task_reference_t::PROFILE_LINEAR;
  for (int a = 0; a < 3; ++a) r.position[a] = X.translation()[a] + offset[a];
  const Eigen::Quaterniond R(X.linear());
  r.orientation[0] = R.w();
  r.orientation[1] = R.x();
  r.orientation[2] = R.y();
  r.orientation[3] = R.z();
  r.duration_s = duration_s;
  return r;
}

// The controller dies mid-squat and is not restarted: the robot side holds
// the last commanded position, stiff, and the robot still stands 10 s later
// (wbc-sim used to damp 0.5 s after the commands stopped, and it fell).
TEST_CASE("the robot stays up for 10 s after wbcd is killed mid-squat", "[daemon][process]") {
  const std::string url = BusUrl(7756);
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd_killed";
  DaemonAndSim processes(url, log, {}, "12");
  ChildGuard& daemon = processes.daemon;
  ChildGuard& sim = processes.sim;
  auto robot = wbc::test::LoadComan(false);
  struct Watcher {
    wbc::model::RobotModel* robot;
    lcm::LCM* lcm;
    pid_t daemon;
    bool moved = false, killed = false;
    double start_z = -1.0, lowest_after_kill = 1e9, lowest_before_kill = 1e9;
    int64_t last_utime = 0;
    void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::robot_state_t s{};
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &s) != wbc::lcmtypes::DecodeStatus::kOk)
        return;
      last_utime = s.utime;
      if (start_z < 0) start_z = s.base_position[2];
      (killed ? lowest_after_kill : lowest_before_kill) =
          std::min(killed ? lowest_after_kill : lowest_before_kill, s.base_position[2]);
      if (!moved && s.utime >= 1000000) {  // both wrists 0.18 m down over 1 s
        moved = true;
        for (const char* task : {"left_wrist", "right_wrist"}) {
          const std::string frame = std::string(task) == "left_wrist" ? "l_wrist" : "r_wrist";
          wbc::task_reference_t r = ReferenceFromState(robot, s, task, frame, {0, 0, -0.18},
                                                       wbc::task_reference_t::KIND_TRAJECTORY, 1.0);
          lcm->publish("WBC_REFERENCE", &r);
        }
      }
      if (!killed && s.utime >= 1500000) {  // halfway down
        kill(daemon, SIGKILL);
        killed = true;
      }
    }
  } watcher{robot.get(), &lcm, daemon.pid};
  lcm.subscribe("WBC_STATE", &Watcher::OnState, &watcher);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (waitpid(sim.pid, nullptr, WNOHANG) == 0 && std::chrono::steady_clock::now() < deadline) {
    lcm.handleTimeout(20);
  }
  const std::string out = ReadFile(log + ".sim.out");
  INFO("sim: " << out << ReadFile(log + ".sim.err") << "\nwbcd: " << ReadFile(log + ".daemon.err"));
  REQUIRE(watcher.killed);
  CHECK(watcher.last_utime >= 11500000);
  CHECK(watcher.lowest_before_kill < watcher.start_z - 0.01);  // it was squatting
  CHECK(watcher.lowest_after_kill > 0.8 * watcher.start_z);    // and stayed up
  CHECK(out.find("fallen=0 ") != std::string::npos);
}

// --plan: the planner's advice on references, from its own thread, while
// the daemon keeps ticking: a hand 5 cm down is feasible, 1 m ahead is not.
// (The squat stack refuses a target 1 m from the current one: this test's
// stack lets it through, to the planner.)
TEST_CASE("wbcd --plan answers hand references on WBC_PLAN, feasible or not, and keeps ticking",
          "[daemon][process]") {
  const std::string url = BusUrl(7758);
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd_plan";
  const std::string stack = log + ".stack.yaml";
  std::ofstream(stack) << "extends: " << wbc::test::SourcePath("controllers/config/coman_squat.yaml")
                       << "\nreferences: {max_target_step_m: 2.0}\n";
  DaemonAndSim processes(
      url, log, {"--stack", stack, "--plan", wbc::test::SourcePath("controllers/config/coman_feasibility_plan.yaml")},
      "5");
  ChildGuard& sim = processes.sim;
  auto robot = wbc::test::LoadComan(false);
  struct Watcher {
    wbc::model::RobotModel* robot;
    lcm::LCM* lcm;
    int sent = 0;
    int statuses_after_answer = 0;
    std::map<int64_t, wbc::plan_check_t> answers;
    void Send(const wbc::robot_state_t& s, const Eigen::Vector3d& offset, int8_t kind) {
      wbc::task_reference_t r = ReferenceFromState(robot, s, "left_wrist", "l_wrist", offset, kind, 1.0);
      r.utime = 1000 + sent;  // the answer names it
      lcm->publish("WBC_REFERENCE", &r);
      ++sent;
    }
    void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::robot_state_t s{};
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &s) != wbc::lcmtypes::DecodeStatus::kOk)
        return;
      if (sent == 0 && s.utime >= 500000) Send(s, {0, 0, -0.05}, wbc::task_reference_t::KIND_TRAJECTORY);
      if (sent == 1 && s.utime >= 3000000) Send(s, {1.0, 0, 0}, wbc::task_reference_t::KIND_POSE);
    }
    void OnPlan(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::plan_check_t c{};
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &c) == wbc::lcmtypes::DecodeStatus::kOk)
        answers[c.reference_utime] = c;
    }
    void OnStatus(const lcm::ReceiveBuffer*, const std::string&) {
      if (!answers.empty()) ++statuses_after_answer;
    }
  } watcher{robot.get(), &lcm, 0, 0, {}};
  lcm.subscribe("WBC_STATE", &Watcher::OnState, &watcher);
  lcm.subscribe("WBC_PLAN", &Watcher::OnPlan, &watcher);
  lcm.subscribe("WBC_STATUS", &Watcher::OnStatus, &watcher);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(40);
  while (waitpid(sim.pid, nullptr, WNOHANG) == 0 && std::chrono::steady_clock::now() < deadline) {
    lcm.handleTimeout(20);
  }
  INFO("wbcd: " << ReadFile(log + ".daemon.err"));
  REQUIRE(watcher.sent == 2);
  REQUIRE(watcher.answers.count(1000) == 1);
  REQUIRE(watcher.answers.count(1001) == 1);
  const wbc::plan_check_t& down = watcher.answers[1000];
  const wbc::plan_check_t& ahead = watcher.answers[1001];
  CHECK(down.task == "left_wrist");
  CHECK(down.feasible);
  CHECK(down.max_residual <= 1e-3);
  CHECK_FALSE(ahead.feasible);
  CHECK(ahead.max_residual > 0.1);
  CHECK(watcher.statuses_after_answer > 500);  // the tick went on at 1 kHz
}

// The sim dies mid-move and a new one starts (a new session, its clock from
// 0): wbcd starts over on it, with the targets captured from the new
// robot, and does not replay the interrupted move on the new clock.
TEST_CASE("wbcd starts over on a restarted sim's session and does not replay the interrupted move",
          "[daemon][process]") {
  const std::string url = BusUrl(7759);
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  const std::string log = std::string(WBC_BINARY_DIR) + "/wbcd_new_session";
  DaemonAndSim processes(url, log, {}, "30");
  auto robot = wbc::test::LoadComan(false);
  struct Watcher {
    wbc::model::RobotModel* robot;
    lcm::LCM* lcm;
    int64_t session = 0;
    int sessions = 0;
    bool sent = false;
    double wrist_z_start = 0.0;          // the new session's first state
    double wrist_z_lowest_new = 1e9;     // over the new session
    double wrist_z_before_kill = 1e9;
    int64_t new_session_utime = 0;
    double WristZ(const wbc::robot_state_t& s) { return MeasuredFramePose(robot, s, "l_wrist").translation().z(); }
    void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::robot_state_t s{};
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &s) != wbc::lcmtypes::DecodeStatus::kOk)
        return;
      if (s.session != session) {
        session = s.session;
        ++sessions;
        if (sessions == 2) wrist_z_start = WristZ(s);
      }
      if (sessions == 1) {
        if (!sent && s.utime >= 500000) {  // the left hand 0.15 m down over 3 s
          wbc::task_reference_t r = ReferenceFromState(robot, s, "left_wrist", "l_wrist", {0, 0, -0.15},
                                                       wbc::task_reference_t::KIND_TRAJECTORY, 3.0);
          lcm->publish("WBC_REFERENCE", &r);
          sent = true;
        }
        wrist_z_before_kill = WristZ(s);
      } else {
        new_session_utime = s.utime;
        wrist_z_lowest_new = std::min(wrist_z_lowest_new, WristZ(s));
      }
    }
  } watcher{robot.get(), &lcm};
  lcm.subscribe("WBC_STATE", &Watcher::OnState, &watcher);
  auto pump = [&](double seconds, const std::function<bool()>& done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < until && !done()) lcm.handleTimeout(20);
  };
  // Kill the sim 1 s into the 3 s move (the hand a third of the way down).
  pump(30.0, [&] { return watcher.sent; });
  pump(1.5, [] { return false; });
  kill(processes.sim.pid, SIGKILL);
  waitpid(processes.sim.pid, nullptr, 0);
  processes.sim.pid = -1;
  pump(0.5, [] { return false; });
  ChildGuard second{Spawn({WBC_SIM_PATH, "--realtime", "--duration", "4", "--lcm-url", url}, log + ".sim2.err",
                          log + ".sim2.out")};
  // The new session for 3 s of its time: the old move had 2 s left.
  pump(20.0, [&] { return watcher.new_session_utime >= 3000000; });
  INFO("wbcd: " << ReadFile(log + ".daemon.err"));
  REQUIRE(watcher.sessions == 2);
  REQUIRE(watcher.new_session_utime >= 3000000);
  // The new robot's hand stays where it started (the move was not replayed:
  // it would take it 0.1 m further down).
  INFO("wrist z at the new session's start " << watcher.wrist_z_start << " m, lowest after "
                                            << watcher.wrist_z_lowest_new << " m");
  CHECK(watcher.wrist_z_lowest_new > watcher.wrist_z_start - 0.01);
  CHECK_THAT(ReadFile(log + ".daemon.err"), Catch::Contains("new state session"));
}

}  // namespace
