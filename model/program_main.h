#pragma once
// The frame every long-running program's main() shares (wbc-sim,
// wbc-hwbridge, wbc-robot-emulator): options parsed (a UsageError: the
// message and the usage on stderr, exit 2), --help (the usage, exit 0),
// SIGINT and SIGTERM turned into a stop flag the program's loop polls
// (StopRequested), its input files loaded (an exception: exit 2), then run
// (its exit status; an exception: exit 1).

#include <csignal>
#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "model/command_line.h"

namespace wbc::model {

inline volatile std::sig_atomic_t g_stop_requested = 0;

// Set by SIGINT or SIGTERM once ProgramMain has installed its handlers.
inline const volatile std::sig_atomic_t* StopFlag() { return &g_stop_requested; }
inline bool StopRequested() { return g_stop_requested != 0; }

template <class Options, class Loaded>
int ProgramMain(const char* program, int argc, char** argv,
                const std::function<Options(const std::vector<std::string>&)>& parse,
                const std::function<std::string()>& usage,
                const std::function<Loaded(const Options&)>& load,
                const std::function<int(const Options&, Loaded&)>& run) {
  Options options;
  try {
    options = parse(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const UsageError& e) {
    std::fprintf(stderr, "%s: %s\n\n%s", program, e.what(), usage().c_str());
    return 2;
  }
  if (options.help) {
    std::printf("%s", usage().c_str());
    return 0;
  }
  struct sigaction action {};
  action.sa_handler = [](int) { g_stop_requested = 1; };
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  Loaded loaded;
  try {
    loaded = load(options);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 2;
  }
  try {
    return run(options, loaded);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", program, e.what());
    return 1;
  }
}

}  // namespace wbc::model
