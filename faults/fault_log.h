#pragma once
// A process's record of the faults it met, in bounded memory whatever
// arrives: a count per kind (at most kMaxKinds kinds; later new kinds are
// counted under "other"), the texts of the last kMaxRecent faults, and
// stderr rate-limited: of each kind the 1st, 2nd, 4th, 8th ... occurrence
// is written, and at most kMaxLinesPerSecond lines a second in all; a line
// written after some were held back says how many. A flood of made-up
// faults (invented joint names, forged states) thus costs a bounded amount
// of memory and of log, and is still counted.
//
// Kinds are short identifiers with static storage ("utime_leap",
// "reference_refused"): string literals or the names of an enum's values.
// Nothing is allocated once each recent slot has held a text of the
// longest length seen (texts are cut at kMaxTextLength).

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>

namespace wbc::faults {

class FaultLog {
 public:
  static constexpr int kMaxKinds = 32;
  static constexpr int kMaxRecent = 8;
  static constexpr int kMaxLinesPerSecond = 20;
  static constexpr std::size_t kMaxTextLength = 240;

  // Seconds on a monotonic clock; the default is std::chrono::steady_clock.
  using Clock = double (*)();

  // Lines go to *err as "<program>: <text>"; err may be nullptr (no log).
  explicit FaultLog(std::string program, std::ostream* err, Clock clock = nullptr);

  // Counts a fault of `kind`, keeps `text` among the recent ones and writes
  // it when the rate limit allows. Returns whether it was written.
  bool Report(const char* kind, const std::string& text);
  // Counts and keeps it as Report does, but never writes it (the caller
  // logs it in a form of its own).
  void Record(const char* kind, const std::string& text);

  int64_t total() const { return total_; }
  // The count of `kind` (0 when it never occurred).
  int64_t count(const char* kind) const;
  int num_kinds() const { return num_kinds_; }
  const char* kind(int i) const { return kinds_[i].name; }
  int64_t count(int i) const { return kinds_[i].count; }

  // The recent texts, i = 0 the oldest, i < num_recent().
  int num_recent() const { return num_recent_; }
  const std::string& recent(int i) const;
  // Lines held back by the rate limit, in all.
  int64_t suppressed() const { return suppressed_; }

  // "faults: utime_leap=3 reference_refused=1" ("faults: none").
  std::string SummaryLine() const;

 private:
  struct Kind {
    const char* name = nullptr;
    int64_t count = 0;
  };
  Kind& Find(const char* kind);
  Kind& Keep(const char* kind, const std::string& text);  // counted, kept
  bool MayWrite(int64_t count_of_kind);

  std::string program_;
  std::ostream* err_;
  Clock clock_;
  std::array<Kind, kMaxKinds> kinds_{};
  int num_kinds_ = 0;
  int64_t total_ = 0;
  std::array<std::string, kMaxRecent> recent_;
  int num_recent_ = 0, next_recent_ = 0;
  double window_start_s_ = -1.0;
  int lines_in_window_ = 0;
  int64_t suppressed_ = 0, suppressed_unsaid_ = 0;
};

}  // namespace wbc::faults
