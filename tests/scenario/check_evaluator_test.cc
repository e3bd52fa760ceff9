// Check evaluation over synthetic recorded series with known extremes.

#include <catch2/catch.hpp>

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
  // No joints named: nothing to evaluate, so the check fails.
  CHECK_FALSE(EvaluateCheck(Check(Metric::kPeakAbsTau, BoundKind::kMax, peak + 0.01), r).passed);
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
  spec.metric = Metric::kPeakAbsTaskZError;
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
  cmp.spec.metric = Metric::kPeakAbsTaskZError;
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
