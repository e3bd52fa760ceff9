#pragma once
// Self-collision avoidance as a velocity damper (OpenSoT's
// SelfCollisionAvoidance; Faverjon and Tournassoud's damper): one row per
// pair of robot geoms closer than d_detect, keeping the pair's signed
// distance d from falling below d_safe by more than a fraction of the
// remaining gap per tick.
//
// With d, the unit normal n (from B's witness point to A's) and the witness
// points p_A, p_B from model::SelfCollisionGeometry, d_dot = n^T (J_pA - J_pB) v
// = C v (J_p the Jacobians of the witness points fixed on their bodies,
// J_p = J_lin - [p - o]_x J_ang from the body frames' Jacobians).
//
// Velocity level (x = qd*):
//   C qd* >= l = min(-gain (d - d_safe) / dT, v_rec),  u = +inf
// so that to first order d + C qd* dT - d_safe >= (1 - gain)(d - d_safe):
// the gap to d_safe shrinks at most by the fraction `gain` per tick (a time
// constant of dT / gain) and never closes. A pair already inside d_safe
// (d < d_safe) must separate, at v_rec = recovery_velocity at most (the
// bound is capped, as OpenSoT caps it at 0, so that the row alone stays
// feasible: v_rec = 0 means x = 0 always satisfies every row).
// Acceleration level (x = qdd): the same damper on the velocity after one
// step, d_dot+ = d_dot + d_ddot dT with d_ddot = C qdd + c (c the bias
// n^T (Jdot_pA - Jdot_pB) v, see SelfCollisionGeometry):
//   C qdd >= (min(-gain (d - d_safe) / dT, v_rec) - C v) / dT - c,  u = +inf
// (the damper of the velocity level one step ahead, rather than a one-step
// position look-ahead as JointPositionLimits has: that one brakes only on
// the last step before contact).
//
// Rows. The stack needs a constant row count for a tick without allocation
// (it resizes its stacked C each tick), so there are always max_pairs rows;
// a row without a close pair is inactive: C = 0, l = -inf, u = +inf. A pair
// keeps its row while it stays closer than d_detect (so the back-end's warm
// start sees the same row); new close pairs take free rows; when more than
// max_pairs pairs are close, the max_pairs closest get rows and the others
// are counted in num_dropped_pairs().
// Choose d_detect so that a row appears before it binds: the damper limits
// the approach speed to gain (d - d_safe) / dT, which at d = d_detect should
// exceed any approach speed of the motion (0.1 * 0.015 m / 1 ms = 1.5 m/s
// with the defaults; a faster pair is braked to it as its row appears).
//
// Defaults, for COMAN at 1 kHz:
//   d_safe = 5 mm: COMAN's capsule fits leave the thighs 9.8 mm apart and
//     each shank 10.5 mm above its sole box at home (the squat brings a
//     forearm to 7.9 mm of its thigh), so d_safe must stay below that;
//   gain = 0.1: OpenSoT's bound scaling, whose default 1 lets the gap to
//     d_safe close in a single tick (a stop within the last millimetre, no
//     margin for the linearisation); 0.1 is a time constant dT / gain =
//     10 ms and keeps 90 % of the gap per tick;
//   d_detect = 20 mm: 1.5 m/s at entry (above), while only 3 to 5 pairs are
//     that close during the squat (7 to 9 within 30 mm, the legs' pairs);
//   max_pairs = 8: each row costs the stack work every tick whether in use
//     or not (wbc-self-collision-bench); an arm held against both legs
//     brings about 12 pairs within 20 mm, of which the 8 closest keep rows;
//   recovery_velocity = 0.02 m/s: a pair found inside d_safe (a measured
//     state in closed loop, a start-up pose) leaves it slowly, well inside
//     what the joint velocity limits allow, so that the rows of a squeezed
//     link rarely conflict.
// Not relaxable: a hard constraint on every level.
// Update: allocation-free; its cost is SelfCollisionGeometry::Update plus two
// frame Jacobians (cached per body) per close pair; wbc-self-collision-bench
// (bench/README.md) times it on the squat.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "controllers/constraints/constraint.h"
#include "model/self_collision_geometry.h"

namespace wbc::controllers {

class SelfCollisionAvoidance : public Constraint {
 public:
  struct Config {
    double safety_distance_m = 0.005;     // d_safe, >= 0
    double detection_distance_m = 0.02;   // d_detect, > d_safe
    double gain = 0.1;                    // fraction of d - d_safe per tick, in (0, 1]
    double recovery_velocity = 0.02;      // m/s, >= 0: separation speed inside d_safe
    int max_pairs = 8;                    // rows, >= 1
    // Body pairs (MuJoCo body names, either order): only these (empty: every
    // pair MuJoCo would collide), and not these.
    std::vector<std::pair<std::string, std::string>> pairs;
    std::vector<std::pair<std::string, std::string>> exclude;
  };

  // Throws std::invalid_argument for a config outside the ranges above, or
  // a body name or pair SelfCollisionGeometry refuses (its message, naming
  // the bodies).
  SelfCollisionAvoidance(std::string name, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  const Config& config() const { return cfg_; }
  const model::SelfCollisionGeometry& geometry() const { return geometry_; }
  // At the last Update: pairs closer than d_detect, and how many of them got
  // no row (more than max_pairs).
  int num_close_pairs() const { return num_close_; }
  int num_dropped_pairs() const { return num_dropped_; }
  // The geometry pair of row i (0 <= i < max_pairs), or -1 when inactive.
  int row_pair(int row) const { return row_pair_[row]; }

 private:
  Config cfg_;
  model::SelfCollisionGeometry geometry_;
  std::vector<int> row_pair_;      // (max_pairs) pair or -1
  std::vector<int> pair_row_;      // (num_pairs) row or -1
  std::vector<int> close_;         // scratch: close pairs, capacity num_pairs
  std::vector<char> selected_;     // scratch: (num_pairs) has a row this tick
  int num_close_ = 0;
  int num_dropped_ = 0;
};

}  // namespace wbc::controllers
