#pragma once
// The recorded messages a replay re-sends: the events of an lcm-logger file
// (wbc-scenario's RUN.lcmlog, lcm-logger's own) read one at a time, from
// the start again at its end, so memory is one event whatever the file's
// size. Only events on a wbc channel are handed out: those whose name ends
// in one of the suffixes given (any prefix: a log recorded with another).

#include <memory>
#include <string>
#include <vector>

#include <lcm/lcm-cpp.hpp>

namespace wbc::inject {

class LogReplaySource {
 public:
  // Reads the whole file once to check it (std::runtime_error: it cannot
  // be opened, or no event is on a channel with one of the suffixes).
  LogReplaySource(std::string path, std::vector<std::string> suffixes);

  // The next event on a wbc channel, and the index of its suffix.
  const lcm::LogEvent& Next(int* suffix);

 private:
  // The index of the suffix `channel` ends in, -1 if none.
  int SuffixOf(const std::string& channel) const;
  void Open();

  std::string path_;
  std::vector<std::string> suffixes_;
  std::unique_ptr<lcm::LogFile> log_;
};

}  // namespace wbc::inject
