#pragma once
// wbc-plan's answer as text and as JSON (wbc-plan --help lists the keys).

#include <ostream>

#include "planner/planner.h"

namespace wbc::planner {

// A torque row at its bound (|tau| within kBindingTolerance N m of sigma L).
inline constexpr double kBindingTolerance = 1e-3;

struct Binding {
  int joint = -1;
  double tau = 0.0, bound = 0.0;
  // Per level: d f_k* / d L, the level's optimum per N m more of the joint's
  // limit L (-sigma |multiplier|; for a Lowest task of weight 1, metres
  // lower per N m).
  std::vector<double> sensitivity;
};

std::vector<Binding> BindingJoints(const PlanProblem& problem, const PlanResult& result);

void WriteText(const PlanProblem& problem, const PlanResult& result, std::ostream& out);
void WriteJson(const PlanProblem& problem, const PlanResult& result, std::ostream& out);

}  // namespace wbc::planner
