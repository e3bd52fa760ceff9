#pragma once
// Test support: LCM logs of made-up runs of the COMAN scene, written with
// lcm::LogFile as wbc-scenario's recorder writes them.

#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

#include "lcmtypes/lcm_codec.h"
#include "viewer/robot_scene.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/robot_state_t.hpp"
#include "wbc/task_reference_t.hpp"

namespace wbc::test {

inline std::string SceneMjcf() { return std::string(WBC_SOURCE_DIR) + "/mjcf/coman_scene.xml"; }

// The scene's home pose as a state: every hinge by name, the base, the two
// leg sensors carrying half the weight each.
inline wbc::robot_state_t HomeState(const viewer::RobotScene& scene) {
  const mjModel* m = scene.model();
  wbc::robot_state_t s{};
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) {
      const double* base = m->key_qpos + m->jnt_qposadr[j];
      std::copy(base, base + 3, s.base_position);
      std::copy(base + 3, base + 7, s.base_orientation);
      continue;
    }
    s.joint_name.push_back(mj_id2name(m, mjOBJ_JOINT, j));
    s.q.push_back(m->key_qpos[m->jnt_qposadr[j]]);
    s.qd.push_back(0.0);
    s.tau.push_back(0.0);
  }
  s.num_joints = static_cast<int32_t>(s.joint_name.size());
  for (const char* frame : {"l_leg_ft", "r_leg_ft"}) {
    wbc::wrench_t w{};
    w.frame = frame;
    w.force[2] = 150.0;
    s.wrenches.push_back(w);
  }
  s.num_wrenches = 2;
  return s;
}

// A status answering `state_seq` with a 20 N m limit on `limited`.
inline wbc::controller_status_t StatusFor(int64_t state_seq, const std::vector<std::string>& limited) {
  wbc::controller_status_t st{};
  st.state_seq = state_seq;
  st.num_joints = static_cast<int32_t>(limited.size());
  st.joint_name = limited;
  const std::vector<double> zero(limited.size(), 0.0), lo(limited.size(), -20.0),
      hi(limited.size(), 20.0);
  st.tau_predicted = st.tau_min = zero;
  st.tau_max = zero;
  st.tau_limit_min = lo;
  st.tau_limit_max = hi;
  st.torque_row.assign(limited.size(), 0);
  st.torque_fault.assign(limited.size(), 0);
  return st;
}

class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : log_(path, "w") {}
  template <class Msg>
  void Write(const std::string& channel, const Msg& msg) {
    std::vector<uint8_t> buffer;
    const int size = wbc::lcmtypes::EncodeMessage(msg, &buffer);
    REQUIRE(size > 0);
    lcm::LogEvent event{};
    event.eventnum = next_++;
    event.timestamp = next_;
    event.channel = channel;
    event.datalen = size;
    event.data = buffer.data();
    REQUIRE(log_.writeEvent(&event) == 0);
  }

 private:
  lcm::LogFile log_;
  int64_t next_ = 0;
};

}  // namespace wbc::test
