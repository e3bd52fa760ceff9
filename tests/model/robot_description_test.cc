// LoadRobotDescription on the project's COMAN, checked against the URDF read
// independently with tinyxml2, and on broken inputs.

#include "model/robot_description.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <tinyxml2.h>

namespace {

using wbc::model::LoadRobotDescription;
using wbc::model::RobotDescription;

const std::string kUrdf = std::string(WBC_SOURCE_DIR) + "/model/coman/coman.urdf";
const std::string kSrdf = std::string(WBC_SOURCE_DIR) + "/model/coman/coman.srdf";

struct UrdfJoint {
  std::string name, type;
  double lower = 0, upper = 0, velocity = 0, effort = 0, damping = 0;
};

// The URDF's joints in document order, read without urdfdom.
std::vector<UrdfJoint> ReadUrdfJoints(double* total_mass) {
  tinyxml2::XMLDocument doc;
  REQUIRE(doc.LoadFile(kUrdf.c_str()) == tinyxml2::XML_SUCCESS);
  std::vector<UrdfJoint> out;
  const auto* robot = doc.FirstChildElement("robot");
  for (const auto* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    UrdfJoint u;
    u.name = j->Attribute("name");
    u.type = j->Attribute("type");
    if (const auto* l = j->FirstChildElement("limit")) {
      l->QueryDoubleAttribute("lower", &u.lower);
      l->QueryDoubleAttribute("upper", &u.upper);
      l->QueryDoubleAttribute("velocity", &u.velocity);
      l->QueryDoubleAttribute("effort", &u.effort);
    }
    if (const auto* dyn = j->FirstChildElement("dynamics")) dyn->QueryDoubleAttribute("damping", &u.damping);
    out.push_back(u);
  }
  *total_mass = 0.0;
  for (const auto* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link")) {
    const auto* in = l->FirstChildElement("inertial");
    if (in && in->FirstChildElement("mass")) *total_mass += in->FirstChildElement("mass")->DoubleAttribute("value");
  }
  return out;
}

std::vector<std::string> Names(std::initializer_list<const char*> l) { return {l.begin(), l.end()}; }

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(WBC_BINARY_DIR) + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

TEST_CASE("COMAN joints, in URDF document order, with the URDF's limits") {
  const RobotDescription d = LoadRobotDescription(kUrdf, kSrdf);
  double urdf_mass = 0.0;
  std::vector<UrdfJoint> urdf = ReadUrdfJoints(&urdf_mass);
  std::vector<UrdfJoint> actuated;
  for (const auto& u : urdf) {
    if (u.type == "revolute" || u.type == "continuous" || u.type == "prismatic") actuated.push_back(u);
  }
  REQUIRE(d.joints.size() == 29);
  REQUIRE(actuated.size() == d.joints.size());
  for (size_t i = 0; i < actuated.size(); ++i) {
    INFO("joint " << i << " " << actuated[i].name);
    CHECK(d.joints[i].name == actuated[i].name);
    CHECK(d.joints[i].limits.lower == actuated[i].lower);
    CHECK(d.joints[i].limits.upper == actuated[i].upper);
    CHECK(d.joints[i].limits.velocity == actuated[i].velocity);
    CHECK(d.joints[i].limits.effort == actuated[i].effort);
    CHECK(d.joints[i].limits.damping == actuated[i].damping);
    CHECK(d.JointIndex(actuated[i].name) == static_cast<int>(i));
  }
  CHECK(d.joints.front().name == "WaistLat");
  CHECK(d.joints[3].parent_link == "Waist");
  CHECK(d.joints[3].child_link == "RHipMot");
  CHECK(urdf_mass == Approx(31.46).margin(0.01));
  CHECK(d.name == "coman");
  CHECK(d.root_link == "Waist");
  CHECK(d.floating_base);
  CHECK(d.srdf_path == kSrdf);
}

TEST_CASE("COMAN groups resolve to actuated joints, base to tip") {
  const RobotDescription d = LoadRobotDescription(kUrdf, kSrdf);
  const auto left_leg = Names({"LHipSag", "LHipLat", "LHipYaw", "LKneeSag", "LAnkLat", "LAnkSag"});
  const auto right_leg = Names({"RHipSag", "RHipLat", "RHipYaw", "RKneeSag", "RAnkLat", "RAnkSag"});
  CHECK(d.GroupJoints("left_leg") == left_leg);
  CHECK(d.GroupJoints("right_leg") == right_leg);
  std::vector<std::string> legs = left_leg;
  legs.insert(legs.end(), right_leg.begin(), right_leg.end());
  CHECK(d.GroupJoints("legs") == legs);
  const auto waist = Names({"WaistLat", "WaistSag", "WaistYaw"});  // not in the arm chains
  const auto arms = d.GroupJoints("arms");
  CHECK(arms == Names({"LShSag", "LShLat", "LShYaw", "LElbj", "LForearmPlate", "LWrj1", "LWrj2", "RShSag",
                       "RShLat", "RShYaw", "RElbj", "RForearmPlate", "RWrj1", "RWrj2"}));
  for (const auto& w : waist) CHECK(std::count(arms.begin(), arms.end(), w) == 0);
  CHECK(d.GroupJoints("torso") == Names({"WaistLat", "WaistSag", "WaistYaw"}));
  CHECK(d.GroupJoints("chains").size() == 29);
  CHECK(d.GroupJoints("base").empty());  // a link group on the free root: no actuated joint
  CHECK_THROWS_WITH(d.GroupJoints("head"), Catch::Contains("'head'") && Catch::Contains("left_leg"));
  CHECK_THROWS_WITH(d.JointIndex("Neck"), Catch::Contains("'Neck'") && Catch::Contains("WaistLat"));
}

TEST_CASE("COMAN SRDF: F/T frames, home state, collision filter") {
  const RobotDescription d = LoadRobotDescription(kUrdf, kSrdf);
  CHECK(d.force_torque_frames == Names({"l_leg_ft", "r_leg_ft", "l_arm_ft", "r_arm_ft"}));
  REQUIRE(d.group_states.count("home") == 1);
  const auto& home = d.group_states.at("home");
  CHECK(home.size() == 29);
  CHECK(home.at("LKneeSag") == Approx(0.872664626));
  CHECK(home.at("RElbj") == Approx(-1.396263402));
  CHECK(d.disabled_collisions.size() > 200);
  CHECK(d.disabled_collisions.front() == std::make_pair(std::string("DWL"), std::string("DWS")));
}

TEST_CASE("COMAN named frames: every link, posed in its nearest body") {
  const RobotDescription d = LoadRobotDescription(kUrdf, kSrdf);
  std::map<std::string, wbc::model::NamedFrame> frames;
  for (const auto& f : d.frames) frames[f.name] = f;
  for (const char* name : {"l_sole", "r_sole", "l_wrist", "r_wrist", "l_leg_ft", "r_leg_ft", "l_arm_ft",
                           "r_arm_ft", "torso", "imu_link", "Waist", "gaze"}) {
    INFO(name);
    CHECK(frames.count(name) == 1);
  }
  CHECK(frames.count("world") == 0);
  CHECK(d.frames.size() == 63);  // the 64 URDF links but "world"
  const auto& sole = frames.at("l_sole");
  CHECK(sole.body_link == "LFoot");
  CHECK(sole.p_BF[2] == Approx(-0.09));
  // Toe: sole + 0.13 in x, through a chain of massless links.
  CHECK(frames.at("l_toe").body_link == "LFoot");
  CHECK(frames.at("l_toe").p_BF[0] == Approx(0.13));
  CHECK(frames.at("l_toe").p_BF[2] == Approx(-0.09));
  // gaze hangs off torso (massless) off DWYTorso.
  CHECK(frames.at("gaze").body_link == "DWYTorso");
  CHECK(frames.at("gaze").p_BF[2] == Approx(0.15770847 + 0.1));
  // Links with mass are bodies of their own; the hand and IMU are welded bodies.
  CHECK(frames.at("LSoftHand").body_link == "LSoftHand");
  CHECK(frames.at("imu_link").body_link == "imu_link");
  // The ankle F/T frame is off the ankle joint: its own (sensor) body.
  CHECK(frames.at("l_leg_ft").body_link == "l_leg_ft");
  // The arm F/T frame sits at the ForearmPlate joint origin: a frame on LForearm.
  CHECK(frames.at("l_arm_ft").body_link == "LForearm");
  CHECK(frames.at("l_arm_ft").p_BF == std::array<double, 3>{0, 0, 0});
  // The IMU (rpy pi/2 0 pi/2 on Waist) has mass: a welded body, identity in itself.
  const auto& q = frames.at("imu_link").quat_BF;
  CHECK(q[0] == 1.0);
  CHECK(frames.at("l_wrist").body_link == "LWrMot3");
}

TEST_CASE("Bad inputs throw messages that name the file and the item") {
  CHECK_THROWS_WITH(LoadRobotDescription("/no/such/robot.urdf"),
                    Catch::Contains("URDF") && Catch::Contains("/no/such/robot.urdf"));
  CHECK_THROWS_WITH(LoadRobotDescription(kUrdf, "/no/such/robot.srdf"),
                    Catch::Contains("SRDF") && Catch::Contains("/no/such/robot.srdf"));
  const std::string not_xml = WriteTemp("rd_test_not_xml.urdf", "<robot name='x'><link name='a'>");
  CHECK_THROWS_WITH(LoadRobotDescription(not_xml), Catch::Contains(not_xml));

  const std::string urdf = WriteTemp("rd_test_two.urdf", R"(<robot name="two">
  <link name="a"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="2" velocity="3"/></joint>
</robot>)");
  const RobotDescription two = LoadRobotDescription(urdf);
  CHECK(two.joints.size() == 1);
  CHECK(two.root_link == "a");
  CHECK_FALSE(two.floating_base);
  CHECK(two.srdf_path.empty());

  const std::string bad_link = WriteTemp("rd_test_bad_link.srdf", R"(<robot name="two">
  <group name="g"><chain base_link="a" tip_link="hand"/></group></robot>)");
  CHECK_THROWS_WITH(LoadRobotDescription(urdf, bad_link),
                    Catch::Contains(bad_link) && Catch::Contains("'hand'") && Catch::Contains("group 'g'"));
  const std::string bad_state = WriteTemp("rd_test_bad_state.srdf", R"(<robot name="two">
  <group_state name="home" group="g"><joint name="k" value="0"/></group_state></robot>)");
  CHECK_THROWS_WITH(LoadRobotDescription(urdf, bad_state), Catch::Contains("'k'") && Catch::Contains("home"));
  const std::string bad_chain = WriteTemp("rd_test_bad_chain.srdf", R"(<robot name="two">
  <group name="g"><chain base_link="b" tip_link="a"/></group></robot>)");
  CHECK_THROWS_WITH(LoadRobotDescription(urdf, bad_chain), Catch::Contains("not an ancestor"));
  const std::string floating = WriteTemp("rd_test_floating.srdf", R"(<robot name="two">
  <virtual_joint name="vj" type="floating" parent_frame="world" child_link="a"/></robot>)");
  CHECK(LoadRobotDescription(urdf, floating).floating_base);
}
