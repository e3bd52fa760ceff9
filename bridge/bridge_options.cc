#include "bridge/bridge_options.h"

#include "bridge/driver_registry.h"
#include "model/data_path.h"
#include "model/join.h"

namespace wbc::bridge {

BridgeOptions ParseBridgeOptions(const std::vector<std::string>& args) {
  BridgeOptions o;
  o.urdf_path = model::DataPath("model/coman/coman.urdf");
  o.srdf_path = model::DataPath("model/coman/coman.srdf");
  o.mjcf_path = model::DataPath("mjcf/coman.xml");
  bool feet_given = false;
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& option = a.name();
    if (supervisor::ParseSupervisorOption(a, &o.supervisor)) continue;
    if (option == "--help" || option == "-h") {
      a.NoValue();
      o.help = true;
    } else if (option == "--driver") {
      o.driver = a.Value();
    } else if (option == "--listen") {
      o.listen_address = a.Value();
    } else if (option == "--robot") {
      o.robot_address = a.Value();
    } else if (option == "--urdf") {
      o.urdf_path = a.Value();
    } else if (option == "--srdf") {
      o.srdf_path = a.Value();
    } else if (option == "--mjcf") {
      o.mjcf_path = a.Value();
    } else if (option == "--imu-frame") {
      o.imu_frame = a.Value();
    } else if (option == "--period-ms") {
      o.period_ms = a.Number(0.0, false);
    } else if (option == "--foot") {
      const std::string text = a.Value();
      const auto eq = text.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw model::UsageError("--foot: expected SOLE_FRAME=FT_FRAME, got '" + text + "'");
      if (!feet_given) o.estimator.feet.clear();
      feet_given = true;
      o.estimator.feet.push_back({text.substr(0, eq), text.substr(eq + 1)});
    } else if (option == "--contact-force-n") {
      o.estimator.contact_force_N = a.Number(0.0, false);
    } else if (option == "--orientation-filter-s") {
      o.estimator.orientation_time_constant_s = a.Number(0.0, true);
    } else if (option == "--velocity-filter-s") {
      o.estimator.velocity_time_constant_s = a.Number(0.0, true);
    } else if (option == "--command-wait-ms") {
      o.command_wait_ms = a.Number(0.0, false);
    } else if (option == "--link-timeout-ms") {
      o.link_timeout_ms = a.Number(0.0, false);
    } else if (option == "--lcm-url") {
      o.lcm_url = a.Value();
    } else if (option == "--channel-prefix") {
      o.channel_prefix = a.Value();
    } else if (option == "--session") {
      o.session = a.Id();
    } else if (option == "--duration") {
      o.duration_s = a.Number(0.0, true);
    } else {
      a.Unknown();
    }
  }
  const auto& names = DriverNames();
  if (std::find(names.begin(), names.end(), o.driver) == names.end())
    throw model::UsageError("--driver: unknown driver '" + o.driver + "'; known: " +
                            model::Join(names, ", "));
  return o;
}

std::string BridgeUsage() {
  return
      "usage: wbc-hwbridge [options]\n"
      "The robot's side of the wbc LCM protocol for a real robot, in place of\n"
      "wbc-sim: reads the robot's sensors through a driver, estimates the base\n"
      "pose (IMU orientation, standing feet), publishes <prefix>STATE\n"
      "(wbc.robot_state_t) once per sensor frame, and sends the robot the joint\n"
      "targets of <prefix>COMMAND (wbc.joint_command_t) through the safety\n"
      "supervisor: start guard, one owner, expiry -> hold, clamps, falls and\n"
      "e-stops (<prefix>ESTOP) -> damp. Reports on <prefix>SUPERVISOR\n"
      "(wbc.supervisor_status_t) and <prefix>BRIDGE (wbc.bridge_status_t).\n"
      "See bridge/README.md.\n"
      "\n"
      "  --driver NAME             the robot's driver: " + model::Join(DriverNames(), ", ") +
      " (default udp)\n"
      "  --listen HOST:PORT        udp: where the robot's sensor packets arrive\n"
      "                            (default 127.0.0.1:7801)\n"
      "  --robot HOST:PORT         udp: where the joint targets go (default\n"
      "                            127.0.0.1:7800)\n"
      "  --urdf, --srdf, --mjcf PATH\n"
      "                            the robot's model: joint order, F/T frames (the\n"
      "                            SRDF's force_torque_sensors), the estimator's\n"
      "                            kinematics (default <data>/model/coman/coman.urdf,\n"
      "                            .srdf, <data>/mjcf/coman.xml)\n"
      "  --imu-frame FRAME         the IMU's frame (default imu_link)\n"
      "  --period-ms MS            the robot's period (default 1)\n"
      "  --foot SOLE=FT            a foot of the base estimator: its sole frame and\n"
      "                            the F/T sensor that carries it; repeatable\n"
      "                            (default l_sole=l_leg_ft, r_sole=r_leg_ft)\n"
      "  --contact-force-n N       a foot stands above this force (default 50)\n"
      "  --orientation-filter-s S  the base orientation follows the IMU's with this\n"
      "                            time constant, the gyro in between (default 0.1)\n"
      "  --velocity-filter-s S     the base velocity's low-pass (default 0.02)\n"
      "  --command-wait-ms MS      after a state, how long to wait for the command\n"
      "                            answering it before sending the supervisor's\n"
      "                            reference as it is (default 0.8)\n"
      "  --link-timeout-ms MS      no sensor frame for this long: the link is down,\n"
      "                            said once (default 20)\n" +
      supervisor::SupervisorOptionsUsage() +
      "  --lcm-url URL             (default udpm://239.255.76.67:7667?ttl=0)\n"
      "  --channel-prefix PREFIX   channel name prefix (default WBC_)\n"
      "  --session ID              the session every state carries\n"
      "                            (robot_state_t.session), a non-zero integer\n"
      "                            (decimal or 0x hex), so that a client can tell\n"
      "                            this process's states from others' (wbc-scenario\n"
      "                            gives its own; default: drawn at random)\n"
      "  --duration SECONDS        wall time to run; 0 = until SIGINT/SIGTERM\n"
      "                            (default 0)\n"
      "  --help                    this text\n"
      "\n"
      "Exit status: 0 ran for --duration or stopped by SIGINT or SIGTERM, 1 a\n"
      "run-time failure (LCM or the driver cannot be opened), 2 bad usage, an\n"
      "unreadable or invalid URDF, SRDF, MJCF or --key file, a --foot,\n"
      "--imu-frame or --torque-limit the model does not have, or a model the\n"
      "driver's robot does not match.\n"
      "\n" +
      model::DataDirectoryLine();
}

}  // namespace wbc::bridge
