# faults/: a process's bounded record of the faults it met (fault_log.h),
# shared by wbcd, wbc-sim, wbc-hwbridge and wbc-scenario, and its copy into
# the daemon's status (status_faults.h).
add_library(wbc_faults fault_log.cc status_faults.cc)
target_link_libraries(wbc_faults PUBLIC wbc_lcmtypes)
