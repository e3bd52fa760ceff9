# wbc_tasks: the concrete tasks. The Task base (task.cc) is compiled by
# wbc_stack, next to BuildTaskRows, which applies gains, masks and weights;
# wbc_tasks links it so that a consumer of wbc_tasks alone resolves
# Task::Task.
add_library(wbc_tasks
  pose_error.cc
  cartesian_task.cc
  com_task.cc
  postural_task.cc
  contact_task.cc
  minimum_velocity_task.cc
)
target_link_libraries(wbc_tasks PUBLIC wbc_model)
if(EXISTS ${PROJECT_SOURCE_DIR}/controllers/stack/CMakeLists.txt)
  target_link_libraries(wbc_tasks PUBLIC wbc_stack)
endif()
