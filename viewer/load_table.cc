#include "viewer/load_table.h"

#include <algorithm>
#include <cstdio>
#include <map>

namespace wbc::viewer {

LoadTable MostLoaded(const std::vector<JointLoad>& measured, const std::vector<JointLoad>& predicted,
                     int rows) {
  struct Row {
    double measured = -1.0, predicted = -1.0;  // -1: not reported
    double Largest() const { return std::max(measured, predicted); }
  };
  std::map<std::string, Row> by_joint;
  for (const JointLoad& l : measured) by_joint[l.joint].measured = l.fraction;
  for (const JointLoad& l : predicted) by_joint[l.joint].predicted = l.fraction;
  std::vector<std::pair<std::string, Row>> sorted(by_joint.begin(), by_joint.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.second.Largest() > b.second.Largest(); });
  LoadTable table;
  if (sorted.empty()) return table;
  table.joints = "torque / limit";
  table.values = "measured  plan";
  for (int i = 0; i < rows && i < static_cast<int>(sorted.size()); ++i) {
    const Row& r = sorted[i].second;
    char text[64];
    auto percent = [](double f) { return f < 0.0 ? std::string("  -") : std::to_string(static_cast<int>(100.0 * f + 0.5)) + " %"; };
    std::snprintf(text, sizeof(text), "%s  %s", percent(r.measured).c_str(), percent(r.predicted).c_str());
    table.joints += "\n" + sorted[i].first;
    table.values += "\n" + std::string(text);
  }
  return table;
}

}  // namespace wbc::viewer
