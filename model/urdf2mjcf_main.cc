// wbc-urdf2mjcf: writes the MuJoCo MJCF of a URDF (+ SRDF) robot; see
// model/mjcf_writer.h for what the MJCF holds.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include "model/command_line.h"
#include "model/mjcf_writer.h"
#include "model/robot_description.h"

namespace {

const char* kUsage =
    "usage: wbc-urdf2mjcf URDF [--srdf SRDF] [--scene] [--home STATE] [--imu LINK]\n"
    "                     [--timestep S] [--floor-friction MU] [--contact-timeconst S]\n"
    "                     -o OUT.xml\n"
    "\n"
    "Writes the MuJoCo MJCF of a URDF robot: bodies, joints (range, damping),\n"
    "inertials, primitive collision geoms (meshes are skipped), a site at every\n"
    "link, one motor per actuated joint (ctrlrange = +-URDF effort), force/torque\n"
    "sensors for the SRDF group 'force_torque_sensors', an IMU at LINK and the\n"
    "SRDF disable_collisions filter.\n"
    "\n"
    "  --srdf SRDF          semantic description (groups, collision filter, states)\n"
    "  --scene              add a floor, a light and a keyframe named STATE with\n"
    "                       the robot standing on the floor\n"
    "  --home STATE         SRDF group_state for the keyframe (default: home)\n"
    "  --imu LINK           link that carries the IMU (default: imu_link)\n"
    "  --timestep S         simulation time step in s (default: 0.001)\n"
    "  --floor-friction MU  floor sliding friction (default: 1)\n"
    "  --contact-timeconst S  contact solref time constant in s (default: 0.005)\n"
    "  -o, --out OUT.xml    output file (required)\n"
    "  -h, --help           this text\n"
    "\n"
    "Paths in the output's header comment are written as given here; run it from\n"
    "the repository root with relative paths to keep the output reproducible.\n"
    "\n"
    "Exit status: 0 written, 1 a run-time failure (OUT.xml cannot be written),\n"
    "2 bad usage or an unreadable or invalid URDF or SRDF.\n";

double ParseNumber(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') {
    throw std::invalid_argument(flag + ": expected a number, got '" + text + "'");
  }
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  std::string urdf, srdf, out;
  wbc::model::MjcfOptions options;
  try {
    // Options take their value as the next argument or after '=' (--out=X.xml).
    for (int i = 1; i < argc; ++i) {
      const wbc::model::CommandLineArgument split = wbc::model::SplitArgument(argv[i]);
      std::string a = split.name;
      const std::string inline_value = split.value;
      const bool has_inline_value = split.has_value;
      auto value = [&]() -> std::string {
        if (has_inline_value) return inline_value;
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (has_inline_value && (a == "--help" || a == "--scene")) {
        throw std::invalid_argument(a + " takes no value");
      } else if (a == "-h" || a == "--help") {
        std::cout << kUsage;
        return 0;
      } else if (a == "--srdf") {
        srdf = value();
      } else if (a == "--scene") {
        options.scene = true;
      } else if (a == "--home") {
        options.home_state = value();
      } else if (a == "--imu") {
        options.imu_frame = value();
      } else if (a == "--timestep") {
        options.timestep_s = ParseNumber(a, value());
      } else if (a == "--floor-friction") {
        options.floor_friction = ParseNumber(a, value());
      } else if (a == "--contact-timeconst") {
        options.contact_timeconst_s = ParseNumber(a, value());
      } else if (a == "-o" || a == "--out") {
        out = value();
      } else if (a == "--output") {
        throw std::invalid_argument("--output is now --out");
      } else if (!a.empty() && a[0] == '-') {
        throw std::invalid_argument("unknown option '" + a + "'");
      } else if (urdf.empty()) {
        urdf = a;
      } else {
        throw std::invalid_argument("more than one URDF given ('" + urdf + "', '" + a + "')");
      }
    }
    if (urdf.empty()) throw std::invalid_argument("no URDF given");
    if (out.empty()) throw std::invalid_argument("no output file given (-o OUT.xml)");
  } catch (const std::exception& e) {
    std::cerr << "wbc-urdf2mjcf: " << e.what() << " (run wbc-urdf2mjcf --help)\n";
    return 2;
  }

  std::string xml;
  try {
    // Reading the URDF and SRDF and what the writer refuses in them.
    const wbc::model::RobotDescription description = wbc::model::LoadRobotDescription(urdf, srdf);
    options.urdf_display = urdf;
    options.srdf_display = srdf;
    std::vector<std::string> warnings;
    xml = wbc::model::WriteMjcf(description, options, &warnings);
    for (const auto& w : warnings) std::cerr << "wbc-urdf2mjcf: warning: " << w << "\n";
  } catch (const std::exception& e) {
    std::cerr << "wbc-urdf2mjcf: " << e.what() << "\n";
    return 2;
  }
  try {
    std::ofstream file(out, std::ios::binary);
    if (!file) throw std::runtime_error("cannot write '" + out + "': check that its folder exists");
    file << xml;
    file.close();
    if (!file) throw std::runtime_error("writing '" + out + "' failed");
  } catch (const std::exception& e) {
    std::cerr << "wbc-urdf2mjcf: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
