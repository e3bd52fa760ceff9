#include "sim/joint_servo.h"

#include <stdexcept>
#include <string>

namespace wbc::sim {

JointServo::JointServo(SimScene* scene, int substeps)
    : scene_(scene), substeps_(substeps), period_s_(scene->timestep_s()) {
  if (substeps < 1) {
    throw std::invalid_argument("servo substeps must be >= 1, got " + std::to_string(substeps));
  }
  scene_->SetTimestep(period_s_ / substeps);
  const int n = scene_->num_joints();
  q_.assign(n, 0.0);
  qd_.assign(n, 0.0);
  tau_.assign(n, 0.0);
}

void JointServo::Prepare() noexcept {
  if (prepared_) return;
  scene_->PrepareStep();
  prepared_ = true;
}

void JointServo::Advance(const supervisor::JointReference& ref) noexcept {
  for (int s = 0; s < substeps_; ++s) {
    scene_->ReadJointState(q_.data(), qd_.data());
    ComputePdTorque(ref, q_.data(), qd_.data(), scene_->tau_min().data(),
                    scene_->tau_max().data(), tau_.data());
    scene_->SetJointTorque(tau_.data());
    if (s == 0 && prepared_) {
      scene_->FinishStep();
      prepared_ = false;
    } else {
      scene_->Step();
    }
  }
}

}  // namespace wbc::sim
