// wbcd: the whole-body controller daemon. Reads a stack file and the robot,
// runs one tick per WBC_STATE message (or at a fixed rate), publishes
// WBC_COMMAND and WBC_STATUS, and takes task references on WBC_REFERENCE.
// LCM is pumped here and nowhere else.

#include <poll.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "controllers/tasks/cartesian_task.h"
#include "daemon/controller.h"
#include "daemon/measured_state.h"
#include "daemon/reference_acks.h"
#include "daemon/reference_gate.h"
#include "daemon/run_log.h"
#include "daemon/state_gate.h"
#include "daemon/state_period_monitor.h"
#include "faults/fault_log.h"
#include "faults/status_faults.h"
#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/lcm_url.h"
#include "lcmtypes/random_id.h"
#include "model/command_line.h"
#include "model/data_path.h"
#include "planner/feasibility_checker.h"
#include "supervisor/message_auth.h"
#include "supervisor/command_key.h"

namespace {

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop = true; }

constexpr const char* kUsage = R"(usage: wbcd --stack STACK.yaml [options]

Whole-body IK daemon: answers every WBC_STATE with a WBC_COMMAND and a
WBC_STATUS, solving the stack in STACK.yaml; WBC_REFERENCE sets task targets.

options:
  --stack PATH           stack file (required), e.g.
                         <data>/controllers/config/coman_squat.yaml
  --lcm-url URL          LCM provider (default udpm://239.255.76.67:7667?ttl=0)
  --channel-prefix P     channel prefix (default WBC_)
  --rate HZ              tick at a fixed rate on the latest state instead of
                         once per state message (default 0: per message;
                         states 100 in a row more than 25 % off control_dt
                         apart are then reported as a fault); must be
                         1 / the stack's control_dt
  --stale-ms MS          state older than this (wall clock) is stale: the
                         status says so and the next state restarts the
                         kinematic state from the measured one (default 100)
  --key FILE             sign every command and status with this key (32 bytes,
                         raw or hex, mode 600: make one with
                         head -c 32 /dev/urandom > wbc.key && chmod 600 wbc.key)
                         and take only states and references signed with it
                         (a reference's utime above the last one's); give
                         wbc-sim or wbc-hwbridge, wbc-scenario and wbc-ctl
                         the same --key
  --plan PLAN.yaml       ask the planner, on a thread of its own, whether
                         each pose or trajectory reference of a task the plan
                         has as a Position task is statically feasible (e.g.
                         <data>/controllers/config/coman_feasibility_plan.yaml);
                         the answers go out on <prefix>PLAN (wbc.plan_check_t),
                         the references are executed either way (advice)
  --plan-gate            with --plan: such a reference waits for the
                         planner's answer and is executed only when it is
                         feasible, else refused (the robot keeps its previous
                         targets); the references that arrive together are
                         checked together (a motion of several tasks)
  --plan-mjcf PATH       the planner's scene, whose keyframe the plan's
                         `start` names (default <data>/mjcf/coman_scene.xml)
  --sender ID            the id every command and status carries
                         (joint_command_t.sender, controller_status_t.sender),
                         a non-zero integer (default: drawn at random); a
                         runner that starts wbcd gives one to know its answers
  --session ID           take states of this session only (robot_state_t.session,
                         the one wbc-sim or wbc-hwbridge --session was given);
                         default: the first heard, then another once the
                         stream went stale
  --urdf PATH --srdf PATH --mjcf PATH
                         robot model (default: the project's COMAN,
                         <data>/model/coman/coman.urdf and .srdf,
                         <data>/mjcf/coman.xml)
  --help                 this text

On stderr one line per notable event (the first state answered, the state
stream stale and resumed, a fault or a relaxation of the stack beginning,
changing and ending, with how many ticks it lasted); on stdout, at exit, one
summary line (ticks, states refused, stale periods, hold, relaxed and fault
ticks, the tick time's median and maximum).

Exit status: 0 stopped by SIGINT or SIGTERM, 1 a run-time failure (the LCM
URL cannot be opened), 2 bad usage or an unreadable or invalid stack file,
URDF, SRDF, MJCF or key file (or a --rate the stack file's control_dt does
not allow).

)";

std::string Usage() { return kUsage + wbc::model::DataDirectoryLine(); }

struct Options {
  std::string stack;
  std::string lcm_url = "udpm://239.255.76.67:7667?ttl=0";
  std::string prefix = "WBC_";
  double rate_hz = 0.0;
  double stale_ms = 100.0;
  std::string urdf = wbc::model::DataPath("model/coman/coman.urdf");
  std::string srdf = wbc::model::DataPath("model/coman/coman.srdf");
  std::string mjcf = wbc::model::DataPath("mjcf/coman.xml");
  std::optional<wbc::supervisor::CommandKey> key;  // --key: sign the commands
  std::string plan;  // --plan: check hand references with the planner
  bool plan_gate = false;  // --plan-gate: execute them only once found feasible
  int64_t sender = 0;  // --sender; 0: drawn at random
  int64_t session = 0;  // --session: the only state session taken; 0: any
  std::string plan_mjcf = wbc::model::DataPath("mjcf/coman_scene.xml");
};

[[noreturn]] void UsageError(const std::string& message) {
  std::cerr << "wbcd: " << message << "\n" << Usage();
  std::exit(2);
}

double ParseNumber(const std::string& flag, const std::string& text, double min) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= min)) {
    UsageError(flag + ": expected a number >= " + std::to_string(min) + ", got '" + text + "'");
  }
  return value;
}

// A message id (--sender, --session): model::ParseMessageId.
int64_t ParseId(const std::string& flag, const std::string& text) {
  int64_t id = 0;
  if (!wbc::model::ParseMessageId(text, &id))
    UsageError(flag + ": expected a non-zero integer (decimal or 0x hex), got '" + text + "'");
  return id;
}

// Options take their value as the next argument or after '=' (--rate=1000).
Options ParseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
    std::string arg = split.name;
    const std::string inline_value = split.value;
    const bool has_inline_value = split.has_value;
    auto value = [&]() -> std::string {
      if (has_inline_value) return inline_value;
      if (i + 1 >= argc) UsageError(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      if (has_inline_value) UsageError(arg + " takes no value");
      std::cout << Usage();
      std::exit(0);
    } else if (arg == "--stack") {
      o.stack = value();
    } else if (arg == "--config") {
      UsageError("--config is now --stack");
    } else if (arg == "--lcm-url") {
      o.lcm_url = value();
    } else if (arg == "--channel-prefix") {
      o.prefix = value();
    } else if (arg == "--rate") {
      o.rate_hz = ParseNumber(arg, value(), 0.0);
    } else if (arg == "--stale-ms") {
      o.stale_ms = ParseNumber(arg, value(), 1.0);
    } else if (arg == "--urdf") {
      o.urdf = value();
    } else if (arg == "--srdf") {
      o.srdf = value();
    } else if (arg == "--mjcf") {
      o.mjcf = value();
    } else if (arg == "--plan") {
      o.plan = value();
    } else if (arg == "--sender") {
      o.sender = ParseId(arg, value());
    } else if (arg == "--session") {
      o.session = ParseId(arg, value());
    } else if (arg == "--plan-gate") {
      if (has_inline_value) UsageError(arg + " takes no value");
      o.plan_gate = true;
    } else if (arg == "--plan-mjcf") {
      o.plan_mjcf = value();
    } else if (arg == "--key") {
      try {
        o.key = wbc::supervisor::LoadCommandKey(value());
      } catch (const std::invalid_argument& e) {
        UsageError(arg + ": " + e.what());
      }
    } else {
      UsageError("unknown option '" + arg + "'");
    }
  }
  if (o.stack.empty()) UsageError("--stack is required");
  if (o.plan_gate && o.plan.empty()) UsageError("--plan-gate needs --plan PLAN.yaml");
  return o;
}

using Clock = std::chrono::steady_clock;

// The planner's answers, from its thread to the daemon's loop (--plan-gate).
class PlanAnswers {
 public:
  void Put(const wbc::plan_check_t& answer) {
    std::lock_guard<std::mutex> lock(mutex_);
    answer_ = answer;
  }
  std::optional<wbc::plan_check_t> Take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::optional<wbc::plan_check_t> out;
    std::swap(out, answer_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::optional<wbc::plan_check_t> answer_;
};

wbc::daemon::StateGateLimits GateLimits(const Options& options) {
  wbc::daemon::StateGateLimits limits;
  limits.only_session = options.session;
  return limits;
}

// Everything the LCM handlers touch, preallocated.
class Daemon {
 public:
  // checker: --plan's, or null; answers: where it leaves them (--plan-gate).
  Daemon(const Options& options, wbc::daemon::Controller& controller, lcm::LCM& lcm,
         wbc::planner::FeasibilityChecker* checker, PlanAnswers* answers)
      : options_(options),
        controller_(controller),
        lcm_(lcm),
        gate_(controller.robot(), GateLimits(options)),
        state_period_(controller.stack().context.dt_s),
        run_log_(std::cerr),
        checker_(checker),
        answers_(answers),
        authenticator_(options.key) {
    state_.Resize(controller.robot());
    candidate_.Resize(controller.robot());
    // This process's sender id: a receiver takes commands from one sender
    // at a time (joint_command_t.sender).
    controller.SetSender(options.sender != 0 ? options.sender : wbc::lcmtypes::RandomId());
    command_channel_ = options.prefix + "COMMAND";
    status_channel_ = options.prefix + "STATUS";
    buffer_.reserve(1 << 16);
    lcm.subscribe(options.prefix + "STATE", &Daemon::OnState, this);
    lcm.subscribe(options.prefix + "REFERENCE", &Daemon::OnReference, this);
  }

  void Run() {
    const int fd = lcm_.getFileno();
    const auto period = options_.rate_hz > 0
                            ? std::chrono::duration<double>(1.0 / options_.rate_hz)
                            : std::chrono::duration<double>(0);
    auto next_tick = Clock::now();
    while (!g_stop) {
      pollfd pfd{fd, POLLIN, 0};
      const int ready = poll(&pfd, 1, 5);
      if (ready > 0) {
        lcm_.handle();
        // Per-message mode ticks inside OnState; here only drain.
      }
      ServiceGate();
      const auto now = Clock::now();
      CheckStale(now);
      if (options_.rate_hz > 0 && now >= next_tick && have_state_ && !stale_) {
        Tick();
        next_tick += std::chrono::duration_cast<Clock::duration>(period);
        if (next_tick < now) next_tick = now;
      }
    }
    PublishHold();
    run_log_.Finish();
  }

  const wbc::daemon::RunLog& run_log() const { return run_log_; }

 private:
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    const auto status = wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &state_msg_);
    if (status != wbc::lcmtypes::DecodeStatus::kOk) {
      run_log_.StateRefused();
      Fault("malformed_state", std::string("malformed WBC_STATE (") + wbc::lcmtypes::DecodeStatusName(status) + ")");
      return;
    }
    if (authenticator_ && !authenticator_->Verify(state_msg_, rbuf->data, static_cast<int>(rbuf->data_size))) {
      run_log_.StateRefused();
      Fault("unauthenticated_state", "WBC_STATE seq " + std::to_string(state_msg_.seq) +
                                         " refused: no valid tag of --key's key");
      return;
    }
    // Decoded and judged aside (state_gate.h): a refused state reaches
    // neither the controller nor the hold.
    const std::string error = wbc::daemon::DecodeState(state_msg_, controller_.robot(), candidate_);
    if (!error.empty()) {
      run_log_.StateRefused();
      Fault("invalid_state", error);
      return;
    }
    std::string why;
    const Gate::Verdict verdict = gate_.Check(state_msg_.session, candidate_, &why);
    if (verdict != Gate::Verdict::kAccepted && verdict != Gate::Verdict::kNewSession) {
      run_log_.StateRefused();
      Fault(Gate::Name(verdict), why);
      return;
    }
    std::swap(state_, candidate_);
    if (verdict == Gate::Verdict::kNewSession) {
      // Another sender's stream (a restarted sim or bridge): start over on it.
      controller_.StartOver();
      for (const auto& r : reference_gate_.DropAll())
        Refuse(r, "dropped_reference", "dropped before the planner's answer: a new state session started over");
      if (have_state_)
        std::cerr << "wbcd: new state session at seq " << state_.seq
                  << ": targets captured again, running trajectories dropped\n";
    }
    last_state_time_ = Clock::now();
    have_state_ = true;
    if (options_.rate_hz <= 0) {
      // One tick per state: the states must come once per control_dt.
      const std::string period_fault = state_period_.Observe(state_.utime);
      if (!period_fault.empty()) Fault("state_period", period_fault);
    }
    if (stale_) {
      stale_ = false;
      controller_.Resynchronise();
      run_log_.StreamResumed(
          state_.utime, std::chrono::duration<double>(last_state_time_ - stale_since_).count());
    }
    if (options_.rate_hz <= 0) Tick();
  }

  void OnReference(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    wbc::task_reference_t reference{};
    const auto status = wbc::lcmtypes::DecodeMessage(rbuf->data, rbuf->data_size, &reference);
    if (status != wbc::lcmtypes::DecodeStatus::kOk) {
      const std::string error =
          std::string("malformed WBC_REFERENCE (") + wbc::lcmtypes::DecodeStatusName(status) + ")";
      run_log_.ReferenceRefused();
      acks_.Record(0, "", error);
      Fault("malformed_reference", error);
      return;
    }
    const std::string unauthenticated = CheckSignature(reference, rbuf);
    if (!unauthenticated.empty()) {
      run_log_.ReferenceRefused();
      acks_.Record(reference.utime, reference.task, unauthenticated);
      Fault("unauthenticated_reference", "reference for '" + reference.task + "' refused: " + unauthenticated);
      return;
    }
    const bool planned_kind = reference.kind == wbc::task_reference_t::KIND_POSE ||
                              reference.kind == wbc::task_reference_t::KIND_TRAJECTORY;
    if (options_.plan_gate && planned_kind && checker_->Checks(reference.task)) {
      // Executed once the planner finds it feasible (ServiceGate).
      if (const auto superseded = reference_gate_.Hold(reference))
        Refuse(*superseded, "superseded_reference",
               "superseded by a newer reference of the task before the planner's answer");
      return;
    }
    const bool taken = Apply(reference);
    // The planner's advice on a target taken, from its own thread
    // (plan_check_t.lcm); the tick does not wait for it.
    if (checker_ != nullptr && planned_kind && taken)
      checker_->Request({{reference.task, Eigen::Vector3d(reference.position[0], reference.position[1],
                                                         reference.position[2])}},
                        reference.utime);
  }

  // The reference applied now, acknowledged in the next status, taken or
  // not (reference_acks.h). True when taken.
  bool Apply(const wbc::task_reference_t& reference) {
    const std::string error = controller_.ApplyReference(reference, state_.utime * 1e-6);
    acks_.Record(reference.utime, reference.task, error);
    if (error.empty()) return true;
    run_log_.ReferenceRefused();
    Fault("reference_refused", "reference for '" + reference.task + "' refused: " + error);
    return false;
  }

  // --plan-gate: a held reference refused, a fault of `kind`.
  void Refuse(const wbc::task_reference_t& reference, const char* kind, const std::string& why) {
    run_log_.ReferenceRefused();
    acks_.Record(reference.utime, reference.task, why);
    Fault(kind, "reference for '" + reference.task + "' refused: " + why);
  }

  // --plan-gate: the answer to the batch being checked applies or refuses
  // it.
  void ServiceGate() {
    if (!options_.plan_gate) return;
    if (const auto answer = answers_->Take()) {
      const std::vector<wbc::task_reference_t> batch = reference_gate_.Answered(answer->reference_utime);
      std::ostringstream why;
      if (!answer->feasible)
        why << "statically infeasible (planner, " << answer->task << "): a target " << answer->max_residual
            << " m from what the robot can hold within its torque limits, " << answer->status;
      for (const auto& r : batch) {
        if (answer->feasible) Apply(r);
        else Refuse(r, "infeasible_reference", why.str());
      }
    }
  }

  // --plan-gate: the references that arrived before this tick go to the
  // planner as one batch (a client sends a motion's references together),
  // once no other batch is being checked.
  void StartGateCheck() {
    if (!options_.plan_gate) return;
    if (const auto* batch = reference_gate_.StartCheck()) {
      std::vector<wbc::planner::FeasibilityChecker::Target> targets;
      for (const auto& r : *batch)
        targets.push_back({r.task, Eigen::Vector3d(r.position[0], r.position[1], r.position[2])});
      checker_->Request(std::move(targets), reference_gate_.checking_id());
    }
  }

  // With --key: "" when `reference` carries a valid tag and a utime above
  // the last signed reference taken (a recorded one cannot be played
  // again), else why not. Without a key: "".
  std::string CheckSignature(const wbc::task_reference_t& reference, const lcm::ReceiveBuffer* rbuf) {
    if (!authenticator_) return "";
    if (!authenticator_->Verify(reference, rbuf->data, static_cast<int>(rbuf->data_size)))
      return "no valid tag of --key's key";
    if (reference.utime <= last_reference_utime_)
      return "utime not above the last signed reference's: a replay";
    last_reference_utime_ = reference.utime;
    return "";
  }

  void Tick() {
    controller_.Tick(state_, command_, status_);
    // The controller's own status, before a fault of wbcd's replaces its text.
    run_log_.Tick(status_, controller_.stack().stack->result().relaxed_constraints);
    ticked_ = true;
    PublishCommand();
    PublishStatus();
    // After the command is out: the batch's copy and the checker's lock
    // never delay it.
    StartGateCheck();
  }

  void CheckStale(Clock::time_point now) {
    if (!have_state_ || stale_) return;
    const double age_ms = std::chrono::duration<double, std::milli>(now - last_state_time_).count();
    if (age_ms <= options_.stale_ms) return;
    stale_ = true;
    stale_since_ = last_state_time_;
    gate_.Resume();  // the next state may leap in time and in posture
    run_log_.StreamStale(state_.utime, age_ms);
    // Counted here, logged by the run log (with its resumption).
    faults_.Record("state_stale", "state stream stale: no WBC_STATE for " +
                                      std::to_string(static_cast<int>(age_ms)) + " ms");
    // The receiver gets an explicit hold at the last commanded q_ref (not
    // just a status): its last TRACK command carried a velocity reference
    // it must stop following. Once per stale period, not per tick.
    if (!PublishHoldCommand()) return;
    for (int8_t& s : status_.level_status) s = wbc::controller_status_t::STATUS_STALE_STATE;
    PublishStatus();
  }

  void PublishHold() {
    if (!PublishHoldCommand()) return;
    faults_published_ = faults_.total();  // the recent texts keep any pending one
    status_.fault = "wbcd stopped: holding";
    PublishStatus();
  }

  // Publishes a hold command (the controller's FillHold: the last commanded
  // q_ref, zero velocity) with the next sequence number, and sets the status
  // to match (mode, seq). Returns false, publishing nothing, before the first
  // tick (the messages are sized by the controller's first Tick).
  bool PublishHoldCommand() {
    if (!ticked_) return false;
    controller_.FillHold(state_, command_);
    command_.seq += 1;
    PublishCommand();
    status_.seq = command_.seq;
    status_.mode = wbc::joint_command_t::MODE_HOLD;
    return true;
  }

  // Faults are counted per kind, the latest is the next status's `fault`,
  // and stderr gets them rate-limited (faults/fault_log.h).
  void Fault(const char* kind, const std::string& message) { faults_.Report(kind, message); }

  void PublishCommand() { Publish(command_channel_, command_); }

  // status_ on <prefix>STATUS with the references handled since the last
  // one (every status carries them once: the tick's, the stale hold's, the
  // last hold's) and the faults: the text of the latest since the last
  // status (replacing the controller's), the counts, the recent texts.
  void PublishStatus() {
    acks_.MoveInto(status_);
    if (faults_.total() != faults_published_) {
      status_.fault = faults_.recent(faults_.num_recent() - 1);
      faults_published_ = faults_.total();
    }
    wbc::faults::FillStatusFaults(faults_, &status_);
    Publish(status_channel_, status_);
  }

  // msg on `channel`, encoded once into buffer_: signed with --key when
  // there is one (the commands and the statuses).
  template <class Msg>
  void Publish(const std::string& channel, const Msg& msg) {
    const int size = authenticator_ ? authenticator_->EncodeSigned(msg, &buffer_)
                                    : wbc::lcmtypes::EncodeMessage(msg, &buffer_);
    if (size < 0) {
      Fault("internal", "internal: could not encode a message for " + channel);
      return;
    }
    lcm_.publish(channel, buffer_.data(), static_cast<unsigned int>(size));
  }

  const Options& options_;
  wbc::daemon::Controller& controller_;
  lcm::LCM& lcm_;
  wbc::robot_state_t state_msg_{};
  wbc::daemon::MeasuredState state_;
  wbc::daemon::MeasuredState candidate_;  // a state being judged
  using Gate = wbc::daemon::StateGate;
  Gate gate_;
  wbc::daemon::StatePeriodMonitor state_period_;
  wbc::daemon::RunLog run_log_;
  wbc::joint_command_t command_{};
  wbc::controller_status_t status_{};
  wbc::daemon::ReferenceAcks acks_;  // the references since the last status
  std::vector<uint8_t> buffer_;
  wbc::planner::FeasibilityChecker* checker_;
  PlanAnswers* answers_;
  wbc::daemon::ReferenceGate reference_gate_;  // --plan-gate
  std::optional<wbc::supervisor::MessageAuthenticator> authenticator_;  // with --key
  std::string command_channel_, status_channel_;
  wbc::faults::FaultLog faults_{"wbcd", &std::cerr};
  int64_t faults_published_ = 0;  // faults_.total() at the last status
  int64_t last_reference_utime_ = std::numeric_limits<int64_t>::min();  // --key: the last signed one taken
  bool have_state_ = false;
  bool stale_ = false;
  bool ticked_ = false;  // command_ and status_ are sized (a Tick ran)
  Clock::time_point last_state_time_;
  Clock::time_point stale_since_;  // the last state before the stream went stale
};

// --plan's checker: a plan Position task that is also one of the stack's
// Cartesian tasks must name the same distal frame in the world (the
// reference's position is what the planner gets). Throws std::invalid_argument.
std::unique_ptr<wbc::planner::FeasibilityChecker> MakeChecker(const Options& options,
                                                             const wbc::daemon::Controller& controller,
                                                             lcm::LCM* plan_lcm, PlanAnswers* answers) {
  auto description = wbc::model::LoadRobotDescription(options.urdf, options.srdf);
  wbc::planner::PlanConfig plan = wbc::planner::LoadPlanFile(options.plan, description);
  for (const auto& level : plan.levels) {
    for (const auto& task : level) {
      if (task.type != wbc::planner::PlanTask::Type::kPosition) continue;
      auto* stack_task = controller.stack().stack->FindTask(task.name);
      if (stack_task == nullptr) continue;
      auto* cartesian = dynamic_cast<wbc::controllers::CartesianTask*>(stack_task);
      if (cartesian == nullptr || !cartesian->world_base() ||
          cartesian->cartesian_config().distal_link != task.frame)
        throw std::invalid_argument("--plan " + options.plan + ": task '" + task.name +
                                    "' is not the stack's Cartesian task of " + task.frame +
                                    " in the world");
    }
  }
  auto robot = std::make_unique<wbc::model::RobotModel>(std::move(description), options.plan_mjcf);
  const std::string channel = options.prefix + "PLAN";
  using Checker = wbc::planner::FeasibilityChecker;
  return std::make_unique<Checker>(
      std::move(robot), std::move(plan),
      [plan_lcm, channel, answers, gate = options.plan_gate](const wbc::plan_check_t& check) {
        std::vector<uint8_t> buffer;
        const int size = wbc::lcmtypes::EncodeMessage(check, &buffer);
        if (size > 0) plan_lcm->publish(channel, buffer.data(), size);
        if (gate) answers->Put(check);
      },
      options.plan_gate ? Checker::OnInfeasible::kRevertTargets : Checker::OnInfeasible::kKeepTargets);
}

// The stack integrates and bounds the torques over one control_dt, so a
// fixed --rate must tick once per control_dt.
void CheckRateMatchesStack(const Options& options, double control_dt) {
  if (options.rate_hz <= 0 || std::abs(options.rate_hz * control_dt - 1.0) <= 1e-6) return;
  std::ostringstream msg;
  msg << "--rate " << options.rate_hz << " Hz ticks every " << 1e3 / options.rate_hz
      << " ms, but " << options.stack << " has control_dt " << control_dt
      << " s: set --rate " << 1.0 / control_dt << " or control_dt " << 1.0 / options.rate_hz;
  throw std::invalid_argument(msg.str());
}

}  // namespace

int main(int argc, char** argv) {
  const Options options = ParseOptions(argc, argv);
  std::unique_ptr<wbc::daemon::Controller> controller;
  try {
    auto robot = std::make_unique<wbc::model::RobotModel>(
        wbc::model::LoadRobotDescription(options.urdf, options.srdf), options.mjcf);
    auto stack = wbc::controllers::LoadStack(options.stack, *robot);
    CheckRateMatchesStack(options, stack.context.dt_s);
    controller = std::make_unique<wbc::daemon::Controller>(std::move(robot), std::move(stack));
  } catch (const std::exception& e) {
    // Everything above reads the input files (and checks --rate against one).
    std::cerr << "wbcd: " << e.what() << "\n";
    return 2;
  }
  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good()) {
    std::cerr << "wbcd: cannot open LCM at '" << options.lcm_url << "'\n";
    return 1;
  }
  // The checker publishes from its own thread, on an LCM instance of its own.
  std::unique_ptr<lcm::LCM> plan_lcm;
  std::unique_ptr<wbc::planner::FeasibilityChecker> checker;
  PlanAnswers answers;
  if (!options.plan.empty()) {
    plan_lcm = std::make_unique<lcm::LCM>(options.lcm_url);
    try {
      checker = MakeChecker(options, *controller, plan_lcm.get(), &answers);
    } catch (const std::exception& e) {
      std::cerr << "wbcd: " << e.what() << "\n";
      return 2;
    }
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  Daemon daemon(options, *controller, lcm, checker.get(), &answers);
  std::cerr << "wbcd: " << options.stack << " on " << options.lcm_url << ", "
            << (options.key ? "commands signed (--key), " : "")
            << (checker ? std::string(options.plan_gate ? "references executed once found feasible by "
                                                        : "references checked by ") +
                              options.plan + ", "
                        : std::string());
  if (options.rate_hz > 0) {
    std::cerr << options.rate_hz << " Hz\n";
  } else {
    std::cerr << "one tick per state\n";
  }
  daemon.Run();
  std::cout << daemon.run_log().SummaryLine() << std::endl;
  return 0;
}
