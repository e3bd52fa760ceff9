#pragma once
// wbcd --plan-gate: references that wait for the planner's answer before
// they are executed. A reference the planner checks joins the open batch
// (the references of one motion, sent together, are checked together: a
// squat's hands are out of reach without its waist, its waist too low
// without its hands); the open batch goes to the planner when no other is
// being checked, and its answer applies every reference of it or refuses
// them all. Meanwhile the robot keeps its previous targets. One batch is
// checked at a time, so the planner never drops one.
//
// Plain data, no planner: wbcd submits the batches and hands back the
// answers (planner/feasibility_checker.h). Allocates only while references
// arrive (outside the tick).

#include <cstdint>
#include <optional>
#include <vector>

#include "wbc/task_reference_t.hpp"

namespace wbc::daemon {

class ReferenceGate {
 public:
  // `reference` joins the open batch. A reference of the same task already
  // in it is taken out and returned: superseded, to be refused.
  std::optional<wbc::task_reference_t> Hold(const wbc::task_reference_t& reference);

  // The open batch, now the one being checked, when there is one and no
  // other is being checked; else null. Its id is its last reference's utime.
  const std::vector<wbc::task_reference_t>* StartCheck();

  // The batch being checked, when `id` is its id: its references (the
  // answer applies or refuses them), and the next may start. Otherwise
  // empty (an answer to a batch dropped since).
  std::vector<wbc::task_reference_t> Answered(int64_t id);

  // Every reference held or being checked, taken out (a new state session
  // starts over: they are refused); a late answer then finds no batch.
  std::vector<wbc::task_reference_t> DropAll();

  bool checking() const { return !checking_.empty(); }
  int64_t checking_id() const { return checking_.empty() ? 0 : checking_.back().utime; }
  int open() const { return static_cast<int>(open_.size()); }

 private:
  std::vector<wbc::task_reference_t> open_, checking_;
};

}  // namespace wbc::daemon
