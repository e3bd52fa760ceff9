// BusFuzzer without the network: deterministic per seed, its own messages
// never taken for real ones, mutate and spoof only after a real message,
// the replay from a log on the channel of the event's suffix, and the
// summary's counts.

#include <filesystem>
#include <map>
#include <set>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "inject/bus_fuzzer.h"
#include "lcmtypes/lcm_codec.h"

namespace {

using namespace wbc::inject;

const std::vector<FuzzKind> kAllButReplay{FuzzKind::kRandom, FuzzKind::kGarbage,
                                          FuzzKind::kMutate, FuzzKind::kSpoof};

std::vector<uint8_t> StateBytes(int64_t seq) {
  wbc::robot_state_t s{};
  s.seq = seq;
  s.utime = seq * 1000;
  s.session = 99;
  s.num_joints = 1;
  s.joint_name = {"LKneeSag"};
  s.q = {0.1};
  s.qd = {0.0};
  s.tau = {1.0};
  s.base_orientation[0] = 1.0;
  std::vector<uint8_t> bytes;
  wbc::lcmtypes::EncodeMessage(s, &bytes);
  return bytes;
}

// n messages of a fuzzer that heard one state first.
std::vector<std::pair<std::string, std::vector<uint8_t>>> Sequence(uint64_t seed, int n) {
  BusFuzzer fuzzer("WBC_", seed, kAllButReplay, nullptr);
  const auto state = StateBytes(5);
  fuzzer.Hear("WBC_STATE", state.data(), static_cast<int>(state.size()));
  std::vector<std::pair<std::string, std::vector<uint8_t>>> out;
  std::string channel;
  std::vector<uint8_t> payload;
  while (static_cast<int>(out.size()) < n)
    if (fuzzer.Next(&channel, &payload)) out.emplace_back(channel, payload);
  return out;
}

}  // namespace

TEST_CASE("the same seed and messages heard give the same messages", "[inject]") {
  CHECK(Sequence(1, 300) == Sequence(1, 300));
  CHECK(Sequence(1, 300) != Sequence(2, 300));
}

TEST_CASE("every channel under the prefix, each with its type", "[inject]") {
  const auto channels = MakeChannels("P_");
  std::map<std::string, std::string> types;
  for (const auto& c : channels) types[c->channel()] = c->type_name();
  CHECK(types == std::map<std::string, std::string>{{"P_STATE", "robot_state_t"},
                                                     {"P_COMMAND", "joint_command_t"},
                                                     {"P_STATUS", "controller_status_t"},
                                                     {"P_REFERENCE", "task_reference_t"},
                                                     {"P_STATE_ACK", "state_ack_t"},
                                                     {"P_ESTOP", "estop_t"},
                                                     {"P_SUPERVISOR", "supervisor_status_t"},
                                                     {"P_BRIDGE", "bridge_status_t"},
                                                     {"P_PLAN", "plan_check_t"}});
}

TEST_CASE("mutate and spoof follow real messages only, never the fuzzer's own", "[inject]") {
  BusFuzzer fuzzer("WBC_", 3, {FuzzKind::kRandom, FuzzKind::kSpoof}, nullptr);
  std::string channel;
  std::vector<uint8_t> payload;
  for (int i = 0; i < 500; ++i)
    if (fuzzer.Next(&channel, &payload))
      fuzzer.Hear(channel, payload.data(), static_cast<int>(payload.size()));  // its own echo
  CHECK(fuzzer.summary().sent(FuzzKind::kSpoof) == 0);
  for (const auto& c : fuzzer.channels()) CHECK_FALSE(c->heard());

  const auto state = StateBytes(10);
  fuzzer.Hear("WBC_STATE", state.data(), static_cast<int>(state.size()));
  std::set<std::string> spoofed_on;
  for (int i = 0; i < 200; ++i) {
    const int64_t spoofs = fuzzer.summary().sent(FuzzKind::kSpoof);
    if (fuzzer.Next(&channel, &payload) && fuzzer.summary().sent(FuzzKind::kSpoof) > spoofs)
      spoofed_on.insert(channel);
  }
  CHECK(spoofed_on == std::set<std::string>{"WBC_STATE"});
  CHECK(fuzzer.summary().heard(0) == 1);
}

TEST_CASE("replay re-sends a log's wbc events on this prefix's channels, altered", "[inject]") {
  const std::string path =
      (std::filesystem::temp_directory_path() / "wbc_busfuzz_test.lcmlog").string();
  {
    lcm::LogFile log(path, "w");
    REQUIRE(log.good());
    const auto write = [&](const std::string& channel, const std::vector<uint8_t>& data) {
      lcm::LogEvent e;
      e.eventnum = 0;
      e.timestamp = 0;
      e.channel = channel;
      e.datalen = static_cast<int32_t>(data.size());
      e.data = const_cast<uint8_t*>(data.data());
      REQUIRE(log.writeEvent(&e) == 0);
    };
    for (int64_t seq = 0; seq < 3; ++seq) {
      write("OLD_STATE", StateBytes(seq));
      write("SOMETHING_ELSE", {1, 2, 3});
    }
  }
  CHECK_THROWS_WITH(LogReplaySource(path, {"COMMAND"}), Catch::Contains("no event on a wbc channel"));
  LogReplaySource source(path, ChannelSuffixes());
  BusFuzzer fuzzer("NEW_", 4, {FuzzKind::kReplay}, &source);
  std::string channel;
  std::vector<uint8_t> payload;
  int altered = 0;
  for (int i = 0; i < 30; ++i) {  // ten passes over the log
    REQUIRE(fuzzer.Next(&channel, &payload));
    CHECK(channel == "NEW_STATE");
    wbc::robot_state_t s;
    REQUIRE(wbc::lcmtypes::DecodeMessage(payload.data(), static_cast<int>(payload.size()), &s) ==
            wbc::lcmtypes::DecodeStatus::kOk);
    if (payload != StateBytes(0) && payload != StateBytes(1) && payload != StateBytes(2)) ++altered;
  }
  CHECK(altered == 30);
  CHECK(fuzzer.summary().sent(FuzzKind::kReplay) == 30);
  std::filesystem::remove(path);
}
