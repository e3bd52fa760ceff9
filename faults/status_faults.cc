#include "faults/status_faults.h"

#include <algorithm>

namespace wbc::faults {

void FillStatusFaults(const FaultLog& log, wbc::controller_status_t* status) {
  const int kinds = std::min<int>(log.num_kinds(), wbc::controller_status_t::MAX_FAULT_KINDS);
  status->num_fault_kinds = kinds;
  status->fault_kind.resize(kinds);
  status->fault_count.resize(kinds);
  for (int i = 0; i < kinds; ++i) {
    if (status->fault_kind[i] != log.kind(i)) status->fault_kind[i] = log.kind(i);
    status->fault_count[i] = log.count(i);
  }
  const int recent = std::min<int>(log.num_recent(), wbc::controller_status_t::MAX_RECENT_FAULTS);
  status->num_recent_faults = recent;
  status->recent_fault.resize(recent);
  for (int i = 0; i < recent; ++i) {
    const std::string& text = log.recent(log.num_recent() - recent + i);
    if (status->recent_fault[i] != text) status->recent_fault[i] = text;
  }
}

}  // namespace wbc::faults
