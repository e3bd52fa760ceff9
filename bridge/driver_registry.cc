#include "bridge/driver_registry.h"

#include <stdexcept>

#include "bridge/udp_driver.h"
#include "model/join.h"

namespace wbc::bridge {

const std::vector<std::string>& DriverNames() {
  static const std::vector<std::string> names{"udp"};
  return names;
}

std::unique_ptr<RobotDriver> MakeDriver(const std::string& name, const DriverOptions& options) {
  if (name == "udp")
    return std::make_unique<UdpDriver>(options.layout, options.local_address,
                                       options.robot_address);
  throw std::invalid_argument("unknown driver '" + name + "' (known: " +
                              model::Join(DriverNames(), ", ") + ")");
}

}  // namespace wbc::bridge
