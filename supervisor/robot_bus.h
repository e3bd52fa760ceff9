#pragma once
// The robot side of the bus, one implementation for wbc-sim and
// wbc-hwbridge: <prefix>COMMAND goes through a CommandInbox (checks, with
// the supervisor configuration's command_key authentication and the replay
// rule, the start guard, one owner) into the CommandSupervisor, <prefix>ESTOP into its
// e-stop, the base pose of every state into a FallDetector; it publishes
// <prefix>STATE and <prefix>SUPERVISOR (every 100 ms of robot time and at
// every change of mode), and says on stderr what changed (a rejection
// reason the first time it is seen, a fall, an e-stop and its reset).
//
// One period of the robot's loop:
//   bus.BeginPeriod(now, q, state)    the measured state; published
//   bus.PumpUntil(deadline, done)     commands and e-stops as they come
//   bus.EndPeriod()                   the reference to apply this period

#include <poll.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <ctime>
#include <optional>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "faults/fault_log.h"
#include "supervisor/message_auth.h"
#include "supervisor/command_inbox.h"
#include "supervisor/command_supervisor.h"
#include "supervisor/fall_detector.h"
#include "supervisor/state_stream_watch.h"
#include "wbc/estop_t.hpp"
#include "wbc/robot_state_t.hpp"
#include "wbc/supervisor_status_t.hpp"

namespace wbc::supervisor {

struct RobotBusConfig {
  std::string program;         // the stderr lines' prefix, e.g. "wbc-sim"
  std::string channel_prefix;  // e.g. "WBC_"
  std::vector<std::string> joint_names;  // the bus order
  SupervisorConfig supervisor;
  FallLimits fall;
  int64_t session = 0;  // every state's robot_state_t.session; 0: drawn at random
};

class RobotBus {
 public:
  // Subscribes on *lcm, which must outlive the bus. Throws
  // std::invalid_argument for a bad supervisor configuration.
  RobotBus(lcm::LCM* lcm, RobotBusConfig config);
  RobotBus(const RobotBus&) = delete;
  RobotBus& operator=(const RobotBus&) = delete;

  // Starts a period at robot time now_us (non-decreasing): q (n, rad) is the
  // measured joint position, which must stay valid until EndPeriod; state
  // (its base pose checked for a fall) is published on <prefix>STATE and
  // becomes the newest state a command may answer. Allocates only when the
  // encoding grows.
  // `state` gets this bus's session (robot_state_t.session) and, with a
  // key, its tag before it goes out.
  void BeginPeriod(int64_t now_us, const double* q, wbc::robot_state_t& state);
  // The session every published state carries: the configuration's, or
  // drawn at construction.
  int64_t session() const { return session_; }

  // Handles the messages that arrive before `deadline` (only those already
  // queued when deadline <= now), returning early when done() or *stop.
  // Only after the first BeginPeriod (an e-stop damps at the measured q).
  template <class Done>
  void PumpUntil(std::chrono::steady_clock::time_point deadline, Done done,
                 const volatile std::sig_atomic_t* stop);

  // The reference to apply until the next period; publishes the status when
  // it is due. No allocation once the status encoding has its size.
  const JointReference& EndPeriod();

  // Lockstep: answered() turns true when a command names state_seq.
  void ExpectAnswerTo(int64_t state_seq) { inbox_.ExpectAnswerTo(state_seq); }
  bool answered() const { return inbox_.answered(); }
  // The state published last was displaced on the bus by a forgery of this
  // session (state_stream_watch.h): its answer may never come.
  bool displaced() const { return stream_.displaced(); }
  // Its answer came all the same: forget the forgeries heard so far.
  void NoteAnswered() { stream_.Answered(); }
  const StateStreamWatch& stream() const { return stream_; }

  const CommandSupervisor& supervisor() const { return supervisor_; }
  const CommandInbox& inbox() const { return inbox_; }
  // The key's authenticator (it signs every state), or nullptr without one.
  const MessageAuthenticator* authenticator() const { return authenticator_ ? &*authenticator_ : nullptr; }
  const FallDetector& fall() const { return fall_; }
  // The last status published (or to be published).
  const wbc::supervisor_status_t& status() const { return status_; }
  // "commands=.. rejected=.. foreign=.. unauthenticated=.. replayed=..
  // expired_periods=.. fallen=.. estops=.. ignored=.. clamped=..
  // clamped_gains=.. forged_states=.. displaced=..", for the summary line
  // on exit.
  std::string SummaryFields() const;

 private:
  void OnCommand(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void OnEstop(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void FillStatus();

  lcm::LCM* lcm_;
  int64_t session_;
  RobotBusConfig config_;
  CommandSupervisor supervisor_;
  std::optional<MessageAuthenticator> authenticator_;  // with a key only
  CommandInbox inbox_;
  FallDetector fall_;
  faults::FaultLog faults_;  // what is neither a command nor a valid e-stop
  StateStreamWatch stream_;  // this session's states heard on the bus
  std::string state_channel_, status_channel_;
  std::vector<uint8_t> state_buffer_, status_buffer_;
  wbc::supervisor_status_t status_{};
  SupervisorMode last_mode_;
  int64_t now_us_ = 0;
  int64_t last_status_us_;
  const double* q_ = nullptr;
  int64_t malformed_estops_ = 0;
};

template <class Done>
void RobotBus::PumpUntil(std::chrono::steady_clock::time_point deadline, Done done,
                         const volatile std::sig_atomic_t* stop) {
  pollfd fd{lcm_->getFileno(), POLLIN, 0};
  while (!*stop && !done()) {
    const auto left = deadline - std::chrono::steady_clock::now();
    const int64_t left_ns = std::max<int64_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(left).count());
    timespec timeout{static_cast<time_t>(left_ns / 1000000000),
                     static_cast<long>(left_ns % 1000000000)};
    const int ready = ppoll(&fd, 1, &timeout, nullptr);
    if (ready > 0 && (fd.revents & POLLIN)) {
      if (lcm_->handle() != 0) return;
    } else if (ready == 0 || left_ns == 0) {
      return;  // deadline reached and nothing more queued
    }  // ready < 0: EINTR (a signal); the loop condition sees *stop
  }
}

}  // namespace wbc::supervisor
