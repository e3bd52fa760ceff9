#pragma once
// A child process the runner owns (wbcd, wbc-sim or the emulator and bridge): started with fork/exec,
// its stdout and stderr appended to a log file, stopped with SIGTERM and,
// after a grace period, SIGKILL. The child gets PR_SET_PDEATHSIG = SIGKILL so
// it does not outlive a runner that is killed itself.

#include <string>
#include <sys/types.h>
#include <vector>

namespace wbc::scenario {

class ChildProcess {
 public:
  // Starts argv[0] (a path) with argv. Throws std::runtime_error when the
  // executable does not exist or is not executable, naming it, or when fork
  // fails.
  ChildProcess(std::vector<std::string> argv, const std::string& log_path);
  // Stops the process (Stop with a 3 s grace) if it still runs.
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // True while the process has not exited (reaps it without blocking).
  bool Running();
  // Exit description once it has exited: "exited with status 1",
  // "killed by signal 11".
  std::string ExitDescription() const;
  // Its exit status once it has exited normally; -1 while it runs or when a
  // signal ended it.
  int ExitStatus() const;
  // SIGTERM, wait up to grace_s, then SIGKILL and wait. Returns true when it
  // ended within the grace period. Idempotent.
  bool Stop(double grace_s);

  pid_t pid() const { return pid_; }
  const std::string& name() const { return argv_[0]; }
  const std::string& log_path() const { return log_path_; }
  std::string CommandLine() const;

 private:
  std::vector<std::string> argv_;
  std::string log_path_;
  pid_t pid_ = -1;
  bool exited_ = false;
  int status_ = 0;
};

}  // namespace wbc::scenario
