#include "model/self_collision_geometry.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <mujoco/mujoco.h>

#include "model/join.h"

namespace wbc::model {
namespace self_collision {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A unit vector normal to u (|u| > 0).
Eigen::Vector3d AnyNormal(const Eigen::Vector3d& u) {
  const Eigen::Vector3d other =
      std::abs(u.x()) < 0.9 * u.norm() ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return u.cross(other).normalized();
}

// max over [0, 1] of g(t) = min_i (e_i - |a_i + t d_i|), a concave piecewise
// linear function: at an end, where some a_i + t d_i = 0, or where two of
// its pieces e_i - s_i (a_i + t d_i) cross. Returns t.
double DeepestParameter(const Eigen::Vector3d& a, const Eigen::Vector3d& d,
                        const Eigen::Vector3d& e) {
  auto g = [&](double t) {
    double m = kInf;
    for (int i = 0; i < 3; ++i) m = std::min(m, e[i] - std::abs(a[i] + t * d[i]));
    return m;
  };
  double best_t = 0.0, best = g(0.0);
  auto consider = [&](double t) {
    if (!(t > 0.0 && t <= 1.0)) return;
    const double v = g(t);
    if (v > best) {
      best = v;
      best_t = t;
    }
  };
  consider(1.0);
  for (int i = 0; i < 3; ++i) {
    if (d[i] != 0.0) consider(-a[i] / d[i]);
    for (int j = i + 1; j < 3; ++j) {
      for (double si : {-1.0, 1.0}) {
        for (double sj : {-1.0, 1.0}) {
          const double den = si * d[i] - sj * d[j];
          if (den != 0.0) consider((e[i] - e[j] - si * a[i] + sj * a[j]) / den);
        }
      }
    }
  }
  return best_t;
}

// Support point of box (X, e) in direction u.
Eigen::Vector3d BoxSupport(const Eigen::Isometry3d& X, const Eigen::Vector3d& e,
                           const Eigen::Vector3d& u) {
  Eigen::Vector3d p = X.translation();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = X.linear().col(i);
    p += (axis.dot(u) >= 0.0 ? e[i] : -e[i]) * axis;
  }
  return p;
}

// Half width of box (R, e) along unit u.
double BoxHalfWidth(const Eigen::Matrix3d& R, const Eigen::Vector3d& e, const Eigen::Vector3d& u) {
  return e[0] * std::abs(R.col(0).dot(u)) + e[1] * std::abs(R.col(1).dot(u)) +
         e[2] * std::abs(R.col(2).dot(u));
}

// Edge k (0..11) of box (X, e), in world: direction axis k / 4, the other two
// coordinates +-e by the bits of k % 4.
void BoxEdge(const Eigen::Isometry3d& X, const Eigen::Vector3d& e, int k, Eigen::Vector3d& p,
             Eigen::Vector3d& q) {
  const int dir = k / 4;
  const int i = (dir + 1) % 3, j = (dir + 2) % 3;
  Eigen::Vector3d c;
  c[dir] = -e[dir];
  c[i] = (k & 1) ? e[i] : -e[i];
  c[j] = (k & 2) ? e[j] : -e[j];
  p = X * c;
  c[dir] = e[dir];
  q = X * c;
}

// Edges (a bit mask over BoxEdge's k) of box (X, e)'s faces whose plane the
// other box (Y, f) crosses: the closest point of (X, e) lies on them.
int CandidateEdges(const Eigen::Isometry3d& X, const Eigen::Vector3d& e,
                   const Eigen::Isometry3d& Y, const Eigen::Vector3d& f) {
  int mask = 0;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d axis = X.linear().col(i);
    const double centre = axis.dot(Y.translation() - X.translation());
    const double reach = BoxHalfWidth(Y.linear(), f, axis);
    for (int s = 0; s < 2; ++s) {
      const double sign = s ? 1.0 : -1.0;
      if (sign * centre + reach <= e[i]) continue;  // the other box is behind this face's plane
      // The face x_i = sign e_i holds the edges along the two other axes with x_i = sign e_i.
      for (int dir = 0; dir < 3; ++dir) {
        if (dir == i) continue;
        const int a = (dir + 1) % 3;  // the bit of axis a is 1, of axis b is 2
        const int bit_i = (a == i) ? 1 : 2;
        for (int other = 0; other < 2; ++other) {
          const int k = 4 * dir + (s ? bit_i : 0) + (other ? (3 - bit_i) : 0);
          mask |= 1 << k;
        }
      }
    }
  }
  return mask;
}

}  // namespace

double ClosestPointsSegmentSegment(const Eigen::Vector3d& p1, const Eigen::Vector3d& q1,
                                   const Eigen::Vector3d& p2, const Eigen::Vector3d& q2,
                                   Eigen::Vector3d& x1, Eigen::Vector3d& x2) {
  const Eigen::Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-24;  // m^2: a segment shorter than 1e-12 m is a point
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    s = t = 0.0;
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0; 0 when parallel
      // Parallel (within rounding): any s works; take 0 and let t follow.
      s = denom > 1e-12 * a * e ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  x1 = p1 + s * d1;
  x2 = p2 + t * d2;
  return (x1 - x2).norm();
}

double ClosestPointsSegmentBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& e, Eigen::Vector3d& x_seg,
                               Eigen::Vector3d& x_box) {
  const Eigen::Vector3d d = b - a;
  // Breakpoints of f(t) = dist^2(a + t d, box) in (0, 1), sorted.
  double ts[8];
  int n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (double s : {-1.0, 1.0}) {
      const double t = (s * e[i] - a[i]) / d[i];
      if (t > 0.0 && t < 1.0) ts[n++] = t;
    }
  }
  for (int i = 2; i < n; ++i) {  // insertion sort of at most 6 breakpoints
    for (int j = i; j > 1 && ts[j - 1] > ts[j]; --j) std::swap(ts[j - 1], ts[j]);
  }
  ts[n++] = 1.0;
  double best = kInf;
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    // On [t0, t1] each coordinate stays on one side of its slab: f is
    // sum over the axes outside of (o_i + t d_i)^2, o_i = a_i -+ e_i.
    const double tm = 0.5 * (t0 + t1);
    double alpha = 0.0, beta = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double x = a[i] + tm * d[i];
      double o;
      if (x > e[i]) {
        o = a[i] - e[i];
      } else if (x < -e[i]) {
        o = a[i] + e[i];
      } else {
        continue;
      }
      alpha += d[i] * d[i];
      beta += d[i] * o;
    }
    const double t = alpha > 0.0 ? std::clamp(-beta / alpha, t0, t1) : t0;
    const Eigen::Vector3d p = a + t * d;
    const Eigen::Vector3d q = p.cwiseMax(-e).cwiseMin(e);
    const double dist2 = (p - q).squaredNorm();
    if (dist2 < best) {
      best = dist2;
      x_seg = p;
      x_box = q;
    }
  }
  return std::sqrt(best);
}

Witness CapsuleCapsule(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double r_a,
                       const Eigen::Vector3d& b0, const Eigen::Vector3d& b1, double r_b) {
  Eigen::Vector3d x_a, x_b;
  const double dist = ClosestPointsSegmentSegment(a0, a1, b0, b1, x_a, x_b);
  Witness w;
  if (dist > 1e-12) {
    w.n = (x_a - x_b) / dist;
  } else {
    // Intersecting axes: a normal to both (or to the one that is a segment).
    const Eigen::Vector3d da = a1 - a0, db = b1 - b0;
    const Eigen::Vector3d c = da.cross(db);
    if (c.norm() > 1e-12 * std::max(1e-300, da.norm() * db.norm())) {
      w.n = c.normalized();
    } else if (da.norm() > 1e-12) {
      w.n = AnyNormal(da);
    } else if (db.norm() > 1e-12) {
      w.n = AnyNormal(db);
    } else {
      w.n = Eigen::Vector3d::UnitZ();
    }
  }
  w.distance_m = dist - r_a - r_b;
  w.p_A = x_a - r_a * w.n;
  w.p_B = x_b + r_b * w.n;
  return w;
}

Witness CapsuleBox(const Eigen::Vector3d& a0, const Eigen::Vector3d& a1, double r_a,
                   const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b) {
  const Eigen::Matrix3d& R = X_WB.linear();
  const Eigen::Vector3d a = R.transpose() * (a0 - X_WB.translation());
  const Eigen::Vector3d b = R.transpose() * (a1 - X_WB.translation());
  Eigen::Vector3d x_seg, x_box;
  const double dist = ClosestPointsSegmentBox(a, b, e_b, x_seg, x_box);
  Witness w;
  if (dist > 1e-9) {
    const Eigen::Vector3d n_B = (x_seg - x_box) / dist;
    w.n = R * n_B;
    w.distance_m = dist - r_a;
    w.p_A = X_WB * x_seg - r_a * w.n;
    w.p_B = X_WB * x_box;
    return w;
  }
  // The axis enters the box: its deepest point and that point's nearest face.
  const Eigen::Vector3d d = b - a;
  const Eigen::Vector3d p = a + DeepestParameter(a, d, e_b) * d;
  int face = 0;
  double depth = kInf;
  for (int i = 0; i < 3; ++i) {
    const double di = e_b[i] - std::abs(p[i]);
    if (di < depth) {
      depth = di;
      face = i;
    }
  }
  depth = std::max(depth, 0.0);
  Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
  n_B[face] = p[face] >= 0.0 ? 1.0 : -1.0;
  w.n = R * n_B;
  w.distance_m = -(r_a + depth);
  const Eigen::Vector3d p_W = X_WB * p;
  w.p_A = p_W - r_a * w.n;
  w.p_B = p_W + depth * w.n;
  return w;
}

double BoxBoxSeparation(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& e_a,
                        const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b,
                        Eigen::Vector3d* axis) {
  const Eigen::Matrix3d& A = X_WA.linear();
  const Eigen::Matrix3d& B = X_WB.linear();
  const Eigen::Vector3d delta = X_WA.translation() - X_WB.translation();  // B to A
  double best = -kInf;
  Eigen::Vector3d best_axis = Eigen::Vector3d::UnitZ();
  auto test = [&](const Eigen::Vector3d& u) {
    const double c = u.dot(delta);
    const double s = std::abs(c) - BoxHalfWidth(A, e_a, u) - BoxHalfWidth(B, e_b, u);
    if (s > best) {
      best = s;
      best_axis = c >= 0.0 ? u : Eigen::Vector3d(-u);
    }
  };
  for (int i = 0; i < 3; ++i) {
    test(A.col(i));
    test(B.col(i));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Eigen::Vector3d c = A.col(i).cross(B.col(j));
      const double norm = c.norm();
      if (norm > 1e-6) test(c / norm);  // parallel edges: the face axes decide
    }
  }
  if (axis != nullptr) *axis = best_axis;
  return best;
}

Witness BoxBox(const Eigen::Isometry3d& X_WA, const Eigen::Vector3d& e_a,
               const Eigen::Isometry3d& X_WB, const Eigen::Vector3d& e_b) {
  Witness w;
  Eigen::Vector3d axis;
  const double separation = BoxBoxSeparation(X_WA, e_a, X_WB, e_b, &axis);
  if (separation <= 0.0) {
    // Overlap: the least overlap over the separating axes is the depth.
    w.n = axis;
    w.distance_m = separation;
    w.p_A = BoxSupport(X_WA, e_a, -axis);
    w.p_B = w.p_A - separation * axis;
    return w;
  }
  double best = kInf;
  Eigen::Vector3d p, q, x_seg, x_box;
  for (int side = 0; side < 2; ++side) {
    const Eigen::Isometry3d& X_edge = side == 0 ? X_WA : X_WB;
    const Eigen::Vector3d& e_edge = side == 0 ? e_a : e_b;
    const Eigen::Isometry3d& X_box = side == 0 ? X_WB : X_WA;
    const Eigen::Vector3d& e_box = side == 0 ? e_b : e_a;
    int mask = CandidateEdges(X_edge, e_edge, X_box, e_box);
    if (mask == 0) mask = 0xfff;  // separated boxes always have one; rounding
    const Eigen::Isometry3d X_box_inv = X_box.inverse(Eigen::Isometry);
    for (int k = 0; k < 12; ++k) {
      if (!(mask & (1 << k))) continue;
      BoxEdge(X_edge, e_edge, k, p, q);
      const double dist =
          ClosestPointsSegmentBox(X_box_inv * p, X_box_inv * q, e_box, x_seg, x_box);
      if (dist < best) {
        best = dist;
        const Eigen::Vector3d on_edge = X_box * x_seg, on_box = X_box * x_box;
        w.p_A = side == 0 ? on_edge : on_box;
        w.p_B = side == 0 ? on_box : on_edge;
      }
    }
  }
  w.distance_m = best;
  w.n = best > 1e-12 ? Eigen::Vector3d((w.p_A - w.p_B) / best) : axis;
  return w;
}

}  // namespace self_collision

namespace {

using self_collision::kInf;

Eigen::Isometry3d PoseFrom(const mjtNum* pos, const mjtNum* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  X.linear() = Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  return X;
}

// MuJoCo 2.2's mj_contactFilter (engine_collision_driver.c) for geoms g1, g2.
bool PassesContactFilter(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) &&
      !(m->geom_contype[g2] & m->geom_conaffinity[g1])) {
    return false;
  }
  const int w1 = m->body_weldid[m->geom_bodyid[g1]];
  const int w2 = m->body_weldid[m->geom_bodyid[g2]];
  if (w1 == w2) return false;
  const bool filter_parent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && w1 && w2;
  const int parent1 = m->body_weldid[m->body_parentid[w1]];
  const int parent2 = m->body_weldid[m->body_parentid[w2]];
  if (filter_parent && (w1 == parent2 || w2 == parent1)) return false;
  return true;
}

bool Excluded(const mjModel* m, int b1, int b2) {
  const int lo = std::min(b1, b2), hi = std::max(b1, b2);
  const int signature = ((lo + 1) << 16) + hi + 1;
  for (int i = 0; i < m->nexclude; ++i) {
    if (m->exclude_signature[i] == signature) return true;
  }
  return false;
}

bool IsRobotGeom(const mjModel* m, int g) { return m->body_weldid[m->geom_bodyid[g]] != 0; }

}  // namespace

SelfCollisionGeometry::SelfCollisionGeometry(const RobotModel& robot, const Options& options) {
  const mjModel* m = robot.mj_model();
  // Geom pairs MuJoCo's mj_collision would test, robot geoms only.
  std::vector<std::pair<int, int>> geom_pairs;
  if (m->opt.collision != mjCOL_PAIR) {
    for (int g1 = 0; g1 < m->ngeom; ++g1) {
      if (!IsRobotGeom(m, g1)) continue;
      for (int g2 = g1 + 1; g2 < m->ngeom; ++g2) {
        if (!IsRobotGeom(m, g2)) continue;
        if (!PassesContactFilter(m, g1, g2)) continue;
        if (Excluded(m, m->geom_bodyid[g1], m->geom_bodyid[g2])) continue;
        geom_pairs.emplace_back(g1, g2);
      }
    }
  }
  if (m->opt.collision != mjCOL_DYNAMIC) {
    for (int p = 0; p < m->npair; ++p) {  // explicit <pair>s skip every filter
      const int g1 = std::min(m->pair_geom1[p], m->pair_geom2[p]);
      const int g2 = std::max(m->pair_geom1[p], m->pair_geom2[p]);
      if (!IsRobotGeom(m, g1) || !IsRobotGeom(m, g2)) continue;
      const std::pair<int, int> gp(g1, g2);
      if (std::find(geom_pairs.begin(), geom_pairs.end(), gp) == geom_pairs.end()) {
        geom_pairs.push_back(gp);
      }
    }
    std::sort(geom_pairs.begin(), geom_pairs.end());
  }

  // Options: body names resolved against the bodies that have pairs.
  auto body_name = [&](int b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    return std::string(name ? name : "body#" + std::to_string(b));
  };
  std::set<std::string> body_set;
  for (const auto& gp : geom_pairs) {
    body_set.insert(body_name(m->geom_bodyid[gp.first]));
    body_set.insert(body_name(m->geom_bodyid[gp.second]));
  }
  const std::vector<std::string> bodies(body_set.begin(), body_set.end());
  auto check_body = [&](const std::string& name) {
    if (!body_set.count(name)) {
      throw std::invalid_argument("body '" + name +
                                  "' has no self-collision geoms; the bodies with them are: " +
                                  Join(bodies));
    }
  };
  auto same = [&](const std::pair<int, int>& gp, const std::pair<std::string, std::string>& names) {
    const std::string n1 = body_name(m->geom_bodyid[gp.first]);
    const std::string n2 = body_name(m->geom_bodyid[gp.second]);
    return (n1 == names.first && n2 == names.second) || (n1 == names.second && n2 == names.first);
  };
  for (const auto& names : options.only) {
    check_body(names.first);
    check_body(names.second);
    if (std::none_of(geom_pairs.begin(), geom_pairs.end(),
                     [&](const auto& gp) { return same(gp, names); })) {
      throw std::invalid_argument("bodies '" + names.first + "' and '" + names.second +
                                  "' are not a self-collision pair of the model: MuJoCo would not "
                                  "collide them (an <exclude>, parent and child, one weld body, "
                                  "or contype/conaffinity)");
    }
  }
  for (const auto& names : options.exclude) {
    check_body(names.first);
    check_body(names.second);
  }
  std::vector<std::pair<int, int>> kept;
  for (const auto& gp : geom_pairs) {
    const auto match = [&](const auto& names) { return same(gp, names); };
    if (!options.only.empty() && std::none_of(options.only.begin(), options.only.end(), match)) {
      continue;
    }
    if (std::any_of(options.exclude.begin(), options.exclude.end(), match)) continue;
    kept.push_back(gp);
  }

  // The geoms of the kept pairs, and a frame on each one's body.
  std::map<int, int> index;  // MuJoCo geom id -> geoms_ index
  for (const auto& gp : kept) {
    index[gp.first] = 0;
    index[gp.second] = 0;
  }
  for (auto& entry : index) {
    const int g = entry.first;
    Geom geom;
    geom.geom = g;
    geom.body = m->geom_bodyid[g];
    geom.body_name = body_name(geom.body);
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    geom.name = name ? std::string(name) : geom.body_name + "#" + std::to_string(g);
    const mjtNum* size = m->geom_size + 3 * g;
    switch (m->geom_type[g]) {
      case mjGEOM_SPHERE:
        geom.shape = Shape::kCapsule;
        geom.radius_m = size[0];
        geom.bound_radius_m = size[0];
        break;
      case mjGEOM_CAPSULE:
        geom.shape = Shape::kCapsule;
        geom.radius_m = size[0];
        geom.half_length_m = size[1];
        geom.bound_radius_m = size[0] + size[1];
        break;
      case mjGEOM_BOX:
        geom.shape = Shape::kBox;
        geom.half_extents_m = Eigen::Vector3d(size[0], size[1], size[2]);
        geom.bound_radius_m = geom.half_extents_m.norm();
        break;
      default:
        throw std::invalid_argument("geom '" + geom.name + "' on body '" + geom.body_name +
                                    "' is of a type self-collision distances do not handle "
                                    "(MuJoCo type " + std::to_string(m->geom_type[g]) +
                                    "); they handle spheres, capsules and boxes, as "
                                    "wbc-urdf2mjcf writes them");
    }
    // The frame: RobotModel's frame of the body's name, a site of that name
    // on the body (COMAN: every body has one at its origin) or the body.
    int frame = -1;
    try {
      frame = robot.FrameIndex(geom.body_name);
    } catch (const std::invalid_argument&) {
      throw std::runtime_error("body '" + geom.body_name + "' of geom '" + geom.name +
                               "' is not a RobotModel frame (an unnamed body?); name it");
    }
    Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
    const int site = mj_name2id(m, mjOBJ_SITE, geom.body_name.c_str());
    if (site >= 0) {
      if (m->site_bodyid[site] != geom.body) {
        throw std::runtime_error("frame '" + geom.body_name + "' is a site on body '" +
                                 body_name(m->site_bodyid[site]) + "', not on the body of geom '" +
                                 geom.name + "'; rename the site");
      }
      X_BF = PoseFrom(m->site_pos + 3 * site, m->site_quat + 4 * site);
    }
    geom.frame = frame;
    geom.X_FG = X_BF.inverse(Eigen::Isometry) * PoseFrom(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
    entry.second = static_cast<int>(geoms_.size());
    geoms_.push_back(geom);
  }
  for (const auto& gp : kept) pairs_.push_back({index.at(gp.first), index.at(gp.second)});
  PairDistance far;
  far.distance_m = kInf;
  distances_.assign(pairs_.size(), far);
  X_WG_.assign(geoms_.size(), Eigen::Isometry3d::Identity());
  centre_.setZero(3, static_cast<int>(geoms_.size()));
  for (const Pair& p : pairs_) {
    pair_reach_.push_back(geoms_[p.a].bound_radius_m + geoms_[p.b].bound_radius_m);
    box_box_.push_back(geoms_[p.a].shape == Shape::kBox && geoms_[p.b].shape == Shape::kBox);
  }
  computed_.reserve(pairs_.size());
  pair_start_.assign(geoms_.size() + 1, 0);
  for (const Pair& p : pairs_) ++pair_start_[p.a + 1];
  for (size_t i = 0; i < geoms_.size(); ++i) pair_start_[i + 1] += pair_start_[i];
  // One cache entry per distinct frame (several geoms may share a body).
  for (const Geom& geom : geoms_) {
    int slot = 0;
    while (slot < static_cast<int>(frames_.size()) && frames_[slot].frame != geom.frame) ++slot;
    if (slot == static_cast<int>(frames_.size())) {
      FrameCache cache;
      cache.frame = geom.frame;
      cache.J_WF.setZero(6, robot.nv());
      frames_.push_back(std::move(cache));
    }
    geom_slot_.push_back(slot);
  }
}

void SelfCollisionGeometry::Update(const RobotModel& robot, double max_distance_m) {
  for (FrameCache& f : frames_) {
    f.X_WF = robot.FramePose(f.frame);
    f.jacobian_valid = false;
    f.bias_valid = false;
  }
  for (size_t i = 0; i < geoms_.size(); ++i) {
    const Eigen::Isometry3d& X_WF = frames_[geom_slot_[i]].X_WF;
    const Eigen::Isometry3d& X_FG = geoms_[i].X_FG;
    // Into fixed-size temporaries: Eigen's products into the 3 x 3 block of
    // the Isometry's 4 x 4 matrix took three times the instructions.
    const Eigen::Matrix3d R_WF = X_WF.linear();
    const Eigen::Matrix3d R_WG = R_WF * X_FG.linear();
    const Eigen::Vector3d p_WG = R_WF * X_FG.translation() + X_WF.translation();
    X_WG_[i].linear() = R_WG;
    X_WG_[i].translation() = p_WG;
    centre_.col(i) = p_WG;
  }
  // Only the pairs computed last time hold values to clear.
  for (int k : computed_) {
    distances_[k].computed = false;
    distances_[k].distance_m = kInf;
  }
  computed_.clear();
  // pairs_ is sorted by a: one centre a for a run of pairs. Plain pointers
  // and bounds in locals, which ComputePair cannot change.
  const double* x = centre_.data();
  const Pair* pairs = pairs_.data();
  const double* pair_reach = pair_reach_.data();
  const char* box_box = box_box_.data();
  const int num_geoms = static_cast<int>(geoms_.size());
  for (int a = 0; a < num_geoms; ++a) {
    const double xa = x[3 * a], ya = x[3 * a + 1], za = x[3 * a + 2];
    const int end = pair_start_[a + 1];
    for (int k = pair_start_[a]; k < end; ++k) {
      // Bounding spheres: d >= |c_a - c_b| - R_a - R_b (no square root).
      const double* xb = x + 3 * pairs[k].b;
      const double reach = pair_reach[k] + max_distance_m;
      const double dx = xa - xb[0], dy = ya - xb[1], dz = za - xb[2];
      if (dx * dx + dy * dy + dz * dz > reach * reach || reach < 0.0) continue;
      const int b = pairs[k].b;
      if (box_box[k] && self_collision::BoxBoxSeparation(X_WG_[a], geoms_[a].half_extents_m,
                                                          X_WG_[b], geoms_[b].half_extents_m) >
                            max_distance_m) {
        continue;
      }
      ComputePair(k);
      computed_.push_back(k);
    }
  }
}

void SelfCollisionGeometry::ComputePair(int k) {
  const Geom& a = geoms_[pairs_[k].a];
  const Geom& b = geoms_[pairs_[k].b];
  const Eigen::Isometry3d& X_WA = X_WG_[pairs_[k].a];
  const Eigen::Isometry3d& X_WB = X_WG_[pairs_[k].b];
  auto axis = [](const Eigen::Isometry3d& X, double h, Eigen::Vector3d& p0, Eigen::Vector3d& p1) {
    const Eigen::Vector3d z = X.linear().col(2);
    p0 = X.translation() - h * z;
    p1 = X.translation() + h * z;
  };
  self_collision::Witness w;
  Eigen::Vector3d a0, a1, b0, b1;
  if (a.shape == Shape::kCapsule && b.shape == Shape::kCapsule) {
    axis(X_WA, a.half_length_m, a0, a1);
    axis(X_WB, b.half_length_m, b0, b1);
    w = self_collision::CapsuleCapsule(a0, a1, a.radius_m, b0, b1, b.radius_m);
  } else if (a.shape == Shape::kCapsule) {
    axis(X_WA, a.half_length_m, a0, a1);
    w = self_collision::CapsuleBox(a0, a1, a.radius_m, X_WB, b.half_extents_m);
  } else if (b.shape == Shape::kCapsule) {
    axis(X_WB, b.half_length_m, b0, b1);
    w = self_collision::CapsuleBox(b0, b1, b.radius_m, X_WA, a.half_extents_m);
    std::swap(w.p_A, w.p_B);
    w.n = -w.n;
  } else {
    w = self_collision::BoxBox(X_WA, a.half_extents_m, X_WB, b.half_extents_m);
  }
  PairDistance& out = distances_[k];
  out.computed = true;
  out.distance_m = w.distance_m;
  out.p_WA = w.p_A;
  out.p_WB = w.p_B;
  out.n_W = w.n;
}

const SelfCollisionGeometry::FrameCache& SelfCollisionGeometry::Jacobian(const RobotModel& robot,
                                                                         int geom) const {
  FrameCache& f = frames_[geom_slot_[geom]];
  if (!f.jacobian_valid) {
    robot.FrameJacobian(f.frame, f.J_WF);
    f.jacobian_valid = true;
  }
  return f;
}

const SelfCollisionGeometry::FrameCache& SelfCollisionGeometry::Bias(const RobotModel& robot,
                                                                     int geom) const {
  Jacobian(robot, geom);
  FrameCache& f = frames_[geom_slot_[geom]];
  if (!f.bias_valid) {
    f.bias = robot.FrameBiasAcceleration(f.frame);
    f.w_WF.noalias() = f.J_WF.bottomRows<3>() * robot.v();
    f.bias_valid = true;
  }
  return f;
}

void SelfCollisionGeometry::PointJacobian(const RobotModel& robot, int geom,
                                          const Eigen::Vector3d& p_W,
                                          Eigen::Ref<Eigen::MatrixXd> J_W) const {
  const FrameCache& f = Jacobian(robot, geom);
  const Eigen::Vector3d r = p_W - f.X_WF.translation();
  // v_p = v_o + w x r: J_p = J_lin - [r]_x J_ang, column by column.
  for (int c = 0; c < f.J_WF.cols(); ++c) {
    J_W.col(c) = f.J_WF.col(c).head<3>() + f.J_WF.col(c).tail<3>().cross(r);
  }
}

void SelfCollisionGeometry::DistanceJacobian(const RobotModel& robot, int pair, RowRef row,
                                             double* bias) const {
  const PairDistance& d = distances_[pair];
  assert(d.computed && "DistanceJacobian of a pair the last Update did not compute");
  if (bias != nullptr) *bias = 0.0;
  for (int side = 0; side < 2; ++side) {
    const int geom = side == 0 ? pairs_[pair].a : pairs_[pair].b;
    const FrameCache& f = Jacobian(robot, geom);
    const Eigen::Vector3d r = (side == 0 ? d.p_WA : d.p_WB) - f.X_WF.translation();
    // n . (v + w x r) = n . v + (r x n) . w: one product with the 6 x nv
    // Jacobian (contiguous columns) per side.
    Vector6d wrench;
    wrench << (side == 0 ? 1.0 : -1.0) * d.n_W, (side == 0 ? 1.0 : -1.0) * r.cross(d.n_W);
    if (side == 0) {
      row.noalias() = wrench.transpose() * f.J_WF;
    } else {
      row.noalias() += wrench.transpose() * f.J_WF;
    }
    if (bias != nullptr) {
      const FrameCache& fb = Bias(robot, geom);  // [a_o; alpha]
      const Eigen::Vector3d a_p = fb.bias.head<3>() + fb.bias.tail<3>().cross(r) +
                                  fb.w_WF.cross(fb.w_WF.cross(r));
      *bias += (side == 0 ? 1.0 : -1.0) * d.n_W.dot(a_p);
    }
  }
}

int SelfCollisionGeometry::CountPenetrating(const RobotModel& robot) {
  Update(robot, 0.0);
  int count = 0;
  for (const PairDistance& d : distances_) count += d.computed && d.distance_m < 0.0;
  return count;
}

std::string SelfCollisionGeometry::PairName(int pair) const {
  return geoms_[pairs_[pair].a].body_name + "/" + geoms_[pairs_[pair].b].body_name;
}

int SelfCollisionGeometry::FindPair(const std::string& body_a, const std::string& body_b) const {
  for (int k = 0; k < num_pairs(); ++k) {
    const std::string& n1 = geoms_[pairs_[k].a].body_name;
    const std::string& n2 = geoms_[pairs_[k].b].body_name;
    if ((n1 == body_a && n2 == body_b) || (n1 == body_b && n2 == body_a)) return k;
  }
  return -1;
}

}  // namespace wbc::model
