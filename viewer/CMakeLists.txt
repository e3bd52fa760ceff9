# viewer/: pictures of the robot. wbc_viewer draws a logged or live
# robot_state_t with MuJoCo's renderer (OpenGL through GLFW: a hidden window
# for offscreen images, a visible one for the live viewer); wbc-filmstrip
# turns runs' LCM logs into one picture.
add_library(wbc_viewer
  gl_context.cc
  image.cc
  robot_scene.cc
  scene_renderer.cc
  logged_run.cc
  filmstrip.cc
  task_targets.cc
  log_player.cc
  bus_feed.cc
  load_table.cc
  video_pipe.cc
)
target_link_libraries(wbc_viewer PUBLIC wbc_lcmtypes wbc::mujoco wbc::lcm Eigen3::Eigen
  PRIVATE wbc::glfw PNG::PNG)

add_executable(wbc-filmstrip wbc_filmstrip_main.cc filmstrip_options.cc)
target_link_libraries(wbc-filmstrip PRIVATE wbc_viewer wbc_data_path)

add_executable(wbc-viewer wbc_viewer_main.cc viewer_options.cc)
# scenario/stack_names: the tasks' base frames from --stack.
target_link_libraries(wbc-viewer PRIVATE wbc_viewer wbc_scenario wbc_data_path wbc::glfw)
