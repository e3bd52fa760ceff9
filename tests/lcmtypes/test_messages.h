#pragma once
// Non-trivial sample messages of every wbc LCM type and field-by-field
// comparisons, shared by the lcmtypes tests.

#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "wbc/controller_status_t.hpp"
#include "wbc/joint_command_t.hpp"
#include "wbc/robot_state_t.hpp"
#include "wbc/estop_t.hpp"
#include "wbc/state_ack_t.hpp"
#include "wbc/task_reference_t.hpp"
#include "wbc/wrench_t.hpp"

namespace wbc {
namespace lcmtypes {
namespace test {

// A value that differs for every (field, index) pair, is not a round number,
// and has both signs: the i-th sample of field number `field`.
inline double Sample(int field, int i) {
  return std::sin(1.7 * field + 0.61 * i + 0.3) * std::pow(10.0, field % 5 - 2);
}

inline const char* const kJointNames[] = {"WaistLat", "LHipSag", "LKneeSag",
                                          "RAnkSag", "LElbj"};
constexpr int kNumJoints = 5;

inline wbc::wrench_t MakeWrench(int k) {
  wbc::wrench_t w;
  w.frame = k % 2 == 0 ? "l_ankle" : "r_wrist";
  for (int i = 0; i < 3; ++i) {
    w.force[i] = Sample(10 + k, i) * 100.0;
    w.torque[i] = Sample(20 + k, i);
  }
  w.force[2] = 150.0 + k;  // an ankle carrying weight reads +z
  return w;
}

inline wbc::robot_state_t MakeRobotState() {
  wbc::robot_state_t s{};
  s.utime = 1700000000123456LL;
  s.seq = 4242;
  s.num_joints = kNumJoints;
  for (int i = 0; i < kNumJoints; ++i) {
    s.joint_name.push_back(kJointNames[i]);
    s.q.push_back(Sample(1, i));
    s.qd.push_back(Sample(2, i));
    s.tau.push_back(Sample(3, i) * 40.0);
  }
  s.q[0] = -0.0;  // signed zero survives
  s.qd[1] = std::numeric_limits<double>::denorm_min();
  for (int i = 0; i < 3; ++i) {
    s.base_position[i] = Sample(4, i);
    s.base_linear_velocity[i] = Sample(5, i);
    s.base_angular_velocity[i] = Sample(6, i);
  }
  const double half = 0.5 * 0.3;  // 0.3 rad about a tilted axis
  const double axis[3] = {0.6, 0.0, 0.8};
  s.base_orientation[0] = std::cos(half);
  for (int i = 0; i < 3; ++i) s.base_orientation[1 + i] = std::sin(half) * axis[i];
  s.num_wrenches = 3;
  for (int k = 0; k < s.num_wrenches; ++k) s.wrenches.push_back(MakeWrench(k));
  return s;
}

inline wbc::joint_command_t MakeJointCommand() {
  wbc::joint_command_t c;
  c.utime = 1700000000223456LL;
  c.seq = 77;
  c.state_seq = 4242;
  c.sender = -7288300000000000001LL;
  c.num_joints = kNumJoints;
  for (int i = 0; i < kNumJoints; ++i) {
    c.joint_name.push_back(kJointNames[kNumJoints - 1 - i]);
    c.q_ref.push_back(Sample(7, i));
    c.qd_ref.push_back(Sample(8, i));
    c.tau_ff.push_back(Sample(9, i) * 20.0);
    c.kp.push_back(300.0 + 10.0 * i);
    c.kd.push_back(3.0 + 0.25 * i);
  }
  c.mode = wbc::joint_command_t::MODE_DAMP;
  c.auth_tag_size = 3;  // not a real tag: any bytes round-trip
  c.auth_tag = {0x00, 0xa5, 0xff};
  return c;
}

inline wbc::task_reference_t MakeTaskReference() {
  wbc::task_reference_t r{};
  r.utime = -12;  // negative values survive
  r.task = "torque_limits";
  r.kind = wbc::task_reference_t::KIND_TORQUE_LIMIT;
  for (int i = 0; i < 3; ++i) r.position[i] = Sample(11, i);
  for (int i = 0; i < 4; ++i) r.orientation[i] = Sample(12, i);
  r.duration_s = 2.5;
  r.profile = wbc::task_reference_t::PROFILE_MINIMUM_JERK;
  r.num_joints = 3;
  for (int i = 0; i < r.num_joints; ++i) {
    r.joint_name.push_back(kJointNames[i + 1]);
    r.value.push_back(25.0 + i);
  }
  r.active = true;
  r.lambda = 0.1;
  r.weight = 3.5;
  return r;
}

inline wbc::state_ack_t MakeStateAck() {
  wbc::state_ack_t a{};
  a.utime = 1700000000323456LL;
  a.state_seq = 4241;
  return a;
}

inline wbc::estop_t MakeEstop() {
  wbc::estop_t e;
  e.utime = 1700000000423456LL;
  e.action = wbc::estop_t::ACTION_STOP;
  e.reason = "operator: the left hand is caught";
  return e;
}

inline wbc::controller_status_t MakeControllerStatus() {
  wbc::controller_status_t st{};
  st.utime = 1700000000323456LL;
  st.seq = 99;
  st.state_seq = 4241;
  st.mode = wbc::joint_command_t::MODE_HOLD;
  st.fault = "level 2: infeasible, torque rows relaxed";
  st.tick_time_us = 812.25;
  st.num_levels = 3;
  const int8_t statuses[] = {wbc::controller_status_t::STATUS_SOLVED,
                             wbc::controller_status_t::STATUS_RELAXED,
                             wbc::controller_status_t::STATUS_STALE_STATE};
  for (int l = 0; l < st.num_levels; ++l) {
    st.level_time_us.push_back(100.0 * (l + 1) + Sample(13, l));
    st.level_status.push_back(statuses[l]);
    st.level_iterations.push_back(7 * (l + 1));
  }
  st.relaxed = true;
  st.num_joints = kNumJoints;
  for (int i = 0; i < kNumJoints; ++i) {
    st.joint_name.push_back(kJointNames[i]);
    st.tau_predicted.push_back(Sample(14, i) * 30.0);
    st.tau_limit_min.push_back(-50.0 + i);
    st.tau_limit_max.push_back(50.0 - i);
    st.tau_min.push_back(-40.0 - i);
    st.tau_max.push_back(40.0 + i);
    st.torque_row.push_back(static_cast<int8_t>(i % 6));
    st.torque_fault.push_back(static_cast<int8_t>(i % 4));
  }
  st.trajectory_rate = 0.375;
  st.num_constraints = 2;
  st.constraint_name = {"joint_limits", "torque_limits"};
  st.constraint_enabled = {true, false};
  st.constraint_binding = {3, 0};
  st.num_tasks = 2;
  st.task_name = {"left_foot", "com"};
  st.task_error = {Sample(15, 0), Sample(15, 1)};
  st.num_references = 2;
  st.reference_utime = {1700000000123456LL, 0};
  st.reference_task = {"left_wrist", ""};
  st.reference_accepted = {true, false};
  st.reference_error = {"", "malformed WBC_REFERENCE (trailing bytes)"};
  st.references_unreported = 3;
  st.references_accepted = 41;
  st.references_refused = 7;
  st.sender = 0x5eed;
  st.num_fault_kinds = 2;
  st.fault_kind = {"utime_leap", "reference_refused"};
  st.fault_count = {3, 7};
  st.num_recent_faults = 1;
  st.recent_fault = {"reference for 'x' refused: no task or constraint named 'x'"};
  return st;
}

template <int N>
void RequireArrayEqual(const double (&a)[N], const double (&b)[N]) {
  for (int i = 0; i < N; ++i) {
    INFO("index " << i);
    // Bitwise: -0.0 and denormals must survive too.
    REQUIRE(std::signbit(a[i]) == std::signbit(b[i]));
    REQUIRE(a[i] == b[i]);
  }
}

inline void RequireEqual(const wbc::wrench_t& a, const wbc::wrench_t& b) {
  CHECK(a.frame == b.frame);
  RequireArrayEqual(a.force, b.force);
  RequireArrayEqual(a.torque, b.torque);
}

inline void RequireEqual(const wbc::robot_state_t& a, const wbc::robot_state_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.seq == b.seq);
  CHECK(a.num_joints == b.num_joints);
  CHECK(a.joint_name == b.joint_name);
  CHECK(a.q == b.q);
  REQUIRE(a.q.size() == b.q.size());
  for (size_t i = 0; i < a.q.size(); ++i) CHECK(std::signbit(a.q[i]) == std::signbit(b.q[i]));
  CHECK(a.qd == b.qd);
  CHECK(a.tau == b.tau);
  RequireArrayEqual(a.base_position, b.base_position);
  RequireArrayEqual(a.base_orientation, b.base_orientation);
  RequireArrayEqual(a.base_linear_velocity, b.base_linear_velocity);
  RequireArrayEqual(a.base_angular_velocity, b.base_angular_velocity);
  CHECK(a.num_wrenches == b.num_wrenches);
  REQUIRE(a.wrenches.size() == b.wrenches.size());
  for (size_t k = 0; k < a.wrenches.size(); ++k) {
    INFO("wrench " << k);
    RequireEqual(a.wrenches[k], b.wrenches[k]);
  }
}

inline void RequireEqual(const wbc::joint_command_t& a, const wbc::joint_command_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.seq == b.seq);
  CHECK(a.state_seq == b.state_seq);
  CHECK(a.sender == b.sender);
  CHECK(a.num_joints == b.num_joints);
  CHECK(a.joint_name == b.joint_name);
  CHECK(a.q_ref == b.q_ref);
  CHECK(a.qd_ref == b.qd_ref);
  CHECK(a.tau_ff == b.tau_ff);
  CHECK(a.kp == b.kp);
  CHECK(a.kd == b.kd);
  CHECK(a.mode == b.mode);
  CHECK(a.auth_tag_size == b.auth_tag_size);
  CHECK(a.auth_tag == b.auth_tag);
}

inline void RequireEqual(const wbc::task_reference_t& a, const wbc::task_reference_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.task == b.task);
  CHECK(a.kind == b.kind);
  RequireArrayEqual(a.position, b.position);
  RequireArrayEqual(a.orientation, b.orientation);
  CHECK(a.duration_s == b.duration_s);
  CHECK(a.profile == b.profile);
  CHECK(a.num_joints == b.num_joints);
  CHECK(a.joint_name == b.joint_name);
  CHECK(a.value == b.value);
  CHECK(a.active == b.active);
  CHECK(a.lambda == b.lambda);
  CHECK(a.weight == b.weight);
}

inline void RequireEqual(const wbc::state_ack_t& a, const wbc::state_ack_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.state_seq == b.state_seq);
}

inline void RequireEqual(const wbc::estop_t& a, const wbc::estop_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.action == b.action);
  CHECK(a.reason == b.reason);
}

inline void RequireEqual(const wbc::controller_status_t& a,
                         const wbc::controller_status_t& b) {
  CHECK(a.utime == b.utime);
  CHECK(a.seq == b.seq);
  CHECK(a.state_seq == b.state_seq);
  CHECK(a.mode == b.mode);
  CHECK(a.fault == b.fault);
  CHECK(a.tick_time_us == b.tick_time_us);
  CHECK(a.num_levels == b.num_levels);
  CHECK(a.level_time_us == b.level_time_us);
  CHECK(a.level_status == b.level_status);
  CHECK(a.level_iterations == b.level_iterations);
  CHECK(a.relaxed == b.relaxed);
  CHECK(a.num_joints == b.num_joints);
  CHECK(a.joint_name == b.joint_name);
  CHECK(a.tau_predicted == b.tau_predicted);
  CHECK(a.tau_limit_min == b.tau_limit_min);
  CHECK(a.tau_limit_max == b.tau_limit_max);
  CHECK(a.tau_min == b.tau_min);
  CHECK(a.tau_max == b.tau_max);
  CHECK(a.torque_row == b.torque_row);
  CHECK(a.torque_fault == b.torque_fault);
  CHECK(a.trajectory_rate == b.trajectory_rate);
  CHECK(a.num_constraints == b.num_constraints);
  CHECK(a.constraint_name == b.constraint_name);
  CHECK(a.constraint_enabled == b.constraint_enabled);
  CHECK(a.constraint_binding == b.constraint_binding);
  CHECK(a.num_tasks == b.num_tasks);
  CHECK(a.task_name == b.task_name);
  CHECK(a.task_error == b.task_error);
  CHECK(a.num_references == b.num_references);
  CHECK(a.reference_utime == b.reference_utime);
  CHECK(a.reference_task == b.reference_task);
  CHECK(a.reference_accepted == b.reference_accepted);
  CHECK(a.reference_error == b.reference_error);
  CHECK(a.references_unreported == b.references_unreported);
  CHECK(a.references_accepted == b.references_accepted);
  CHECK(a.references_refused == b.references_refused);
}

}  // namespace test
}  // namespace lcmtypes
}  // namespace wbc
