#pragma once
// What wbc-viewer follows on the bus: the latest WBC_STATE, the torque
// limits of the latest WBC_STATUS and the targets of the WBC_REFERENCE
// messages. Messages that do not decode are counted, never shown.

#include <cstdint>
#include <string>

#include <lcm/lcm-cpp.hpp>

#include "viewer/logged_run.h"
#include "viewer/task_targets.h"

namespace wbc::viewer {

class BusFeed {
 public:
  // Subscribes on `lcm` (which must outlive it).
  BusFeed(lcm::LCM* lcm, const std::string& channel_prefix,
          std::map<std::string, std::string> base_links);

  // Handles the messages waiting, without blocking.
  void Poll();

  bool has_state() const { return has_state_; }
  const wbc::robot_state_t& state() const { return state_; }
  std::vector<JointLoad> Loads() const { return JointLoads(state_, limits_); }
  // The latest status's PredictedLoads.
  const std::vector<JointLoad>& predicted() const { return predicted_; }
  const TaskTargets& targets() const { return targets_; }
  int64_t states() const { return states_; }
  int64_t undecodable() const { return undecodable_; }

 private:
  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&);
  void OnStatus(const lcm::ReceiveBuffer* rbuf, const std::string&);
  void OnReference(const lcm::ReceiveBuffer* rbuf, const std::string&);

  lcm::LCM* lcm_;
  wbc::robot_state_t state_;
  bool has_state_ = false;
  TorqueLimits limits_;
  std::vector<JointLoad> predicted_;
  TaskTargets targets_;
  int64_t states_ = 0, undecodable_ = 0;
};

}  // namespace wbc::viewer
