#include "daemon/reference_acks.h"

#include <utility>

namespace wbc::daemon {

ReferenceAcks::ReferenceAcks() { Reserve(); }

void ReferenceAcks::Reserve() {
  utime_.reserve(kMaxPerStatus);
  task_.reserve(kMaxPerStatus);
  accepted_flag_.reserve(kMaxPerStatus);
  error_.reserve(kMaxPerStatus);
}

void ReferenceAcks::Record(int64_t utime, const std::string& task, const std::string& error) {
  const bool accepted = error.empty();
  ++(accepted ? accepted_ : refused_);
  if (static_cast<int>(utime_.size()) >= kMaxPerStatus) {
    ++unreported_;
    return;
  }
  utime_.push_back(utime);
  task_.push_back(task);
  accepted_flag_.push_back(accepted ? 1 : 0);
  error_.push_back(error);
}

void ReferenceAcks::MoveInto(wbc::controller_status_t& status) {
  // The status's previous arrays come back to be reused: clear keeps their
  // capacity (the first time they may have none: Reserve).
  std::swap(utime_, status.reference_utime);
  std::swap(task_, status.reference_task);
  std::swap(accepted_flag_, status.reference_accepted);
  std::swap(error_, status.reference_error);
  status.num_references = static_cast<int32_t>(status.reference_utime.size());
  status.references_unreported = unreported_;
  status.references_accepted = accepted_;
  status.references_refused = refused_;
  utime_.clear();
  task_.clear();
  accepted_flag_.clear();
  error_.clear();
  Reserve();
  unreported_ = 0;
}

}  // namespace wbc::daemon
