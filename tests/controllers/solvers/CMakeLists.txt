# Tests of controllers/solvers/: one executable for the solver layer.
wbc_add_test(solvers_test
  SOURCES qp_problem_test.cc qp_solver_test.cc ipopt_solver_test.cc
  LIBS wbc_solvers
  LABELS controllers)
