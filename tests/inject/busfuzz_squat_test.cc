// The squat's with_torque_limits run through wbc-scenario while wbc-busfuzz
// sends every kind of hostile message on the same bus (LCM ports 7785 and
// 7786). First the run alone (7786): its peak memory is the reference and
// its RUN.lcmlog the recording the fuzzer's replay mode re-sends. Then the
// run again with the fuzzer (7785, --mode all). Both runs sign the bus
// (wbc-scenario --key: wbcd, wbc-sim and the runner sign what they send and
// take only what is signed): without a key a state forged with the live
// session, the next seq and plausible values cannot be told from the real
// one (README, "Faults and bad input"). Passes when the run was
// not aborted (wbcd, wbc-sim and the runner stayed up to its end), its torque
// checks passed, the memory of wbcd, wbc-sim and the fuzzer stayed bounded,
// and wbcd counted what it refused: in its exit summary and in the fault
// counts of its last status in the run's log.

#include <dirent.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>
#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "tests/support/child.h"
#include "tests/support/key_file.h"
#include "tests/support/program_run.h"

namespace {

using wbc::test::Child;

const std::string kSquat = std::string(WBC_SOURCE_DIR) + "/scenarios/squat.yaml";
const std::string kOut = std::string(WBC_BINARY_DIR) + "/inject-test";

std::string Url(int port) { return "udpm://239.255.76.67:" + std::to_string(port) + "?ttl=0"; }

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A /proc/PID/status field in kB (VmRSS, VmHWM); -1 if absent.
long StatusKb(pid_t pid, const std::string& field) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (status >> key) {
    if (key == field + ":") {
      long kb = -1;
      status >> kb;
      return kb;
    }
    status.ignore(1 << 12, '\n');
  }
  return -1;
}

// The memory of one program over a run: VmHWM at its last sample, VmRSS at
// its first sample after the run's first quarter and at its last.
struct Memory {
  long peak_kb = -1, rss_early_kb = -1, rss_last_kb = -1;
};

// The children of `parent` by program name (comm).
std::map<std::string, pid_t> ChildrenOf(pid_t parent) {
  std::map<std::string, pid_t> out;
  DIR* proc = opendir("/proc");
  if (!proc) return out;
  while (dirent* e = readdir(proc)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    std::getline(stat, line);
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) out[line.substr(open + 1, close - open - 1)] = pid;
  }
  closedir(proc);
  return out;
}

// One wbc-scenario run of the squat's with_torque_limits run to its end
// (at most timeout_s), sampling the memory of its children and of the
// test's own (the fuzzer) every 100 ms.
struct ScenarioRun {
  int exit_code = -1;
  std::map<std::string, Memory> memory;  // by program: wbcd, wbc-sim, wbc-busfuzz
};

ScenarioRun RunSquat(const std::string& out_dir, int port, double timeout_s, const std::string& key) {
  std::filesystem::create_directories(out_dir);
  Child scenario({WBC_SCENARIO_BIN, "run", kSquat, "--runs", "with_torque_limits", "--out",
                  out_dir, "--lcm-url", Url(port), "--key", key},
                 out_dir + "/scenario");
  ScenarioRun run;
  if (!scenario.started()) return run;
  const auto start = std::chrono::steady_clock::now();
  const auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  std::map<std::string, double> first_seen;
  while (!scenario.Poll() && seconds() < timeout_s) {
    std::map<std::string, pid_t> programs = ChildrenOf(scenario.pid());
    for (const auto& [name, pid] : ChildrenOf(getpid()))
      if (name == "wbc-busfuzz") programs[name] = pid;
    for (const auto& [name, pid] : programs) {
      const long rss = StatusKb(pid, "VmRSS"), hwm = StatusKb(pid, "VmHWM");
      if (rss < 0 || hwm < 0) continue;
      Memory& m = run.memory[name];
      if (!first_seen.count(name)) first_seen[name] = seconds();
      // The first sample 0.5 s after the program appeared: loaded, running
      // (the lockstep sim takes about 2 s of wall time for the run).
      if (m.rss_early_kb < 0 && seconds() - first_seen[name] > 0.5) m.rss_early_kb = rss;
      m.rss_last_kb = rss;
      m.peak_kb = hwm;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  if (!scenario.Poll()) scenario.Signal(SIGTERM);
  if (scenario.WaitFor(30.0)) run.exit_code = scenario.exit_code();
  return run;
}

// The <testcase> of `check` in the run's suite of junit.xml ("" if absent).
std::string TestCase(const std::string& junit, const std::string& check) {
  const auto at = junit.find("classname=\"squat.with_torque_limits\" name=\"" + check + "\"");
  if (at == std::string::npos) return "";
  return junit.substr(at, junit.find("</testcase>", at) - at);
}

// The last status in the log from the sender that published most of them:
// the daemon's (forged ones carry other senders, or are fewer).
bool LastDaemonStatus(const std::string& log_path, wbc::controller_status_t* last) {
  std::map<int64_t, int64_t> per_sender;
  std::map<int64_t, wbc::controller_status_t> latest;
  lcm::LogFile log(log_path, "r");
  if (!log.good()) return false;
  wbc::controller_status_t status;
  while (const lcm::LogEvent* e = log.readNextEvent()) {
    if (e->channel != "WBC_STATUS") continue;
    if (wbc::lcmtypes::DecodeMessage(e->data, e->datalen, &status) != wbc::lcmtypes::DecodeStatus::kOk)
      continue;
    ++per_sender[status.sender];
    latest[status.sender] = status;
  }
  if (per_sender.empty()) return false;
  const auto daemon = std::max_element(per_sender.begin(), per_sender.end(),
                                       [](const auto& a, const auto& b) { return a.second < b.second; });
  if (!latest.count(daemon->first)) return false;
  *last = latest[daemon->first];
  return true;
}

int64_t FaultCount(const wbc::controller_status_t& s, const std::string& kind) {
  for (int i = 0; i < s.num_fault_kinds; ++i)
    if (s.fault_kind[static_cast<std::size_t>(i)] == kind) return s.fault_count[static_cast<std::size_t>(i)];
  return 0;
}

}  // namespace

TEST_CASE("the squat keeps its torque limits while wbc-busfuzz attacks the bus", "[busfuzz][squat]") {
  const wbc::test::KeyFile key("busfuzz_squat_key", wbc::test::RawKey(5));
  // Alone: the reference memory and the recording to replay.
  const ScenarioRun alone = RunSquat(kOut + "/alone", 7786, 300.0, key.path());
  REQUIRE(alone.exit_code == 0);
  const std::string recording = kOut + "/alone/with_torque_limits.lcmlog";

  const std::string dir = kOut + "/fuzzed";
  std::filesystem::create_directories(dir);
  Child fuzzer({WBC_BUSFUZZ_BIN, "--lcm-url", Url(7785), "--seed", "1", "--rate", "500",
                "--duration", "0", "--mode", "all", "--log", recording},
               dir + "/busfuzz");
  REQUIRE(fuzzer.started());
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const ScenarioRun fuzzed = RunSquat(dir, 7785, 400.0, key.path());
  fuzzer.Signal(SIGTERM);
  REQUIRE(fuzzer.WaitFor(10.0));
  const std::string fuzz_summary = fuzzer.Out();
  const std::string junit = ReadFile(dir + "/junit.xml");
  const std::string daemon_log = ReadFile(dir + "/with_torque_limits.daemon.log");
  const std::string sim_log = ReadFile(dir + "/with_torque_limits.sim.log");
  const auto line_of = [](const std::string& text, const std::string& start) {
    const auto at = text.rfind(start);
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  const std::string daemon_summary = line_of(daemon_log, "wbcd: ticks=");
  INFO("wbc-busfuzz:\n" << fuzz_summary << fuzzer.Err());
  INFO("wbc-scenario:\n" << ReadFile(dir + "/scenario.out") << ReadFile(dir + "/scenario.err"));
  INFO("wbcd: " << daemon_summary << "\nwbc-sim: " << line_of(sim_log, "wbc-sim: sim_time="));
  std::ostringstream memory;
  for (const auto* run : {&alone, &fuzzed})
    for (const auto& [name, m] : run->memory)
      memory << (run == &alone ? "alone " : "fuzzed ") << name << ": VmHWM " << m.peak_kb
             << " kB, VmRSS " << m.rss_early_kb << " -> " << m.rss_last_kb << " kB\n";
  INFO(memory.str());

  // The fuzzer ran and sent every kind.
  CHECK(fuzzer.exit_code() == 0);
  for (const char* kind : {"random", "garbage", "mutate", "spoof", "replay"})
    CHECK(wbc::test::SummaryField(fuzz_summary, kind) > 0);

  // The runner ended by itself (0: every check passed, 1: one failed) and
  // no run aborted: no child exited during the run.
  CHECK((fuzzed.exit_code == 0 || fuzzed.exit_code == 1));
  CHECK(junit.find("<error") == std::string::npos);
  CHECK_FALSE(daemon_summary.empty());  // wbcd exited on the runner's SIGTERM, with its summary
  CHECK_THAT(sim_log, Catch::Contains("wbc-sim: sim_time="));

  // The legs within their limits.
  for (const char* check : {"leg_torques_within_21nm", "limited_joints_within_5_percent"}) {
    const std::string testcase = TestCase(junit, check);
    INFO(check << ": " << testcase);
    CHECK_FALSE(testcase.empty());
    CHECK(testcase.find("<failure") == std::string::npos);
  }

  // Bounded memory: wbcd and wbc-sim within 32 MB of their peaks alone, not
  // growing by more than 8 MB from early in the run to its end; the fuzzer
  // within 64 MB.
  for (const char* program : {"wbcd", "wbc-sim"}) {
    INFO(program);
    const Memory m = fuzzed.memory.count(program) ? fuzzed.memory.at(program) : Memory{};
    const Memory& reference = alone.memory.at(program);
    CHECK(m.peak_kb > 0);  // sampled: it ran
    CHECK(m.peak_kb <= reference.peak_kb + 32 * 1024);
    CHECK(m.rss_early_kb > 0);  // ran for more than 0.5 s
    if (m.rss_early_kb > 0) CHECK(m.rss_last_kb - m.rss_early_kb <= 8 * 1024);
  }
  const long fuzzer_peak = wbc::test::SummaryField(fuzz_summary, "peak_rss_kb");
  CHECK(fuzzer_peak > 0);
  CHECK(fuzzer_peak <= 64 * 1024);

  // wbcd counted what it refused: states and references in its summary,
  // and per kind in its last status.
  CHECK(wbc::test::SummaryField(daemon_summary, "states_refused") > 0);
  CHECK(wbc::test::SummaryField(daemon_summary, "references_refused") > 0);
  wbc::controller_status_t last;
  REQUIRE(LastDaemonStatus(dir + "/with_torque_limits.lcmlog", &last));
  std::string kinds;
  for (int i = 0; i < last.num_fault_kinds; ++i)
    kinds += " " + last.fault_kind[static_cast<std::size_t>(i)] + "=" +
             std::to_string(last.fault_count[static_cast<std::size_t>(i)]);
  INFO("the daemon's last status: references_refused=" << last.references_refused
                                                       << ", fault kinds:" << kinds);
  CHECK(last.references_refused > 0);
  // Signed bus: the forged states and references are refused for their tag
  // before anything else is judged.
  for (const char* kind : {"malformed_state", "malformed_reference", "unauthenticated_state",
                           "unauthenticated_reference"})
    CHECK(FaultCount(last, kind) > 0);
}
