#include "bench/tick_replay.h"

#include <chrono>
#include <memory>
#include <stdexcept>
#include <utility>

#include "daemon/controller.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "wbc/controller_status_t.hpp"
#include "wbc/joint_command_t.hpp"

namespace wbc::bench {
namespace {

std::unique_ptr<daemon::Controller> MakeController(const ComanFiles& files,
                                                   const std::string& stack_path) {
  auto robot = std::make_unique<model::RobotModel>(
      model::LoadRobotDescription(files.urdf, files.srdf), files.mjcf);
  controllers::LoadedStack stack = controllers::LoadStack(stack_path, *robot);
  return std::make_unique<daemon::Controller>(std::move(robot), std::move(stack));
}

}  // namespace

ReplayResult ReplayTicks(const ComanFiles& files, const std::string& stack_path,
                         const std::string& back_end, const SquatRecording& recording,
                         int num_ticks, controllers::Stack::LevelObserver observer) {
  if (num_ticks <= 0 || num_ticks > static_cast<int>(recording.states.size())) {
    throw std::invalid_argument("ReplayTicks: num_ticks must be in [1, recorded states]");
  }
  wbc::joint_command_t command{};
  wbc::controller_status_t status{};
  {
    auto sizer = MakeController(files, stack_path);
    sizer->Tick(recording.states.front(), command, status);
  }
  auto controller = MakeController(files, stack_path);
  ReplayResult result;
  result.back_end = controller->stack().options.solver.back_end;
  if (result.back_end != back_end) {
    throw std::runtime_error(stack_path + ": back_end is '" + result.back_end + "', expected '" +
                             back_end + "'");
  }
  controller->stack().stack->SetLevelObserver(std::move(observer));
  const int levels = controller->stack().stack->num_levels();
  result.tick_us.reserve(num_ticks);
  result.solve_us.reserve(num_ticks);
  result.level_us.assign(levels, {});
  for (auto& series : result.level_us) series.reserve(num_ticks);
  result.level_iterations.assign(levels, {});
  for (auto& series : result.level_iterations) series.reserve(num_ticks);

  size_t next_reference = 0;
  for (int k = 0; k < num_ticks; ++k) {
    while (next_reference < recording.references.size() &&
           recording.references[next_reference].tick == k) {
      const TimedReference& r = recording.references[next_reference++];
      const std::string refused = controller->ApplyReference(r.reference, r.now_s);
      if (!refused.empty()) throw std::runtime_error("replay: reference refused: " + refused);
    }
    const auto start = std::chrono::steady_clock::now();
    controller->Tick(recording.states[k], command, status);
    const double tick =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
    double solve = 0.0;
    for (int l = 0; l < levels; ++l) {
      result.level_us[l].push_back(status.level_time_us[l]);
      result.level_iterations[l].push_back(status.level_iterations[l]);
      solve += status.level_time_us[l];
    }
    result.tick_us.push_back(tick);
    result.solve_us.push_back(solve);
    if (command.mode != wbc::joint_command_t::MODE_TRACK) result.hold_ticks.push_back(k);
    if (status.relaxed) ++result.relaxed_ticks;
  }
  return result;
}

}  // namespace wbc::bench
