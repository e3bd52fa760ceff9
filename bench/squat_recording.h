#pragma once
// The COMAN squat as a recording: every measured state of one in-process
// closed loop (MuJoCo scene + daemon::Controller on the active-set squat
// stack, no LCM) and the references applied, with the tick they were applied
// at, so that another Controller can replay exactly the same inputs.
//
// Schedule (the squat of the reference paper, section 4, as in
// scenarios/squat.yaml): t = 0..1 s standing; at tick 1000 (t = 1 s) both
// wrists (tasks left_wrist, right_wrist) get a KIND_TRAJECTORY reference
// 0.18 m down in world z over 1 s; at tick 2000 one 0.18 m back up over 1 s;
// then standing. 4000 ticks cover the whole squat.

#include <string>
#include <vector>

#include "daemon/measured_state.h"
#include "wbc/task_reference_t.hpp"

namespace wbc::bench {

// Ticks of the whole squat: 1 s standing, 1 s down, 1 s up, 1 s standing.
constexpr int kSquatTicks = 4000;

struct TimedReference {
  int tick = 0;        // applied just before the Tick of states[tick]
  double now_s = 0.0;  // the state clock at that tick, s
  wbc::task_reference_t reference;
};

struct SquatRecording {
  std::vector<daemon::MeasuredState> states;  // one per tick, in order
  std::vector<TimedReference> references;     // in tick order
  std::vector<int> hold_ticks;  // ticks whose command was a hold (trouble) while recording
  double min_base_z_m = 0.0;    // lowest base height seen (a fall shows here)
};

// Paths of the project's COMAN files in a tree laid out as the repository
// (the source tree, or an installed <prefix>/share/wbc: model/data_path.h).
struct ComanFiles {
  std::string urdf, srdf, mjcf, scene_mjcf;
  static ComanFiles FromDataDir(const std::string& data_dir);
};

// Loads the model, the scene and each of `stack_paths` once and throws what
// their loaders throw: the programs check their input files with it before
// they start (exit status 2 for a bad file, 1 for a failure later).
void CheckInputFiles(const ComanFiles& files, const std::vector<std::string>& stack_paths);

// Runs the closed loop for num_ticks (> 0) ticks with `stack_path` and the
// stack's servo gains, and records it. The PD law and torque
// saturation are the ones wbc-sim applies (sim/pd_law.h).
// Throws std::runtime_error if a state does not decode or a reference is
// refused (the files do not match each other), and whatever loading the
// model, the scene or the stack file throws.
SquatRecording RecordSquat(const ComanFiles& files, const std::string& stack_path, int num_ticks);

}  // namespace wbc::bench
