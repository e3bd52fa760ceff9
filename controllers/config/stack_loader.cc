#include "controllers/config/stack_loader.h"

#include "controllers/config/stack_file.h"
#include "controllers/config/yaml_values.h"

#include <algorithm>
#include <cmath>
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


// A map being read: `where` is its key path for messages ("solver_options",
// "stack[1][0] 'left_wrist'"). Every accessor records the key as known;
// CheckUnknown() then refuses the rest.
class Scope {
 public:
  Scope(const std::string& source, std::string where, YAML::Node node)
      : source_(source), where_(std::move(where)), node_(std::move(node)) {
    if (!node_.IsMap()) Fail("", "expected a map of settings, got " + DescribeNode(node_), node_);
  }

  [[noreturn]] void Fail(const std::string& key, const std::string& what,
                         const YAML::Node& at) const {
    const std::string path = where_.empty() ? key : key.empty() ? where_ : where_ + ": " + key;
    throw StackConfigError(ConfigErrorText(source_, LineOf(at), path, what));
  }
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    Fail(key, what, Has(key) ? node_[key] : node_);
  }

  const std::string& source() const { return source_; }

  bool Has(const std::string& key) const {
    known_.insert(key);
    return node_[key].IsDefined() && !node_[key].IsNull();
  }
  YAML::Node Get(const std::string& key) const {
    known_.insert(key);
    return node_[key];
  }

  double Number(const std::string& key, double fallback, const NumberRange& range) const {
    if (!Has(key)) return fallback;
    const YAML::Node n = Get(key);
    const std::optional<double> x = ReadNumber(n);
    if (!x || !range.Contains(*x)) {
      Fail(key, "expected a number " + range.text + ", got " + (x ? FormatNumber(*x) : DescribeNode(n)), n);
    }
    return *x;
  }

  int Integer(const std::string& key, int fallback, int lo) const {
    if (!Has(key)) return fallback;
    const YAML::Node n = Get(key);
    const std::optional<int> i = ReadInteger(n);
    if (!i || *i < lo) {
      Fail(key, "expected an integer >= " + std::to_string(lo) + ", got " + DescribeNode(n), n);
    }
    return *i;
  }

  bool Bool(const std::string& key, bool fallback) const {
    if (!Has(key)) return fallback;
    const YAML::Node n = Get(key);
    const std::optional<bool> b = ReadBool(n);
    if (!b) Fail(key, "expected true or false, got " + DescribeNode(n), n);
    return *b;
  }

  std::string String(const std::string& key) const {
    if (!Has(key)) Fail(key, "missing; it is required here");
    const YAML::Node n = Get(key);
    if (!n.IsScalar()) Fail(key, "expected a name, got " + DescribeNode(n), n);
    return n.Scalar();
  }
  std::string String(const std::string& key, const std::string& fallback) const {
    return Has(key) ? String(key) : fallback;
  }
  std::string Choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& choices) const {
    const std::string s = String(key, fallback);
    if (!Contains(choices, s)) {
      Fail(key, "expected one of " + model::Join(choices) + ", got '" + s + "'");
    }
    return s;
  }

  std::vector<std::string> StringList(const std::string& key) const {
    std::vector<std::string> out;
    if (!Has(key)) return out;
    const YAML::Node n = Get(key);
    if (!n.IsSequence()) Fail(key, "expected a list of names, got " + DescribeNode(n), n);
    for (size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) {
        Fail(key + "[" + std::to_string(i) + "]", "expected a name, got " + DescribeNode(n[i]), n[i]);
      }
      out.push_back(n[i].Scalar());
    }
    return out;
  }

  // Strictly increasing integers in [0, dim).
  std::vector<int> Indices(const std::string& key, int dim) const {
    std::vector<int> out;
    if (!Has(key)) return out;
    const YAML::Node n = Get(key);
    const std::string expected = "expected a list of strictly increasing integers in [0, " +
                                 std::to_string(dim) + ")";
    if (!n.IsSequence() || n.size() == 0) Fail(key, expected + ", got " + DescribeNode(n), n);
    for (size_t i = 0; i < n.size(); ++i) {
      const std::optional<int> v = ReadInteger(n[i]);
      if (!v || *v < 0 || *v >= dim || (!out.empty() && *v <= out.back())) {
        Fail(key + "[" + std::to_string(i) + "]", expected + ", got " + DescribeNode(n[i]), n[i]);
      }
      out.push_back(*v);
    }
    return out;
  }

  void CheckUnknown() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (!known_.count(key)) {
        std::vector<std::string> keys(known_.begin(), known_.end());
        Fail(key, "unknown key; the keys here are: " + model::Join(keys), kv.first);
      }
    }
  }
  // Declares keys as known without reading them (read elsewhere).
  void Allow(const std::vector<std::string>& keys) const {
    for (const auto& k : keys) known_.insert(k);
  }

  const std::string& where() const { return where_; }
  const YAML::Node& node() const { return node_; }

 private:
  const std::string& source_;
  std::string where_;
  YAML::Node node_;
  mutable std::set<std::string> known_;
};

// A frame of the robot, or a message listing the frames.
int ResolveFrame(const Scope& s, const std::string& key, const std::string& frame,
                 const model::RobotModel& robot) {
  try {
    return robot.FrameIndex(frame);
  } catch (const std::invalid_argument&) {
    s.Fail(key, "frame '" + frame + "' not found; frames are: " + model::Join(robot.frame_names()));
  }
}

void CheckJoints(const Scope& s, const std::string& key, const std::vector<std::string>& joints,
                 const model::RobotModel& robot) {
  for (size_t i = 0; i < joints.size(); ++i) {
    if (!Contains(robot.joint_names(), joints[i])) {
      s.Fail(key, "joint '" + joints[i] + "' not found; joints are: " + model::Join(robot.joint_names()),
             s.Get(key)[i]);
    }
  }
}

TaskConfig ReadTaskConfig(const Scope& s, const std::string& name, int dim,
                          const model::RobotModel& robot) {
  TaskConfig c;
  c.name = name;
  c.lambda = s.Number("lambda", c.lambda, kUnit);
  c.kp = s.Number("kp", c.kp, kNonNegative);
  c.kd = s.Number("kd", c.kd, kNonNegative);
  c.weight = s.Number("weight", c.weight, kPositive);
  c.indices = s.Indices("indices", dim);
  c.disabled_joints = s.StringList("disabled_joints");
  CheckJoints(s, "disabled_joints", c.disabled_joints, robot);
  c.active = s.Bool("active", c.active);
  return c;
}

std::unique_ptr<Task> BuildTask(const Scope& s, const std::string& name, const std::string& type,
                                const model::RobotModel& robot) {
  std::unique_ptr<Task> task;
  if (type == "Cartesian") {
    CartesianTask::Config c;
    c.distal_link = s.String("distal_link");
    ResolveFrame(s, "distal_link", c.distal_link, robot);
    c.base_link = s.String("base_link", "world");
    if (c.base_link != "world") ResolveFrame(s, "base_link", c.base_link, robot);
    if (c.base_link == c.distal_link) {
      s.Fail("base_link", "expected a frame other than distal_link '" + c.distal_link + "'");
    }
    task = std::make_unique<CartesianTask>(ReadTaskConfig(s, name, 6, robot), c, robot);
  } else if (type == "Contact") {
    ContactTask::Config c;
    c.distal_link = s.String("distal_link");
    ResolveFrame(s, "distal_link", c.distal_link, robot);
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
      const YAML::Node n = s.Get("target");
      const int nj = robot.num_joints();
      Eigen::VectorXd q = Eigen::VectorXd::Zero(nj);
      if (n.IsScalar()) {
        const auto& states = robot.description().group_states;
        const auto it = states.find(n.Scalar());
        if (it == states.end()) {
          std::vector<std::string> names;
          for (const auto& st : states) names.push_back(st.first);
          s.Fail("target", "expected an SRDF group_state name (" + model::Join(names) + ") or a list of " +
                               std::to_string(nj) + " joint angles, got " + DescribeNode(n), n);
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
          s.Fail("target", "group_state '" + n.Scalar() + "' does not set joints " + model::Join(missing) +
                               "; give a group_state covering every joint or a list", n);
        }
      } else if (n.IsSequence() && static_cast<int>(n.size()) == nj) {
        for (int j = 0; j < nj; ++j) {
          const std::optional<double> angle = ReadNumber(n[j]);
          if (!angle) {
            s.Fail("target[" + std::to_string(j) + "]", "expected an angle in rad, got " +
                                                          DescribeNode(n[j]), n[j]);
          }
          q[j] = *angle;
        }
      } else {
        s.Fail("target", "expected an SRDF group_state name or a list of " + std::to_string(nj) +
                             " joint angles (URDF order), got " + DescribeNode(n) +
                             (n.IsSequence() ? " of " + std::to_string(n.size()) : ""), n);
      }
      postural->SetTarget(q);
    }
    task = std::move(postural);
  }
  return task;
}

// Fails at `path` unless the map key `key` names a joint or an SRDF group of
// robot, listing both.
void CheckJointOrGroup(const Scope& s, const std::string& path, const YAML::Node& key,
                       const model::RobotModel& robot) {
  const auto& groups = robot.description().groups;
  if (Contains(robot.joint_names(), key.Scalar()) || groups.count(key.Scalar())) return;
  std::vector<std::string> names;
  for (const auto& g : groups) names.push_back(g.first);
  s.Fail(path, "'" + key.Scalar() + "' is neither a joint nor an SRDF group; joints are: " +
                   model::Join(robot.joint_names()) + "; groups are: " + model::Join(names), key);
}

// The list `key` of [body, body] pairs, each a self-collision pair of the
// robot's model (checked against `all`, every pair MuJoCo would collide).
std::vector<std::pair<std::string, std::string>> BodyPairs(
    const Scope& s, const std::string& key, const model::SelfCollisionGeometry& all) {
  std::vector<std::pair<std::string, std::string>> out;
  if (!s.Has(key)) return out;
  const YAML::Node n = s.Get(key);
  const std::string expected = "expected a list of body pairs [body, body]";
  if (!n.IsSequence()) s.Fail(key, expected + ", got " + DescribeNode(n), n);
  std::set<std::string> body_set;
  for (const auto& g : all.geoms()) body_set.insert(g.body_name);
  const std::vector<std::string> bodies(body_set.begin(), body_set.end());
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string path = key + "[" + std::to_string(i) + "]";
    const YAML::Node p = n[i];
    if (!p.IsSequence() || p.size() != 2 || !p[0].IsScalar() || !p[1].IsScalar()) {
      s.Fail(path, expected + ", got " + DescribeNode(p) +
                       (p.IsSequence() ? " of " + std::to_string(p.size()) : ""), p);
    }
    for (size_t j = 0; j < 2; ++j) {
      if (!body_set.count(p[j].Scalar())) {
        s.Fail(path + "[" + std::to_string(j) + "]",
               "body '" + p[j].Scalar() + "' has no self-collision geoms; the bodies with them are: " +
                   model::Join(bodies), p[j]);
      }
    }
    if (all.FindPair(p[0].Scalar(), p[1].Scalar()) < 0) {
      s.Fail(path, "bodies '" + p[0].Scalar() + "' and '" + p[1].Scalar() +
                       "' are not a self-collision pair: MuJoCo would not collide them (an "
                       "<exclude> of the MJCF, parent and child, or one weld body)", p);
    }
    out.emplace_back(p[0].Scalar(), p[1].Scalar());
  }
  return out;
}

std::unique_ptr<Constraint> BuildConstraint(const Scope& s, const std::string& name,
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
    c.distal_link = s.String("distal_link");
    ResolveFrame(s, "distal_link", c.distal_link, robot);
    c.linear_limit = s.Number("linear_limit", c.linear_limit, kPositive);
    c.angular_limit = s.Number("angular_limit", c.angular_limit, kPositive);
    c.indices = s.Indices("indices", 6);
    constraint = std::make_unique<CartesianVelocityLimits>(name, c, robot);
  } else if (type == "SelfCollisionAvoidance") {
    SelfCollisionAvoidance::Config c;
    c.safety_distance_m = s.Number("d_safe", c.safety_distance_m, kNonNegative);
    const NumberRange above_safe{c.safety_distance_m, kPositive.hi, true, true,
                                 "> d_safe (" + FormatNumber(c.safety_distance_m) + " m)"};
    c.detection_distance_m = s.Number("d_detect", c.detection_distance_m, above_safe);
    if (!(c.detection_distance_m > c.safety_distance_m)) {  // d_detect left at its default
      s.Fail("d_safe", "expected a distance below d_detect (" +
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
      s.Fail("form", "paper (eq. 8 as printed) needs `prediction: dynamics`");
    }
    if (c.form == TorqueForm::kPaper && stack.context.level != ControlLevel::kVelocity) {
      s.Fail("form", "paper (eq. 8) is a velocity-level form; this stack is at the acceleration level");
    }
    for (const char* key : {"horizon", "velocity_alpha"}) {
      if (c.prediction == TorquePrediction::kServo && s.Has(key)) {
        s.Fail(key, "applies to `prediction: dynamics` only (this constraint predicts the servo's torque)");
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
    c.contacts = s.StringList("contacts");
    for (size_t i = 0; i < c.contacts.size(); ++i) {
      ResolveFrame(s, "contacts[" + std::to_string(i) + "]", c.contacts[i], robot);
    }
    if (s.Has("limits")) {
      const YAML::Node n = s.Get("limits");
      if (!n.IsMap()) {
        s.Fail("limits", "expected a map {joint or SRDF group: N m}, got " + DescribeNode(n), n);
      }
      for (const auto& kv : n) {
        const std::string key = kv.first.Scalar();
        const std::string path = "limits: " + key;
        CheckJointOrGroup(s, path, kv.first, robot);
        const std::optional<double> tau = ReadNumber(kv.second);
        if (!tau || !kPositive.Contains(*tau)) {
          s.Fail(path, "expected a torque limit in N m > 0, got " +
                           (tau ? FormatNumber(*tau) : DescribeNode(kv.second)), kv.second);
        }
        c.limits.emplace_back(key, *tau);
      }
    }
    constraint = std::make_unique<TorqueLimits>(name, c, robot);
  }
  constraint->set_active(s.Bool("active", true));
  return constraint;
}

// command_gains: {joint or SRDF group: {kp, kd}}, names checked against robot.
std::vector<CommandGain> ReadCommandGains(const Scope& top, const model::RobotModel& robot) {
  const YAML::Node n = top.Get("command_gains");
  if (!n.IsMap()) {
    top.Fail("command_gains", "expected a map {joint or SRDF group: {kp: .., kd: ..}}, got " +
                                  DescribeNode(n), n);
  }
  std::vector<CommandGain> out;
  for (const auto& kv : n) {
    const std::string key = kv.first.Scalar();
    const std::string path = "command_gains: " + key;
    CheckJointOrGroup(top, path, kv.first, robot);
    const Scope g(top.source(), path, kv.second);
    CommandGain gain;
    gain.joint_or_group = key;
    gain.kp = g.Number("kp", 0.0, kNonNegative);
    gain.kd = g.Number("kd", 0.0, kNonNegative);
    if (!g.Has("kp") || !g.Has("kd")) g.Fail(g.Has("kp") ? "kd" : "kp", "missing; both kp and kd are required");
    g.CheckUnknown();
    out.push_back(gain);
  }
  return out;
}

// The robot's servos: the default gains with command_gains applied in order,
// and servo_rate_hz as substeps of the control period.
model::ServoModel ServoFor(const Scope& top, const model::RobotModel& robot,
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
    top.Fail("servo_rate_hz", "expected a whole multiple of the control rate (1 / control_dt = " +
                                  FormatNumber(1.0 / control_dt_s) + " Hz), got " + FormatNumber(rate_hz));
  }
  servo.substeps = static_cast<int>(std::round(substeps));
  return servo;
}

// The list `key` of the top-level map as names, with its element paths.
std::vector<std::string> NameList(const Scope& top, const YAML::Node& n, const std::string& path) {
  if (!n.IsSequence() || n.size() == 0) {
    top.Fail(path, "expected a non-empty list of names, got " + DescribeNode(n), n);
  }
  std::vector<std::string> out;
  for (size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsScalar()) {
      top.Fail(path + "[" + std::to_string(i) + "]", "expected a name, got " + DescribeNode(n[i]), n[i]);
    }
    out.push_back(n[i].Scalar());
  }
  return out;
}

LoadedStack Build(const YAML::Node& root, const std::string& source,
                  const model::RobotModel& robot) {
  if (!root.IsMap()) {
    throw StackConfigError(source + ": expected a stack description (a YAML map with `stack`, "
                           "`constraints`, `solver_options` and the task definitions), got " +
                           DescribeNode(root));
  }
  const Scope top(source, "", root);
  LoadedStack out;
  out.source = source;

  // solver_options
  if (top.Has("solver_options")) {
    const Scope so(source, "solver_options", top.Get("solver_options"));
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
      so.Fail("kinematic_state",
              "closed_loop is not supported: commanded at the measured q, a position-servoed "
              "robot gets no servo error and so no torque against gravity (COMAN falls within "
              "1 s); use open_loop");
    }
    out.options.solver.max_iterations = so.Integer("max_iterations", out.options.solver.max_iterations, 1);
    out.options.solver.tolerance = so.Number("tolerance", out.options.solver.tolerance, kPositive);
    out.options.solver.warm_start = so.Bool("warm_start", out.options.solver.warm_start);
    so.CheckUnknown();
  }

  // stack and constraints: names, and where each is referenced.
  if (!top.Has("stack")) top.Fail("stack", "missing; expected a list of levels (lists of task names)");
  const YAML::Node stack_node = top.Get("stack");
  if (!stack_node.IsSequence() || stack_node.size() == 0) {
    top.Fail("stack", "expected a non-empty list of levels (lists of task names), got " +
                          DescribeNode(stack_node), stack_node);
  }
  std::map<std::string, std::string> used_at;  // name -> "stack[i][j]" / "constraints[k]"
  for (size_t i = 0; i < stack_node.size(); ++i) {
    const std::string path = "stack[" + std::to_string(i) + "]";
    out.levels.push_back(NameList(top, stack_node[i], path));
    for (size_t j = 0; j < out.levels.back().size(); ++j) {
      const std::string& name = out.levels.back()[j];
      const std::string at = path + "[" + std::to_string(j) + "]";
      if (used_at.count(name)) top.Fail(at, "'" + name + "' is already used at " + used_at[name], stack_node[i][j]);
      used_at[name] = at;
    }
  }
  if (top.Has("constraints")) {
    out.constraint_names = NameList(top, top.Get("constraints"), "constraints");
    for (size_t k = 0; k < out.constraint_names.size(); ++k) {
      const std::string& name = out.constraint_names[k];
      const std::string at = "constraints[" + std::to_string(k) + "]";
      if (used_at.count(name)) top.Fail(at, "'" + name + "' is already used at " + used_at[name], top.Get("constraints")[k]);
      used_at[name] = at;
    }
  }
  // Every name used is defined (or a built-in constraint) ...
  for (size_t i = 0; i < out.levels.size(); ++i) {
    for (size_t j = 0; j < out.levels[i].size(); ++j) {
      const std::string& name = out.levels[i][j];
      if (!root[name].IsDefined()) {
        top.Fail(used_at[name], "task '" + name + "' is not defined; add a top-level `" + name +
                                    ": {type: ...}` (types: " + model::Join(kTaskTypes) + ")",
                 stack_node[i][j]);
      }
    }
  }
  for (size_t k = 0; k < out.constraint_names.size(); ++k) {
    const std::string& name = out.constraint_names[k];
    if (!root[name].IsDefined() && !kBuiltinConstraints.count(name)) {
      top.Fail("constraints[" + std::to_string(k) + "] '" + name + "'",
               "constraint '" + name + "' is not defined; add a top-level `" + name +
                   ": {type: ...}` (types: " + model::Join(kConstraintTypes) +
                   "; built-in without definition: joint_limits, velocity_limits)",
               top.Get("constraints")[k]);
    }
  }
  // ... and every other top-level key is a definition that is used.
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();
    if (key == "solver_options" || key == "stack" || key == "constraints" ||
        key == "command_gains" || key == "servo_rate_hz" || key == "trajectory_governor") {
      continue;
    }
    if (!used_at.count(key)) {
      top.Fail(key, "defined but used neither in `stack` nor in `constraints` (a typo?); "
                    "the names used are: " + [&] {
                      std::vector<std::string> names;
                      for (const auto& u : used_at) names.push_back(u.first);
                      return model::Join(names);
                    }(), kv.first);
    }
    top.Allow({key});
  }
  if (top.Has("command_gains")) out.command_gains = ReadCommandGains(top, robot);
  out.servo = ServoFor(top, robot, out.command_gains, out.context.dt_s);
  if (top.Has("trajectory_governor")) {
    const Scope g(source, "trajectory_governor", top.Get("trajectory_governor"));
    out.governor.enabled = g.Bool("enabled", out.governor.enabled);
    out.governor.slow_down_s = g.Number("slow_down_s", out.governor.slow_down_s, kPositive);
    out.governor.speed_up_s = g.Number("speed_up_s", out.governor.speed_up_s, kPositive);
    g.CheckUnknown();
  }
  top.CheckUnknown();

  // Tasks, level by level.
  out.stack = std::make_unique<Stack>(out.options, robot.nv());
  for (size_t i = 0; i < out.levels.size(); ++i) {
    std::vector<std::unique_ptr<Task>> level;
    for (size_t j = 0; j < out.levels[i].size(); ++j) {
      const std::string& name = out.levels[i][j];
      const std::string where = "stack[" + std::to_string(i) + "][" + std::to_string(j) + "] '" + name + "'";
      const Scope s(source, where, root[name]);
      const std::string type = s.String("type");
      if (!Contains(kTaskTypes, type)) {
        s.Fail("type", "unknown task type '" + type + "'; the task types are: " + model::Join(kTaskTypes) +
                           (Contains(kConstraintTypes, type) ? " (" + type + " is a constraint: list it under `constraints`)" : ""));
      }
      std::unique_ptr<Task> task;
      try {
        task = BuildTask(s, name, type, robot);
      } catch (const std::invalid_argument& e) {
        s.Fail("", e.what());
      }
      s.CheckUnknown();
      out.tasks[name] = task.get();
      out.types[name] = type;
      level.push_back(std::move(task));
    }
    try {
      out.stack->AddLevel(std::move(level));
    } catch (const std::invalid_argument& e) {
      throw StackConfigError(source + ": solver_options: back_end: " + e.what());
    }
  }

  // Constraints.
  for (size_t k = 0; k < out.constraint_names.size(); ++k) {
    const std::string& name = out.constraint_names[k];
    const std::string where = "constraints[" + std::to_string(k) + "] '" + name + "'";
    YAML::Node def(YAML::NodeType::Map);
    if (root[name].IsDefined()) {
      def = root[name];
    } else {
      def["type"] = kBuiltinConstraints.at(name);  // checked above
    }
    const Scope s(source, where, def);
    const std::string type = s.String("type");
    if (!Contains(kConstraintTypes, type)) {
      s.Fail("type", "unknown constraint type '" + type + "'; the constraint types are: " +
                         model::Join(kConstraintTypes) +
                         (Contains(kTaskTypes, type) ? " (" + type + " is a task: put it in `stack`)" : ""));
    }
    std::unique_ptr<Constraint> constraint;
    try {
      constraint = BuildConstraint(s, name, type, robot, out);
    } catch (const std::invalid_argument& e) {
      s.Fail("", e.what());
    }
    s.CheckUnknown();
    if (auto* limits = dynamic_cast<TorqueLimits*>(constraint.get())) {
      if (out.torque_limits != nullptr) {
        s.Fail("type", "a second TorqueLimits constraint; a stack has at most one (put every "
                       "limited joint in the first one's `limits`)");
      }
      out.torque_limits = limits;
    }
    out.constraints[name] = constraint.get();
    out.types[name] = type;
    out.stack->AddConstraint(std::move(constraint));
  }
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
