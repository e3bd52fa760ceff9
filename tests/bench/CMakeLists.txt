# Tests of bench/: the back-ends cross-checked on the recorded squat.
wbc_add_test(bench_test SOURCES squat_cross_check_test.cc LIBS wbc_bench LABELS bench)

# wbc-bench and wbc-self-collision-bench as processes: usage, exit status.
wbc_add_test(bench_programs_test SOURCES bench_programs_test.cc LABELS process)
target_compile_definitions(bench_programs_test PRIVATE
  WBC_BENCH_EXE="$<TARGET_FILE:wbc-bench>"
  WBC_SELF_COLLISION_BENCH_EXE="$<TARGET_FILE:wbc-self-collision-bench>")
add_dependencies(bench_programs_test wbc-bench wbc-self-collision-bench)
