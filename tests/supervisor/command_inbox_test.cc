// CommandInbox with a key: unsigned and wrongly signed commands are refused
// as unauthenticated (and answer no lockstep state), replayed and older seqs
// of the owner and the previous owner as replayed; without a key, commands
// are taken as before, tag or not.

#include "supervisor/command_inbox.h"

#include <catch2/catch.hpp>

#include <array>
#include <vector>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/bus_fixtures.h"
#include "tests/supervisor/three_joints.h"

namespace wbc::supervisor {
namespace {

const std::vector<std::string>& kNames = test::kThreeJointNames;
const auto Config = test::ThreeJointConfig;

CommandKey Key(uint8_t fill) {
  std::array<uint8_t, CommandKey::kSize> bytes{};
  bytes.fill(fill);
  return CommandKey(bytes);
}

// An inbox (keyed or not) at 1 kHz, answering state now_us / 1000.
struct Fixture {
  explicit Fixture(const MessageAuthenticator* receiver_auth)
      : supervisor(Config()), inbox(kNames, &supervisor, 50, receiver_auth) {}

  // Sends a command of `sender` with `seq` at now_us, answering the state
  // just published, signed by `signer` (nullptr: unsigned).
  CommandInbox::Result Send(int64_t sender, int64_t seq, int64_t now_us,
                            MessageAuthenticator* signer) {
    inbox.SetNow(now_us, q.data());
    inbox.SetLastPublished(now_us / 1000);
    auto cmd = test::MakeCommand(kNames, 0.0, 100.0, 2.0);
    cmd.sender = sender;
    cmd.seq = seq;
    cmd.state_seq = now_us / 1000;
    if (signer != nullptr) REQUIRE(signer->Sign(&cmd));
    REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &bytes) > 0);
    return inbox.HandlePayload(bytes.data(), static_cast<int>(bytes.size()));
  }
  // Lets the owner's commands expire by now_us.
  void Expire(int64_t now_us) { supervisor.Update(now_us, q.data()); }

  CommandSupervisor supervisor;
  CommandInbox inbox;
  const std::vector<double> q = {0.0, 0.0, 0.0};
  std::vector<uint8_t> bytes;
};

TEST_CASE("Inbox with a key: unsigned and wrongly signed commands are unauthenticated",
          "[supervisor][auth]") {
  MessageAuthenticator key(Key(1)), other(Key(2));
  Fixture f(&key);
  const auto unsigned_result = f.Send(7, 1, 0, nullptr);
  CHECK_FALSE(unsigned_result.accepted);
  REQUIRE(unsigned_result.new_problem != nullptr);
  CHECK_THAT(*unsigned_result.new_problem, Catch::Contains("without an authentication tag"));
  const auto other_result = f.Send(7, 2, 1000, &other);
  CHECK_FALSE(other_result.accepted);
  REQUIRE(other_result.new_problem != nullptr);
  CHECK_THAT(*other_result.new_problem, Catch::Contains("does not verify"));
  CHECK(f.supervisor.mode() == SupervisorMode::kStartup);  // nothing moved
  CHECK(f.Send(7, 3, 2000, &key).accepted);
  CHECK(f.inbox.unauthenticated() == 2);
  CHECK(f.inbox.rejected() == 2);
  CHECK(f.inbox.replayed() == 0);
  // The forger's commands are refused while the owner's are fresh and after.
  CHECK_FALSE(f.Send(7, 4, 3000, nullptr).accepted);
  f.Expire(100000);
  CHECK_FALSE(f.Send(8, 1, 100000, &other).accepted);
  CHECK(f.inbox.unauthenticated() == 4);
  CHECK(f.inbox.foreign() == 0);
}

TEST_CASE("Inbox with a key: a forged answer does not end a lockstep wait",
          "[supervisor][auth]") {
  MessageAuthenticator key(Key(1));
  Fixture f(&key);
  f.inbox.ExpectAnswerTo(5);
  f.Send(7, 1, 5000, nullptr);
  CHECK_FALSE(f.inbox.answered());
  f.Send(7, 1, 5000, &key);
  CHECK(f.inbox.answered());
}

TEST_CASE("Inbox with a key: a seq not above the sender's last accepted is a replay",
          "[supervisor][auth]") {
  MessageAuthenticator key(Key(1));
  Fixture f(&key);
  CHECK(f.Send(11, 10, 0, &key).accepted);
  const std::vector<uint8_t> recorded = f.bytes;
  CHECK(f.Send(11, 12, 1000, &key).accepted);  // gaps are fine
  // The recorded command again, as it was sent: still answering a recent state.
  const auto replay = f.inbox.HandlePayload(recorded.data(), static_cast<int>(recorded.size()));
  CHECK_FALSE(replay.accepted);
  REQUIRE(replay.new_problem != nullptr);
  CHECK_THAT(*replay.new_problem, Catch::Contains("a replay"));
  CHECK_FALSE(f.Send(11, 12, 2000, &key).accepted);  // the same seq
  CHECK_FALSE(f.Send(11, 11, 2000, &key).accepted);  // an older one
  CHECK(f.inbox.replayed() == 3);
  CHECK(f.Send(11, 13, 3000, &key).accepted);
  CHECK(f.inbox.unauthenticated() == 0);
}

TEST_CASE("Inbox with a key: the previous owner's seq is remembered, an older owner's not",
          "[supervisor][auth]") {
  MessageAuthenticator key(Key(1));
  Fixture f(&key);
  CHECK(f.Send(1, 100, 0, &key).accepted);  // sender 1 owns
  f.Expire(60000);
  CHECK(f.Send(2, 5, 60000, &key).accepted);  // 1 expired: 2 takes over
  // 1's old seq while 2 drives: a replay (before being foreign).
  CHECK_FALSE(f.Send(1, 100, 61000, &key).accepted);
  CHECK(f.inbox.replayed() == 1);
  CHECK_FALSE(f.Send(1, 101, 62000, &key).accepted);  // a fresh one: foreign
  CHECK(f.inbox.foreign() == 1);
  f.Expire(120000);
  CHECK_FALSE(f.Send(1, 100, 120000, &key).accepted);  // still remembered: a replay
  CHECK(f.Send(1, 101, 121000, &key).accepted);         // 1 is back
  CHECK_FALSE(f.Send(2, 5, 122000, &key).accepted);      // 2 is the previous owner now
  CHECK(f.inbox.replayed() == 3);
  // A third owner: 2 (two owners back) is forgotten; only the state window
  // (its commands must answer one of the last 51 states) bounds its replays.
  f.Expire(200000);
  CHECK(f.Send(3, 1, 200000, &key).accepted);
  f.Expire(260000);
  CHECK(f.Send(2, 5, 260000, &key).accepted);
}

TEST_CASE("Inbox without a key: commands are taken as before, tag or not, any seq",
          "[supervisor][auth]") {
  MessageAuthenticator some_key(Key(3));
  Fixture f(nullptr);
  CHECK(f.Send(1, 0, 0, nullptr).accepted);
  CHECK(f.Send(1, 0, 1000, nullptr).accepted);  // no replay rule without a key
  CHECK(f.Send(1, 0, 2000, &some_key).accepted);  // a tag is ignored
  CHECK(f.inbox.rejected() == 0);
  CHECK(f.inbox.unauthenticated() == 0);
  CHECK(f.inbox.replayed() == 0);
}

TEST_CASE("Inbox with a key: forged commands of any content are two problems, reported once",
          "[supervisor][auth]") {
  MessageAuthenticator key(Key(1)), other(Key(2));
  Fixture f(&key);
  int reports = 0;
  for (int i = 0; i < 200; ++i) {
    f.inbox.SetNow(i * 1000, f.q.data());
    f.inbox.SetLastPublished(i);
    // A joint name of its own: a new problem each, were it checked.
    auto cmd = test::MakeCommand({"x" + std::to_string(i), "b", "c"});
    cmd.sender = i;
    cmd.state_seq = i;
    if (i % 2 == 1) REQUIRE(other.Sign(&cmd));
    REQUIRE(wbc::lcmtypes::EncodeMessage(cmd, &f.bytes) > 0);
    reports += f.inbox.HandlePayload(f.bytes.data(), static_cast<int>(f.bytes.size()))
                   .new_problem != nullptr;
  }
  CHECK(reports == 2);
  CHECK(f.inbox.unauthenticated() == 200);
}

}  // namespace
}  // namespace wbc::supervisor
