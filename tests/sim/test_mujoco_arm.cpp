// The plant wrapper: loading, reset, stepping, readout.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim_paths.hpp"
#include "steady/sim/mujoco_arm.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

JointVector working_pose() {
  JointVector q;
  q << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  return q;
}

TEST(MujocoArm, LoadsAtTenKilohertz) {
  const MujocoArmModel model(test::model_path());
  EXPECT_DOUBLE_EQ(model.timestep(), 1e-4);
}

TEST(MujocoArm, MissingFileIsAnError) {
  try {
    const MujocoArmModel model("/nonexistent/rx60.xml");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rx60.xml"), std::string::npos);
  }
}

TEST(MujocoArm, WorkingPoseReadout) {
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  arm.reset(working_pose());
  const PlantReadout r = arm.readout();
  // The probe points down: TCP x = 0.29 sin30 + 0.31 sin120 = 0.41347, y = the 49 mm
  // offset, z = 0.341 + 0.29 cos30 + 0.31 cos120 − 0.065 − 0.13 = 0.24215.
  EXPECT_NEAR(r.p_WT.x(), 0.29 * 0.5 + 0.31 * std::sqrt(3.0) / 2.0, 1e-9);
  EXPECT_NEAR(r.p_WT.y(), 0.049, 1e-12);
  EXPECT_NEAR(r.p_WT.z(), 0.341 + 0.29 * std::sqrt(3.0) / 2.0 - 0.155 - 0.195, 1e-9);
  // The rangefinder, 0.08 m behind the tip, sees the table top (z = 0.2) 0.122 m away.
  EXPECT_NEAR(r.range, r.p_WT.z() + 0.08 - 0.2, 1e-9);
  // Held at rest: the sensor carries the 2.5 kg tool, 24.525 N along its z axis (which
  // points down here, so the flange pulls the tool towards -z_S).
  EXPECT_NEAR(r.force_S.z(), -2.5 * 9.81, 1e-9);
  EXPECT_EQ(r.contacts, 0);
}

TEST(MujocoArm, GravityTorquesHoldThePose) {
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  arm.reset(working_pose());
  const mjData* d = arm.data();
  JointVector bias;
  for (int j = 0; j < 6; ++j) bias[j] = d->qfrc_bias[j];
  for (int i = 0; i < 1000; ++i) arm.step(bias);
  EXPECT_LT((arm.q() - working_pose()).norm(), 1e-9);
  EXPECT_NEAR(arm.time(), 0.1, 1e-12);
}

// rx60.xml sizes MuJoCo's constraint buffers (njmax, nconmax) far below the defaults. A limp
// arm collapsing onto the table and the floor (links, tool and tip in contact at once, joints
// at their limits) must stay well inside them: no "constraint/contact buffer full" warning,
// and at most half of each buffer used.
TEST(MujocoArm, ConstraintBuffersHoldALimpArmOnTheTable) {
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  arm.reset(working_pose());
  for (int i = 0; i < 20000; ++i) arm.step(JointVector::Zero());  // 2 s
  const mjModel* m = model.get();
  const mjData* d = arm.data();
  EXPECT_EQ(d->warning[mjWARN_CNSTRFULL].number, 0);
  EXPECT_EQ(d->warning[mjWARN_CONTACTFULL].number, 0);
  EXPECT_EQ(d->warning[mjWARN_BADQACC].number, 0);
  EXPECT_GT(d->maxuse_con, 0) << "the arm should have hit something";
  EXPECT_LE(2 * d->maxuse_efc, m->njmax) << "rows used " << d->maxuse_efc;
  EXPECT_LE(2 * d->maxuse_con, m->nconmax) << "contacts used " << d->maxuse_con;
}

}  // namespace
}  // namespace steady::sim
