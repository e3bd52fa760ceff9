#include "bridge/emulator/emulator_options.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/command_line.h"
#include "model/data_path.h"

namespace wbc::bridge::emulator {
namespace {

constexpr double kAnything = -std::numeric_limits<double>::infinity();

// The options that set one number: name, where it goes, its least value.
struct NumberOption {
  const char* name;
  double* value;
  double min;
};

std::vector<NumberOption> NumberOptions(EmulatorOptions* o) {
  SensorNoise& n = o->noise;
  return {
      {"--duration", &o->duration_s, 0.0},
      {"--target-timeout-ms", &o->target_timeout_ms, 1e-3},
      {"--stand-s", &o->stand_s, 0.0},
      {"--encoder-noise", &n.encoder.std, 0.0},
      {"--encoder-bias", &n.encoder.bias, kAnything},
      {"--velocity-noise", &n.joint_velocity.std, 0.0},
      {"--velocity-bias", &n.joint_velocity.bias, kAnything},
      {"--torque-noise", &n.joint_torque.std, 0.0},
      {"--torque-bias", &n.joint_torque.bias, kAnything},
      {"--ft-force-noise", &n.ft_force.std, 0.0},
      {"--ft-force-bias", &n.ft_force.bias, kAnything},
      {"--ft-torque-noise", &n.ft_torque.std, 0.0},
      {"--ft-torque-bias", &n.ft_torque.bias, kAnything},
      {"--orientation-noise", &n.imu_orientation.std, 0.0},
      {"--orientation-bias", &n.imu_orientation.bias, kAnything},
      {"--gyro-noise", &n.imu_gyro.std, 0.0},
      {"--gyro-bias", &n.imu_gyro.bias, kAnything},
      {"--accel-noise", &n.imu_accelerometer.std, 0.0},
      {"--accel-bias", &n.imu_accelerometer.bias, kAnything},
      {"--latency-ms", &o->link.latency_ms, 0.0},
      {"--jitter-ms", &o->link.jitter_ms, 0.0},
      {"--loss", &o->link.loss, 0.0},
  };
}

// A whole number in [min, max], the cursor's current option's value.
int64_t Integer(model::ArgumentCursor& a, double min, double max) {
  const double value = a.Number(min, true);
  if (value != std::floor(value) || value > max)
    throw model::UsageError(a.name() + ": expected an integer in [" + std::to_string(min) + ", " +
                            std::to_string(max) + "]");
  return static_cast<int64_t>(value);
}

}  // namespace

EmulatorOptions ParseEmulatorOptions(const std::vector<std::string>& args) {
  EmulatorOptions o;
  o.mjcf_path = model::DataPath("mjcf/coman_scene.xml");
  o.urdf_path = model::DataPath("model/coman/coman.urdf");
  const std::vector<NumberOption> numbers = NumberOptions(&o);
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& option = a.name();
    bool matched = false;
    for (const NumberOption& number : numbers) {
      if (option != number.name) continue;
      *number.value = a.Number(number.min, true);
      matched = true;
    }
    if (matched) continue;
    if (option == "--help" || option == "-h") {
      a.NoValue();
      o.help = true;
    } else if (option == "--ideal") {
      a.NoValue();
      o.noise = SensorNoise::Ideal();
      o.link = LinkImpairment{0.0, 0.0, 0.0};
    } else if (option == "--mjcf") {
      o.mjcf_path = a.Value();
    } else if (option == "--urdf") {
      o.urdf_path = a.Value();
    } else if (option == "--imu-frame") {
      o.imu_frame = a.Value();
    } else if (option == "--listen") {
      o.listen = a.Value();
    } else if (option == "--bridge") {
      o.bridge = a.Value();
    } else if (option == "--truth") {
      o.truth_path = a.Value();
    } else if (option == "--servo-substeps") {
      o.servo_substeps = static_cast<int>(Integer(a, 1, 100));
    } else if (option == "--seed") {
      o.seed = static_cast<uint64_t>(Integer(a, 0, 9007199254740992.0));
    } else if (option == "--encoder-bits") {
      const int64_t bits = Integer(a, 0, 32);
      o.noise.encoder_step_rad = bits == 0 ? 0.0 : 2.0 * M_PI / std::ldexp(1.0, static_cast<int>(bits));
    } else {
      a.Unknown();
    }
  }
  if (o.link.loss > 1.0) throw model::UsageError("--loss: expected a fraction in [0, 1]");
  return o;
}

std::string EmulatorUsage() {
  return
      "usage: wbc-robot-emulator [options]\n"
      "The robot's end of the wbc robot link (bridge/PROTOCOL.md) for wbc-hwbridge's\n"
      "udp driver: COMAN in MuJoCo, paced in real time at the model's timestep (1 ms).\n"
      "Each period it applies the newest valid targets packet to its joint servos,\n"
      "steps, and sends one sensors packet with what COMAN's hardware measures:\n"
      "encoders, joint velocities and torques, the F/T sensors and the IMU (no base\n"
      "pose), each with noise and bias, over a link with latency, jitter and loss.\n"
      "Before the first targets it holds the home keyframe (300 N m/rad, 5 N m s/rad\n"
      "on joints above 10 N m, 20 and 0.5 on the others); after --target-timeout-ms\n"
      "without valid targets it holds the last q_ref (qd_ref 0, tau_ff 0, last gains).\n"
      "\n"
      "  --mjcf PATH               MJCF scene (default: <data>/mjcf/coman_scene.xml)\n"
      "  --urdf PATH               URDF giving the joint order\n"
      "                            (default: <data>/model/coman/coman.urdf)\n"
      "  --imu-frame SITE          the IMU's site: sensors SITE_quat, SITE_gyro,\n"
      "                            SITE_accelerometer (default imu_link)\n"
      "  --listen HOST:PORT        where the targets arrive (default 127.0.0.1:7800)\n"
      "  --bridge HOST:PORT        where the sensors go (default 127.0.0.1:7801)\n"
      "  --duration SECONDS        robot time to run; 0 = until SIGINT/SIGTERM (default 0)\n"
      "  --servo-substeps N        PD updates per period (default 2: a 2 kHz servo)\n"
      "  --target-timeout-ms MS    robot-side watchdog (default 100)\n"
      "  --stand-s S               robot seconds standing under the home hold, not in\n"
      "                            real time, before the link opens (default 1)\n"
      "  --truth FILE              write the ground truth per period as CSV:\n"
      "                            time_us, base x y z, base quaternion w x y z,\n"
      "                            base linear velocity x y z (world)\n"
      "Sensors (noise: standard deviation; bias: a constant added; per axis):\n"
      "  --encoder-bits B          encoder resolution, bits per turn; 0 = none (default 16)\n"
      "  --encoder-noise, --encoder-bias RAD             (default 0, 0)\n"
      "  --velocity-noise, --velocity-bias RAD/S         (default 0.01, 0)\n"
      "  --torque-noise, --torque-bias NM                (default 0.2, 0)\n"
      "  --ft-force-noise, --ft-force-bias N             (default 1, 0)\n"
      "  --ft-torque-noise, --ft-torque-bias NM          (default 0.05, 0)\n"
      "  --orientation-noise, --orientation-bias RAD     IMU orientation, as a rotation\n"
      "                            in the IMU frame (default 0.002, 0)\n"
      "  --gyro-noise, --gyro-bias RAD/S                 (default 0.005, 0)\n"
      "  --accel-noise, --accel-bias M/S^2               (default 0.05, 0)\n"
      "Link (each direction, drawn independently):\n"
      "  --latency-ms MS           mean one-way delay (default 0.5)\n"
      "  --jitter-ms MS            its standard deviation; never reorders (default 0.2)\n"
      "  --loss FRACTION           datagrams lost, in [0, 1] (default 0)\n"
      "  --seed N                  of every noise and loss draw (default 1)\n"
      "  --ideal                   every noise, bias, quantisation, latency, jitter and\n"
      "                            loss 0 (options after it still apply)\n"
      "  --help                    this text\n"
      "\n"
      "On exit a summary line on stdout: robot time, periods, targets accepted and\n"
      "rejected (per reason), sensors sent and lost, watchdog holds.\n"
      "Exit status: 0 ran for --duration or stopped by SIGINT or SIGTERM, 1 a\n"
      "run-time failure (an address cannot be bound, the truth file cannot be\n"
      "written), 2 bad usage or an unreadable or invalid URDF or MJCF.\n"
      "\n" +
      model::DataDirectoryLine();
}

}  // namespace wbc::bridge::emulator
