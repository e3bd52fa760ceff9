# wbc_tasks: the concrete tasks. The Task base (task.cc) is compiled by
# wbc_stack, next to BuildTaskRows, which applies gains, masks and weights.
add_library(wbc_tasks
  pose_error.cc
  cartesian_task.cc
  com_task.cc
  postural_task.cc
  contact_task.cc
  minimum_velocity_task.cc
)
target_link_libraries(wbc_tasks PUBLIC wbc_model)
