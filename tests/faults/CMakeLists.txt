# faults/: the bounded fault record; counts allocations (malloc_counter.h).
wbc_add_test(fault_log_test SOURCES fault_log_test.cc LIBS wbc_faults LABELS faults)
