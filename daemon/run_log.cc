#include "daemon/run_log.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "daemon/controller.h"
#include "model/join.h"
#include "wbc/joint_command_t.hpp"

namespace wbc::daemon {
namespace {

constexpr double kBinRatio = 1.01;

bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

// A number starts at s[i]: a digit, or a minus sign before one, that does
// not continue a name ("LWrj2" is a name, "-2.5" and "2" are numbers).
bool NumberStartsAt(const std::string& s, std::size_t i) {
  if (i > 0 && IsNameChar(s[i - 1])) return false;
  if (IsDigit(s[i])) return true;
  return s[i] == '-' && i + 1 < s.size() && IsDigit(s[i + 1]);
}

std::size_t SkipNumber(const std::string& s, std::size_t i) {
  if (s[i] == '-') ++i;
  while (i < s.size() && (IsDigit(s[i]) || s[i] == '.')) ++i;
  return i;
}

std::string Seconds(int64_t utime) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", static_cast<double>(utime) * 1e-6);
  return text;
}

// "1 tick", "2 ticks".
std::string Ticks(int64_t n) { return std::to_string(n) + (n == 1 ? " tick" : " ticks"); }

}  // namespace

RunLog::RunLog(std::ostream& events) : events_(events) {
  fault_text_.reserve(512);
  relaxed_names_.reserve(8);
}

bool RunLog::SameKind(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const bool na = NumberStartsAt(a, i), nb = NumberStartsAt(b, j);
    if (na && nb) {
      i = SkipNumber(a, i);
      j = SkipNumber(b, j);
      continue;
    }
    if (na != nb || a[i] != b[j]) return false;
    ++i;
    ++j;
  }
  return i == a.size() && j == b.size();
}

void RunLog::StreamStale(int64_t last_utime, double age_ms) {
  ++summary_.stale_periods;
  events_ << "wbcd: state stream stale: no WBC_STATE for " << static_cast<int64_t>(age_ms)
          << " ms after t = " << Seconds(last_utime) << " s; holding (stale period "
          << summary_.stale_periods << ")\n";
}

void RunLog::StreamResumed(int64_t utime, double stale_s) {
  char wall[32];
  std::snprintf(wall, sizeof(wall), "%.3f", stale_s);
  events_ << "wbcd: state stream resumed at t = " << Seconds(utime) << " s after " << wall
          << " s without states; restarting from the measured state\n";
}

std::ostream& RunLog::Line(int64_t utime) {
  events_ << "wbcd: tick " << summary_.ticks << " at t = " << Seconds(utime) << " s: ";
  return events_;
}

bool RunLog::MayPrint(Period& p, int64_t utime) {
  if (utime < p.window_start_us || utime - p.window_start_us >= 1000000) {
    p.window_start_us = utime;
    p.lines_in_window = 0;
  }
  if (p.lines_in_window >= kMaxLinesPerSecond) return false;
  ++p.lines_in_window;
  return true;
}

void RunLog::Changed(Period& p, const wbc::controller_status_t& status, bool now_active,
                     const std::string& what, const char* noun, const char* ended) {
  const bool was_active = p.active;
  const int64_t previous_ticks = p.ticks;
  p.active = now_active;
  p.ticks = now_active ? 1 : 0;
  if (!MayPrint(p, status.utime)) {
    ++p.left_out;
    return;
  }
  std::ostream& out = Line(status.utime);
  if (now_active) {
    out << what;
    if (was_active) out << " (the previous " << noun << " lasted " << Ticks(previous_ticks) << ")";
  } else {
    out << ended << " after " << Ticks(previous_ticks);
  }
  if (p.left_out > 0) {
    out << "; " << p.left_out << " earlier " << noun << " changes not shown";
    p.left_out = 0;
  }
  out << "\n";
}

void RunLog::Tick(const wbc::controller_status_t& status,
                  const std::vector<std::string>& relaxed_constraints) {
  ++summary_.ticks;
  last_utime_ = status.utime;
  if (!answered_) {
    answered_ = true;
    events_ << "wbcd: first state answered: seq " << status.state_seq << " at t = "
            << Seconds(status.utime) << " s\n";
  }
  if (status.mode == wbc::joint_command_t::MODE_HOLD) ++summary_.hold_ticks;
  if (status.relaxed) ++summary_.relaxed_ticks;

  const std::string& fault = status.fault;
  const bool only_relaxed = status.relaxed && fault.rfind(kRelaxedFault, 0) == 0;
  const bool has_fault = !fault.empty() && !only_relaxed;
  if (has_fault) ++summary_.fault_ticks;
  if (has_fault != fault_.active || (has_fault && !SameKind(fault, fault_text_))) {
    if (has_fault) fault_text_.assign(fault);
    Changed(fault_, status, has_fault, fault, "fault", "fault cleared");
  } else if (has_fault) {
    ++fault_.ticks;
  }

  if (status.relaxed != relaxed_.active ||
      (status.relaxed && relaxed_constraints != relaxed_names_)) {
    if (status.relaxed) relaxed_names_ = relaxed_constraints;
    scratch_.assign(kRelaxedFault);
    for (const auto& name : relaxed_constraints) scratch_.append(" ").append(name);
    Changed(relaxed_, status, status.relaxed, scratch_, "relaxation", "stack no longer relaxed");
  } else if (status.relaxed) {
    ++relaxed_.ticks;
  }

  const double t_us = status.tick_time_us;
  int bin = 0;
  if (t_us >= 1.0) {
    bin = std::min(kBins - 1, static_cast<int>(std::floor(std::log(t_us) / std::log(kBinRatio))));
  }
  ++tick_bins_[bin];
  summary_.tick_max_us = std::max(summary_.tick_max_us, t_us);
}

void RunLog::Finish() {
  if (fault_.left_out > 0) {
    Line(last_utime_) << fault_.left_out << " later fault changes not shown; at exit: "
                      << (fault_.active ? fault_text_ : std::string("no fault")) << "\n";
    fault_.left_out = 0;
  }
  if (relaxed_.left_out > 0) {
    Line(last_utime_) << relaxed_.left_out << " later relaxation changes not shown; at exit: "
                      << (relaxed_.active ? std::string(kRelaxedFault) + " " + model::Join(relaxed_names_, " ")
                                          : std::string("not relaxed"))
                      << "\n";
    relaxed_.left_out = 0;
  }
}

RunSummary RunLog::Summary() const {
  RunSummary s = summary_;
  if (s.ticks > 0) {
    const int64_t rank = (s.ticks + 1) / 2;  // nearest rank, the lower middle
    int64_t seen = 0;
    for (int k = 0; k < kBins; ++k) {
      seen += tick_bins_[k];
      if (seen >= rank) {
        s.tick_median_us = std::min(s.tick_max_us, std::pow(kBinRatio, k + 0.5));
        break;
      }
    }
  }
  return s;
}

std::string RunLog::SummaryLine() const {
  const RunSummary s = Summary();
  char line[400];
  std::snprintf(line, sizeof(line),
                "wbcd: ticks=%lld states_refused=%lld references_refused=%lld stale_periods=%lld "
                "hold_ticks=%lld relaxed_ticks=%lld fault_ticks=%lld tick_median=%.1f us "
                "tick_max=%.1f us",
                static_cast<long long>(s.ticks), static_cast<long long>(s.states_refused),
                static_cast<long long>(s.references_refused),
                static_cast<long long>(s.stale_periods), static_cast<long long>(s.hold_ticks),
                static_cast<long long>(s.relaxed_ticks), static_cast<long long>(s.fault_ticks),
                s.tick_median_us, s.tick_max_us);
  return line;
}

}  // namespace wbc::daemon
