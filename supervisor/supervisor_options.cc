#include "supervisor/supervisor_options.h"

#include <cmath>

namespace wbc::supervisor {
namespace {

// The large/small rule of SupervisorOptions' default gains.
std::vector<double> DefaultGains(const model::RobotDescription& robot, double large, double small) {
  std::vector<double> gains;
  for (const auto& joint : robot.joints) gains.push_back(joint.limits.effort > 10.0 ? large : small);
  return gains;
}

}  // namespace

bool ParseSupervisorOption(model::ArgumentCursor& args, SupervisorOptions* o) {
  const std::string& option = args.name();
  if (option == "--command-expiry-ms") {
    o->command_expiry_ms = args.Number(0.0, false);
  } else if (option == "--damp-after-ms") {
    throw model::UsageError(
        "--damp-after-ms is gone: an expired command holds the last position until a command "
        "comes or the robot falls (--fall-tilt-deg, --fall-height-fraction); only a fall damps");
  } else if (option == "--fall-tilt-deg") {
    const double deg = args.Number(0.0, false);
    if (deg > 180.0) throw model::UsageError(option + ": expected degrees in (0, 180]");
    o->fall.max_tilt_rad = deg * M_PI / 180.0;
  } else if (option == "--fall-height-fraction") {
    o->fall.min_height_fraction = args.Number(0.0, true);
    if (o->fall.min_height_fraction >= 1.0)
      throw model::UsageError(option + ": expected a fraction in [0, 1)");
  } else if (option == "--hold-kp") {
    o->hold_kp_large = args.Number(0.0, true);
  } else if (option == "--hold-kd") {
    o->hold_kd_large = args.Number(0.0, true);
  } else if (option == "--hold-kp-small") {
    o->hold_kp_small = args.Number(0.0, true);
  } else if (option == "--hold-kd-small") {
    o->hold_kd_small = args.Number(0.0, true);
  } else if (option == "--kp-max") {
    o->kp_max = args.Number(0.0, true);
  } else if (option == "--kd-max") {
    o->kd_max = args.Number(0.0, true);
  } else if (option == "--tau-ff-fraction") {
    o->tau_ff_fraction = args.Number(0.0, true);
  } else if (option == "--torque-limit") {
    const std::string text = args.Value();
    const auto eq = text.find('=');
    char* end = nullptr;
    const double nm = eq == std::string::npos ? NAN : std::strtod(text.c_str() + eq + 1, &end);
    if (eq == 0 || !(nm > 0.0) || !std::isfinite(nm) || *end != '\0')
      throw model::UsageError(option + ": expected JOINT=NM with NM > 0, got '" + text + "'");
    o->torque_limits.emplace_back(text.substr(0, eq), nm);
  } else if (option == "--key") {
    try {
      o->key = LoadCommandKey(args.Value());
    } catch (const model::UsageError&) {
      throw;  // no value
    } catch (const std::invalid_argument& e) {
      throw model::UsageError(option + ": " + e.what());
    }
  } else {
    return false;
  }
  return true;
}

std::string SupervisorOptionsUsage() {
  return
      "  --command-expiry-ms MS    a command older than this (robot time) is\n"
      "                            replaced by a position hold (default 50)\n"
      "                            for as long as no command comes\n"
      "  --fall-tilt-deg DEG       the robot has fallen when its base tilts more than\n"
      "                            this from upright (default 45) ...\n"
      "  --fall-height-fraction F  ... or sinks below F times its starting height\n"
      "                            (default 0.6); fallen, it is damped (kp = 0) and\n"
      "                            commands are ignored until the process restarts\n"
      "  --hold-kp, --hold-kd      default gains of joints above 10 N m (300, 5)\n"
      "  --hold-kp-small, --hold-kd-small\n"
      "                            default gains of the other joints (20, 0.5)\n"
      "  --kp-max, --kd-max        bounds on every command's gains, clamped and\n"
      "                            counted (default 5000, 100)\n"
      "  --tau-ff-fraction F       bound on |tau_ff| as a fraction of the joint's\n"
      "                            effort limit (default 1)\n"
      "  --torque-limit JOINT=NM   bound on the applied torque of JOINT (default its\n"
      "                            URDF effort limit); repeatable\n"
      "  --key FILE                take only commands signed with this key (32\n"
      "                            bytes, raw or hex, mode 600: make one with\n"
      "                            " + std::string(kMakeKeyHint) + ")\n"
      "                            and give wbcd the same --key; without it any\n"
      "                            process that reaches the bus may command\n";
}

SupervisorConfig MakeSupervisorConfig(const SupervisorOptions& options,
                                      const model::RobotDescription& robot,
                                      std::vector<double> home_q, double dt_s) {
  SupervisorConfig config;
  config.expiry_us = std::llround(options.command_expiry_ms * 1000.0);
  config.home_q = std::move(home_q);
  config.default_kp = DefaultGains(robot, options.hold_kp_large, options.hold_kp_small);
  config.default_kd = DefaultGains(robot, options.hold_kd_large, options.hold_kd_small);
  for (const auto& joint : robot.joints) {
    config.q_min.push_back(joint.limits.lower);
    config.q_max.push_back(joint.limits.upper);
    config.v_max.push_back(joint.limits.velocity);
    config.kp_max.push_back(options.kp_max);
    config.kd_max.push_back(options.kd_max);
    config.tau_ff_max.push_back(options.tau_ff_fraction * joint.limits.effort);
    config.tau_limit.push_back(joint.limits.effort);
  }
  for (const auto& [name, nm] : options.torque_limits) {
    std::size_t j = 0;
    while (j < robot.joints.size() && robot.joints[j].name != name) ++j;
    if (j == robot.joints.size())
      throw model::UsageError("--torque-limit: no joint '" + name + "' in the URDF");
    config.tau_limit[j] = nm;
  }
  config.dt_s = dt_s;
  config.command_key = options.key;
  return config;
}

}  // namespace wbc::supervisor
