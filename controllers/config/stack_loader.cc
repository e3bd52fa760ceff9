#include "controllers/config/stack_loader.h"

#include "controllers/config/stack_file.h"
#include "controllers/config/yaml_node.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "controllers/constraints/cartesian_velocity_limits.h"
#include "controllers/constraints/joint_position_limits.h"
#include "controllers/constraints/joint_velocity_limits.h"
#include "controllers/constraints/self_collision_avoidance.h"
#include "controllers/constraints/torque_limits.h"
#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "controllers/tasks/minimum_velocity_task.h"
#include "controllers/tasks/postural_task.h"
#include "model/join.h"

namespace wbc::controllers {

const char* ToString(KinematicState state) {
  return state == KinematicState::kOpenLoop ? "open_loop" : "closed_loop";
}

namespace {

const std::vector<std::string> kTaskTypes = {"Cartesian", "Com", "Contact", "MinimumVelocity",
                                             "Postural"};
const std::vector<std::string> kConstraintTypes = {"CartesianVelocityLimits", "JointLimits",
                                                   "JointVelocityLimits", "SelfCollisionAvoidance",
                                                   "TorqueLimits"};
// Constraint names usable without a definition, and their types.
const std::map<std::string, std::string> kBuiltinConstraints = {
    {"joint_limits", "JointLimits"}, {"velocity_limits", "JointVelocityLimits"}};
const std::vector<std::string> kBackEnds = {"ipopt", "active-set"};

bool Contains(const std::vector<std::string>& items, const std::string& s) {
  return std::find(items.begin(), items.end(), s) != items.end();
}


// Strictly increasing integers in [0, dim) at the optional key `key`.
std::vector<int> Indices(const YamlNode& s, const std::string& key, int dim) {
  std::vector<int> out;
  if (!s.Has(key)) return out;
  const YamlNode n = s.Get(key);
  const std::string expected = "expected a list of strictly increasing integers in [0, " +
                               std::to_string(dim) + ")";
  if (!n.IsSequence() || n.size() == 0) n.Fail(expected + ", got " + n.Describe());
  for (size_t i = 0; i < n.size(); ++i) {
    const std::optional<int> v = ReadInteger(n.At(i).yaml());
    if (!v || *v < 0 || *v >= dim || (!out.empty() && *v <= out.back())) {
      n.At(i).Fail(expected + ", got " + n.At(i).Describe());
    }
    out.push_back(*v);
  }
  return out;
}

// The names at the optional key `key`, none when it is absent.
std::vector<std::string> OptionalNames(const YamlNode& s, const std::string& key) {
  return s.Has(key) ? s.Get(key).Strings() : std::vector<std::string>{};
}

// A frame of the robot, or a message at `at` listing the frames.
int ResolveFrame(const YamlNode& at, const std::string& frame, const model::RobotModel& robot) {
  try {
    return robot.FrameIndex(frame);
  } catch (const std::invalid_argument&) {
    at.Fail("frame '" + frame + "' not found; frames are: " + model::Join(robot.frame_names()));
  }
}

// `joints`, read from the list `list`, are joints of robot.
void CheckJoints(const YamlNode& list, const std::vector<std::string>& joints,
                 const model::RobotModel& robot) {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (!Contains(robot.joint_names(), joints[i])) {
      list.At(i).Fail("joint '" + joints[i] + "' not found; joints are: " +
                      model::Join(robot.joint_names()));
    }
  }
}

TaskConfig ReadTaskConfig(const YamlNode& s, const std::string& name, int dim,
                          const model::RobotModel& robot) {
  TaskConfig c;
  c.name = name;
  c.lambda = s.Number("lambda", c.lambda, kUnit);
  c.kp = s.Number("kp", c.kp, kNonNegative);
  c.kd = s.Number("kd", c.kd, kNonNegative);
  c.weight = s.Number("weight", c.weight, kPositive);
  c.indices = Indices(s, "indices", dim);
  c.disabled_joints = OptionalNames(s, "disabled_joints");
  CheckJoints(s.Child("disabled_joints"), c.disabled_joints, robot);
  c.active = s.Bool("active", c.active);
  return c;
}

std::unique_ptr<Task> BuildTask(const YamlNode& s, const std::string& name, const std::string& type,
                                const model::RobotModel& robot) {
  std::unique_ptr<Task> task;
  if (type == "Cartesian") {
    CartesianTask::Config c;
    c.distal_link = s.Get("distal_link").String();
    ResolveFrame(s.Get("distal_link"), c.distal_link, robot);
    c.base_link = s.String("base_link", "world");
    if (c.base_link != "world") ResolveFrame(s.Get("base_link"), c.base_link, robot);
    if (c.base_link == c.distal_link) {
      s.Child("base_link").Fail("expected a frame other than distal_link '" + c.distal_link + "'");
    }
    task = std::make_unique<CartesianTask>(ReadTaskConfig(s, name, 6, robot), c, robot);
  } else if (type == "Contact") {
    ContactTask::Config c;
    c.distal_link = s.Get("distal_link").String();
    ResolveFrame(s.Get("distal_link"), c.distal_link, robot);
    c.drift_correction = s.Bool("drift_correction", c.drift_correction);
    task = std::make_unique<ContactTask>(ReadTaskConfig(s, name, 6, robot), c, robot);
  } else if (type == "Com") {
    task = std::make_unique<ComTask>(ReadTaskConfig(s, name, 3, robot), robot);
  } else if (type == "MinimumVelocity") {
    task = std::make_unique<MinimumVelocityTask>(ReadTaskConfig(s, name, robot.nv(), robot), robot);
  } else if (type == "Postural") {
    auto postural = std::make_unique<PosturalTask>(
        ReadTaskConfig(s, name, robot.num_joints(), robot), robot);
    if (s.Has("target")) {
      const YamlNode n = s.Get("target");
      const int nj = robot.num_joints();
      Eigen::VectorXd q = Eigen::VectorXd::Zero(nj);
      if (n.IsScalar()) {
        const auto& states = robot.description().group_states;
        const auto it = states.find(n.String());
        if (it == states.end()) {
          std::vector<std::string> names;
          for (const auto& st : states) names.push_back(st.first);
          n.Fail("expected an SRDF group_state name (" + model::Join(names) + ") or a list of " +
                 std::to_string(nj) + " joint angles, got " + n.Describe());
        }
        std::vector<std::string> missing;
        for (int j = 0; j < nj; ++j) {
          const auto v = it->second.find(robot.joint_names()[j]);
          if (v == it->second.end()) {
            missing.push_back(robot.joint_names()[j]);
          } else {
            q[j] = v->second;
          }
        }
        if (!missing.empty()) {
          n.Fail("group_state '" + n.String() + "' does not set joints " + model::Join(missing) +
                 "; give a group_state covering every joint or a list");
        }
      } else if (n.IsSequence() && static_cast<int>(n.size()) == nj) {
        for (int j = 0; j < nj; ++j) {
          const std::optional<double> angle = ReadNumber(n.At(j).yaml());
          if (!angle) n.At(j).Fail("expected an angle in rad, got " + n.At(j).Describe());
          q[j] = *angle;
        }
      } else {
        n.Fail("expected an SRDF group_state name or a list of " + std::to_string(nj) +
               " joint angles (URDF order), got " + n.Describe() +
               (n.IsSequence() ? " of " + std::to_string(n.size()) : ""));
      }
      postural->SetTarget(q);
    }
    task = std::move(postural);
  }
  return task;
}

// Fails at the map key `key` unless it names a joint or an SRDF group of
// robot, listing both.
void CheckJointOrGroup(const YamlNode& key, const model::RobotModel& robot) {
  const std::string name = key.String();
  const auto& groups = robot.description().groups;
  if (Contains(robot.joint_names(), name) || groups.count(name)) return;
  std::vector<std::string> names;
  for (const auto& g : groups) names.push_back(g.first);
  key.Fail("'" + name + "' is neither a joint nor an SRDF group; joints are: " +
           model::Join(robot.joint_names()) + "; groups are: " + model::Join(names));
}

// The list `key` of [body, body] pairs, each a self-collision pair of the
// robot's model (checked against `all`, every pair MuJoCo would collide).
std::vector<std::pair<std::string, std::string>> BodyPairs(
    const YamlNode& s, const std::string& key, const model::SelfCollisionGeometry& all) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!s.Has(key)) return out;
  const YamlNode n = s.Get(key);
  const std::string expected = "expected a list of body pairs [body, body]";
  if (!n.IsSequence()) n.Fail(expected + ", got " + n.Describe());
  std::set<std::string> body_set;
  for (const auto& g : all.geoms()) body_set.insert(g.body_name);
  const std::vector<std::string> bodies(body_set.begin(), body_set.end());
  for (size_t i = 0; i < n.size(); ++i) {
    const YamlNode p = n.At(i);
    if (!p.IsSequence() || p.size() != 2 || !p.At(0).IsScalar() || !p.At(1).IsScalar()) {
      p.Fail(expected + ", got " + p.Describe() +
             (p.IsSequence() ? " of " + std::to_string(p.size()) : ""));
    }
    const std::pair<std::string, std::string> pair{p.At(0).String(), p.At(1).String()};
    for (size_t j = 0; j < 2; ++j) {
      const std::string& body = j == 0 ? pair.first : pair.second;
      if (!body_set.count(body)) {
        p.At(j).Fail("body '" + body + "' has no self-collision geoms; the bodies with them are: " +
                     model::Join(bodies));
      }
    }
    if (all.FindPair(pair.first, pair.second) < 0) {
      p.Fail("bodies '" + pair.first + "' and '" + pair.second +
             "' are not a self-collision pair: MuJoCo would not collide them (an "
             "<exclude> of the MJCF, parent and child, or one weld body)");
    }
    out.push_back(pair);
  }
  return out;
}

std::unique_ptr<Constraint> BuildConstraint(const YamlNode& s, const std::string& name,
                                            const std::string& type,
                                            const model::RobotModel& robot,
                                            const LoadedStack& stack) {
  std::unique_ptr<Constraint> constraint;
  if (type == "JointLimits") {
    JointPositionLimits::Config c;
    c.gain = s.Number("gain", c.gain, kUnit);
    c.recovery_velocity = s.Number("recovery_velocity", c.recovery_velocity, kPositive);
    constraint = std::make_unique<JointPositionLimits>(name, c, robot);
  } else if (type == "JointVelocityLimits") {
    JointVelocityLimits::Config c;
    c.limit = s.Number("limit", c.limit, kPositive);
    constraint = std::make_unique<JointVelocityLimits>(name, c, robot);
  } else if (type == "CartesianVelocityLimits") {
    CartesianVelocityLimits::Config c;
    c.distal_link = s.Get("distal_link").String();
    ResolveFrame(s.Get("distal_link"), c.distal_link, robot);
    c.linear_limit = s.Number("linear_limit", c.linear_limit, kPositive);
    c.angular_limit = s.Number("angular_limit", c.angular_limit, kPositive);
    c.indices = Indices(s, "indices", 6);
    constraint = std::make_unique<CartesianVelocityLimits>(name, c, robot);
  } else if (type == "SelfCollisionAvoidance") {
    SelfCollisionAvoidance::Config c;
    c.safety_distance_m = s.Number("d_safe", c.safety_distance_m, kNonNegative);
    const NumberRange above_safe{c.safety_distance_m, kPositive.hi, true, true,
                                 "> d_safe (" + FormatNumber(c.safety_distance_m) + " m)"};
    c.detection_distance_m = s.Number("d_detect", c.detection_distance_m, above_safe);
    if (!(c.detection_distance_m > c.safety_distance_m)) {  // d_detect left at its default
      s.Child("d_safe").Fail("expected a distance below d_detect (" +
                             FormatNumber(c.detection_distance_m) + " m by default), got " +
                             FormatNumber(c.safety_distance_m) + "; set d_detect above it");
    }
    c.gain = s.Number("gain", c.gain, kUnit);
    c.recovery_velocity = s.Number("recovery_velocity", c.recovery_velocity, kNonNegative);
    c.max_pairs = s.Integer("max_pairs", c.max_pairs, 1);
    const model::SelfCollisionGeometry all(robot);
    c.pairs = BodyPairs(s, "pairs", all);
    c.exclude = BodyPairs(s, "exclude", all);
    constraint = std::make_unique<SelfCollisionAvoidance>(name, c, robot);
  } else if (type == "TorqueLimits") {
    TorqueLimits::Config c;
    c.prediction = s.Choice("prediction", "servo", {"servo", "dynamics"}) == "servo"
                       ? TorquePrediction::kServo
                       : TorquePrediction::kDynamics;
    c.form = s.Choice("form", "tighten", {"tighten", "paper"}) == "tighten" ? TorqueForm::kTighten
                                                                            : TorqueForm::kPaper;
    if (c.form == TorqueForm::kPaper && c.prediction != TorquePrediction::kDynamics) {
      s.Child("form").Fail("paper (eq. 8 as printed) needs `prediction: dynamics`");
    }
    if (c.form == TorqueForm::kPaper && stack.context.level != ControlLevel::kVelocity) {
      s.Child("form").Fail("paper (eq. 8) is a velocity-level form; this stack is at the acceleration level");
    }
    for (const char* key : {"horizon", "velocity_alpha"}) {
      if (c.prediction == TorquePrediction::kServo && s.Has(key)) {
        s.Get(key).Fail("applies to `prediction: dynamics` only (this constraint predicts the servo's torque)");
      }
    }
    c.static_gain = s.Number("static_gain", c.static_gain, kClosedUnit);
    c.static_margin = s.Number("static_margin", c.static_margin, kFraction);
    c.measured_tolerance_Nm = s.Number("measured_tolerance", c.measured_tolerance_Nm, kPositive);
    c.servo = stack.servo;
    c.sigma = s.Number("sigma", c.sigma, kUnit);
    c.alpha = s.Number("alpha", c.alpha, kUnit);
    if (s.Has("horizon")) c.horizon_s = s.Number("horizon", c.horizon_s, kPositive);
    c.velocity_alpha = s.Number("velocity_alpha", c.velocity_alpha, kUnit);
    c.contacts = OptionalNames(s, "contacts");
    for (size_t i = 0; i < c.contacts.size(); ++i) {
      ResolveFrame(s.Get("contacts").At(i), c.contacts[i], robot);
    }
    if (s.Has("limits")) {
      const YamlNode n = s.Get("limits");
      if (!n.IsMap()) n.Fail("expected a map {joint or SRDF group: N m}, got " + n.Describe());
      for (const YamlNode& key : n.Keys()) {
        CheckJointOrGroup(key, robot);
        const YamlNode value = n.Child(key.String());
        const std::optional<double> tau = ReadNumber(value.yaml());
        if (!tau || !kPositive.Contains(*tau)) {
          value.Fail("expected a torque limit in N m > 0, got " +
                     (tau ? FormatNumber(*tau) : value.Describe()));
        }
        c.limits.emplace_back(key.String(), *tau);
      }
    }
    constraint = std::make_unique<TorqueLimits>(name, c, robot);
  }
  constraint->set_active(s.Bool("active", true));
  return constraint;
}

// references: the bounds of a WBC_REFERENCE; may_deactivate names checked
// against the stack's Contact tasks and TorqueLimits constraints.
ReferenceLimits ReadReferenceLimits(const YamlNode& n, const LoadedStack& stack) {
  ReferenceLimits r;
  r.workspace_margin_m = n.Number("workspace_margin_m", r.workspace_margin_m, kNonNegative);
  r.max_target_step_m = n.Number("max_target_step_m", r.max_target_step_m, kPositive);
  if (n.Has("lambda")) {
    const YamlNode range = n.Get("lambda");
    if (!range.IsSequence() || range.size() != 2) range.Fail("expected [min, max], got " + range.Describe());
    r.lambda_min = range.At(0).Number(kUnit);
    r.lambda_max = range.At(1).Number(kUnit);
    if (r.lambda_min > r.lambda_max) range.Fail("min above max");
  }
  const NumberRange at_least_one{1.0, std::numeric_limits<double>::infinity(), false, true, ">= 1"};
  r.weight_ratio = n.Number("weight_ratio", r.weight_ratio, at_least_one);
  r.min_torque_limit_nm = n.Number("min_torque_limit_nm", r.min_torque_limit_nm, kPositive);
  r.max_torque_limit_factor = n.Number("max_torque_limit_factor", r.max_torque_limit_factor, kPositive);
  r.may_deactivate = OptionalNames(n, "may_deactivate");
  for (size_t i = 0; i < r.may_deactivate.size(); ++i) {
    const std::string& name = r.may_deactivate[i];
    const bool contact = stack.types.count(name) && stack.types.at(name) == "Contact";
    const bool torque = stack.types.count(name) && stack.types.at(name) == "TorqueLimits";
    if (!contact && !torque) {
      n.Get("may_deactivate").At(i).Fail("'" + name + "' is neither a Contact task nor a TorqueLimits "
                                         "constraint of this stack (every other one may be switched off)");
    }
  }
  n.CheckUnknown();
  return r;
}

// command_gains: {joint or SRDF group: {kp, kd}}, names checked against robot.
std::vector<CommandGain> ReadCommandGains(const YamlNode& top, const model::RobotModel& robot) {
  const YamlNode n = top.Get("command_gains");
  if (!n.IsMap()) {
    n.Fail("expected a map {joint or SRDF group: {kp: .., kd: ..}}, got " + n.Describe());
  }
  std::vector<CommandGain> out;
  for (const YamlNode& key : n.Keys()) {
    CheckJointOrGroup(key, robot);
    const YamlNode g = n.Child(key.String());
    CommandGain gain;
    gain.joint_or_group = key.String();
    gain.kp = g.Number("kp", 0.0, kNonNegative);
    gain.kd = g.Number("kd", 0.0, kNonNegative);
    if (!g.Has("kp") || !g.Has("kd")) {
      g.Child(g.Has("kp") ? "kd" : "kp").Fail("missing; both kp and kd are required");
    }
    g.CheckUnknown();
    out.push_back(gain);
  }
  return out;
}

// The robot's servos: the default gains with command_gains applied in order,
// and servo_rate_hz as substeps of the control period.
model::ServoModel ServoFor(const YamlNode& top, const model::RobotModel& robot,
                           const std::vector<CommandGain>& gains, double control_dt_s) {
  model::ServoModel servo = model::DefaultServoModel(robot);
  const auto& description = robot.description();
  for (const CommandGain& g : gains) {
    const auto group = description.groups.find(g.joint_or_group);
    const std::vector<std::string> joints =
        group != description.groups.end() ? group->second : std::vector<std::string>{g.joint_or_group};
    for (const std::string& joint : joints) {
      const int j = description.JointIndex(joint);
      servo.kp[j] = g.kp;
      servo.kd[j] = g.kd;
    }
  }
  const double rate_hz = top.Number("servo_rate_hz", servo.substeps / control_dt_s, kPositive);
  const double substeps = rate_hz * control_dt_s;
  if (std::abs(substeps - std::round(substeps)) > 1e-6 || std::round(substeps) < 1.0) {
    top.Get("servo_rate_hz").Fail("expected a whole multiple of the control rate (1 / control_dt = " +
                                  FormatNumber(1.0 / control_dt_s) + " Hz), got " + FormatNumber(rate_hz));
  }
  servo.substeps = static_cast<int>(std::round(substeps));
  return servo;
}

// The names of a list that must not be empty.
std::vector<std::string> NameList(const YamlNode& n) {
  if (!n.IsSequence() || n.size() == 0) n.Fail("expected a non-empty list of names, got " + n.Describe());
  return n.Strings();
}

LoadedStack Build(const YAML::Node& root, const std::string& source,
                  const model::RobotModel& robot) {
  if (!root.IsMap()) {
    throw StackConfigError(source + ": expected a stack description (a YAML map with `stack`, "
                           "`constraints`, `solver_options` and the task definitions), got " +
                           DescribeNode(root));
  }
  const YamlNode top(root, source);
  LoadedStack out;
  out.source = source;

  // solver_options
  if (top.Has("solver_options")) {
    const YamlNode so = top.Get("solver_options");
    out.options.solver.back_end = so.Choice("back_end", "ipopt", kBackEnds);
    out.options.regularisation = so.Number("regularisation", out.options.regularisation, kNonNegative);
    out.options.rank_tolerance = so.Number("rank_tolerance", out.options.rank_tolerance, kPositive);
    out.context.dt_s = so.Number("control_dt", out.context.dt_s, kPositive);
    out.context.level = so.Choice("level", "velocity", {"velocity", "acceleration"}) == "velocity"
                            ? ControlLevel::kVelocity
                            : ControlLevel::kAcceleration;
    out.kinematic_state =
        so.Choice("kinematic_state", "open_loop", {"open_loop", "closed_loop"}) == "open_loop"
            ? KinematicState::kOpenLoop
            : KinematicState::kClosedLoop;
    if (out.kinematic_state == KinematicState::kClosedLoop) {
      so.Get("kinematic_state")
          .Fail("closed_loop is not supported: commanded at the measured q, a position-servoed "
                "robot gets no servo error and so no torque against gravity (COMAN falls within "
                "1 s); use open_loop");
    }
    out.options.solver.max_iterations = so.Integer("max_iterations", out.options.solver.max_iterations, 1);
    out.options.solver.tolerance = so.Number("tolerance", out.options.solver.tolerance, kPositive);
    out.options.solver.warm_start = so.Bool("warm_start", out.options.solver.warm_start);
    so.CheckUnknown();
  }

  // stack and constraints: names, and where each is referenced.
  if (!top.Has("stack")) top.Child("stack").Fail("missing; expected a list of levels (lists of task names)");
  const YamlNode stack_node = top.Get("stack");
  if (!stack_node.IsSequence() || stack_node.size() == 0) {
    stack_node.Fail("expected a non-empty list of levels (lists of task names), got " +
                    stack_node.Describe());
  }
  // Where each name is used: stack[i][j] or constraints[k].
  std::map<std::string, YamlNode> used_at;
  auto use = [&](const std::string& name, const YamlNode& at) {
    const auto earlier = used_at.find(name);
    if (earlier != used_at.end()) at.Fail("'" + name + "' is already used at " + earlier->second.path());
    used_at.emplace(name, at);
  };
  for (size_t i = 0; i < stack_node.size(); ++i) {
    out.levels.push_back(NameList(stack_node.At(i)));
    for (size_t j = 0; j < out.levels.back().size(); ++j) use(out.levels.back()[j], stack_node.At(i).At(j));
  }
  if (top.Has("constraints")) {
    out.constraint_names = NameList(top.Get("constraints"));
    for (size_t k = 0; k < out.constraint_names.size(); ++k) {
      use(out.constraint_names[k], top.Get("constraints").At(k));
    }
  }
  // Every name used is defined (or a built-in constraint) ...
  for (const auto& levels : out.levels) {
    for (const std::string& name : levels) {
      if (!root[name].IsDefined()) {
        used_at.at(name).Fail("task '" + name + "' is not defined; add a top-level `" + name +
                              ": {type: ...}` (types: " + model::Join(kTaskTypes) + ")");
      }
    }
  }
  for (const std::string& name : out.constraint_names) {
    if (!root[name].IsDefined() && !kBuiltinConstraints.count(name)) {
      used_at.at(name).Fail("constraint '" + name + "' is not defined; add a top-level `" + name +
                            ": {type: ...}` (types: " + model::Join(kConstraintTypes) +
                            "; built-in without definition: joint_limits, velocity_limits)");
    }
  }
  // ... and every other top-level key is a definition that is used (so the
  // top level needs no CheckUnknown: every key is known or refused here).
  for (const YamlNode& key : top.Keys()) {
    const std::string name = key.String();
    if (name == "solver_options" || name == "stack" || name == "constraints" ||
        name == "command_gains" || name == "servo_rate_hz" || name == "trajectory_governor" ||
        name == "references") {
      continue;
    }
    if (!used_at.count(name)) {
      std::vector<std::string> names;
      for (const auto& u : used_at) names.push_back(u.first);
      key.Fail("defined but used neither in `stack` nor in `constraints` (a typo?); "
               "the names used are: " + model::Join(names));
    }
  }
  if (top.Has("command_gains")) out.command_gains = ReadCommandGains(top, robot);
  out.servo = ServoFor(top, robot, out.command_gains, out.context.dt_s);
  if (top.Has("trajectory_governor")) {
    const YamlNode g = top.Get("trajectory_governor");
    out.governor.enabled = g.Bool("enabled", out.governor.enabled);
    out.governor.slow_down_s = g.Number("slow_down_s", out.governor.slow_down_s, kPositive);
    out.governor.speed_up_s = g.Number("speed_up_s", out.governor.speed_up_s, kPositive);
    g.CheckUnknown();
  }

  // Tasks, level by level.
  out.stack = std::make_unique<Stack>(out.options, robot.nv());
  for (size_t i = 0; i < out.levels.size(); ++i) {
    std::vector<std::unique_ptr<Task>> level;
    for (size_t j = 0; j < out.levels[i].size(); ++j) {
      const std::string& name = out.levels[i][j];
      const YamlNode s = top.Child(name);
      const std::string type = s.Get("type").String();
      if (!Contains(kTaskTypes, type)) {
        s.Get("type").Fail("unknown task type '" + type + "'; the task types are: " + model::Join(kTaskTypes) +
                           (Contains(kConstraintTypes, type) ? " (" + type + " is a constraint: list it under `constraints`)" : ""));
      }
      std::unique_ptr<Task> task;
      try {
        task = BuildTask(s, name, type, robot);
      } catch (const std::invalid_argument& e) {
        s.Fail(e.what());
      }
      s.CheckUnknown();
      out.tasks[name] = task.get();
      out.types[name] = type;
      level.push_back(std::move(task));
    }
    try {
      out.stack->AddLevel(std::move(level));
    } catch (const std::invalid_argument& e) {
      top.Child("solver_options").Child("back_end").Fail(e.what());
    }
  }

  // Constraints.
  for (size_t k = 0; k < out.constraint_names.size(); ++k) {
    const std::string& name = out.constraint_names[k];
    // A built-in without a definition reads as {type: ITS_TYPE}, named by
    // where it is used.
    YAML::Node builtin(YAML::NodeType::Map);
    if (!root[name].IsDefined()) builtin["type"] = kBuiltinConstraints.at(name);  // checked above
    const YamlNode s = root[name].IsDefined() ? top.Child(name)
                                              : YamlNode(builtin, source, used_at.at(name).path());
    const std::string type = s.Get("type").String();
    if (!Contains(kConstraintTypes, type)) {
      s.Get("type").Fail("unknown constraint type '" + type + "'; the constraint types are: " +
                         model::Join(kConstraintTypes) +
                         (Contains(kTaskTypes, type) ? " (" + type + " is a task: put it in `stack`)" : ""));
    }
    std::unique_ptr<Constraint> constraint;
    try {
      constraint = BuildConstraint(s, name, type, robot, out);
    } catch (const std::invalid_argument& e) {
      s.Fail(e.what());
    }
    s.CheckUnknown();
    if (auto* limits = dynamic_cast<TorqueLimits*>(constraint.get())) {
      if (out.torque_limits != nullptr) {
        s.Get("type").Fail("a second TorqueLimits constraint; a stack has at most one (put every "
                           "limited joint in the first one's `limits`)");
      }
      out.torque_limits = limits;
    }
    out.constraints[name] = constraint.get();
    out.types[name] = type;
    out.stack->AddConstraint(std::move(constraint));
  }
  // After the tasks and constraints: may_deactivate names some of them.
  if (top.Has("references")) out.references = ReadReferenceLimits(top.Get("references"), out);
  return out;
}

}  // namespace

LoadedStack LoadStackFromString(const std::string& yaml, const std::string& source,
                                const model::RobotModel& robot) {
  try {
    const YAML::Node root = ResolveStackYaml(
        yaml, source, [&](const YAML::Node& base, const std::string& path) {
          try {
            Build(base, path, robot);
          } catch (const YAML::Exception& e) {
            throw StackConfigError(path + ": " + e.msg);
          }
        });
    return Build(root, source, robot);
  } catch (const YAML::Exception& e) {
    // Anything yaml-cpp itself rejects while reading (should not happen).
    throw StackConfigError(source + ": " + e.msg);
  }
}

LoadedStack LoadStack(const std::string& path, const model::RobotModel& robot) {
  return LoadStackFromString(ReadStackText(path), path, robot);
}

}  // namespace wbc::controllers
