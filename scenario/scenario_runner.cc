#include "scenario/scenario_runner.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <csignal>
#include <cstring>
#include <limits>
#include <memory>
#include <optional>
#include <ostream>
#include <unordered_map>
#include <utility>

#include <lcm/lcm-cpp.hpp>

#include "faults/fault_log.h"
#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/random_id.h"
#include "model/self_collision_geometry.h"
#include "lcmtypes/lcm_url.h"
#include "scenario/child_process.h"
#include "scenario/receive_failures.h"
#include "scenario/scenario_player.h"
#include "scenario/settle_speeds.h"
#include "scenario/source_filter.h"
#include "scenario/state_kinematics.h"
#include "supervisor/message_auth.h"

namespace wbc::scenario {

static_assert(kStatusSolved == wbc::controller_status_t::STATUS_SOLVED, "status constants");
static_assert(kStatusRelaxed == wbc::controller_status_t::STATUS_RELAXED, "status constants");
static_assert(kRowOff == wbc::controller_status_t::TORQUE_ROW_OFF, "row constants");
static_assert(kRowFree == wbc::controller_status_t::TORQUE_ROW_FREE, "row constants");
static_assert(kRowLower == wbc::controller_status_t::TORQUE_ROW_LOWER, "row constants");
static_assert(kRowUpper == wbc::controller_status_t::TORQUE_ROW_UPPER, "row constants");
static_assert(kRowStatic == wbc::controller_status_t::TORQUE_ROW_STATIC, "row constants");
static_assert(kRowRelaxed == wbc::controller_status_t::TORQUE_ROW_RELAXED, "row constants");

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void OnStopSignal(int) { g_stop = 1; }

using Clock = std::chrono::steady_clock;

int64_t WallMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double SteadySeconds() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

// The children's ids: drawn when the runner starts them, 0 (follow the
// first heard) when it attaches.
struct ChildIds {
  int64_t session = 0;  // the robot side's (--session)
  int64_t sender = 0;   // wbcd's (--sender)
};

// A log's counts by kind, first seen first.
std::vector<IgnoredCount> Counts(const faults::FaultLog& log) {
  std::vector<IgnoredCount> out;
  for (int i = 0; i < log.num_kinds(); ++i) out.push_back({log.kind(i), log.count(i)});
  return out;
}

// What a status says, in the record's joint and constraint order.
struct StatusInfo {
  std::vector<int8_t> level_status;
  bool relaxed = false;
  int8_t mode = 0;
  std::string fault;
  double trajectory_rate = kNaN;
  std::vector<double> tau_predicted, tau_limit_min, tau_limit_max, tau_min, tau_max;
  std::vector<int8_t> torque_row, torque_fault;
  std::vector<int> constraint_binding;
  std::vector<RefusedReference> refused_references;
};

// The entries of `names` as indices into `order` (-1: not there).
std::vector<int> MapNames(const std::vector<std::string>& names,
                          const std::vector<std::string>& order) {
  std::vector<int> out;
  for (const auto& n : names) out.push_back(IndexOf(order, n));
  return out;
}

// Copies a per-joint (or per-constraint) status array into record order:
// out[map[i]] = in[i] for the listed entries, `fill` elsewhere.
template <class T, class U>
void Scatter(const std::vector<U>& in, const std::vector<int>& map, std::size_t n, T fill,
             std::vector<T>* out) {
  out->assign(n, fill);
  for (std::size_t i = 0; i < in.size() && i < map.size(); ++i)
    if (map[i] >= 0) (*out)[static_cast<std::size_t>(map[i])] = static_cast<T>(in[i]);
}

// Receives the four channels, logs them, and builds the samples from the
// states and statuses of the run's own children (source_filter.h); the
// others are counted by kind, and said on progress rate-limited.
class Recorder {
 public:
  Recorder(const ScenarioConfig& config, const RunConfig& run, model::RobotModel* robot,
           lcm::LCM* lcm, lcm::LogFile* log, ChildIds ids, std::ostream* progress,
           const std::optional<supervisor::CommandKey>& key)
      : config_(config),
        lcm_(lcm),
        log_(log),
        robot_(robot),
        kinematics_(robot, config.tracked_tasks, config.foot_frames),
        self_collision_(*robot),
        player_(config.tracked_tasks, RunSteps(config, run)),
        lockstep_(config.sim_mode == "lockstep"),
        filter_(*robot, ids.session, ids.sender),
        progress_(progress),
        ignored_states_("  ignored " + config.channel_prefix + "STATE", progress),
        ignored_statuses_("  ignored " + config.channel_prefix + "STATUS", progress),
        speeds_(config.settle_filter_s) {
    if (key) authenticator_.emplace(*key);
    record_.name = run.name;
    record_.joint_names = robot->joint_names();
    for (const auto& j : record_.joint_names) {
      const auto& joints = robot->description().joints;
      double effort = kNaN;
      for (const auto& d : joints)
        if (d.name == j) effort = d.limits.effort;
      record_.joint_effort.push_back(effort);
    }
    for (const auto& t : config.tracked_tasks) record_.task_names.push_back(t.task);
    record_.foot_frames = config.foot_frames;
    record_.constraint_names = config.stack_names.constraints;
    for (int p = 0; p < self_collision_.num_pairs(); ++p)
      record_.self_pairs.push_back(self_collision_.PairName(p));
    state_channel_ = config.channel_prefix + "STATE";
    status_channel_ = config.channel_prefix + "STATUS";
    reference_channel_ = config.channel_prefix + "REFERENCE";
    ack_channel_ = config.channel_prefix + "STATE_ACK";
  }

  void OnMessage(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = rbuf->recv_utime;
    event.channel = channel;
    event.datalen = static_cast<int32_t>(rbuf->data_size);
    event.data = rbuf->data;
    if (log_->writeEvent(&event) != 0 && error_.empty()) error_ = "writing the LCM log failed";
    if (!error_.empty()) return;
    try {
      if (channel == status_channel_) OnStatus(rbuf);
      else if (channel == state_channel_) OnState(rbuf);
    } catch (const std::exception& e) {
      error_ = e.what();
    }
  }

  bool started() const { return started_; }
  bool seen_status() const { return seen_status_; }
  bool seen_state() const { return seen_state_; }
  bool finished() const { return finished_; }
  const std::string& error() const { return error_; }
  int bad_messages() const { return bad_messages_; }
  int current_step() const { return player_.current_step(); }
  bool last_status_arrived() const {
    return record_.samples.empty() || statuses_.count(record_.samples.back().seq) > 0;
  }
  // "; ignored: 12 WBC_STATE, 3 WBC_STATUS" (empty when none), for the
  // reasons a run did not start.
  std::string IgnoredNote() const {
    if (ignored_states_.total() + ignored_statuses_.total() == 0) return "";
    return "; ignored: " + std::to_string(ignored_states_.total()) + " " + state_channel_ + ", " +
           std::to_string(ignored_statuses_.total()) + " " + status_channel_ +
           " (not from the run's children, or not continuing their stream)";
  }

  RunRecord Finish() {
    for (auto& s : record_.samples) {
      const auto it = statuses_.find(s.seq);
      if (it == statuses_.end()) continue;
      StatusInfo& info = it->second;
      s.has_status = true;
      s.level_status = std::move(info.level_status);
      s.relaxed = info.relaxed;
      s.mode = info.mode;
      s.fault = std::move(info.fault);
      s.trajectory_rate = info.trajectory_rate;
      s.tau_predicted = std::move(info.tau_predicted);
      s.tau_limit_min = std::move(info.tau_limit_min);
      s.tau_limit_max = std::move(info.tau_limit_max);
      s.tau_min = std::move(info.tau_min);
      s.tau_max = std::move(info.tau_max);
      s.torque_row = std::move(info.torque_row);
      s.torque_fault = std::move(info.torque_fault);
      s.constraint_binding = std::move(info.constraint_binding);
      s.refused_references = std::move(info.refused_references);
    }
    record_.marks = player_.marks();
    record_.ignored_states = Counts(ignored_states_);
    record_.ignored_statuses = Counts(ignored_statuses_);
    return std::move(record_);
  }

 private:
  // A state is handled (recorded, the script advanced, references sent,
  // acknowledged) once wbcd's status answering it has arrived, or, when that
  // status is lost or late, when the next state arrives. The start (t = 0 at
  // the first state wbcd answered) and the state each reference answers then
  // do not depend on how the processes' messages interleave.
  void OnStatus(const lcm::ReceiveBuffer* rbuf) {
    if (lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &status_) !=
        lcmtypes::DecodeStatus::kOk) {
      ++bad_messages_;
      return;
    }
    if (authenticator_ && !authenticator_->Verify(status_, rbuf->data, static_cast<int>(rbuf->data_size))) {
      ignored_statuses_.Report(SourceFilter::kUnauthenticated, "status for state seq " + std::to_string(status_.state_seq) +
                                                      " without a valid tag of --key's key");
      return;
    }
    const bool knew = filter_.knows_sender();
    const int64_t seq = status_.state_seq;
    if (const char* kind = filter_.JudgeStatus(status_, AnswersTakenState(seq) || AnswersNextStates(seq),
                                               OneStatusPerState() && statuses_.count(seq) > 0, &why_)) {
      ignored_statuses_.Report(kind, why_);
      return;
    }
    if (!knew && progress_)
      *progress_ << "  following wbcd's sender " << filter_.sender() << " (the first "
                 << status_channel_ << " heard that answers a state taken)" << std::endl;
    seen_status_ = true;
    if (status_.joint_name != status_joints_) {
      status_joints_ = status_.joint_name;
      joint_map_ = MapNames(status_joints_, record_.joint_names);
    }
    if (status_.constraint_name != status_constraints_) {
      status_constraints_ = status_.constraint_name;
      constraint_map_ = MapNames(status_constraints_, record_.constraint_names);
    }
    const std::size_t n = record_.joint_names.size();
    StatusInfo info;
    info.level_status = status_.level_status;
    info.relaxed = status_.relaxed;
    info.mode = status_.mode;
    info.fault = status_.fault;
    info.trajectory_rate = status_.trajectory_rate;
    Scatter(status_.tau_predicted, joint_map_, n, kNaN, &info.tau_predicted);
    Scatter(status_.tau_limit_min, joint_map_, n, kNaN, &info.tau_limit_min);
    Scatter(status_.tau_limit_max, joint_map_, n, kNaN, &info.tau_limit_max);
    Scatter(status_.tau_min, joint_map_, n, kNaN, &info.tau_min);
    Scatter(status_.tau_max, joint_map_, n, kNaN, &info.tau_max);
    Scatter(status_.torque_row, joint_map_, n, kRowOff, &info.torque_row);
    Scatter(status_.torque_fault, joint_map_, n, int8_t{0}, &info.torque_fault);
    Scatter(status_.constraint_binding, constraint_map_, record_.constraint_names.size(), -1,
            &info.constraint_binding);
    for (int i = 0; i < status_.num_references; ++i)
      if (!status_.reference_accepted[i])
        info.refused_references.push_back({status_.reference_task[i], status_.reference_error[i]});
    // At most one entry per state taken (AnswersTakenState) or about to be
    // (AnswersNextStates, kStatusesAhead of them), the first.
    statuses_[status_.state_seq] = std::move(info);
    if (pending_ && status_.state_seq == state_.seq) HandleState();
  }

  void OnState(const lcm::ReceiveBuffer* rbuf) {
    if (lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &incoming_) !=
        lcmtypes::DecodeStatus::kOk) {
      ++bad_messages_;
      return;
    }
    const bool knew = filter_.knows_session();
    if (authenticator_ && !authenticator_->Verify(incoming_, rbuf->data, static_cast<int>(rbuf->data_size))) {
      ignored_states_.Report(SourceFilter::kUnauthenticated,
                             "state seq " + std::to_string(incoming_.seq) + " without a valid tag of --key's key");
      return;
    }
    if (const char* kind = filter_.JudgeState(incoming_, SteadySeconds(), &why_)) {
      // The robot side itself runs another robot than the scenario's (its
      // first states do not fit the model): throws with the difference, and
      // the run aborts. Once one of its states was taken, a misfit with its
      // session is a forgery (a copy of a state heard), ignored like others.
      if (kind == SourceFilter::kMalformed && knew && !seen_state_ && incoming_.session == filter_.session())
        kinematics_.CheckJointNames(incoming_);
      ignored_states_.Report(kind, why_);
      return;
    }
    if (!knew && progress_)
      *progress_ << "  following the robot side's session " << filter_.session() << " (the first "
                 << state_channel_ << " heard)" << std::endl;
    seen_state_ = true;
    if (pending_) HandleState();  // its status did not come in time
    std::swap(state_, incoming_);
    pending_ = true;
    // Its status may have come first (LCM delivered the status, a single
    // datagram, before the state's last fragment).
    if (statuses_.count(state_.seq) > 0) HandleState();
  }

  // wbcd answers each state once, unless it ticks on a timer (daemon
  // rate_hz: several ticks, so statuses, may answer one state; the last
  // is kept then).
  bool OneStatusPerState() const { return config_.daemon_rate_hz <= 0; }

  // Whether seq is that of a state taken: the one handled now or next, or a
  // recorded one (in increasing seq: the filter's stream grows).
  // Whether seq is that of one of the next kStatusesAhead states, whose
  // status can arrive before the state itself.
  static constexpr int64_t kStatusesAhead = 4;
  bool AnswersNextStates(int64_t seq) const {
    return seen_state_ && seq > state_.seq && seq <= state_.seq + kStatusesAhead;
  }

  bool AnswersTakenState(int64_t seq) const {
    if (seen_state_ && seq == state_.seq) return true;
    const auto& samples = record_.samples;
    const auto it = std::lower_bound(samples.begin(), samples.end(), seq,
                                     [](const Sample& s, int64_t v) { return s.seq < v; });
    return it != samples.end() && it->seq == seq;
  }

  void HandleState() {
    pending_ = false;
    RecordState(statuses_.count(state_.seq) > 0);
    if (lockstep_) Acknowledge();
  }

  // msg into buffer_, signed with --key when there is one; its size or -1.
  template <class Msg>
  int Encode(const Msg& msg) {
    return authenticator_ ? authenticator_->EncodeSigned(msg, &buffer_) : lcmtypes::EncodeMessage(msg, &buffer_);
  }

  // wbc-sim --lockstep-ack waits for this before its next state, so the
  // references just published reach wbcd before that state does.
  void Acknowledge() {
    ack_.utime = state_.utime;
    ack_.state_seq = state_.seq;
    if (Encode(ack_) < 0) throw std::logic_error("cannot encode a state_ack_t");
    lcm_->publish(ack_channel_, buffer_.data(), static_cast<unsigned int>(buffer_.size()));
  }

  void RecordState(bool answered) {
    if (finished_) return;
    if (!started_) {
      if (!answered) {
        ++record_.num_states_before_start;
        return;
      }
      started_ = true;
      utime0_ = state_.utime;
    }
    kinematics_.Update(state_);
    const int n_tasks = static_cast<int>(config_.tracked_tasks.size());
    obs_.t_s = 1e-6 * static_cast<double>(state_.utime - utime0_);
    obs_.task_pose.resize(static_cast<std::size_t>(n_tasks));
    for (int i = 0; i < n_tasks; ++i) obs_.task_pose[static_cast<std::size_t>(i)] = kinematics_.TaskPose(i);
    speeds_.Update(state_);
    obs_.max_joint_speed = speeds_.max_joint_speed();
    obs_.fastest_joint =
        record_.joint_names.empty() ? "" : record_.joint_names[speeds_.fastest_joint()];
    obs_.base_speed = speeds_.base_speed();
    refs_.clear();
    finished_ = player_.Advance(obs_, &refs_);
    if (player_.aborted() && error_.empty()) error_ = player_.abort_reason();
    for (auto& ref : refs_) {
      ref.utime = WallMicros();
      if (Encode(ref) < 0)
        throw std::runtime_error(std::string("cannot encode a reference: ") +
                                 lcmtypes::ArraySizeError(ref));
      lcm_->publish(reference_channel_, buffer_.data(), static_cast<unsigned int>(buffer_.size()));
    }
    Sample s;
    s.t_s = obs_.t_s;
    s.utime = state_.utime;
    s.seq = state_.seq;
    s.q = state_.q;
    s.qd = state_.qd;
    s.tau = state_.tau;
    for (int i = 0; i < 3; ++i) s.base_position[i] = state_.base_position[i];
    for (int i = 0; i < n_tasks; ++i) {
      TaskSample task;
      const Eigen::Vector3d p_ref = player_.ReferencePosition(i, obs_.t_s);
      const Eigen::Quaterniond quat_ref = player_.ReferenceOrientation(i, obs_.t_s);
      const Eigen::Isometry3d& X = obs_.task_pose[static_cast<std::size_t>(i)];
      const Eigen::Quaterniond quat(X.linear());
      for (int k = 0; k < 3; ++k) {
        task.p_ref[k] = p_ref[k];
        task.p[k] = X.translation()[k];
      }
      const double wxyz_ref[4] = {quat_ref.w(), quat_ref.x(), quat_ref.y(), quat_ref.z()};
      const double wxyz[4] = {quat.w(), quat.x(), quat.y(), quat.z()};
      for (int k = 0; k < 4; ++k) {
        task.quat_ref[k] = wxyz_ref[k];
        task.quat[k] = wxyz[k];
      }
      s.tasks.push_back(task);
    }
    // Every pair's exact distance (no cut-off), so that the least is known.
    self_collision_.Update(*robot_, std::numeric_limits<double>::infinity());
    const auto& distances = self_collision_.distances();
    for (int p = 0; p < self_collision_.num_pairs(); ++p) {
      const double d = distances[static_cast<std::size_t>(p)].distance_m;
      if (d < 0.0) ++s.self_contacts;
      if (d < s.self_distance_m) {
        s.self_distance_m = d;
        s.self_pair = p;
      }
    }
    const int n_feet = static_cast<int>(config_.foot_frames.size());
    if (feet0_.empty())
      for (int f = 0; f < n_feet; ++f) feet0_.push_back(kinematics_.FootPosition(f));
    for (int f = 0; f < n_feet; ++f) {
      const Eigen::Vector3d d = kinematics_.FootPosition(f) - feet0_[static_cast<std::size_t>(f)];
      s.foot_slip.push_back(std::hypot(d.x(), d.y()));
    }
    record_.samples.push_back(std::move(s));
  }

  const ScenarioConfig& config_;
  lcm::LCM* lcm_;
  lcm::LogFile* log_;
  model::RobotModel* robot_;
  StateKinematics kinematics_;
  model::SelfCollisionGeometry self_collision_;
  ScenarioPlayer player_;
  RunRecord record_;
  const bool lockstep_;
  SourceFilter filter_;
  std::ostream* progress_;
  faults::FaultLog ignored_states_, ignored_statuses_;  // by kind; progress lines rate-limited
  std::string why_;  // why the message at hand is ignored
  std::string state_channel_, status_channel_, reference_channel_, ack_channel_;
  wbc::robot_state_t state_{};     // the state handled now or next (once seen_state_)
  wbc::robot_state_t incoming_{};  // decoding target
  bool pending_ = false;           // state_ not handled yet
  std::optional<supervisor::MessageAuthenticator> authenticator_;  // with --key
  wbc::state_ack_t ack_{};
  wbc::controller_status_t status_{};
  Observation obs_;
  SettleSpeeds speeds_;  // the settle steps' (low-passed) speeds
  std::vector<wbc::task_reference_t> refs_;
  std::vector<uint8_t> buffer_;
  std::vector<Eigen::Vector3d> feet0_;
  std::unordered_map<int64_t, StatusInfo> statuses_;
  // The last status's joint and constraint names and where they go in the
  // record (a status may list other joints, or fewer, than the model).
  std::vector<std::string> status_joints_, status_constraints_;
  std::vector<int> joint_map_, constraint_map_;
  // seen_*: a message of the run's children taken.
  bool seen_status_ = false, seen_state_ = false, started_ = false, finished_ = false;
  int64_t utime0_ = 0;
  int bad_messages_ = 0;
  std::string error_;
};

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g s", s);
  return buf;
}

void Say(const RunnerOptions& o, const std::string& line) {
  if (o.progress) *o.progress << line << std::endl;
}

}  // namespace

void InstallStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = OnStopSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool StopRequested() { return g_stop != 0; }

// The robot side of a run, started in this order: wbc-sim; or, with the
// bridge target, wbc-robot-emulator (its hidden ground truth in
// RUN.truth.csv) and wbc-hwbridge on the UDP ports link_port, link_port + 1.
std::vector<std::unique_ptr<ChildProcess>> RobotSideChildren(const ScenarioConfig& config,
                                                             const RunConfig& run,
                                                             const RunnerOptions& options,
                                                             int64_t session) {
  const std::string base = options.out_dir + "/" + run.name;
  std::vector<std::unique_ptr<ChildProcess>> children;
  if (options.target == Target::kSim) {
    std::vector<std::string> sargs{options.sim_bin, "--" + config.sim_mode, "--lcm-url",
                                   options.lcm_url, "--channel-prefix", config.channel_prefix,
                                   "--mjcf", config.mjcf, "--session", std::to_string(session)};
    if (config.sim_mode == "lockstep") sargs.push_back("--lockstep-ack");
    if (!options.key_file.empty()) sargs.insert(sargs.end(), {"--key", options.key_file});
    sargs.insert(sargs.end(), config.sim_args.begin(), config.sim_args.end());
    children.push_back(std::make_unique<ChildProcess>(sargs, base + ".sim.log"));
    return children;
  }
  const std::string robot = "127.0.0.1:" + std::to_string(options.link_port);
  const std::string bridge = "127.0.0.1:" + std::to_string(options.link_port + 1);
  std::vector<std::string> eargs{options.emulator_bin, "--mjcf", config.mjcf, "--urdf", config.urdf,
                                 "--listen", robot, "--bridge", bridge, "--truth",
                                 base + ".truth.csv"};
  eargs.insert(eargs.end(), options.emulator_args.begin(), options.emulator_args.end());
  children.push_back(std::make_unique<ChildProcess>(eargs, base + ".robot.log"));
  std::vector<std::string> bargs{options.bridge_bin, "--lcm-url", options.lcm_url,
                                 "--channel-prefix", config.channel_prefix, "--urdf", config.urdf,
                                 "--srdf", config.srdf, "--mjcf", config.mjcf, "--listen", bridge,
                                 "--robot", robot, "--session", std::to_string(session)};
  if (!options.key_file.empty()) bargs.insert(bargs.end(), {"--key", options.key_file});
  children.push_back(std::make_unique<ChildProcess>(bargs, base + ".bridge.log"));
  return children;
}

RunRecord ExecuteRun(const ScenarioConfig& config, const RunConfig& run, model::RobotModel* robot,
                     const RunnerOptions& options) {
  const auto wall0 = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - wall0).count(); };
  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(options.lcm_url));
  if (!lcm.good())
    throw std::runtime_error("cannot open LCM at '" + options.lcm_url +
                             "' (for udpm:// the host needs a multicast route, e.g. "
                             "`ip route add 224.0.0.0/4 dev lo`)");
  const std::string log_path = options.out_dir + "/" + run.name + ".lcmlog";
  lcm::LogFile log(log_path, "w");
  if (!log.good()) throw std::runtime_error(log_path + ": cannot open the LCM log for writing");

  const bool attach = options.attach || config.attach;
  ChildIds ids;
  if (!attach) ids = {lcmtypes::RandomId(), lcmtypes::RandomId()};
  Recorder recorder(config, run, robot, &lcm, &log, ids, options.progress, options.key);
  for (const char* suffix : {"STATE", "COMMAND", "REFERENCE", "STATUS", "SUPERVISOR", "BRIDGE"})
    lcm.subscribe(config.channel_prefix + suffix, &Recorder::OnMessage, &recorder);

  std::string abort_reason;
  std::unique_ptr<ChildProcess> daemon;
  std::vector<std::unique_ptr<ChildProcess>> robot_side;  // wbc-sim, or the emulator and bridge
  if (!attach) {
    try {
      std::vector<std::string> dargs{options.daemon_bin, "--stack", RunStack(config, run), "--lcm-url",
                                     options.lcm_url, "--channel-prefix", config.channel_prefix,
                                     "--sender", std::to_string(ids.sender), "--session",
                                     std::to_string(ids.session)};
      if (!options.key_file.empty()) dargs.insert(dargs.end(), {"--key", options.key_file});
      if (config.daemon_rate_hz > 0) {
        dargs.push_back("--rate");
        dargs.push_back(std::to_string(config.daemon_rate_hz));
      }
      if (!config.daemon_plan.empty()) dargs.insert(dargs.end(), {"--plan", config.daemon_plan});
      dargs.insert(dargs.end(), config.daemon_args.begin(), config.daemon_args.end());
      daemon = std::make_unique<ChildProcess>(dargs, options.out_dir + "/" + run.name + ".daemon.log");
      Say(options, "  started " + daemon->CommandLine());
      // Let the daemon come up and subscribe before the sim's first state.
      const auto ready = Clock::now() + std::chrono::duration<double>(config.daemon_startup_s);
      while (Clock::now() < ready && daemon->Running() && !StopRequested()) lcm.handleTimeout(20);
      if (!daemon->Running())
        throw std::runtime_error(daemon->name() + " " + daemon->ExitDescription() +
                                 " at start-up; see " + options.out_dir + "/" + run.name +
                                 ".daemon.log");
      for (auto& child : RobotSideChildren(config, run, options, ids.session))
        robot_side.push_back(std::move(child));
      for (const auto& child : robot_side) Say(options, "  started " + child->CommandLine());
    } catch (const std::exception& e) {
      abort_reason = e.what();
    }
  } else {
    Say(options, "  attaching to a running robot side and wbcd on " + options.lcm_url +
                     ": following the first session and sender heard");
  }

  bool finishing = false;
  double finish_wall = 0.0;
  ReceiveFailures receive_failures;
  while (abort_reason.empty()) {
    if (StopRequested()) {
      abort_reason = "stopped by a signal (SIGINT / SIGTERM)";
      break;
    }
    if (!recorder.error().empty()) {
      abort_reason = recorder.error();
      break;
    }
    std::vector<ChildProcess*> children{daemon.get()};
    for (const auto& child : robot_side) children.push_back(child.get());
    for (ChildProcess* child : children) {
      if (child && !child->Running() && abort_reason.empty())
        abort_reason = child->name() + " " + child->ExitDescription() + " during the run; see " +
                       child->log_path();
    }
    if (!abort_reason.empty()) break;
    const double t = elapsed();
    if (t > config.timeout_s) {
      abort_reason = "wall-clock timeout of " + Seconds(config.timeout_s) +
                     " (timeout_s) at step " + std::to_string(recorder.current_step()) +
                     " of the run's script";
      break;
    }
    if (!recorder.started() && t > config.startup_timeout_s) {
      abort_reason = "no start within startup_timeout_s = " +
                     Seconds(config.startup_timeout_s) + ": " +
                     (recorder.seen_state() ? "WBC_STATE seen" : "no WBC_STATE") + ", " +
                     (recorder.seen_status() ? "WBC_STATUS seen" : "no WBC_STATUS") +
                     " on " + config.channel_prefix + "* at " + options.lcm_url +
                     recorder.IgnoredNote();
      break;
    }
    if (recorder.finished() && !finishing) {
      finishing = true;
      finish_wall = t;
    }
    if (finishing && (recorder.last_status_arrived() || t - finish_wall > 1.0)) break;
    // Drain everything that has arrived before the next round of checks:
    // the lockstep pair produces thousands of messages a second.
    int rc = lcm.handleTimeout(50);
    for (int drained = 0; rc > 0 && drained < 10000; ++drained) rc = lcm.handleTimeout(0);
    // A signal interrupts the wait (EINTR): the loop's first check reports
    // it. Other failures are retried; only a run of them aborts.
    if (rc < 0 && !StopRequested() && receive_failures.Failed(rc)) {
      abort_reason = "LCM receive failed " + std::to_string(receive_failures.in_a_row()) +
                     " times in a row (" + std::strerror(errno) + ")";
      break;
    }
    if (rc >= 0) receive_failures.Failed(rc);
  }
  // Stop the robot side first (the bridge before the emulator) so that the
  // daemon sees no more states.
  std::vector<ChildProcess*> stop_order;
  for (auto it = robot_side.rbegin(); it != robot_side.rend(); ++it) stop_order.push_back(it->get());
  stop_order.push_back(daemon.get());
  for (ChildProcess* child : stop_order) {
    if (!child) continue;
    if (!child->Stop(config.stop_grace_s))
      Say(options, "  " + child->name() + " ignored SIGTERM for " +
                       Seconds(config.stop_grace_s) + "; killed");
  }
  RunRecord record = recorder.Finish();
  record.wall_time_s = elapsed();
  if (!abort_reason.empty()) {
    record.aborted = true;
    record.abort_reason = abort_reason;
  }
  if (recorder.bad_messages() > 0)
    Say(options, "  " + std::to_string(recorder.bad_messages()) + " malformed messages ignored");
  return record;
}

}  // namespace wbc::scenario
