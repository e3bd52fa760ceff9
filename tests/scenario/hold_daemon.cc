// Test support: a stand-in for wbcd that only holds. For every WBC_STATE it
// publishes a MODE_TRACK joint_command_t to the first state's joint
// positions (the sim's default gains: kp 300, kd 5; 20, 0.5 for the
// forearm and wrist joints) answering it and a
// controller_status_t with one SOLVED level, so that wbc-scenario can be
// tested end to end against the real wbc-sim before (or without) the real
// daemon. The status also carries a stand-in torque constraint, its joints
// listed in the reverse of the state's order (the runner matches them by
// name): tau_predicted the command's PD torque kp (q_hold - q) - kd qd;
// nominal limits +-15 N m for the knees (LKneeSag, RKneeSag), +-50 (the
// URDF effort) for the others; bounds in force 0.85 of them; torque_row
// UPPER / LOWER where the prediction is beyond a bound, FREE otherwise; no
// faults; one constraint, torque_limits, binding on as many joints;
// trajectory_rate 1; sender the --sender id. Accepts wbcd's command line
// (--stack, --lcm-url, --rate, --channel-prefix, --sender, --session); --stack, --session and
// --rate are ignored. Stops on SIGTERM / SIGINT.

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "lcmtypes/lcm_url.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
extern "C" void OnSignal(int) { g_stop = 1; }

class Holder {
 public:
  Holder(lcm::LCM* lcm, std::string prefix, int64_t sender)
      : lcm_(lcm), prefix_(std::move(prefix)), sender_(sender) {}

  void OnState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (wbc::lcmtypes::DecodeMessage(rbuf->data, static_cast<int>(rbuf->data_size), &state_) !=
        wbc::lcmtypes::DecodeStatus::kOk)
      return;
    wbc::joint_command_t cmd{};
    cmd.utime = state_.utime;
    cmd.seq = ++seq_;
    cmd.state_seq = state_.seq;
    cmd.num_joints = state_.num_joints;
    cmd.joint_name = state_.joint_name;
    if (q_hold_.empty()) q_hold_ = state_.q;
    cmd.q_ref = q_hold_;
    cmd.qd_ref.assign(state_.q.size(), 0.0);
    cmd.tau_ff.assign(state_.q.size(), 0.0);
    cmd.kp.assign(state_.q.size(), 300.0);
    cmd.kd.assign(state_.q.size(), 5.0);
    for (std::size_t j = 0; j < state_.joint_name.size(); ++j) {
      const std::string& n = state_.joint_name[j];
      if (n.find("Wrj") != std::string::npos || n.find("ForearmPlate") != std::string::npos) {
        cmd.kp[j] = 20.0;
        cmd.kd[j] = 0.5;
      }
    }
    cmd.mode = wbc::joint_command_t::MODE_TRACK;
    wbc::controller_status_t st{};
    st.utime = state_.utime;
    st.sender = sender_;
    st.seq = seq_;
    st.state_seq = state_.seq;
    st.mode = cmd.mode;
    st.tick_time_us = 0.0;
    st.num_levels = 1;
    st.level_time_us = {0.0};
    st.level_status = {wbc::controller_status_t::STATUS_SOLVED};
    st.level_iterations = {0};
    st.relaxed = false;
    const int n = state_.num_joints;
    st.num_joints = n;
    int binding = 0;
    for (int i = n - 1; i >= 0; --i) {
      const auto j = static_cast<std::size_t>(i);
      const std::string& name = state_.joint_name[j];
      const double limit = name == "LKneeSag" || name == "RKneeSag" ? 15.0 : 50.0;
      const double predicted = cmd.kp[j] * (q_hold_[j] - state_.q[j]) - cmd.kd[j] * state_.qd[j];
      st.joint_name.push_back(name);
      st.tau_predicted.push_back(predicted);
      st.tau_limit_min.push_back(-limit);
      st.tau_limit_max.push_back(limit);
      st.tau_min.push_back(-0.85 * limit);
      st.tau_max.push_back(0.85 * limit);
      const int8_t row = predicted > 0.85 * limit    ? wbc::controller_status_t::TORQUE_ROW_UPPER
                         : predicted < -0.85 * limit ? wbc::controller_status_t::TORQUE_ROW_LOWER
                                                     : wbc::controller_status_t::TORQUE_ROW_FREE;
      binding += row != wbc::controller_status_t::TORQUE_ROW_FREE;
      st.torque_row.push_back(row);
      st.torque_fault.push_back(0);
    }
    st.trajectory_rate = 1.0;
    st.num_constraints = 1;
    st.constraint_name = {"torque_limits"};
    st.constraint_enabled = {true};
    st.constraint_binding = {binding};
    st.num_tasks = 0;
    st.num_references = 0;  // references are not taken (none acknowledged)
    // wbcd's order: the command, then the status.
    if (wbc::lcmtypes::EncodeMessage(cmd, &buffer_) > 0)
      lcm_->publish(prefix_ + "COMMAND", buffer_.data(), static_cast<unsigned>(buffer_.size()));
    if (wbc::lcmtypes::EncodeMessage(st, &buffer_) > 0)
      lcm_->publish(prefix_ + "STATUS", buffer_.data(), static_cast<unsigned>(buffer_.size()));
  }

 private:
  lcm::LCM* lcm_;
  std::string prefix_;
  int64_t sender_;
  wbc::robot_state_t state_{};
  int64_t seq_ = 0;
  std::vector<double> q_hold_;
  std::vector<uint8_t> buffer_;
};

}  // namespace

int main(int argc, char** argv) {
  std::string url = "udpm://239.255.76.67:7667?ttl=0", prefix = "WBC_";
  int64_t sender = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--lcm-url") url = argv[i + 1];
    else if (a == "--channel-prefix") prefix = argv[i + 1];
    else if (a == "--sender") sender = std::strtoll(argv[i + 1], nullptr, 0);
    else if (a != "--stack" && a != "--rate" && a != "--session") {
      std::cerr << "hold_daemon: unknown option " << a << "\n";
      return 2;
    }
  }
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  lcm::LCM lcm(wbc::lcmtypes::WithReceiveBuffer(url));
  if (!lcm.good()) {
    std::cerr << "hold_daemon: cannot open LCM " << url << "\n";
    return 1;
  }
  Holder holder(&lcm, prefix, sender);
  lcm.subscribe(prefix + "STATE", &Holder::OnState, &holder);
  while (!g_stop) lcm.handleTimeout(50);
  return 0;
}
