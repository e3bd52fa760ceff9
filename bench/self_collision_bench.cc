// wbc-self-collision-bench: the self-collision pairs and the cost of the
// self-collision constraint on the recorded COMAN squat.
//
//   wbc-self-collision-bench [--repeat N] [--d-detect M] [--max-pairs N]
//
// Records the squat once (bench/squat_recording.h, the shipped active-set
// stack, 4000 states), then on those measured states:
//  1. distances: the closest pairs over the squat, the close pairs per state
//     (within the default d_detect) and the states with a penetrating pair;
//  2. cost, each call timed with steady_clock, every state N times (default
//     3): SelfCollisionGeometry::Update(d_detect), SelfCollisionAvoidance::
//     Update at velocity and at acceleration level (default config, or the
//     d_detect / max_pairs given), and
//     SelfCollisionGeometry::CountPenetrating;
//  3. the full Controller::Tick replayed (bench/tick_replay.h) with the
//     shipped stack without its self-collision constraint and with it set
//     to that config (temporary copies of the stack file, removed at exit).

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "bench/squat_recording.h"
#include "bench/tick_replay.h"
#include "bench/tick_statistics.h"
#include "controllers/constraints/self_collision_avoidance.h"
#include "model/command_line.h"
#include "model/data_path.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "model/self_collision_geometry.h"

namespace {

using wbc::bench::Summarize;
using wbc::bench::TickStatistics;
using Clock = std::chrono::steady_clock;

const char* const kUsage =
    "usage: wbc-self-collision-bench [--repeat N] [--d-detect M] [--max-pairs N]\n"
    "  Distances of COMAN's self-collision pairs and the cost of the\n"
    "  SelfCollisionAvoidance constraint on the recorded squat (4000 states).\n"
    "  --repeat N     timed calls per state, N > 0 (default 3)\n"
    "  --d-detect M   the constraint's d_detect, m (default: its default)\n"
    "  --max-pairs N  the constraint's max_pairs (default: its default)\n"
    "  --help         this text\n"
    "  Exit status: 0 measured, 1 a run-time failure, 2 bad usage or an\n"
    "  unreadable or invalid model or stack file.\n"
    "  The model and the squat stack are <data>/model/coman, <data>/mjcf and\n"
    "  <data>/controllers/config/coman_squat.yaml.\n";

void PrintStats(const char* what, const TickStatistics& s) {
  std::printf("  %-44s median %6.2f  p90 %6.2f  p99 %6.2f  max %7.2f  mean %6.2f us\n", what,
              s.median, s.p90, s.p99, s.max, s.mean);
}

constexpr const char* kSelfCollision = "self_collision";

// A copy of the shipped stack file in the temporary directory, removed when
// this goes out of scope: without its self-collision constraint (config
// null), or with it set to config's d_detect and max_pairs.
class StackVariant {
 public:
  StackVariant(const std::string& stack_path, const std::string& tag,
               const wbc::controllers::SelfCollisionAvoidance::Config* config)
      : path_(std::filesystem::temp_directory_path() /
              ("wbc_self_collision_bench_" + std::to_string(::getpid()) + "_" + tag + ".yaml")) {
    YAML::Node root = YAML::LoadFile(stack_path);
    YAML::Node constraints(YAML::NodeType::Sequence);
    for (const auto& name : root["constraints"]) {
      if (name.as<std::string>() != kSelfCollision) constraints.push_back(name);
    }
    root.remove(kSelfCollision);
    if (config != nullptr) {
      constraints.push_back(kSelfCollision);
      root[kSelfCollision]["type"] = "SelfCollisionAvoidance";
      root[kSelfCollision]["d_detect"] = config->detection_distance_m;
      root[kSelfCollision]["max_pairs"] = config->max_pairs;
    }
    root["constraints"] = constraints;
    YAML::Emitter emitter;
    emitter << root;
    std::ofstream(path_) << emitter.c_str() << "\n";
  }
  ~StackVariant() { std::filesystem::remove(path_); }
  StackVariant(const StackVariant&) = delete;
  StackVariant& operator=(const StackVariant&) = delete;
  std::string path() const { return path_.string(); }

 private:
  std::filesystem::path path_;
};

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  wbc::controllers::SelfCollisionAvoidance::Config config;
  auto bad = [](const std::string& why) {
    std::fprintf(stderr, "wbc-self-collision-bench: %s\n%s%s", why.c_str(), kUsage,
                 wbc::model::DataDirectoryLine().c_str());
    std::exit(2);
  };
  // Options take their value as the next argument or after '=' (--repeat=1).
  for (int i = 1; i < argc; ++i) {
    const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
    std::string arg = split.name;
    const std::string inline_value = split.value;
    const bool has_inline_value = split.has_value;
    if (arg == "--help" || arg == "-h") {
      if (has_inline_value) bad(arg + " takes no value");
      std::fputs(kUsage, stdout);
      std::fputs(wbc::model::DataDirectoryLine().c_str(), stdout);
      return 0;
    } else if (arg == "--repeat" || arg == "--max-pairs" || arg == "--d-detect") {
      if (!has_inline_value && i + 1 >= argc) bad(arg + " needs a value");
      const std::string value = has_inline_value ? inline_value : argv[++i];
      char* end = nullptr;
      if (arg == "--d-detect") {
        config.detection_distance_m = std::strtod(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(config.detection_distance_m > config.safety_distance_m))
          bad("--d-detect: expected a distance > d_safe, got '" + value + "'");
      } else {
        const long v = std::strtol(value.c_str(), &end, 10);
        if (value.empty() || *end != '\0' || v <= 0 || v > 100000)
          bad(arg + ": expected an integer > 0, got '" + value + "'");
        (arg == "--repeat" ? repeat : config.max_pairs) = static_cast<int>(v);
      }
    } else {
      std::fprintf(stderr, "wbc-self-collision-bench: unknown argument '%s'\n%s%s", arg.c_str(),
                   kUsage, wbc::model::DataDirectoryLine().c_str());
      return 2;
    }
  }
  const auto files = wbc::bench::ComanFiles::FromDataDir(wbc::model::DataDirectory());
  const std::string stack = wbc::model::DataPath("controllers/config/coman_squat.yaml");
  try {
    wbc::bench::CheckInputFiles(files, {stack});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-self-collision-bench: %s\n", e.what());
    return 2;
  }
  try {
    const wbc::bench::SquatRecording recording =
        wbc::bench::RecordSquat(files, stack, wbc::bench::kSquatTicks);
    const int n = static_cast<int>(recording.states.size());

    wbc::model::RobotModel robot(wbc::model::LoadRobotDescription(files.urdf, files.srdf),
                                 files.mjcf);
    wbc::model::SelfCollisionGeometry geometry(robot);
    wbc::controllers::SelfCollisionAvoidance velocity("sca", config, robot);
    wbc::controllers::SelfCollisionAvoidance acceleration("sca", config, robot);
    const double d_detect = config.detection_distance_m;

    // 1. Distances.
    std::vector<double> min_d(geometry.num_pairs(), 1e9);
    std::vector<int> min_tick(geometry.num_pairs(), -1);
    int max_close = 0, penetrating_states = 0;
    double mean_close = 0.0;
    for (int k = 0; k < n; ++k) {
      robot.Update(recording.states[k].q, recording.states[k].v);
      geometry.Update(robot, 1e9);
      int close = 0;
      for (int p = 0; p < geometry.num_pairs(); ++p) {
        const double d = geometry.distances()[p].distance_m;
        if (d < min_d[p]) {
          min_d[p] = d;
          min_tick[p] = k;
        }
        close += d < d_detect;
      }
      max_close = std::max(max_close, close);
      mean_close += close / static_cast<double>(n);
      penetrating_states += geometry.CountPenetrating(robot) > 0;
    }
    std::vector<int> order(geometry.num_pairs());
    for (int p = 0; p < geometry.num_pairs(); ++p) order[p] = p;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return min_d[a] < min_d[b]; });
    std::printf("wbc-self-collision-bench: COMAN squat, %d measured states, %d self-collision pairs\n\n",
                n, geometry.num_pairs());
    std::printf("closest pairs over the squat (least distance, tick):\n");
    for (int i = 0; i < 14 && i < geometry.num_pairs(); ++i) {
      std::printf("  %-28s %7.4f m  at tick %d\n", geometry.PairName(order[i]).c_str(),
                  min_d[order[i]], min_tick[order[i]]);
    }
    std::printf("pairs closer than d_detect = %.3f m: %.1f per state on average, %d at most\n",
                d_detect, mean_close, max_close);
    std::printf("states with a penetrating pair: %d\n\n", penetrating_states);

    // 2. Cost.
    std::vector<double> t_geometry, t_velocity, t_acceleration, t_count;
    int max_rows = 0, dropped = 0;
    const wbc::controllers::ControlContext kVelocity{0.001, wbc::controllers::ControlLevel::kVelocity};
    const wbc::controllers::ControlContext kAcceleration{0.001,
                                                        wbc::controllers::ControlLevel::kAcceleration};
    auto time = [](auto&& f) {
      const auto start = Clock::now();
      f();
      return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    };
    for (int k = 0; k < n; ++k) {
      robot.Update(recording.states[k].q, recording.states[k].v);
      for (int r = 0; r < repeat; ++r) {
        t_geometry.push_back(time([&] { geometry.Update(robot, d_detect); }));
        t_velocity.push_back(time([&] { velocity.Update(robot, kVelocity); }));
        t_acceleration.push_back(time([&] { acceleration.Update(robot, kAcceleration); }));
        t_count.push_back(time([&] { geometry.CountPenetrating(robot); }));
      }
      max_rows = std::max(max_rows, velocity.num_close_pairs());
      dropped += velocity.num_dropped_pairs() > 0;
    }
    std::printf("cost per call (%d states x %d calls):\n", n, repeat);
    PrintStats("SelfCollisionGeometry::Update(d_detect)", Summarize(t_geometry));
    PrintStats("SelfCollisionAvoidance::Update, velocity", Summarize(t_velocity));
    PrintStats("SelfCollisionAvoidance::Update, acceleration", Summarize(t_acceleration));
    PrintStats("SelfCollisionGeometry::CountPenetrating", Summarize(t_count));
    std::printf("  rows in use: at most %d of max_pairs = %d; states with dropped pairs: %d\n\n",
                max_rows, config.max_pairs, dropped);

    // 3. The whole tick, with and without the constraint.
    const StackVariant without_sca(stack, "without", nullptr);
    const StackVariant with_sca(stack, "with", &config);
    const auto base = wbc::bench::ReplayTicks(files, without_sca.path(), "active-set", recording, n);
    const auto sca = wbc::bench::ReplayTicks(files, with_sca.path(), "active-set", recording, n);
    std::printf("Controller::Tick replayed (active-set; d_detect %.3f m, max_pairs %d):\n",
                d_detect, config.max_pairs);
    PrintStats("coman_squat.yaml without self_collision", Summarize(base.tick_us));
    PrintStats("coman_squat.yaml with it so configured", Summarize(sca.tick_us));
    std::printf("  hold ticks: %d without, %d with; relaxed ticks: %d without, %d with\n",
                static_cast<int>(base.hold_ticks.size()), static_cast<int>(sca.hold_ticks.size()),
                base.relaxed_ticks, sca.relaxed_ticks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc-self-collision-bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
