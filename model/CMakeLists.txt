# model/: robot description (URDF + SRDF), MuJoCo dynamics, URDF -> MJCF.
add_library(wbc_model
  robot_description.cc
  base_estimator.cc
  orientation_filter.cc
  robot_model.cc
  static_torque.cc
  servo_model.cc
  mjcf_writer.cc
  self_collision_geometry.cc
  frame_reach.cc
)
target_link_libraries(wbc_model PUBLIC Eigen3::Eigen wbc::mujoco
  PRIVATE urdfdom::urdfdom_model tinyxml2::tinyxml2)

# wbc_data_path: where the programs find the data files (data_path.h): the
# installed <prefix>/share/wbc, else this source tree. The programs' own
# lookup, not part of the installed libraries.
add_library(wbc_data_path STATIC data_path.cc)
file(RELATIVE_PATH wbc_bin_to_data_dir
  "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/wbc")
target_compile_definitions(wbc_data_path PRIVATE
  WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" WBC_BIN_TO_DATA_DIR="${wbc_bin_to_data_dir}")

add_executable(wbc-urdf2mjcf urdf2mjcf_main.cc)
target_link_libraries(wbc-urdf2mjcf PRIVATE wbc_model)

# Regenerates COMAN's MJCF into the build tree (<build>/mjcf/); the committed
# copies in mjcf/ must stay byte-identical (tests/model/mjcf_writer_test checks).
add_custom_target(wbc_mjcf
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/mjcf
  COMMAND wbc-urdf2mjcf model/coman/coman.urdf --srdf model/coman/coman.srdf
          -o ${CMAKE_BINARY_DIR}/mjcf/coman.xml
  COMMAND wbc-urdf2mjcf model/coman/coman.urdf --srdf model/coman/coman.srdf --scene
          -o ${CMAKE_BINARY_DIR}/mjcf/coman_scene.xml
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS wbc-urdf2mjcf
  COMMENT "wbc-urdf2mjcf: COMAN -> ${CMAKE_BINARY_DIR}/mjcf/coman.xml, coman_scene.xml"
  VERBATIM)

add_executable(wbc-model-info model_info_main.cc)
target_link_libraries(wbc-model-info PRIVATE wbc_model wbc_data_path)
