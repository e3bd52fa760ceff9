// wbc-scenario: runs scripted acceptance scenarios against wbc-sim + wbcd.
// See `wbc-scenario --help` and scenario/scenario_runner.h.

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "model/command_line.h"
#include "model/data_path.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "supervisor/command_key.h"
#include "scenario/csv_writer.h"
#include "scenario/filmstrip_command.h"
#include "scenario/junit_writer.h"
#include "scenario/planned_targets.h"
#include "scenario/plot_writer.h"
#include "scenario/scenario_config.h"
#include "scenario/scenario_report.h"
#include "scenario/scenario_runner.h"
#include "scenario/summary_writer.h"

namespace {

constexpr const char* kUsage = R"(usage:
  wbc-scenario run FILE.yaml [options]   run a scenario file
  wbc-scenario squat [options]           run <data>/scenarios/squat.yaml
  wbc-scenario --help

Each run of the scenario starts its own wbcd and wbc-sim (lockstep by default)
on the LCM URL, plays the run's timed steps (simulated time, t = 0 at the
first WBC_STATE wbcd answered), records every tick and
evaluates the checks. It takes only its children's messages: the states of
the session it gives the sim (--session) that continue their stream (seq and
utime growing, utime by at most 0.1 s, ...) and the statuses of the sender it
gives wbcd (--sender); the others are ignored, counted by kind in
summary.txt, summary.json and junit.xml, and said on the output (the 1st,
2nd, 4th, 8th ... of each kind). Writes into DIR: RUN.lcmlog (lcm-logger format), RUN.csv,
RUN.sim.log, RUN.daemon.log, junit.xml, summary.txt, summary.json and the
scenario's plots (gnuplot). Exit status: 0 all checks passed, 1 a check failed
or a run aborted, 2 bad usage or an unreadable or invalid scenario file (or a
URDF, SRDF, MJCF or stack file it names).

options:
  --out DIR          output directory (default ./out/<scenario name>)
  --lcm-url URL      LCM provider (default udpm://239.255.76.67:7667?ttl=0)
  --channel-prefix P channel prefix instead of the scenario's channel_prefix
                     (default WBC_)
  --sim-bin PATH     wbc-sim to start (default: ../sim/wbc-sim from this
                     program's folder in the build tree, else wbc-sim beside it)
  --daemon-bin PATH  wbcd to start (default: ../daemon/wbcd, else wbcd beside it)
  --target T         the robot side: sim (wbc-sim, default) or bridge
                     (wbc-robot-emulator behind wbc-hwbridge, in real time:
                     noisy sensors, a UDP link, no base pose; writes
                     RUN.robot.log, RUN.bridge.log and RUN.truth.csv, the
                     emulator's ground truth, instead of RUN.sim.log)
  --emulator-bin PATH, --bridge-bin PATH
                     the bridge target's programs (default: ../bridge/ from
                     this program's folder in the build tree, else beside it)
  --link-port P      bridge target: the emulator's UDP port, the bridge's is
                     P + 1 (default 7800)
  --emulator-arg ARG an option for wbc-robot-emulator (repeatable), e.g.
                     --emulator-arg=--loss=0.05
  --attach           do not start processes; use a running sim and daemon,
                     following the first session and sender heard
  --key FILE         the bus signed with this key (supervisor/message_auth.h):
                     the children get --key FILE, the runner signs its
                     references and acknowledgements and takes only signed
                     states and statuses
  --runs A,B         run only these runs of the file (the others' checks are skipped)
  --snapshots N      also draw DIR/filmstrip.png: one row per run, N frames
                     at the same times from t = 0 to the end (wbc-filmstrip
                     on the runs' logs; under xvfb-run without a display;
                     without OpenGL one line says why there is no picture)
  --video FILE.mp4   also a video of the runs side by side at real
                     (simulated) time through ffmpeg (not installed by
                     scripts/setup: Debian's ffmpeg); implies --snapshots 6
                     unless given
  --stack FILE       the daemon's stack file instead of the scenario's `stack`
                     (e.g. <data>/controllers/config/coman_squat_ipopt.yaml); a run
                     with its own `stack` keeps it

)";

std::string ExeDirectory() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof(buf) - 1);
  if (n <= 0) return ".";
  buf[n] = '\0';
  return std::filesystem::path(buf).parent_path().string();
}

// The program `name` the runner starts: in the build tree at
// <bin>/../<folder>/<name>, installed beside the runner (<prefix>/bin).
std::string SiblingProgram(const std::string& bin, const std::string& folder,
                           const std::string& name) {
  const std::string in_build_tree = bin + "/../" + folder + "/" + name;
  const std::string installed = bin + "/" + name;
  if (!std::filesystem::exists(in_build_tree) && std::filesystem::exists(installed))
    return installed;
  return in_build_tree;
}

std::string UsageText() { return kUsage + wbc::model::DataDirectoryLine(); }

int Usage(const std::string& error) {
  std::cerr << "wbc-scenario: " << error << "\n\n" << UsageText();
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace wbc::scenario;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) return Usage("missing command (run or squat)");
  if (args[0] == "--help" || args[0] == "-h") {
    std::cout << UsageText();
    return 0;
  }
  std::string file;
  std::size_t i = 1;
  if (args[0] == "run") {
    if (args.size() < 2 || args[1].rfind("--", 0) == 0) return Usage("run: missing FILE.yaml");
    file = args[1];
    i = 2;
  } else if (args[0] == "squat") {
    file = wbc::model::DataPath("scenarios/squat.yaml");
  } else {
    return Usage("unknown command '" + args[0] + "'");
  }
  RunnerOptions options;
  const std::string bin = ExeDirectory();
  options.sim_bin = SiblingProgram(bin, "sim", "wbc-sim");
  options.daemon_bin = SiblingProgram(bin, "daemon", "wbcd");
  options.emulator_bin = SiblingProgram(bin, "bridge", "wbc-robot-emulator");
  options.bridge_bin = SiblingProgram(bin, "bridge", "wbc-hwbridge");
  std::string out_dir;
  std::string stack_override;
  std::string prefix_override;
  std::vector<std::string> only_runs;
  int snapshots = 0;
  std::string video;
  // Options take their value as the next argument or after '=' (--out=DIR).
  for (; i < args.size(); ++i) {
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(args[i]);
    std::string a = split.name;
    const std::string inline_value = split.value;
    const bool has_inline_value = split.has_value;
    auto value = [&](std::string* out) {
      if (has_inline_value) {
        *out = inline_value;
        return true;
      }
      if (i + 1 >= args.size()) return false;
      *out = args[++i];
      return true;
    };
    if (has_inline_value && (a == "--help" || a == "--attach")) {
      return Usage(a + " takes no value");
    } else if (a == "--help" || a == "-h") {
      std::cout << UsageText();
      return 0;
    } else if (a == "--out") {
      if (!value(&out_dir)) return Usage("--out needs a directory");
    } else if (a == "--lcm-url") {
      if (!value(&options.lcm_url)) return Usage("--lcm-url needs a URL");
    } else if (a == "--channel-prefix") {
      if (!value(&prefix_override)) return Usage("--channel-prefix needs a prefix");
    } else if (a == "--sim-bin") {
      if (!value(&options.sim_bin)) return Usage("--sim-bin needs a path");
    } else if (a == "--daemon-bin") {
      if (!value(&options.daemon_bin)) return Usage("--daemon-bin needs a path");
    } else if (a == "--target") {
      std::string target;
      if (!value(&target)) return Usage("--target needs sim or bridge");
      if (target == "sim") options.target = wbc::scenario::Target::kSim;
      else if (target == "bridge") options.target = wbc::scenario::Target::kBridge;
      else return Usage("--target: expected sim or bridge, got '" + target + "'");
    } else if (a == "--emulator-bin") {
      if (!value(&options.emulator_bin)) return Usage("--emulator-bin needs a path");
    } else if (a == "--bridge-bin") {
      if (!value(&options.bridge_bin)) return Usage("--bridge-bin needs a path");
    } else if (a == "--link-port") {
      std::string port;
      if (!value(&port)) return Usage("--link-port needs a UDP port");
      char* end = nullptr;
      const long p = std::strtol(port.c_str(), &end, 10);
      if (port.empty() || *end != '\0' || p < 1 || p > 65534)
        return Usage("--link-port: expected a port in [1, 65534], got '" + port + "'");
      options.link_port = static_cast<int>(p);
    } else if (a == "--emulator-arg") {
      std::string arg;
      if (!value(&arg)) return Usage("--emulator-arg needs an argument of wbc-robot-emulator");
      options.emulator_args.push_back(arg);
    } else if (a == "--snapshots") {
      std::string n;
      if (!value(&n)) return Usage("--snapshots needs a number of frames");
      char* end = nullptr;
      const long frames = std::strtol(n.c_str(), &end, 10);
      if (n.empty() || *end != '\0' || frames < 1 || frames > 50)
        return Usage("--snapshots: expected 1 to 50 frames, got '" + n + "'");
      snapshots = static_cast<int>(frames);
    } else if (a == "--video") {
      if (!value(&video)) return Usage("--video needs a file name (FILE.mp4)");
    } else if (a == "--attach") {
      options.attach = true;
    } else if (a == "--key") {
      if (!value(&options.key_file)) return Usage("--key needs a key file");
      try {
        options.key = wbc::supervisor::LoadCommandKey(options.key_file);
      } catch (const std::invalid_argument& e) {
        return Usage(std::string("--key: ") + e.what());
      }
    } else if (a == "--stack") {
      if (!value(&stack_override)) return Usage("--stack needs a stack file");
    } else if (a == "--runs") {
      std::string list;
      if (!value(&list)) return Usage("--runs needs a comma-separated list");
      std::size_t start = 0;
      while (start <= list.size()) {
        const auto comma = list.find(',', start);
        only_runs.push_back(list.substr(start, comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
    } else {
      return Usage("unknown option '" + a + "'");
    }
  }

  ScenarioConfig config;
  std::unique_ptr<wbc::model::RobotModel> robot;
  try {
    config = LoadScenarioFile(file);
    config.attach = config.attach || options.attach;
    if (!prefix_override.empty()) config.channel_prefix = prefix_override;
    if (!stack_override.empty()) {
      if (!std::filesystem::exists(stack_override))
        throw std::runtime_error("--stack: " + stack_override + " does not exist");
      config.stack = std::filesystem::absolute(stack_override).string();
    }
    wbc::model::RobotDescription description =
        wbc::model::LoadRobotDescription(config.urdf, config.srdf);
    ValidateScenario(description, LoadStackNames(config.stack), &config);
    const std::string planned = ResolvePlannedSteps(description, &config);
    if (!planned.empty()) std::cerr << "wbc-scenario: " << planned << "\n";
    for (const auto& r : only_runs) {
      bool found = false;
      for (const auto& run : config.runs) found = found || run.name == r;
      if (!found) throw std::runtime_error("--runs: no run named '" + r + "' in " + file);
    }
    if (!std::filesystem::exists(config.mjcf))
      throw std::runtime_error(config.file + ": model.mjcf: " + config.mjcf +
                               " does not exist; generate it (wbc-urdf2mjcf) or fix the path");
    robot = std::make_unique<wbc::model::RobotModel>(std::move(description), config.mjcf);
  } catch (const std::exception& e) {
    std::cerr << "wbc-scenario: " << e.what() << "\n";
    return 2;
  }
  options.out_dir = out_dir.empty() ? "out/" + config.name : out_dir;
  options.progress = &std::cout;
  try {
    std::filesystem::create_directories(options.out_dir);
  } catch (const std::exception& e) {
    std::cerr << "wbc-scenario: cannot create " << options.out_dir << ": " << e.what() << "\n";
    return 2;
  }
  InstallStopHandlers();

  std::vector<RunRecord> records;
  for (const auto& run : config.runs) {
    if (!only_runs.empty() && IndexOf(only_runs, run.name) < 0) continue;
    if (StopRequested()) break;
    std::cout << "run " << run.name << ":" << std::endl;
    RunRecord record;
    try {
      record = ExecuteRun(config, run, robot.get(), options);
    } catch (const std::exception& e) {
      record.name = run.name;
      record.aborted = true;
      record.abort_reason = e.what();
    }
    std::cout << "  " << record.samples.size() << " ticks"
              << (record.aborted ? ", aborted: " + record.abort_reason : std::string()) << std::endl;
    const std::string csv = options.out_dir + "/" + run.name + ".csv";
    std::ofstream out(csv);
    try {
      WriteCsv(record, out);
    } catch (const std::exception& e) {
      std::cerr << "wbc-scenario: " << csv << ": " << e.what() << "\n";
    }
    records.push_back(std::move(record));
  }

  const ScenarioReport report = EvaluateScenario(config, std::move(records), only_runs);
  {
    std::ofstream junit(options.out_dir + "/junit.xml");
    WriteJUnit(report, junit);
    std::ofstream text(options.out_dir + "/summary.txt");
    WriteSummaryText(report, text);
    std::ofstream json(options.out_dir + "/summary.json");
    WriteSummaryJson(report, json);
  }
  std::cout << "\n";
  WriteSummaryText(report, std::cout);
  if (!config.plots.empty()) {
    std::vector<std::string> tasks;
    for (const auto& t : config.tracked_tasks) tasks.push_back(t.task);
    const auto columns = CsvColumns(robot->joint_names(), tasks, config.foot_frames,
                                    config.stack_names.constraints, 0);
    for (const auto& problem : DrawPlots(config, columns, options.out_dir))
      std::cout << "plot: " << problem << "\n";
  }
  std::string filmstrip;
  if (snapshots == 0 && !video.empty()) snapshots = 6;
  if (snapshots > 0) {
    FilmstripRequest request;
    request.program = SiblingProgram(bin, "viewer", "wbc-filmstrip");
    request.out_dir = options.out_dir;
    request.channel_prefix = config.channel_prefix;
    request.frames = snapshots;
    request.video = video;
    // A run that recorded no tick (aborted at start) has no row.
    for (const auto& record : report.runs)
      if (!record.samples.empty()) request.logs.push_back(options.out_dir + "/" + record.name + ".lcmlog");
    const std::string problem = request.logs.empty() ? "no run recorded a tick"
                                                     : DrawFilmstrip(request, &filmstrip);
    if (!problem.empty())
      std::cout << (filmstrip.empty() ? "no filmstrip: " : "filmstrip: ") << problem << "\n";
  }
  std::cout << "\nresults in " << options.out_dir << " (junit.xml, summary.txt, summary.json)\n";
  for (const auto& plot : config.plots) {
    std::cout << "plot: " << options.out_dir << "/" << plot.file << "\n";
  }
  if (!filmstrip.empty()) std::cout << "filmstrip: " << filmstrip << "\n";
  return report.Passed() ? 0 : 1;
}
