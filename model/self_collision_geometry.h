#pragma once
// The robot's self-collision pairs, as MuJoCo would collide them, and the
// signed distance and witness points of each pair for the model's state.
//
// Pairs: every pair of geoms g1 < g2 on robot bodies (bodies not welded to
// the world, so never the floor) that MuJoCo 2.2's mj_collision would test,
// with its filters applied exactly as engine_collision_driver.c does:
//   - contype/conaffinity: (contype1 & conaffinity2) || (contype2 & conaffinity1);
//   - not on the same weld body (body_weldid: a body without joints is welded
//     to its parent, e.g. COMAN's l_leg_ft to LFoot, LSoftHand to LWrMot3);
//   - parent filter, unless opt.disableflags has mjDSBL_FILTERPARENT: a weld
//     body and the weld body of its parent do not collide (the world is no
//     such parent: a pair touching the world is dropped above anyway);
//   - <contact><exclude>: body pairs (body ids, not weld ids) whose
//     signature ((min+1) << 16) + max + 1 is in exclude_signature;
//   - opt.collision: mjCOL_PAIR tests only the explicit <pair>s, mjCOL_DYNAMIC
//     only the filtered pairs, mjCOL_ALL both (explicit pairs skip filters).
// Not applied: the global switches mjDSBL_CONTACT / mjDSBL_CONSTRAINT (they
// turn simulation contacts off, not the geometry), mjcb_contactfilter, and
// geom margins (a MuJoCo contact exists at distance < margin; COMAN's are 0).
// Options can narrow the list further (a whitelist and a blacklist of body
// pairs).
//
// Shapes: capsules (MuJoCo size: radius r, half-length h, along the geom's
// z axis), spheres (capsules with h = 0) and boxes (half extents e), the
// latter exactly (COMAN's two sole boxes: 42 of its 260 pairs involve one,
// foot against foot among them; a containing capsule would be 34 mm too
// thick under the sole and would not count contacts as MuJoCo does).
// Geom poses are computed here from the body frames, X_WG = X_WF X_FG (F a
// RobotModel frame on the geom's body; RobotModel::Update leaves MuJoCo's
// geom_xpos unset).
//
// Maths. A capsule is the set of points within r of its axis segment
// S = {c + s z : |s| <= h}; for two convex sets the signed distance is
//   d = dist(S_A, S_B) - r_A - r_B        (capsule - capsule)
//   d = dist(S_A, Box_B) - r_A            (capsule - box)
// exactly, also when negative, as long as the axes (or the axis and the box)
// do not intersect: then d is minus the penetration depth (the Minkowski
// difference of the cores is convex). The witness points are
//   p_A = x_A - r_A n,  p_B = x_B + r_B n,  n = (x_A - x_B) / |x_A - x_B|
// with x_A, x_B the closest points of the cores (x_B on the box surface for a
// box, r_B = 0), so that d = n . (p_A - p_B) and n, the unit normal from B to
// A, is the direction in which moving A away from B increases d.
// - Segment - segment closest points: the clamped minimiser of
//   |p1 + s d1 - p2 - t d2|^2 over [0, 1]^2 (Ericson, Real-Time Collision
//   Detection 5.1.9), with the parallel and point cases handled.
// - Segment - box: in the box frame, f(t) = dist^2(a + t (b - a), Box) is
//   convex and piecewise quadratic in t, with breakpoints where the segment
//   crosses the slab planes x_i = +-e_i; on each piece its minimiser is
//   closed-form, so the minimum over [0, 1] is exact.
// - Box - box: separated boxes have a closest pair with a point on an edge
//   of one of them, on a face whose plane the other box crosses; the
//   distance is the least segment - box distance over those edges (both
//   ways). The 15 separating axes (face normals and edge cross products)
//   decide overlap and give a lower bound used to skip far pairs.
// - Overlap of a core with a box (the axis enters the box, or the boxes
//   intersect): d = -(r + depth), with depth the largest distance from a
//   point of the axis inside the box to the nearest box face (boxes: the
//   least overlap over the 15 axes, which is the penetration depth), n that
//   face's (axis's) outward normal. Sign and continuity at d = 0 hold; the
//   magnitude is a measure, not MuJoCo's contact depth.
// - Intersecting capsule axes: |x_A - x_B| = 0, n is any unit vector normal
//   to both axes (d = -r_A - r_B).
// The derivative of d along a motion is n . (v_A(p_A) - v_B(p_B)), the
// velocities of the witness points as points fixed on their bodies (the
// envelope theorem; defined where the closest points are unique):
//   d_dot = n^T (J_pA - J_pB) v,   J_p = J_lin - [p - o_F]_x J_ang
// from the frame Jacobian J = [J_lin; J_ang] at the frame origin o_F. Its
// bias (the part of d_ddot without qdd, n held fixed) is
//   n^T (a_pA - a_pB),  a_p = a_o + alpha x (p - o) + w x (w x (p - o))
// with [a_o; alpha] = Jdot v of the frame (RobotModel::FrameBiasAcceleration)
// and w its angular velocity; the terms from the motion of n and of the
// witness points along the surfaces are left out (for two spheres they add
// |relative tangential velocity|^2 / centre distance >= 0, so leaving them
// out underestimates d_ddot).
//
// Cost. Every pair is first bounded from below with the geoms' bounding
// spheres (box - box: the separating axes); pairs whose bound exceeds
// max_distance_m are not computed further. COMAN has 32 geoms and 260
// pairs; wbc-self-collision-bench times Update and CountPenetrating on the
// squat's states.
//
// Usage: RobotModel::Update(q, v), then Update(robot, max_distance), then
// read distances(). Construction allocates; Update, CountPenetrating and the
// accessors do not. Not thread-safe.

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "model/robot_model.h"

namespace wbc::model {

class SelfCollisionGeometry {
 public:
  enum class Shape { kCapsule, kBox };  // a sphere is a capsule with h = 0

  struct Options {
    // Body name pairs (either order). Non-empty `only`: keep just these pairs.
    std::vector<std::pair<std::string, std::string>> only;
    // Drop these body pairs.
    std::vector<std::pair<std::string, std::string>> exclude;
  };

  struct Geom {
    int geom = -1;              // MuJoCo geom id
    int body = -1;              // MuJoCo body id
    std::string name;           // geom name, or "<body>#<geom id>"
    std::string body_name;
    Shape shape = Shape::kCapsule;
    int frame = -1;             // RobotModel frame on the body (poses, Jacobians)
    Eigen::Isometry3d X_FG = Eigen::Isometry3d::Identity();  // geom in that frame
    double radius_m = 0.0;      // capsule r
    double half_length_m = 0.0; // capsule h
    Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();  // box e
    double bound_radius_m = 0.0;  // bounding sphere about the geom origin
  };

  struct Pair {
    int a = -1, b = -1;  // indices into geoms(), a < b; pairs() sorted by (a, b)
  };

  struct PairDistance {
    double distance_m = 0.0;  // signed d; +inf when !computed
    bool computed = false;    // false: farther than max_distance_m (its
                              // bound exceeded it), nothing below is set
    Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();  // witness point on A, world
    Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  // witness point on B, world
    Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // unit normal from B to A
  };

  // The pairs of robot.mj_model() (see the header comment), narrowed by
  // options. Throws std::invalid_argument for an unknown body name in the
  // options (listing the bodies that carry geoms), a pair in options.only
  // that MuJoCo would not collide, or a geom in a pair whose type is not a
  // sphere, capsule or box (naming it); std::runtime_error if a geom's body
  // has no RobotModel frame of its own.
  explicit SelfCollisionGeometry(const RobotModel& robot, const Options& options = {});

  // Geom poses and every pair's distance for robot's last Update. Pairs
  // whose lower bound exceeds max_distance_m are left !computed.
  void Update(const RobotModel& robot, double max_distance_m);
  // Update(robot, 0) and the number of pairs with d < 0.
  int CountPenetrating(const RobotModel& robot);

  const std::vector<Geom>& geoms() const { return geoms_; }
  const std::vector<Pair>& pairs() const { return pairs_; }
  int num_pairs() const { return static_cast<int>(pairs_.size()); }
  const std::vector<PairDistance>& distances() const { return distances_; }  // (num_pairs)
  // The pairs computed at the last Update (within max_distance_m of it by
  // their bounds), ascending.
  const std::vector<int>& computed_pairs() const { return computed_; }
  // "<body A>/<body B>", e.g. "RForearm/RThighLowLeg".
  std::string PairName(int pair) const;
  // The pair of bodies a, b (either order), or -1 (several geoms per body:
  // the first such pair).
  int FindPair(const std::string& body_a, const std::string& body_b) const;

  // Pose of geom i (index into geoms()) at the last Update, X_WG.
  const Eigen::Isometry3d& GeomPose(int i) const { return X_WG_[i]; }

  // The queries below refer to the robot's state at the last Update (call
  // them before the robot's next Update): they cache each body frame's
  // Jacobian and bias acceleration until the next Update.
  // J_W (3 x nv) of the point p_W (world) fixed to geom i's body: v_p = J_W v.
  void PointJacobian(const RobotModel& robot, int geom, const Eigen::Vector3d& p_W,
                     Eigen::Ref<Eigen::MatrixXd> J_W) const;
  // The row n^T (J_pA - J_pB) (1 x nv, d_dot = row v) at the witness points
  // of a pair the last Update computed (asserted in debug builds), and, if
  // bias is not null, its bias n^T (a_pA - a_pB) at the robot's v (see the
  // header comment).
  using RowRef = Eigen::Ref<Eigen::RowVectorXd, 0, Eigen::InnerStride<>>;
  void DistanceJacobian(const RobotModel& robot, int pair, RowRef row,
                        double* bias = nullptr) const;

 private:
  // A body frame's state at the last Update; Jacobian and bias on demand.
  struct FrameCache {
    int frame = -1;  // RobotModel frame
    Eigen::Isometry3d X_WF = Eigen::Isometry3d::Identity();
    Eigen::MatrixXd J_WF;                      // (6 x nv) when jacobian_valid
    Vector6d bias = Vector6d::Zero();          // Jdot v, [a_o; alpha], when bias_valid
    Eigen::Vector3d w_WF = Eigen::Vector3d::Zero();  // angular velocity, when bias_valid
    bool jacobian_valid = false, bias_valid = false;
  };
  void ComputePair(int k);
  const FrameCache& Jacobian(const RobotModel& robot, int geom) const;
  const FrameCache& Bias(const RobotModel& robot, int geom) const;

  std::vector<Geom> geoms_;
  std::vector<Pair> pairs_;
  std::vector<PairDistance> distances_;
  std::vector<Eigen::Isometry3d> X_WG_;  // (geoms)
  Eigen::Matrix3Xd centre_;              // (3 x geoms) p_WG
  std::vector<double> pair_reach_;       // (pairs) R_a + R_b, bounding radii
  std::vector<int> pair_start_;          // (geoms + 1) first pair with that a (pairs_ sorted by a)
  std::vector<char> box_box_;            // (pairs) both boxes
  std::vector<int> computed_;            // pairs computed at the last Update
  std::vector<int> geom_slot_;           // (geoms) index into frames_
  mutable std::vector<FrameCache> frames_;
};

// Distance primitives, exposed for tests. Points and frames are in any one
// common frame.
namespace self_collision {

// Closest points x1 = p1 + s (q1 - p1), x2 = p2 + t (q2 - p2) of two
// segments (s, t in [0, 1]); returns |x1 - x2|.
double ClosestPointsSegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                   const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                                   Eigen::Vector3d& x1, Eigen::Vector3d& x2);

// Closest points of the segment [a, b] (x_seg) and the box of half extents e
// centred at the origin of the box frame, axes aligned (x_box); a, b in that
// frame. Returns the distance (0 if they intersect).
double ClosestPointsSegmentBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& e, Eigen::Vector3d& x_seg,
                               Eigen::Vector3d& x_box);

// Signed distance of capsule A (axis [a0, a1], radius r_a) and capsule or box
// B (shape), with witness points and the normal from B to A, as in the header
// comment. X_WB: B's pose; B a capsule: axis [b0, b1], radius r_b; a box:
// half extents e_b.
struct Witness {
  double distance_m = 0.0;
  Eigen::Vector3d p_A = Eigen::Vector3d::Zero(), p_B = Eigen::Vector3d::Zero();
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
};
Witness CapsuleCapsule(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double r_a,
                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double r_b);
Witness CapsuleBox(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double r_a,
                   const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b);
Witness BoxBox(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& e_a,
               const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b);
// The largest separation of two boxes along the 15 separating axes: > 0
// means separated, and it is a lower bound on their distance; <= 0 means
// they overlap, and minus it is the penetration depth along `axis` (unit,
// from B to A).
double BoxBoxSeparation(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& e_a,
                        const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b,
                        Eigen::Vector3d* axis = nullptr);

}  // namespace self_collision

}  // namespace wbc::model
