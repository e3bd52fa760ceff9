# faults/: a process's bounded record of the faults it met (fault_log.h),
# shared by wbcd, wbc-sim, wbc-hwbridge and wbc-scenario.
add_library(wbc_faults fault_log.cc)
