#include "viewer/logged_run.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "wbc/controller_status_t.hpp"

namespace wbc::viewer {

void NoteTorqueLimits(const wbc::controller_status_t& status, TorqueLimits* limits) {
  const int n = std::min({status.num_joints, static_cast<int>(status.joint_name.size()),
                          static_cast<int>(status.tau_limit_min.size()),
                          static_cast<int>(status.tau_limit_max.size())});
  for (int j = 0; j < n; ++j) {
    const double limit = std::max(std::abs(status.tau_limit_min[j]), std::abs(status.tau_limit_max[j]));
    (*limits)[status.joint_name[j]] = std::isfinite(limit) ? limit : 0.0;
  }
}

std::vector<JointLoad> PredictedLoads(const wbc::controller_status_t& status) {
  std::vector<JointLoad> loads;
  const int n = std::min({status.num_joints, static_cast<int>(status.joint_name.size()),
                          static_cast<int>(status.tau_predicted.size()),
                          static_cast<int>(status.tau_min.size()), static_cast<int>(status.tau_max.size()),
                          static_cast<int>(status.torque_row.size())});
  for (int j = 0; j < n; ++j) {
    if (status.torque_row[j] == wbc::controller_status_t::TORQUE_ROW_OFF) continue;
    const double tau = status.tau_predicted[j];
    const double bound = std::abs(tau >= 0.0 ? status.tau_max[j] : status.tau_min[j]);
    if (bound > 0.0 && std::isfinite(tau)) loads.push_back({status.joint_name[j], std::abs(tau) / bound});
  }
  return loads;
}

std::vector<JointLoad> JointLoads(const wbc::robot_state_t& state, const TorqueLimits& limits) {
  std::vector<JointLoad> loads;
  const int n = std::min({state.num_joints, static_cast<int>(state.joint_name.size()),
                          static_cast<int>(state.tau.size())});
  for (int j = 0; j < n; ++j) {
    auto limit = limits.find(state.joint_name[j]);
    if (limit != limits.end() && limit->second > 0.0)
      loads.push_back({state.joint_name[j], std::abs(state.tau[j]) / limit->second});
  }
  return loads;
}

const LoggedState& LoggedRun::At(double t_s) const {
  auto after = std::upper_bound(states.begin(), states.end(), t_s,
                                [](double t, const LoggedState& s) { return t < s.t_s; });
  return after == states.begin() ? states.front() : *(after - 1);
}

LoggedRun ReadLoggedRun(const std::string& path, const std::string& channel_prefix,
                        const std::string& name) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error("cannot read the LCM log " + path);
  const std::string state_channel = channel_prefix + "STATE";
  const std::string status_channel = channel_prefix + "STATUS";
  const std::string reference_channel = channel_prefix + "REFERENCE";
  LoggedRun run;
  run.name = name;
  TorqueLimits limits;                   // the latest status's
  std::map<int64_t, size_t> by_seq;      // state seq -> index in run.states
  size_t first_answered = SIZE_MAX, last_answered = 0;
  for (const lcm::LogEvent* event = log.readNextEvent(); event != nullptr;
       event = log.readNextEvent()) {
    if (event->channel == state_channel) {
      LoggedState logged;
      if (wbc::lcmtypes::DecodeMessage(event->data, event->datalen, &logged.state) !=
          wbc::lcmtypes::DecodeStatus::kOk)
        continue;
      if (!run.states.empty() && logged.state.utime <= run.states.back().state.utime) {
        ++run.out_of_order;
        continue;
      }
      logged.loads = JointLoads(logged.state, limits);
      by_seq[logged.state.seq] = run.states.size();
      run.states.push_back(std::move(logged));
    } else if (event->channel == status_channel) {
      wbc::controller_status_t status;
      if (wbc::lcmtypes::DecodeMessage(event->data, event->datalen, &status) !=
          wbc::lcmtypes::DecodeStatus::kOk)
        continue;
      NoteTorqueLimits(status, &limits);
      auto answered = by_seq.find(status.state_seq);
      if (answered == by_seq.end()) continue;
      first_answered = std::min(first_answered, answered->second);
      last_answered = std::max(last_answered, answered->second);
      // The state it answered is measured against the limits in force for it.
      LoggedState& s = run.states[answered->second];
      s.loads = JointLoads(s.state, limits);
      s.predicted = PredictedLoads(status);
    } else if (event->channel == reference_channel) {
      LoggedReference logged;
      if (wbc::lcmtypes::DecodeMessage(event->data, event->datalen, &logged.reference) !=
          wbc::lcmtypes::DecodeStatus::kOk)
        continue;
      // Timed by the latest state (its utime until t = 0 is known).
      logged.t_s = run.states.empty() ? 0.0 : run.states.back().state.utime * 1e-6;
      run.references.push_back(std::move(logged));
    }
  }
  if (run.states.empty()) throw std::runtime_error(path + ": no " + state_channel + " message");
  if (first_answered == SIZE_MAX) {
    first_answered = 0;
    last_answered = run.states.size() - 1;
  }
  run.states.erase(run.states.begin() + last_answered + 1, run.states.end());
  run.states.erase(run.states.begin(), run.states.begin() + first_answered);
  const int64_t t0 = run.states.front().state.utime;
  for (LoggedState& s : run.states) s.t_s = (s.state.utime - t0) * 1e-6;
  for (LoggedReference& r : run.references) r.t_s -= t0 * 1e-6;
  return run;
}

}  // namespace wbc::viewer
