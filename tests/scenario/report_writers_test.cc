// JUnit XML, CSV and summary writers on synthetic runs: the JUnit file is
// well-formed XML with one testsuite per run and one testcase per check,
// the CSV has a header and rows of the same width whose values round-trip.

#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <tinyxml2.h>

#include <Eigen/Geometry>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "scenario/csv_writer.h"
#include "scenario/plot_writer.h"
#include "scenario/junit_writer.h"
#include "scenario/scenario_report.h"
#include "scenario/summary_writer.h"
#include "tests/scenario/synthetic_record.h"

namespace wbc::scenario {
namespace {

ScenarioConfig TwoRunConfig() {
  ScenarioConfig c;
  c.name = "demo";
  c.runs.resize(2);
  c.runs[0].name = "strong";
  c.runs[1].name = "weak";
  c.summary_joints = {"A", "B"};
  CheckConfig torque;
  torque.name = "torque_below_8";
  torque.spec.metric = Metric::kPeakAbsTau;
  torque.spec.joints = {"A"};
  torque.bound = {BoundKind::kMax, 8.0};
  c.checks.push_back(torque);
  CheckConfig height;
  height.name = "height";
  height.runs = {"weak"};
  height.spec.metric = Metric::kMinBaseHeight;
  height.bound = {BoundKind::kAbove, 0.3};
  c.checks.push_back(height);
  ComparisonConfig cmp;
  cmp.name = "strong_tracks_worse";
  cmp.spec.metric = Metric::kPeakAbsTaskError;
  cmp.spec.task = "T";
  cmp.greater_run = "strong";
  cmp.lesser_run = "weak";
  c.comparisons.push_back(cmp);
  return c;
}

std::vector<std::string> Split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, sep)) out.push_back(cell);
  if (!line.empty() && line.back() == sep) out.push_back("");
  return out;
}

}  // namespace

TEST_CASE("JUnit XML: one testsuite per run, one testcase per check, failures with messages") {
  const ScenarioConfig config = TwoRunConfig();
  // strong: |tau_A| peaks at 10 (fails <= 8), lag 0.03; weak: peak 6, lag 0.01.
  std::vector<RunRecord> runs{test::MakeRecord("strong", 101, 0.01, 10.0, 5.0, 0.03),
                              test::MakeRecord("weak", 101, 0.01, 6.0, 5.0, 0.01)};
  runs[1].abort_reason = "";
  const ScenarioReport report = EvaluateScenario(config, runs);
  REQUIRE(report.checks.size() == 3);  // torque x 2 runs, height x 1
  CHECK_FALSE(report.Passed());
  std::ostringstream xml;
  WriteJUnit(report, xml);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.Parse(xml.str().c_str()) == tinyxml2::XML_SUCCESS);
  const tinyxml2::XMLElement* root = doc.FirstChildElement("testsuites");
  REQUIRE(root != nullptr);
  CHECK(root->IntAttribute("tests") == 4);
  CHECK(root->IntAttribute("failures") == 1);
  std::vector<std::string> suites;
  for (auto* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite")) {
    suites.push_back(s->Attribute("name"));
    int cases = 0, failures = 0;
    for (auto* c = s->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) {
      ++cases;
      if (const auto* f = c->FirstChildElement("failure")) {
        ++failures;
        const std::string msg = f->Attribute("message");
        CHECK(std::string(c->Attribute("name")) == "torque_below_8");
        CHECK_THAT(msg, Catch::Contains("10.000 N m"));  // measured
        CHECK_THAT(msg, Catch::Contains("expected <= 8"));  // expected
      }
    }
    CHECK(s->IntAttribute("tests") == cases);
    CHECK(s->IntAttribute("failures") == failures);
  }
  CHECK(suites == std::vector<std::string>{"demo.strong", "demo.weak", "demo.comparisons"});
}

TEST_CASE("JUnit XML escapes markup and reports aborted runs") {
  ScenarioConfig config = TwoRunConfig();
  std::vector<RunRecord> runs{test::MakeRecord("strong", 11, 0.1), test::MakeRecord("weak", 11, 0.1)};
  runs[0].aborted = true;
  runs[0].abort_reason = "wbcd said <\"bad\" & 'worse'>";
  const ScenarioReport report = EvaluateScenario(config, runs);
  std::ostringstream xml;
  WriteJUnit(report, xml);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.Parse(xml.str().c_str()) == tinyxml2::XML_SUCCESS);
  const auto* root = doc.FirstChildElement("testsuites");
  const auto* suite = root->FirstChildElement("testsuite");
  // An aborted run is an error of each of its checks, not a failure.
  const auto* testcase = suite->FirstChildElement("testcase");
  CHECK(testcase->FirstChildElement("failure") == nullptr);
  const auto* error = testcase->FirstChildElement("error");
  REQUIRE(error != nullptr);
  CHECK_THAT(std::string(error->Attribute("message")),
             Catch::Contains("wbcd said <\"bad\" & 'worse'>"));
  CHECK(root->IntAttribute("errors") == 2);  // its check and the comparison
  REQUIRE(suite->FirstChildElement("system-err") != nullptr);
  CHECK_FALSE(report.Passed());
  CHECK(XmlEscape("a<b>&\"'") == "a&lt;b&gt;&amp;&quot;&apos;");
}

TEST_CASE("JUnit XML: the checks of runs not selected are skipped, and do not fail the scenario") {
  const ScenarioConfig config = TwoRunConfig();
  // Only "weak" ran (--runs weak): its checks pass; strong's and the
  // comparison are skipped.
  const std::vector<RunRecord> runs{test::MakeRecord("weak", 101, 0.01, 6.0, 5.0, 0.01)};
  const ScenarioReport report = EvaluateScenario(config, runs, {"weak"});
  CHECK(report.Passed());
  std::ostringstream xml;
  WriteJUnit(report, xml);
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.Parse(xml.str().c_str()) == tinyxml2::XML_SUCCESS);
  const auto* root = doc.FirstChildElement("testsuites");
  CHECK(root->IntAttribute("tests") == 4);
  CHECK(root->IntAttribute("skipped") == 2);
  CHECK(root->IntAttribute("failures") == 0);
  int timed = 0;
  for (auto* s = root->FirstChildElement("testsuite"); s; s = s->NextSiblingElement("testsuite")) {
    for (auto* c = s->FirstChildElement("testcase"); c; c = c->NextSiblingElement("testcase")) {
      CHECK(c->Attribute("time") != nullptr);
      timed += c->DoubleAttribute("time") > 0.0;
      if (std::string(s->Attribute("name")) != "demo.weak") {
        CHECK(c->FirstChildElement("skipped") != nullptr);
      }
    }
  }
  CHECK(timed == 2);  // the evaluated ones
  // Without the selection, the same missing run fails its checks.
  CHECK_FALSE(EvaluateScenario(config, runs).Passed());
}

TEST_CASE("CSV: header and rows of equal width, values round-trip, NaN and missing status") {
  RunRecord r = test::MakeRecord("r", 5, 0.25, 10, 5, 0.01, 0.5);
  r.samples[4].has_status = false;
  r.samples[2].level_status = {kStatusSolved, kStatusRelaxed, 2};
  r.samples[2].relaxed = true;
  std::ostringstream out;
  WriteCsv(r, out);
  std::stringstream in(out.str());
  std::string line;
  std::getline(in, line);
  const auto header = Split(line, ',');
  CHECK(header == CsvColumns(r.joint_names, r.task_names, r.foot_frames, r.constraint_names, 3));
  const int tau_a = IndexOf(header, "tau_A");
  const int z_ref = IndexOf(header, "T_z_ref");
  const int z_err = IndexOf(header, "T_z_err");
  const int ok = IndexOf(header, "status_ok");
  const int level2 = IndexOf(header, "level2_status");
  REQUIRE(tau_a > 0);
  REQUIRE(level2 > 0);
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(Split(line, ','));
  REQUIRE(rows.size() == 5);
  for (const auto& row : rows) CHECK(row.size() == header.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(std::stod(rows[i][0]) == Approx(r.samples[i].t_s));
    CHECK(std::stod(rows[i][static_cast<std::size_t>(tau_a)]) ==
          Approx(r.samples[i].tau[0]).margin(1e-8));
  }
  CHECK(rows[0][static_cast<std::size_t>(z_ref)] == "nan");  // no reference before 0.5 s
  CHECK(std::stod(rows[4][static_cast<std::size_t>(z_err)]) == Approx(0.01 * 1.0));
  CHECK(rows[0][static_cast<std::size_t>(ok)] == "1");
  CHECK(rows[2][static_cast<std::size_t>(ok)] == "0");
  CHECK(rows[2][static_cast<std::size_t>(level2)] == "2");
  CHECK(rows[0][static_cast<std::size_t>(level2)] == "");  // that tick had 2 levels
  CHECK(rows[4][static_cast<std::size_t>(ok)] == "");      // missing status
}

TEST_CASE("CSV: the status per joint and constraint, the full task pose and its errors") {
  RunRecord r = test::MakeRecord("r", 3, 0.5);
  r.constraint_names = {"joint_limits", "torque_limits"};
  for (auto& s : r.samples) {
    s.trajectory_rate = 0.25;
    s.tau_predicted = {1.5, -2.5};
    s.tau_limit_min = {-20, -50};
    s.tau_limit_max = {20, 50};
    s.tau_min = {-17, -42.5};
    s.tau_max = {17, 42.5};
    s.torque_row = {kRowLower, kRowFree};
    s.torque_fault = {0, 3};
    s.constraint_binding = {0, 4};
    s.self_contacts = 2;
    s.self_distance_m = -0.003;
    TaskSample& t = s.tasks[0];
    t.p_ref[0] = 0.3;
    t.p_ref[1] = -0.1;
    t.p[0] = 0.25;
    t.p[1] = -0.1;
    // Reference rotated by 0.2 rad about z from the measured identity.
    t.quat_ref[0] = std::cos(0.1);
    t.quat_ref[1] = t.quat_ref[2] = 0.0;
    t.quat_ref[3] = std::sin(0.1);
  }
  r.samples[1].constraint_binding = {-1, 1};  // the status lacked joint_limits
  r.samples[2].has_status = false;
  std::ostringstream out;
  WriteCsv(r, out);
  std::stringstream in(out.str());
  std::string line;
  std::getline(in, line);
  const auto header = Split(line, ',');
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(Split(line, ','));
  REQUIRE(rows.size() == 3);
  for (const auto& row : rows) CHECK(row.size() == header.size());
  auto cell = [&](int row, const std::string& column) {
    const int i = IndexOf(header, column);
    INFO(column);
    REQUIRE(i >= 0);
    return rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(i)];
  };
  CHECK(cell(0, "tau_pred_A") == "1.5");
  CHECK(cell(0, "tau_pred_B") == "-2.5");
  CHECK(cell(0, "tau_lo_A") == "-17");
  CHECK(cell(0, "tau_hi_B") == "42.5");
  CHECK(cell(0, "row_A") == "2");
  CHECK(cell(0, "row_B") == "1");
  CHECK(cell(0, "fault_B") == "3");
  CHECK(cell(0, "trajectory_rate") == "0.25");
  CHECK(cell(0, "binding_joint_limits") == "0");
  CHECK(cell(0, "binding_torque_limits") == "4");
  CHECK(cell(1, "binding_joint_limits") == "");
  CHECK(cell(0, "self_contacts") == "2");
  CHECK(cell(0, "self_distance") == "-0.003");
  // Position: x, y, z of reference, measured and error, and the norm.
  CHECK(cell(0, "T_x_ref") == "0.3");
  CHECK(cell(0, "T_x") == "0.25");
  CHECK(std::stod(cell(0, "T_x_err")) == Approx(0.05));
  CHECK(std::stod(cell(0, "T_y_err")) == Approx(0.0).margin(1e-12));
  CHECK(std::stod(cell(1, "T_pos_err")) ==
        Approx(std::hypot(0.05, r.samples[1].tasks[0].p_ref[2] - r.samples[1].tasks[0].p[2])));
  CHECK(std::stod(cell(0, "T_qz_ref")) == Approx(std::sin(0.1)));
  CHECK(cell(0, "T_qw") == "1");
  CHECK(std::stod(cell(0, "T_rot_err")) == Approx(0.2));
  // No status: every status column empty, the measured ones still there.
  for (const char* c : {"status_ok", "trajectory_rate", "tau_pred_A", "row_B", "fault_A",
                        "binding_torque_limits", "level1_status"})
    CHECK(cell(2, c) == "");
  CHECK(cell(2, "self_contacts") == "2");
  CHECK(cell(2, "T_rot_err") != "");
}

TEST_CASE("task errors: position difference and rotation angle, NaN without a reference") {
  TaskSample t;
  CHECK(std::isnan(PositionError(t).x()));
  CHECK(std::isnan(OrientationError(t)));
  const Eigen::Quaterniond ref(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Quaterniond meas(Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0, 1, 0)));
  const double wr[4] = {ref.w(), ref.x(), ref.y(), ref.z()};
  const double wm[4] = {-meas.w(), -meas.x(), -meas.y(), -meas.z()};  // the same rotation
  for (int k = 0; k < 4; ++k) {
    t.quat_ref[k] = wr[k];
    t.quat[k] = wm[k];
  }
  const double expected = Eigen::AngleAxisd(ref * meas.inverse()).angle();
  CHECK(OrientationError(t) == Approx(expected));
  CHECK(OrientationError(t) <= M_PI);
  for (int k = 0; k < 4; ++k) t.quat[k] = wr[k];
  CHECK(OrientationError(t) == Approx(0.0).margin(1e-7));
  CHECK(std::string(TorqueRowName(kRowStatic)) == "STATIC");
  CHECK(std::string(TorqueRowName(9)) == "?");
}

TEST_CASE("summary: each limited joint's peak, the rows binding there, the prediction error") {
  ScenarioConfig config;
  config.name = "demo";
  config.runs.resize(1);
  config.runs[0].name = "r";
  RunRecord r = test::MakeRecord("r");  // A limited (8 N m), peak 10 N m at 0.5 s
  r.samples[499].torque_row = {kRowLower, kRowStatic};  // the status before the peak
  r.samples[500].torque_row = {kRowFree, kRowFree};
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    r.samples[k].tau_predicted[0] += k % 2 ? 0.1 : -0.3;  // errors 0.1 and 0.3
  r.samples[10].self_contacts = 1;
  r.samples[10].self_distance_m = -0.002;
  r.samples[20].torque_row[1] = kRowRelaxed;
  r.samples[30].trajectory_rate = 0.5;
  r.samples[40].fault = "torque: A predicted 9 N m outside [-8, 8]";
  r.samples[41].fault = "torque: A predicted 8.5 N m outside [-8, 8]";  // the same kind
  r.samples[41].torque_fault[0] = 1;
  const ScenarioReport report = EvaluateScenario(config, {r});
  REQUIRE(report.summaries.size() == 1);
  const RunSummary& s = report.summaries[0];
  CHECK(s.torques_are_limited);
  REQUIRE(s.torques.size() == 1);  // B's limit is its URDF effort
  const JointTorqueSummary& a = s.torques[0];
  CHECK(a.joint == "A");
  CHECK(a.peak_abs_tau == Approx(10.0));
  CHECK(a.t_s == Approx(0.5));
  CHECK(a.limit == 8.0);
  CHECK(a.over_limit == Approx(1.25));
  CHECK(a.bound_by == std::vector<std::string>{"A:LOWER", "B:STATIC"});
  CHECK(a.prediction_max == Approx(0.3));
  CHECK(a.prediction_median >= 0.1 - 1e-12);
  CHECK(a.prediction_median <= 0.3 + 1e-12);
  CHECK(a.prediction_ticks > 100);
  CHECK(s.self_contact_ticks == 1);
  CHECK(s.min_self_distance_m == Approx(-0.002));
  CHECK(s.relaxed_row_ticks == 1);
  CHECK(s.binding_ticks == 1);
  CHECK(s.fault_ticks == 1);
  CHECK(s.min_trajectory_rate == Approx(0.5));
  CHECK(s.trajectory_slowed_ticks == 1);
  REQUIRE(s.faults.size() == 1);
  CHECK(s.faults[0].ticks == 2);
  CHECK(s.faults[0].first_t_s == Approx(0.04));
  CHECK(s.faults[0].last_t_s == Approx(0.041));
  CHECK(FaultKind("torque: LKneeSag predicted -20.12 N m outside its limits [-20.00, 20.00]") ==
        "torque: LKneeSag predicted -# N m outside its limits [-#, #]");
  std::ostringstream text, json;
  WriteSummaryText(report, text);
  WriteSummaryJson(report, json);
  CHECK_THAT(text.str(), Catch::Contains("  peak torques (limited joints):\n    A 10.00 N m at 0.500 s "
                                         "(1.250 of 8 N m), bound by A:LOWER, B:STATIC; predicted "
                                         "vs next measured at >= 0.8 of the limit: median "));
  CHECK_THAT(text.str(), Catch::Contains("max 0.300 N m over "));
  CHECK_THAT(text.str(), Catch::Contains("self-contact ticks 1 (least distance -0.0020 m, L/R), "
                                         "relaxed-row ticks 1, torque-fault ticks 1, lowest "
                                         "trajectory rate 0.500 (1 ticks slowed)"));
  CHECK_THAT(text.str(), Catch::Contains("fault in 2 ticks from 0.040 to 0.041 s, first: torque: "
                                         "A predicted 9 N m"));
  CHECK_THAT(text.str(), Catch::Contains("self-contact ticks"));
  CHECK_THAT(json.str(), Catch::Contains("\"torques\": [\n        {\"joint\": \"A\", "
                                         "\"peak_abs_tau_nm\": 10, \"t_s\": 0.5, \"limit_nm\": 8, "
                                         "\"over_limit\": 1.25, \"rows_known\": true, "
                                         "\"bound_by\": [\"A:LOWER\", \"B:STATIC\"], "
                                         "\"prediction_error_nm\": {\"near_limit\": 0.8, "));
  CHECK_THAT(json.str(), Catch::Contains("\"self_contact_ticks\": 1"));
  CHECK_THAT(json.str(), Catch::Contains("\"faults\": [{\"fault\": \"torque: A predicted 9 N m "
                                         "outside [-8, 8]\", \"first_t_s\": 0.04, "
                                         "\"last_t_s\": 0.041, \"ticks\": 2}]"));
  // summary_joints, when given, are the joints summarised; no status
  // before a peak leaves its rows unknown.
  config.summary_joints = {"B"};
  r.samples.back().has_status = false;
  r.samples[r.samples.size() - 2].has_status = false;  // B peaks at the last tick
  const ScenarioReport named = EvaluateScenario(config, {r});
  REQUIRE(named.summaries[0].torques.size() == 1);
  CHECK_FALSE(named.summaries[0].torques_are_limited);
  CHECK(named.summaries[0].torques[0].joint == "B");
  CHECK_FALSE(named.summaries[0].torques[0].rows_known);
  std::ostringstream named_text;
  WriteSummaryText(named, named_text);
  CHECK_THAT(named_text.str(), Catch::Contains("peak torques (summary_joints):\n    B 5.00 N m at "
                                               "1.000 s, rows unknown (no status before it)"));
}

TEST_CASE("gnuplot: columns as lines, steps or points, and a joint's binding ticks at its bound") {
  PlotConfig plot;
  plot.file = "knee.png";
  plot.title = "knee";
  plot.ylabel = "tau [N m]";
  plot.solid = "a";
  plot.dashed = "b";
  PlotPanel panel;
  panel.title = "(a) knee";
  panel.columns = {{"tau_A", PlotStyle::kLines},
                   {"tau_lo_A", PlotStyle::kSteps},
                   {"tau_hi_A", PlotStyle::kSteps},
                   {"tau_pred_A", PlotStyle::kPoints}};
  panel.binding = {"A", "B"};
  plot.panels = {panel};
  RunRecord r = test::MakeRecord("a", 101, 0.01);
  for (int k = 40; k < 60; ++k) r.samples[k].torque_row[0] = k < 50 ? kRowUpper : kRowLower;
  r.samples[45].has_status = false;
  const auto columns = CsvColumns(r.joint_names, r.task_names, r.foot_frames, r.constraint_names, 0);
  auto col = [&](const std::string& name) { return std::to_string(IndexOf(columns, name) + 1); };
  std::ostringstream gp;
  WriteGnuplotScript(plot, columns, gp);
  const std::string text = gp.str();
  CHECK_THAT(text, Catch::Contains("'a.csv' using 1:" + col("tau_A") +
                                   " every ::1 with lines lc 1 lw 2 dt 1 title 'A (a)'"));
  CHECK_THAT(text, Catch::Contains("'b.csv' using 1:" + col("tau_A") +
                                   " every ::1 with lines lc 1 lw 2 dt 2 title 'A (b)'"));
  CHECK_THAT(text, Catch::Contains("'a.csv' using 1:" + col("tau_lo_A") +
                                   " every ::1 with steps lc 2 lw 1 dt 1 title 'lo_A (a)'"));
  CHECK_THAT(text, Catch::Contains("'b.csv' using 1:" + col("tau_pred_A") +
                                   " every ::1 with points lc 4 pt 6 ps 0.6 title 'pred_A (b)'"));
  const std::string row = col("row_A");
  const std::string binding_a =
      "'a.csv' using 1:((valid(" + row + ") && column(" + row + ") == 2) ? column(" +
      col("tau_lo_A") + ") : ((valid(" + row + ") && column(" + row + ") == 3) ? column(" +
      col("tau_hi_A") + ") : NaN)) every ::1 with points lc 1 pt 9 ps 0.8 title 'A row binds (a)'";
  CHECK_THAT(text, Catch::Contains(binding_a));
  // B has no tau_B column in the panel: the next colour.
  CHECK_THAT(text, Catch::Contains("with points lc 6 pt 8 ps 0.8 title 'B row binds (b)'"));
  CHECK(text.find("unset multiplot") != std::string::npos);
  // gnuplot draws it, binding series that never bind (b, B) included.
  if (std::system("command -v gnuplot > /dev/null 2>&1") != 0) {
    WARN("gnuplot not installed: the script is not drawn");
    return;
  }
  const std::string dir = std::string(WBC_BINARY_DIR) + "/report-writers-test-plot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream a(dir + "/a.csv");
    WriteCsv(r, a);
    std::ofstream b(dir + "/b.csv");
    WriteCsv(test::MakeRecord("b", 101, 0.01), b);
  }
  ScenarioConfig config;
  config.plots = {plot};
  CHECK(DrawPlots(config, columns, dir).empty());
  CHECK(std::filesystem::file_size(dir + "/knee.png") > 1000);
  std::ifstream log(dir + "/knee.gnuplot.log");
  const std::string warnings((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
  INFO(warnings);
  CHECK(warnings.find("rror") == std::string::npos);
}

TEST_CASE("summary: per-run numbers and JSON") {
  const ScenarioConfig config = TwoRunConfig();
  std::vector<RunRecord> runs{test::MakeRecord("strong", 101, 0.01, 10.0, 5.0, 0.03),
                              test::MakeRecord("weak", 101, 0.01, 6.0, 5.0, 0.01)};
  runs[1].samples[10].level_status[0] = 3;
  runs[1].samples[20].has_status = false;
  const ScenarioReport report = EvaluateScenario(config, runs);
  REQUIRE(report.summaries.size() == 2);
  const RunSummary& weak = report.summaries[1];
  CHECK(weak.ticks == 101);
  CHECK(weak.peak_abs_tau[0].first == "A");
  CHECK(weak.peak_abs_tau[0].second == Approx(6.0));
  CHECK(weak.peak_abs_tau[1].second == Approx(5.0));
  CHECK(weak.min_base_height == Approx(0.4));
  CHECK(weak.solver_failures == 1);
  CHECK(weak.missing_status == 1);
  std::ostringstream json, text;
  WriteSummaryJson(report, json);
  WriteSummaryText(report, text);
  CHECK_THAT(json.str(), Catch::Contains("\"weak\": {"));
  CHECK_THAT(json.str(), Catch::Contains("\"solver_failures\": 1"));
  CHECK_THAT(json.str(), Catch::Contains("\"passed\": false"));
  CHECK_THAT(text.str(), Catch::Contains("FAIL strong / torque_below_8"));
  CHECK_THAT(text.str(), Catch::Contains("PASS weak / torque_below_8"));
}

TEST_CASE("the messages a run ignored, by kind: summary text, JSON and JUnit properties") {
  const ScenarioConfig config = TwoRunConfig();
  std::vector<RunRecord> runs{test::MakeRecord("strong", 11), test::MakeRecord("weak", 11)};
  runs[0].ignored_states = {{"other_session", 20}, {"utime_leap", 3}};
  runs[0].ignored_statuses = {{"other_sender", 7}};
  const ScenarioReport report = EvaluateScenario(config, runs);
  CHECK(Total(report.summaries[0].ignored_states) == 23);
  std::ostringstream json, text, xml;
  WriteSummaryJson(report, json);
  WriteSummaryText(report, text);
  WriteJUnit(report, xml);
  CHECK_THAT(json.str(), Catch::Contains(
                             "\"ignored_states\": {\"other_session\": 20, \"utime_leap\": 3},\n"
                             "      \"ignored_statuses\": {\"other_sender\": 7}"));
  CHECK_THAT(json.str(), Catch::Contains("\"ignored_states\": {},\n      \"ignored_statuses\": {}"));
  CHECK_THAT(text.str(), Catch::Contains("states 23 (other_session 20, utime_leap 3), statuses 7 "
                                         "(other_sender 7)"));
  // Once: the weak run ignored nothing.
  CHECK(text.str().find("ignored (") == text.str().rfind("ignored ("));
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.Parse(xml.str().c_str()) == tinyxml2::XML_SUCCESS);
  const auto* suite = doc.FirstChildElement("testsuites")->FirstChildElement("testsuite");
  const auto* property = suite->FirstChildElement("properties")->FirstChildElement("property");
  REQUIRE(property != nullptr);
  CHECK(std::string(property->Attribute("name")) == "ignored_states.other_session");
  CHECK(property->Int64Attribute("value") == 20);
  CHECK(suite->NextSiblingElement("testsuite")->FirstChildElement("properties") == nullptr);
}

}  // namespace wbc::scenario
