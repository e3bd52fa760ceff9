#include "faults/fault_log.h"

#include <chrono>
#include <cstring>
#include <ostream>
#include <sstream>

namespace wbc::faults {
namespace {

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool IsPowerOfTwo(int64_t n) { return n > 0 && (n & (n - 1)) == 0; }

}  // namespace

FaultLog::FaultLog(std::string program, std::ostream* err, Clock clock)
    : program_(std::move(program)), err_(err), clock_(clock != nullptr ? clock : &SteadySeconds) {
  for (std::string& text : recent_) text.reserve(kMaxTextLength);
}

FaultLog::Kind& FaultLog::Find(const char* kind) {
  for (int i = 0; i < num_kinds_; ++i) {
    if (std::strcmp(kinds_[i].name, kind) == 0) return kinds_[i];
  }
  if (num_kinds_ < kMaxKinds - 1) {
    kinds_[num_kinds_].name = kind;
    return kinds_[num_kinds_++];
  }
  // The last slot is "other", for every kind beyond the first ones.
  if (num_kinds_ == kMaxKinds - 1) kinds_[num_kinds_++].name = "other";
  return kinds_[kMaxKinds - 1];
}

bool FaultLog::MayWrite(int64_t count_of_kind) {
  if (err_ == nullptr || !IsPowerOfTwo(count_of_kind)) return false;
  const double now_s = clock_();
  if (window_start_s_ < 0 || now_s - window_start_s_ >= 1.0) {
    window_start_s_ = now_s;
    lines_in_window_ = 0;
  }
  if (lines_in_window_ >= kMaxLinesPerSecond) return false;
  ++lines_in_window_;
  return true;
}

FaultLog::Kind& FaultLog::Keep(const char* kind, const std::string& text) {
  Kind& k = Find(kind);
  ++k.count;
  ++total_;
  recent_[next_recent_].assign(text, 0, kMaxTextLength);
  next_recent_ = (next_recent_ + 1) % kMaxRecent;
  if (num_recent_ < kMaxRecent) ++num_recent_;
  return k;
}

void FaultLog::Record(const char* kind, const std::string& text) { Keep(kind, text); }

bool FaultLog::Report(const char* kind, const std::string& text) {
  const Kind& k = Keep(kind, text);
  if (!MayWrite(k.count)) {
    ++suppressed_;
    ++suppressed_unsaid_;
    return false;
  }
  *err_ << program_ << ": " << recent(num_recent_ - 1);
  if (k.count > 1) *err_ << " (" << kind << " #" << k.count << ")";
  // What was held back since the last line written is said once.
  if (suppressed_unsaid_ > 0) *err_ << " [" << suppressed_unsaid_ << " more not shown]";
  *err_ << "\n";
  suppressed_unsaid_ = 0;
  return true;
}

int64_t FaultLog::count(const char* kind) const {
  for (int i = 0; i < num_kinds_; ++i) {
    if (std::strcmp(kinds_[i].name, kind) == 0) return kinds_[i].count;
  }
  return 0;
}

const std::string& FaultLog::recent(int i) const {
  return recent_[(next_recent_ - num_recent_ + i + kMaxRecent) % kMaxRecent];
}

std::string FaultLog::SummaryLine() const {
  std::ostringstream out;
  out << "faults:";
  if (num_kinds_ == 0) out << " none";
  for (int i = 0; i < num_kinds_; ++i) out << " " << kinds_[i].name << "=" << kinds_[i].count;
  if (suppressed_ > 0) out << " (" << suppressed_ << " not logged)";
  return out.str();
}

}  // namespace wbc::faults
