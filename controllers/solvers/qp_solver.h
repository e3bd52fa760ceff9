#pragma once
// One interface for every back-end (ipopt, active-set). A solver is made
// once per stack level and reused every tick, so it may keep its
// factorisations, problem structure and warm start between calls.

#include <memory>
#include <string>

#include "controllers/solvers/qp_problem.h"

namespace wbc::controllers {

struct SolverOptions {
  std::string back_end = "ipopt";  // "ipopt" or "active-set"
  int max_iterations = 200;        // per solve, > 0
  double tolerance = 1e-9;         // optimality / feasibility, > 0
  bool warm_start = true;          // start from the previous tick's solution
};

class QpSolver {
 public:
  virtual ~QpSolver() = default;
  // Solves `problem`. The sizes may change between calls (the solver then
  // rebuilds its structure); the result is valid until the next call.
  virtual const QpSolution& Solve(const QpProblem& problem) = 0;
  virtual const char* name() const = 0;
  // Makes a later Solve of a problem with these sizes allocate nothing, for
  // back-ends that can promise it (active-set); the others ignore it. Cheap
  // when the sizes are those of the last call. The stack calls it for each
  // level every tick, so that the first tick that needs a level's back-end
  // (its unconstrained minimum was enough until then) allocates nothing.
  virtual void Reserve(int /*n*/, int /*m_eq*/, int /*m_in*/) {}
};

// Makes the back-end named options.back_end; throws std::invalid_argument
// listing the back-ends for anything else.
std::unique_ptr<QpSolver> MakeQpSolver(const SolverOptions& options);

}  // namespace wbc::controllers
