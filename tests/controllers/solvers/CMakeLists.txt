# Tests of controllers/solvers/: one executable for the solver layer.
wbc_add_test(solvers_test
  SOURCES qp_problem_test.cc qp_solver_test.cc ipopt_solver_test.cc
    dense_ldlt_test.cc ipopt_ma27_slot_test.cc
  LIBS wbc_solvers
  LABELS controllers)
# The active-set back-end: its own executable, because it counts mallocs
# (malloc_counter.h interposes the malloc family for the whole program).
wbc_add_test(active_set_solver_test
  SOURCES active_set_solver_test.cc
  LIBS wbc_solvers
  LABELS controllers)
