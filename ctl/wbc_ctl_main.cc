// wbc-ctl: drives a running wbcd (and the robot side's e-stop) from a
// terminal: one reference per run, answered "taken" or "refused: REASON"
// from the daemon's acknowledgement in WBC_STATUS; the e-stop and its
// reset, seen in WBC_SUPERVISOR; a live status table. LCM is pumped here
// and nowhere else; the messages are built and read by ctl_command.h,
// reference_message.h, estop_message.h and status_table.h.

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <algorithm>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "supervisor/command_key.h"
#include "supervisor/message_auth.h"
#include "ctl/ctl_command.h"
#include "ctl/estop_message.h"
#include "ctl/reference_message.h"
#include "ctl/status_table.h"
#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/lcm_url.h"
#include "model/command_line.h"
#include "model/data_path.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "scenario/stack_names.h"
#include "scenario/state_kinematics.h"

namespace {

constexpr const char* kUsage = R"(usage: wbc-ctl [global options] COMMAND [ARGS...]

Drives a running wbcd from a terminal. Each reference command waits for a
WBC_STATUS (wbcd publishes one per state: it and the robot side must run),
sends one WBC_REFERENCE with a utime of its own and waits for the status
that acknowledges it: prints "taken", or "refused: REASON" with the
daemon's reason.

commands:
  move TASK dx dy dz [--duration S] [--profile linear|minimum-jerk]
        move a Cartesian task's frame by (dx, dy, dz) m, in the task's base
        frame (the world for a task without base_link), over S s (default 1)
        with the profile (default minimum-jerk), keeping its orientation.
        Relative to the MEASURED pose: the task's distal frame in its base
        frame, computed from the latest WBC_STATE with the robot model and
        the stack file's distal_link and base_link (so --stack must be
        wbcd's stack file); the daemon moves from its current target there
  pose TASK x y z [qw qx qy qz]
        set a Cartesian task's target now (KIND_POSE): the position in the
        task's base frame, m; the orientation a unit quaternion, by default
        the measured one
  posture TASK JOINT=RAD...
        joint targets of a postural task
  activate NAME on|off
        switch a task or constraint on or off
  limit [CONSTRAINT] JOINT|GROUP=NM...
        symmetric torque limits (N m > 0) of joints; an SRDF group stands
        for its joints; CONSTRAINT defaults to the stack file's torque-limit
        constraint when it has exactly one
  gains TASK LAMBDA WEIGHT
        a task's gain, in (0, 1], and weight, > 0
  estop [REASON]
        soft e-stop on <prefix>ESTOP (as wbc-estop): waits for
        <prefix>SUPERVISOR to show it latched
  reset
        releases the e-stop: waits for <prefix>SUPERVISOR to show it released
  status [--once]
        a table of the daemon's status, refreshed 4 times a second until
        Ctrl-C (the screen cleared between tables on a terminal): mode, tick
        and level times and statuses, the limited joints' predicted torques
        against their bounds and rows, task errors, the last fault, the
        reference counts; --once prints one table and exits

global options (before the command):
  --lcm-url URL          LCM provider (default udpm://239.255.76.67:7667?ttl=0)
  --channel-prefix P     channel prefix (default WBC_)
  --key FILE             sign the reference with this key, for a wbcd
                         started with the same --key
  --timeout S            how long to wait for the answer, in all: the
                         daemon's status (and for move and pose the robot's
                         state), then the acknowledgement; for estop and
                         reset the supervisor's; for status --once the
                         first status (default 2)
  --stack FILE           wbcd's stack file, for the tasks' frames and the
                         torque-limit constraint's name (default
                         <data>/controllers/config/coman_squat.yaml)
  --urdf PATH --srdf PATH --mjcf PATH
                         robot model (default: the project's COMAN,
                         <data>/model/coman/coman.urdf and .srdf,
                         <data>/mjcf/coman.xml)
  --help                 this text (also after a command)

"taken" and "refused: REASON" go to stdout; anything else to stderr.

Exit status: 0 taken (estop, reset: seen; status: done), 1 refused by the
daemon, or a failure at run time (the LCM URL cannot be opened, the state's
joints are not the model's), 2 bad usage (a number that is not finite or out
of range, not on|off) or an unreadable or invalid stack file, URDF, SRDF or
MJCF, 3 no answer within the timeout (no daemon or robot side running, or
for estop and reset no supervisor status showing it).

)";

std::string Usage() { return kUsage + wbc::model::DataDirectoryLine(); }

using Clock = std::chrono::steady_clock;

Clock::time_point After(double seconds) {
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

int64_t WallMicroseconds() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The default data files where the command line gave none.
wbc::ctl::GlobalOptions WithDefaults(wbc::ctl::GlobalOptions o) {
  if (o.stack.empty()) o.stack = wbc::model::DataPath("controllers/config/coman_squat.yaml");
  if (o.urdf.empty()) o.urdf = wbc::model::DataPath("model/coman/coman.urdf");
  if (o.srdf.empty()) o.srdf = wbc::model::DataPath("model/coman/coman.srdf");
  if (o.mjcf.empty()) o.mjcf = wbc::model::DataPath("mjcf/coman.xml");
  return o;
}

// The latest messages of the channels wbc-ctl listens to, and the answer to
// the reference it waits for (each status is checked as it arrives: the
// acknowledgement is in one status only).
class Bus {
 public:
  Bus(lcm::LCM& lcm, const std::string& prefix) : lcm_(lcm), prefix_(prefix) {}

  void ListenToStatus() { lcm_.subscribe(prefix_ + "STATUS", &Bus::OnStatus, this); }
  void ListenToState() { lcm_.subscribe(prefix_ + "STATE", &Bus::OnState, this); }
  void ListenToSupervisor() { lcm_.subscribe(prefix_ + "SUPERVISOR", &Bus::OnSupervisor, this); }

  // Handles messages until done() or the deadline; returns done().
  template <class Done>
  bool PumpUntil(Clock::time_point deadline, Done done) {
    while (!done() && !g_stop) {
      const auto left =
          std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
      if (left <= 0) break;
      lcm_.handleTimeout(static_cast<int>(std::min<long long>(left, 20)));
    }
    return done();
  }

  // From now on every status is searched for the reference (utime, task).
  void AwaitAnswer(int64_t utime, const std::string& task) {
    awaited_utime_ = utime;
    awaited_task_ = task;
    awaiting_ = true;
  }

  template <class Msg>
  bool Publish(const std::string& channel, const Msg& msg) {
    std::vector<uint8_t> buffer;
    const int size = wbc::lcmtypes::EncodeMessage(msg, &buffer);
    return size > 0 && lcm_.publish(prefix_ + channel, buffer.data(), static_cast<unsigned>(size)) == 0;
  }

  const std::optional<wbc::controller_status_t>& status() const { return status_; }
  Clock::time_point status_time() const { return status_time_; }
  const std::optional<wbc::robot_state_t>& state() const { return state_; }
  const std::optional<wbc::supervisor_status_t>& supervisor() const { return supervisor_; }
  const std::optional<wbc::ctl::Answer>& answer() const { return answer_; }
  // References the statuses since AwaitAnswer left unlisted (more than 16 at once).
  int unreported() const { return unreported_; }
  // The last non-empty fault and the utime of its status.
  const std::string& last_fault() const { return last_fault_; }
  int64_t last_fault_utime() const { return last_fault_utime_; }

 private:
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &decoded_) !=
        wbc::lcmtypes::DecodeStatus::kOk)
      return;
    status_ = decoded_;
    status_time_ = Clock::now();
    if (!decoded_.fault.empty()) {
      last_fault_ = decoded_.fault;
      last_fault_utime_ = decoded_.utime;
    }
    if (!awaiting_ || answer_) return;
    answer_ = wbc::ctl::FindAnswer(decoded_, awaited_utime_, awaited_task_);
    unreported_ += decoded_.references_unreported;
  }
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::robot_state_t s{};
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &s) ==
        wbc::lcmtypes::DecodeStatus::kOk)
      state_ = std::move(s);
  }
  void OnSupervisor(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::supervisor_status_t s{};
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &s) ==
        wbc::lcmtypes::DecodeStatus::kOk)
      supervisor_ = s;
  }

  lcm::LCM& lcm_;
  std::string prefix_;
  wbc::controller_status_t decoded_{};
  std::optional<wbc::controller_status_t> status_;
  Clock::time_point status_time_;
  std::optional<wbc::robot_state_t> state_;
  std::optional<wbc::supervisor_status_t> supervisor_;
  bool awaiting_ = false;
  int64_t awaited_utime_ = 0;
  std::string awaited_task_;
  std::optional<wbc::ctl::Answer> answer_;
  int unreported_ = 0;
  std::string last_fault_;
  int64_t last_fault_utime_ = 0;
};

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", s);
  return text;
}

int NoAnswer(const std::string& what) {
  std::cerr << "wbc-ctl: " << what << "\n";
  return 3;
}

// What a reference command reads from the files before it listens: the
// stack file's names, and the model when the task's pose is measured.
struct ReferenceFiles {
  std::optional<wbc::scenario::StackNames> stack;
  std::optional<wbc::ctl::TaskFrames> frames;  // the task's, when Cartesian in the stack file
  std::unique_ptr<wbc::model::RobotModel> robot;  // with frames
  std::optional<wbc::model::RobotDescription> description;  // limit: the SRDF's groups
  std::string constraint;  // limit
};

// Throws on an unreadable or invalid file (exit 2) and model::UsageError.
ReferenceFiles LoadReferenceFiles(const wbc::ctl::GlobalOptions& o, const wbc::ctl::Command& c) {
  using wbc::ctl::CommandKind;
  ReferenceFiles f;
  const bool limit = c.kind == CommandKind::kLimit;
  if (wbc::ctl::NeedsMeasuredPose(c) || (limit && c.target.empty())) {
    f.stack = wbc::scenario::LoadStackNames(o.stack);
  }
  if (wbc::ctl::NeedsMeasuredPose(c)) {
    f.frames = wbc::ctl::CartesianFrames(*f.stack, c.target);
    if (f.frames) {
      f.robot = std::make_unique<wbc::model::RobotModel>(
          wbc::model::LoadRobotDescription(o.urdf, o.srdf), o.mjcf);
    }
  }
  if (limit) {
    f.constraint = f.stack ? wbc::ctl::TorqueLimitConstraint(c, *f.stack) : c.target;
    f.description = wbc::model::LoadRobotDescription(o.urdf, o.srdf);
  }
  return f;
}

int RunReference(const wbc::ctl::GlobalOptions& o, const wbc::ctl::Command& c,
                 const ReferenceFiles& files, lcm::LCM& lcm) {
  Bus bus(lcm, o.prefix);
  bus.ListenToStatus();
  const bool measure = files.frames.has_value();
  if (measure) bus.ListenToState();
  const std::string timeout = Seconds(o.timeout_s);
  const auto deadline = After(o.timeout_s);
  bus.PumpUntil(deadline, [&] { return bus.status() && (!measure || bus.state()); });
  if (!bus.status()) {
    return NoAnswer("no answer from the daemon within " + timeout + " s (no " + o.prefix +
                    "STATUS on " + o.lcm_url +
                    ": wbcd publishes one per state, so wbcd and wbc-sim or wbc-hwbridge must run)");
  }
  if (measure && !bus.state()) {
    return NoAnswer("no " + o.prefix + "STATE within " + timeout +
                    " s: is wbc-sim or wbc-hwbridge running?");
  }

  std::optional<Eigen::Isometry3d> measured;
  if (measure) {
    wbc::scenario::StateKinematics kinematics(
        files.robot.get(), {{c.target, files.frames->distal, files.frames->base}}, {});
    kinematics.CheckJointNames(*bus.state());  // throws: exit 1
    kinematics.Update(*bus.state());
    measured = kinematics.TaskPose(0);
  }
  wbc::ctl::ReferenceInputs inputs;
  inputs.utime = WallMicroseconds();  // its own: the answer is matched by it
  inputs.measured_pose = measured ? &*measured : nullptr;
  inputs.constraint = files.constraint;
  inputs.groups = files.description ? &files.description->groups : nullptr;
  wbc::task_reference_t reference = wbc::ctl::BuildReference(c, inputs);
  if (!o.key.empty()) wbc::supervisor::MessageAuthenticator(wbc::supervisor::LoadCommandKey(o.key)).Sign(&reference);

  bus.AwaitAnswer(reference.utime, reference.task);
  if (!bus.Publish("REFERENCE", reference)) {
    std::cerr << "wbc-ctl: publishing on " << o.prefix << "REFERENCE failed\n";
    return 1;
  }
  bus.PumpUntil(deadline, [&] { return bus.answer().has_value(); });
  if (!bus.answer()) {
    return NoAnswer("no answer from the daemon within " + timeout + " s" +
                    (bus.unreported() > 0
                         ? " (its statuses left " + std::to_string(bus.unreported()) +
                               " references unlisted: too many at once)"
                         : ""));
  }
  if (bus.answer()->accepted) {
    std::cout << "taken" << std::endl;
    return 0;
  }
  std::cout << "refused: " << bus.answer()->error << std::endl;
  return 1;
}

int RunEstop(const wbc::ctl::GlobalOptions& o, const wbc::ctl::Command& c, lcm::LCM& lcm) {
  const bool stop = c.kind == wbc::ctl::CommandKind::kEstop;
  Bus bus(lcm, o.prefix);
  bus.ListenToSupervisor();
  const auto deadline = After(o.timeout_s);
  const auto seen = [&] { return bus.supervisor() && wbc::ctl::ShowsEstop(*bus.supervisor(), stop); };
  // Sent three times 20 ms apart, as wbc-estop does (UDP may drop one; a
  // repeated STOP or RESET changes nothing).
  const wbc::estop_t message = wbc::ctl::BuildEstop(stop, c.reason, WallMicroseconds());
  for (int k = 0; k < 3; ++k) {
    if (!bus.Publish("ESTOP", message)) {
      std::cerr << "wbc-ctl: publishing on " << o.prefix << "ESTOP failed\n";
      return 1;
    }
    bus.PumpUntil(std::min(deadline, After(0.02)), [] { return false; });
  }
  if (bus.PumpUntil(deadline, seen)) {
    std::cout << (stop ? "e-stop latched" : "e-stop released") << " (supervisor mode "
              << wbc::ctl::SupervisorModeName(bus.supervisor()->mode) << ")" << std::endl;
    return 0;
  }
  std::string what = "no " + o.prefix + "SUPERVISOR showing the e-stop " +
                     (stop ? "latched" : "released") + " within " + Seconds(o.timeout_s) + " s";
  if (bus.supervisor()) {
    what += std::string(" (the last says mode ") + wbc::ctl::SupervisorModeName(bus.supervisor()->mode) + ")";
  } else {
    what += " (none arrived: is wbc-sim or wbc-hwbridge running?)";
  }
  return NoAnswer(what);
}

int RunStatus(const wbc::ctl::GlobalOptions& o, const wbc::ctl::Command& c,
              const wbc::model::RobotDescription& robot, lcm::LCM& lcm) {
  Bus bus(lcm, o.prefix);
  bus.ListenToStatus();
  wbc::ctl::StatusView view;
  for (const auto& joint : robot.joints) view.effort[joint.name] = joint.limits.effort;
  const auto table = [&] {
    view.last_fault = bus.last_fault();
    view.last_fault_utime = bus.last_fault_utime();
    view.age_s = std::chrono::duration<double>(Clock::now() - bus.status_time()).count();
    return wbc::ctl::FormatStatusTable(*bus.status(), view);
  };
  if (c.once) {
    if (!bus.PumpUntil(After(o.timeout_s), [&] { return bus.status().has_value(); })) {
      return NoAnswer("no " + o.prefix + "STATUS within " + Seconds(o.timeout_s) + " s on " +
                      o.lcm_url + ": is wbcd running?");
    }
    std::cout << table() << std::flush;
    return 0;
  }
  const bool tty = isatty(STDOUT_FILENO) != 0;
  constexpr auto kRefresh = std::chrono::milliseconds(250);
  while (!g_stop) {
    bus.PumpUntil(Clock::now() + kRefresh, [] { return false; });
    if (g_stop) break;
    std::string text = bus.status() ? table()
                                    : "waiting for " + o.prefix + "STATUS on " + o.lcm_url + "\n";
    // Home and clear on a terminal; tables one after another into a pipe.
    std::cout << (tty ? "\033[H\033[2J" : "\n") << text << std::flush;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  wbc::ctl::CommandLine line;
  try {
    line = wbc::ctl::ParseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const wbc::model::UsageError& e) {
    std::cerr << "wbc-ctl: " << e.what() << " (wbc-ctl --help for the usage)\n";
    return 2;
  }
  if (line.options.help) {
    std::cout << Usage();
    return 0;
  }
  const wbc::ctl::GlobalOptions options = WithDefaults(line.options);
  const wbc::ctl::Command& command = line.command;
  using wbc::ctl::CommandKind;

  // The files first: a bad one is exit 2 before anything is sent.
  ReferenceFiles files;
  std::optional<wbc::model::RobotDescription> robot;
  try {
    if (wbc::ctl::SendsReference(command.kind)) files = LoadReferenceFiles(options, command);
    if (command.kind == CommandKind::kStatus) robot = wbc::model::LoadRobotDescription(options.urdf);
    if (!options.key.empty()) wbc::supervisor::LoadCommandKey(options.key);  // a bad key file: exit 2
  } catch (const wbc::model::UsageError& e) {
    std::cerr << "wbc-ctl: " << e.what() << " (wbc-ctl --help for the usage)\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "wbc-ctl: " << e.what() << "\n";
    return 2;
  }

  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::cerr << "wbc-ctl: cannot open LCM at '" << options.lcm_url << "'\n";
    return 1;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    switch (command.kind) {
      case CommandKind::kEstop:
      case CommandKind::kReset:
        return RunEstop(options, command, lcm);
      case CommandKind::kStatus:
        return RunStatus(options, command, *robot, lcm);
      default:
        return RunReference(options, command, files, lcm);
    }
  } catch (const std::exception& e) {
    std::cerr << "wbc-ctl: " << e.what() << "\n";
    return 1;
  }
}
