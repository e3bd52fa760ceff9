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

namespace {

std::string Quote(const std::string& s) { return "'" + s + "'"; }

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
  CHECK(passed.size() == 4);
  CHECK(passed["waist_above_0_3m"]);
  CHECK(passed["feet_do_not_slip"]);
  CHECK(passed["solver_solved_every_tick"]);
  CHECK_FALSE(passed["hand_follows"]);

  // CSV: a header and one row per 1 ms tick of the >= 0.8 s script.
  std::ifstream csv(out + "/stand.csv");
  REQUIRE(csv.good());
  std::string line;
  int rows = -1;
  while (std::getline(csv, line)) ++rows;
  CHECK(rows >= 800);
  CHECK(rows < 1500);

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

TEST_CASE("a daemon that exits aborts the run and every check fails with the reason") {
  const std::string out = std::string(WBC_BINARY_DIR) + "/scenario-process-test-abort";
  std::filesystem::remove_all(out);
  const std::string cmd = Quote(WBC_SCENARIO_BIN) + " run " +
                          Quote(std::string(WBC_SOURCE_DIR) + "/tests/scenario/hold.yaml") +
                          " --out " + Quote(out) + " --lcm-url 'udpm://239.255.76.67:7714?ttl=0'" +
                          " --sim-bin " + Quote(WBC_SIM_BIN) + " --daemon-bin /bin/false > " +
                          Quote(out + ".stdout") + " 2>&1";
  const int rc = std::system(cmd.c_str());
  REQUIRE(WIFEXITED(rc));
  CHECK(WEXITSTATUS(rc) == 1);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile((out + "/junit.xml").c_str()) == tinyxml2::XML_SUCCESS);
  const auto* root = doc.FirstChildElement("testsuites");
  CHECK(root->IntAttribute("tests") == 4);
  CHECK(root->IntAttribute("failures") == 4);
  const auto* suite = root->FirstChildElement("testsuite");
  REQUIRE(suite->FirstChildElement("system-err") != nullptr);
  CHECK_THAT(std::string(suite->FirstChildElement("system-err")->GetText()),
             Catch::Contains("/bin/false exited with status 1"));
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
