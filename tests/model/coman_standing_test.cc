// The committed mjcf/coman_scene.xml stands: from the home keyframe, under
// joint PD towards home for 5 s, the waist barely drifts, the feet do not
// slide and MuJoCo raises no warning.
//
// The gains are those of COMAN's XBot configuration (kp 1000 Nm/rad); the
// 5 Nm forearm/wrist motors get softer ones. PD alone has a static error
// under gravity, so the waist settles a few millimetres into the PD
// equilibrium; the drift is measured from the keyframe over all 5 s.

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <mujoco/mujoco.h>

namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

const char* const kWarningNames[mjNWARNING] = {"inertia",   "contactfull", "cnstrfull", "vgeomfull",
                                               "badqpos",   "badqvel",     "badqacc",   "badctrl"};

}  // namespace

TEST_CASE("COMAN stands 5 s at home under joint PD on the committed scene") {
  const std::string path = std::string(WBC_SOURCE_DIR) + "/mjcf/coman_scene.xml";
  char error[1000] = "";
  std::unique_ptr<mjModel, ModelDeleter> m(mj_loadXML(path.c_str(), nullptr, error, sizeof(error)));
  INFO(path << ": " << error);
  REQUIRE(m != nullptr);
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m.get()));
  const int key = mj_name2id(m.get(), mjOBJ_KEY, "home");
  REQUIRE(key >= 0);
  mj_resetDataKeyframe(m.get(), d.get(), key);
  mj_forward(m.get(), d.get());
  const std::vector<double> home(d->qpos, d->qpos + m->nq);

  const int waist = mj_name2id(m.get(), mjOBJ_BODY, "Waist");
  // Sliding is measured at the soles (a tilt of the foot moves the ankle, not the sole).
  const int feet[2] = {mj_name2id(m.get(), mjOBJ_SITE, "l_sole"), mj_name2id(m.get(), mjOBJ_SITE, "r_sole")};
  REQUIRE(waist >= 0);
  REQUIRE(feet[0] >= 0);
  REQUIRE(feet[1] >= 0);
  const double waist0[3] = {d->xpos[3 * waist], d->xpos[3 * waist + 1], d->xpos[3 * waist + 2]};
  double feet0[2][2];
  for (int f = 0; f < 2; ++f) {
    feet0[f][0] = d->site_xpos[3 * feet[f]];
    feet0[f][1] = d->site_xpos[3 * feet[f] + 1];
  }

  // PD gains by motor size: the 5 Nm forearm/wrist motors get the soft ones.
  const int steps = static_cast<int>(std::lround(5.0 / m->opt.timestep));
  double max_waist_drift = 0.0, max_foot_slide = 0.0;
  for (int i = 0; i < steps; ++i) {
    for (int a = 0; a < m->nu; ++a) {
      const int j = m->actuator_trnid[2 * a];
      const bool small = m->actuator_ctrlrange[2 * a + 1] <= 5.0;
      const double kp = small ? 20.0 : 1000.0, kd = small ? 0.5 : 10.0;
      const double u = kp * (home[m->jnt_qposadr[j]] - d->qpos[m->jnt_qposadr[j]]) - kd * d->qvel[m->jnt_dofadr[j]];
      d->ctrl[a] = std::min(std::max(u, m->actuator_ctrlrange[2 * a]), m->actuator_ctrlrange[2 * a + 1]);
    }
    mj_step(m.get(), d.get());
    const double* p = d->xpos + 3 * waist;
    max_waist_drift = std::max(max_waist_drift, std::hypot(p[0] - waist0[0], p[1] - waist0[1], p[2] - waist0[2]));
    for (int f = 0; f < 2; ++f) {
      max_foot_slide = std::max(max_foot_slide, std::hypot(d->site_xpos[3 * feet[f]] - feet0[f][0],
                                                           d->site_xpos[3 * feet[f] + 1] - feet0[f][1]));
    }
  }
  INFO("waist: max drift " << max_waist_drift << " m; max foot slide " << max_foot_slide << " m");
  CHECK(max_waist_drift < 0.01);
  CHECK(max_foot_slide < 0.001);
  for (int w = 0; w < mjNWARNING; ++w) {
    INFO("MuJoCo warning " << kWarningNames[w]);
    CHECK(d->warning[w].number == 0);
  }
  // Still upright: the waist stays near its home height, the feet flat.
  CHECK(d->xpos[3 * waist + 2] > waist0[2] - 0.01);
  const int lfoot = mj_name2id(m.get(), mjOBJ_BODY, "LFoot");
  CHECK(d->xmat[9 * lfoot + 8] > std::cos(0.01));
}
