#include "viewer/task_targets.h"

#include <cmath>

#include <Eigen/Geometry>

namespace wbc::viewer {

void TaskTargets::Note(const wbc::task_reference_t& reference) {
  if (reference.kind != wbc::task_reference_t::KIND_POSE &&
      reference.kind != wbc::task_reference_t::KIND_TRAJECTORY)
    return;
  const Eigen::Vector3d p(reference.position[0], reference.position[1], reference.position[2]);
  if (!p.allFinite()) return;
  targets_[reference.task] = p;
}

std::vector<Marker> TaskTargets::Markers(const RobotScene& scene) const {
  std::vector<Marker> markers;
  const mjModel* m = scene.model();
  const mjData* d = scene.data();
  for (const auto& [task, p_B] : targets_) {
    auto base = base_links_.find(task);
    Marker marker;
    marker.radius = 0.015;
    if (base == base_links_.end() || base->second == "world") {
      marker.position = p_B;
    } else {
      // A link is a body of the MJCF, or a site on one (a massless link).
      const double *xpos = nullptr, *xmat = nullptr;
      if (const int b = mj_name2id(m, mjOBJ_BODY, base->second.c_str()); b >= 0) {
        xpos = d->xpos + 3 * b;
        xmat = d->xmat + 9 * b;
      } else if (const int s = mj_name2id(m, mjOBJ_SITE, base->second.c_str()); s >= 0) {
        xpos = d->site_xpos + 3 * s;
        xmat = d->site_xmat + 9 * s;
      } else {
        continue;
      }
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(xmat);
      marker.position = Eigen::Map<const Eigen::Vector3d>(xpos) + R * p_B;
    }
    markers.push_back(marker);
  }
  return markers;
}

}  // namespace wbc::viewer
