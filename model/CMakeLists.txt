# model/: robot description (URDF + SRDF), MuJoCo dynamics, URDF -> MJCF.
add_library(wbc_model
  robot_description.cc
  robot_model.cc
  mjcf_writer.cc
)
target_link_libraries(wbc_model PUBLIC Eigen3::Eigen wbc::mujoco
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)

add_executable(wbc-urdf2mjcf urdf2mjcf_main.cc)
target_link_libraries(wbc-urdf2mjcf PRIVATE wbc_model)
