// The two back-ends agree at every tick of the squat: the recorded squat
// (bench/squat_recording.h, 4000 ticks) is replayed through the daemon's
// Controller on the active-set stack, and every level problem the stack
// solves, on every tick, is solved again by a warm-started ipopt back-end of
// its own. The stack's answer (the active-set back-end's, or the
// unconstrained minimum where that was feasible) and Ipopt's must have the
// same objective to 1e-6 relative, and both must hold the constraints to
// 1e-8 (relative to max(1, |bound|)).

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "bench/squat_recording.h"
#include "bench/tick_replay.h"
#include "controllers/solvers/ipopt_solver.h"
#include "tests/controllers/solvers/random_qp.h"

namespace wbc::bench {
namespace {

using controllers::IpoptSolver;
using controllers::QpProblem;
using controllers::SolverOptions;
using controllers::SolverStatus;
using controllers::testing::Objective;
using controllers::testing::RelativeViolation;

// The worst of each measure over every checked level, and where it was.
struct Worst {
  double value = 0.0;
  std::string where;
  void Update(double v, const std::string& at) {
    if (v > value) {
      value = v;
      where = at;
    }
  }
};

TEST_CASE("active-set and ipopt agree on every level of every squat tick", "[bench][solvers]") {
  const ComanFiles files = ComanFiles::FromDataDir(WBC_SOURCE_DIR);
  const std::string stack = std::string(WBC_SOURCE_DIR) + "/controllers/config/coman_squat.yaml";
  const SquatRecording recording = RecordSquat(files, stack, kSquatTicks);
  REQUIRE(recording.hold_ticks.empty());

  std::vector<std::unique_ptr<IpoptSolver>> ipopt;  // one per level, warm-started
  int tick = 0;
  int checked = 0;
  int not_solved = 0;
  Worst objective_gap, stack_violation, ipopt_violation;
  // Called inside each replayed Tick, level by level (level 0 starts a tick).
  auto observer = [&](int level, const QpProblem& p, const Eigen::VectorXd& y) {
    if (level == 0 && checked > 0) ++tick;
    if (level >= static_cast<int>(ipopt.size())) ipopt.resize(level + 1);
    if (!ipopt[level]) {
      // The reference: Ipopt to 1e-12 (at the stack's 1e-9 its warm start
      // can stop 1e-6 short of the optimum the active-set finds).
      SolverOptions reference;
      reference.tolerance = 1e-12;
      ipopt[level] = std::make_unique<IpoptSolver>(reference);
    }
    std::ostringstream at;
    at << "tick " << tick << " level " << level << " (n " << p.num_variables() << ", rows "
       << p.num_inequalities() << ")";
    const auto& sol = ipopt[level]->Solve(p);
    ++checked;
    if (sol.status != SolverStatus::kSolved) {
      ++not_solved;
      UNSCOPED_INFO(at.str() << ": ipopt " << controllers::ToString(sol.status));
      return;
    }
    const double f_stack = Objective(p, y);
    const double f_ipopt = Objective(p, sol.x);
    std::ostringstream gap_at;
    gap_at << at.str() << ", stack - ipopt " << f_stack - f_ipopt << " of " << f_ipopt << ", "
           << sol.iterations << " ipopt iterations";
    // Relative to the objective's own scale: where the postural level pushes
    // against a joint's torque bound, the gradient g is large (|g| ~ 700 at
    // the squat's bottom) and two solutions within the solvers' 1e-9 of that
    // bound differ by |g| 1e-9 in f.
    const double scale = std::max({1.0, std::abs(f_ipopt), p.g.norm() * sol.x.norm()});
    objective_gap.Update(std::abs(f_stack - f_ipopt) / scale, gap_at.str());
    stack_violation.Update(RelativeViolation(p, y), at.str());
    ipopt_violation.Update(RelativeViolation(p, sol.x), at.str());
  };

  const ReplayResult replay =
      ReplayTicks(files, stack, "active-set", recording, kSquatTicks, observer);

  INFO("levels checked " << checked << " over " << tick + 1 << " ticks");
  CHECK(replay.hold_ticks.empty());
  // A relaxed tick would pass level 0 twice (and break the tick count).
  REQUIRE(replay.relaxed_ticks == 0);
  CHECK(tick + 1 == kSquatTicks);
  CHECK(checked >= kSquatTicks * 3);
  CHECK(not_solved == 0);
  INFO("objective gap " << objective_gap.value << " at " << objective_gap.where);
  CHECK(objective_gap.value <= 1e-6);
  INFO("stack violation " << stack_violation.value << " at " << stack_violation.where);
  CHECK(stack_violation.value <= 1e-8);
  INFO("ipopt violation " << ipopt_violation.value << " at " << ipopt_violation.where);
  CHECK(ipopt_violation.value <= 1e-8);
}

}  // namespace
}  // namespace wbc::bench
