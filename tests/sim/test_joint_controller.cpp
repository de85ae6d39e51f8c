// The 10 kHz computed-torque joint controllers on the MuJoCo arm.

#include <gtest/gtest.h>

#include <numbers>

#include "sim_paths.hpp"
#include "steady/sim/joint_controller.hpp"
#include "steady/sim/mujoco_arm.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(JointController, InterpolationIsATaylorExpansion) {
  JointCommand c;
  c.q.setConstant(1.0);
  c.qd.setConstant(2.0);
  c.qdd.setConstant(4.0);
  const JointCommand r = JointController::interpolate(c, -0.5);
  // q − 2·0.5 + ½·4·0.25 = 0.5; q̇ − 4·0.5 = 0.
  EXPECT_DOUBLE_EQ(r.q[0], 0.5);
  EXPECT_DOUBLE_EQ(r.qd[0], 0.0);
  EXPECT_DOUBLE_EQ(r.qdd[0], 4.0);
}

TEST(JointController, TracksAStepWithTheModelMismatchAndSettles) {
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  JointVector q0;
  q0 << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  arm.reset(q0);
  ArmDynamics ctrl(rx60_controller_description());  // not the plant's numbers
  JointController jc(ctrl, JointGains::critically_damped(20.0), ctrl.description().limits.tau_max);
  JointCommand ref;
  ref.q = q0;
  ref.q[0] += 0.01;  // a 10 mrad step on J1
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {  // 0.5 s
    const JointTorques t = jc.update(ref, arm.q(), arm.qd());
    EXPECT_LE((t.tau.cwiseAbs() - ctrl.description().limits.tau_max).maxCoeff(), 0.0);
    arm.step(t.tau);
    if (i > 2500) worst = std::max(worst, (arm.q() - ref.q).cwiseAbs().maxCoeff());
  }
  // Critically damped at 20 Hz: settled well within 0.25 s; the gravity-model error leaves
  // a small offset (mismatch / Kp).
  EXPECT_LT(worst, 2e-4);
}

TEST(JointController, TorqueLimitsAreApplied) {
  ArmDynamics ctrl(rx60_controller_description());
  JointController jc(ctrl, JointGains::critically_damped(20.0), ctrl.description().limits.tau_max);
  JointCommand ref;
  JointVector q = JointVector::Zero();
  ref.q = q;
  ref.q[1] = 1.0;  // a full radian of error: far beyond what the torques give
  const JointTorques t = jc.update(ref, q, JointVector::Zero());
  EXPECT_TRUE(t.saturated[1]);
  EXPECT_DOUBLE_EQ(t.tau[1], ctrl.description().limits.tau_max[1]);
  EXPECT_GT(t.demand[1], t.tau[1]);
}

}  // namespace
}  // namespace steady::sim
