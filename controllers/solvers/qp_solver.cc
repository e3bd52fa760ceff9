#include "controllers/solvers/qp_solver.h"

#include <stdexcept>

#include "controllers/solvers/ipopt_solver.h"

namespace wbc::controllers {

std::unique_ptr<QpSolver> MakeQpSolver(const SolverOptions& options) {
  // A closed set: each back-end is named here and nowhere else.
  if (options.back_end == "ipopt") {
    return std::make_unique<IpoptSolver>(options);
  }
  throw std::invalid_argument("unknown back_end '" + options.back_end +
                              "'; back-ends are: ipopt");
}

}  // namespace wbc::controllers
