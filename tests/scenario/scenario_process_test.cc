// wbc-scenario end to end: the real wbc-sim (lockstep) and a hold-only
// stand-in for wbcd, scenario tests/scenario/hold.yaml. Checks the exit
// status, the JUnit verdicts (three checks pass, the one the hold daemon
// cannot meet fails), the CSV and the lcm-logger file. And with the real
// wbcd (tests/scenario/reach.yaml): a run on a busy machine records the same
// numbers as one on an idle machine.

#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <lcm/lcm-cpp.hpp>
#include <tinyxml2.h>

#include "tests/support/program_run.h"

namespace {

std::string Quote(const std::string& s) { return "'" + s + "'"; }

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(line.substr(start, comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

// hold.yaml with `edit` replacing `what` (once), written into dir, its
// paths made absolute; *line (if given): the line of the edit.
std::string EditedHold(const std::string& dir, const std::string& what, const std::string& edit,
                       int* line = nullptr) {
  std::ifstream in(std::string(WBC_SOURCE_DIR) + "/tests/scenario/hold.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string root = std::string(WBC_SOURCE_DIR) + "/";
  for (std::size_t at; (at = text.find("../../")) != std::string::npos;) text.replace(at, 6, root);
  const auto at = text.find(what);
  if (at == std::string::npos) return "";
  text.replace(at, what.size(), edit);
  if (line) *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/hold.yaml";
  std::ofstream(path) << text;
  return path;
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Keeps every core busy while it exists.
class BusyCores {
 public:
  BusyCores() {
    const unsigned n = std::max(2u, std::thread::hardware_concurrency());
    for (unsigned i = 0; i < n; ++i)
      threads_.emplace_back([this] {
        volatile double x = 1.0;
        while (!stop_.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
      });
  }
  ~BusyCores() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_{false};
  std::vector<std::thread> threads_;
};

}  // namespace

TEST_CASE("wbc-scenario runs, records and judges a hold scenario with the real sim") {
  const std::string out = std::string(WBC_BINARY_DIR) + "/scenario-process-test";
  std::filesystem::remove_all(out);
  const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " +
                          Quote(std::string(WBC_SOURCE_DIR) + "/tests/scenario/hold.yaml") +
                          " --out " + Quote(out) + " --lcm-url 'udpm://239.255.76.67:7711?ttl=0'" +
                          " --sim-bin " + Quote(WBC_SIM_BIN) + " --daemon-bin " +
                          Quote(WBC_HOLD_DAEMON_BIN) + " > " + Quote(out + ".stdout") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  INFO("output in " << out << ".stdout");
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 1);  // hand_follows fails by design

  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile((out + "/junit.xml").c_str()) == tinyxml2::XML_SUCCESS);
  std::map<std::string, bool> passed;
  const auto* suite = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  REQUIRE(suite != nullptr);
  CHECK(std::string(suite->Attribute("name")) == "hold.stand");
  CHECK(suite->FirstChildElement("system-err") == nullptr);  // not aborted
  for (auto* c = suite->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase"))
    passed[c->Attribute("name")] = c->FirstChildElement("failure") == nullptr;
  CHECK(passed.size() == 7);
  CHECK(passed["waist_above_0_3m"]);
  CHECK(passed["feet_do_not_slip"]);
  CHECK(passed["solver_solved_every_tick"]);
  CHECK_FALSE(passed["hand_follows"]);
  CHECK(passed["knees_within_limit"]);
  CHECK(passed["no_self_contact"]);
  CHECK(passed["trajectories_as_planned"]);

  // CSV: a header and one row per 1 ms tick of the >= 0.8 s script. The
  // hold daemon's status lists the joints in reverse: matched by name, the
  // knees' bounds (0.85 x 15 N m) land in the knees' columns.
  std::ifstream csv(out + "/stand.csv");
  REQUIRE(csv.good());
  std::string line;
  std::getline(csv, line);
  const auto header = Split(line);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    INFO(name);
    REQUIRE(it != header.end());
    return static_cast<std::size_t>(it - header.begin());
  };
  int rows = 0;
  while (std::getline(csv, line)) {
    const auto row = Split(line);
    REQUIRE(row.size() == header.size());
    if (rows++ != 500) continue;
    CHECK(row[col("tau_hi_LKneeSag")] == "12.75");
    CHECK(row[col("tau_lo_RKneeSag")] == "-12.75");
    CHECK(row[col("tau_hi_LHipSag")] == "42.5");
    CHECK(row[col("binding_joint_limits")] == "");  // not in the hold daemon's status
    CHECK(row[col("trajectory_rate")] == "1");
    CHECK(std::abs(std::stod(row[col("tau_pred_LKneeSag")]) - std::stod(row[col("tau_LKneeSag")])) < 0.5);
    CHECK(row[col("self_contacts")] == "0");
  }
  CHECK(rows >= 800);
  CHECK(rows < 1500);
  CHECK_THAT(ReadFile(out + "/summary.json"), Catch::Contains("\"torques_of\": \"summary_joints\""));

  // The lcm-logger file holds all four channels.
  lcm::LogFile log(out + "/stand.lcmlog", "r");
  REQUIRE(log.good());
  std::map<std::string, int> count;
  while (const lcm::LogEvent* e = log.readNextEvent()) ++count[e->channel];
  CHECK(count["WBC_STATE"] >= rows);
  CHECK(count["WBC_COMMAND"] >= rows);
  CHECK(count["WBC_STATUS"] >= rows);
  CHECK(count["WBC_REFERENCE"] == 1);  // the one move

  CHECK(std::filesystem::exists(out + "/summary.txt"));
  CHECK(std::filesystem::exists(out + "/summary.json"));
  CHECK(std::filesystem::file_size(out + "/knees.png") > 1000);
}

// Hidden ([.]) from the test discovery: registered on its own with RUN_SERIAL
// (tests/scenario/CMakeLists.txt), so that its busy threads slow no other test.
TEST_CASE("a lockstep run with the real wbcd records the same numbers on a busy machine",
          "[.][reproducible]") {
  const auto run = [](const std::string& name) {
    const std::string out = std::string(WBC_BINARY_DIR) + "/scenario-process-test-" + name;
    std::filesystem::remove_all(out);
    const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " +
                            Quote(std::string(WBC_SOURCE_DIR) + "/tests/scenario/reach.yaml") +
                            " --out " + Quote(out) +
                            " --lcm-url 'udpm://239.255.76.67:7715?ttl=0' --sim-bin " +
                            Quote(WBC_SIM_BIN) + " --daemon-bin " + Quote(WBC_DAEMON_BIN) + " > " +
                            Quote(out + ".stdout") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    INFO("output in " << out << ".stdout");
    REQUIRE(WIFEXITED(rc));
    REQUIRE(WEXITSTATUS(rc) == 0);
    return ReadFile(out + "/reach.csv");
  };
  const std::string idle = run("idle");
  std::string busy;
  {
    BusyCores load;
    busy = run("busy");
  }
  REQUIRE(idle.size() > 10000);  // ~500 rows
  CHECK(busy == idle);
}

TEST_CASE("a daemon that exits aborts the run and every check is an error with the reason") {
  const std::string out = std::string(WBC_BINARY_DIR) + "/scenario-process-test-abort";
  std::filesystem::remove_all(out);
  const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " +
                          Quote(std::string(WBC_SOURCE_DIR) + "/tests/scenario/hold.yaml") +
                          " --out=" + Quote(out) + " --lcm-url='udpm://239.255.76.67:7714?ttl=0'" +
                          " --sim-bin " + Quote(WBC_SIM_BIN) + " --daemon-bin /bin/false > " +
                          Quote(out + ".stdout") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 1);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile((out + "/junit.xml").c_str()) == tinyxml2::XML_SUCCESS);
  const auto* root = doc.FirstChildElement("testsuites");
  CHECK(root->IntAttribute("tests") == 7);
  CHECK(root->IntAttribute("errors") == 7);  // the run could not be judged: not failures
  CHECK(root->IntAttribute("failures") == 0);
  const auto* suite = root->FirstChildElement("testsuite");
  REQUIRE(suite->FirstChildElement("system-err") != nullptr);
  CHECK_THAT(std::string(suite->FirstChildElement("system-err")->GetText()),
             Catch::Contains("/bin/false exited with status 1"));
}

TEST_CASE("wbc-scenario --help exits 0 with the usage and the exit status") {
  const auto run = wbc::test::RunProgram({WBC_SCENARIO_BIN, "--help"}, 20.0);
  CHECK(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("wbc-scenario run FILE.yaml") &&
                          Catch::Contains("--channel-prefix P") && Catch::Contains("Exit status:"));
}

TEST_CASE("wbc-scenario refuses a bad command, a bad option and a missing value with status 2") {
  const std::string file = std::string(WBC_SOURCE_DIR) + "/tests/scenario/hold.yaml";
  struct Case {
    std::vector<std::string> args;
    const char* message;
  };
  for (const Case& c : {Case{{"walk"}, "unknown command 'walk'"},
                        Case{{"run", file, "--no-such-option"}, "unknown option '--no-such-option'"},
                        Case{{"run", file, "--channel-prefix"}, "--channel-prefix needs a prefix"},
                        Case{{"run"}, "run: missing FILE.yaml"},
                        Case{{"run", file, "--attach=yes"}, "--attach takes no value"}}) {
    std::vector<std::string> args{WBC_SCENARIO_BIN};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto run = wbc::test::RunProgram(args, 20.0);
    INFO(c.message << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(c.message) && Catch::Contains("usage:"));
  }
}

TEST_CASE("a bad scenario file exits with status 2 and names the key") {
  const std::string dir = std::string(WBC_BINARY_DIR) + "/scenario-process-test-bad";
  std::filesystem::create_directories(dir);
  {
    std::ofstream f(dir + "/bad.yaml");
    f << "name: bad\nstack: s.yaml\nmodel: {urdf: u, mjcf: m}\nruns:\n  - name: r\n    steps:\n"
         "      - {wait: soon}\n";
  }
  const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " + Quote(dir + "/bad.yaml") + " > " +
                          Quote(dir + "/stdout") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 2);
  std::ifstream in(dir + "/stdout");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK_THAT(text, Catch::Contains("bad.yaml:7: runs[0].steps[0].wait"));
  CHECK_THAT(text, Catch::Contains("'soon'"));
}

TEST_CASE("a settle that does not settle by max_s aborts the run, naming the speed and joint") {
  const std::string dir = std::string(WBC_BINARY_DIR) + "/scenario-process-test-settle";
  std::filesystem::remove_all(dir);
  const std::string file = EditedHold(dir, "speed_tol: 0.15", "speed_tol: 0.001");
  REQUIRE_FALSE(file.empty());
  const std::string out = dir + "/out";
  const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " + Quote(file) + " --out " + Quote(out) +
                          " --lcm-url 'udpm://239.255.76.67:7716?ttl=0' --sim-bin " +
                          Quote(WBC_SIM_BIN) + " --daemon-bin " + Quote(WBC_HOLD_DAEMON_BIN) +
                          " > " + Quote(dir + "/stdout") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  INFO("output in " << dir << "/stdout");
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 1);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile((out + "/junit.xml").c_str()) == tinyxml2::XML_SUCCESS);
  const auto* suite = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  REQUIRE(suite->FirstChildElement("system-err") != nullptr);
  const std::string reason = suite->FirstChildElement("system-err")->GetText();
  CHECK_THAT(reason, Catch::Contains("runs[0].steps[0] (settle): did not settle within max_s = "
                                     "0.5 s: the largest speed over the last 0.3 s was "));
  CHECK_THAT(reason, Catch::Contains("rad/s at "));
  // The run stopped at max_s: 0.5 s of ticks.
  std::ifstream csv(out + "/stand.csv");
  int rows = -1;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == 501);
}

TEST_CASE("names unknown to the stack and unknown window marks exit 2 before anything runs") {
  const std::string dir = std::string(WBC_BINARY_DIR) + "/scenario-process-test-names";
  std::filesystem::remove_all(dir);
  int line = 0;
  const auto run = [&](const std::string& what, const std::string& edit) {
    const std::string file = EditedHold(dir, what, edit, &line);
    REQUIRE_FALSE(file.empty());
    // No LCM URL, sim or daemon: validation fails first.
    const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " + Quote(file) + " --out " +
                            Quote(dir + "/out") + " > " + Quote(dir + "/stdout") + " 2>&1";
    const int rc = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(rc));
    CHECK(WEXITSTATUS(rc) == 2);
    CHECK_FALSE(std::filesystem::exists(dir + "/out"));
    return ReadFile(dir + "/stdout");
  };
  std::string text = run("from: down, below: 0.01", "from: dwn, below: 0.01");
  CHECK_THAT(text, Catch::Contains("hold.yaml:" + std::to_string(line) +
                                   ": checks[3].from: mark 'dwn' is set by no step of run 'stand'"));
  CHECK_THAT(text, Catch::Contains("marks are: start, settled, settled.end, down, down.end, end"));
  text = run("- {task: left_wrist, distal: l_wrist}", "- {task: left_hand, distal: l_wrist}");
  CHECK_THAT(text, Catch::Contains("hold.yaml:" + std::to_string(line) +
                                   ": tracked_tasks[0].task: unknown task 'left_hand' in the stack "
                                   "file "));
  CHECK_THAT(text, Catch::Contains("tasks are: left_foot, right_foot, left_wrist"));
}
