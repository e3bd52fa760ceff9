#include "sim/sim_options.h"

#include <cmath>

#include "model/command_line.h"
#include "model/data_path.h"

namespace wbc::sim {

SimOptions ParseSimOptions(const std::vector<std::string>& args) {
  SimOptions o;
  o.mjcf_path = model::DataPath("mjcf/coman_scene.xml");
  o.urdf_path = model::DataPath("model/coman/coman.urdf");
  int modes = 0;
  for (model::ArgumentCursor a(args); a.Next();) {
    const std::string& option = a.name();
    if (supervisor::ParseSupervisorOption(a, &o.supervisor)) continue;
    if (option == "--help" || option == "-h") {
      a.NoValue();
      o.help = true;
    } else if (option == "--realtime") {
      a.NoValue();
      o.mode = StepMode::kRealtime;
      ++modes;
    } else if (option == "--fast") {
      a.NoValue();
      o.mode = StepMode::kFast;
      ++modes;
    } else if (option == "--lockstep") {
      a.NoValue();
      o.mode = StepMode::kLockstep;
      ++modes;
    } else if (option == "--lockstep-ack") {
      a.NoValue();
      o.lockstep_ack = true;
    } else if (option == "--mjcf") {
      o.mjcf_path = a.Value();
    } else if (option == "--model") {
      throw UsageError("--model is now --mjcf");
    } else if (option == "--urdf") {
      o.urdf_path = a.Value();
    } else if (option == "--lcm-url") {
      o.lcm_url = a.Value();
    } else if (option == "--channel-prefix") {
      o.channel_prefix = a.Value();
    } else if (option == "--session") {
      o.session = a.Id();
    } else if (option == "--duration") {
      o.duration_s = a.Number(0.0, true);
    } else if (option == "--servo-substeps") {
      const double substeps = a.Number(1.0, true);
      if (substeps != std::floor(substeps) || substeps > 100)
        throw UsageError(option + ": expected an integer in [1, 100]");
      o.servo_substeps = static_cast<int>(substeps);
    } else if (option == "--lockstep-timeout-ms") {
      o.lockstep_timeout_ms = a.Number(0.0, false);
    } else {
      a.Unknown();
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
      "                            (default 2)\n" +
      supervisor::SupervisorOptionsUsage() +
      "  --lcm-url URL             (default udpm://239.255.76.67:7667?ttl=0)\n"
      "  --channel-prefix PREFIX   channel name prefix (default WBC_)\n"
      "  --session ID              the session every state carries\n"
      "                            (robot_state_t.session), a non-zero integer\n"
      "                            (decimal or 0x hex), so that a client can tell\n"
      "                            this process's states from others' (wbc-scenario\n"
      "                            gives its own; default: drawn at random)\n"
      "  --duration SECONDS        simulated time to run; 0 = until SIGINT/SIGTERM\n"
      "                            (default 0)\n"
      "  --help                    this text\n"
      "\n"
      "Exit status: 0 ran for --duration or stopped by SIGINT or SIGTERM, 1 a\n"
      "run-time failure (the LCM URL cannot be opened), 2 bad usage or an\n"
      "unreadable or invalid URDF, MJCF or --key file.\n"
      "\n" +
      model::DataDirectoryLine();
}

}  // namespace wbc::sim
