#include "planner/plan_report.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace wbc::planner {
namespace {

// JSON numbers: finite with 9 significant digits, otherwise null.
std::string Json(double v) {
  if (!std::isfinite(v)) return "null";
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}

std::string Json(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

template <class Seq, class F>
std::string JsonList(const Seq& seq, F item) {
  std::string out = "[";
  bool first = true;
  for (const auto& v : seq) {
    out += (first ? "" : ", ") + item(v);
    first = false;
  }
  return out + "]";
}

std::vector<double> Values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

}  // namespace

std::vector<Binding> BindingJoints(const PlanProblem& problem, const PlanResult& result) {
  std::vector<Binding> binding;
  for (int j : problem.limited_joints()) {
    const double bound = problem.torque_bound(j);
    if (std::abs(result.tau(j)) < bound - kBindingTolerance) continue;
    Binding b;
    b.joint = j;
    b.tau = result.tau(j);
    b.bound = bound;
    for (const LevelResult& level : result.levels)
      b.sensitivity.push_back(-problem.plan().sigma * std::abs(level.row_multipliers(problem.torque_row(j))));
    binding.push_back(b);
  }
  return binding;
}

void WriteText(const PlanProblem& problem, const PlanResult& result, std::ostream& out) {
  const auto& plan = problem.plan();
  const auto& robot = problem.robot();
  out << std::fixed;
  out << "plan " << plan.file << ": " << (result.solved ? "solved" : "NOT solved") << " in "
      << std::setprecision(1) << result.time_ms << " ms, largest hard-row violation "
      << std::scientific << std::setprecision(1) << result.max_hard_violation << std::fixed << "\n";
  for (size_t k = 0; k < result.levels.size(); ++k) {
    const LevelResult& l = result.levels[k];
    out << "  level " << k + 1 << " [";
    for (size_t t = 0; t < plan.levels[k].size(); ++t) out << (t ? ", " : "") << plan.levels[k][t].name;
    out << "]: " << l.status << (l.met ? ", met" : ", NOT met") << " (largest residual "
        << std::scientific << std::setprecision(1) << l.max_residual << std::fixed << "), objective " << std::setprecision(6) << l.objective << ", leakage "
        << std::scientific << std::setprecision(2) << l.leakage << " (tolerance " << l.tolerance << ")"
        << std::fixed << ", " << l.iterations << " iterations, " << std::setprecision(1) << l.time_ms << " ms\n";
  }
  out << std::setprecision(4);
  out << "base position " << result.q.head<3>().transpose() << " m, orientation (w x y z) "
      << result.q.segment<4>(3).transpose() << "\n";
  out << "joint                 q [rad]    tau [N m]   bound\n";
  for (int j = 0; j < robot.num_joints(); ++j) {
    out << "  " << std::left << std::setw(18) << robot.joint_names()[j] << std::right << std::setw(10)
        << result.q(robot.qpos_address(j)) << std::setw(12) << result.tau(j);
    if (problem.torque_row(j) >= 0) out << "   +-" << problem.torque_bound(j);
    out << "\n";
  }
  for (int c = 0; c < problem.num_contacts(); ++c) {
    out << "wrench on " << plan.contacts.frames[c] << ": force " << result.w.segment<3>(6 * c).transpose()
        << " N, torque " << result.w.segment<3>(6 * c + 3).transpose() << " N m (world axes, about the frame)\n";
  }
  const std::vector<Binding> binding = BindingJoints(problem, result);
  if (binding.empty()) out << "no torque bound binds\n";
  for (const Binding& b : binding) {
    out << "binding: " << robot.joint_names()[b.joint] << " tau " << b.tau << " at +-" << b.bound << " N m;";
    for (size_t k = 0; k < b.sensitivity.size(); ++k)
      out << " level " << k + 1 << " d objective / d limit " << std::scientific << std::setprecision(3)
          << b.sensitivity[k] << std::fixed << std::setprecision(4) << " per N m" << (k + 1 < b.sensitivity.size() ? "," : "");
    out << "\n";
  }
}

void WriteJson(const PlanProblem& problem, const PlanResult& result, std::ostream& out) {
  const auto& plan = problem.plan();
  const auto& robot = problem.robot();
  std::vector<double> q;
  for (int j = 0; j < robot.num_joints(); ++j) q.push_back(result.q(robot.qpos_address(j)));
  out << "{\n  \"solved\": " << (result.solved ? "true" : "false") << ",\n";
  out << "  \"met\": " << (result.met ? "true" : "false") << ",\n";
  out << "  \"time_ms\": " << Json(result.time_ms) << ",\n";
  out << "  \"max_hard_violation\": " << Json(result.max_hard_violation) << ",\n";
  out << "  \"joint_names\": " << JsonList(robot.joint_names(), [](const std::string& s) { return Json(s); }) << ",\n";
  out << "  \"q\": " << JsonList(q, [](double v) { return Json(v); }) << ",\n";
  out << "  \"base_position\": " << JsonList(Values(result.q.head<3>()), [](double v) { return Json(v); }) << ",\n";
  out << "  \"base_orientation\": " << JsonList(Values(result.q.segment<4>(3)), [](double v) { return Json(v); }) << ",\n";
  out << "  \"tau\": " << JsonList(Values(result.tau), [](double v) { return Json(v); }) << ",\n";
  out << "  \"binding\": " << JsonList(BindingJoints(problem, result), [&](const Binding& b) {
    return "{\"joint\": " + Json(robot.joint_names()[b.joint]) + ", \"tau\": " + Json(b.tau) +
           ", \"bound\": " + Json(b.bound) + ", \"sensitivity\": " +
           JsonList(b.sensitivity, [](double v) { return Json(v); }) + "}";
  }) << ",\n";
  std::vector<int> level_index(result.levels.size());
  for (size_t k = 0; k < level_index.size(); ++k) level_index[k] = static_cast<int>(k);
  out << "  \"levels\": " << JsonList(level_index, [&](int k) {
    const LevelResult& l = result.levels[k];
    return "{\"tasks\": " + JsonList(plan.levels[k], [](const PlanTask& t) { return Json(t.name); }) +
           ", \"status\": " + Json(l.status) + ", \"met\": " + (l.met ? "true" : "false") +
           ", \"max_residual\": " + Json(l.max_residual) + ", \"objective\": " + Json(l.objective) +
           ", \"leakage\": " + Json(l.leakage) + ", \"tolerance\": " + Json(l.tolerance) +
           ", \"iterations\": " + std::to_string(l.iterations) + ", \"time_ms\": " + Json(l.time_ms) + "}";
  }) << ",\n";
  std::vector<int> contact(problem.num_contacts());
  for (int c = 0; c < problem.num_contacts(); ++c) contact[c] = c;
  out << "  \"wrenches\": " << JsonList(contact, [&](int c) {
    return "{\"frame\": " + Json(plan.contacts.frames[c]) + ", \"force\": " +
           JsonList(Values(result.w.segment<3>(6 * c)), [](double v) { return Json(v); }) + ", \"torque\": " +
           JsonList(Values(result.w.segment<3>(6 * c + 3)), [](double v) { return Json(v); }) + "}";
  }) << "\n}\n";
}

}  // namespace wbc::planner
