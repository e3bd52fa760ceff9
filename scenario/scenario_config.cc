#include "scenario/scenario_config.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "controllers/config/yaml_node.h"
#include "model/join.h"
#include "scenario/csv_writer.h"

namespace wbc::scenario {
namespace {

using controllers::YamlNode;

// The line of `key` in c's file, or of its nearest enclosing key that has
// one; 0 if none has.
int KeyLine(const ScenarioConfig& c, const std::string& key) {
  std::string k = key;
  while (!k.empty()) {
    const auto it = c.key_lines.find(k);
    if (it != c.key_lines.end()) return it->second;
    const auto cut = k.find_last_of(".[");
    if (cut == std::string::npos) break;
    k = k.substr(0, cut);
  }
  return 0;
}

// A message about `key` of c after parsing (the YamlNode is gone by then).
[[noreturn]] void FailAt(const ScenarioConfig& c, const std::string& key, const std::string& what) {
  throw controllers::ConfigError(controllers::ConfigErrorText(c.file, KeyLine(c, key), key, what));
}

// A list of n numbers into out.
void ReadVector(const YamlNode& n, double* out, int count) {
  if (!n.IsSequence() || static_cast<int>(n.size()) != count)
    n.Fail("expected a list of " + std::to_string(count) + " numbers, got " + n.Describe());
  for (int i = 0; i < count; ++i) out[i] = n.At(static_cast<std::size_t>(i)).Number();
}

// One of `names` (YAML spelling) -> its value; fails listing them.
template <class E, std::size_t N>
E Choose(const YamlNode& n, const std::pair<const char*, E> (&names)[N]) {
  std::vector<std::string> list;
  for (const auto& [name, value] : names) list.push_back(name);
  const std::string v = n.Choice(list);
  for (const auto& [name, value] : names)
    if (v == name) return value;
  return names[0].second;  // not reached: Choice fails for any other
}

bool ValidName(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
  return true;
}

bool ValidMark(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.')) return false;
  return true;
}

std::string Directory(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

std::string Resolve(const std::string& dir, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  return dir + "/" + path;
}

TimeRef ReadTimeRef(const YamlNode& n) {
  try {
    return ParseTimeRef(n.String());
  } catch (const std::invalid_argument& e) {
    n.Fail(e.what());
  }
}

void ParseQuaternion(const YamlNode& n, double* q) {
  ReadVector(n, q, 4);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-6)
    n.Fail("expected a unit quaternion w x y z, its norm is " + std::to_string(norm));
}

lcmtypes::TrajectoryProfile ParseProfile(const YamlNode& n) {
  constexpr auto kLinear = lcmtypes::TrajectoryProfile::kLinear;
  constexpr auto kJerk = lcmtypes::TrajectoryProfile::kMinimumJerk;
  return Choose(n, {std::pair{lcmtypes::ProfileName(kLinear), kLinear},
                    std::pair{lcmtypes::ProfileName(kJerk), kJerk}});
}

// `planned: F` (F > 0) of a step that otherwise gives `instead`.
void ReadPlanned(const YamlNode& b, const char* instead, Step* s) {
  if (b.Has(instead))
    b.Get(instead).Fail(std::string("give either ") + instead + " or planned (the target from the plan), not both");
  s->planned = true;
  s->planned_fraction = b.Get("planned").Number(controllers::kPositive);
}

Step ParseStep(const YamlNode& n) {
  Step s;
  s.key = n.path();
  if (!n.IsMap()) n.Fail("expected a map with one step kind (wait, settle, move, move_to, "
                         "set_pose, activate, torque_limit, posture, gains) and an optional mark");
  std::string kind;
  for (const YamlNode& key : n.Keys()) {
    const std::string k = key.String();
    if (k == "mark") continue;
    if (!kind.empty()) n.Fail("one step kind per step, got '" + kind + "' and '" + k + "'");
    kind = k;
  }
  if (kind.empty()) n.Fail("missing the step kind (wait, settle, move, ...)");
  if (n.Has("mark")) {
    s.mark = n.Get("mark").String();
    if (!ValidMark(s.mark) || s.mark == "start" || s.mark == "end")
      n.Get("mark").Fail("expected a name of letters, digits, '_' and '.', other than "
                         "'start' and 'end', got '" + s.mark + "'");
  }
  const YamlNode b = n.Get(kind);
  if (kind == "wait") {
    s.kind = StepKind::kWait;
    s.duration_s = b.Number(controllers::kPositive);
  } else if (kind == "settle") {
    s.kind = StepKind::kSettle;
    b.CheckUnknown({"max_s", "min_s", "window_s", "speed_tol"});
    s.duration_s = b.Get("max_s").Number(controllers::kPositive);
    s.min_s = b.Number("min_s", 0.0, controllers::kNonNegative);
    s.window_s = b.Number("window_s", s.window_s, controllers::kNonNegative);
    s.speed_tol = b.Number("speed_tol", 0.01, controllers::kPositive);
    if (s.min_s + s.window_s > s.duration_s)
      b.Get("max_s").Fail("the robot can never settle: min_s + window_s (" +
                          std::to_string(s.min_s) + " + " + std::to_string(s.window_s) +
                          " s) is more than max_s; make max_s at least their sum");
  } else if (kind == "move") {
    s.kind = StepKind::kMove;
    b.CheckUnknown({"tasks", "offset", "duration_s", "wait", "profile"});
    s.tasks = b.Get("tasks").StringOrList();
    if (s.tasks.empty()) b.Get("tasks").Fail("expected at least one task");
    ReadVector(b.Get("offset"), s.offset, 3);
    s.duration_s = b.Get("duration_s").Number(controllers::kPositive);
    s.wait = b.Bool("wait", s.wait);
    if (b.Has("profile")) s.profile = ParseProfile(b.Get("profile"));
  } else if (kind == "move_to" || kind == "set_pose") {
    s.kind = kind == "move_to" ? StepKind::kMoveTo : StepKind::kSetPose;
    if (s.kind == StepKind::kMoveTo)
      b.CheckUnknown({"task", "position", "planned", "orientation", "duration_s", "wait", "profile"});
    else
      b.CheckUnknown({"task", "position", "orientation"});
    s.tasks = {b.Get("task").String()};
    if (b.Has("planned")) ReadPlanned(b, "position", &s);
    else ReadVector(b.Get("position"), s.position, 3);
    if (b.Has("orientation")) {
      ParseQuaternion(b.Get("orientation"), s.orientation);
      s.has_orientation = true;
    }
    if (s.kind == StepKind::kMoveTo) {
      s.duration_s = b.Get("duration_s").Number(controllers::kPositive);
      s.wait = b.Bool("wait", s.wait);
      if (b.Has("profile")) s.profile = ParseProfile(b.Get("profile"));
    }
  } else if (kind == "activate") {
    s.kind = StepKind::kActivate;
    b.CheckUnknown({"name", "active"});
    s.tasks = {b.Get("name").String()};
    s.active = b.Get("active").Bool();
  } else if (kind == "torque_limit") {
    s.kind = StepKind::kTorqueLimit;
    b.CheckUnknown({"constraint", "joints", "value"});
    s.tasks = {b.Get("constraint").String()};
    s.joints = b.Get("joints").StringOrList();
    if (s.joints.empty()) b.Get("joints").Fail("expected at least one joint or group");
    s.values = {b.Get("value").Number(controllers::kPositive)};
  } else if (kind == "posture") {
    s.kind = StepKind::kPosture;
    b.CheckUnknown({"task", "joints", "planned"});
    s.tasks = {b.Get("task").String()};
    if (b.Has("planned")) {
      ReadPlanned(b, "joints", &s);
    } else {
      const YamlNode j = b.Get("joints");
      if (!j.IsMap() || j.size() == 0) j.Fail("expected a map joint name -> rad");
      for (const YamlNode& key : j.Keys()) {
        s.joints.push_back(key.String());
        s.values.push_back(j.Child(key.String()).Number());
      }
    }
  } else if (kind == "gains") {
    s.kind = StepKind::kGains;
    b.CheckUnknown({"task", "lambda", "weight"});
    s.tasks = {b.Get("task").String()};
    s.lambda = b.Get("lambda").Number(controllers::kUnit);
    s.weight = b.Get("weight").Number(controllers::kPositive);
  } else {
    n.Fail("unknown step kind '" + kind + "'; kinds are: wait, settle, move, move_to, "
           "set_pose, activate, torque_limit, posture, gains");
  }
  return s;
}

std::vector<Step> ParseSteps(const YamlNode& n) {
  if (!n.IsSequence()) n.Fail("expected a list of steps");
  std::vector<Step> steps;
  for (std::size_t i = 0; i < n.size(); ++i) steps.push_back(ParseStep(n.At(i)));
  return steps;
}

constexpr Metric kMetrics[] = {
    Metric::kPeakAbsTau,         Metric::kPeakAbsQd,          Metric::kPeakAbsTaskError,
    Metric::kMinBaseHeight,      Metric::kMaxFootSlip,        Metric::kSolverFailures,
    Metric::kTorquePredictionError, Metric::kBindingTicks,    Metric::kRowsBindAtPeak,
    Metric::kRelaxedTicks,       Metric::kSelfContacts,       Metric::kMinSelfDistance,
    Metric::kPeakOverLimit,      Metric::kTorqueFaults,       Metric::kMinTrajectoryRate,
    Metric::kTrajectorySlowedTicks, Metric::kConstraintBindingTicks, Metric::kRefusedReferences};

// The metric keys of checks and comparisons.
constexpr const char* kSpecKeys[] = {"joints", "binding", "task", "axis", "constraint",
                                     "frames", "allow_relaxed", "statistic", "near_limit", "rows"};

// The keys a metric reads: required, then optional.
struct MetricKeys {
  std::vector<std::string> required, optional;
};
MetricKeys KeysOf(Metric m, bool z_alias) {
  switch (m) {
    case Metric::kPeakAbsTau:
    case Metric::kPeakAbsQd:
    case Metric::kPeakOverLimit: return {{"joints"}, {}};
    case Metric::kPeakAbsTaskError:
      return z_alias ? MetricKeys{{"task"}, {}} : MetricKeys{{"task", "axis"}, {}};
    case Metric::kMaxFootSlip: return {{}, {"frames"}};
    case Metric::kSolverFailures: return {{}, {"allow_relaxed"}};
    case Metric::kTorquePredictionError: return {{"joints", "statistic"}, {"near_limit"}};
    case Metric::kBindingTicks: return {{}, {"joints", "rows"}};
    case Metric::kRowsBindAtPeak: return {{"joints"}, {"binding"}};
    case Metric::kRelaxedTicks:
    case Metric::kTorqueFaults: return {{}, {"joints"}};
    case Metric::kConstraintBindingTicks: return {{"constraint"}, {}};
    case Metric::kRefusedReferences: return {{}, {"task"}};
    case Metric::kMinBaseHeight:
    case Metric::kSelfContacts:
    case Metric::kMinSelfDistance:
    case Metric::kMinTrajectoryRate:
    case Metric::kTrajectorySlowedTicks: return {{}, {}};
  }
  return {};
}

// Joint and group names, or the word `limited` alone.
std::vector<std::string> ParseJoints(const YamlNode& n, bool allow_limited, bool* limited) {
  const std::vector<std::string> names = n.StringOrList();
  if (names.empty()) n.Fail("expected at least one joint or group");
  for (const auto& j : names) {
    if (j != "limited") continue;
    if (!allow_limited)
      n.Fail("'limited' is not a joint here; list joints or groups");
    if (names.size() > 1)
      n.Fail("'limited' stands alone (the joints whose nominal torque limit in the status is "
             "below their URDF effort); otherwise list joints or groups");
    *limited = true;
    return {};
  }
  return names;
}

// Reads the metric fields of a check or comparison map.
MetricSpec ParseMetricSpec(const YamlNode& n) {
  MetricSpec spec;
  const YamlNode metric = n.Get("metric");
  const std::string name = metric.String();
  // peak_abs_task_z_error: peak_abs_task_error with axis z, kept for files
  // that use it.
  const bool z_alias = name == "peak_abs_task_z_error";
  bool known = z_alias;
  if (z_alias) spec.metric = Metric::kPeakAbsTaskError;
  std::vector<std::string> list;
  for (Metric k : kMetrics) {
    list.push_back(MetricName(k));
    if (name == MetricName(k)) {
      spec.metric = k;
      known = true;
    }
  }
  if (!known)
    metric.Fail("unknown metric '" + name + "'; metrics are: " + model::Join(list) +
                " (and peak_abs_task_z_error = peak_abs_task_error with axis: z)");
  const MetricKeys keys = KeysOf(spec.metric, z_alias);
  for (const char* k : kSpecKeys) {
    if (!n.Has(k)) continue;
    bool reads = false;
    for (const auto& r : keys.required) reads = reads || r == k;
    for (const auto& o : keys.optional) reads = reads || o == k;
    if (!reads) {
      std::vector<std::string> all = keys.required;
      all.insert(all.end(), keys.optional.begin(), keys.optional.end());
      std::string reads_list;
      for (const auto& a : all) reads_list += std::string(reads_list.empty() ? "" : ", ") + a;
      n.Get(k).Fail("metric " + name + " does not read '" + k + "'" +
                    (all.empty() ? std::string("; it reads no key")
                                 : "; it reads: " + reads_list) +
                    (z_alias && std::string(k) == "axis"
                         ? " (use metric peak_abs_task_error for another axis)"
                         : ""));
    }
  }
  for (const auto& r : keys.required) n.Get(r);  // fails "KEY: missing"
  if (n.Has("joints")) spec.joints = ParseJoints(n.Get("joints"), true, &spec.limited_joints);
  if (n.Has("binding")) {
    bool limited = false;
    spec.binding = ParseJoints(n.Get("binding"), false, &limited);
  }
  if (n.Has("task")) spec.task = n.Get("task").String();
  if (n.Has("axis"))
    spec.axis = Choose(n.Get("axis"),
                       {std::pair{"x", TaskAxis::kX}, std::pair{"y", TaskAxis::kY},
                        std::pair{"z", TaskAxis::kZ}, std::pair{"position", TaskAxis::kPosition},
                        std::pair{"orientation", TaskAxis::kOrientation}});
  if (n.Has("constraint")) spec.constraint = n.Get("constraint").String();
  if (n.Has("frames")) spec.frames = n.Get("frames").StringOrList();
  spec.allow_relaxed = n.Bool("allow_relaxed", spec.allow_relaxed);
  if (n.Has("statistic"))
    spec.statistic = Choose(n.Get("statistic"),
                            {std::pair{"median", Statistic::kMedian},
                             std::pair{"p95", Statistic::kP95}, std::pair{"max", Statistic::kMax}});
  spec.near_limit = n.Number("near_limit", spec.near_limit, controllers::kClosedUnit);
  if (n.Has("rows"))
    spec.rows = Choose(n.Get("rows"),
                       {std::pair{"torque", RowSet::kTorque}, std::pair{"static", RowSet::kStatic},
                        std::pair{"relaxed", RowSet::kRelaxed}, std::pair{"any", RowSet::kAny}});
  if (n.Has("from")) spec.from = ReadTimeRef(n.Get("from"));
  if (n.Has("to")) spec.to = ReadTimeRef(n.Get("to"));
  return spec;
}

CheckConfig ParseCheck(const YamlNode& n) {
  n.CheckUnknown({"name", "runs", "metric", "joints", "binding", "task", "axis", "constraint",
               "frames", "allow_relaxed", "statistic", "near_limit", "rows", "from", "to", "max",
               "min", "above", "below"});
  CheckConfig c;
  c.key = n.path();
  c.name = n.Get("name").String();
  if (!ValidName(c.name)) n.Get("name").Fail("expected letters, digits, '_' or '-'");
  if (n.Has("runs")) c.runs = n.Get("runs").StringOrList();
  c.spec = ParseMetricSpec(n);
  int bounds = 0;
  const std::pair<const char*, BoundKind> kinds[] = {{"max", BoundKind::kMax},
                                                     {"min", BoundKind::kMin},
                                                     {"above", BoundKind::kAbove},
                                                     {"below", BoundKind::kBelow}};
  for (const auto& [word, kind] : kinds) {
    if (!n.Has(word)) continue;
    ++bounds;
    c.bound.kind = kind;
    c.bound.value = n.Get(word).Number();
  }
  if (bounds != 1) n.Fail("expected exactly one of max, min, above, below");
  return c;
}

ComparisonConfig ParseComparison(const YamlNode& n) {
  n.CheckUnknown({"name", "metric", "joints", "binding", "task", "axis", "constraint", "frames",
               "allow_relaxed", "statistic", "near_limit", "rows", "from", "to", "greater", "than",
               "margin"});
  ComparisonConfig c;
  c.key = n.path();
  c.name = n.Get("name").String();
  if (!ValidName(c.name)) n.Get("name").Fail("expected letters, digits, '_' or '-'");
  c.spec = ParseMetricSpec(n);
  c.greater_run = n.Get("greater").String();
  c.lesser_run = n.Get("than").String();
  if (c.greater_run == c.lesser_run) n.Get("than").Fail("expected a run other than 'greater'");
  c.margin = n.Number("margin", c.margin, controllers::kNonNegative);
  return c;
}

PlotConfig ParsePlot(const YamlNode& n) {
  n.CheckUnknown({"file", "title", "ylabel", "solid", "dashed", "limit", "panels"});
  PlotConfig p;
  p.key = n.path();
  p.file = n.Get("file").String();
  if (p.file.size() < 5 || p.file.substr(p.file.size() - 4) != ".png" ||
      p.file.find('/') != std::string::npos)
    n.Get("file").Fail("expected a file name ending in .png (no directory)");
  p.title = n.String("title", p.title);
  p.ylabel = n.String("ylabel", p.ylabel);
  p.solid = n.Get("solid").String();
  p.dashed = n.String("dashed", p.dashed);
  p.limit = n.Number("limit", p.limit, controllers::kNonNegative);
  const YamlNode panels = n.Get("panels");
  if (!panels.IsSequence() || panels.size() == 0) panels.Fail("expected a list of panels");
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const YamlNode pn = panels.At(i);
    pn.CheckUnknown({"title", "columns", "binding"});
    PlotPanel panel;
    panel.title = pn.String("title", panel.title);
    const YamlNode columns = pn.Get("columns");
    if (!columns.IsSequence() || columns.size() == 0)
      columns.Fail("expected a list of CSV columns (a name, or {column: NAME, with: lines | "
                   "steps | points})");
    for (std::size_t c = 0; c < columns.size(); ++c) {
      const YamlNode col = columns.At(c);
      PlotColumn pc;
      if (col.IsMap()) {
        col.CheckUnknown({"column", "with"});
        pc.column = col.Get("column").String();
        if (col.Has("with"))
          pc.style = Choose(col.Get("with"),
                            {std::pair{"lines", PlotStyle::kLines},
                             std::pair{"steps", PlotStyle::kSteps},
                             std::pair{"points", PlotStyle::kPoints}});
      } else {
        pc.column = col.String();
      }
      panel.columns.push_back(pc);
    }
    if (pn.Has("binding")) {
      panel.binding = pn.Get("binding").StringOrList();
      if (panel.binding.empty()) pn.Get("binding").Fail("expected at least one joint or group");
    }
    p.panels.push_back(panel);
  }
  return p;
}

}  // namespace

TimeRef ParseTimeRef(const std::string& text) {
  const std::string forms =
      "expected a time: a number of seconds, a mark (start, end, NAME, NAME.end) or a mark "
      "plus or minus seconds (\"bottom+0.1\"), got '" + text + "'";
  if (text.empty()) throw std::invalid_argument(forms);
  char* end = nullptr;
  const double absolute = std::strtod(text.c_str(), &end);
  if (*end == '\0') {
    if (!std::isfinite(absolute)) throw std::invalid_argument(forms);
    return TimeRef{"", absolute};
  }
  TimeRef ref;
  const auto sign = text.find_first_of("+-");
  ref.mark = text.substr(0, sign);
  if (!ValidMark(ref.mark)) throw std::invalid_argument(forms);
  if (sign != std::string::npos) {
    const std::string number = text.substr(sign + 1);
    const double offset = std::strtod(number.c_str(), &end);
    if (number.empty() || *end != '\0' || !std::isfinite(offset) || number[0] == '+' ||
        number[0] == '-')
      throw std::invalid_argument(forms);
    ref.offset_s = text[sign] == '-' ? -offset : offset;
  }
  return ref;
}

std::string FormatTimeRef(const TimeRef& ref) {
  std::ostringstream out;
  if (ref.mark.empty()) {
    out << ref.offset_s << " s";
    return out.str();
  }
  out << ref.mark;
  if (ref.offset_s > 0) out << "+" << ref.offset_s;
  if (ref.offset_s < 0) out << "-" << -ref.offset_s;
  return out.str();
}

const char* StepKindName(StepKind kind) {
  switch (kind) {
    case StepKind::kWait: return "wait";
    case StepKind::kSettle: return "settle";
    case StepKind::kMove: return "move";
    case StepKind::kMoveTo: return "move_to";
    case StepKind::kSetPose: return "set_pose";
    case StepKind::kActivate: return "activate";
    case StepKind::kTorqueLimit: return "torque_limit";
    case StepKind::kPosture: return "posture";
    case StepKind::kGains: return "gains";
  }
  return "unknown";
}

const char* MetricName(Metric metric) {
  switch (metric) {
    case Metric::kPeakAbsTau: return "peak_abs_tau";
    case Metric::kPeakAbsQd: return "peak_abs_qd";
    case Metric::kPeakAbsTaskError: return "peak_abs_task_error";
    case Metric::kMinBaseHeight: return "min_base_height";
    case Metric::kMaxFootSlip: return "max_foot_slip";
    case Metric::kSolverFailures: return "solver_failures";
    case Metric::kTorquePredictionError: return "torque_prediction_error";
    case Metric::kBindingTicks: return "binding_ticks";
    case Metric::kRowsBindAtPeak: return "rows_bind_at_peak";
    case Metric::kRelaxedTicks: return "relaxed_ticks";
    case Metric::kSelfContacts: return "self_contacts";
    case Metric::kMinSelfDistance: return "min_self_distance";
    case Metric::kPeakOverLimit: return "peak_over_limit";
    case Metric::kTorqueFaults: return "torque_faults";
    case Metric::kMinTrajectoryRate: return "min_trajectory_rate";
    case Metric::kTrajectorySlowedTicks: return "trajectory_slowed_ticks";
    case Metric::kRefusedReferences: return "refused_references";
    case Metric::kConstraintBindingTicks: return "constraint_binding_ticks";
  }
  return "unknown";
}

const char* TaskAxisName(TaskAxis axis) {
  switch (axis) {
    case TaskAxis::kX: return "x";
    case TaskAxis::kY: return "y";
    case TaskAxis::kZ: return "z";
    case TaskAxis::kPosition: return "position";
    case TaskAxis::kOrientation: return "orientation";
  }
  return "unknown";
}

const char* StatisticName(Statistic statistic) {
  switch (statistic) {
    case Statistic::kMedian: return "median";
    case Statistic::kP95: return "p95";
    case Statistic::kMax: return "max";
  }
  return "unknown";
}

const char* RowSetName(RowSet rows) {
  switch (rows) {
    case RowSet::kTorque: return "torque";
    case RowSet::kStatic: return "static";
    case RowSet::kRelaxed: return "relaxed";
    case RowSet::kAny: return "any";
  }
  return "unknown";
}

ScenarioConfig ParseScenario(const std::string& yaml_text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) +
                             ": not valid YAML: " + e.msg);
  }
  ScenarioConfig c;
  const YamlNode top(root, file, "", &c.key_lines);
  if (!top.IsMap()) top.Fail("expected a map with keys name, stack, runs, checks, ...");
  top.CheckUnknown({"name", "stack", "model", "plan", "channel_prefix", "sim", "daemon", "attach",
                 "timeout_s", "startup_timeout_s", "stop_grace_s", "daemon_startup_s", "settle_filter_s",
                 "foot_frames",
                 "tracked_tasks", "summary_joints", "parameters", "setup", "motion", "runs", "checks", "comparisons",
                 "plots"});
  const std::string dir = Directory(file);
  c.file = file;
  c.name = top.Get("name").String();
  if (!ValidName(c.name)) top.Get("name").Fail("expected letters, digits, '_' or '-'");
  c.stack = Resolve(dir, top.Get("stack").String());
  const YamlNode model = top.Get("model");
  model.CheckUnknown({"urdf", "srdf", "mjcf"});
  c.urdf = Resolve(dir, model.Get("urdf").String());
  if (model.Has("srdf")) c.srdf = Resolve(dir, model.Get("srdf").String());
  c.mjcf = Resolve(dir, model.Get("mjcf").String());
  if (top.Has("plan")) c.plan = Resolve(dir, top.Get("plan").String());
  c.channel_prefix = top.String("channel_prefix", c.channel_prefix);
  if (top.Has("sim")) {
    const YamlNode sim = top.Get("sim");
    sim.CheckUnknown({"mode", "args"});
    c.sim_mode = sim.Choice("mode", c.sim_mode, {"lockstep", "realtime", "fast"});
    if (sim.Has("args")) c.sim_args = sim.Get("args").StringOrList();
  }
  if (top.Has("daemon")) {
    const YamlNode daemon = top.Get("daemon");
    daemon.CheckUnknown({"rate_hz", "plan", "args"});
    c.daemon_rate_hz = daemon.Number("rate_hz", c.daemon_rate_hz, controllers::kPositive);
    if (daemon.Has("plan")) c.daemon_plan = Resolve(dir, daemon.Get("plan").String());
    if (daemon.Has("args")) c.daemon_args = daemon.Get("args").StringOrList();
  }
  c.attach = top.Bool("attach", c.attach);
  c.timeout_s = top.Number("timeout_s", c.timeout_s, controllers::kPositive);
  c.startup_timeout_s = top.Number("startup_timeout_s", c.startup_timeout_s, controllers::kPositive);
  c.stop_grace_s = top.Number("stop_grace_s", c.stop_grace_s, controllers::kPositive);
  c.daemon_startup_s = top.Number("daemon_startup_s", c.daemon_startup_s, controllers::kNonNegative);
  c.settle_filter_s = top.Number("settle_filter_s", c.settle_filter_s, controllers::kNonNegative);
  if (top.Has("foot_frames")) c.foot_frames = top.Get("foot_frames").StringOrList();
  if (top.Has("tracked_tasks")) {
    const YamlNode tasks = top.Get("tracked_tasks");
    if (!tasks.IsSequence()) tasks.Fail("expected a list of {task, distal, base}");
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      const YamlNode t = tasks.At(i);
      t.CheckUnknown({"task", "distal", "base"});
      TrackedTask tt;
      tt.task = t.Get("task").String();
      tt.distal_frame = t.Get("distal").String();
      tt.base_frame = t.String("base", "world");
      for (const auto& other : c.tracked_tasks)
        if (other.task == tt.task) t.Get("task").Fail("task '" + tt.task + "' tracked twice");
      c.tracked_tasks.push_back(tt);
    }
  }
  if (top.Has("summary_joints")) c.summary_joints = top.Get("summary_joints").StringOrList();
  if (top.Has("setup")) c.setup = ParseSteps(top.Get("setup"));
  if (top.Has("motion")) c.motion = ParseSteps(top.Get("motion"));
  const YamlNode runs = top.Get("runs");
  if (!runs.IsSequence() || runs.size() == 0) runs.Fail("expected a list of runs");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const YamlNode r = runs.At(i);
    r.CheckUnknown({"name", "stack", "steps"});
    RunConfig run;
    run.key = r.path();
    run.name = r.Get("name").String();
    if (r.Has("stack")) run.stack = Resolve(dir, r.Get("stack").String());
    if (!ValidName(run.name)) r.Get("name").Fail("expected letters, digits, '_' or '-'");
    for (const auto& other : c.runs)
      if (other.name == run.name) r.Get("name").Fail("two runs named '" + run.name + "'");
    run.steps = ParseSteps(r.Get("steps"));
    c.runs.push_back(run);
  }
  if (top.Has("checks")) {
    const YamlNode checks = top.Get("checks");
    if (!checks.IsSequence()) checks.Fail("expected a list of checks");
    for (std::size_t i = 0; i < checks.size(); ++i) c.checks.push_back(ParseCheck(checks.At(i)));
  }
  if (top.Has("comparisons")) {
    const YamlNode cmp = top.Get("comparisons");
    if (!cmp.IsSequence()) cmp.Fail("expected a list of comparisons");
    for (std::size_t i = 0; i < cmp.size(); ++i)
      c.comparisons.push_back(ParseComparison(cmp.At(i)));
  }
  if (top.Has("plots")) {
    const YamlNode plots = top.Get("plots");
    if (!plots.IsSequence()) plots.Fail("expected a list of plots");
    for (std::size_t i = 0; i < plots.size(); ++i) c.plots.push_back(ParsePlot(plots.At(i)));
  }
  // Marks must be unique across setup + each run's steps.
  for (const auto& run : c.runs) {
    std::set<std::string> marks;
    for (const auto& s : RunSteps(c, run))
        if (!s.mark.empty() && !marks.insert(s.mark).second)
          FailAt(c, s.key + ".mark", "mark '" + s.mark + "' is used twice in run '" + run.name + "'");
  }
  return c;
}

std::vector<Step> RunSteps(const ScenarioConfig& config, const RunConfig& run) {
  std::vector<Step> steps = config.setup;
  steps.insert(steps.end(), run.steps.begin(), run.steps.end());
  steps.insert(steps.end(), config.motion.begin(), config.motion.end());
  return steps;
}

ScenarioConfig LoadScenarioFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the scenario file; check the path");
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

std::string Where(const ScenarioConfig& config, const std::string& key) {
  return controllers::ConfigPlace(config.file, KeyLine(config, key), key);
}

namespace {

// Expands joint and group names in place; fails naming the key.
void ExpandJoints(const model::RobotDescription& robot, const ScenarioConfig& c,
                  const std::string& key, std::vector<std::string>* names,
                  std::vector<double>* values = nullptr) {
  std::vector<std::string> out;
  std::vector<double> out_values;
  for (std::size_t i = 0; i < names->size(); ++i) {
    const std::string& n = (*names)[i];
    const double value = values && !values->empty() ? (*values)[std::min(i, values->size() - 1)] : 0;
    const auto group = robot.groups.find(n);
    if (group != robot.groups.end()) {
      for (const auto& j : group->second) {
        out.push_back(j);
        out_values.push_back(value);
      }
      continue;
    }
    bool found = false;
    for (const auto& j : robot.joints) found = found || j.name == n;
    if (!found) {
      std::vector<std::string> joints, groups;
      for (const auto& j : robot.joints) joints.push_back(j.name);
      for (const auto& g : robot.groups) groups.push_back(g.first);
      const std::string item = names->size() > 1 ? key + "[" + std::to_string(i) + "]" : key;
      FailAt(c, item, "unknown joint or group '" + n + "'; joints are: " + model::Join(joints) +
                          "; groups are: " + model::Join(groups));
    }
    out.push_back(n);
    out_values.push_back(value);
  }
  *names = out;
  if (values) *values = out_values;
}

void CheckFrame(const model::RobotDescription& robot, const ScenarioConfig& c,
                const std::string& key, const std::string& frame) {
  for (const auto& f : robot.frames)
    if (f.name == frame) return;
  std::vector<std::string> names;
  for (const auto& f : robot.frames) names.push_back(f.name);
  FailAt(c, key, "unknown frame '" + frame + "'; frames are: " + model::Join(names));
}

void CheckRun(const ScenarioConfig& c, const std::string& key, const std::string& run) {
  for (const auto& r : c.runs)
    if (r.name == run) return;
  std::vector<std::string> names;
  for (const auto& r : c.runs) names.push_back(r.name);
  FailAt(c, key, "unknown run '" + run + "'; runs are: " + model::Join(names));
}

void CheckTrackedTask(const ScenarioConfig& c, const std::string& key, const std::string& task) {
  for (const auto& t : c.tracked_tasks)
    if (t.task == task) return;
  std::vector<std::string> names;
  for (const auto& t : c.tracked_tasks) names.push_back(t.task);
  FailAt(c, key, "task '" + task + "' is not in tracked_tasks (" + model::Join(names) +
                     "); add it there with its distal frame");
}

std::string StackLists(const StackNames& s) {
  return "tasks are: " + model::Join(s.tasks) + "; constraints are: " + model::Join(s.constraints);
}

// `name` is a task of the stack, of `type` unless type is empty; `use`
// says what needs it ("move").
void CheckStackTask(const ScenarioConfig& c, const StackNames& s, const std::string& key,
                    const std::string& name, const std::string& type, const std::string& use) {
  if (!s.HasTask(name))
    FailAt(c, key, "unknown task '" + name + "' in the stack file " + s.file +
                       (s.HasConstraint(name) ? " (it is a constraint)" : "") + "; " +
                       StackLists(s));
  if (!type.empty() && s.Type(name) != type)
    FailAt(c, key, "'" + name + "' is a " + s.Type(name) + " task; " + use + " needs a " + type +
                       " task of the stack file " + s.file + ": " + model::Join(s.TasksOfType(type)));
}

void CheckStackConstraint(const ScenarioConfig& c, const StackNames& s, const std::string& key,
                          const std::string& name, const std::string& type,
                          const std::string& use) {
  if (!s.HasConstraint(name))
    FailAt(c, key, "unknown constraint '" + name + "' in the stack file " + s.file +
                       (s.HasTask(name) ? " (it is a task)" : "") + "; " + StackLists(s));
  if (!type.empty() && s.Type(name) != type)
    FailAt(c, key, "'" + name + "' is a " + s.Type(name) + " constraint; " + use + " needs a " +
                       type + " constraint of the stack file " + s.file + ": " +
                       model::Join(s.ConstraintsOfType(type)));
}

// A mark of a run in play order, with the earliest time it can be set.
struct TimePoint {
  int order = 0;         // start 0, a step's mark 2i + 1, its .end 2i + 2, end last
  double earliest_s = 0;  // the sum of the shortest durations of the steps before
  bool step_mark = false;  // set by a step (not start or end)
};

// The shortest time a step can take (ticks land at or after due times).
double ShortestDuration(const Step& s) {
  switch (s.kind) {
    case StepKind::kWait: return s.duration_s;
    case StepKind::kSettle: return s.min_s + s.window_s;
    case StepKind::kMove:
    case StepKind::kMoveTo: return s.wait ? s.duration_s : 0.0;
    default: return 0.0;
  }
}

// The marks of a run (start, each step's NAME and NAME.end, end) in play order.
std::vector<std::pair<std::string, TimePoint>> Timeline(const std::vector<Step>& steps) {
  std::vector<std::pair<std::string, TimePoint>> out{{"start", {0, 0.0, false}}};
  double t = 0.0;
  int order = 0;
  for (const auto& s : steps) {
    const double next = t + ShortestDuration(s);
    if (!s.mark.empty()) {
      out.push_back({s.mark, {order + 1, t, true}});
      out.push_back({s.mark + ".end", {order + 2, next, true}});
    }
    order += 2;
    t = next;
  }
  out.push_back({"end", {order + 1, t, false}});
  return out;
}

std::string Seconds(double s) {
  std::ostringstream out;
  out << s << " s";
  return out.str();
}

// The window's marks are set in `run`, and the window is not impossible.
void CheckWindow(const ScenarioConfig& c, const std::string& key, const MetricSpec& spec,
                 const RunConfig& run) {
  const auto timeline = Timeline(RunSteps(c, run));
  auto find = [&](const TimeRef& ref, const std::string& bound) {
    const std::string mark = ref.mark.empty() ? "start" : ref.mark;
    for (const auto& [name, point] : timeline)
      if (name == mark) return point;
    std::vector<std::string> marks;
    for (const auto& m : timeline) marks.push_back(m.first);
    FailAt(c, key + "." + bound,
           "mark '" + mark + "' is set by no step of run '" + run.name + "' (a step's `mark: NAME` "
           "sets NAME and NAME.end); marks are: " + model::Join(marks));
  };
  const TimePoint a = find(spec.from, "from");
  const TimePoint b = find(spec.to, "to");
  // from - to >= (a.earliest - b.earliest) + offsets when a comes at or after b.
  const double gap = (a.earliest_s - b.earliest_s) + (spec.from.offset_s - spec.to.offset_s);
  const bool after = a.order >= b.order && gap > 1e-6;
  const bool reversed = a.step_mark && b.step_mark && a.order > b.order &&
                        spec.from.offset_s >= spec.to.offset_s - 1e-9;
  if (!after && !reversed) return;
  std::string why;
  if (a.order == b.order) {
    why = spec.from.mark.empty() && spec.to.mark.empty() ? "" : " (the same mark, a later offset)";
  } else {
    const std::string ma = spec.from.mark.empty() ? "start" : spec.from.mark;
    const std::string mb = spec.to.mark.empty() ? "start" : spec.to.mark;
    why = " (steps play in order: '" + ma + "' comes " +
          (a.earliest_s > b.earliest_s ? "at least " + Seconds(a.earliest_s - b.earliest_s) + " "
                                       : std::string()) +
          "after '" + mb + "')";
  }
  FailAt(c, key + ".from",
         "the window is empty in run '" + run.name + "': from " + FormatTimeRef(spec.from) +
             " comes after to " + FormatTimeRef(spec.to) + why + "; swap them or fix the offsets");
}

void ValidateSpec(const model::RobotDescription& robot, const StackNames& stack,
                  ScenarioConfig* c, const std::string& key, MetricSpec* spec) {
  ExpandJoints(robot, *c, key + ".joints", &spec->joints);
  ExpandJoints(robot, *c, key + ".binding", &spec->binding);
  if (spec->metric == Metric::kPeakAbsTaskError) CheckTrackedTask(*c, key + ".task", spec->task);
  if (spec->metric == Metric::kRefusedReferences && !spec->task.empty())
    CheckStackTask(*c, stack, key + ".task", spec->task, "", "refused_references");
  if (spec->metric == Metric::kConstraintBindingTicks)
    CheckStackConstraint(*c, stack, key + ".constraint", spec->constraint, "",
                         "constraint_binding_ticks");
  if (spec->metric == Metric::kMaxFootSlip) {
    if (spec->frames.empty()) spec->frames = c->foot_frames;
    for (const auto& f : spec->frames) {
      if (std::find(c->foot_frames.begin(), c->foot_frames.end(), f) == c->foot_frames.end())
        FailAt(*c, key + ".frames",
               "frame '" + f + "' is not in foot_frames (" + model::Join(c->foot_frames) + ")");
    }
  }
}

void ValidateSteps(const model::RobotDescription& robot, const StackNames& stack,
                   ScenarioConfig* c, std::vector<Step>* steps) {
  for (auto& s : *steps) {
    const std::string key = s.key + "." + StepKindName(s.kind);
    switch (s.kind) {
      case StepKind::kMove:
        for (std::size_t i = 0; i < s.tasks.size(); ++i) {
          const std::string item = key + ".tasks[" + std::to_string(i) + "]";
          CheckStackTask(*c, stack, item, s.tasks[i], "Cartesian", "move");
          CheckTrackedTask(*c, item, s.tasks[i]);
        }
        break;
      case StepKind::kMoveTo:
      case StepKind::kSetPose:
        CheckStackTask(*c, stack, key + ".task", s.tasks.at(0), "Cartesian", StepKindName(s.kind));
        CheckTrackedTask(*c, key + ".task", s.tasks.at(0));
        break;
      case StepKind::kActivate:
        if (!stack.HasTask(s.tasks.at(0)) && !stack.HasConstraint(s.tasks.at(0)))
          FailAt(*c, key + ".name",
                 "unknown task or constraint '" + s.tasks.at(0) + "' in the stack file " +
                     stack.file + "; " + StackLists(stack));
        break;
      case StepKind::kTorqueLimit:
        CheckStackConstraint(*c, stack, key + ".constraint", s.tasks.at(0), "TorqueLimits",
                             "torque_limit");
        ExpandJoints(robot, *c, key + ".joints", &s.joints, &s.values);
        break;
      case StepKind::kPosture: {
        CheckStackTask(*c, stack, key + ".task", s.tasks.at(0), "Postural", "posture");
        std::vector<std::string> names = s.joints;
        ExpandJoints(robot, *c, key + ".joints", &names);
        if (names.size() != s.joints.size())
          FailAt(*c, key + ".joints", "expected joint names, not groups");
        break;
      }
      case StepKind::kGains:
        CheckStackTask(*c, stack, key + ".task", s.tasks.at(0), "", "gains");
        break;
      case StepKind::kWait:
      case StepKind::kSettle:
        break;
    }
  }
}

// A run's own stack must name what the scenario's does: the steps, checks
// and CSV columns are checked against the scenario's.
void CheckRunStack(const ScenarioConfig& c, const StackNames& stack, const RunConfig& run) {
  if (run.stack.empty()) return;
  const std::string key = run.key + ".stack";
  if (c.attach)
    FailAt(c, key, "a run's own stack needs its own wbcd, but the scenario attaches to a "
                   "running one (attach: true)");
  StackNames own;
  try {
    own = LoadStackNames(run.stack);
  } catch (const std::exception& e) {
    FailAt(c, key, e.what());
  }
  if (own.tasks != stack.tasks || own.constraints != stack.constraints ||
      own.types != stack.types || own.distal_link != stack.distal_link ||
      own.base_link != stack.base_link)
    FailAt(c, key,
           run.stack + " does not name the same tasks and constraints (types, frames) as " +
               stack.file + "; a run's stack may change settings only (" + StackLists(own) +
               ")");
}

}  // namespace

const std::string& RunStack(const ScenarioConfig& config, const RunConfig& run) {
  return run.stack.empty() ? config.stack : run.stack;
}

void ValidateScenario(const model::RobotDescription& robot, const StackNames& stack,
                      ScenarioConfig* c) {
  c->stack_names = stack;
  for (std::size_t i = 0; i < c->foot_frames.size(); ++i)
    CheckFrame(robot, *c, "foot_frames[" + std::to_string(i) + "]", c->foot_frames[i]);
  for (std::size_t i = 0; i < c->tracked_tasks.size(); ++i) {
    const TrackedTask& t = c->tracked_tasks[i];
    const std::string key = "tracked_tasks[" + std::to_string(i) + "]";
    CheckStackTask(*c, stack, key + ".task", t.task, "Cartesian", "tracked_tasks");
    CheckFrame(robot, *c, key + ".distal", t.distal_frame);
    if (t.base_frame != "world") CheckFrame(robot, *c, key + ".base", t.base_frame);
    const auto distal = stack.distal_link.find(t.task);
    if (distal != stack.distal_link.end() && distal->second != t.distal_frame)
      FailAt(*c, key + ".distal",
             "'" + t.distal_frame + "', but the stack's task '" + t.task + "' controls '" +
                 distal->second + "' (distal_link in " + stack.file +
                 "): the runner would measure another frame than the daemon moves");
    const auto base = stack.base_link.find(t.task);
    if (base != stack.base_link.end() && base->second != t.base_frame)
      FailAt(*c, key + ".base",
             "'" + t.base_frame + "', but the stack's task '" + t.task + "' is in '" +
                 base->second + "' (base_link in " + stack.file + ")");
  }
  ExpandJoints(robot, *c, "summary_joints", &c->summary_joints);
  ValidateSteps(robot, stack, c, &c->setup);
  ValidateSteps(robot, stack, c, &c->motion);
  for (auto& run : c->runs) ValidateSteps(robot, stack, c, &run.steps);
  for (const auto& run : c->runs) CheckRunStack(*c, stack, run);
  for (auto& check : c->checks) {
    for (std::size_t i = 0; i < check.runs.size(); ++i)
      CheckRun(*c, check.key + ".runs[" + std::to_string(i) + "]", check.runs[i]);
    ValidateSpec(robot, stack, c, check.key, &check.spec);
    for (const auto& run : c->runs)
      if (check.runs.empty() ||
          std::find(check.runs.begin(), check.runs.end(), run.name) != check.runs.end())
        CheckWindow(*c, check.key, check.spec, run);
  }
  for (auto& cmp : c->comparisons) {
    CheckRun(*c, cmp.key + ".greater", cmp.greater_run);
    CheckRun(*c, cmp.key + ".than", cmp.lesser_run);
    ValidateSpec(robot, stack, c, cmp.key, &cmp.spec);
    for (const auto& run : c->runs)
      if (run.name == cmp.greater_run || run.name == cmp.lesser_run)
        CheckWindow(*c, cmp.key, cmp.spec, run);
  }
  std::vector<std::string> joint_names;
  for (const auto& j : robot.joints) joint_names.push_back(j.name);
  std::vector<std::string> tasks;
  for (const auto& t : c->tracked_tasks) tasks.push_back(t.task);
  const std::vector<std::string> columns =
      CsvColumns(joint_names, tasks, c->foot_frames, stack.constraints, 0);
  for (auto& plot : c->plots) {
    CheckRun(*c, plot.key + ".solid", plot.solid);
    if (!plot.dashed.empty()) CheckRun(*c, plot.key + ".dashed", plot.dashed);
    for (std::size_t p = 0; p < plot.panels.size(); ++p) {
      const std::string key = plot.key + ".panels[" + std::to_string(p) + "]";
      PlotPanel& panel = plot.panels[p];
      for (std::size_t i = 0; i < panel.columns.size(); ++i) {
        const std::string& col = panel.columns[i].column;
        if (std::find(columns.begin(), columns.end(), col) == columns.end())
          FailAt(*c, key + ".columns[" + std::to_string(i) + "]",
                 "unknown CSV column '" + col + "'; columns are: " + model::Join(columns));
      }
      ExpandJoints(robot, *c, key + ".binding", &panel.binding);
    }
  }
}

}  // namespace wbc::scenario
