// wbc-urdf2mjcf's writer: the committed COMAN MJCF is up to date, agrees with
// MuJoCo's own URDF import, carries the URDF's limits, puts the F/T sensors
// where they measure the real sensors' wrench, and works on other robots.

#include "model/mjcf_writer.h"

#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

#include "model/robot_description.h"

namespace {

using wbc::model::LoadMjcfString;
using wbc::model::LoadRobotDescription;
using wbc::model::MjcfOptions;
using wbc::model::RobotDescription;
using wbc::model::WriteMjcf;

const std::string kSource = WBC_SOURCE_DIR;
const std::string kUrdf = kSource + "/model/coman/coman.urdf";
const std::string kSrdf = kSource + "/model/coman/coman.srdf";

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string WriteTemp(const std::string& name, const std::string& text) {
  const std::string path = std::string(WBC_BINARY_DIR) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

MjcfOptions ComanOptions(bool scene) {
  MjcfOptions o;
  o.scene = scene;
  o.urdf_display = "model/coman/coman.urdf";
  o.srdf_display = "model/coman/coman.srdf";
  return o;
}

// MuJoCo's own import of the URDF, with every static body kept.
ModelPtr LoadUrdfWithMujoco() {
  std::string urdf = ReadFile(kUrdf);
  const size_t robot = urdf.find("<robot");
  REQUIRE(robot != std::string::npos);
  const size_t end = urdf.find('>', robot);
  urdf.insert(end + 1, "\n<mujoco><compiler fusestatic=\"false\" discardvisual=\"true\"/></mujoco>\n");
  const std::string path = WriteTemp("mjcf_writer_test_coman_nofuse.urdf", urdf);
  char error[1000] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  INFO(error);
  REQUIRE(m != nullptr);
  return ModelPtr(m);
}

int FreeJoint(const mjModel* m) {
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) return j;
  }
  return -1;
}

// World-frame inertia about the CoM of body b (3 x 3, row-major).
std::array<double, 9> WorldInertia(const mjModel* m, const mjData* d, int b) {
  std::array<double, 9> out{};
  const mjtNum* R = d->ximat + 9 * b;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k) out[3 * i + j] += R[3 * i + k] * m->body_inertia[3 * b + k] * R[3 * j + k];
    }
  }
  return out;
}

double Gain(const mjModel* m, int actuator, double big, double small) {
  return m->actuator_ctrlrange[2 * actuator + 1] <= 5.0 ? small : big;
}

// Joint PD on every motor towards qpos_ref, clamped at ctrlrange.
void JointPd(const mjModel* m, mjData* d, const std::vector<double>& qpos_ref) {
  for (int a = 0; a < m->nu; ++a) {
    const int j = m->actuator_trnid[2 * a];
    const double e = qpos_ref[m->jnt_qposadr[j]] - d->qpos[m->jnt_qposadr[j]];
    const double u = Gain(m, a, 300.0, 20.0) * e - Gain(m, a, 5.0, 0.5) * d->qvel[m->jnt_dofadr[j]];
    d->ctrl[a] = std::min(std::max(u, m->actuator_ctrlrange[2 * a]), m->actuator_ctrlrange[2 * a + 1]);
  }
}

// Force sensor reading rotated to world: R_WS f_S.
std::array<double, 3> SensorForceWorld(const mjModel* m, const mjData* d, const std::string& frame) {
  const int s = mj_name2id(m, mjOBJ_SENSOR, (frame + "_force").c_str());
  REQUIRE(s >= 0);
  REQUIRE(m->sensor_type[s] == mjSENS_FORCE);
  const int site = m->sensor_objid[s];
  const mjtNum* f = d->sensordata + m->sensor_adr[s];
  const mjtNum* R = d->site_xmat + 9 * site;
  return {R[0] * f[0] + R[1] * f[1] + R[2] * f[2], R[3] * f[0] + R[4] * f[1] + R[5] * f[2],
          R[6] * f[0] + R[7] * f[1] + R[8] * f[2]};
}

}  // namespace

TEST_CASE("committed mjcf/coman.xml and coman_scene.xml are what the generator writes now") {
  const RobotDescription d = LoadRobotDescription(kUrdf, kSrdf);
  for (bool scene : {false, true}) {
    const std::string file = scene ? "mjcf/coman_scene.xml" : "mjcf/coman.xml";
    const std::string fresh = WriteMjcf(d, ComanOptions(scene));
    const std::string committed = ReadFile(kSource + "/" + file);
    // Locate the first differing line for the message.
    std::istringstream a(committed), b(fresh);
    std::string la, lb;
    int line = 0;
    while (true) {
      ++line;
      const bool ga = static_cast<bool>(std::getline(a, la)), gb = static_cast<bool>(std::getline(b, lb));
      if (!ga && !gb) break;
      if (!ga || !gb || la != lb) {
        if (!ga) la = "(end of file)";
        if (!gb) lb = "(end of file)";
        break;
      }
    }
    INFO(file << " is stale (or missing): first difference at line " << line << "\n  committed: " << la
              << "\n  generated: " << lb
              << "\nRegenerate it from the repository root with\n  "
              << "<build>/model/wbc-urdf2mjcf model/coman/coman.urdf --srdf model/coman/coman.srdf"
              << (scene ? " --scene" : "") << " -o " << file
              << "\n(or build the target wbc_mjcf and copy <build>/" << file << "), then commit it.");
    CHECK((committed == fresh));
  }
}

TEST_CASE("generated COMAN MJCF agrees with MuJoCo's URDF import at random configurations") {
  const RobotDescription desc = LoadRobotDescription(kUrdf, kSrdf);
  ModelPtr ours(LoadMjcfString(WriteMjcf(desc, ComanOptions(false))));
  ModelPtr theirs = LoadUrdfWithMujoco();
  DataPtr d_ours(mj_makeData(ours.get()));
  DataPtr d_theirs(mj_makeData(theirs.get()));

  CHECK(mj_getTotalmass(ours.get()) == Approx(31.46).margin(0.01));
  CHECK(mj_getTotalmass(ours.get()) == Approx(mj_getTotalmass(theirs.get())).epsilon(1e-12));
  CHECK(ours->njnt == theirs->njnt);
  CHECK(ours->nq == 36);
  CHECK(ours->nu == 29);
  const int free_ours = FreeJoint(ours.get());
  const int free_theirs = FreeJoint(theirs.get());
  REQUIRE(free_ours >= 0);
  REQUIRE(free_theirs >= 0);
  CHECK(std::string(mj_id2name(ours.get(), mjOBJ_JOINT, free_ours)) == "reference");

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int compared_bodies = 0, compared_frames = 0;
  for (int trial = 0; trial < 20; ++trial) {
    double base[7] = {unit(rng), unit(rng), unit(rng), unit(rng), unit(rng), unit(rng), unit(rng)};
    mju_normalize4(base + 3);
    std::copy(base, base + 7, d_ours->qpos + ours->jnt_qposadr[free_ours]);
    std::copy(base, base + 7, d_theirs->qpos + theirs->jnt_qposadr[free_theirs]);
    for (const auto& j : desc.joints) {
      const double t = 0.5 * (unit(rng) + 1.0);
      const double q = j.limits.lower + t * (j.limits.upper - j.limits.lower);
      const int jo = mj_name2id(ours.get(), mjOBJ_JOINT, j.name.c_str());
      const int jt = mj_name2id(theirs.get(), mjOBJ_JOINT, j.name.c_str());
      REQUIRE(jo >= 0);
      REQUIRE(jt >= 0);
      d_ours->qpos[ours->jnt_qposadr[jo]] = q;
      d_theirs->qpos[theirs->jnt_qposadr[jt]] = q;
    }
    mj_kinematics(ours.get(), d_ours.get());
    mj_kinematics(theirs.get(), d_theirs.get());

    // Every body with mass: mass, world CoM, world inertia about the CoM.
    for (int b = 1; b < ours->nbody; ++b) {
      if (ours->body_mass[b] <= 0.0) continue;
      const char* name = mj_id2name(ours.get(), mjOBJ_BODY, b);
      const int bt = mj_name2id(theirs.get(), mjOBJ_BODY, name);
      INFO("body " << name << ", trial " << trial);
      REQUIRE(bt >= 0);
      CHECK(ours->body_mass[b] == Approx(theirs->body_mass[bt]).margin(1e-9));
      for (int k = 0; k < 3; ++k) {
        CHECK(d_ours->xipos[3 * b + k] == Approx(d_theirs->xipos[3 * bt + k]).margin(1e-9));
      }
      const auto Io = WorldInertia(ours.get(), d_ours.get(), b);
      const auto It = WorldInertia(theirs.get(), d_theirs.get(), bt);
      for (int k = 0; k < 9; ++k) CHECK(Io[k] == Approx(It[k]).margin(1e-9));
      ++compared_bodies;
    }
    // Every joint axis and anchor.
    for (int j = 0; j < ours->njnt; ++j) {
      if (ours->jnt_type[j] == mjJNT_FREE) continue;
      const char* name = mj_id2name(ours.get(), mjOBJ_JOINT, j);
      const int jt = mj_name2id(theirs.get(), mjOBJ_JOINT, name);
      INFO("joint " << name << ", trial " << trial);
      REQUIRE(jt >= 0);
      for (int k = 0; k < 3; ++k) {
        CHECK(d_ours->xaxis[3 * j + k] == Approx(d_theirs->xaxis[3 * jt + k]).margin(1e-9));
        CHECK(d_ours->xanchor[3 * j + k] == Approx(d_theirs->xanchor[3 * jt + k]).margin(1e-9));
      }
    }
    // Every named frame: our site against their (unfused) body.
    for (const auto& f : desc.frames) {
      const int s = mj_name2id(ours.get(), mjOBJ_SITE, f.name.c_str());
      const int bt = mj_name2id(theirs.get(), mjOBJ_BODY, f.name.c_str());
      INFO("frame " << f.name << ", trial " << trial);
      REQUIRE(s >= 0);
      REQUIRE(bt >= 0);
      for (int k = 0; k < 3; ++k) {
        CHECK(d_ours->site_xpos[3 * s + k] == Approx(d_theirs->xpos[3 * bt + k]).margin(1e-9));
      }
      for (int k = 0; k < 9; ++k) {
        CHECK(d_ours->site_xmat[9 * s + k] == Approx(d_theirs->xmat[9 * bt + k]).margin(1e-9));
      }
      ++compared_frames;
    }
  }
  int massive_theirs = 0;
  for (int b = 1; b < theirs->nbody; ++b) massive_theirs += theirs->body_mass[b] > 0.0;
  CHECK(compared_bodies == 20 * massive_theirs);
  CHECK(massive_theirs >= 33);  // 29 moving links, Waist, two hands, IMU
  CHECK(compared_frames == 20 * 63);
}

TEST_CASE("generated COMAN MJCF: motors, ranges and damping are the URDF's") {
  const RobotDescription desc = LoadRobotDescription(kUrdf, kSrdf);
  ModelPtr m(LoadMjcfString(WriteMjcf(desc, ComanOptions(true))));
  REQUIRE(m->nu == static_cast<int>(desc.joints.size()));
  for (int a = 0; a < m->nu; ++a) {
    const auto& j = desc.joints[a];  // motors in URDF order
    INFO("joint " << j.name);
    CHECK(std::string(mj_id2name(m.get(), mjOBJ_ACTUATOR, a)) == j.name);
    const int jid = m->actuator_trnid[2 * a];
    CHECK(std::string(mj_id2name(m.get(), mjOBJ_JOINT, jid)) == j.name);
    CHECK(m->actuator_gear[6 * a] == 1.0);
    CHECK(m->actuator_ctrllimited[a] == 1);
    CHECK(m->actuator_ctrlrange[2 * a] == -j.limits.effort);
    CHECK(m->actuator_ctrlrange[2 * a + 1] == j.limits.effort);
    CHECK(m->actuator_forcelimited[a] == 1);
    CHECK(m->actuator_forcerange[2 * a + 1] == j.limits.effort);
    CHECK(m->jnt_limited[jid] == 1);
    CHECK(m->jnt_range[2 * jid] == j.limits.lower);
    CHECK(m->jnt_range[2 * jid + 1] == j.limits.upper);
    CHECK(m->dof_damping[m->jnt_dofadr[jid]] == j.limits.damping);
  }
  CHECK(m->opt.timestep == 0.001);
  CHECK(m->nkey == 1);
  CHECK(std::string(mj_id2name(m.get(), mjOBJ_KEY, 0)) == "home");
  // The IMU sensors exist and sit at imu_link.
  for (const char* s : {"imu_link_gyro", "imu_link_accelerometer", "imu_link_quat"}) {
    CHECK(mj_name2id(m.get(), mjOBJ_SENSOR, s) >= 0);
  }
}

TEST_CASE("COMAN scene at home: soles on the floor, no self-contact") {
  const RobotDescription desc = LoadRobotDescription(kUrdf, kSrdf);
  ModelPtr m(LoadMjcfString(WriteMjcf(desc, ComanOptions(true))));
  DataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  mj_forward(m.get(), d.get());
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  for (const char* sole : {"l_sole", "r_sole"}) {
    const int s = mj_name2id(m.get(), mjOBJ_SITE, sole);
    CHECK(std::fabs(d->site_xpos[3 * s + 2]) < 1e-9);
  }
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    INFO("contact between " << mj_id2name(m.get(), mjOBJ_GEOM, con.geom1) << " and "
                            << mj_id2name(m.get(), mjOBJ_GEOM, con.geom2));
    CHECK((con.geom1 == floor || con.geom2 == floor));
  }
  // The lowest robot point is on the floor: nothing below it, something at it.
  double lowest = 1e9;
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == floor) continue;
    if (m->geom_type[g] == mjGEOM_BOX) {
      const mjtNum* R = d->geom_xmat + 9 * g;
      const mjtNum* s = m->geom_size + 3 * g;
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - std::fabs(R[6]) * s[0] - std::fabs(R[7]) * s[1] -
                                    std::fabs(R[8]) * s[2]);
    } else {
      lowest = std::min(lowest, d->geom_xpos[3 * g + 2] - m->geom_rbound[g]);
    }
  }
  CHECK(std::fabs(lowest) < 1e-9);
}

TEST_CASE("F/T sensors measure what COMAN's do: ankles carry the whole weight, arms the forearm") {
  const RobotDescription desc = LoadRobotDescription(kUrdf, kSrdf);
  ModelPtr m(LoadMjcfString(WriteMjcf(desc, ComanOptions(true))));
  DataPtr d(mj_makeData(m.get()));
  mj_resetDataKeyframe(m.get(), d.get(), 0);
  const std::vector<double> home(d->qpos, d->qpos + m->nq);
  const int steps = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int i = 0; i < steps; ++i) {
    JointPd(m.get(), d.get(), home);
    mj_step(m.get(), d.get());
  }
  mj_forward(m.get(), d.get());
  // Settled on flat feet: 4 box corners on the floor each, no self-contact.
  const int floor = mj_name2id(m.get(), mjOBJ_GEOM, "floor");
  int floor_contacts = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const bool with_floor = d->contact[c].geom1 == floor || d->contact[c].geom2 == floor;
    CHECK(with_floor);
    floor_contacts += with_floor;
  }
  CHECK(floor_contacts == 8);
  const double g = -m->opt.gravity[2];
  const double weight = mj_getTotalmass(m.get()) * g;
  // MuJoCo's force sensor gives the force the parent body applies to the
  // site's body (subtree). Below the ankle sensor there is only the sole,
  // so the environment's force on the robot is minus that.
  const auto fl = SensorForceWorld(m.get(), d.get(), "l_leg_ft");
  const auto fr = SensorForceWorld(m.get(), d.get(), "r_leg_ft");
  const double support_z = -(fl[2] + fr[2]);
  INFO("ankle sensors: left z " << -fl[2] << " N, right z " << -fr[2] << " N, weight " << weight << " N");
  CHECK(support_z == Approx(31.46 * 9.81).epsilon(0.02));
  CHECK(support_z == Approx(weight).epsilon(0.02));
  // Each foot carries a fair share when standing symmetric.
  CHECK(-fl[2] == Approx(weight / 2).epsilon(0.15));

  // Arm sensors at the forearm root: the parent (elbow) holds up the forearm,
  // wrist and hand hanging below it.
  for (const char* side : {"l", "r"}) {
    const std::string frame = std::string(side) + "_arm_ft";
    const int site = mj_name2id(m.get(), mjOBJ_SITE, frame.c_str());
    const double distal = m->body_subtreemass[m->site_bodyid[site]];
    INFO(frame << ": distal mass " << distal << " kg");
    // URDF masses of Forearm, WrMot2, WrMot3, SoftHand.
    CHECK(distal == Approx(0.93351655 + 0.26070556 + 0.054007518 + 0.3).margin(1e-9));
    const auto f = SensorForceWorld(m.get(), d.get(), frame);
    CHECK(f[2] == Approx(distal * g).epsilon(0.02));
    CHECK(std::hypot(f[0], f[1]) < 0.02 * distal * g);
  }
}

TEST_CASE("a tiny two-link URDF converts and loads: the generator is not COMAN-specific") {
  const std::string urdf = WriteTemp("mjcf_writer_test_two.urdf", R"(<robot name="pendulum">
  <link name="base">
    <inertial><origin xyz="0 0 0.1" rpy="0 0 0"/><mass value="2"/>
      <inertia ixx="0.02" iyy="0.02" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <link name="arm">
    <inertial><origin xyz="0 0 -0.25" rpy="0 1.5707963267948966 0"/><mass value="0.5"/>
      <inertia ixx="0.001" iyy="0.002" izz="0.003" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0 0 -0.25"/><geometry><cylinder radius="0.02" length="0.5"/></geometry></collision>
    <collision><geometry><mesh filename="arm.stl"/></geometry></collision>
  </link>
  <link name="tip_ft"/>
  <link name="tip"/>
  <joint name="swing" type="revolute"><parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.3"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2.5" effort="7" velocity="1"/><dynamics damping="0.25"/></joint>
  <joint name="tip_ft_joint" type="fixed"><parent link="arm"/><child link="tip_ft"/><origin xyz="0 0 -0.4"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="arm"/><child link="tip"/><origin xyz="0 0 -0.5"/></joint>
</robot>)");
  const std::string srdf = WriteTemp("mjcf_writer_test_two.srdf", R"(<robot name="pendulum">
  <group name="force_torque_sensors"><joint name="tip_ft_joint"/></group>
  <group name="arm"><chain base_link="base" tip_link="tip"/></group>
  <group_state name="home" group="arm"><joint name="swing" value="3"/></group_state>
</robot>)");
  const RobotDescription desc = LoadRobotDescription(urdf, srdf);
  REQUIRE(desc.joints.size() == 1);
  CHECK_FALSE(desc.floating_base);

  std::vector<std::string> warnings;
  MjcfOptions o;
  o.scene = true;
  const std::string xml = WriteMjcf(desc, o, &warnings);
  REQUIRE(warnings.size() == 1);
  CHECK_THAT(warnings[0], Catch::Contains("'arm'") && Catch::Contains("mesh"));
  CHECK_THAT(xml, Catch::Contains("mjcf_writer_test_two.urdf"));
  ModelPtr m(LoadMjcfString(xml));
  CHECK(m->nbody == 4);  // world, base (welded to world), arm, tip_ft sensor body
  CHECK(m->njnt == 1);
  CHECK(m->nq == 1);
  CHECK(m->nu == 1);
  CHECK(m->actuator_ctrlrange[1] == 7.0);
  CHECK(m->dof_damping[0] == 0.25);
  CHECK(m->jnt_range[1] == 2.5);
  CHECK(mj_getTotalmass(m.get()) == Approx(2.5));
  // Keyframe: the home value 3 is clamped into the range; fixed base keeps its place.
  REQUIRE(m->nkey == 1);
  CHECK(m->key_qpos[0] == 2.5);
  // The F/T frame is inside "arm" (0.4 below its joint): a massless body that
  // carries arm's geoms, so "arm" keeps its mass above the sensor.
  const int ft = mj_name2id(m.get(), mjOBJ_BODY, "tip_ft");
  const int arm = mj_name2id(m.get(), mjOBJ_BODY, "arm");
  REQUIRE(ft >= 0);
  REQUIRE(arm >= 0);
  CHECK(m->body_parentid[ft] == arm);
  CHECK(m->body_mass[ft] == 0.0);
  CHECK(m->body_mass[arm] == 0.5);
  CHECK(m->body_geomnum[ft] == 1);
  CHECK(m->body_geomnum[arm] == 0);
  CHECK(m->site_bodyid[mj_name2id(m.get(), mjOBJ_SITE, "tip_ft")] == ft);
  CHECK(m->site_bodyid[mj_name2id(m.get(), mjOBJ_SITE, "tip")] == arm);
  CHECK(mj_name2id(m.get(), mjOBJ_SENSOR, "tip_ft_force") >= 0);
  CHECK(mj_name2id(m.get(), mjOBJ_SENSOR, "tip_ft_torque") >= 0);

  // The geom keeps its world pose, and the inertia rpy is applied:
  // principal axes of (0.001, 0.002, 0.003) rotated 90 deg about y.
  DataPtr d(mj_makeData(m.get()));
  mj_kinematics(m.get(), d.get());
  const int g = m->body_geomadr[ft];
  CHECK(d->geom_xpos[3 * g + 2] == Approx(0.3 - 0.25).margin(1e-12));
  const auto I = WorldInertia(m.get(), d.get(), arm);
  CHECK(I[0] == Approx(0.003).margin(1e-12));
  CHECK(I[4] == Approx(0.002).margin(1e-12));
  CHECK(I[8] == Approx(0.001).margin(1e-12));
  CHECK(d->xipos[3 * arm + 2] == Approx(0.05).margin(1e-12));

  // A sensor at the joint origin goes onto the link's own body instead.
  const std::string srdf_root = WriteTemp("mjcf_writer_test_two_root.srdf", R"(<robot name="pendulum">
  <group name="force_torque_sensors"><link name="arm"/></group></robot>)");
  ModelPtr m2(LoadMjcfString(WriteMjcf(LoadRobotDescription(urdf, srdf_root), MjcfOptions())));
  CHECK(m2->site_bodyid[mj_name2id(m2.get(), mjOBJ_SITE, "arm")] == mj_name2id(m2.get(), mjOBJ_BODY, "arm"));
  CHECK(mj_name2id(m2.get(), mjOBJ_SENSOR, "arm_force") >= 0);

  // A scene needs the home state.
  MjcfOptions other = o;
  other.home_state = "crouch";
  CHECK_THROWS_WITH(WriteMjcf(desc, other), Catch::Contains("'crouch'"));
}

TEST_CASE("a cylinder with a sphere on each end cap becomes one capsule, other spheres stay") {
  const std::string urdf = WriteTemp("mjcf_writer_test_capsule.urdf", R"(<robot name="capsules">
  <link name="base">
    <inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial>
    <collision><origin xyz="0.1 0 0.2" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.4"/></geometry></collision>
    <collision><origin xyz="0.1 -0.2 0.2"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0.1 0.2 0.2"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0 0 -0.25"/><geometry><cylinder radius="0.02" length="0.5"/></geometry></collision>
    <collision><origin xyz="0 0 0"/><geometry><sphere radius="0.02"/></geometry></collision>
  </link>
</robot>)");
  const std::string xml = WriteMjcf(LoadRobotDescription(urdf), MjcfOptions());
  ModelPtr m(LoadMjcfString(xml));
  REQUIRE(m->ngeom == 3);  // the capsule, the second cylinder and its single sphere
  CHECK(m->geom_type[0] == mjGEOM_CAPSULE);
  CHECK(m->geom_size[0] == Approx(0.03));
  CHECK(m->geom_size[1] == Approx(0.2));  // half-length of the cylinder part
  CHECK(m->geom_pos[0] == Approx(0.1));
  CHECK(m->geom_pos[2] == Approx(0.2));
  CHECK(m->geom_type[1] == mjGEOM_CYLINDER);  // one cap only: not a capsule
  CHECK(m->geom_type[2] == mjGEOM_SPHERE);
}

TEST_CASE("a moving link without mass is refused with a message naming it") {
  const std::string urdf = WriteTemp("mjcf_writer_test_massless.urdf", R"(<robot name="bad">
  <link name="base"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="ghost"/>
  <joint name="j" type="continuous"><parent link="base"/><child link="ghost"/><axis xyz="0 0 1"/></joint>
</robot>)");
  CHECK_THROWS_WITH(WriteMjcf(LoadRobotDescription(urdf), MjcfOptions()),
                    Catch::Contains("'ghost'") && Catch::Contains("mass"));
}
