// The viewer's parts without OpenGL: images, logs, the posed scene, the
// player and the targets.

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>
#include <catch2/catch.hpp>

#include "tests/viewer/synthetic_log.h"
#include "viewer/filmstrip.h"
#include "viewer/image.h"
#include "viewer/load_table.h"
#include "viewer/log_player.h"
#include "viewer/logged_run.h"
#include "viewer/robot_scene.h"
#include "viewer/task_targets.h"

namespace {

using namespace wbc::viewer;
namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  return (fs::temp_directory_path() / ("wbc_viewer_test_" + std::to_string(getpid()) + "_" + name)).string();
}

// Arrows the scene adds to an empty mjvScene.
std::vector<mjvGeom> Arrows(const RobotScene& scene) {
  mjvScene s;
  mjv_defaultScene(&s);
  mjv_makeScene(scene.model(), &s, 100);
  scene.Decorate(&s);
  std::vector<mjvGeom> arrows;
  for (int i = 0; i < s.ngeom; ++i)
    if (s.geoms[i].type == mjGEOM_ARROW) arrows.push_back(s.geoms[i]);
  mjv_freeScene(&s);
  return arrows;
}

}  // namespace

TEST_CASE("FrameTimes spans the run evenly, the first at 0 and the last at its end") {
  const std::vector<double> t = FrameTimes(4.0, 5);
  REQUIRE(t == std::vector<double>{0.0, 1.0, 2.0, 3.0, 4.0});
  REQUIRE(FrameTimes(4.0, 1) == std::vector<double>{4.0});
  REQUIRE_THROWS_AS(FrameTimes(4.0, 0), std::invalid_argument);
}

TEST_CASE("An image pasted into another lands at its corner, clipped at the edges, and survives a PNG") {
  Image canvas(10, 8, {255, 255, 255});
  Image tile(4, 3, {10, 20, 30});
  canvas.Paste(tile, 8, 6);  // only 2 x 2 of it fits
  REQUIRE(canvas.Pixel(8, 6)[0] == 10);
  REQUIRE(canvas.Pixel(9, 7)[2] == 30);
  REQUIRE(canvas.Pixel(7, 6)[0] == 255);
  const std::string path = TempPath("paste.png");
  WritePng(canvas, path);
  const Image back = ReadPng(path);
  REQUIRE(back.width == 10);
  REQUIRE(back.height == 8);
  REQUIRE(back.rgb == canvas.rgb);
  fs::remove(path);
  REQUIRE_THROWS_AS(ReadPng(path), std::runtime_error);
}

TEST_CASE("A logged run starts at the first state the daemon answered and ends at the last") {
  RobotScene scene(wbc::test::SceneMjcf());
  const std::string path = TempPath("run.lcmlog");
  {
    wbc::test::LogWriter log(path);
    wbc::robot_state_t s = wbc::test::HomeState(scene);
    for (int k = 0; k < 10; ++k) {
      s.seq = k;
      s.utime = 1000000 + 2000 * k;
      s.tau[0] = 5.0 * k;  // the first joint loaded more each state
      log.Write("WBC_STATE", s);
      // The daemon answers states 3 to 7; the limit is on the first joint.
      if (k >= 3 && k <= 7) log.Write("WBC_STATUS", wbc::test::StatusFor(k, {s.joint_name[0]}));
      if (k == 5) {
        wbc::task_reference_t r{};
        r.task = "left_wrist";
        r.kind = wbc::task_reference_t::KIND_POSE;
        r.position[2] = 0.5;
        log.Write("WBC_REFERENCE", r);
      }
    }
    s.utime = 0;  // a state from another clock: left out
    log.Write("WBC_STATE", s);
    log.Write("OTHER_STATE", s);
  }
  const LoggedRun run = ReadLoggedRun(path, "WBC_", "run");
  REQUIRE(run.states.size() == 5);
  REQUIRE(run.states.front().state.seq == 3);
  REQUIRE(run.states.back().state.seq == 7);
  REQUIRE(run.duration_s() == Approx(0.008));
  REQUIRE(run.out_of_order == 1);
  REQUIRE(run.At(0.0035).state.seq == 4);
  REQUIRE(run.At(-1.0).state.seq == 3);
  REQUIRE(run.At(99.0).state.seq == 7);
  // State 4 carries tau 20 against the 20 N m limit.
  REQUIRE(run.At(0.002).loads.size() == 1);
  REQUIRE(run.At(0.002).loads[0].fraction == Approx(1.0));
  REQUIRE(run.references.size() == 1);
  REQUIRE(run.references[0].t_s == Approx(0.004));
  fs::remove(path);
  REQUIRE_THROWS_AS(ReadLoggedRun(path, "WBC_", "run"), std::runtime_error);
}

TEST_CASE("A state poses the robot by joint name, one the model cannot take is refused") {
  RobotScene scene(wbc::test::SceneMjcf());
  wbc::robot_state_t s = wbc::test::HomeState(scene);
  s.q[3] += 0.3;
  s.base_position[0] = 0.25;
  REQUIRE(scene.SetState(s).empty());
  const int joint = mj_name2id(scene.model(), mjOBJ_JOINT, s.joint_name[3].c_str());
  REQUIRE(scene.data()->qpos[scene.model()->jnt_qposadr[joint]] == Approx(s.q[3]));
  REQUIRE(scene.data()->xpos[3 * 1] == Approx(0.25));  // body 1 is the base

  wbc::robot_state_t unknown = s;
  unknown.joint_name[0] = "NoSuchJoint";
  REQUIRE(scene.SetState(unknown).find("NoSuchJoint") != std::string::npos);
  wbc::robot_state_t absurd = s;
  absurd.q[0] = NAN;
  REQUIRE(scene.SetState(absurd).find("non-finite") != std::string::npos);
  REQUIRE(scene.data()->xpos[3 * 1] == Approx(0.25));  // the pose before
}

TEST_CASE("A foot's force is drawn from its centre of pressure on the floor") {
  RobotScene scene(wbc::test::SceneMjcf());
  wbc::robot_state_t s = wbc::test::HomeState(scene);
  s.num_wrenches = 1;
  s.wrenches.resize(1);
  REQUIRE(scene.SetState(s).empty());
  // A wrench about the sensor whose centre of pressure is 3 cm ahead and
  // 1 cm to the side of the point below the sensor: torque = (c - p) x f.
  const int site = mj_name2id(scene.model(), mjOBJ_SITE, "l_leg_ft");
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(scene.data()->site_xmat + 9 * site);
  const Eigen::Vector3d p(scene.data()->site_xpos + 3 * site);
  const Eigen::Vector3d c(p.x() + 0.03, p.y() + 0.01, 0.0);
  const Eigen::Vector3d f_world(2.0, -1.0, 150.0);
  const Eigen::Vector3d t_world = (c - p).cross(f_world);
  const Eigen::Vector3d f = R.transpose() * f_world, t = R.transpose() * t_world;
  std::copy(f.data(), f.data() + 3, s.wrenches[0].force);
  std::copy(t.data(), t.data() + 3, s.wrenches[0].torque);
  REQUIRE(scene.SetState(s).empty());
  const std::vector<mjvGeom> arrows = Arrows(scene);
  REQUIRE(arrows.size() == 1);
  REQUIRE(arrows[0].pos[0] == Approx(c.x()).margin(1e-6));
  REQUIRE(arrows[0].pos[1] == Approx(c.y()).margin(1e-6));
  REQUIRE(arrows[0].pos[2] == Approx(0.0).margin(1e-6));
  // Along the force (the arrow's z axis is its direction).
  const Eigen::Vector3d axis(arrows[0].mat[2], arrows[0].mat[5], arrows[0].mat[8]);
  REQUIRE(axis.dot(f_world.normalized()) == Approx(1.0).epsilon(1e-5));

  // Sensor noise is not drawn.
  s.wrenches[0] = wbc::wrench_t{};
  s.wrenches[0].frame = "l_leg_ft";
  s.wrenches[0].force[2] = kMinArrowForce / 2;
  REQUIRE(scene.SetState(s).empty());
  REQUIRE(Arrows(scene).empty());
}

TEST_CASE("The player runs on simulated time, pauses, steps state by state and stops at the end") {
  LoggedRun run;
  for (int k = 0; k < 4; ++k) {
    LoggedState s;
    s.t_s = 0.5 * k;
    s.state.seq = k;
    run.states.push_back(s);
  }
  LogPlayer player(run, 2.0);
  player.Advance(0.3);  // 0.6 s of the run
  REQUIRE(player.Current().state.seq == 1);
  player.Step();
  REQUIRE(player.paused());
  REQUIRE(player.t_s() == Approx(1.0));
  player.Advance(10.0);
  REQUIRE(player.t_s() == Approx(1.0));
  player.TogglePause();
  player.Advance(10.0);
  REQUIRE(player.at_end());
  REQUIRE(player.Current().state.seq == 3);
  player.Seek(-1.0);
  REQUIRE(player.t_s() == 0.0);
}

TEST_CASE("A target in a link's frame follows the link, a world target stays") {
  RobotScene scene(wbc::test::SceneMjcf());
  wbc::robot_state_t s = wbc::test::HomeState(scene);
  s.base_position[0] = 1.0;
  REQUIRE(scene.SetState(s).empty());
  TaskTargets targets({{"in_waist", "Waist"}, {"in_world", "world"}});
  wbc::task_reference_t r{};
  r.kind = wbc::task_reference_t::KIND_TRAJECTORY;
  r.position[2] = 0.1;
  r.task = "in_waist";
  targets.Note(r);
  r.task = "in_world";
  targets.Note(r);
  r.kind = wbc::task_reference_t::KIND_GAINS;  // not a target
  r.task = "gains";
  targets.Note(r);
  const std::vector<Marker> markers = targets.Markers(scene);
  REQUIRE(markers.size() == 2);
  // std::map order: in_waist, in_world.
  REQUIRE(markers[0].position.x() == Approx(1.0).margin(0.05));
  REQUIRE(markers[1].position.x() == Approx(0.0));
  REQUIRE(markers[1].position.z() == Approx(0.1));
}

TEST_CASE("The predicted load is against the bound in force on its side, rows that are off have none") {
  wbc::controller_status_t st = wbc::test::StatusFor(0, {"A", "B", "C"});
  st.tau_min = {-10.0, -20.0, -20.0};
  st.tau_max = {5.0, 20.0, 20.0};
  st.tau_predicted = {-5.0, 15.0, 30.0};
  st.torque_row = {wbc::controller_status_t::TORQUE_ROW_FREE, wbc::controller_status_t::TORQUE_ROW_UPPER,
                   wbc::controller_status_t::TORQUE_ROW_OFF};
  const std::vector<JointLoad> loads = PredictedLoads(st);
  REQUIRE(loads.size() == 2);
  REQUIRE(loads[0].joint == "A");
  REQUIRE(loads[0].fraction == Approx(0.5));  // -5 against tau_min = -10, not tau_max = 5
  REQUIRE(loads[1].fraction == Approx(0.75));
}

TEST_CASE("The load table lists the most loaded joints first, measured or planned") {
  const LoadTable table = MostLoaded({{"A", 0.2}, {"B", 0.9}, {"C", 0.5}}, {{"A", 0.95}}, 2);
  REQUIRE(table.joints == "torque / limit\nA\nB");
  REQUIRE(table.values == "measured  plan\n20 %  95 %\n90 %    -");
  REQUIRE(MostLoaded({}, {}, 3).joints.empty());
}
