# planner/: the rows' derivatives, the answer against MuJoCo, the sweep.
wbc_add_test(plan_problem_test SOURCES plan_problem_test.cc LIBS wbc_planner LABELS planner)
wbc_add_test(planner_test SOURCES planner_test.cc LIBS wbc_planner wbc::mujoco LABELS planner)
# wbcd --plan's checker on its own thread.
wbc_add_test(feasibility_checker_test SOURCES feasibility_checker_test.cc LIBS wbc_feasibility LABELS planner)
