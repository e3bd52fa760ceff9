#include "inject/log_replay_source.h"

#include <stdexcept>
#include <utility>

namespace wbc::inject {

LogReplaySource::LogReplaySource(std::string path, std::vector<std::string> suffixes)
    : path_(std::move(path)), suffixes_(std::move(suffixes)) {
  Open();
  bool any = false;
  while (const lcm::LogEvent* event = log_->readNextEvent())
    if (SuffixOf(event->channel) >= 0) any = true;
  if (!any) throw std::runtime_error(path_ + ": no event on a wbc channel (*STATE, *COMMAND, ...)");
  Open();
}

void LogReplaySource::Open() {
  log_ = std::make_unique<lcm::LogFile>(path_, "r");
  if (!log_->good()) throw std::runtime_error(path_ + ": cannot open the LCM log for reading");
}

int LogReplaySource::SuffixOf(const std::string& channel) const {
  int best = -1;
  for (std::size_t i = 0; i < suffixes_.size(); ++i) {
    const std::string& s = suffixes_[i];
    const bool ends = channel.size() >= s.size() &&
                      channel.compare(channel.size() - s.size(), s.size(), s) == 0;
    // The longest suffix wins: "X_STATE_ACK" is STATE_ACK's, not ACK's.
    if (ends && (best < 0 || s.size() > suffixes_[static_cast<std::size_t>(best)].size()))
      best = static_cast<int>(i);
  }
  return best;
}

const lcm::LogEvent& LogReplaySource::Next(int* suffix) {
  for (;;) {
    const lcm::LogEvent* event = log_->readNextEvent();
    if (event == nullptr) {
      Open();  // the constructor saw at least one wbc event: the loop ends
      continue;
    }
    *suffix = SuffixOf(event->channel);
    if (*suffix >= 0) return *event;
  }
}

}  // namespace wbc::inject
