#include "bench/squat_recording.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <stdexcept>

#include "controllers/tasks/cartesian_task.h"
#include "daemon/controller.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "supervisor/command_supervisor.h"
#include "sim/joint_servo.h"
#include "sim/sim_scene.h"
#include "sim/state_builder.h"
#include "wbc/joint_command_t.hpp"
#include "wbc/robot_state_t.hpp"

namespace wbc::bench {
namespace {

constexpr int kDownTick = 1000;
constexpr int kUpTick = 2000;
constexpr double kMoveDuration_s = 1.0;
constexpr double kSquatDepth_m = 0.18;

// A KIND_TRAJECTORY reference that moves `task`'s target by dz_m in world z
// over kMoveDuration_s, keeping its orientation.
wbc::task_reference_t VerticalMove(const controllers::CartesianTask& task, double dz_m) {
  const Eigen::Isometry3d X = task.has_target() ? task.target() : task.pose();
  wbc::task_reference_t r{};
  r.task = task.name();
  r.kind = wbc::task_reference_t::KIND_TRAJECTORY;
  r.duration_s = kMoveDuration_s;
  r.position[0] = X.translation().x();
  r.position[1] = X.translation().y();
  r.position[2] = X.translation().z() + dz_m;
  const Eigen::Quaterniond quat(X.linear());
  r.orientation[0] = quat.w();
  r.orientation[1] = quat.x();
  r.orientation[2] = quat.y();
  r.orientation[3] = quat.z();
  r.active = true;
  r.num_joints = 0;
  return r;
}

}  // namespace

ComanFiles ComanFiles::FromDataDir(const std::string& data_dir) {
  const std::string root = data_dir.empty() ? std::string(".") : data_dir;
  return {root + "/model/coman/coman.urdf", root + "/model/coman/coman.srdf",
          root + "/mjcf/coman.xml", root + "/mjcf/coman_scene.xml"};
}

void CheckInputFiles(const ComanFiles& files, const std::vector<std::string>& stack_paths) {
  const model::RobotModel robot(model::LoadRobotDescription(files.urdf, files.srdf), files.mjcf);
  const sim::SimScene scene(files.scene_mjcf, robot.joint_names());
  for (const auto& path : stack_paths) controllers::LoadStack(path, robot);
}

SquatRecording RecordSquat(const ComanFiles& files, const std::string& stack_path, int num_ticks) {
  if (num_ticks <= 0) throw std::invalid_argument("RecordSquat: num_ticks must be > 0");
  auto robot = std::make_unique<model::RobotModel>(
      model::LoadRobotDescription(files.urdf, files.srdf), files.mjcf);
  controllers::LoadedStack stack = controllers::LoadStack(stack_path, *robot);
  sim::SimScene scene(files.scene_mjcf, robot->joint_names());
  sim::JointServo servo(&scene, sim::kDefaultServoSubsteps);
  daemon::Controller controller(std::move(robot), std::move(stack));
  scene.ResetToHome();

  wbc::robot_state_t msg{};
  sim::InitRobotState(scene, &msg);
  daemon::MeasuredState state;
  state.Resize(controller.robot());
  wbc::joint_command_t command{};
  wbc::controller_status_t status{};
  const int n = scene.num_joints();
  supervisor::JointReference joint_ref;
  joint_ref.Resize(n);

  SquatRecording rec;
  rec.states.reserve(num_ticks);
  rec.min_base_z_m = 1e9;
  for (int k = 0; k < num_ticks; ++k) {
    sim::FillRobotState(scene, k, &msg);
    const std::string error = daemon::DecodeState(msg, controller.robot(), state);
    if (!error.empty())
      throw std::runtime_error("squat recording, tick " + std::to_string(k) + ": " + error);
    const double t = state.utime * 1e-6;
    if (k == kDownTick || k == kUpTick) {
      for (const char* name : {"left_wrist", "right_wrist"}) {
        auto* task = controller.stack().task<controllers::CartesianTask>(name);
        if (task == nullptr) {
          throw std::runtime_error(
              std::string("squat recording: the stack has no Cartesian task '") + name +
              "' (use the squat stack, controllers/config/coman_squat.yaml)");
        }
        TimedReference timed{k, t,
                             VerticalMove(*task, k == kDownTick ? -kSquatDepth_m : kSquatDepth_m)};
        const std::string refused = controller.ApplyReference(timed.reference, t);
        if (!refused.empty())
          throw std::runtime_error("squat recording: reference refused: " + refused);
        rec.references.push_back(timed);
      }
    }
    rec.states.push_back(state);
    controller.Tick(state, command, status);
    if (command.mode != wbc::joint_command_t::MODE_TRACK) rec.hold_ticks.push_back(k);
    supervisor::CopyCommandToReference(command, &joint_ref);
    servo.Advance(joint_ref);
    rec.min_base_z_m = std::min(rec.min_base_z_m, msg.base_position[2]);
  }
  return rec;
}

}  // namespace wbc::bench
