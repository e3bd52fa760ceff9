// SelfCollisionGeometry: the distance primitives against brute-force
// sampling, the pair list against MuJoCo's own collision detection (COMAN in
// random and crouching poses, and a tiny model where each filter decides),
// and the distance Jacobian against finite differences on the manifold.

#include "model/self_collision_geometry.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "tests/support/coman.h"

namespace wbc::model {
namespace {

using self_collision::BoxBox;
using self_collision::BoxBoxSeparation;
using self_collision::CapsuleBox;
using self_collision::CapsuleCapsule;
using self_collision::ClosestPointsSegmentBox;
using self_collision::ClosestPointsSegmentSegment;

Eigen::Vector3d RandomPoint(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

Eigen::Isometry3d RandomPose(std::mt19937& rng, double scale) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  X.translation() = RandomPoint(rng, scale);
  return X;
}

// Distance of p to the segment [a, b] (exact: the clamped projection).
double PointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

// Distance of p_W to box (X, e) (exact: clamping in the box frame); 0 inside.
double PointBoxDistance(const Eigen::Vector3d& p_W, const Eigen::Isometry3d& X,
                        const Eigen::Vector3d& e) {
  const Eigen::Vector3d p = X.inverse(Eigen::Isometry) * p_W;
  return (p - p.cwiseMax(-e).cwiseMin(e)).norm();
}

// Random segment pairs, with parallel, collinear, crossing and point cases.
std::pair<Eigen::Vector3d, Eigen::Vector3d> RandomSegment(std::mt19937& rng, int trial) {
  const Eigen::Vector3d p = RandomPoint(rng, 0.2);
  Eigen::Vector3d q = p + RandomPoint(rng, 0.15);
  if (trial % 11 == 0) q = p;  // a point (a sphere's core)
  return {p, q};
}

TEST_CASE("segment closest points match a brute-force sampling", "[model][self_collision]") {
  std::mt19937 rng(1);
  constexpr int kSamples = 2000;
  for (int trial = 0; trial < 300; ++trial) {
    auto [p1, q1] = RandomSegment(rng, trial);
    auto [p2, q2] = RandomSegment(rng, trial + 5);
    if (trial % 7 == 1) {  // parallel
      q2 = p2 + 0.7 * (q1 - p1);
    } else if (trial % 7 == 2) {  // collinear and overlapping
      p2 = p1 + 0.3 * (q1 - p1);
      q2 = p1 + 1.4 * (q1 - p1);
    } else if (trial % 7 == 3) {  // crossing: the segments intersect
      const Eigen::Vector3d m = 0.5 * (p1 + q1);
      const Eigen::Vector3d u = RandomPoint(rng, 0.1);
      p2 = m - u;
      q2 = m + 0.5 * u;
    }
    Eigen::Vector3d x1, x2;
    const double d = ClosestPointsSegmentSegment(p1, q1, p2, q2, x1, x2);
    // Sampled along segment 1, exact along segment 2: the sampled minimum
    // exceeds the true one by at most half the sample spacing.
    double sampled = 1e9;
    for (int i = 0; i < kSamples; ++i) {
      const double s = i / (kSamples - 1.0);
      sampled = std::min(sampled, PointSegmentDistance(p1 + s * (q1 - p1), p2, q2));
    }
    INFO("trial " << trial);
    CHECK(d <= sampled + 1e-12);
    CHECK(sampled - d <= 0.5 * (q1 - p1).norm() / (kSamples - 1) + 1e-12);
    // The points lie on their segments and are d apart.
    CHECK(PointSegmentDistance(x1, p1, q1) < 1e-12);
    CHECK(PointSegmentDistance(x2, p2, q2) < 1e-12);
    CHECK((x1 - x2).norm() == Approx(d).margin(1e-12));
  }
}

TEST_CASE("capsule distances and witness points match the sampled axes", "[model][self_collision]") {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> radius(0.01, 0.08);
  for (int trial = 0; trial < 300; ++trial) {
    const auto [a0, a1] = RandomSegment(rng, trial);
    const auto [b0, b1] = RandomSegment(rng, trial + 3);
    const double ra = radius(rng), rb = radius(rng);
    const auto w = CapsuleCapsule(a0, a1, ra, b0, b1, rb);
    double sampled = 1e9;
    for (int i = 0; i < 2000; ++i) {
      sampled = std::min(sampled, PointSegmentDistance(a0 + i / 1999.0 * (a1 - a0), b0, b1));
    }
    sampled -= ra + rb;
    INFO("trial " << trial);
    CHECK(w.distance_m <= sampled + 1e-12);
    CHECK(sampled - w.distance_m <= 0.5 * (a1 - a0).norm() / 1999 + 1e-12);
    CHECK(w.n.norm() == Approx(1.0).margin(1e-12));
    CHECK(w.n.dot(w.p_A - w.p_B) == Approx(w.distance_m).margin(1e-12));
    // Witness points on the capsules' surfaces.
    CHECK(PointSegmentDistance(w.p_A, a0, a1) == Approx(ra).margin(1e-9));
    CHECK(PointSegmentDistance(w.p_B, b0, b1) == Approx(rb).margin(1e-9));
  }
}

TEST_CASE("segment-box and capsule-box distances match sampling", "[model][self_collision]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> half(0.01, 0.12);
  int overlapping = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Isometry3d X = RandomPose(rng, 0.1);
    const Eigen::Vector3d e(half(rng), half(rng), half(rng));
    const auto [a0, a1] = RandomSegment(rng, trial);
    const double r = 0.03;
    const auto w = CapsuleBox(a0, a1, r, X, e);
    constexpr int kSamples = 3000;
    double sampled = 1e9, deepest = -1e9;
    for (int i = 0; i < kSamples; ++i) {
      const Eigen::Vector3d p = a0 + i / (kSamples - 1.0) * (a1 - a0);
      sampled = std::min(sampled, PointBoxDistance(p, X, e));
      const Eigen::Vector3d pb = X.inverse(Eigen::Isometry) * p;
      deepest = std::max(deepest, (e - pb.cwiseAbs()).minCoeff());  // > 0 inside
    }
    const double spacing = (a1 - a0).norm() / (kSamples - 1);
    INFO("trial " << trial);
    CHECK(w.n.norm() == Approx(1.0).margin(1e-12));
    CHECK(w.n.dot(w.p_A - w.p_B) == Approx(w.distance_m).margin(1e-12));
    if (sampled > 1e-6) {
      // Separated cores: the exact distance.
      CHECK(w.distance_m + r <= sampled + 1e-12);
      CHECK(sampled - (w.distance_m + r) <= 0.5 * spacing + 1e-12);
      CHECK(PointBoxDistance(w.p_B, X, e) < 1e-12);  // on the box
      CHECK(PointSegmentDistance(w.p_A, a0, a1) == Approx(r).margin(1e-9));
    } else if (deepest > 0.0) {
      // The axis enters the box: minus the radius and the deepest point's depth.
      ++overlapping;
      const double depth = -(w.distance_m + r);  // exact max >= sampled max
      CHECK(depth >= deepest - 1e-12);
      CHECK(depth <= deepest + spacing);
    }
    // The unsigned primitive agrees with the signed distance when separated.
    Eigen::Vector3d xs, xb;
    const Eigen::Isometry3d Xi = X.inverse(Eigen::Isometry);
    const double core = ClosestPointsSegmentBox(Xi * a0, Xi * a1, e, xs, xb);
    CHECK(core == Approx(std::max(0.0, w.distance_m + r)).margin(1e-9));
  }
  CHECK(overlapping > 10);  // the random cases cover both branches
}

TEST_CASE("box-box distances match a sampling of the boxes' surfaces", "[model][self_collision]") {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> half(0.02, 0.1);
  int separated = 0, overlapping = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Eigen::Isometry3d XA = RandomPose(rng, 0.15);
    Eigen::Isometry3d XB = RandomPose(rng, 0.15);
    const Eigen::Vector3d ea(half(rng), half(rng), half(rng)), eb(half(rng), half(rng), half(rng));
    if (trial % 4 == 0) {  // side by side and parallel, as the feet stand
      XB.linear() = XA.linear();
      XB.translation() = XA * Eigen::Vector3d(0.01, ea.y() + eb.y() + 0.03, 0.0);
    }
    const auto w = BoxBox(XA, ea, XB, eb);
    CHECK(w.n.norm() == Approx(1.0).margin(1e-9));
    CHECK(w.n.dot(w.p_A - w.p_B) == Approx(w.distance_m).margin(1e-9));
    // A's surface on a grid; the spacing bounds the sampling error.
    constexpr int kGrid = 40;
    double sampled = 1e9, spacing = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      spacing = std::max(spacing, std::hypot(2 * ea[i], 2 * ea[j]) / (kGrid - 1));
      for (double side : {-1.0, 1.0}) {
        for (int u = 0; u < kGrid; ++u) {
          for (int v = 0; v < kGrid; ++v) {
            Eigen::Vector3d p;
            p[axis] = side * ea[axis];
            p[i] = -ea[i] + 2 * ea[i] * u / (kGrid - 1.0);
            p[j] = -ea[j] + 2 * ea[j] * v / (kGrid - 1.0);
            sampled = std::min(sampled, PointBoxDistance(XA * p, XB, eb));
          }
        }
      }
    }
    INFO("trial " << trial);
    const double separation = BoxBoxSeparation(XA, ea, XB, eb);
    if (separation > 0.0) {
      ++separated;
      CHECK(w.distance_m >= separation - 1e-12);  // the axes bound it from below
      CHECK(w.distance_m <= sampled + 1e-12);
      CHECK(sampled - w.distance_m <= 0.5 * spacing + 1e-12);
      CHECK(PointBoxDistance(w.p_A, XA, ea) < 1e-9);
      CHECK(PointBoxDistance(w.p_B, XB, eb) < 1e-9);
    } else {
      ++overlapping;
      CHECK(w.distance_m == separation);
      // A's surface enters B, or one box holds the other.
      const bool nested = PointBoxDistance(XB.translation(), XA, ea) == 0.0 ||
                          PointBoxDistance(XA.translation(), XB, eb) == 0.0;
      CHECK((sampled <= 0.5 * spacing + 1e-12 || nested));
    }
  }
  CHECK(separated > 20);
  CHECK(overlapping > 5);
}

// Robot-robot contacts of MuJoCo's own mj_forward on a full mjData: the
// geom pairs (ids, smaller first) whose bodies are not welded to the world.
std::set<std::pair<int, int>> MujocoSelfContacts(const mjModel* m, mjData* d,
                                                 const Eigen::VectorXd& q) {
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q[i];
  mj_forward(m, d);
  std::set<std::pair<int, int>> out;
  for (int c = 0; c < d->ncon; ++c) {
    const int g1 = d->contact[c].geom1, g2 = d->contact[c].geom2;
    if (m->body_weldid[m->geom_bodyid[g1]] == 0 || m->body_weldid[m->geom_bodyid[g2]] == 0) continue;
    out.insert({std::min(g1, g2), std::max(g1, g2)});
  }
  return out;
}

// Compares the penetrating pairs of `geometry` with MuJoCo's contacts at q;
// pairs within `tolerance` of touching may go either way.
void CheckAgainstMujoco(RobotModel& robot, SelfCollisionGeometry& geometry, mjData* d,
                        const Eigen::VectorXd& q, double tolerance, int* agreed) {
  robot.Update(q, Eigen::VectorXd::Zero(robot.nv()));
  geometry.Update(robot, 0.0);
  std::set<std::pair<int, int>> contacts = MujocoSelfContacts(robot.mj_model(), d, q);
  for (int k = 0; k < geometry.num_pairs(); ++k) {
    const auto& pair = geometry.pairs()[k];
    const std::pair<int, int> ids(geometry.geoms()[pair.a].geom, geometry.geoms()[pair.b].geom);
    const double dist = geometry.distances()[k].distance_m;
    const bool mujoco = contacts.erase(ids) > 0;
    INFO(geometry.PairName(k) << ": d = " << dist << ", MuJoCo contact " << mujoco);
    if (std::abs(dist) > tolerance) CHECK(mujoco == (dist < 0.0));
    if (mujoco && dist < 0.0) ++*agreed;
  }
  // No contact of a pair the geometry does not list.
  for (const auto& ids : contacts) {
    INFO(mj_id2name(robot.mj_model(), mjOBJ_GEOM, ids.first)
         << " / " << mj_id2name(robot.mj_model(), mjOBJ_GEOM, ids.second));
    CHECK(false);
  }
}

TEST_CASE("COMAN's penetrating pairs are MuJoCo's self-contacts", "[model][self_collision]") {
  auto robot = test::LoadComan();  // the scene: the floor is no robot geom
  SelfCollisionGeometry geometry(*robot);
  const mjModel* m = robot->mj_model();
  mjData* d = mj_makeData(m);
  int agreed = 0;
  // Random joint angles, the base in the air (floor contacts do not matter
  // but keep mjData's contact buffer for the robot).
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    Eigen::VectorXd q = test::RandomConfiguration(*robot, rng, 0.0);
    q[2] = 2.0;
    CheckAgainstMujoco(*robot, geometry, d, q, 1e-6, &agreed);
  }
  CHECK(agreed > 300);
  // A deep crouch with the arms down: forearms into the thighs, hands into
  // the ankles and soles (a capsule-box pair).
  Eigen::VectorXd q = robot->Keyframe("home");
  auto set = [&](const std::string& joint, double value) {
    q[robot->qpos_address(robot->description().JointIndex(joint))] = value;
  };
  for (const std::string side : {"R", "L"}) {
    set(side + "HipSag", -1.6);
    set(side + "KneeSag", 1.9);
    set(side + "AnkSag", -0.3);
    set(side + "ShSag", -0.2);
    set(side + "ShLat", 0.0);
    set(side + "ShYaw", 0.0);
    set(side + "Elbj", 0.0);
  }
  const int before = agreed;
  CheckAgainstMujoco(*robot, geometry, d, q, 1e-6, &agreed);
  CHECK(agreed - before >= 4);
  for (const auto& bodies : {std::pair<std::string, std::string>{"RForearm", "RThighLowLeg"},
                             {"LForearm", "LThighLowLeg"},
                             {"RSoftHand", "r_leg_ft"}}) {
    const int k = geometry.FindPair(bodies.first, bodies.second);
    REQUIRE(k >= 0);
    INFO(geometry.PairName(k));
    CHECK(geometry.distances()[k].distance_m < 0.0);
  }
  CHECK(geometry.CountPenetrating(*robot) == agreed - before);
  // The home pose: nothing penetrates (the MJCF excludes what overlaps there).
  robot->Update(robot->Keyframe("home"), Eigen::VectorXd::Zero(robot->nv()));
  CHECK(geometry.CountPenetrating(*robot) == 0);
  mj_deleteData(d);
}

// A tiny model where each of MuJoCo's filters decides one pair: every geom
// overlaps every other at the initial pose, so MuJoCo's contacts are exactly
// the pairs it would collide.
const char* const kFilterModel = R"(
<mujoco>
  <option><flag filterparent="%s"/></option>
  <worldbody>
    <geom name="floor" type="plane" size="1 1 0.1"/>
    <geom name="static" type="sphere" size="0.2"/>
    <body name="base">
      <freejoint/>
      <geom name="base" type="box" size="0.1 0.1 0.1"/>
      <body name="child">
        <joint type="hinge" axis="0 0 1"/>
        <geom name="child" type="capsule" size="0.05 0.1"/>
        <body name="welded">
          <geom name="welded" type="sphere" size="0.1"/>
          <body name="grandchild">
            <joint type="hinge" axis="0 1 0"/>
            <geom name="grandchild" type="sphere" size="0.1"/>
          </body>
        </body>
      </body>
      <body name="other_type">
        <joint type="hinge" axis="1 0 0"/>
        <geom name="other_type" type="sphere" size="0.1" contype="2" conaffinity="2"/>
      </body>
      <body name="bridge">
        <joint type="hinge" axis="1 0 0"/>
        <geom name="bridge" type="capsule" size="0.05 0.1" contype="2" conaffinity="1"/>
      </body>
      <body name="excluded">
        <joint type="hinge" axis="1 0 0"/>
        <geom name="excluded" type="box" size="0.05 0.05 0.05"/>
      </body>
    </body>
  </worldbody>
  <contact><exclude body1="excluded" body2="grandchild"/></contact>
</mujoco>
)";

std::unique_ptr<RobotModel> LoadFilterModel(bool filter_parent) {
  const std::string path = std::string(WBC_BINARY_DIR) + "/self_collision_filter_model.xml";
  char xml[4096];
  std::snprintf(xml, sizeof(xml), kFilterModel, filter_parent ? "enable" : "disable");
  std::ofstream(path) << xml;
  return std::make_unique<RobotModel>(RobotDescription{}, path);
}

TEST_CASE("the pair list applies MuJoCo's filters exactly (tiny model)", "[model][self_collision]") {
  for (bool filter_parent : {true, false}) {
    auto robot = LoadFilterModel(filter_parent);
    SelfCollisionGeometry geometry(*robot);
    const mjModel* m = robot->mj_model();
    mjData* d = mj_makeData(m);
    std::set<std::pair<int, int>> contacts = MujocoSelfContacts(m, d, robot->q());
    std::set<std::pair<int, int>> listed;
    for (const auto& p : geometry.pairs()) {
      listed.insert({geometry.geoms()[p.a].geom, geometry.geoms()[p.b].geom});
    }
    INFO("filterparent " << filter_parent);
    CHECK(listed == contacts);
    // What each filter decided, by name.
    CHECK(geometry.FindPair("base", "grandchild") >= 0);     // grandparent: collides
    CHECK(geometry.FindPair("bridge", "other_type") >= 0);   // contype 2 & conaffinity 2
    CHECK(geometry.FindPair("bridge", "child") >= 0);        // contype 1 & conaffinity 1
    CHECK(geometry.FindPair("child", "other_type") < 0);     // 1 & 2 and 2 & 1: neither
    CHECK(geometry.FindPair("excluded", "grandchild") < 0);  // <exclude>
    CHECK(geometry.FindPair("excluded", "welded") >= 0);
    CHECK(geometry.FindPair("child", "welded") < 0);         // one weld body
    // Parent and child (welded counts as child's): filtered unless disabled.
    CHECK((geometry.FindPair("base", "child") >= 0) == !filter_parent);
    CHECK((geometry.FindPair("base", "welded") >= 0) == !filter_parent);
    CHECK((geometry.FindPair("child", "grandchild") >= 0) == !filter_parent);
    for (const auto& g : geometry.geoms()) CHECK(g.body_name != "world");
    mj_deleteData(d);
  }
}

TEST_CASE("options narrow the pairs, bad names are refused with the bodies listed",
          "[model][self_collision]") {
  auto robot = test::LoadComan();
  const SelfCollisionGeometry all(*robot);
  const SelfCollisionGeometry only(*robot, {{{"RForearm", "RThighLowLeg"}, {"l_leg_ft", "r_leg_ft"}}, {}});
  CHECK(only.num_pairs() == 2);
  CHECK(only.FindPair("RThighLowLeg", "RForearm") >= 0);
  const SelfCollisionGeometry without(*robot, {{}, {{"RThighUpLeg", "LThighUpLeg"}}});
  CHECK(without.num_pairs() == all.num_pairs() - 1);
  CHECK(without.FindPair("RThighUpLeg", "LThighUpLeg") < 0);
  CHECK_THROWS_WITH(SelfCollisionGeometry(*robot, {{{"RForearm", "RHand"}}, {}}),
                    Catch::Contains("body 'RHand' has no self-collision geoms") &&
                        Catch::Contains("RSoftHand"));
  CHECK_THROWS_WITH(SelfCollisionGeometry(*robot, {{{"RForearm", "RThighUpLeg"}}, {}}),
                    Catch::Contains("not a self-collision pair"));
  CHECK_THROWS_AS(SelfCollisionGeometry(*robot, {{}, {{"Waist", "nothing"}}}), std::invalid_argument);
}

// The distance's derivative along random motions: the witness points'
// Jacobians (points fixed on their bodies) and the distance row, against
// central differences of q (+) v eps (mj_integratePos).
TEST_CASE("witness-point Jacobians and the distance row match finite differences",
          "[model][self_collision]") {
  auto robot = test::LoadComan(false);
  SelfCollisionGeometry geometry(*robot);
  const int nv = robot->nv();
  std::mt19937 rng(6);
  int checked = 0;
  Eigen::MatrixXd J(3, nv);
  Eigen::RowVectorXd row(nv);
  Eigen::VectorXd q_plus(robot->nq()), q_minus(robot->nq());
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::VectorXd q = test::RandomConfiguration(*robot, rng);
    const Eigen::VectorXd v = test::RandomVector(nv, rng);
    robot->Update(q, v);
    geometry.Update(*robot, 0.1);
    const std::vector<int> near = geometry.computed_pairs();  // Update below changes it
    for (int k : near) {
      const auto pd = geometry.distances()[k];
      if (pd.distance_m < 0.005) continue;  // closest points unique enough
      const auto& pair = geometry.pairs()[k];
      // Witness points in their frames at q.
      const Eigen::Isometry3d X_A = robot->FramePose(geometry.geoms()[pair.a].frame);
      const Eigen::Isometry3d X_B = robot->FramePose(geometry.geoms()[pair.b].frame);
      const Eigen::Vector3d p_A = X_A.inverse() * pd.p_WA, p_B = X_B.inverse() * pd.p_WB;
      Eigen::MatrixXd J_A(3, nv), J_B(3, nv);
      geometry.PointJacobian(*robot, pair.a, pd.p_WA, J_A);
      geometry.PointJacobian(*robot, pair.b, pd.p_WB, J_B);
      double bias = 0.0;
      geometry.DistanceJacobian(*robot, k, row, &bias);
      // d_ddot's bias: the witness points' accelerations at qdd = 0, from
      // the change of J_p v along q(t) = q (+) v t (the points fixed on
      // their bodies, n fixed).
      const double eps = 1e-6;
      robot->Integrate(q, v, eps, q_plus);
      robot->Integrate(q, v, -eps, q_minus);
      Eigen::Vector3d v_A[2], v_B[2];
      for (int s = 0; s < 2; ++s) {
        robot->Update(s == 0 ? q_plus : q_minus, v);
        const Eigen::Vector3d pa = robot->FramePose(geometry.geoms()[pair.a].frame) * p_A;
        const Eigen::Vector3d pb = robot->FramePose(geometry.geoms()[pair.b].frame) * p_B;
        geometry.Update(*robot, 0.1);  // refreshes the frame caches
        geometry.PointJacobian(*robot, pair.a, pa, J);
        v_A[s] = J * v;
        geometry.PointJacobian(*robot, pair.b, pb, J);
        v_B[s] = J * v;
      }
      const double bias_fd = pd.n_W.dot((v_A[0] - v_A[1]) - (v_B[0] - v_B[1])) / (2 * eps);
      // Along a random direction w: the points' displacements and d's change.
      const Eigen::VectorXd w = test::RandomVector(nv, rng);
      robot->Integrate(q, w, eps, q_plus);
      robot->Integrate(q, w, -eps, q_minus);
      double d_pm[2];
      Eigen::Vector3d pa_pm[2], pb_pm[2];
      for (int s = 0; s < 2; ++s) {
        robot->Update(s == 0 ? q_plus : q_minus, v);
        pa_pm[s] = robot->FramePose(geometry.geoms()[pair.a].frame) * p_A;
        pb_pm[s] = robot->FramePose(geometry.geoms()[pair.b].frame) * p_B;
        geometry.Update(*robot, 0.1);
        d_pm[s] = geometry.distances()[k].distance_m;
      }
      INFO(geometry.PairName(k) << " at d = " << pd.distance_m);
      const Eigen::Vector3d va_fd = (pa_pm[0] - pa_pm[1]) / (2 * eps);
      const Eigen::Vector3d vb_fd = (pb_pm[0] - pb_pm[1]) / (2 * eps);
      CHECK((J_A * w - va_fd).norm() <= 1e-6 * std::max(1.0, va_fd.norm()));
      CHECK((J_B * w - vb_fd).norm() <= 1e-6 * std::max(1.0, vb_fd.norm()));
      const double d_dot_fd = (d_pm[0] - d_pm[1]) / (2 * eps);
      CHECK(row.dot(w) == Approx(d_dot_fd).margin(1e-6));
      CHECK(row.dot(w) == Approx(pd.n_W.dot((J_A - J_B) * w)).margin(1e-12));
      CHECK(bias == Approx(bias_fd).margin(1e-5));
      ++checked;
      // Back to q for the next pair.
      robot->Update(q, v);
      geometry.Update(*robot, 0.1);
    }
  }
  CHECK(checked > 50);
}

}  // namespace
}  // namespace wbc::model
