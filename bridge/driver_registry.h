#pragma once
// The robot drivers wbc-hwbridge can open, by name (--driver NAME).

#include <memory>
#include <string>
#include <vector>

#include "bridge/robot_driver.h"

namespace wbc::bridge {

// What opening a driver takes. Each driver reads the fields it needs.
struct DriverOptions {
  RobotLayout layout;  // joint order from the URDF, F/T and IMU frames
  // udp: where the robot's sensors arrive and where the targets go.
  std::string local_address = "127.0.0.1:7801";
  std::string robot_address = "127.0.0.1:7800";
};

// The known names, in the order --help lists them: "udp".
const std::vector<std::string>& DriverNames();

// Opens the driver `name`. Throws std::invalid_argument for an unknown name
// (the message lists the known ones) and whatever the driver throws when it
// cannot open (std::runtime_error: a bad or busy address).
std::unique_ptr<RobotDriver> MakeDriver(const std::string& name, const DriverOptions& options);

}  // namespace wbc::bridge
