#pragma once
// Replays recorded measured states and references through a fresh
// daemon::Controller and times every full Tick (dynamics, task and
// constraint updates, every level, the command) with std::chrono::steady_clock.

#include <string>
#include <vector>

#include "bench/squat_recording.h"
#include "controllers/stack/stack.h"

namespace wbc::bench {

struct ReplayResult {
  std::string back_end;                               // the stack file's back_end
  std::vector<double> tick_us;                        // (ticks) wall time of each Tick call
  std::vector<double> solve_us;                       // (ticks) sum of the levels' time_us
  std::vector<std::vector<double>> level_us;          // (levels x ticks) status.level_time_us
  std::vector<std::vector<double>> level_iterations;  // (levels x ticks) status.level_iterations
  std::vector<int> hold_ticks;                        // ticks that answered with a hold command
  int relaxed_ticks = 0;  // ticks whose stack was relaxed (relaxation level time is in "rest")
};

// Builds a Controller for the stack file at stack_path (its back_end must be
// `back_end`) with the stack's servo gains and replays the first num_ticks
// (1..states.size()) states of `recording`, applying each reference before
// the tick it was recorded at. The command and status messages are sized by
// a throwaway controller first, so the timed first tick does not size them.
// `observer`, if set, is installed on the replaying controller's stack
// (Stack::SetLevelObserver), so it also sees the timed ticks' levels; its
// own time is then part of the measured times, which are no tick costs.
// Throws std::runtime_error if the file's back_end differs or a reference is
// refused, and what loading the model or the stack throws.
ReplayResult ReplayTicks(const ComanFiles& files, const std::string& stack_path,
                         const std::string& back_end, const SquatRecording& recording,
                         int num_ticks, controllers::Stack::LevelObserver observer = {});

}  // namespace wbc::bench
