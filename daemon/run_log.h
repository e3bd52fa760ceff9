#pragma once
// What wbcd tells whoever started it, besides the bus: one line on stderr
// per notable event, and one summary line on stdout at exit (as wbc-sim
// prints one), every line prefixed "wbcd: ".
//
// Events:
//  - the first state answered;
//  - the state stream going stale (wbcd holds) and resuming (the kinematic
//    state restarts from the measured one);
//  - a fault period beginning: the controller's status fault differs in kind
//    from the previous tick's (the kind is the text with its numbers left
//    out, so a torque fault whose value changes every tick is one period);
//    changing kind, with how many ticks the previous one lasted; and ending;
//  - the same for the stack relaxing (the relaxed constraints' names are the
//    kind). A tick whose only fault is the relaxation ("stack relaxed ...")
//    counts as relaxed, not as a fault.
// A fault or relaxation that changes on every tick (a torque at the edge of
// its limit) would still be a line per tick: each of the two gets at most
// kMaxLinesPerSecond lines per second of state time; the next line it
// prints (or Finish) says how many changes it left out.
//
// Tick() runs once per control tick next to the controller's (which must
// not allocate): it counts, compares strings in place and allocates nothing
// while a period goes on; only a line (an event) allocates.

#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "wbc/controller_status_t.hpp"

namespace wbc::daemon {

struct RunSummary {
  int64_t ticks = 0;               // statuses the controller filled
  int64_t states_refused = 0;      // WBC_STATE messages refused (malformed, wrong joints, ...)
  int64_t references_refused = 0;  // WBC_REFERENCE messages refused
  int64_t stale_periods = 0;       // times the state stream went stale
  int64_t hold_ticks = 0;          // ticks that commanded a hold (the stack gave no usable x)
  int64_t relaxed_ticks = 0;       // ticks on which the stack relaxed
  int64_t fault_ticks = 0;         // ticks whose status had a fault other than the relaxation
  double tick_median_us = 0.0;     // of status.tick_time_us, to 1 %; 0 without ticks
  double tick_max_us = 0.0;
};

class RunLog {
 public:
  static constexpr int kMaxLinesPerSecond = 5;

  // Event lines go to `events` (wbcd: std::cerr).
  explicit RunLog(std::ostream& events);

  void StateRefused() { ++summary_.states_refused; }
  void ReferenceRefused() { ++summary_.references_refused; }

  // The stream went stale: no state for age_ms (wall clock) after the state
  // at last_utime (us).
  void StreamStale(int64_t last_utime, double age_ms);
  // A state came again (at utime, us) after stale_s of wall time.
  void StreamResumed(int64_t utime, double stale_s);

  // One control tick: `status` as the controller filled it (before wbcd
  // adds a fault of its own), `relaxed_constraints` the stack's names of
  // the constraints relaxed this tick (empty if none).
  void Tick(const wbc::controller_status_t& status,
            const std::vector<std::string>& relaxed_constraints);

  // At exit: a line for each of the two whose last changes were left out.
  void Finish();

  RunSummary Summary() const;
  // "wbcd: ticks=... states_refused=... ... tick_max=... us".
  std::string SummaryLine() const;

  // True if a and b are equal once every run of digits (with its decimal
  // point) is taken as one and the same token: the same kind of fault.
  static bool SameKind(const std::string& a, const std::string& b);

 private:
  // A kind that holds over ticks (a fault, a relaxation), its lines
  // rate-limited.
  struct Period {
    bool active = false;
    int64_t ticks = 0;           // of the current kind so far
    int64_t window_start_us = 0;  // the rate limit's second
    int lines_in_window = 0;
    int64_t left_out = 0;  // changes not printed since the last line
  };
  // Whether a line may be printed now (state time utime); counts it.
  bool MayPrint(Period& p, int64_t utime);
  std::ostream& Line(int64_t utime);
  void Changed(Period& p, const wbc::controller_status_t& status, bool now_active,
               const std::string& what, const char* noun, const char* ended);

  std::ostream& events_;
  RunSummary summary_;
  bool answered_ = false;
  int64_t last_tick_ = 0;   // summary_.ticks of the last Tick
  int64_t last_utime_ = 0;  // its state time
  Period fault_, relaxed_;
  std::string fault_text_;  // the current fault (reserved: assign does not allocate)
  std::vector<std::string> relaxed_names_;
  std::string scratch_;
  // Tick times: bin k holds [1.01^k, 1.01^(k+1)) us (bin 0 also below 1 us).
  static constexpr int kBins = 1400;  // up to 1.01^1400 us, about 1.1 s
  std::array<int64_t, kBins> tick_bins_{};
};

}  // namespace wbc::daemon
