// wbc-model-info: a one-screen summary of the robot model and its dynamics,
// and a short stand in the simulator under joint PD to show it is sound.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include <Eigen/Eigenvalues>
#include <mujoco/mujoco.h>

#include "model/command_line.h"
#include "model/data_path.h"
#include "model/robot_model.h"
#include "model/servo_model.h"

namespace {

constexpr const char* kUsage = R"(usage: wbc-model-info [--urdf PATH] [--srdf PATH] [--mjcf PATH] [--duration S]

Loads the robot (default: the project's COMAN), prints its joints, mass,
frames and dynamics at the `home` keyframe, then stands it in the scene for
S seconds (default 3) under joint PD and reports how far the waist drifted.

options:
  --urdf PATH      robot (default: <data>/model/coman/coman.urdf)
  --srdf PATH      its semantic description (default: <data>/model/coman/coman.srdf)
  --mjcf PATH      MJCF scene with a floor and a `home` keyframe
                   (default: <data>/mjcf/coman_scene.xml)
  --duration S     simulated seconds to stand (default 3)
  --help           this text

Exit status: 0 the model loaded and stood, 1 a run-time failure, 2 bad usage
or an unreadable or invalid URDF, SRDF or MJCF.

)";

std::string Usage() { return kUsage + wbc::model::DataDirectoryLine(); }

// The --duration value: a finite number of seconds >= 0, else -1.
double ParseSeconds(const char* text) {
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(value) || value < 0) return -1.0;
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf = wbc::model::DataPath("model/coman/coman.urdf");
  std::string srdf = wbc::model::DataPath("model/coman/coman.srdf");
  std::string mjcf = wbc::model::DataPath("mjcf/coman_scene.xml");
  double stand_s = 3.0;
  // Options take their value as the next argument or after '=' (--duration=1).
  for (int i = 1; i < argc; ++i) {
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
    std::string arg = split.name;
    std::string value = split.value;
    const bool has_inline_value = split.has_value;
    if (arg == "--help" || arg == "-h") {
      if (has_inline_value) {
        std::cerr << "wbc-model-info: " << arg << " takes no value\n" << Usage();
        return 2;
      }
      std::cout << Usage();
      return 0;
    }
    if (arg == "--scene" || arg == "--stand-s") {
      std::cerr << "wbc-model-info: " << arg << " is now "
                << (arg == "--scene" ? "--mjcf" : "--duration") << "\n";
      return 2;
    }
    if (arg != "--urdf" && arg != "--srdf" && arg != "--mjcf" && arg != "--duration") {
      std::cerr << "wbc-model-info: unknown option " << arg << "\n" << Usage();
      return 2;
    }
    if (!has_inline_value) {
      if (i + 1 >= argc) {
        std::cerr << "wbc-model-info: " << arg << " needs a value\n" << Usage();
        return 2;
      }
      value = argv[++i];
    }
    if (arg == "--urdf") {
      urdf = value;
    } else if (arg == "--srdf") {
      srdf = value;
    } else if (arg == "--mjcf") {
      mjcf = value;
    } else {
      stand_s = ParseSeconds(value.c_str());
      if (stand_s < 0) {
        std::cerr << "wbc-model-info: --duration: expected seconds >= 0, got '" << value << "'\n"
                  << Usage();
        return 2;
      }
    }
  }
  std::unique_ptr<wbc::model::RobotModel> loaded;
  Eigen::VectorXd home;
  try {
    loaded = std::make_unique<wbc::model::RobotModel>(
        wbc::model::LoadRobotDescription(urdf, srdf), mjcf);
    home = loaded->Keyframe("home");
  } catch (const std::exception& e) {
    std::cerr << "wbc-model-info: " << e.what() << "\n";
    return 2;
  }
  try {
    wbc::model::RobotModel& robot = *loaded;
    const auto& d = robot.description();
    std::printf("robot %s: %d actuated joints, nq %d, nv %d, mass %.3f kg, base '%s'\n",
                d.name.c_str(), robot.num_joints(), robot.nq(), robot.nv(), robot.total_mass(),
                d.root_link.c_str());
    std::printf("%-14s %8s %8s %6s %6s\n", "joint", "lower", "upper", "Nm", "rad/s");
    for (const auto& j : d.joints) {
      std::printf("%-14s %8.3f %8.3f %6.1f %6.1f\n", j.name.c_str(), j.limits.lower,
                  j.limits.upper, j.limits.effort, j.limits.velocity);
    }
    robot.Update(home, Eigen::VectorXd::Zero(robot.nv()));
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(robot.mass_matrix());
    const Eigen::Vector3d com = robot.CenterOfMass();
    std::printf("at home: waist z %.4f m, CoM (%.4f, %.4f, %.4f) m, M eigenvalues [%.2e, %.2e]\n",
                home[2], com.x(), com.y(), com.z(), eig.eigenvalues().minCoeff(),
                eig.eigenvalues().maxCoeff());

    // Stand: PD to home with the default servo gains (model/servo_model.h),
    // clamped at the limit.
    const wbc::model::ServoModel gains = wbc::model::DefaultServoModel(robot);
    const mjModel* m = robot.mj_model();
    mjData* data = mj_makeData(m);
    mj_resetDataKeyframe(m, data, mj_name2id(m, mjOBJ_KEY, "home"));
    mj_forward(m, data);
    const Eigen::Vector3d waist0(data->qpos[0], data->qpos[1], data->qpos[2]);
    const int steps = static_cast<int>(stand_s / m->opt.timestep);
    double peak_tau = 0.0;
    for (int s = 0; s < steps; ++s) {
      for (int a = 0; a < m->nu; ++a) {
        const int jnt = m->actuator_trnid[2 * a];
        const int qa = m->jnt_qposadr[jnt], va = m->jnt_dofadr[jnt];
        const double effort = m->actuator_ctrlrange[2 * a + 1];
        int j = 0;
        while (j < robot.num_joints() && robot.qpos_address(j) != qa) ++j;
        if (j == robot.num_joints()) continue;  // an actuator on no URDF joint
        const double tau = gains.kp[j] * (home[qa] - data->qpos[qa]) - gains.kd[j] * data->qvel[va];
        data->ctrl[a] = std::clamp(tau, -effort, effort);
        if (s > steps / 2) peak_tau = std::max(peak_tau, std::abs(data->actuator_force[a]));
      }
      mj_step(m, data);
    }
    const Eigen::Vector3d waist1(data->qpos[0], data->qpos[1], data->qpos[2]);
    std::printf("stood %.1f s under joint PD: waist drift %.2f mm, %d contacts, peak |tau| %.2f Nm\n",
                stand_s, 1e3 * (waist1 - waist0).norm(), data->ncon, peak_tau);
    std::printf("standing torques (Nm):");
    for (int a = 0; a < m->nu; ++a) {
      if (std::abs(data->actuator_force[a]) > 0.5) {
        std::printf(" %s %.2f", mj_id2name(m, mjOBJ_ACTUATOR, a), data->actuator_force[a]);
      }
    }
    std::printf("\n");
    mj_deleteData(data);
  } catch (const std::exception& e) {
    std::cerr << "wbc-model-info: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
