#include "viewer/robot_scene.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>

namespace wbc::viewer {
namespace {

// A foot's force is drawn from its centre of pressure on the floor (z = 0)
// when the sensor is this close to the floor and the centre this close to
// the sensor, m; any other force from the sensor's origin.
constexpr double kFloorSensorHeight = 0.25;
constexpr double kMaxPressureOffset = 0.3;
constexpr double kArrowWidth = 0.02;
constexpr float kRobotAlpha = 0.55f;
constexpr float kArrowRgba[4] = {0.1f, 0.75f, 0.2f, 1.0f};
constexpr float kNearLimitRgba[4] = {1.0f, 0.6f, 0.0f, 1.0f};
constexpr float kOverLimitRgba[4] = {0.9f, 0.05f, 0.05f, 1.0f};

bool Finite(const double* v, int n) {
  for (int i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) return false;
  return true;
}

}  // namespace

RobotScene::RobotScene(const std::string& mjcf_path) {
  char error[1000] = "";
  model_ = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (model_ == nullptr) throw std::runtime_error("MJCF '" + mjcf_path + "': " + error);
  data_ = mj_makeData(model_);
  if (model_->nkey > 0) mj_resetDataKeyframe(model_, data_, 0);
  mj_kinematics(model_, data_);
  body_load_.assign(model_->nbody, 0.0);
}

RobotScene::~RobotScene() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

std::string RobotScene::SetState(const wbc::robot_state_t& state) {
  const int n = state.num_joints;
  if (static_cast<int>(state.joint_name.size()) != n || static_cast<int>(state.q.size()) != n)
    return "state arrays do not match num_joints";
  if (!Finite(state.q.data(), n) || !Finite(state.base_position, 3) ||
      !Finite(state.base_orientation, 4))
    return "state has a non-finite position";
  std::vector<int> qpos_address(n);
  for (int j = 0; j < n; ++j) {
    const int id = mj_name2id(model_, mjOBJ_JOINT, state.joint_name[j].c_str());
    if (id < 0) return "the model has no joint '" + state.joint_name[j] + "'";
    qpos_address[j] = model_->jnt_qposadr[id];
  }
  std::vector<int> site(state.num_wrenches);
  for (int k = 0; k < state.num_wrenches; ++k) {
    site[k] = mj_name2id(model_, mjOBJ_SITE, state.wrenches[k].frame.c_str());
    if (site[k] < 0) return "the model has no sensor frame '" + state.wrenches[k].frame + "'";
  }
  for (int j = 0; j < model_->njnt; ++j) {
    if (model_->jnt_type[j] != mjJNT_FREE) continue;
    double* base = data_->qpos + model_->jnt_qposadr[j];
    std::copy(state.base_position, state.base_position + 3, base);
    std::copy(state.base_orientation, state.base_orientation + 4, base + 3);
    mju_normalize4(base + 3);
    break;
  }
  for (int j = 0; j < n; ++j) data_->qpos[qpos_address[j]] = state.q[j];
  mj_kinematics(model_, data_);

  arrows_.clear();
  for (int k = 0; k < state.num_wrenches; ++k) {
    Arrow arrow;
    if (WrenchArrow(site[k], state.wrenches[k].force, state.wrenches[k].torque, &arrow))
      arrows_.push_back(arrow);
  }
  return "";
}

bool RobotScene::WrenchArrow(int site, const double force[3], const double torque[3],
                             Arrow* arrow) const {
  if (!Finite(force, 3) || !Finite(torque, 3)) return false;
  // site_xmat is row-major: world = R * sensor.
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data_->site_xmat + 9 * site);
  const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site);
  const Eigen::Vector3d f = R * Eigen::Map<const Eigen::Vector3d>(force);
  const Eigen::Vector3d t = R * Eigen::Map<const Eigen::Vector3d>(torque);
  if (f.norm() < kMinArrowForce) return false;
  arrow->from = p;
  if (p.z() < kFloorSensorHeight && f.z() > kMinArrowForce) {
    // The point c of the floor about which the wrench has no horizontal
    // torque: t + (p - c) x f has zero x and y components.
    const Eigen::Vector3d c(p.x() - (t.y() + p.z() * f.x()) / f.z(),
                            p.y() - (p.z() * f.y() - t.x()) / f.z(), 0.0);
    if ((c - p).head<2>().norm() < kMaxPressureOffset) arrow->from = c;
  }
  arrow->to = arrow->from + kArrowMetresPerNewton * f;
  return true;
}

void RobotScene::SetJointLoads(const std::vector<JointLoad>& loads) {
  std::fill(body_load_.begin(), body_load_.end(), 0.0);
  for (const JointLoad& load : loads) {
    const int id = mj_name2id(model_, mjOBJ_JOINT, load.joint.c_str());
    if (id < 0 || !std::isfinite(load.fraction)) continue;
    double& body = body_load_[model_->jnt_bodyid[id]];
    body = std::max(body, load.fraction);
  }
}

void RobotScene::Decorate(mjvScene* scene) const {
  for (int i = 0; i < scene->ngeom; ++i) {
    mjvGeom& g = scene->geoms[i];
    if (g.objtype != mjOBJ_GEOM || g.objid < 0) continue;
    const int body = model_->geom_bodyid[g.objid];
    // The robot a little see-through, so that the forces' arrows show
    // inside the feet and legs.
    if (body != 0) g.rgba[3] = kRobotAlpha;
    const double load = body_load_[body];
    if (load >= kOverLimit) {
      std::copy(kOverLimitRgba, kOverLimitRgba + 4, g.rgba);
    } else if (load > kNearLimit) {
      const float w = static_cast<float>((load - kNearLimit) / (kOverLimit - kNearLimit));
      for (int c = 0; c < 3; ++c) g.rgba[c] = (1 - w) * g.rgba[c] + w * kNearLimitRgba[c];
    }
  }
  for (const Arrow& a : arrows_) {
    if (scene->ngeom >= scene->maxgeom) return;
    mjvGeom* g = scene->geoms + scene->ngeom++;
    mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, kArrowRgba);
    mjv_makeConnector(g, mjGEOM_ARROW, kArrowWidth, a.from.x(), a.from.y(), a.from.z(), a.to.x(),
                      a.to.y(), a.to.z());
    // MuJoCo 2.2 draws an arrow half as long as the size[2] the connector
    // sets (an arrow from z = 0.3 to 0.8 beside a capsule between the same
    // points reaches 0.55): doubled, it ends at `to`.
    g->size[2] *= 2;
    g->emission = 0.5f;  // bright through the see-through legs
    g->category = mjCAT_DECOR;
  }
  for (const Marker& m : markers_) {
    if (scene->ngeom >= scene->maxgeom) return;
    mjvGeom* g = scene->geoms + scene->ngeom++;
    const mjtNum size[3] = {m.radius, m.radius, m.radius};
    mjv_initGeom(g, mjGEOM_SPHERE, size, m.position.data(), nullptr, m.rgba.data());
    g->category = mjCAT_DECOR;
  }
}

}  // namespace wbc::viewer
