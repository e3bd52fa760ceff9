#pragma once
// Runs a scenario's runs over LCM: for each run it starts wbcd and wbc-sim
// (or wbc-robot-emulator and wbc-hwbridge, Target::kBridge) as child processes (or attaches to running ones), records every message of
// the four channels to an lcm-logger file, plays the run's steps against
// simulated time and turns every WBC_STATE tick into a Sample.
//
// Trust: only the children's messages count (source_filter.h): the runner
// starts the robot side with --session and wbcd with --sender and --session, ids it draws
// (attached, it follows the first heard), and takes only the states of that
// session that continue its stream and the statuses of that sender that
// answer them; the others are counted by kind in the record and said on
// progress rate-limited.
//
// Time: t = 0 is the utime of the first WBC_STATE whose WBC_STATUS (the
// daemon's answer) arrived; samples are recorded from t = 0 on; t = (utime - utime_0) / 1e6. A run ends when
// its last step has completed (then it waits up to 1 s for the status of the
// last recorded state), when a child exits, at the wall-clock timeout, or on
// SIGINT / SIGTERM; the children are then stopped (SIGTERM, SIGKILL after
// stop_grace_s).
//
// Reproducible: each state is handled once its status has arrived (or the
// next state has), and in lockstep the runner acknowledges it on
// PREFIX STATE_ACK after sending its references; the sim it starts runs with
// --lockstep-ack and steps only when both the command and the
// acknowledgement are in. Each reference thus reaches wbcd before the next
// state, whatever the load.
//
// Files per run in out_dir: RUN.lcmlog (channels PREFIX{STATE, COMMAND,
// REFERENCE, STATUS}, receive timestamps; lcm-logplayer / lcm-spy read it),
// RUN.sim.log, RUN.daemon.log (the children's stdout and stderr); with the
// bridge target RUN.robot.log, RUN.bridge.log and RUN.truth.csv (the
// emulator's ground truth) instead of RUN.sim.log; the log also has
// PREFIX{SUPERVISOR, BRIDGE}.

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "model/robot_model.h"
#include "supervisor/command_key.h"
#include "scenario/run_record.h"
#include "scenario/scenario_config.h"

namespace wbc::scenario {

// What a run's robot side is: wbc-sim, or wbc-robot-emulator behind
// wbc-hwbridge (the robot as a real one is: sensors with noise and latency,
// a UDP link, no base pose), with the daemon unchanged.
enum class Target { kSim, kBridge };

struct RunnerOptions {
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string out_dir = ".";
  std::string sim_bin;     // path of wbc-sim
  std::string daemon_bin;  // path of wbcd
  Target target = Target::kSim;
  std::string emulator_bin, bridge_bin;  // paths of wbc-robot-emulator, wbc-hwbridge
  int link_port = 7800;  // bridge: the emulator's UDP port; the bridge's is the next
  std::vector<std::string> emulator_args;  // bridge: extra emulator options
  bool attach = false;     // attach to running processes (or config.attach)
  // --key: the file given to the children's --key, and its key: the runner
  // takes only signed states and statuses and signs its references and
  // acknowledgements (supervisor/message_auth.h).
  std::string key_file;
  std::optional<supervisor::CommandKey> key;
  std::ostream* progress = nullptr;  // one line per phase; nullptr: quiet
};

// Runs one run. Never throws for a failed run: the record says aborted and
// why (no state, a child exited, timeout, bad joint names). Throws
// std::runtime_error only when LCM or the log file cannot be opened.
RunRecord ExecuteRun(const ScenarioConfig& config, const RunConfig& run,
                     model::RobotModel* robot, const RunnerOptions& options);

// Installs SIGINT / SIGTERM handlers that make ExecuteRun stop its run
// (children stopped, the record marked aborted).
void InstallStopHandlers();
bool StopRequested();

}  // namespace wbc::scenario
