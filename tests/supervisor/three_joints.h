#pragma once
// Test support for supervisor/: a robot of three joints "a", "b", "c" and a
// supervisor configuration for it (expiry 50 ms, home and default gains).

#include <string>
#include <vector>

#include "supervisor/command_supervisor.h"

namespace wbc::test {

inline const std::vector<std::string> kThreeJointNames = {"a", "b", "c"};

inline supervisor::SupervisorConfig ThreeJointConfig() {
  supervisor::SupervisorConfig c;
  c.expiry_us = 50000;
  c.home_q = {0.1, 0.2, 0.3};
  c.default_kp = {300.0, 300.0, 20.0};
  c.default_kd = {5.0, 5.0, 0.5};
  return c;
}

}  // namespace wbc::test
