#pragma once
// The acknowledgements of the references (WBC_REFERENCE) wbcd handled since
// its last status, for the next one (controller_status_t's num_references,
// reference_* and references_* fields): a client gives each reference its
// own utime and waits for a status listing it, taken or refused with the
// reason, instead of guessing from the status's one fault line.
//
// Bounded: at most controller_status_t::MAX_REFERENCES per status, the rest
// counted as unreported. The arrays are reserved once and handed to the
// status by swapping (no copy): recording a reference allocates only for a
// task name or reason longer than the strings' small-buffer size, and
// MoveInto allocates nothing once both sides have their capacity.

#include <cstdint>
#include <string>
#include <vector>

#include "wbc/controller_status_t.hpp"

namespace wbc::daemon {

class ReferenceAcks {
 public:
  static constexpr int kMaxPerStatus = wbc::controller_status_t::MAX_REFERENCES;

  ReferenceAcks();

  // One reference handled: its utime and task as received (0 and "" for a
  // message that could not be decoded) and why it was refused ("" when it
  // was accepted).
  void Record(int64_t utime, const std::string& task, const std::string& error);

  // Writes the references recorded since the previous call, the count left
  // out and the running totals into `status` (its num_references matching
  // its arrays), then starts afresh. Call it for every status published.
  void MoveInto(wbc::controller_status_t& status);

  int64_t accepted() const { return accepted_; }
  int64_t refused() const { return refused_; }

 private:
  void Reserve();

  std::vector<int64_t> utime_;
  std::vector<std::string> task_;
  std::vector<int8_t> accepted_flag_;
  std::vector<std::string> error_;
  int32_t unreported_ = 0;
  int64_t accepted_ = 0;
  int64_t refused_ = 0;
};

}  // namespace wbc::daemon
