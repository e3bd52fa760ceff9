#pragma once
// The plan's priority levels solved in order as nonlinear programs through
// Ipopt, by sequential optimality constraints: level k minimises its tasks'
// objective f_k over x = [dv; w] (plan_problem.h) subject to the hard rows
// and the tasks of every level above kept where their level left them:
// each of their rows r (PlanProblem::TaskRows) within kRowTolerance of its
// value r* at that level's answer, a Lowest task's height at most
// kRowTolerance above. (Bounding f_i <= f_i* + tol instead is degenerate
// when f_i* = 0, a task met exactly: the gradient of a sum of squares
// vanishes there, and Ipopt then wanders for hundreds of iterations.) The
// rows' room bounds how much of f_i* a lower level may take, tol_i (in
// LevelResult), and leakage_i = f_i(x) - f_i* at the answer says how much
// it took. Cold, each level starts from the
// level above's answer (its chart centred there), the first from the plan's
// start with the static distribution of its weight. Warm, each level starts
// from its own answer of the previous call with that solve's multipliers
// and distance rows, a primal-dual point of the same rows, and Ipopt's warm
// start leaves the rows at their bounds there: where the plan did not
// change it stops after an iteration. A warm level that fails (the start
// violates a tightened limit, say) is solved again as cold.
//
// Hessians: forward differences of the Lagrangian's exact gradient (the
// first derivatives are analytic, plan_problem.h; the second derivatives of
// the kinematics, the gravity torques and the distances are not cheap to
// write), or limited-memory (PlannerOptions::hessian).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/plan_problem.h"

namespace wbc::planner {

// m for positions and heights, rad for joints, dimensionless (about rad)
// for orientations.
inline constexpr double kRowTolerance = 1e-4;
// A task row within this of its target is met (m, rad).
inline constexpr double kMetResidual = 1e-3;

struct LevelResult {
  std::string status;        // Ipopt's ("Solve_Succeeded", ...)
  bool solved = false;       // succeeded or solved to acceptable level
  double objective = 0.0;    // f_k at this level's answer (f_k*)
  double final_objective = 0.0;  // f_k at the plan's answer
  double leakage = 0.0;      // final_objective - objective
  double tolerance = 0.0;    // tol_k: what the kept rows' room allows it to be
  // The largest |row| of the level's Position and Orientation tasks at the
  // plan's answer (m, rad; a Posture is a preference, a Lowest task has no
  // target); met: at most kMetResidual. A level
  // whose targets cannot be met together with the hard rows and the levels
  // above is solved (its best) but not met: the plan asks for what the
  // robot cannot statically do.
  double max_residual = 0.0;
  bool met = true;
  int iterations = 0;
  double time_ms = 0.0;
  // Per hard row, Ipopt's multiplier at this level's answer (the objective's
  // sensitivity to the row's bound is minus its magnitude).
  Eigen::VectorXd row_multipliers;
};

struct PlanResult {
  bool solved = false;        // every level solved
  bool met = false;           // solved, and every level met
  Eigen::VectorXd q;          // (nq)
  Eigen::VectorXd w;          // (6 per contact) [force; torque], world, about the frame
  Eigen::VectorXd tau;        // (num_joints) S (g(q) - sum J_c^T w)
  double max_hard_violation = 0.0;  // the largest violation of a hard row or bound
  std::vector<LevelResult> levels;
  double time_ms = 0.0;
};

struct PlannerOptions {
  int max_iterations = 300;
  double tolerance = 1e-7;
  // Ipopt's derivative checker on the first level's first point ("none",
  // "first-order"); its report goes to derivative_test_file.
  std::string derivative_test = "none";
  std::string derivative_test_file;
  // "exact": Ipopt's Newton steps on the Hessian of the Lagrangian by
  // forward differences of its exact gradient (n evaluations of the rows'
  // Jacobians per iteration); "limited-memory": L-BFGS (cheaper
  // iterations, many more of them: on the squat's plan its Lowest level did
  // not converge in 300).
  std::string hessian = "exact";
};

class Planner {
 public:
  Planner(PlanProblem* problem, PlannerOptions options = {});
  ~Planner();

  // Solves the plan; warm from the previous call's answer when there is one
  // and `warm`.
  PlanResult Solve(bool warm = true);
  // The next warm Solve starts from q (nq) and w (6 per contact), as cold
  // but from there: e.g. another plan's answer (a target checked from the
  // deepest squat found, rather than from the start).
  void SetStart(const Eigen::VectorXd& q, const Eigen::VectorXd& w);

 private:
  struct Warm;
  PlanProblem* problem_;
  PlannerOptions options_;
  std::unique_ptr<Warm> warm_;
};

}  // namespace wbc::planner
