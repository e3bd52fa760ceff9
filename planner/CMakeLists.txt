# planner/: the static, position-level torque-feasibility planner: a plan
# file's priority levels as nonlinear programs through Ipopt (planner.h),
# over the configuration and the contact wrenches (plan_problem.h);
# wbc-plan.
add_library(wbc_planner
  plan_config.cc
  plan_problem.cc
  planner.cc
  plan_report.cc
)
target_link_libraries(wbc_planner PUBLIC wbc_model wbc_stack_file Eigen3::Eigen
  PRIVATE wbc_solvers wbc::ipopt wbc::mujoco)

# The planner's check of wbcd's references (wbcd --plan), on a thread of its
# own, answered as wbc.plan_check_t.
add_library(wbc_feasibility STATIC feasibility_checker.cc)
target_link_libraries(wbc_feasibility PUBLIC wbc_planner wbc_lcmtypes Threads::Threads)

add_executable(wbc-plan wbc_plan_main.cc)
target_link_libraries(wbc-plan PRIVATE wbc_planner wbc_data_path)
