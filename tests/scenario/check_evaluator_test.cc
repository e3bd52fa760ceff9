// Check evaluation over synthetic recorded series with known extremes.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "scenario/check_evaluator.h"
#include "tests/scenario/synthetic_record.h"

namespace wbc::scenario {
namespace {

CheckConfig Check(Metric m, BoundKind kind, double value) {
  CheckConfig c;
  c.name = "c";
  c.spec.metric = m;
  c.bound = {kind, value};
  return c;
}

}  // namespace

TEST_CASE("peak |tau| over the whole run and over a window") {
  const RunRecord r = test::MakeRecord("r");
  MetricSpec spec;
  spec.metric = Metric::kPeakAbsTau;
  spec.joints = {"A", "B"};
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == Approx(10.0));  // sin peak at t = 0.5
  CHECK(v.where == "A");
  CHECK(v.t_s == Approx(0.5));
  CHECK(v.samples == 1001);
  // From 0.9 s on, |tau_B| = 5 t reaches 5 while |tau_A| = 10 sin(pi t) <= 3.09.
  spec.from = ParseTimeRef("0.9");
  v = EvaluateMetric(r, spec);
  CHECK(v.value == Approx(5.0));
  CHECK(v.where == "B");
  CHECK(v.samples == 101);
  // A window relative to a mark.
  spec.from = ParseTimeRef("mid.end-0.05");  // 0.70
  spec.to = ParseTimeRef("mid.end");         // 0.75
  spec.joints = {"A"};
  v = EvaluateMetric(r, spec);
  CHECK(v.value == Approx(10.0 * std::sin(M_PI * 0.70)));
  CHECK(v.from_s == Approx(0.70));
  CHECK(v.to_s == Approx(0.75));
}

TEST_CASE("peak |qd| of named joints") {
  RunRecord r = test::MakeRecord("r", 11, 0.1);
  r.samples[4].qd = {0.1, -0.7};
  MetricSpec spec;
  spec.metric = Metric::kPeakAbsQd;
  spec.joints = {"A", "B"};
  const MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == Approx(0.7));
  CHECK(v.where == "B");
  CHECK(v.t_s == Approx(0.4));
  spec.joints = {"A"};
  CHECK(EvaluateMetric(r, spec).value == Approx(0.1));
}

TEST_CASE("bounds: max, min, above, below pass and fail on the right side") {
  const RunRecord r = test::MakeRecord("r");
  const double peak = 10.0;
  // No joints named (a file must name them): every joint.
  CHECK(EvaluateCheck(Check(Metric::kPeakAbsTau, BoundKind::kMax, peak + 0.01), r).passed);
  CHECK_FALSE(EvaluateCheck(Check(Metric::kPeakAbsTau, BoundKind::kMax, peak - 0.01), r).passed);
  CheckConfig c = Check(Metric::kPeakAbsTau, BoundKind::kMax, peak + 0.01);
  c.spec.joints = {"A"};
  CHECK(EvaluateCheck(c, r).passed);
  c.bound.value = peak - 0.01;
  const CheckResult failed = EvaluateCheck(c, r);
  CHECK_FALSE(failed.passed);
  CHECK(failed.measured == Approx(peak));
  CHECK_THAT(failed.message, Catch::Contains("10.000 N m"));
  CHECK_THAT(failed.message, Catch::Contains("expected <= 9.99"));
  c.bound = {BoundKind::kAbove, peak - 0.01};
  CHECK(EvaluateCheck(c, r).passed);
  c.bound = {BoundKind::kAbove, peak + 0.01};
  CHECK_FALSE(EvaluateCheck(c, r).passed);

  CheckConfig h = Check(Metric::kMinBaseHeight, BoundKind::kAbove, 0.39);
  CHECK(EvaluateCheck(h, r).passed);  // lowest 0.4 at the end
  h.bound.value = 0.41;
  CHECK_FALSE(EvaluateCheck(h, r).passed);
  CHECK(EvaluateCheck(h, r).measured == Approx(0.4));
  h.bound = {BoundKind::kMin, 0.4};
  CHECK(EvaluateCheck(h, r).passed);
  h.spec.to = ParseTimeRef("mid");  // lowest before 0.5 s is 0.45
  h.bound = {BoundKind::kMin, 0.4499};
  CHECK(EvaluateCheck(h, r).passed);

  CheckConfig slip = Check(Metric::kMaxFootSlip, BoundKind::kBelow, 0.0011);
  CHECK(EvaluateCheck(slip, r).passed);  // F1 slips 1 mm in 1 s
  slip.bound.value = 0.0009;
  const CheckResult slipped = EvaluateCheck(slip, r);
  CHECK_FALSE(slipped.passed);
  CHECK_THAT(slipped.message, Catch::Contains("F1"));
  slip.spec.frames = {"F2"};
  CHECK(EvaluateCheck(slip, r).passed);
}

TEST_CASE("task z error ignores ticks without a reference") {
  // Reference from 0.5 s; error = lag t grows to 0.02 at 1 s.
  const RunRecord r = test::MakeRecord("r", 1001, 0.001, 10, 5, 0.02, 0.5);
  MetricSpec spec;
  spec.metric = Metric::kPeakAbsTaskError;
  spec.task = "T";
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == Approx(0.02));
  spec.to = ParseTimeRef("0.4");
  v = EvaluateMetric(r, spec);
  CHECK_FALSE(v.valid);  // no reference before 0.5 s
  CheckConfig c;
  c.name = "e";
  c.spec = spec;
  c.bound = {BoundKind::kMax, 1.0};
  CHECK_FALSE(EvaluateCheck(c, r).passed);  // cannot be evaluated: fails
}

MetricSpec Spec(Metric m) {
  MetricSpec spec;
  spec.metric = m;
  return spec;
}

TEST_CASE("task error along each axis, its norm and the orientation angle") {
  // lag 0.02 from 0.5 s on: x error lag t / 2, z error lag t, rotation lag t.
  const RunRecord r = test::MakeRecord("r", 1001, 0.001, 10, 5, 0.02, 0.5);
  MetricSpec spec = Spec(Metric::kPeakAbsTaskError);
  spec.task = "T";
  const std::pair<TaskAxis, double> expected[] = {
      {TaskAxis::kX, 0.01},
      {TaskAxis::kY, 0.0},
      {TaskAxis::kZ, 0.02},
      {TaskAxis::kPosition, 0.02 * std::sqrt(1.25)},
      {TaskAxis::kOrientation, 0.02}};
  for (const auto& [axis, value] : expected) {
    spec.axis = axis;
    const MetricValue v = EvaluateMetric(r, spec);
    INFO(TaskAxisName(axis));
    REQUIRE(v.valid);
    CHECK(v.value == Approx(value).margin(1e-12));
    if (value > 0) CHECK(v.t_s == Approx(1.0));
  }
  spec.axis = TaskAxis::kOrientation;
  CHECK(std::string(MetricUnit(spec)) == "rad");
  CheckConfig c;
  c.name = "o";
  c.spec = spec;
  c.bound = {BoundKind::kBelow, 0.01};
  const CheckResult res = EvaluateCheck(c, r);
  CHECK_FALSE(res.passed);
  CHECK_THAT(res.message, Catch::Contains("peak |orientation error| of T 0.0200 rad"));
  CHECK_THAT(res.message, Catch::Contains("expected < 0.01 rad"));
}

TEST_CASE("torque prediction error over the near-limit ticks: median, p95, max") {
  RunRecord r = test::MakeRecord("r");  // A: |tau| = 10 sin(pi t), limit 8
  // Predictions off by a known, tick-dependent amount.
  for (std::size_t k = 0; k < r.samples.size(); ++k)
    r.samples[k].tau_predicted[0] += 0.001 * static_cast<double>(k % 37);
  // A gap in the seqs (k = 450 is not 449's successor) and a lost status (600).
  for (std::size_t k = 450; k < r.samples.size(); ++k) r.samples[k].seq += 1;
  r.samples[600].has_status = false;
  // The errors by hand: tick k's prediction against tick k + 1's state.
  std::vector<double> errors;
  double max_t = 0.0, max_e = -1.0;
  for (std::size_t k = 0; k + 1 < r.samples.size(); ++k) {
    if (k == 449 || k == 600) continue;
    const double tau = r.samples[k + 1].tau[0];
    if (std::abs(tau) < 0.8 * 8.0) continue;
    const double e = std::abs(r.samples[k].tau_predicted[0] - tau);
    errors.push_back(e);
    if (e > max_e) {
      max_e = e;
      max_t = r.samples[k + 1].t_s;
    }
  }
  REQUIRE(errors.size() > 100);
  std::sort(errors.begin(), errors.end());
  MetricSpec spec = Spec(Metric::kTorquePredictionError);
  spec.joints = {"A", "B"};  // B never comes near its 50 N m
  spec.statistic = Statistic::kMax;
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.counted == static_cast<int>(errors.size()));
  CHECK(v.value == Approx(errors.back()));
  CHECK(v.t_s == Approx(max_t));
  CHECK(v.where == "A");
  spec.statistic = Statistic::kMedian;
  const double n1 = static_cast<double>(errors.size() - 1);
  auto at = [&](double rank) {
    const auto lo = static_cast<std::size_t>(std::floor(rank));
    return errors[lo] + (rank - static_cast<double>(lo)) * (errors[lo + 1] - errors[lo]);
  };
  CHECK(EvaluateMetric(r, spec).value == Approx(at(0.5 * n1)));
  spec.statistic = Statistic::kP95;
  CHECK(EvaluateMetric(r, spec).value == Approx(at(0.95 * n1)));
  // near_limit 0: every tick with a status before it counts.
  spec.near_limit = 0.0;
  spec.joints = {"A"};
  CHECK(EvaluateMetric(r, spec).counted == 1000 - 2);
  // Nothing near the limit (B reaches 0.1 of it): no value, saying why.
  spec.joints = {"B"};
  spec.near_limit = 0.5;
  v = EvaluateMetric(r, spec);
  CHECK_FALSE(v.valid);
  CHECK_THAT(v.error, Catch::Contains("at least 0.5 of its nominal limit"));
  spec.joints = {"A"};
  // An exact prediction has no error.
  const RunRecord exact = test::MakeRecord("e");
  spec.near_limit = 0.8;
  spec.statistic = Statistic::kMax;
  CHECK(EvaluateMetric(exact, spec).value == Approx(0.0).margin(1e-12));
}

TEST_CASE("binding, relaxed and faulty ticks by joint and row kind") {
  RunRecord r = test::MakeRecord("r");
  for (int k = 100; k < 150; ++k) r.samples[k].torque_row[0] = kRowLower;
  for (int k = 140; k < 160; ++k) r.samples[k].torque_row[1] = kRowUpper;
  for (int k = 200; k < 210; ++k) r.samples[k].torque_row[1] = kRowStatic;
  for (int k = 300; k < 305; ++k) r.samples[k].torque_row[0] = kRowRelaxed;
  r.samples[120].has_status = false;  // not counted
  MetricSpec spec = Spec(Metric::kBindingTicks);
  MetricValue v = EvaluateMetric(r, spec);  // every joint, torque rows
  CHECK(v.value == 49 + 10);
  CHECK(v.t_s == Approx(0.1));
  CHECK(v.where == "A:LOWER");
  spec.joints = {"B"};
  CHECK(EvaluateMetric(r, spec).value == 20);
  spec.rows = RowSet::kStatic;
  CHECK(EvaluateMetric(r, spec).value == 10);
  spec.joints = {"A"};
  CHECK(EvaluateMetric(r, spec).value == 0);
  spec.joints.clear();
  spec.rows = RowSet::kAny;
  CHECK(EvaluateMetric(r, spec).value == 59 + 10 + 5);
  spec.rows = RowSet::kRelaxed;
  CHECK(EvaluateMetric(r, spec).value == 5);
  spec.from = ParseTimeRef("0.302");
  CHECK(EvaluateMetric(r, spec).value == 3);

  MetricSpec relaxed = Spec(Metric::kRelaxedTicks);
  CHECK(EvaluateMetric(r, relaxed).value == 5);
  CHECK(EvaluateMetric(r, relaxed).where == "A:RELAXED");
  relaxed.joints = {"B"};
  CHECK(EvaluateMetric(r, relaxed).value == 0);
  CHECK(EvaluateMetric(r, relaxed).valid);  // 0 is a value

  r.samples[700].torque_fault[1] = 1;
  r.samples[701].torque_fault = {2, 3};
  MetricSpec faults = Spec(Metric::kTorqueFaults);
  v = EvaluateMetric(r, faults);
  CHECK(v.value == 2);
  CHECK(v.where == "B PREDICTED");
  faults.joints = {"A"};
  v = EvaluateMetric(r, faults);
  CHECK(v.value == 1);
  CHECK(v.where == "A MEASURED");
  CheckConfig c;
  c.name = "f";
  c.spec = faults;
  c.bound = {BoundKind::kMax, 0};
  CHECK_THAT(EvaluateCheck(c, r).message,
             Catch::Contains("1 of 1001 ticks with a torque fault (first at 0.701 s: A MEASURED)"));
}

TEST_CASE("rows bind at the peak: the status of the tick before the peak torque") {
  RunRecord r = test::MakeRecord("r");  // |tau_A| peaks at 0.5 s (tick 500)
  MetricSpec spec = Spec(Metric::kRowsBindAtPeak);
  spec.joints = {"A", "B"};
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == 0.0);
  CHECK(v.t_s == Approx(0.5));
  CHECK(v.where == "none (A:FREE at 0.499 s)");
  CHECK(v.detail == "peak |tau| 10.000 N m (A at 0.500 s)");
  r.samples[500].torque_row[0] = kRowUpper;  // the peak tick's own status: too late
  CHECK(EvaluateMetric(r, spec).value == 0.0);
  r.samples[499].torque_row[0] = kRowUpper;
  v = EvaluateMetric(r, spec);
  CHECK(v.value == 1.0);
  CHECK(v.where == "A:UPPER");
  // Other joints' rows: binding names them.
  r.samples[499].torque_row = {kRowStatic, kRowLower};
  CHECK(EvaluateMetric(r, spec).value == 0.0);  // STATIC is not a torque row binding
  spec.binding = {"A", "B"};
  v = EvaluateMetric(r, spec);
  CHECK(v.value == 1.0);
  CHECK(v.where == "B:LOWER");
  CheckConfig c;
  c.name = "bind";
  c.spec = spec;
  c.bound = {BoundKind::kMin, 1};
  const CheckResult res = EvaluateCheck(c, r);
  CHECK(res.passed);
  CHECK_THAT(res.message, Catch::StartsWith("peak |tau| 10.000 N m (A at 0.500 s), bound by B:LOWER"));
  CHECK_THAT(res.message, Catch::EndsWith("expected >= 1"));
  // No status before the peak: no value.
  r.samples[499].has_status = false;
  v = EvaluateMetric(r, spec);
  CHECK_FALSE(v.valid);
  CHECK_THAT(v.error, Catch::Contains("no status for the tick before it"));
}

TEST_CASE("peak over the nominal limit on the torque's side, and the limited joints") {
  RunRecord r = test::MakeRecord("r");
  MetricSpec spec = Spec(Metric::kPeakOverLimit);
  spec.limited_joints = true;  // A only: B's limit is its effort
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == Approx(10.0 / 8.0));
  CHECK(v.where == "A");
  CHECK(v.t_s == Approx(0.5));
  CHECK(LimitedJoints(r, 0.0, 1.0) == std::vector<int>{0});
  // B: tau_B = -5 t is on the lower side; an asymmetric limit counts there.
  spec.limited_joints = false;
  spec.joints = {"B"};
  CHECK(EvaluateMetric(r, spec).value == Approx(5.0 / 50.0));
  for (auto& s : r.samples) s.tau_limit_min[1] = -25.0;
  CHECK(EvaluateMetric(r, spec).value == Approx(5.0 / 25.0));
  CHECK(LimitedJoints(r, 0.0, 1.0) == std::vector<int>{0, 1});
  CHECK(OverLimit(3.0, -25.0, 50.0) == Approx(0.06));
  CHECK(std::isnan(OverLimit(3.0, 0.0, 0.0)));  // no torque constraint
  // A joint limited only late in the run is limited in a window there.
  RunRecord late = test::MakeRecord("late");
  for (auto& s : late.samples) {
    const bool on = s.t_s >= 0.9;
    s.tau_limit_min[0] = on ? -8.0 : -20.0;
    s.tau_limit_max[0] = on ? 8.0 : 20.0;
  }
  CHECK(LimitedJoints(late, 0.0, 0.5).empty());
  CHECK(LimitedJoints(late, 0.0, 1.0) == std::vector<int>{0});
  // No torque constraint (limits 0) and no status: nothing is limited.
  for (auto& s : late.samples) s.tau_limit_min[0] = s.tau_limit_max[0] = 0.0;
  late.samples[950].has_status = false;
  spec.limited_joints = true;
  v = EvaluateMetric(late, spec);
  CHECK_FALSE(v.valid);
  CHECK_THAT(v.error, Catch::Contains("no joint is limited in the window"));
  CheckConfig c;
  c.name = "within";
  c.spec = spec;
  c.spec.limited_joints = true;
  c.bound = {BoundKind::kMax, 1.05};
  const CheckResult res = EvaluateCheck(c, r);
  CHECK_FALSE(res.passed);  // A reaches 1.25 of its limit
  CHECK_THAT(res.message, Catch::Contains("peak |tau| / nominal limit 1.250 (A at 0.500 s)"));
  CHECK_THAT(res.message, Catch::EndsWith("expected <= 1.05"));
}

TEST_CASE("self contacts and the least self distance") {
  RunRecord r = test::MakeRecord("r", 11, 0.1);
  r.self_pairs = {"L/R", "LHand/RThigh"};
  r.samples[3].self_contacts = 2;
  r.samples[3].self_distance_m = -0.004;
  r.samples[3].self_pair = 1;
  r.samples[4].self_contacts = 1;
  r.samples[4].self_distance_m = -0.001;
  r.samples[8].self_distance_m = 0.002;
  MetricValue v = EvaluateMetric(r, Spec(Metric::kSelfContacts));
  CHECK(v.value == 2);
  CHECK(v.t_s == Approx(0.3));
  CHECK(v.where == "2 pair(s), deepest LHand/RThigh -0.0040 m");
  v = EvaluateMetric(r, Spec(Metric::kMinSelfDistance));
  CHECK(v.value == Approx(-0.004));
  CHECK(v.where == "LHand/RThigh");
  MetricSpec late = Spec(Metric::kMinSelfDistance);
  late.from = ParseTimeRef("0.5");
  CHECK(EvaluateMetric(r, late).value == Approx(0.002));
}

TEST_CASE("trajectory rate: the lowest, and the slowed ticks") {
  RunRecord r = test::MakeRecord("r", 11, 0.1);
  r.samples[5].trajectory_rate = 0.4;
  r.samples[6].trajectory_rate = 0.7;
  r.samples[7].has_status = false;
  MetricValue v = EvaluateMetric(r, Spec(Metric::kMinTrajectoryRate));
  CHECK(v.value == Approx(0.4));
  CHECK(v.t_s == Approx(0.5));
  v = EvaluateMetric(r, Spec(Metric::kTrajectorySlowedTicks));
  CHECK(v.value == 2);
  CHECK(v.where == "rate 0.400");
  MetricSpec c = Spec(Metric::kConstraintBindingTicks);
  c.constraint = "torque_limits";
  r.samples[2].constraint_binding = {3};
  r.samples[3].constraint_binding = {-1};
  CHECK(EvaluateMetric(r, c).value == 1);
  CHECK(EvaluateMetric(r, c).where == "3 rows");
  c.constraint = "joint_limits";
  CHECK_THAT(EvaluateMetric(r, c).error, Catch::Contains("not recorded"));
}

TEST_CASE("quantiles: linear between order statistics") {
  std::vector<double> v{4, 1, 3, 2, 5};
  CHECK(Quantile(&v, 0.5) == 3.0);
  CHECK(Quantile(&v, 0.0) == 1.0);
  CHECK(Quantile(&v, 1.0) == 5.0);
  CHECK(Quantile(&v, 0.95) == Approx(4.8));
  std::vector<double> one{7};
  CHECK(Quantile(&one, 0.95) == 7.0);
  std::vector<double> none;
  CHECK(std::isnan(Quantile(&none, 0.5)));
}

TEST_CASE("solver failures count missing statuses and non-SOLVED levels") {
  RunRecord r = test::MakeRecord("r", 11, 0.1);
  CheckConfig c = Check(Metric::kSolverFailures, BoundKind::kMax, 0);
  CHECK(EvaluateCheck(c, r).passed);
  r.samples[3].level_status[1] = kStatusRelaxed;
  CHECK_FALSE(EvaluateCheck(c, r).passed);
  c.spec.allow_relaxed = true;
  CHECK(EvaluateCheck(c, r).passed);
  r.samples[5].has_status = false;
  r.samples[7].level_status[0] = 2;  // infeasible
  const CheckResult res = EvaluateCheck(c, r);
  CHECK_FALSE(res.passed);
  CHECK(res.measured == 2);
  CHECK_THAT(res.message, Catch::Contains("no status at 0.500 s"));
  // A window that excludes the bad ticks.
  c.spec.from = ParseTimeRef("0.75");
  CHECK(EvaluateCheck(c, r).passed);
}

TEST_CASE("unknown marks and aborted runs fail with the reason") {
  RunRecord r = test::MakeRecord("r");
  CheckConfig c = Check(Metric::kMinBaseHeight, BoundKind::kMin, 0.0);
  c.spec.from = ParseTimeRef("bottom");
  CheckResult res = EvaluateCheck(c, r);
  CHECK_FALSE(res.passed);
  CHECK_THAT(res.message, Catch::Contains("mark 'bottom' was not reached"));
  c.spec.from = ParseTimeRef("start");
  CHECK(EvaluateCheck(c, r).passed);
  r.aborted = true;
  r.abort_reason = "wbcd exited with status 1";
  res = EvaluateCheck(c, r);
  CHECK_FALSE(res.passed);
  CHECK_THAT(res.message, Catch::Contains("wbcd exited with status 1"));
}

TEST_CASE("a comparison passes only when the first run's metric is larger") {
  const RunRecord big = test::MakeRecord("big", 1001, 0.001, 10, 5, 0.03);
  const RunRecord small = test::MakeRecord("small", 1001, 0.001, 10, 5, 0.01);
  ComparisonConfig cmp;
  cmp.name = "cmp";
  cmp.spec.metric = Metric::kPeakAbsTaskError;
  cmp.spec.task = "T";
  cmp.greater_run = "big";
  cmp.lesser_run = "small";
  CheckResult res = EvaluateComparison(cmp, big, small);
  CHECK(res.passed);
  CHECK(res.measured == Approx(0.02));
  CHECK_THAT(res.message, Catch::Contains("big"));
  CHECK_THAT(res.message, Catch::Contains("small"));
  CHECK_FALSE(EvaluateComparison(cmp, small, big).passed);
  cmp.margin = 0.025;
  CHECK_FALSE(EvaluateComparison(cmp, big, small).passed);
}

}  // namespace wbc::scenario

namespace wbc::scenario {

TEST_CASE("refused references: counted per reference, of a task or of any, with the first one's reason") {
  RunRecord r = test::MakeRecord("r", 11, 0.1);
  r.samples[3].refused_references = {{"waist", "statically infeasible"}, {"left_hand", "statically infeasible"}};
  r.samples[7].refused_references = {{"waist", "superseded"}};
  MetricSpec spec;
  spec.metric = Metric::kRefusedReferences;
  MetricValue v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);
  CHECK(v.value == 3);
  CHECK(v.t_s == Approx(0.3));
  CHECK(v.where == "waist: statically infeasible");
  spec.task = "left_hand";
  CHECK(EvaluateMetric(r, spec).value == 1);
  spec.task = "waist";
  spec.from = ParseTimeRef("0.5");
  v = EvaluateMetric(r, spec);
  CHECK(v.value == 1);
  CHECK(v.where == "waist: superseded");
  spec.task = "right_hand";
  v = EvaluateMetric(r, spec);
  REQUIRE(v.valid);  // none refused is a count of 0, not a missing value
  CHECK(v.value == 0);
}

}  // namespace wbc::scenario
