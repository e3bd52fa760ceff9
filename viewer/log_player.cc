#include "viewer/log_player.h"

#include <algorithm>

namespace wbc::viewer {

void LogPlayer::Advance(double wall_s) {
  if (paused_) return;
  t_s_ = std::min(run_.duration_s(), t_s_ + wall_s * speed_);
}

void LogPlayer::Seek(double t_s) { t_s_ = std::clamp(t_s, 0.0, run_.duration_s()); }

void LogPlayer::Step() {
  paused_ = true;
  auto next = std::upper_bound(run_.states.begin(), run_.states.end(), t_s_,
                               [](double t, const LoggedState& s) { return t < s.t_s; });
  if (next != run_.states.end()) t_s_ = next->t_s;
}

TaskTargets LogPlayer::Targets(std::map<std::string, std::string> base_links) const {
  TaskTargets targets(std::move(base_links));
  for (const LoggedReference& r : run_.references) {
    if (r.t_s > t_s_) break;
    targets.Note(r.reference);
  }
  return targets;
}

}  // namespace wbc::viewer
