# controllers/solvers/: the plain per-level QP and its back-ends. Only this
# library sees Ipopt; everything above it talks to QpSolver.
add_library(wbc_solvers
  qp_problem.cc
  qp_solver.cc
  ipopt_solver.cc
  ipopt_ma27_slot.cc
  dense_ldlt.cc
  active_set_solver.cc)
target_link_libraries(wbc_solvers
  PUBLIC Eigen3::Eigen
  PRIVATE wbc::ipopt)

# Hand-run timing of the ipopt back-end (README.md); not built by default.
add_executable(ipopt_solver_bench EXCLUDE_FROM_ALL ipopt_solver_bench.cc)
target_link_libraries(ipopt_solver_bench PRIVATE wbc_solvers)

# Hand-run timing of the active-set back-end; not built by default.
add_executable(active_set_solver_bench EXCLUDE_FROM_ALL active_set_solver_bench.cc)
target_link_libraries(active_set_solver_bench PRIVATE wbc_solvers)
