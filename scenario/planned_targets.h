#pragma once
// A scenario's `plan:` (a wbc-plan file) and its `planned: F` steps: the
// runner solves the plan once, before the runs (cold, from the plan's
// start keyframe), and a planned step's target is F of the way from the
// plan's start to its answer (F = 1: the answer; 1.1: 10 % beyond it):
//   move_to {task, planned: F}   the position of the tracked task's distal
//                                frame (world base), interpolated so
//   posture {task, planned: F}   every joint's angle, interpolated so
// A plan that is not solved, or whose levels are not met, is an error: its
// answer is not something to execute.

#include <string>

#include "model/robot_description.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {

// Fills position (move_to) or joints and values (posture) of every planned
// step of *config (setup, runs, motion) from config->plan, solved on a model
// of `robot` in config->mjcf. Returns one line for the log: the plan, its
// time, and the planned steps' targets. Nothing to do (no planned step):
// "". Throws std::runtime_error naming the key: a planned step without a
// plan, a planned move_to of a task not tracked in the world, a plan that
// is not solved or not met, or a plan file's error.
std::string ResolvePlannedSteps(const model::RobotDescription& robot, ScenarioConfig* config);

}  // namespace wbc::scenario
