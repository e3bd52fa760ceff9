#include "model/frame_reach.h"

#include <vector>

#include <mujoco/mujoco.h>

namespace wbc::model {
namespace {

// Bodies from `body` up to the world (0), `body` first.
std::vector<int> PathToWorld(const mjModel* m, int body) {
  std::vector<int> path{body};
  while (body != 0) {
    body = m->body_parentid[body];
    path.push_back(body);
  }
  return path;
}

// The most a body's origin can be away from its parent's.
double SegmentLength(const mjModel* m, int body) {
  double length = Eigen::Map<const Eigen::Vector3d>(m->body_pos + 3 * body).norm();
  for (int j = m->body_jntadr[body]; j >= 0 && j < m->body_jntadr[body] + m->body_jntnum[body]; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) continue;
    length += 2.0 * Eigen::Map<const Eigen::Vector3d>(m->jnt_pos + 3 * j).norm();
  }
  return length;
}

}  // namespace

double FrameReach(const RobotModel& robot, int frame_a, int frame_b) {
  if (frame_a == frame_b) return 0.0;
  const mjModel* m = robot.mj_model();
  const std::vector<int> up_a = PathToWorld(m, robot.FrameBody(frame_a));
  const std::vector<int> up_b = PathToWorld(m, robot.FrameBody(frame_b));
  // Strip the common part (from the world down to the common ancestor).
  size_t ia = up_a.size(), ib = up_b.size();
  while (ia > 0 && ib > 0 && up_a[ia - 1] == up_b[ib - 1]) {
    --ia;
    --ib;
  }
  double reach = robot.FrameOffset(frame_a).norm() + robot.FrameOffset(frame_b).norm();
  for (size_t i = 0; i < ia; ++i) reach += SegmentLength(m, up_a[i]);
  for (size_t i = 0; i < ib; ++i) reach += SegmentLength(m, up_b[i]);
  return reach;
}

}  // namespace wbc::model
