#pragma once
// The floor of one control tick: what any implementation of the squat stack
// must at least compute, timed on the recorded states.
//
// Per state (timed with std::chrono::steady_clock):
//   update:  RobotModel::Update(q, v) at the measured state (MuJoCo
//            kinematics, M, h, g);
//   queries: copies of M (nv x nv) and h (nv x 1), FramePose and
//            FrameJacobian (6 x nv) of every frame the stack's tasks use
//            (Contact and Cartesian distal/base frames) and of the torque
//            constraint's F/T frames, CenterOfMass and its Jacobian (3 x nv)
//            if a Com task exists;
//   kkt[k]:  for each level k, one dense Eigen::LDLT factorisation of
//              K_k = [H_k  A_k^T; A_k  -1e-9 I]   ((nv + r_k) square)
//            with H_k = sum_t J_t^T J_t + eps I over the level's active
//            tasks (rows selected by their indices) and A_k the first r_k
//            rows of the higher levels' stacked task Jacobians, r_k the
//            level's equality_rank as the stack computes it (LevelResult);
//            the -1e-9 I block makes K quasi-definite, so LDLT is stable.
//            A level with r_k = nv has no solve and no factorisation.
// Not timed: building K_k (and the stack solve that provides the task
// Jacobians and r_k). Not in the floor: inequality constraints, active-set
// iterations, building the level's H and g, task errors, the command.

#include <string>
#include <vector>

#include "bench/squat_recording.h"
#include "bench/tick_statistics.h"
#include "daemon/measured_state.h"

namespace wbc::bench {

struct FloorResult {
  TickStatistics update_us;            // RobotModel::Update
  TickStatistics queries_us;           // M, h, poses and Jacobians
  std::vector<TickStatistics> kkt_us;  // per level, its one LDLT
  std::vector<int> kkt_size;           // per level, nv + r_k at the last state (0: no solve)
  TickStatistics total_us;             // per state: update + queries + every kkt
};

// Times the floor on `states` (non-empty) for the stack file at stack_path.
// Throws what loading the model or the stack throws.
FloorResult MeasureFloor(const ComanFiles& files, const std::string& stack_path,
                         const std::vector<daemon::MeasuredState>& states);

}  // namespace wbc::bench
