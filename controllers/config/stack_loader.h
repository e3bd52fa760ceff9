#pragma once
// Stack files: YAML in the style of CartesI/O problem descriptions, turned
// into a ready Stack plus the settings of the control loop.
//
//   solver_options: {back_end: ipopt, regularisation: 1e-6, control_dt: 0.001,
//                    level: velocity, kinematic_state: open_loop}
//   stack:                          # levels, highest priority first
//     - [left_foot, right_foot]
//     - [left_wrist, com_xy]
//   constraints: [joint_limits, velocity_limits, torque_limits]
//   left_foot:  {type: Contact, distal_link: l_sole}
//   left_wrist: {type: Cartesian, distal_link: l_wrist, base_link: world,
//                lambda: 0.1, weight: 1.0, indices: [0, 1, 2]}
//   com_xy:     {type: Com, indices: [0, 1], lambda: 0.1}
//   velocity_limits: {type: JointVelocityLimits, limit: 0.6}
//   torque_limits: {type: TorqueLimits, sigma: 0.85, alpha: 0.9,
//                   contacts: [l_leg_ft, r_leg_ft], limits: {legs: 20.0}}
//
// A file may build on another: `extends: other.yaml` (relative to this
// file) lays this file's keys over the other's (two maps merge key by key,
// anything else is replaced), e.g. the squat on Ipopt is the squat with
// `solver_options: {back_end: ipopt}`. The base must be a valid stack on its
// own.
//
// Keys, types and ranges (everything else is refused, to catch typos):
//   solver_options (optional map):
//     back_end         ipopt | active-set                     (ipopt)
//     regularisation   eps of every level, >= 0               (1e-6)
//     rank_tolerance   QR threshold of optimality rows, > 0   (1e-9)
//     control_dt       control period dT, s, > 0              (0.001)
//     level            velocity | acceleration                (velocity)
//     kinematic_state  open_loop (closed_loop is refused: a   (open_loop)
//                      position-servoed robot commanded at its
//                      measured q gets no torque against gravity)
//     max_iterations   per level and tick, integer > 0        (200)
//     tolerance        solver tolerance, > 0                  (1e-9)
//     warm_start       bool                                   (true)
//   stack (required): a non-empty list of non-empty lists of task names;
//     each name is defined once at the top level and used once.
//   constraints (optional): list of constraint names, each defined at the
//     top level -- except the built-ins `joint_limits` (JointLimits) and
//     `velocity_limits` (JointVelocityLimits, URDF limits), which may be
//     used without a definition.
//   every task:   type, lambda (0, 1] (1), weight > 0 (1), kp >= 0 (100),
//                 kd >= 0 (20), indices (strictly increasing in [0, dim)),
//                 disabled_joints (actuated joint names), active (true)
//     Cartesian        distal_link (required), base_link (world)       dim 6
//     Contact          distal_link (required), drift_correction (true) dim 6
//     Com                                                              dim 3
//     Postural         target: an SRDF group_state name covering every
//                      joint, or a list of num_joints angles (rad);
//                      absent: the posture at the first tick            dim 29
//     MinimumVelocity                                                  dim nv
//   every constraint: type, active (true)
//     JointLimits              gain (0, 1] (1), recovery_velocity > 0 rad/s (0.1)
//     JointVelocityLimits      limit > 0 rad/s (absent: URDF limits)
//     CartesianVelocityLimits  distal_link (required), linear_limit > 0 m/s (1),
//                              angular_limit > 0 rad/s (1), indices in [0, 6)
//     SelfCollisionAvoidance   d_safe >= 0 m (0.005), d_detect > d_safe m (0.02),
//                              gain (0, 1] (0.1), recovery_velocity >= 0 m/s
//                              (0.02), max_pairs: rows, integer >= 1 (8),
//                              pairs, exclude: lists of [body, body] (MuJoCo
//                              bodies with collision geoms; each a pair MuJoCo
//                              would collide): only these pairs / not these
//     TorqueLimits             (torque_limits.h) limits: {joint or SRDF
//                              group: N m > 0} (absent: URDF effort),
//                              contacts (F/T frames, where the robot stands),
//                              prediction servo | dynamics (servo),
//                              form tighten | paper (tighten; paper needs
//                              dynamics at the velocity level), sigma (0, 1]
//                              (1), static_gain [0, 1] (0.1), static_margin
//                              [0, 1) (0.3), measured_tolerance > 0 N m (1),
//                              alpha (0, 1] (1); dynamics only: horizon > 0 s
//                              (control_dt), velocity_alpha (0, 1] (1)
//   trajectory_governor (optional): {enabled: bool (true), slow_down_s > 0
//     (0.05), speed_up_s > 0 (0.5)}: see TrajectoryGovernor.
//   command_gains (optional): {joint or SRDF group: {kp: N m/rad >= 0,
//     kd: N m s/rad >= 0}}, in order, later entries winning: the joint servo
//     gains sent with every command (absent: model::DefaultServoModel's).
//   references (optional): what a WBC_REFERENCE may ask (ReferenceLimits):
//     {workspace_margin_m >= 0 (0.05), max_target_step_m > 0 (0.5),
//     lambda: [min, max] in (0, 1] ([0.001, 0.5]), weight_ratio >= 1 (1000),
//     min_torque_limit_nm > 0 (1), max_torque_limit_factor > 0 (1: a limit at
//     most the joint's effort), may_deactivate: [Contact task or
//     TorqueLimits constraint names] ([])}.
//   servo_rate_hz (optional): the robot's joint servo rate, a whole multiple
//     of 1 / control_dt (2 / control_dt: wbc-sim's default 2 substeps); the
//     torque constraint's servo prediction runs the servo at it.
//
// Read by YamlNode (yaml_node.h, shared with the scenario files): booleans
// are true / false, numbers finite, a key without a value is as if absent.
// Errors: StackConfigError (a std::runtime_error) whose message names the
// file and line, the key path and what was expected, e.g.
//   coman_squat.yaml:12: left_wrist.lambda: expected a number in (0, 1],
//   got -2
// Unknown task types list the known types, unknown frames the frames,
// unknown joints or groups the joints and groups.

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "controllers/config/stack_file.h"
#include "controllers/constraints/torque_limits.h"
#include "controllers/control_context.h"
#include "controllers/stack/stack.h"
#include "model/robot_model.h"
#include "model/servo_model.h"

namespace wbc::controllers {

// Whether the daemon integrates its own command (the paper, eq. 10:
// q_d += qd* dT; the model is evaluated at (q_d, last qd*), the measured
// wrenches still feed the torque constraint) or uses the measured q, qd.
enum class KinematicState { kOpenLoop, kClosedLoop };
const char* ToString(KinematicState state);

// While a joint's torque row binds, the daemon's Cartesian trajectories run
// slower: their clock's rate falls to 0 within slow_down_s and climbs back
// to 1 over speed_up_s once no row binds. A motion faster than the torque
// limits allow is stretched in time instead of being pushed against them
// (with a one-tick constraint and fast task gains the latter limit-cycles).
// The climb is slower than the fall: a standing humanoid rocks fore and aft
// on its ankles (COMAN: 2.4 Hz, 0.42 s a period, lightly damped), and a
// trajectory that resumes its speed within less than a period kicks that
// mode, rocking the robot onto its toes and its hips into their bounds.
struct TrajectoryGovernor {
  bool enabled = true;
  double slow_down_s = 0.05;  // s, > 0
  double speed_up_s = 0.5;    // s, > 0
};

// The bounds the daemon holds a WBC_REFERENCE to (daemon/reference_policy.h):
// a Cartesian target within the reach of the task's chain plus
// workspace_margin_m, and at most max_target_step_m from the task's
// current target; a task's gain within [lambda_min, lambda_max] and its
// weight within weight_ratio of the file's; a torque limit within
// [min_torque_limit_nm, max_torque_limit_factor times the joint's effort]
// (a limit beyond the effort switches the joint's rows off in effect, so
// by default it is refused as a deactivation would be). Contact tasks and TorqueLimits
// constraints are switched off only when may_deactivate names them: a
// stack that lets a reference drop the feet or the torque bounds says so.
struct ReferenceLimits {
  double workspace_margin_m = 0.05;
  double max_target_step_m = 0.5;
  double lambda_min = 0.001;
  double lambda_max = 0.5;
  double weight_ratio = 1000.0;
  double min_torque_limit_nm = 1.0;
  double max_torque_limit_factor = 1.0;
  std::vector<std::string> may_deactivate;
};

// Servo gains for a joint or an SRDF group (command_gains).
struct CommandGain {
  std::string joint_or_group;
  double kp = 0.0;  // N m/rad
  double kd = 0.0;  // N m s/rad
};

struct LoadedStack {
  std::string source;                // the file (or name) it was read from
  std::unique_ptr<Stack> stack;      // owns every task and constraint below
  StackOptions options;              // what the Stack was made with
  ControlContext context;            // dt_s = control_dt, level
  KinematicState kinematic_state = KinematicState::kOpenLoop;
  std::vector<std::vector<std::string>> levels;  // task names per level
  std::vector<std::string> constraint_names;     // in the file's order
  // By name; the pointers are owned by `stack` and live as long as it.
  std::map<std::string, Task*> tasks;
  std::map<std::string, Constraint*> constraints;
  std::map<std::string, std::string> types;      // name -> type as in the file
  std::vector<CommandGain> command_gains;        // in the file's order
  // The robot's servos: DefaultServoModel with command_gains applied, and
  // servo_rate_hz; the gains every command carries.
  model::ServoModel servo;
  TrajectoryGovernor governor;                   // trajectory_governor
  ReferenceLimits references;                    // references
  // The stack's TorqueLimits constraint (at most one), nullptr if none; its
  // contacts are the force/torque frames the caller measures.
  TorqueLimits* torque_limits = nullptr;

  // The named task / constraint as T (e.g. CartesianTask, TorqueLimits);
  // nullptr if there is none of that name or it is not a T.
  template <class T>
  T* task(const std::string& name) const {
    const auto it = tasks.find(name);
    return it == tasks.end() ? nullptr : dynamic_cast<T*>(it->second);
  }
  template <class T>
  T* constraint(const std::string& name) const {
    const auto it = constraints.find(name);
    return it == constraints.end() ? nullptr : dynamic_cast<T*>(it->second);
  }
};

// Reads, validates and builds the stack file at `path` for `robot`.
// Throws StackConfigError (file, key path, what was expected) for anything
// wrong with the file; never returns a partial stack.
LoadedStack LoadStack(const std::string& path, const model::RobotModel& robot);

// The same from YAML text; `source` names it in error messages.
LoadedStack LoadStackFromString(const std::string& yaml, const std::string& source,
                                const model::RobotModel& robot);

}  // namespace wbc::controllers
