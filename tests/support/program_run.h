#pragma once
// Test support: runs a program to its end, bounded in time, and returns its
// exit status, stdout and stderr (for the command-line tests of the
// programs: --help, bad options, bad input files), and reads their summary
// lines.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

extern char** environ;

namespace wbc::test {

struct ProgramRun {
  // The exit status; 128 + the signal if it was killed by one; -1 if it
  // could not be started or did not end within the timeout (then killed).
  int exit_code = -1;
  bool timed_out = false;
  std::string out, err;
};

// Runs args[0] (a path) with args[1..]; stdout and stderr go to temporary
// files read back afterwards. Kills it after timeout_s.
inline ProgramRun RunProgram(const std::vector<std::string>& args, double timeout_s = 60.0) {
  ProgramRun run;
  const std::filesystem::path dir = std::filesystem::temp_directory_path();
  const std::string base =
      (dir / ("wbc_program_run_" + std::to_string(::getpid()) + "_" +
              std::to_string(std::chrono::steady_clock::now().time_since_epoch().count())))
          .string();
  const std::string out_path = base + ".out", err_path = base + ".err";
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return run;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  int status = 0;
  bool exited = false;
  while (!exited && std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  if (!exited) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    run.timed_out = true;
  } else {
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  const auto read = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  run.out = read(out_path);
  run.err = read(err_path);
  std::filesystem::remove(out_path);
  std::filesystem::remove(err_path);
  return run;
}

// A file with `text` in the temporary directory, removed with the object.
class TemporaryFile {
 public:
  TemporaryFile(const std::string& name, const std::string& text)
      : path_((std::filesystem::temp_directory_path() /
               ("wbc_test_" + std::to_string(::getpid()) + "_" + name))
                  .string()) {
    std::ofstream(path_) << text;
  }
  ~TemporaryFile() { std::filesystem::remove(path_); }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The number after " name=" in a program's summary line; -1 if absent.
inline long long SummaryField(const std::string& line, const std::string& name) {
  const auto at = line.find(" " + name + "=");
  return at == std::string::npos ? -1 : std::atoll(line.c_str() + at + name.size() + 2);
}

// One bad command line and a text its stderr must contain.
struct UsageErrorCase {
  std::vector<std::string> args;
  const char* message;
};

// Each case exits 2 with its message on stderr; with_usage: the usage text
// follows ("usage:") and nothing goes to stdout.
inline void CheckUsageErrors(const std::string& exe, const std::vector<UsageErrorCase>& cases,
                             bool with_usage) {
  for (const UsageErrorCase& c : cases) {
    std::vector<std::string> args{exe};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const auto run = RunProgram(args, 30.0);
    INFO(c.message << "\nstderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(c.message));
    if (with_usage) {
      CHECK_THAT(run.err, Catch::Contains("usage:"));
      CHECK(run.out.empty());
    }
  }
}

}  // namespace wbc::test
