#include "daemon/reference_gate.h"

#include <algorithm>

namespace wbc::daemon {

std::optional<wbc::task_reference_t> ReferenceGate::Hold(const wbc::task_reference_t& reference) {
  std::optional<wbc::task_reference_t> superseded;
  const auto same = std::find_if(open_.begin(), open_.end(),
                                 [&](const wbc::task_reference_t& r) { return r.task == reference.task; });
  if (same != open_.end()) {
    superseded = *same;
    open_.erase(same);
  }
  open_.push_back(reference);
  return superseded;
}

const std::vector<wbc::task_reference_t>* ReferenceGate::StartCheck() {
  if (!checking_.empty() || open_.empty()) return nullptr;
  std::swap(checking_, open_);
  open_.clear();
  return &checking_;
}

std::vector<wbc::task_reference_t> ReferenceGate::Answered(int64_t id) {
  std::vector<wbc::task_reference_t> out;
  if (checking_.empty() || checking_.back().utime != id) return out;
  std::swap(out, checking_);
  return out;
}

std::vector<wbc::task_reference_t> ReferenceGate::DropAll() {
  std::vector<wbc::task_reference_t> out;
  std::swap(out, checking_);
  out.insert(out.end(), open_.begin(), open_.end());
  open_.clear();
  return out;
}

}  // namespace wbc::daemon
