# One test executable per source file of model/.
foreach(t robot_description robot_model robot_model_allocation mjcf_writer coman_standing
          static_torque self_collision_geometry frame_reach)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.cc)
    wbc_add_test(${t}_test SOURCES ${t}_test.cc LIBS wbc_model LABELS model)
  endif()
endforeach()

# The base estimator against the simulator's ground truth on the recorded
# squat (bench/squat_recording.h runs the real controller and physics).
wbc_add_test(base_estimator_test SOURCES base_estimator_test.cc LIBS wbc_bench LABELS model)

# wbc-model-info and wbc-urdf2mjcf as processes (no LCM): usage, exit status.
wbc_add_test(model_programs_test SOURCES model_programs_test.cc LIBS wbc_model LABELS process)
target_compile_definitions(model_programs_test PRIVATE
  WBC_MODEL_INFO_EXE="$<TARGET_FILE:wbc-model-info>"
  WBC_URDF2MJCF_EXE="$<TARGET_FILE:wbc-urdf2mjcf>")
add_dependencies(model_programs_test wbc-model-info wbc-urdf2mjcf)
