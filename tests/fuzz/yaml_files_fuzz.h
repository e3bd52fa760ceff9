#pragma once
// The YAML file parsers' fuzz targets: arbitrary text must give an answer or
// the documented error (an exception derived from std::exception: a
// ConfigError "FILE:LINE: KEY: what", or yaml-cpp's, or std::invalid_argument
// from the robot's names), never a crash, a hang or another throw.

#include <cstdint>
#include <exception>
#include <string>

#include "model/robot_model.h"

namespace wbc::test {

// COMAN's model (its source tree's files), loaded once.
inline const model::RobotModel& FuzzRobot() {
  static const model::RobotModel robot(
      model::LoadRobotDescription(std::string(WBC_SOURCE_DIR) + "/model/coman/coman.urdf",
                                  std::string(WBC_SOURCE_DIR) + "/model/coman/coman.srdf"),
      std::string(WBC_SOURCE_DIR) + "/mjcf/coman_scene.xml");
  return robot;
}

// Calls parse(text); swallows std::exception (a refusal), lets anything else
// through.
template <class Parse>
void ParseOrRefuse(const uint8_t* data, size_t size, Parse parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const std::exception&) {
  }
}

}  // namespace wbc::test
