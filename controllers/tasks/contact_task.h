#pragma once
// A frame of the robot held still in the world (a foot on the floor), 6-D
// rows [linear; angular], world-aligned, at the frame's origin.
//
//   J = J_WF (6 x nv), target velocity 0, Jdot v = frame bias acceleration
//   (acceleration level only).
//   e = [p_ref - p_WF; log(R_ref R_WF^T)] when drift_correction is on, else 0.
//
// Drift correction: the reference pose X_ref is the frame's pose captured at
// the first Update after construction or after ResetReference(). With it,
// numerical drift of an open-loop integration is pulled back at the task's
// gain instead of accumulating; without it the task only asks for zero twist.
// Re-activation: Update sees the false -> true edge of config().active and
// captures the reference anew, so a foot that moved while the task was off
// is not pulled back to where it was. The Stack updates inactive tasks too
// for this reason; a caller that updates the task itself must do the same,
// or call ResetReference() when it switches the task back on.

#include <string>

#include <Eigen/Geometry>

#include "controllers/tasks/task.h"

namespace wbc::controllers {

class ContactTask : public Task {
 public:
  struct Config {
    std::string distal_link;       // the contact frame, e.g. "l_sole"
    bool drift_correction = true;  // e towards the captured reference pose
  };

  // Throws std::invalid_argument (listing the frames) for an unknown frame.
  ContactTask(TaskConfig task_config, Config config, const model::RobotModel& robot);

  void Update(const model::RobotModel& robot, const ControlContext& context) override;

  // The next Update captures the current pose as the reference.
  void ResetReference() { reference_set_ = false; }
  // Sets the reference pose X_WF explicitly.
  void SetReference(const Eigen::Isometry3d& X_ref);
  const Eigen::Isometry3d& reference() const { return X_ref_; }
  const Config& contact_config() const { return cfg_; }
  int frame() const { return frame_; }

 private:
  Config cfg_;
  int frame_;
  bool reference_set_ = false;
  bool was_active_ = false;
  Eigen::Isometry3d X_ref_ = Eigen::Isometry3d::Identity();
};

}  // namespace wbc::controllers
