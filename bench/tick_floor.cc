#include "bench/tick_floor.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "controllers/config/stack_loader.h"
#include "controllers/constraints/torque_limits.h"
#include "controllers/tasks/cartesian_task.h"
#include "controllers/tasks/com_task.h"
#include "controllers/tasks/contact_task.h"
#include "model/robot_description.h"
#include "model/robot_model.h"

namespace wbc::bench {
namespace {

using Clock = std::chrono::steady_clock;

double MicrosecondsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// The task's selected rows of its Jacobian, appended to rows (grown as needed).
void AppendSelectedRows(const controllers::Task& task, Eigen::MatrixXd& rows, int& used) {
  const auto& indices = task.config().indices;
  const int count = indices.empty() ? task.dim() : static_cast<int>(indices.size());
  if (rows.rows() < used + count) rows.conservativeResize(used + count, rows.cols());
  for (int i = 0; i < count; ++i) {
    rows.row(used + i) = task.jacobian().row(indices.empty() ? i : indices[i]);
  }
  used += count;
}

}  // namespace

FloorResult MeasureFloor(const ComanFiles& files, const std::string& stack_path,
                         const std::vector<daemon::MeasuredState>& states) {
  if (states.empty()) throw std::invalid_argument("MeasureFloor: no states");
  model::RobotModel robot(model::LoadRobotDescription(files.urdf, files.srdf), files.mjcf);
  controllers::LoadedStack loaded = controllers::LoadStack(stack_path, robot);
  controllers::Stack& stack = *loaded.stack;
  const int nv = robot.nv();

  // The frames the stack queries.
  std::vector<int> frames;
  bool com = false;
  for (const auto& level : stack.levels()) {
    for (const auto& task : level) {
      if (const auto* contact = dynamic_cast<const controllers::ContactTask*>(task.get())) {
        frames.push_back(contact->frame());
      } else if (const auto* cart = dynamic_cast<const controllers::CartesianTask*>(task.get())) {
        frames.push_back(robot.FrameIndex(cart->cartesian_config().distal_link));
        if (cart->cartesian_config().base_link != "world") {
          frames.push_back(robot.FrameIndex(cart->cartesian_config().base_link));
        }
      } else if (dynamic_cast<const controllers::ComTask*>(task.get()) != nullptr) {
        com = true;
      }
    }
  }
  for (const auto& constraint : stack.constraints()) {
    if (const auto* limits = dynamic_cast<const controllers::TorqueLimits*>(constraint.get())) {
      for (const auto& w : states.front().wrenches) {
        if (limits->ContactIndex(w.frame) >= 0) frames.push_back(robot.FrameIndex(w.frame));
      }
    }
  }

  const int num_levels = stack.num_levels();
  Eigen::MatrixXd M(nv, nv), J_com(3, nv), higher_rows(64, nv), level_rows(64, nv);
  Eigen::VectorXd h(nv);
  std::vector<Eigen::MatrixXd> J(frames.size(), Eigen::MatrixXd(6, nv));
  std::vector<Eigen::Isometry3d> X(frames.size());
  Eigen::Vector3d p_com = Eigen::Vector3d::Zero();
  std::vector<Eigen::MatrixXd> kkt(num_levels);
  std::vector<Eigen::LDLT<Eigen::MatrixXd>> ldlt(num_levels);
  std::vector<std::vector<double>> kkt_times(num_levels);
  std::vector<double> update_times, query_times, total_times;
  FloorResult result;
  result.kkt_size.assign(num_levels, 0);
  double checksum = 0.0;  // keeps the timed work observable

  for (const daemon::MeasuredState& state : states) {
    auto start = Clock::now();
    robot.Update(state.q, state.v);
    const double update = MicrosecondsSince(start);

    start = Clock::now();
    M = robot.mass_matrix();
    h = robot.bias();
    for (size_t f = 0; f < frames.size(); ++f) {
      X[f] = robot.FramePose(frames[f]);
      robot.FrameJacobian(frames[f], J[f]);
    }
    if (com) {
      p_com = robot.CenterOfMass();
      robot.CenterOfMassJacobian(J_com);
    }
    const double queries = MicrosecondsSince(start);
    checksum +=
        M(0, 0) + h(0) + p_com.z() + (frames.empty() ? 0.0 : J[0](0, 0) + X[0].translation().z());

    // Not timed: the tasks' Jacobians and the levels' ranks as the stack has them.
    const controllers::StackResult& solved = stack.Solve(robot, loaded.context);
    double total = update + queries;
    int higher_used = 0;
    for (int k = 0; k < num_levels; ++k) {
      const int r = k < static_cast<int>(solved.levels.size()) ? solved.levels[k].equality_rank : 0;
      int level_used = 0;
      for (const auto& task : stack.levels()[k]) {
        if (task->config().active) AppendSelectedRows(*task, level_rows, level_used);
      }
      const bool has_solve = r < nv;
      result.kkt_size[k] = has_solve ? nv + r : 0;
      if (has_solve) {
        const int size = nv + r;
        Eigen::MatrixXd& K = kkt[k];
        if (K.rows() != size) K.resize(size, size);
        K.setZero();
        K.topLeftCorner(nv, nv).noalias() =
            level_rows.topRows(level_used).transpose() * level_rows.topRows(level_used);
        K.topLeftCorner(nv, nv).diagonal().array() += loaded.options.regularisation;
        const int available = std::min(r, higher_used);
        K.block(nv, 0, available, nv) = higher_rows.topRows(available);
        K.block(0, nv, nv, available) = higher_rows.topRows(available).transpose();
        K.bottomRightCorner(r, r).diagonal().setConstant(-1e-9);

        start = Clock::now();
        ldlt[k].compute(K);
        const double factorise = MicrosecondsSince(start);
        kkt_times[k].push_back(factorise);
        total += factorise;
        checksum += ldlt[k].vectorD()(0);
      }
      // The level's rows become the next levels' optimality rows.
      if (higher_rows.rows() < higher_used + level_used) {
        higher_rows.conservativeResize(higher_used + level_used, nv);
      }
      higher_rows.middleRows(higher_used, level_used) = level_rows.topRows(level_used);
      higher_used += level_used;
    }
    update_times.push_back(update);
    query_times.push_back(queries);
    total_times.push_back(total);
  }
  if (!std::isfinite(checksum)) throw std::runtime_error("MeasureFloor: non-finite model data");

  result.update_us = Summarize(update_times);
  result.queries_us = Summarize(query_times);
  for (int k = 0; k < num_levels; ++k) result.kkt_us.push_back(Summarize(kkt_times[k]));
  result.total_us = Summarize(total_times);
  return result;
}

}  // namespace wbc::bench
