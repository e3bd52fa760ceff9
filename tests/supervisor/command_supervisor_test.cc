#include "supervisor/command_supervisor.h"

#include <catch2/catch.hpp>

#include <limits>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "supervisor/command_inbox.h"
#include "tests/support/bus_fixtures.h"
#include "tests/supervisor/three_joints.h"

namespace wbc::supervisor {
namespace {

const std::vector<std::string>& kNames = test::kThreeJointNames;
const auto Config = test::ThreeJointConfig;

TEST_CASE("Supervisor holds home with default gains before any command", "[sim][watchdog]") {
  CommandSupervisor s(Config());
  const std::vector<double> q = {0.0, 0.0, 0.0};
  for (int64_t t : {int64_t{0}, int64_t{1000000}, int64_t{100000000}}) {
    const JointReference& r = s.Update(t, q.data());
    CHECK(s.mode() == SupervisorMode::kStartup);
    CHECK(r.q_ref == Config().home_q);
    CHECK(r.kp == Config().default_kp);
    CHECK(r.kd == Config().default_kd);
  }
  CHECK(s.expired_periods() == 0);
}

TEST_CASE("Supervisor: track, then expiry -> hold for as long as no command comes", "[sim][watchdog]") {
  CommandSupervisor s(Config());
  const std::vector<double> q = {0.05, 0.06, 0.07};
  auto cmd = test::MakeCommand(kNames, 0.5, 100.0, 2.0);
  cmd.tau_ff = {1.0, 2.0, 3.0};
  cmd.qd_ref = {0.1, 0.1, 0.1};
  s.Accept(cmd, 1000000, q.data());

  // Fresh: the command as sent, up to and including the expiry age.
  for (int64_t t : {int64_t{1000000}, int64_t{1050000}}) {
    const JointReference& r = s.Update(t, q.data());
    CHECK(s.mode() == SupervisorMode::kTrack);
    CHECK(r.q_ref == cmd.q_ref);
    CHECK(r.tau_ff == cmd.tau_ff);
    CHECK(r.kp == cmd.kp);
  }
  // Just older than the expiry: hold the last commanded position, gains kept.
  const JointReference& hold = s.Update(1050001, q.data());
  CHECK(s.mode() == SupervisorMode::kExpiredHold);
  CHECK(hold.q_ref == cmd.q_ref);
  CHECK(hold.qd_ref == std::vector<double>(3, 0.0));
  CHECK(hold.tau_ff == std::vector<double>(3, 0.0));
  CHECK(hold.kp == cmd.kp);
  CHECK(hold.kd == cmd.kd);
  CHECK(s.expired_periods() == 1);
  // Still holding, stiff, long after: a held humanoid stands, a damped one falls.
  for (int64_t t : {int64_t{1550001}, int64_t{9000000}}) {
    const JointReference& held = s.Update(t, q.data());
    CHECK(s.mode() == SupervisorMode::kExpiredHold);
    CHECK(held.q_ref == cmd.q_ref);
    CHECK(held.kp == cmd.kp);
  }
  CHECK(s.expired_periods() == 1);

  // A new command ends the expired period; a second expiry counts again.
  s.Accept(cmd, 9000000, q.data());
  CHECK(s.Update(9000000, q.data()).kp == cmd.kp);
  CHECK(s.mode() == SupervisorMode::kTrack);
  s.Update(9060000, q.data());
  CHECK(s.mode() == SupervisorMode::kExpiredHold);
  CHECK(s.expired_periods() == 2);
}

TEST_CASE("Supervisor: expired hold falls back to default gains where kp was 0",
          "[sim][watchdog]") {
  CommandSupervisor s(Config());
  const std::vector<double> q = {0.0, 0.0, 0.0};
  auto cmd = test::MakeCommand(kNames, 0.4, 0.0, 0.0);  // pure torque command
  cmd.tau_ff = {5.0, 5.0, 1.0};
  s.Accept(cmd, 0, q.data());
  const JointReference& r = s.Update(60000, q.data());
  CHECK(s.mode() == SupervisorMode::kExpiredHold);
  CHECK(r.kp == Config().default_kp);
  CHECK(r.kd == Config().default_kd);
  CHECK(r.q_ref == cmd.q_ref);
  CHECK(r.tau_ff == std::vector<double>(3, 0.0));
}

TEST_CASE("Supervisor: MODE_HOLD keeps the last position, MODE_DAMP zeroes kp",
          "[sim][watchdog]") {
  CommandSupervisor s(Config());
  const std::vector<double> q = {0.01, 0.02, 0.03};
  SECTION("hold as the first command holds the measured position") {
    auto hold = test::MakeCommand(kNames, 9.0, 80.0, 1.0);
    hold.mode = wbc::joint_command_t::MODE_HOLD;
    s.Accept(hold, 0, q.data());
    const JointReference& r = s.Update(0, q.data());
    CHECK(s.mode() == SupervisorMode::kHold);
    CHECK(r.q_ref == q);
    CHECK(r.kp == hold.kp);
  }
  SECTION("hold after track keeps the tracked position, ignores its own q_ref") {
    s.Accept(test::MakeCommand(kNames, 0.5), 0, q.data());
    auto hold = test::MakeCommand(kNames, 9.0, 80.0, 1.0);
    hold.mode = wbc::joint_command_t::MODE_HOLD;
    hold.tau_ff = {3.0, 3.0, 3.0};
    s.Accept(hold, 1000, q.data());
    const JointReference& r = s.Update(1000, q.data());
    CHECK(r.q_ref == std::vector<double>(3, 0.5));
    CHECK(r.tau_ff == std::vector<double>(3, 0.0));
    CHECK(r.kp == hold.kp);
  }
  SECTION("damp, and its expiry keeps damping") {
    auto damp = test::MakeCommand(kNames, 0.5, 80.0, 3.0);
    damp.mode = wbc::joint_command_t::MODE_DAMP;
    s.Accept(damp, 0, q.data());
    CHECK(s.Update(0, q.data()).kp == std::vector<double>(3, 0.0));
    CHECK(s.reference().kd == damp.kd);
    s.Update(100000, q.data());
    CHECK(s.mode() == SupervisorMode::kExpiredDamp);
    CHECK(s.reference().kp == std::vector<double>(3, 0.0));
    CHECK(s.expired_periods() == 1);
  }
}

TEST_CASE("Supervisor: a fall damps, latched, whatever the mode and whatever comes after",
          "[sim][watchdog]") {
  const std::vector<double> q = {0.05, 0.06, 0.07};
  const auto track = test::MakeCommand(kNames, 0.5, 100.0, 0.0);  // kd 0: default kd when fallen
  SECTION("while tracking") {
    CommandSupervisor s(Config());
    s.Accept(track, 0, q.data());
    s.SetFallen(q.data());
    const JointReference& r = s.Update(1000, q.data());
    CHECK(s.mode() == SupervisorMode::kFallenDamp);
    CHECK(r.kp == std::vector<double>(3, 0.0));
    CHECK(r.kd == Config().default_kd);
    CHECK(r.q_ref == q);
    CHECK(r.tau_ff == std::vector<double>(3, 0.0));
    // Commands no longer stiffen it, however long it lies there.
    s.Accept(track, 2000, q.data());
    CHECK(s.Update(10000000, q.data()).kp == std::vector<double>(3, 0.0));
    CHECK(s.mode() == SupervisorMode::kFallenDamp);
    CHECK(s.ignored_commands() == 1);
  }
  SECTION("before any command") {
    CommandSupervisor s(Config());
    s.SetFallen(q.data());
    CHECK(s.Update(0, q.data()).kp == std::vector<double>(3, 0.0));
    CHECK(s.mode() == SupervisorMode::kFallenDamp);
  }
}

TEST_CASE("Supervisor: an e-stop damps and ignores commands until a reset, which holds in place",
          "[sim][watchdog]") {
  CommandSupervisor s(Config());
  const std::vector<double> q = {0.05, 0.06, 0.07};
  const auto track = test::MakeCommand(kNames, 0.5, 100.0, 2.0);
  s.Accept(track, 0, q.data());
  s.SetEstop(q.data());
  CHECK(s.mode() == SupervisorMode::kEstopDamp);
  CHECK(s.Update(1000, q.data()).kp == std::vector<double>(3, 0.0));
  CHECK(s.reference().kd == track.kd);
  s.Accept(track, 2000, q.data());  // ignored: still damping, however long
  CHECK(s.Update(5000000, q.data()).kp == std::vector<double>(3, 0.0));
  CHECK(s.ignored_commands() == 1);
  CHECK(s.estops() == 1);
  // The reset holds the measured position, stiff, without a jump, until a command.
  const std::vector<double> q_now = {0.2, 0.1, 0.0};
  s.ResetEstop(q_now.data());
  const JointReference& held = s.Update(5001000, q_now.data());
  CHECK(held.q_ref == q_now);
  CHECK(held.kp == Config().default_kp);
  CHECK(held.qd_ref == std::vector<double>(3, 0.0));
  s.Accept(track, 5002000, q_now.data());
  CHECK(s.mode() == SupervisorMode::kTrack);
  // A fall outranks an e-stop, and a reset does not undo it.
  s.SetFallen(q.data());
  s.SetEstop(q.data());
  s.ResetEstop(q.data());
  CHECK(s.mode() == SupervisorMode::kFallenDamp);
  CHECK(s.estops() == 1);
}

TEST_CASE("Inbox: a command must answer one of the last states published", "[sim][watchdog]") {
  CommandSupervisor s(Config());
  CommandInbox inbox(kNames, &s, 50);
  const std::vector<double> q = {0.0, 0.0, 0.0};
  inbox.SetNow(0, q.data());
  std::vector<uint8_t> bytes;
  auto send = [&](int64_t state_seq) {
    auto cmd = test::MakeCommand(kNames, 0.0, 100.0, 2.0);
    cmd.state_seq = state_seq;
    REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &bytes) > 0);
    return inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size()));
  };
  // Before any state went out nothing moves the robot (the start guard).
  const auto early = send(0);
  CHECK_FALSE(early.accepted);
  REQUIRE(early.new_problem != nullptr);
  CHECK_THAT(*early.new_problem, Catch::Contains("before any state was published"));
  CHECK(s.mode() == SupervisorMode::kStartup);
  inbox.SetLastPublished(100);
  CHECK(send(100).accepted);
  CHECK(send(50).accepted);       // 50 states old: the oldest taken
  CHECK_FALSE(send(49).accepted);  // older: a stale or replayed answer
  CHECK_FALSE(send(101).accepted);  // answers a state not sent yet
  CHECK(inbox.rejected() == 3);
}

TEST_CASE("Inbox: one sender owns the stream until its commands expire", "[sim][watchdog]") {
  CommandSupervisor s(Config());  // expiry 50 ms
  CommandInbox inbox(kNames, &s, 1000);
  const std::vector<double> q = {0.0, 0.0, 0.0};
  std::vector<uint8_t> bytes;
  auto send = [&](int64_t sender, double q_ref, int64_t now_us) {
    inbox.SetNow(now_us, q.data());
    inbox.SetLastPublished(now_us / 1000);
    auto cmd = test::MakeCommand(kNames, q_ref, 100.0, 2.0);
    cmd.sender = sender;
    cmd.state_seq = now_us / 1000;
    REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &bytes) > 0);
    return inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size())).accepted;
  };
  CHECK(send(11, 0.001, 0));
  CHECK_FALSE(send(22, 0.002, 1000));  // a second daemon on the bus
  CHECK(send(11, 0.002, 2000));
  CHECK(s.reference().q_ref[0] == 0.002);
  CHECK_FALSE(send(22, 0.003, 52000));  // 50 ms after the owner's last: still fresh
  CHECK(inbox.foreign() == 2);
  // The owner went quiet past the expiry: the robot held, another may take over.
  s.Update(60000, q.data());
  CHECK(s.mode() == SupervisorMode::kExpiredHold);
  CHECK(send(22, 0.003, 60000));
  CHECK(s.mode() == SupervisorMode::kTrack);
  CHECK_FALSE(send(11, 0.004, 61000));
}

TEST_CASE("Supervisor: a tracked q_ref is clamped into the joint limits and to v_max per period",
          "[sim][watchdog]") {
  SupervisorConfig c = Config();
  c.q_min = {-1.0, -1.0, -1.0};
  c.q_max = {1.0, 1.0, 0.2};
  c.v_max = {4.0, 4.0, 4.0};
  c.dt_s = 0.001;
  CommandSupervisor s(c);
  const std::vector<double> q = {0.0, 0.0, 0.25};  // joint c measured beyond its limit
  auto cmd = test::MakeCommand(kNames, 0.0, 100.0, 2.0);
  cmd.q_ref = {0.002, 0.5, 0.5};
  s.Accept(cmd, 0, q.data());  // from the measured q: a step of 4 mrad at most
  CHECK(s.reference().q_ref[0] == 0.002);
  CHECK(s.reference().q_ref[1] == Approx(0.004));
  // Measured beyond its limit, farther than a step: towards it at v_max.
  CHECK(s.reference().q_ref[2] == Approx(0.246));
  CHECK(s.clamped_commands() == 1);
  CHECK(s.clamped_joints() == 2);
  s.Accept(cmd, 1000, q.data());  // from the last reference
  CHECK(s.reference().q_ref[1] == Approx(0.008));
  CHECK(s.reference().q_ref[2] == Approx(0.242));
  CHECK(s.clamped_commands() == 2);
}

TEST_CASE("Supervisor: gains and feed-forward are clamped into their bounds in every mode",
          "[sim][watchdog]") {
  SupervisorConfig c = Config();
  c.kp_max = {500.0, 500.0, 500.0};
  c.kd_max = {10.0, 10.0, 10.0};
  c.tau_ff_max = {5.0, 5.0, 5.0};
  c.tau_limit = {20.0, 30.0, 40.0};
  CommandSupervisor s(c);
  CHECK(s.reference().tau_limit == c.tau_limit);  // from the start, whatever comes
  const std::vector<double> q(3, 0.0);
  auto cmd = test::MakeCommand(kNames, 0.0, 100.0, 2.0);
  cmd.kp = {100.0, 9000.0, 500.0};
  cmd.kd = {2.0, 50.0, 10.0};
  cmd.tau_ff = {1.0, -8.0, 6.0};
  s.Accept(cmd, 0, q.data());
  CHECK(s.reference().kp == std::vector<double>{100.0, 500.0, 500.0});
  CHECK(s.reference().kd == std::vector<double>{2.0, 10.0, 10.0});
  CHECK(s.reference().tau_ff == std::vector<double>{1.0, -5.0, 5.0});
  CHECK(s.clamped_gains() == 1);
  cmd.mode = wbc::joint_command_t::MODE_DAMP;
  s.Accept(cmd, 1000, q.data());
  CHECK(s.reference().kd[1] == 10.0);
  CHECK(s.clamped_gains() == 2);
  cmd = test::MakeCommand(kNames, 0.0, 100.0, 2.0);  // within the bounds: not counted
  s.Accept(cmd, 2000, q.data());
  CHECK(s.clamped_gains() == 2);
  CHECK(s.reference().tau_limit == c.tau_limit);
  c.tau_limit = {1.0};
  CHECK_THROWS_AS(CommandSupervisor(c), std::invalid_argument);
}

TEST_CASE("Inbox: a flood of distinct bad joint names keeps a bounded set of texts",
          "[sim][watchdog]") {
  CommandSupervisor s(Config());
  CommandInbox inbox(kNames, &s, 50);
  const std::vector<double> q = {0.0, 0.0, 0.0};
  inbox.SetNow(0, q.data());
  inbox.SetLastPublished(0);
  std::vector<uint8_t> bytes;
  int reported = 0;
  for (int k = 0; k < 1000; ++k) {
    auto cmd = test::MakeCommand({"a", "b", "invented_" + std::to_string(k)});
    REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &bytes) > 0);
    const auto result = inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size()));
    CHECK_FALSE(result.accepted);
    reported += result.new_problem != nullptr;
  }
  CHECK(reported == static_cast<int>(CommandInbox::kMaxReported));
  CHECK(inbox.rejected() == 1000);
  CHECK(inbox.unreported() == 1000 - static_cast<int>(CommandInbox::kMaxReported));
}

TEST_CASE("Inbox: rejected payloads change nothing that is applied", "[sim][watchdog]") {
  CommandSupervisor s(Config());
  CommandInbox inbox(kNames, &s, 50);
  const std::vector<double> q = {0.0, 0.0, 0.0};
  inbox.SetNow(0, q.data());
  inbox.SetLastPublished(0);
  std::vector<uint8_t> bytes;

  auto good = test::MakeCommand(kNames, 0.5, 100.0, 2.0);
  REQUIRE(wbc::lcmtypes::EncodeMessage(good, &bytes) > 0);
  REQUIRE(inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size())).accepted);
  const JointReference before = s.Update(0, q.data());

  inbox.SetNow(10000, q.data());
  auto nan = test::MakeCommand(kNames, 0.9, 10.0, 1.0);
  nan.tau_ff[1] = std::numeric_limits<double>::quiet_NaN();
  REQUIRE(wbc::lcmtypes::EncodeMessage(nan, &bytes) > 0);
  auto first = inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size()));
  CHECK_FALSE(first.accepted);
  REQUIRE(first.new_problem != nullptr);
  // The same problem again is not reported a second time.
  CHECK(inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size())).new_problem == nullptr);

  auto reordered = test::MakeCommand({"b", "a", "c"}, 0.9, 10.0, 1.0);
  REQUIRE(wbc::lcmtypes::EncodeMessage(reordered, &bytes) > 0);
  CHECK(inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size())).new_problem != nullptr);
  const uint8_t garbage[] = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  CHECK_FALSE(inbox.HandlePayload(garbage, sizeof(garbage)).accepted);

  const JointReference& after = s.Update(10000, q.data());
  CHECK(s.mode() == SupervisorMode::kTrack);
  CHECK(after.q_ref == before.q_ref);
  CHECK(after.tau_ff == before.tau_ff);
  CHECK(after.kp == before.kp);
  CHECK(inbox.received() == 5);
  CHECK(inbox.rejected() == 4);
  // Rejected commands do not refresh the watchdog: the good one expires.
  s.Update(50001, q.data());
  CHECK(s.mode() == SupervisorMode::kExpiredHold);
}

}  // namespace
}  // namespace wbc::supervisor
