// Process-level tests of the wbc-sim executable: --help and a bad option,
// and lockstep runs answered over LCM by a tiny client in this test; with
// --key, forged and replayed commands refused while signed ones drive.

#include <signal.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <chrono>
#include <deque>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "supervisor/message_auth.h"
#include "tests/support/bus_fixtures.h"
#include "tests/support/child.h"
#include "tests/support/key_file.h"
#include "tests/support/program_run.h"

namespace {

using wbc::test::Child;

#ifndef WBC_SIM_EXE
#error "WBC_SIM_EXE must be the path of the wbc-sim executable"
#endif

std::string LogBase(const std::string& name) {
  return std::string(WBC_BINARY_DIR) + "/tests/sim/" + name;
}

TEST_CASE("wbc-sim --help exits 0 and prints the usage", "[sim][process]") {
  Child child({WBC_SIM_EXE, "--help"}, LogBase("help"));
  REQUIRE(child.started());
  REQUIRE(child.WaitFor(20.0));
  CHECK(child.exit_code() == 0);
  CHECK(child.Out().find("--lockstep") != std::string::npos);
  CHECK(child.Out().find("Exit status:") != std::string::npos);
}

TEST_CASE("wbc-sim with a bad option exits 2 with an error and the usage", "[sim][process]") {
  Child child({WBC_SIM_EXE, "--no-such-option"}, LogBase("bad_option"));
  REQUIRE(child.started());
  REQUIRE(child.WaitFor(20.0));
  CHECK(child.exit_code() == 2);
  CHECK(child.Err().find("--no-such-option") != std::string::npos);
  CHECK(child.Err().find("usage") != std::string::npos);
}

TEST_CASE("wbc-sim refuses --model, naming --mjcf, with exit status 2", "[sim][process]") {
  const auto run = wbc::test::RunProgram(
      {WBC_SIM_EXE, "--model", wbc::test::ScenePath(), "--lcm-url", "memq://"}, 20.0);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--model is now --mjcf"));
}

TEST_CASE("wbc-sim refuses a --torque-limit naming no joint with exit status 2", "[sim][process]") {
  const auto run = wbc::test::RunProgram(
      {WBC_SIM_EXE, "--torque-limit", "Knee=3", "--lcm-url", "memq://"}, 20.0);
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains("--torque-limit: no joint 'Knee' in the URDF"));
}

TEST_CASE("wbc-sim with an invalid MJCF or URDF exits 2 naming the file", "[sim][process]") {
  const wbc::test::TemporaryFile bad_xml("wbc_sim_bad.xml", "<robot name='x'><link name=\n");
  for (const std::string option : {"--mjcf", "--urdf"}) {
    const auto run = wbc::test::RunProgram(
        {WBC_SIM_EXE, option, bad_xml.path(), "--fast", "--duration", "0.01", "--lcm-url",
         "memq://"},
        20.0);
    INFO(option << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(bad_xml.path()));
    CHECK(run.out.empty());  // no summary: it never ran
  }
}

bool Decode(const lcm::ReceiveBuffer* rbuf, wbc::robot_state_t* state) {
  return wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), state) ==
         wbc::lcmtypes::DecodeStatus::kOk;
}

// Answers every state on `lcm` with a MODE_TRACK command holding the
// measured pose (or the first one, hold_first_pose), up to answer_until_us.
struct Answerer {
  explicit Answerer(lcm::LCM* lcm) : lcm(lcm), names(wbc::test::UrdfJointNames()) {
    lcm->subscribe("WBC_STATE", &Answerer::OnState, this);
  }

  lcm::LCM* lcm;
  int64_t states = 0;
  int64_t next_seq = 0;  // the seq the next state must carry
  bool in_order = true;
  bool names_ok = true;
  int64_t last_utime = -1;
  wbc::joint_command_t cmd;
  const std::vector<std::string> names;
  int64_t answer_until_us = -1;  // >= 0: no answer to states from this sim time on
  bool hold_first_pose = false;   // command the first state's pose, not each state's
  std::vector<double> first_q;
  wbc::supervisor::MessageAuthenticator* signer = nullptr;  // signs the answers (--key)

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t state{};
    if (!Decode(rbuf, &state)) return;
    if (answer_until_us >= 0 && state.utime >= answer_until_us) return;
    ++states;
    if (state.seq != next_seq) in_order = false;
    next_seq = state.seq + 1;
    if (state.joint_name != names) names_ok = false;
    last_utime = state.utime;
    cmd = wbc::test::MakeCommand(names, 0.0, 300.0, 5.0);
    if (first_q.empty()) first_q = state.q;
    cmd.q_ref = hold_first_pose ? first_q : state.q;
    cmd.seq = states;
    cmd.state_seq = state.seq;
    cmd.utime = state.utime;
    if (signer != nullptr) signer->Sign(&cmd);
    lcm->publish("WBC_COMMAND", &cmd);
  }
};

// Handles `lcm`'s messages (calling between() after each wait of up to
// wait_ms) until the child exits or 20 s have passed, then what is still
// queued. Returns whether the child exited (~Child kills it otherwise).
template <class Between>
bool PumpUntilExit(Child& child, lcm::LCM& lcm, int wait_ms, Between between) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!child.Poll() && std::chrono::steady_clock::now() < end) {
    lcm.handleTimeout(wait_ms);
    between();
  }
  while (lcm.handleTimeout(0) > 0) {
  }
  return child.Poll();
}

TEST_CASE("wbc-sim --lockstep runs the right number of steps, answered over LCM",
          "[sim][process]") {
  const std::string url = "udpm://239.255.76.67:7701?ttl=0";
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Answerer answerer(&lcm);

  // A generous per-state timeout keeps "no lockstep timeout" independent of
  // machine load; a sim that never sees the answers still hits the 20 s bound.
  Child child({WBC_SIM_EXE, "--lockstep", "--duration", "0.2", "--lcm-url", url,
               "--lockstep-timeout-ms", "1000", "--mjcf", wbc::test::ScenePath()},
              LogBase("lockstep"));
  REQUIRE(child.started());
  const bool exited = PumpUntilExit(child, lcm, 10, [] {});
  INFO("stdout: " << child.Out() << "\nstderr: " << child.Err());
  REQUIRE(exited);
  CHECK(child.exit_code() == 0);
  CHECK(answerer.states == 200);
  CHECK(answerer.in_order);
  CHECK(answerer.names_ok);
  CHECK(answerer.last_utime == 199000);
  const std::string out = child.Out();
  CHECK(out.find("steps=200 ") != std::string::npos);
  CHECK(out.find("commands=200 ") != std::string::npos);
  CHECK(out.find("rejected=0 ") != std::string::npos);
  CHECK(out.find("lockstep_timeouts=0 ") != std::string::npos);
  CHECK(out.find("expired_periods=0 ") != std::string::npos);
}

// A forger on the bus, for --key: answers each state before the Answerer
// (subscribe it first) with an unsigned command and one signed with another
// key, both claiming the Answerer's sender (1) with a far larger seq and
// another pose, then sends the last genuine command it saw again (a replay,
// its state still recent).
struct Forger {
  Forger(lcm::LCM* lcm, wbc::supervisor::MessageAuthenticator* other_key)
      : lcm(lcm), other_key(other_key), names(wbc::test::UrdfJointNames()) {
    lcm->subscribe("WBC_STATE", &Forger::OnState, this);
    lcm->subscribe("WBC_COMMAND", &Forger::OnCommand, this);
  }

  static constexpr int64_t kForgedSeq = 1000000000;
  lcm::LCM* lcm;
  wbc::supervisor::MessageAuthenticator* other_key;
  const std::vector<std::string> names;
  std::vector<uint8_t> genuine;  // the last genuine command's bytes
  int64_t forged = 0, replays = 0;

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t state{};
    if (!Decode(rbuf, &state)) return;
    auto cmd = wbc::test::MakeCommand(names, 0.3, 300.0, 5.0);
    cmd.seq = kForgedSeq + state.seq;
    cmd.state_seq = state.seq;
    cmd.utime = state.utime;
    lcm->publish("WBC_COMMAND", &cmd);
    REQUIRE(other_key->Sign(&cmd));
    lcm->publish("WBC_COMMAND", &cmd);
    forged += 2;
    if (!genuine.empty()) {
      lcm->publish("WBC_COMMAND", genuine.data(), static_cast<unsigned>(genuine.size()));
      ++replays;
    }
  }
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::joint_command_t cmd;
    const int size = static_cast<int>(rbuf->data_size);
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, size, &cmd) == wbc::lcmtypes::DecodeStatus::kOk &&
        cmd.auth_tag_size > 0 && cmd.seq < kForgedSeq) {
      const auto* bytes = static_cast<const uint8_t*>(rbuf->data);
      genuine.assign(bytes, bytes + size);
    }
  }
};

TEST_CASE("wbc-sim --key takes signed commands only: forged and replayed ones are refused",
          "[sim][process][auth]") {
  const std::string url = "udpm://239.255.76.67:7755?ttl=0";
  const wbc::test::KeyFile key_file("sim_key", wbc::test::RawKey(1));
  wbc::supervisor::MessageAuthenticator key(
      wbc::supervisor::LoadCommandKey(key_file.path()));
  wbc::supervisor::MessageAuthenticator other_key(
      wbc::supervisor::CommandKey(std::array<uint8_t, 32>{1, 2, 3}));
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Forger forger(&lcm, &other_key);  // first: its commands go out before the answer
  Answerer answerer(&lcm);
  answerer.signer = &key;
  struct Status {
    wbc::supervisor_status_t last{};
    int received = 0;
    void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &last) ==
          wbc::lcmtypes::DecodeStatus::kOk)
        ++received;
    }
  } status;
  lcm.subscribe("WBC_SUPERVISOR", &Status::OnStatus, &status);

  // Lockstep: a forged answer must not make the sim step on (no timeouts
  // with a generous per-state wait), the genuine one must.
  Child child({WBC_SIM_EXE, "--key", key_file.path(), "--lockstep", "--duration", "0.2",
               "--lcm-url", url, "--lockstep-timeout-ms", "1000", "--mjcf",
               wbc::test::ScenePath()},
              LogBase("key"));
  REQUIRE(child.started());
  const bool exited = PumpUntilExit(child, lcm, 10, [] {});
  const std::string out = child.Out();
  using wbc::test::SummaryField;
  INFO("stdout: " << out << "\nstderr: " << child.Err());
  REQUIRE(exited);
  CHECK(child.exit_code() == 0);
  CHECK(answerer.states == 200);
  CHECK(forger.forged == 400);
  CHECK(forger.replays > 100);  // the genuine command of state k came back before state k + 1
  CHECK(SummaryField(out, "steps") == 200);
  CHECK(SummaryField(out, "lockstep_timeouts") == 0);
  // Every genuine answer accepted, every forgery and replay refused.
  CHECK(SummaryField(out, "commands") - SummaryField(out, "rejected") == 200);
  CHECK(SummaryField(out, "unauthenticated") == forger.forged);
  CHECK(SummaryField(out, "replayed") == forger.replays);
  CHECK(SummaryField(out, "rejected") == forger.forged + forger.replays);
  CHECK(SummaryField(out, "foreign") == 0);
  CHECK_THAT(child.Err(), Catch::Contains("without an authentication tag"));
  CHECK_THAT(child.Err(), Catch::Contains("does not verify"));
  CHECK_THAT(child.Err(), Catch::Contains("a replay"));
  // WBC_SUPERVISOR said so while it ran.
  REQUIRE(status.received > 0);
  CHECK(status.last.mode == wbc::supervisor_status_t::MODE_TRACK);
  CHECK(status.last.unauthenticated > 0);
  CHECK(status.last.replayed > 0);
  CHECK(status.last.rejected == status.last.unauthenticated + status.last.replayed);
}

TEST_CASE("wbc-sim with a bad --key file exits 2 with the reason", "[sim][process][auth]") {
  const wbc::test::KeyFile open_key("sim_open_key", wbc::test::RawKey(), 0644);
  const wbc::test::KeyFile short_key("sim_short_key", "abc");
  for (const auto* file : {&open_key, &short_key}) {
    const auto run = wbc::test::RunProgram(
        {WBC_SIM_EXE, "--key", file->path(), "--fast", "--duration", "0.01", "--lcm-url",
         "memq://"},
        20.0);
    INFO("stderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains("--key: key file '" + file->path() + "'"));
    CHECK(run.out.empty());  // never ran
  }
}

// A second client for --lockstep-ack: acknowledges each state only after
// `delay` of wall time (from the test's main loop), and never state `skip`.
// Records whether each state arrived after the previous one's ack was sent.
struct Acker {
  Acker(lcm::LCM* lcm, int64_t skip) : lcm(lcm), skip(skip) {
    lcm->subscribe("WBC_STATE", &Acker::OnState, this);
  }

  lcm::LCM* lcm;
  const int64_t skip;
  const std::chrono::milliseconds delay{2};
  int64_t last_acked = -1;
  int64_t states = 0;
  int64_t early_states = 0;  // arrived before the previous state's ack
  struct Due {
    std::chrono::steady_clock::time_point at;
    wbc::state_ack_t ack{};
  };
  std::deque<Due> pending;

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t state{};
    if (!Decode(rbuf, &state)) return;
    ++states;
    if (state.seq > 0 && state.seq - 1 != skip && last_acked != state.seq - 1) ++early_states;
    wbc::state_ack_t ack{};
    ack.utime = state.utime;
    ack.state_seq = state.seq;
    pending.push_back({std::chrono::steady_clock::now() + delay, ack});
  }
  void SendDue() {
    while (!pending.empty() && pending.front().at <= std::chrono::steady_clock::now()) {
      const wbc::state_ack_t& ack = pending.front().ack;
      if (ack.state_seq != skip) {
        lcm->publish("WBC_STATE_ACK", &ack);
        last_acked = ack.state_seq;
      }
      pending.pop_front();
    }
  }
};

TEST_CASE("wbc-sim --lockstep --lockstep-ack waits for each state's acknowledgement",
          "[sim][process]") {
  const std::string url = "udpm://239.255.76.67:7702?ttl=0";
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Answerer answerer(&lcm);
  Acker acker(&lcm, /*skip=*/50);

  // The command comes at once, the acknowledgement 2 ms later: without the
  // wait for it, the next state would come before it. State 50 is never
  // acknowledged: one ack timeout of 300 ms, then the sim steps on.
  Child child({WBC_SIM_EXE, "--lockstep", "--lockstep-ack", "--duration", "0.1", "--lcm-url",
               url, "--lockstep-timeout-ms", "300", "--mjcf", wbc::test::ScenePath()},
              LogBase("lockstep_ack"));
  REQUIRE(child.started());
  const bool exited = PumpUntilExit(child, lcm, 1, [&] { acker.SendDue(); });
  INFO("stdout: " << child.Out() << "\nstderr: " << child.Err());
  REQUIRE(exited);
  CHECK(child.exit_code() == 0);
  CHECK(acker.states == 100);
  CHECK(acker.early_states == 0);
  const std::string out = child.Out();
  CHECK(out.find("steps=100 ") != std::string::npos);
  CHECK(out.find("lockstep_timeouts=0 ") != std::string::npos);
  CHECK(out.find("acks=99 ") != std::string::npos);
  CHECK(out.find("ack_timeouts=1 ") != std::string::npos);
}

// The controller dies: commands stop at 0.5 s of simulated time and never
// come back. The sim holds the last commanded position with its stiffness
// (it used to damp 0.5 s later, and the robot fell: waist 0.476 -> 0.229 m),
// so the robot still stands 10 s later.
TEST_CASE("wbc-sim holds the robot up when the commands stop for good", "[sim][process]") {
  const std::string url = "udpm://239.255.76.67:7703?ttl=0";
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Answerer answerer(&lcm);
  struct Heights {
    double start = -1.0, lowest_late = 1e9;
    int late_states = 0;
    void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::robot_state_t state{};
      if (!Decode(rbuf, &state)) return;
      if (start < 0) start = state.base_position[2];
      if (state.utime >= 1000000) {
        lowest_late = std::min(lowest_late, state.base_position[2]);
        ++late_states;
      }
    }
  } heights;
  lcm.subscribe("WBC_STATE", &Heights::OnState, &heights);
  answerer.answer_until_us = 500000;
  answerer.hold_first_pose = true;  // a controller keeping the robot standing
  Child child({WBC_SIM_EXE, "--fast", "--duration", "10.5", "--lcm-url", url, "--mjcf",
               wbc::test::ScenePath()},
              LogBase("commands_stop"));
  REQUIRE(child.started());
  const bool exited = PumpUntilExit(child, lcm, 1, [] {});
  INFO("stdout: " << child.Out() << "\nstderr: " << child.Err());
  REQUIRE(exited);
  CHECK(child.exit_code() == 0);
  REQUIRE(heights.late_states > 1000);  // most of the 9500 late states were received
  CHECK(heights.lowest_late > 0.9 * heights.start);
  const std::string out = child.Out();
  // At --fast the answers may lag more than the accepted 50 states, and
  // expire before 0.5 s too: at least the one period after the last.
  CHECK(out.find("expired_periods=0 ") == std::string::npos);
  CHECK(out.find("fallen=0 ") != std::string::npos);
}

// wbc-estop mid-run: the sim damps, says so, and ignores the commands that
// keep coming.
TEST_CASE("wbc-estop stops wbc-sim: damping, latched, commands ignored", "[sim][process]") {
  const std::string url = "udpm://239.255.76.67:7704?ttl=0";
  lcm::LCM lcm(url);
  REQUIRE(lcm.good());
  Answerer answerer(&lcm);
  answerer.hold_first_pose = true;
  struct Supervisor {
    std::vector<int> modes;  // as they change
    int64_t last_estops = 0, last_ignored = 0;
    void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      wbc::supervisor_status_t s;
      if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &s) !=
          wbc::lcmtypes::DecodeStatus::kOk)
        return;
      if (modes.empty() || modes.back() != s.mode) modes.push_back(s.mode);
      last_estops = s.estops;
      last_ignored = s.ignored;
    }
  } supervisor;
  lcm.subscribe("WBC_SUPERVISOR", &Supervisor::OnStatus, &supervisor);
  Child child({WBC_SIM_EXE, "--realtime", "--duration", "1.5", "--lcm-url", url, "--mjcf",
               wbc::test::ScenePath()},
              LogBase("estop"));
  REQUIRE(child.started());
  bool sent = false;
  int estop_rc = -1;
  const bool exited = PumpUntilExit(child, lcm, 1, [&] {
    if (!sent && answerer.last_utime >= 500000) {
      sent = true;
      estop_rc = std::system((std::string(WBC_ESTOP_EXE) + " --lcm-url '" + url +
                              "' --reason 'process test' > /dev/null")
                                 .c_str());
    }
  });
  INFO("stdout: " << child.Out() << "\nstderr: " << child.Err());
  REQUIRE(exited);
  CHECK(child.exit_code() == 0);
  REQUIRE(sent);
  CHECK(estop_rc == 0);
  CHECK(child.Err().find("e-stop at t = ") != std::string::npos);
  CHECK(child.Err().find("(process test): damping until a reset") != std::string::npos);
  const std::string out = child.Out();
  CHECK(out.find("estops=1 ") != std::string::npos);
  CHECK(out.find("ignored=0 ") == std::string::npos);  // the answers after the stop
  // The supervisor's status said so as it happened: track, e-stop, then
  // fallen (a damped robot does not stand); startup only if the first
  // answer came after the first step.
  using S = wbc::supervisor_status_t;
  // On a loaded machine an answer can come later than the expiry before the
  // stop: the supervisor then holds (EXPIRED_HOLD) until the next one, which
  // is tracking as well; what follows the stop must be exactly as here.
  std::vector<int> modes;
  for (int mode : supervisor.modes) {
    const bool tracking = mode == S::MODE_TRACK || mode == S::MODE_EXPIRED_HOLD;
    if (mode == S::MODE_STARTUP && modes.empty()) continue;
    if (tracking && !modes.empty() && modes.back() == S::MODE_TRACK) continue;
    modes.push_back(tracking ? S::MODE_TRACK : mode);
  }
  CHECK(modes == std::vector<int>{S::MODE_TRACK, S::MODE_ESTOP, S::MODE_FALLEN});
  CHECK(supervisor.last_estops == 1);
  CHECK(supervisor.last_ignored > 0);
}

TEST_CASE("wbc-estop: --help exits 0, bad usage 2, a sent stop 0", "[sim][process]") {
  const auto help = wbc::test::RunProgram({WBC_ESTOP_EXE, "--help"}, 20.0);
  CHECK(help.exit_code == 0);
  CHECK_THAT(help.out, Catch::Contains("Exit status"));
  const auto bad = wbc::test::RunProgram({WBC_ESTOP_EXE, "--stop-now"}, 20.0);
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("unknown option '--stop-now'"));
  CHECK(wbc::test::RunProgram({WBC_ESTOP_EXE, "--reason"}, 20.0).exit_code == 2);
  CHECK(wbc::test::RunProgram({WBC_ESTOP_EXE, "--reset=1"}, 20.0).exit_code == 2);
  const auto sent = wbc::test::RunProgram(
      {WBC_ESTOP_EXE, "--reset", "--reason=test", "--lcm-url=memq://"}, 20.0);
  CHECK(sent.exit_code == 0);
  CHECK_THAT(sent.out, Catch::Contains("RESET sent on WBC_ESTOP"));
}

}  // namespace
