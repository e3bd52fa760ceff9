#pragma once
// Test support: a TaskConfig with a name and a gain, the rest defaults.

#include <string>
#include <utility>

#include "controllers/tasks/task.h"

namespace wbc::controllers {

inline TaskConfig Named(std::string name, double lambda = 1.0) {
  TaskConfig config;
  config.name = std::move(name);
  config.lambda = lambda;
  return config;
}

}  // namespace wbc::controllers
