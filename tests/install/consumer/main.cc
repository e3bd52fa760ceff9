// Another project's program on the installed wbc: loads COMAN and the
// shipped squat stack from the package's data directory, and encodes an LCM
// message with the generated types.

#include <cstdint>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "controllers/config/stack_loader.h"
#include "lcmtypes/lcm_codec.h"
#include "model/robot_description.h"
#include "model/robot_model.h"
#include "wbc/robot_state_t.hpp"

int main() {
  const std::string data = WBC_DATA_DIR;
  try {
    const wbc::model::RobotModel robot(
        wbc::model::LoadRobotDescription(data + "/model/coman/coman.urdf",
                                         data + "/model/coman/coman.srdf"),
        data + "/mjcf/coman.xml");
    const wbc::controllers::LoadedStack stack =
        wbc::controllers::LoadStack(data + "/controllers/config/coman_squat.yaml", robot);
    int tasks = 0;
    for (const auto& level : stack.stack->levels()) tasks += static_cast<int>(level.size());
    wbc::robot_state_t state{};
    state.num_joints = 0;
    state.num_wrenches = 0;
    std::vector<uint8_t> buffer;
    const int bytes = wbc::lcmtypes::EncodeMessage(state, &buffer);
    std::printf("coman_squat.yaml: %d levels, %d tasks, %zu constraints on %d joints; "
                "an empty robot_state_t is %d bytes\n",
                stack.stack->num_levels(), tasks, stack.constraint_names.size(),
                robot.num_joints(), bytes);
    return bytes > 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "wbc_consumer: %s\n", e.what());
    return 1;
  }
}
