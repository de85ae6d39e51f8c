// The controller-side description against the published data and the simulator's model.

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>

#include "sim_paths.hpp"
#include "steady/sim/arm_description.hpp"
#include "steady/sim/mujoco_arm.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(ArmDescription, PublishedGeometryRangesAndSpeeds) {
  const ArmDescription d = rx60_controller_description();
  // Base to J2 341 mm; J2 to J3 290 mm with the 49 mm lateral offset; J3 to the wrist
  // centre 0.17 + 0.14 = 310 mm; wrist centre to flange 0.045 + 0.020 = 65 mm.
  EXPECT_DOUBLE_EQ(d.joint_position[1].z(), 0.341);
  EXPECT_DOUBLE_EQ(d.joint_position[2].z(), 0.290);
  EXPECT_DOUBLE_EQ(d.joint_position[2].y(), 0.049);
  EXPECT_DOUBLE_EQ(d.joint_position[3].z() + d.joint_position[4].z(), 0.310);
  EXPECT_NEAR(d.joint_position[5].z() + d.p_6F.z(), 0.065, 1e-15);
  const double range_max[] = {160, 127.5, 134.5, 270, 120.5, 270};
  const double range_min[] = {-160, -127.5, -134.5, -270, -109.5, -270};
  const double speed[] = {287, 287, 319, 410, 320, 700};
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(d.limits.q_max[j], range_max[j] * kDeg, 1e-12) << "joint " << j + 1;
    EXPECT_NEAR(d.limits.q_min[j], range_min[j] * kDeg, 1e-12) << "joint " << j + 1;
    EXPECT_NEAR(d.limits.qd_max[j], speed[j] * kDeg, 1e-12) << "joint " << j + 1;
  }
}

TEST(ArmDescription, SimulatorMassesSumToTheArmWeightPlusPayload) {
  const MujocoArmModel model(test::model_path());
  double total = 0.0;
  for (int b = 0; b < model.get()->nbody; ++b) total += model.get()->body_mass[b];
  // 44.0 kg of arm (the published weight) + the 2.5 kg payload tool.
  EXPECT_NEAR(total, 46.5, 1e-12);
}

TEST(ArmDescription, BothModelsShareTheGeometryButNotTheInertias) {
  const MujocoArmModel model(test::model_path());
  const ArmDescription plant = describe_mujoco_arm(model.get());
  const ArmDescription ctrl = rx60_controller_description();
  for (std::size_t k = 0; k < kJoints; ++k) {
    EXPECT_LT((plant.joint_position[k] - ctrl.joint_position[k]).norm(), 1e-12) << k;
    EXPECT_LT((plant.joint_axis[k] - ctrl.joint_axis[k]).norm(), 1e-12) << k;
    EXPECT_NEAR(plant.limits.q_min[static_cast<Eigen::Index>(k)],
                ctrl.limits.q_min[static_cast<Eigen::Index>(k)], 1e-9);
    EXPECT_NEAR(plant.limits.q_max[static_cast<Eigen::Index>(k)],
                ctrl.limits.q_max[static_cast<Eigen::Index>(k)], 1e-9);
    EXPECT_EQ(plant.limits.tau_max[static_cast<Eigen::Index>(k)],
              ctrl.limits.tau_max[static_cast<Eigen::Index>(k)]);
  }
  EXPECT_LT((plant.p_6T - ctrl.p_6T).norm(), 1e-12);
  // The mismatch is deliberate: a few percent on the moving links, 0.1 kg on the tool.
  bool differs = false;
  for (std::size_t k = 1; k < kJoints; ++k) {
    const double rel = std::abs(plant.links[k].mass - ctrl.links[k].mass) / plant.links[k].mass;
    EXPECT_LT(rel, 0.1) << "link " << k + 1;
    differs = differs || rel > 0.01;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(plant.tool.mass - ctrl.tool.mass, 0.1, 1e-12);
}

TEST(ArmDescription, MissingPartsAreNamed) {
  EXPECT_THROW(describe_mujoco_arm(nullptr), std::invalid_argument);
}

}  // namespace
}  // namespace steady::sim
