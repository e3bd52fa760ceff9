# bench/: wbc-bench, the cost of the daemon's control tick on the COMAN squat
# (full Controller::Tick per back-end and the floor). See bench/README.md.
add_library(wbc_bench
  squat_recording.cc
  tick_floor.cc
  tick_replay.cc
  tick_statistics.cc
)
target_link_libraries(wbc_bench PUBLIC wbc_daemon wbc_sim)

add_executable(wbc-bench wbc_bench_main.cc)
target_link_libraries(wbc-bench PRIVATE wbc_bench wbc_data_path)

# wbc-self-collision-bench: self-collision distances and the constraint's cost on the squat.
add_executable(wbc-self-collision-bench self_collision_bench.cc)
target_link_libraries(wbc-self-collision-bench PRIVATE wbc_bench wbc_data_path yaml-cpp)

# Smoke test (no timing assertion): a short active-set run prints JSON with the keys.
add_test(NAME wbc_bench_smoke
  COMMAND ${CMAKE_COMMAND} -DBENCH=$<TARGET_FILE:wbc-bench>
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_bench_json.cmake)
set_tests_properties(wbc_bench_smoke PROPERTIES LABELS "bench" TIMEOUT 300)

# Smoke test (no timing assertion): every part runs, through the whole-tick
# comparison with and without the shipped stack's self-collision constraint.
add_test(NAME wbc_self_collision_bench_smoke
  COMMAND wbc-self-collision-bench --repeat 1)
set_tests_properties(wbc_self_collision_bench_smoke PROPERTIES LABELS "bench" TIMEOUT 300
  PASS_REGULAR_EXPRESSION "with it so configured +median")
