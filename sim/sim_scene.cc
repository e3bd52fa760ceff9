#include "sim/sim_scene.h"

#include <cmath>
#include <stdexcept>

#include <mujoco/mujoco.h>

namespace wbc::sim {
namespace {

std::string Name(const mjModel* m, int adr) {
  return adr >= 0 ? std::string(m->names + adr) : std::string();
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

SimScene::SimScene(const std::string& mjcf_path,
                   const std::vector<std::string>& joint_names)
    : mjcf_path_(mjcf_path), joint_names_(joint_names) {
  char error[1000] = "";
  model_ = mj_loadXML(mjcf_path.c_str(), nullptr, error, sizeof(error));
  if (model_ == nullptr)
    throw std::runtime_error(mjcf_path + ": MuJoCo cannot load it: " + error +
                             " (pass the scene with --mjcf PATH)");
  const auto fail = [&](const std::string& what) {
    mj_deleteModel(model_);
    model_ = nullptr;
    throw std::runtime_error(mjcf_path + ": " + what);
  };
  if (model_->njnt < 1 || model_->jnt_type[0] != mjJNT_FREE)
    fail("the first joint must be the floating base's free joint");
  home_key_ = mj_name2id(model_, mjOBJ_KEY, "home");
  if (home_key_ < 0) fail("no keyframe named 'home'; add <key name=\"home\">");

  const int n = static_cast<int>(joint_names.size());
  qpos_address_.resize(n);
  dof_address_.resize(n);
  actuator_.assign(n, -1);
  gear_.resize(n);
  tau_min_.resize(n);
  tau_max_.resize(n);
  home_q_.resize(n);
  for (int i = 0; i < n; ++i) {
    const std::string& name = joint_names[i];
    const int j = mj_name2id(model_, mjOBJ_JOINT, name.c_str());
    if (j < 0) fail("joint '" + name + "' of the URDF is not in the scene");
    if (model_->jnt_type[j] != mjJNT_HINGE && model_->jnt_type[j] != mjJNT_SLIDE)
      fail("joint '" + name + "' must be a hinge or slide joint");
    qpos_address_[i] = model_->jnt_qposadr[j];
    dof_address_[i] = model_->jnt_dofadr[j];
    for (int a = 0; a < model_->nu; ++a) {
      if (model_->actuator_trntype[a] != mjTRN_JOINT ||
          model_->actuator_trnid[2 * a] != j)
        continue;
      if (actuator_[i] >= 0)
        fail("joint '" + name + "' is driven by two actuators ('" +
             Name(model_, model_->name_actuatoradr[actuator_[i]]) + "', '" +
             Name(model_, model_->name_actuatoradr[a]) + "'); keep one motor");
      actuator_[i] = a;
    }
    const int a = actuator_[i];
    if (a < 0) fail("joint '" + name + "' has no actuator; add a <motor joint=\"" +
                    name + "\" ctrlrange=\"-effort effort\">");
    if (!model_->actuator_ctrllimited[a])
      fail("actuator of joint '" + name + "' has no ctrlrange; the torque "
           "limits come from it");
    gear_[i] = model_->actuator_gear[6 * a];
    if (gear_[i] == 0.0) fail("actuator of joint '" + name + "' has gear 0");
    const double lo = model_->actuator_ctrlrange[2 * a] * gear_[i];
    const double hi = model_->actuator_ctrlrange[2 * a + 1] * gear_[i];
    tau_min_[i] = std::min(lo, hi);
    tau_max_[i] = std::max(lo, hi);
    home_q_[i] = model_->key_qpos[home_key_ * model_->nq + qpos_address_[i]];
  }

  for (int s = 0; s < model_->nsensor; ++s) {
    if (model_->sensor_type[s] != mjSENS_FORCE) continue;
    const std::string name = Name(model_, model_->name_sensoradr[s]);
    if (!EndsWith(name, "_force")) continue;
    ForceTorqueSensor sensor;
    sensor.frame = name.substr(0, name.size() - 6);
    const int t = mj_name2id(model_, mjOBJ_SENSOR, (sensor.frame + "_torque").c_str());
    if (t < 0 || model_->sensor_type[t] != mjSENS_TORQUE ||
        model_->sensor_objid[t] != model_->sensor_objid[s])
      fail("force sensor '" + name + "' needs a <torque name=\"" + sensor.frame +
           "_torque\"> on the same site");
    sensor.site = model_->sensor_objid[s];
    sensor.force_address = model_->sensor_adr[s];
    sensor.torque_address = model_->sensor_adr[t];
    sensor.distal_mass = model_->body_subtreemass[model_->site_bodyid[sensor.site]];
    sensors_.push_back(sensor);
  }

  data_ = mj_makeData(model_);
  if (data_ == nullptr) fail("mj_makeData failed (out of memory)");
  ResetToHome();
}

SimScene::~SimScene() {
  if (data_ != nullptr) mj_deleteData(data_);
  if (model_ != nullptr) mj_deleteModel(model_);
}

double SimScene::timestep_s() const { return model_->opt.timestep; }

void SimScene::SetTimestep(double dt_s) {
  if (!(dt_s > 0.0)) throw std::invalid_argument("timestep must be > 0 s");
  model_->opt.timestep = dt_s;
}

long long SimScene::time_us() const { return std::llround(data_->time * 1e6); }

double SimScene::total_mass() const { return mj_getTotalmass(model_); }

void SimScene::ResetToHome() {
  mj_resetDataKeyframe(model_, data_, home_key_);
  mj_forward(model_, data_);
}

void SimScene::ReadJointState(double* q, double* qd) const noexcept {
  for (int i = 0; i < num_joints(); ++i) {
    q[i] = data_->qpos[qpos_address_[i]];
    qd[i] = data_->qvel[dof_address_[i]];
  }
}

void SimScene::ReadAppliedTorque(double* tau) const noexcept {
  for (int i = 0; i < num_joints(); ++i)
    tau[i] = gear_[i] * data_->actuator_force[actuator_[i]];
}

void SimScene::SetJointTorque(const double* tau) noexcept {
  for (int i = 0; i < num_joints(); ++i) data_->ctrl[actuator_[i]] = tau[i] / gear_[i];
}

void SimScene::Step() noexcept { mj_step(model_, data_); }

void SimScene::PrepareStep() noexcept { mj_step1(model_, data_); }

void SimScene::FinishStep() noexcept { mj_step2(model_, data_); }

}  // namespace wbc::sim
