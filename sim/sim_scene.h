#pragma once
// The MuJoCo scene wbc-sim runs: the model and data, the map from the bus
// joint order (URDF order) to MuJoCo addresses and actuators, the torque
// limits from the actuators' ctrlrange, and the force/torque sensors.

#include <string>
#include <vector>

struct mjModel_;
struct mjData_;

namespace wbc::sim {

// One 6-D force/torque sensor: a MuJoCo <force> sensor "<frame>_force" and a
// <torque> sensor "<frame>_torque" on the same site.
struct ForceTorqueSensor {
  std::string frame;        // sensor frame = the site's name, e.g. "l_leg_ft"
  int site = -1;            // MuJoCo site id
  int force_address = -1;   // index of the 3 force values in sensordata
  int torque_address = -1;  // index of the 3 torque values in sensordata
  // Mass of the MuJoCo body subtree the site is on: the part of the robot
  // distal to the sensor (its weight is not seen by the sensor), kg.
  double distal_mass = 0.0;
};

class SimScene {
 public:
  // Loads the MJCF scene and maps joint_names (the bus order) to it.
  // Requires: the model has a free joint (floating base) as its first joint,
  // every joint of joint_names exists as a 1-DoF joint driven by exactly one
  // joint-transmission actuator with a ctrlrange (ctrllimited) and a nonzero
  // gear, and a keyframe named "home". F/T sensors are every <force> sensor
  // named "<frame>_force" with a <torque> sensor "<frame>_torque" on the
  // same site, in the model's sensor order.
  // Throws std::runtime_error naming the file and what is missing.
  SimScene(const std::string& mjcf_path,
           const std::vector<std::string>& joint_names);
  ~SimScene();
  SimScene(const SimScene&) = delete;
  SimScene& operator=(const SimScene&) = delete;

  const mjModel_* model() const { return model_; }
  mjData_* data() { return data_; }
  const mjData_* data() const { return data_; }
  const std::string& mjcf_path() const { return mjcf_path_; }

  int num_joints() const { return static_cast<int>(joint_names_.size()); }
  const std::vector<std::string>& joint_names() const { return joint_names_; }
  // Joint torque limits from the actuators' ctrlrange times gear, N m (n x 1).
  const std::vector<double>& tau_min() const { return tau_min_; }
  const std::vector<double>& tau_max() const { return tau_max_; }
  // Joint positions of the "home" keyframe, bus order, rad (n x 1).
  const std::vector<double>& home_q() const { return home_q_; }
  const std::vector<ForceTorqueSensor>& force_torque_sensors() const {
    return sensors_;
  }
  // Physics timestep (mjOption.timestep), s. SetTimestep changes it (> 0).
  double timestep_s() const;
  void SetTimestep(double dt_s);
  // Simulated time, integer microseconds (rounded from mjData.time).
  long long time_us() const;
  // Total mass of the model's bodies, kg.
  double total_mass() const;

  // Resets mjData to the "home" keyframe and runs mj_forward.
  void ResetToHome();

  // Joint positions (rad) and velocities (rad/s) in bus order: q, qd (n x 1).
  // No allocation.
  void ReadJointState(double* q, double* qd) const noexcept;
  // Applied joint torques in bus order (n x 1): gear * actuator_force of the
  // last step, N m. No allocation.
  void ReadAppliedTorque(double* tau) const noexcept;
  // Sets the actuator controls so that the joint torques are tau (n x 1, bus
  // order, N m; already saturated by the caller). No allocation.
  void SetJointTorque(const double* tau) noexcept;
  // One physics step (mj_step) of timestep_s().
  void Step() noexcept;
  // The same step in two halves (MuJoCo's mj_step1 / mj_step2, Euler
  // integrator): PrepareStep computes everything that depends on q and qd
  // only (kinematics, inertia, collision, constraint rows, velocity terms),
  // FinishStep the rest (actuation from the torques set in between,
  // accelerations, the contact solve) and integrates. PrepareStep then
  // FinishStep is the same step as Step, bit for bit; the torques may be set
  // before or between the halves.
  void PrepareStep() noexcept;
  void FinishStep() noexcept;

  int qpos_address(int joint) const { return qpos_address_[joint]; }
  int dof_address(int joint) const { return dof_address_[joint]; }
  int actuator(int joint) const { return actuator_[joint]; }

 private:
  std::string mjcf_path_;
  mjModel_* model_ = nullptr;
  mjData_* data_ = nullptr;
  int home_key_ = -1;
  std::vector<std::string> joint_names_;
  std::vector<int> qpos_address_, dof_address_, actuator_;
  std::vector<double> gear_, tau_min_, tau_max_, home_q_;
  std::vector<ForceTorqueSensor> sensors_;
};

}  // namespace wbc::sim
