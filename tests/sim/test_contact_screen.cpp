// The contact screen: it never drops a geom MuJoCo finds in contact, and stepping with it gives
// the same states, bit for bit, as plain mj_step with every geom.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <random>

#include "sim_paths.hpp"
#include "steady/sim/contact_screen.hpp"
#include "steady/sim/mujoco_arm.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Random joint states between the working pose (probe 42 mm above the table) and poses that
// push the arm into the table or far from it: J2 and J3 spread by ±25°, J5 by ±40°.
JointVector random_pose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  JointVector q;
  q << 20 * kDeg * u(rng), (30 + 25 * u(rng)) * kDeg, (90 + 25 * u(rng)) * kDeg, 90 * kDeg * u(rng),
      (60 + 40 * u(rng)) * kDeg, 90 * kDeg * u(rng);
  return q;
}

TEST(ContactScreen, KeepsEveryGeomInContact) {
  const MujocoArmModel model(test::model_path());
  const mjModel* m = model.get();
  mjData* d = mj_makeData(m);
  mjModel* screened = mj_copyModel(nullptr, m);
  ContactScreen screen(m);
  std::mt19937_64 rng(5);
  int with_contacts = 0, dropped = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const JointVector q = random_pose(rng);
    for (int k = 0; k < 6; ++k) d->qpos[k] = q[k];
    mj_forward(m, d);
    screen.screen(d, screened);
    with_contacts += d->ncon > 0 ? 1 : 0;
    for (int c = 0; c < d->ncon; ++c) {
      for (int g : {d->contact[c].geom1, d->contact[c].geom2}) {
        EXPECT_NE(screened->geom_contype[g] | screened->geom_conaffinity[g], 0)
            << "trial " << trial << ": geom " << mj_id2name(m, mjOBJ_GEOM, g)
            << " is in contact but was screened out";
      }
    }
    for (int g = 0; g < m->ngeom; ++g) {
      dropped += (m->geom_contype[g] | m->geom_conaffinity[g]) != 0 &&
                 (screened->geom_contype[g] | screened->geom_conaffinity[g]) == 0;
    }
  }
  // The sample exercises both sides: poses in contact, and geoms left out.
  EXPECT_GT(with_contacts, 100);
  EXPECT_GT(dropped, 1000);
  mj_deleteModel(screened);
  mj_deleteData(d);
}

TEST(ContactScreen, SteppingIsBitIdenticalToPlainMujoco) {
  // The arm driven down into the table and dragged along it by constant torques on top of
  // gravity compensation, 0.3 s: contacts come and go, links sweep past the table.
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  JointVector q0;
  q0 << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  arm.reset(q0);
  const mjModel* m = model.get();
  mjData* d = mj_makeData(m);
  mj_copyData(d, m, arm.data());
  JointVector tau;
  for (int k = 0; k < 6; ++k) tau[k] = d->qfrc_bias[k];
  tau[0] += 4.0;   // turn about the base
  tau[1] += 12.0;  // lean forward, down to the table
  int contact_steps = 0;
  for (int step = 0; step < 3000; ++step) {
    arm.step(tau, step % 10 == 9);
    for (int k = 0; k < 6; ++k) d->ctrl[k] = tau[k];
    mj_step(m, d);
    contact_steps += d->ncon > 0 ? 1 : 0;
    for (int k = 0; k < 6; ++k) {
      ASSERT_EQ(arm.data()->qpos[k], d->qpos[k]) << "step " << step << " joint " << k;
      ASSERT_EQ(arm.data()->qvel[k], d->qvel[k]) << "step " << step << " joint " << k;
    }
    ASSERT_EQ(arm.data()->ncon, d->ncon) << "step " << step;
  }
  EXPECT_GT(contact_steps, 100);
  // A sensed step reports what plain MuJoCo's sensors report.
  for (int i = 0; i < m->nsensordata; ++i) EXPECT_EQ(arm.data()->sensordata[i], d->sensordata[i]);
  mj_deleteData(d);
}

}  // namespace
}  // namespace steady::sim
