# Tests of bench/: the back-ends cross-checked on the recorded squat.
wbc_add_test(bench_test SOURCES squat_cross_check_test.cc LIBS wbc_bench LABELS bench)
