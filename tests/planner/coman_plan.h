#pragma once
// Test support: COMAN with the shipped squat plan (its scene MJCF: the plan
// starts at its `home` keyframe).

#include <string>

#include "planner/plan_config.h"
#include "planner/plan_problem.h"

namespace wbc::test {

struct ComanSquatPlan {
  ComanSquatPlan()
      : robot(model::LoadRobotDescription(std::string(WBC_SOURCE_DIR) + "/model/coman/coman.urdf",
                                          std::string(WBC_SOURCE_DIR) + "/model/coman/coman.srdf"),
              std::string(WBC_SOURCE_DIR) + "/mjcf/coman_scene.xml"),
        problem(&robot, planner::LoadPlanFile(std::string(WBC_SOURCE_DIR) +
                                                  "/controllers/config/coman_squat_plan.yaml",
                                              robot.description())) {}
  model::RobotModel robot;
  planner::PlanProblem problem;
};

}  // namespace wbc::test
