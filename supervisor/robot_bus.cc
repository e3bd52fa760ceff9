#include "supervisor/robot_bus.h"

#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/random_id.h"

namespace wbc::supervisor {
namespace {

constexpr int64_t kStatusPeriodUs = 100000;

// A command answers one of the states of the last command expiry.
int64_t MaxStateAge(const SupervisorConfig& config) {
  const int64_t period_us = std::max<int64_t>(1, std::llround(config.dt_s * 1e6));
  return std::max<int64_t>(0, config.expiry_us / period_us);
}

}  // namespace

RobotBus::RobotBus(lcm::LCM* lcm, RobotBusConfig config)
    : lcm_(lcm),
      session_(config.session != 0 ? config.session : wbc::lcmtypes::RandomId()),
      config_(std::move(config)),
      supervisor_(config_.supervisor),
      authenticator_(config_.supervisor.command_key),
      inbox_(config_.joint_names, &supervisor_, MaxStateAge(config_.supervisor),
             authenticator_ ? &*authenticator_ : nullptr),
      fall_(config_.fall),
      faults_(config_.program, &std::cerr),
      stream_(session_, authenticator_ ? &*authenticator_ : nullptr),
      state_channel_(config_.channel_prefix + "STATE"),
      status_channel_(config_.channel_prefix + "SUPERVISOR"),
      last_mode_(supervisor_.mode()),
      last_status_us_(-kStatusPeriodUs) {
  lcm_->subscribe(config_.channel_prefix + "COMMAND", &RobotBus::OnCommand, this);
  lcm_->subscribe(config_.channel_prefix + "ESTOP", &RobotBus::OnEstop, this);
  lcm_->subscribe(state_channel_, &RobotBus::OnState, this);
}

void RobotBus::BeginPeriod(int64_t now_us, const double* q, wbc::robot_state_t& state) {
  now_us_ = now_us;
  state.session = session_;
  q_ = q;
  inbox_.SetNow(now_us, q);
  if (!fall_.fallen() && fall_.Update(state.base_position, state.base_orientation)) {
    supervisor_.SetFallen(q);
    std::fprintf(stderr,
                 "%s: the robot fell at t = %.3f s (base at %.3f m, started at %.3f m): "
                 "damping, commands ignored from now on\n",
                 config_.program.c_str(), static_cast<double>(now_us) * 1e-6,
                 state.base_position[2], fall_.start_height_m());
  }
  const int size = authenticator_ ? authenticator_->EncodeSigned(state, &state_buffer_)
                                  : wbc::lcmtypes::EncodeMessage(state, &state_buffer_);
  if (size > 0) {
    lcm_->publish(state_channel_, state_buffer_.data(), static_cast<unsigned>(state_buffer_.size()));
    inbox_.SetLastPublished(state.seq);
    stream_.Published(state.seq, state_buffer_);
  }
}

const JointReference& RobotBus::EndPeriod() {
  const JointReference& reference = supervisor_.Update(now_us_, q_);
  if (supervisor_.mode() != last_mode_ || now_us_ - last_status_us_ >= kStatusPeriodUs) {
    last_mode_ = supervisor_.mode();
    last_status_us_ = now_us_;
    FillStatus();
    if (wbc::lcmtypes::EncodeMessage(status_, &status_buffer_) > 0)
      lcm_->publish(status_channel_, status_buffer_.data(),
                    static_cast<unsigned>(status_buffer_.size()));
  }
  return reference;
}

void RobotBus::FillStatus() {
  status_.utime = now_us_;
  status_.mode = SupervisorModeCode(supervisor_.mode());
  status_.commands = inbox_.received();
  status_.rejected = inbox_.rejected();
  status_.foreign = inbox_.foreign();
  status_.unauthenticated = inbox_.unauthenticated();
  status_.replayed = inbox_.replayed();
  status_.ignored = supervisor_.ignored_commands();
  status_.clamped_commands = supervisor_.clamped_commands();
  status_.clamped_joints = supervisor_.clamped_joints();
  status_.clamped_gains = supervisor_.clamped_gains();
  status_.expired_periods = supervisor_.expired_periods();
  status_.estops = supervisor_.estops();
}

std::string RobotBus::SummaryFields() const {
  char text[400];
  std::snprintf(text, sizeof text,
                "commands=%" PRId64 " rejected=%" PRId64 " foreign=%" PRId64
                " unauthenticated=%" PRId64 " replayed=%" PRId64 " expired_periods=%" PRId64 " fallen=%d estops=%" PRId64 " ignored=%" PRId64
                " clamped=%" PRId64 " clamped_gains=%" PRId64 " forged_states=%" PRId64
                " displaced=%" PRId64,
                inbox_.received(), inbox_.rejected(), inbox_.foreign(),
                inbox_.unauthenticated(), inbox_.replayed(), supervisor_.expired_periods(), fall_.fallen() ? 1 : 0, supervisor_.estops(),
                supervisor_.ignored_commands(), supervisor_.clamped_commands(),
                supervisor_.clamped_gains(), stream_.forged(), stream_.displaced_states());
  return text;
}

void RobotBus::OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  stream_.HandlePayload(rbuf->data, static_cast<int>(rbuf->data_size));
}

void RobotBus::OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  const auto result = inbox_.HandlePayload(rbuf->data, static_cast<int>(rbuf->data_size));
  if (result.new_problem != nullptr)
    std::fprintf(stderr, "%s: %s: command rejected: %s\n", config_.program.c_str(),
                 channel.c_str(), result.new_problem->c_str());
}

// STOP damps and latches, RESET releases; each goes to stderr with its
// reason, a malformed payload once.
void RobotBus::OnEstop(const lcm::ReceiveBuffer* rbuf, const std::string& channel) {
  wbc::estop_t msg;
  const char* program = config_.program.c_str();
  if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &msg) !=
      wbc::lcmtypes::DecodeStatus::kOk) {
    if (malformed_estops_++ == 0)
      std::fprintf(stderr, "%s: %s: payload is not a wbc.estop_t; ignored\n", program,
                   channel.c_str());
    return;
  }
  const double t = static_cast<double>(now_us_) * 1e-6;
  const bool latched = supervisor_.mode() == SupervisorMode::kEstopDamp;
  if (msg.action == wbc::estop_t::ACTION_STOP) {
    supervisor_.SetEstop(q_);
    if (!latched)  // a repeated STOP changes nothing
      std::fprintf(stderr, "%s: e-stop at t = %.3f s (%s): damping until a reset\n", program, t,
                   msg.reason.c_str());
  } else if (msg.action == wbc::estop_t::ACTION_RESET) {
    supervisor_.ResetEstop(q_);
    if (latched)
      std::fprintf(stderr,
                   "%s: e-stop reset at t = %.3f s (%s): holding the measured position until a "
                   "command\n",
                   program, t, msg.reason.c_str());
  } else {
    // Counted; on stderr rate-limited (a flood of them is bounded).
    faults_.Report("unknown_estop_action", channel + ": unknown action " +
                                               std::to_string(static_cast<int>(msg.action)) + "; ignored");
  }
}

}  // namespace wbc::supervisor
