// wbc-scenario trusts only its own children: tests/scenario/reach.yaml with
// the real wbcd and wbc-sim, once alone and once while this test publishes
// forged messages on the same bus (LCM port 7790):
//  - states of another session, each with a status of another sender
//    answering it, from before the sim starts (a runner taking them would
//    set t = 0 at a fake); their first joint is outside its limits, so
//    that wbcd refuses them too and its run is the same;
//  - copies of the real states with utime 1000 s later (taken, they would
//    end the run);
//  - copies of the real statuses from another sender, every level
//    INFEASIBLE (taken, they would be solver failures).
// The lockstep run records the same numbers either way (the CSVs are equal
// byte for byte), and the ignored messages are counted by kind in
// summary.json and junit.xml, and said on the progress output a bounded
// number of times.

#include <catch2/catch.hpp>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>

#include <lcm/lcm-cpp.hpp>
#include <tinyxml2.h>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/bus_fixtures.h"
#include "tests/support/program_run.h"

namespace {

const std::string kUrl = "udpm://239.255.76.67:7790?ttl=0";
constexpr int64_t kForgedSession = 0x0f0f0f, kForgedSender = 0x0e0e0e;
constexpr int64_t kLeapUs = 1000000000;  // 1000 s

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Publishes the forgeries on its own thread while it exists.
class Forger {
 public:
  Forger() : lcm_(kUrl) {
    REQUIRE(lcm_.good());
    lcm_.subscribe("WBC_STATE", &Forger::OnState, this);
    lcm_.subscribe("WBC_STATUS", &Forger::OnStatus, this);
    thread_ = std::thread([this] { Loop(); });
  }
  ~Forger() {
    stop_ = true;
    thread_.join();
  }
  int forged_states() const { return forged_states_; }
  int forged_statuses() const { return forged_statuses_; }

 private:
  template <class T>
  void Publish(const std::string& channel, const T& msg) {
    if (wbc::lcmtypes::EncodeMessage(msg, &buffer_) > 0)
      lcm_.publish(channel, buffer_.data(), static_cast<unsigned>(buffer_.size()));
  }

  // Another session's state, every 5 ms, and a status answering it.
  void Loop() {
    const auto names = wbc::test::UrdfJointNames();
    wbc::robot_state_t state{};
    state.session = kForgedSession;
    state.num_joints = static_cast<int32_t>(names.size());
    state.joint_name = names;
    state.q.assign(names.size(), 0.0);
    state.q[0] = 5.0;  // outside its limits: wbcd refuses it
    state.qd.assign(names.size(), 0.0);
    state.tau.assign(names.size(), 0.0);
    state.base_position[2] = 0.5;
    state.base_orientation[0] = 1.0;
    auto next = std::chrono::steady_clock::now();
    for (int k = 0; !stop_; ++k) {
      if (std::chrono::steady_clock::now() >= next) {
        state.seq = 1000000 + k;
        state.utime = 777000000 + 1000 * int64_t{k};
        Publish("WBC_STATE", state);
        Publish("WBC_STATUS", Infeasible(state.seq));
        forged_states_ += 1;
        next += std::chrono::milliseconds(5);
      }
      lcm_.handleTimeout(2);
    }
  }

  static wbc::controller_status_t Infeasible(int64_t state_seq) {
    wbc::controller_status_t s{};
    s.sender = kForgedSender;
    s.state_seq = state_seq;
    s.num_levels = 1;
    s.level_time_us = {0.0};
    s.level_status = {wbc::controller_status_t::STATUS_INFEASIBLE};
    s.level_iterations = {0};
    return s;
  }

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t state{};
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &state) !=
            wbc::lcmtypes::DecodeStatus::kOk ||
        state.session == kForgedSession || state.utime >= kLeapUs || ++real_states_ % 5 != 0)
      return;
    state.seq += 1;
    state.utime += kLeapUs;
    Publish("WBC_STATE", state);
    forged_states_ += 1;
  }

  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::controller_status_t status;
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &status) !=
            wbc::lcmtypes::DecodeStatus::kOk ||
        status.sender == kForgedSender || ++real_statuses_ % 3 != 0)
      return;
    status.sender = kForgedSender;
    for (auto& level : status.level_status) level = wbc::controller_status_t::STATUS_INFEASIBLE;
    Publish("WBC_STATUS", status);
    forged_statuses_ += 1;
  }

  lcm::LCM lcm_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::vector<uint8_t> buffer_;
  int real_states_ = 0, real_statuses_ = 0;
  std::atomic<int> forged_states_{0}, forged_statuses_{0};
};

wbc::test::ProgramRun RunReach(const std::string& out) {
  std::filesystem::remove_all(out);
  return wbc::test::RunProgram(
      {WBC_SCENARIO_BIN, "run", std::string(WBC_SOURCE_DIR) + "/tests/scenario/reach.yaml", "--out",
       out, "--lcm-url", kUrl, "--sim-bin", WBC_SIM_BIN, "--daemon-bin", WBC_DAEMON_BIN},
      240.0);
}

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("forged states and statuses on the bus change nothing in a run and are reported") {
  const std::string base = std::string(WBC_BINARY_DIR) + "/scenario-forged-test";
  const wbc::test::ProgramRun clean = RunReach(base + "-clean");
  INFO("clean run:\n" << clean.out << clean.err);
  REQUIRE(clean.exit_code == 0);

  wbc::test::ProgramRun forged;
  int forged_states = 0, forged_statuses = 0;
  {
    Forger forger;
    forged = RunReach(base + "-forged");
    forged_states = forger.forged_states();
    forged_statuses = forger.forged_statuses();
  }
  INFO("forged run:\n" << forged.out << forged.err);
  CHECK(forged.exit_code == 0);
  REQUIRE(forged_states > 100);
  REQUIRE(forged_statuses > 100);

  // The same ticks from the same t = 0, to the same end, with no failure.
  const std::string csv = ReadFile(base + "-forged/reach.csv");
  CHECK(csv.size() > 10000);
  CHECK(csv == ReadFile(base + "-clean/reach.csv"));
  const std::string json = ReadFile(base + "-forged/summary.json");
  CHECK_THAT(json, Catch::Contains("\"solver_failures\": 0,"));
  CHECK_THAT(ReadFile(base + "-clean/summary.json"),
             Catch::Contains("\"ignored_states\": {},\n      \"ignored_statuses\": {}"));

  // Counted by kind.
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile((base + "-forged/junit.xml").c_str()) == tinyxml2::XML_SUCCESS);
  const auto* suite = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  REQUIRE(suite != nullptr);
  const auto* properties = suite->FirstChildElement("properties");
  REQUIRE(properties != nullptr);
  std::map<std::string, int64_t> ignored;
  for (auto* p = properties->FirstChildElement("property"); p; p = p->NextSiblingElement("property"))
    ignored[p->Attribute("name")] = p->Int64Attribute("value");
  CHECK(ignored["ignored_states.other_session"] > 50);
  CHECK(ignored["ignored_states.utime_leap"] + ignored["ignored_states.seq_not_growing"] > 50);
  CHECK(ignored["ignored_statuses.other_sender"] > 100);
  CHECK_THAT(json, Catch::Contains("\"other_session\": " +
                                   std::to_string(ignored["ignored_states.other_session"])));

  // Said, but not once per message.
  const int lines = Count(forged.out + forged.err, "  ignored WBC_");
  CHECK(lines > 0);
  CHECK(lines < 100);
  CHECK_THAT(forged.out + forged.err, Catch::Contains("ignored WBC_STATE: state seq"));
}
