#include "sim/sim_options.h"

#include "model/command_line.h"
#include "model/data_path.h"

#include <cmath>
#include <cstdlib>


namespace wbc::sim {
namespace {

double ParseNumber(const std::string& option, const std::string& text, double min,
                   bool min_inclusive) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw UsageError(option + ": expected a number, got '" + text + "'");
  if (min_inclusive ? value < min : value <= min)
    throw UsageError(option + ": expected a number " + (min_inclusive ? ">= " : "> ") +
                     std::to_string(min) + ", got " + text);
  return value;
}

}  // namespace

SimOptions ParseSimOptions(const std::vector<std::string>& args) {
  SimOptions o;
  o.mjcf_path = model::DataPath("mjcf/coman_scene.xml");
  o.urdf_path = model::DataPath("model/coman/coman.urdf");
  int modes = 0;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const model::CommandLineArgument split = model::SplitArgument(args[k]);
    std::string option = split.name;
    const std::string value = split.value;
    const bool has_inline_value = split.has_value;
    const auto next = [&]() -> std::string {
      if (has_inline_value) return value;
      if (k + 1 >= args.size()) throw UsageError(option + ": expects a value");
      return args[++k];
    };
    const auto flag = [&]() {
      if (has_inline_value) throw UsageError(option + ": takes no value");
    };
    if (option == "--help" || option == "-h") {
      flag();
      o.help = true;
    } else if (option == "--realtime") {
      flag();
      o.mode = StepMode::kRealtime;
      ++modes;
    } else if (option == "--fast") {
      flag();
      o.mode = StepMode::kFast;
      ++modes;
    } else if (option == "--lockstep") {
      flag();
      o.mode = StepMode::kLockstep;
      ++modes;
    } else if (option == "--lockstep-ack") {
      flag();
      o.lockstep_ack = true;
    } else if (option == "--mjcf") {
      o.mjcf_path = next();
    } else if (option == "--model") {
      throw UsageError("--model is now --mjcf");
    } else if (option == "--urdf") {
      o.urdf_path = next();
    } else if (option == "--lcm-url") {
      o.lcm_url = next();
    } else if (option == "--channel-prefix") {
      o.channel_prefix = next();
    } else if (option == "--duration") {
      o.duration_s = ParseNumber(option, next(), 0.0, true);
    } else if (option == "--servo-substeps") {
      const double substeps = ParseNumber(option, next(), 1.0, true);
      if (substeps != std::floor(substeps) || substeps > 100)
        throw UsageError(option + ": expected an integer in [1, 100]");
      o.servo_substeps = static_cast<int>(substeps);
    } else if (option == "--lockstep-timeout-ms") {
      o.lockstep_timeout_ms = ParseNumber(option, next(), 0.0, false);
    } else if (option == "--command-expiry-ms") {
      o.command_expiry_ms = ParseNumber(option, next(), 0.0, false);
    } else if (option == "--damp-after-ms") {
      throw UsageError("--damp-after-ms is gone: an expired command holds the last position "
                       "until a command comes or the robot falls (--fall-tilt-deg, "
                       "--fall-height-fraction); only a fall damps");
    } else if (option == "--fall-tilt-deg") {
      const double deg = ParseNumber(option, next(), 0.0, false);
      if (deg > 180.0) throw UsageError(option + ": expected degrees in (0, 180]");
      o.fall.max_tilt_rad = deg * M_PI / 180.0;
    } else if (option == "--fall-height-fraction") {
      o.fall.min_height_fraction = ParseNumber(option, next(), 0.0, true);
      if (o.fall.min_height_fraction >= 1.0)
        throw UsageError(option + ": expected a fraction in [0, 1)");
    } else if (option == "--hold-kp") {
      o.hold_kp_large = ParseNumber(option, next(), 0.0, true);
    } else if (option == "--hold-kd") {
      o.hold_kd_large = ParseNumber(option, next(), 0.0, true);
    } else if (option == "--hold-kp-small") {
      o.hold_kp_small = ParseNumber(option, next(), 0.0, true);
    } else if (option == "--hold-kd-small") {
      o.hold_kd_small = ParseNumber(option, next(), 0.0, true);
    } else {
      throw UsageError("unknown option '" + args[k] + "'");
    }
  }
  if (modes > 1)
    throw UsageError("choose one of --realtime, --fast, --lockstep");
  if (o.lockstep_ack && o.mode != StepMode::kLockstep)
    throw UsageError("--lockstep-ack: only with --lockstep");
  return o;
}

std::string SimUsage() {
  return
      "usage: wbc-sim [options]\n"
      "MuJoCo simulation of COMAN speaking the wbc LCM protocol: publishes\n"
      "<prefix>STATE (wbc.robot_state_t) every step, applies <prefix>COMMAND\n"
      "(wbc.joint_command_t) with a saturated joint PD + feed-forward law.\n"
      "One step = one control period (the MJCF timestep, 1 ms for COMAN).\n"
      "\n"
      "  --mjcf PATH               MJCF scene (default: <data>/mjcf/coman_scene.xml)\n"
      "  --urdf PATH               URDF giving the bus joint order\n"
      "                            (default: <data>/model/coman/coman.urdf)\n"
      "  --realtime                step at the wall-clock rate (default)\n"
      "  --fast                    step as fast as possible\n"
      "  --lockstep                publish state, wait for the command answering it\n"
      "                            (joint_command_t.state_seq), then step\n"
      "  --lockstep-ack            with --lockstep: wait as well for <prefix>STATE_ACK\n"
      "                            (wbc.state_ack_t) naming the state, so a client's\n"
      "                            messages reach wbcd before the next state\n"
      "                            (wbc-scenario's reproducible runs)\n"
      "  --lockstep-timeout-ms MS  wall time to wait per state before stepping on\n"
      "                            the last reference (default 100)\n"
      "  --servo-substeps N        physics substeps per step, the PD law\n"
      "                            recomputed at each (a joint servo at N kHz)\n"
      "                            (default 2)\n"
      "  --command-expiry-ms MS    a command older than this (sim time) is\n"
      "                            replaced by a position hold (default 50)\n"
      "                            for as long as no command comes\n"
      "  --fall-tilt-deg DEG       the robot has fallen when its base tilts more than\n"
      "                            this from upright (default 45) ...\n"
      "  --fall-height-fraction F  ... or sinks below F times its starting height\n"
      "                            (default 0.6); fallen, it is damped (kp = 0) and\n"
      "                            commands are ignored until the sim restarts\n"
      "  --hold-kp, --hold-kd      default gains of joints above 10 N m (300, 5)\n"
      "  --hold-kp-small, --hold-kd-small\n"
      "                            default gains of the other joints (20, 0.5)\n"
      "  --lcm-url URL             (default udpm://239.255.76.67:7667?ttl=0)\n"
      "  --channel-prefix PREFIX   channel name prefix (default WBC_)\n"
      "  --duration SECONDS        simulated time to run; 0 = until SIGINT/SIGTERM\n"
      "                            (default 0)\n"
      "  --help                    this text\n"
      "\n"
      "Exit status: 0 ran for --duration or stopped by SIGINT or SIGTERM, 1 a\n"
      "run-time failure (the LCM URL cannot be opened), 2 bad usage or an\n"
      "unreadable or invalid URDF or MJCF.\n"
      "\n" +
      model::DataDirectoryLine();
}

}  // namespace wbc::sim
