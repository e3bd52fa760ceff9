#include "controllers/solvers/qp_solver.h"

#include <stdexcept>

#include "controllers/solvers/active_set_solver.h"
#include "controllers/solvers/ipopt_solver.h"

namespace wbc::controllers {

std::unique_ptr<QpSolver> MakeQpSolver(const SolverOptions& options) {
  // A closed set: each back-end is named here and nowhere else.
  if (options.back_end == "ipopt") {
    return std::make_unique<IpoptSolver>(options);
  }
  if (options.back_end == "active-set") {
    return std::make_unique<ActiveSetSolver>(options);
  }
  throw std::invalid_argument("unknown back_end '" + options.back_end +
                              "'; back-ends are: ipopt, active-set");
}

}  // namespace wbc::controllers
