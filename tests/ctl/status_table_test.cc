// wbc-ctl status's table (ctl/status_table.h): the header, the levels, the
// limited joints (and only those, or one whose row binds or that has a
// fault), the tasks, the constraints, the last fault, the reference counts;
// a status whose arrays are short is shown as far as they go.

#include "ctl/status_table.h"

#include <map>
#include <string>

#include <catch2/catch.hpp>

#include "wbc/joint_command_t.hpp"

namespace wbc::ctl {
namespace {

using S = wbc::controller_status_t;

// Three levels, four joints: LKneeSag limited (20 of its 50 N m) and
// binding, LHipSag limited and free, RShSag not limited and free, RElbj not
// limited but with a measured torque fault.
S MakeStatus() {
  S s{};
  s.utime = 12345678;
  s.seq = 12346;
  s.state_seq = 12345;
  s.mode = wbc::joint_command_t::MODE_TRACK;
  s.tick_time_us = 58.75;
  s.num_levels = 3;
  s.level_time_us = {12.25, 40.5, 5.0};
  s.level_status = {S::STATUS_SOLVED, S::STATUS_RELAXED, S::STATUS_SOLVED};
  s.level_iterations = {0, 3, 1};
  s.relaxed = true;
  s.num_joints = 4;
  s.joint_name = {"LKneeSag", "LHipSag", "RShSag", "RElbj"};
  s.tau_predicted = {-16.995, 3.21, 1.5, 2.0};
  s.tau_limit_min = {-20.0, -20.0, -50.0, -50.0};
  s.tau_limit_max = {20.0, 20.0, 50.0, 50.0};
  s.tau_min = {-17.0, -17.0, -42.5, -42.5};
  s.tau_max = {17.0, 17.0, 42.5, 42.5};
  s.torque_row = {S::TORQUE_ROW_LOWER, S::TORQUE_ROW_FREE, S::TORQUE_ROW_FREE, S::TORQUE_ROW_FREE};
  s.torque_fault = {0, 0, 0, S::TORQUE_FAULT_MEASURED};
  s.trajectory_rate = 0.5;
  s.num_constraints = 2;
  s.constraint_name = {"joint_limits", "torque_limits"};
  s.constraint_enabled = {true, true};
  s.constraint_binding = {0, 1};
  s.num_tasks = 2;
  s.task_name = {"left_wrist", "postural"};
  s.task_error = {0.0021, 0.125};
  s.num_references = 0;
  s.references_accepted = 3;
  s.references_refused = 1;
  return s;
}

StatusView View() {
  StatusView v;
  v.effort = {{"LKneeSag", 50.0}, {"LHipSag", 50.0}, {"RShSag", 50.0}, {"RElbj", 50.0}};
  return v;
}

TEST_CASE("the table shows the mode, levels, limited joints, tasks, fault and references", "[ctl]") {
  const std::string t = FormatStatusTable(MakeStatus(), View());
  INFO(t);
  CHECK_THAT(t, Catch::StartsWith("wbcd t = 12.346 s  seq 12346 (state 12345)  mode track  tick 58.8 us  "
                                  "trajectory rate 0.50\n"));
  CHECK_THAT(t, Catch::Contains("    0  solved         12.2           0\n"));
  CHECK_THAT(t, Catch::Contains("    1  relaxed        40.5           3\n"));
  CHECK_THAT(t, Catch::Contains("(the stack relaxed this tick)"));
  CHECK_THAT(t, Catch::Contains("LKneeSag              -17.00    -17.00     17.00   [-20.00, 20.00]    lower\n"));
  CHECK_THAT(t, Catch::Contains("LHipSag                 3.21    -17.00     17.00   [-20.00, 20.00]    free\n"));
  CHECK_THAT(t, !Catch::Contains("RShSag"));  // neither limited nor binding
  CHECK_THAT(t, Catch::Contains("RElbj") && Catch::Contains("free  fault: measured\n"));
  CHECK_THAT(t, Catch::Contains("left_wrist             0.00210\n"));
  CHECK_THAT(t, Catch::Contains("postural               0.12500\n"));
  CHECK_THAT(t, Catch::Contains("constraints: joint_limits on, torque_limits on (1 binding)\n"));
  CHECK_THAT(t, Catch::Contains("fault: none\n"));
  CHECK_THAT(t, Catch::EndsWith("references: 3 accepted, 1 refused\n"));
  CHECK_THAT(t, !Catch::Contains("no WBC_STATUS"));
}

TEST_CASE("the fault: this status's, else the last one seen with its time", "[ctl]") {
  S s = MakeStatus();
  StatusView v = View();
  v.last_fault = "torque: LKneeSag predicted -20.09 N m outside its limits [-20.00, 20.00]";
  v.last_fault_utime = 2381000;
  CHECK_THAT(FormatStatusTable(s, v),
             Catch::Contains("fault: none (last: torque: LKneeSag predicted -20.09 N m outside its "
                             "limits [-20.00, 20.00], at t = 2.381 s)\n"));
  s.fault = std::string(600, 'x');  // longer than any line buffer
  CHECK_THAT(FormatStatusTable(s, v), Catch::Contains("fault: " + s.fault + "\n"));
}

TEST_CASE("an old status says so, and a joint unknown to the URDF is not limited", "[ctl]") {
  StatusView v = View();
  v.age_s = 3.25;
  CHECK_THAT(FormatStatusTable(MakeStatus(), v),
             Catch::StartsWith("no WBC_STATUS for 3.2 s: the last one follows\n"));
  const S s = MakeStatus();
  CHECK(IsLimitedJoint(s, 0, v.effort));
  CHECK_FALSE(IsLimitedJoint(s, 2, v.effort));
  CHECK_FALSE(IsLimitedJoint(s, 0, {}));
  CHECK_FALSE(IsLimitedJoint(s, 7, v.effort));
  S asymmetric = s;
  asymmetric.tau_limit_min[2] = -10.0;  // one side tighter
  CHECK(IsLimitedJoint(asymmetric, 2, v.effort));
}

TEST_CASE("without limited joints, and with short arrays, the table still prints", "[ctl]") {
  S s = MakeStatus();
  s.torque_row.assign(4, S::TORQUE_ROW_OFF);
  s.torque_fault.assign(4, 0);
  s.tau_limit_min.assign(4, -50.0);
  s.tau_limit_max.assign(4, 50.0);
  CHECK_THAT(FormatStatusTable(s, View()), Catch::Contains("(no limited joint)\n"));
  S broken = MakeStatus();
  broken.level_iterations.pop_back();
  broken.tau_max.clear();
  broken.task_error.clear();
  const std::string t = FormatStatusTable(broken, View());
  CHECK_THAT(t, Catch::Contains("    1  relaxed"));
  CHECK_THAT(t, !Catch::Contains("    2  solved"));
  CHECK_THAT(t, Catch::Contains("(no limited joint)"));
  CHECK(std::string(CommandModeName(wbc::joint_command_t::MODE_HOLD)) == "hold");
  CHECK(std::string(LevelStatusName(S::STATUS_STALE_STATE)) == "stale");
  CHECK(std::string(TorqueRowName(S::TORQUE_ROW_STATIC)) == "static");
}

}  // namespace
}  // namespace wbc::ctl
