// wbc-bench: the cost of the daemon's control tick on the COMAN squat.
//
//   wbc-bench [--back-end NAME] [--ticks N] [--json]
//
// Records the squat once (in-process closed loop, active-set stack), then
// replays exactly those states and references through a fresh Controller
// per back-end, timing every Tick, and measures the floor (bench/tick_floor.h)
// on the same states. See bench/README.md.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "bench/squat_recording.h"
#include "bench/tick_floor.h"
#include "bench/tick_replay.h"
#include "bench/tick_statistics.h"
#include "model/command_line.h"
#include "model/data_path.h"

namespace {

using wbc::bench::TickStatistics;

// "1212, 1213" (at most 8 entries, then "...").
std::string ListTicks(const std::vector<int>& ticks) {
  std::string out;
  for (size_t i = 0; i < ticks.size() && i < 8; ++i)
    out += (i ? ", " : "") + std::to_string(ticks[i]);
  if (ticks.size() > 8) out += ", ...";
  return out;
}

const char* const kUsage =
    "usage: wbc-bench [--back-end NAME] [--ticks N] [--json]\n"
    "  Times the daemon's full control tick (dynamics, tasks, constraints, every\n"
    "  level, command) on the recorded COMAN squat, and the floor (dynamics\n"
    "  primitives + one dense LDLT of each level's KKT system).\n"
    "  --back-end NAME  active-set or ipopt (default: both, with their ratio)\n"
    "  --ticks N        states replayed, N > 0 (default: the whole squat, 4000)\n"
    "  --json           print one JSON object instead of the table\n"
    "  --help           this text\n"
    "  Exit status: 0 timed, 1 a run-time failure, 2 bad usage or an unreadable\n"
    "  or invalid model or stack file.\n"
    "  The model and the stack files are <data>/model/coman, <data>/mjcf and\n"
    "  <data>/controllers/config.\n";

struct BackEnd {
  const char* name;
  const char* stack_file;  // relative to the data directory (model/data_path.h)
};
const BackEnd kBackEnds[] = {
    {"active-set", "controllers/config/coman_squat.yaml"},
    {"ipopt", "controllers/config/coman_squat_ipopt.yaml"},
};

struct Options {
  std::vector<BackEnd> back_ends;
  int ticks = 0;  // 0: defaults
  bool json = false;
};

[[noreturn]] void BadUsage(const std::string& why) {
  std::fprintf(stderr, "wbc-bench: %s\n%s%s", why.c_str(), kUsage,
               wbc::model::DataDirectoryLine().c_str());
  std::exit(2);
}

Options ParseOptions(int argc, char** argv) {
  Options o;
  std::string back_end;
  // Options take their value as the next argument or after '=' (--ticks=50).
  for (int i = 1; i < argc; ++i) {
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
    std::string arg = split.name;
    const std::string inline_value = split.value;
    const bool has_inline_value = split.has_value;
    if (has_inline_value && (arg == "--help" || arg == "--json")) {
      BadUsage(arg + " takes no value");
    } else if (arg == "--help" || arg == "-h") {
      std::fputs(kUsage, stdout);
      std::fputs(wbc::model::DataDirectoryLine().c_str(), stdout);
      std::exit(0);
    } else if (arg == "--json") {
      o.json = true;
    } else if (arg == "--back-end" || arg == "--ticks") {
      if (!has_inline_value && i + 1 >= argc) BadUsage(arg + " needs a value");
      const std::string value = has_inline_value ? inline_value : argv[++i];
      if (arg == "--back-end") {
        back_end = value;
      } else {
        char* end = nullptr;
        const long n = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || n <= 0 || n > 10000000) {
          BadUsage("--ticks: expected an integer > 0, got '" + value + "'");
        }
        o.ticks = static_cast<int>(n);
      }
    } else {
      BadUsage("unknown argument '" + arg + "'");
    }
  }
  for (const BackEnd& b : kBackEnds) {
    if (back_end.empty() || back_end == b.name) o.back_ends.push_back(b);
  }
  if (o.back_ends.empty())
    BadUsage("--back-end: expected active-set or ipopt, got '" + back_end + "'");
  return o;
}

struct BackEndRun {
  BackEnd back_end;
  int ticks = 0;
  wbc::bench::ReplayResult replay;
  TickStatistics tick, solve, rest;
  std::vector<TickStatistics> levels;
  std::vector<TickStatistics> iterations;  // per level
};

// rest per tick = tick - solve; the dynamics median is subtracted afterwards.
std::vector<double> TickMinusSolve(const wbc::bench::ReplayResult& r) {
  std::vector<double> out(r.tick_us.size());
  for (size_t k = 0; k < out.size(); ++k) out[k] = r.tick_us[k] - r.solve_us[k];
  return out;
}

void PrintJson(const std::vector<BackEndRun>& runs, const wbc::bench::FloorResult& floor,
               double dynamics_us, int recorded, const std::vector<int>& recording_holds,
               double ratio) {
  std::printf("{\"back_ends\": {");
  for (size_t i = 0; i < runs.size(); ++i) {
    const BackEndRun& r = runs[i];
    std::printf(
        "%s\"%s\": {\"ticks\": %d, \"tick_us\": {\"median\": %.3f, \"p90\": %.3f, "
        "\"p99\": %.3f, \"max\": %.3f, \"mean\": %.3f}, \"levels_us\": [",
        i ? ", " : "", r.back_end.name, r.ticks, r.tick.median, r.tick.p90, r.tick.p99, r.tick.max,
        r.tick.mean);
    for (size_t l = 0; l < r.levels.size(); ++l)
      std::printf("%s%.3f", l ? ", " : "", r.levels[l].median);
    std::printf("], \"levels_p99_us\": [");
    for (size_t l = 0; l < r.levels.size(); ++l)
      std::printf("%s%.3f", l ? ", " : "", r.levels[l].p99);
    std::printf("], \"levels_iterations\": [");
    for (size_t l = 0; l < r.iterations.size(); ++l)
      std::printf("%s%.1f", l ? ", " : "", r.iterations[l].mean);
    std::printf(
        "], \"phases_us\": {\"dynamics\": %.3f, \"solve\": %.3f, \"rest\": %.3f}, "
        "\"hold_ticks\": %d, \"relaxed_ticks\": %d}",
        dynamics_us, r.solve.median, r.rest.median - dynamics_us,
        static_cast<int>(r.replay.hold_ticks.size()), r.replay.relaxed_ticks);
  }
  std::printf(
      "}, \"floor_us\": %.3f, \"floor_parts_us\": {\"update\": %.3f, \"queries\": %.3f, "
      "\"kkt\": [",
      floor.total_us.median, floor.update_us.median, floor.queries_us.median);
  for (size_t l = 0; l < floor.kkt_us.size(); ++l)
    std::printf("%s%.3f", l ? ", " : "", floor.kkt_us[l].median);
  std::printf("], \"kkt_size\": [");
  for (size_t l = 0; l < floor.kkt_size.size(); ++l)
    std::printf("%s%d", l ? ", " : "", floor.kkt_size[l]);
  std::printf("]}, \"ticks\": %d, \"recording_hold_ticks\": %d", recorded,
              static_cast<int>(recording_holds.size()));
  if (ratio > 0)
    std::printf(", \"ipopt_over_active_set\": %.3f, \"ratio_ticks\": %d", ratio, recorded);
  std::printf("}\n");
}

void PrintTable(const std::vector<BackEndRun>& runs, const wbc::bench::FloorResult& floor,
                double dynamics_us, int recorded, const std::vector<int>& recording_holds,
                double ratio) {
  std::printf(
      "wbc-bench: COMAN squat, %d recorded states at 1 kHz (hands 0.18 m down from t = 1 s,\n"
      "up from t = 2 s); full Controller::Tick, steady_clock, microseconds per tick\n\n",
      recorded);
  if (!recording_holds.empty()) {
    std::printf("(the recording closed loop answered %d of them with a hold command: ticks %s)\n\n",
                static_cast<int>(recording_holds.size()), ListTicks(recording_holds).c_str());
  }
  std::printf("%-11s %6s %9s %9s %9s %9s | %9s %9s %9s | levels (median)\n", "back-end", "ticks",
              "median", "p90", "p99", "max", "dynamics", "solve", "rest");
  for (const BackEndRun& r : runs) {
    std::printf("%-11s %6d %9.1f %9.1f %9.1f %9.1f | %9.1f %9.1f %9.1f |", r.back_end.name, r.ticks,
                r.tick.median, r.tick.p90, r.tick.p99, r.tick.max, dynamics_us, r.solve.median,
                r.rest.median - dynamics_us);
    for (const TickStatistics& l : r.levels) std::printf(" %.1f", l.median);
    std::printf("  (iterations, mean:");
    for (const TickStatistics& i : r.iterations) std::printf(" %.1f", i.mean);
    std::printf(")\n");
  }
  for (const BackEndRun& r : runs) {
    if (!r.replay.hold_ticks.empty() || r.replay.relaxed_ticks) {
      std::printf("  %s: %d hold ticks (%s), %d relaxed ticks\n", r.back_end.name,
                  static_cast<int>(r.replay.hold_ticks.size()),
                  ListTicks(r.replay.hold_ticks).c_str(), r.replay.relaxed_ticks);
    }
  }
  std::printf(
      "phases are medians: dynamics = RobotModel::Update timed apart on the same states,\n"
      "solve = sum of the levels' time_us (build + solve), rest = tick - solve - dynamics\n\n");
  std::printf("floor (median per state): %.1f us = update %.1f + M, h, poses, Jacobians %.1f",
              floor.total_us.median, floor.update_us.median, floor.queries_us.median);
  for (size_t l = 0; l < floor.kkt_us.size(); ++l) {
    if (floor.kkt_size[l] > 0)
      std::printf(" + LDLT(%d) %.1f", floor.kkt_size[l], floor.kkt_us[l].median);
  }
  std::printf("\n");
  for (const BackEndRun& r : runs) {
    std::printf("  %s median / floor: %.1f\n", r.back_end.name,
                r.tick.median / floor.total_us.median);
  }
  if (ratio > 0) {
    std::printf("ipopt / active-set median over the same %d ticks: %.1f\n", recorded,
                ratio);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = ParseOptions(argc, argv);
  const std::string data_dir = wbc::model::DataDirectory();
  const auto files = wbc::bench::ComanFiles::FromDataDir(data_dir);
  try {
    // The recording's stack and each timed back-end's.
    std::vector<std::string> stacks{data_dir + "/" + kBackEnds[0].stack_file};
    for (const auto& b : options.back_ends) stacks.push_back(data_dir + "/" + b.stack_file);
    wbc::bench::CheckInputFiles(files, stacks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-bench: %s\n", e.what());
    return 2;
  }
  try {
    const int recorded = options.ticks > 0 ? options.ticks : wbc::bench::kSquatTicks;
    const wbc::bench::SquatRecording recording =
        wbc::bench::RecordSquat(files, data_dir + "/" + kBackEnds[0].stack_file, recorded);

    std::vector<BackEndRun> runs;
    for (const auto& b : options.back_ends) {
      BackEndRun run;
      run.back_end = b;
      run.ticks = recorded;
      run.replay = wbc::bench::ReplayTicks(files, data_dir + "/" + b.stack_file, b.name,
                                           recording, run.ticks);
      run.tick = wbc::bench::Summarize(run.replay.tick_us);
      run.solve = wbc::bench::Summarize(run.replay.solve_us);
      run.rest = wbc::bench::Summarize(TickMinusSolve(run.replay));
      for (const auto& series : run.replay.level_us)
        run.levels.push_back(wbc::bench::Summarize(series));
      for (const auto& series : run.replay.level_iterations)
        run.iterations.push_back(wbc::bench::Summarize(series));
      runs.push_back(std::move(run));
    }

    const wbc::bench::FloorResult floor = wbc::bench::MeasureFloor(
        files, data_dir + "/" + kBackEnds[0].stack_file, recording.states);
    const double dynamics_us = floor.update_us.median;

    // Both back-ends replay the same `recorded` states.
    const double ratio = runs.size() == 2 ? runs[1].tick.median / runs[0].tick.median : 0.0;
    if (options.json) {
      PrintJson(runs, floor, dynamics_us, recorded, recording.hold_ticks, ratio);
    } else {
      PrintTable(runs, floor, dynamics_us, recorded, recording.hold_ticks, ratio);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
