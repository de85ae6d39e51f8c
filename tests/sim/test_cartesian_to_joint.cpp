// Cartesian command (p, v, a) to joint command: IK with damped least squares, J⁺ for the
// rates; singularities and bad input become statuses, never NaN.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/cartesian_to_joint.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class CartesianToJointTest : public ::testing::Test {
 protected:
  CartesianToJointTest() : arm_(rx60_controller_description()) {
    q0_ << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
    R_WR_ = arm_.tcp_pose(q0_).R_WT;
    x0_ = dofs_from_pose(arm_.tcp_pose(q0_), R_WR_);
  }

  ArmDynamics arm_;
  JointVector q0_;
  Eigen::Matrix3d R_WR_;
  Vector6 x0_;
};

TEST_F(CartesianToJointTest, FollowsAMovingCommand) {
  CartesianToJoint map(arm_, R_WR_, IkOptions{});
  map.reset(q0_);
  CartesianState c;
  c.p = x0_;
  c.v << 0.1, -0.05, 0.02, 0.1, -0.2, 0.3;
  c.a << 1.0, 0.5, -0.5, 1.0, 2.0, -1.0;
  JointCommand out;
  for (int k = 0; k < 300; ++k) {
    c.p += 0.001 * c.v;
    const IkReport r = map.map(c, out);
    ASSERT_EQ(r.status, IkStatus::Ok) << "cycle " << k;
    EXPECT_LT(r.residual, 1e-9);
    // The joint rates reproduce the Cartesian twist: J q̇ = [v; E ṙ].
    const Vector6 twist = arm_.jacobian(out.q) * out.qd;
    EXPECT_LT((twist - twist_from_dof_rates(c.p, c.v)).norm(), 1e-9);
    // And q̈ the spatial acceleration: J q̈ + J̇ q̇.
    const Vector6 acc = arm_.jacobian(out.q) * out.qdd + arm_.jacobian_dot_qdot(out.q, out.qd);
    EXPECT_LT((acc - spatial_acceleration_from_dofs(c.p, c.v, c.a)).norm(), 1e-8);
  }
}

TEST_F(CartesianToJointTest, NonFiniteCommandHoldsTheLastJointCommand) {
  CartesianToJoint map(arm_, R_WR_, IkOptions{});
  map.reset(q0_);
  CartesianState c;
  c.p = x0_;
  JointCommand out;
  ASSERT_EQ(map.map(c, out).status, IkStatus::Ok);
  c.p[2] = std::numeric_limits<double>::quiet_NaN();
  const IkReport r = map.map(c, out);
  EXPECT_EQ(r.status, IkStatus::NonFinite);
  EXPECT_TRUE(out.q.allFinite());
  EXPECT_LT((out.q - q0_).norm(), 1e-9);
  EXPECT_EQ(out.qd.norm(), 0.0);
}

TEST_F(CartesianToJointTest, UnreachableTargetIsReportedNotNaN) {
  CartesianToJoint map(arm_, R_WR_, IkOptions{});
  map.reset(q0_);
  CartesianState c;
  c.p = x0_;
  c.p[0] += 1.0;  // a metre beyond the reach
  JointCommand out;
  const IkReport r = map.map(c, out);
  EXPECT_TRUE(r.status == IkStatus::NotConverged || r.status == IkStatus::JointLimit ||
              r.status == IkStatus::Damped)
      << to_string(r.status);
  EXPECT_TRUE(out.q.allFinite() && out.qd.allFinite() && out.qdd.allFinite());
}

TEST_F(CartesianToJointTest, WristSingularityIsDampedAndFinite) {
  // q5 = 0 aligns the J4 and J6 axes: a wrist singularity.
  JointVector q = q0_;
  q[4] = 0.0;
  const Eigen::Matrix3d R = arm_.tcp_pose(q).R_WT;
  CartesianToJoint map(arm_, R, IkOptions{});
  map.reset(q);
  CartesianState c;
  c.p = dofs_from_pose(arm_.tcp_pose(q), R);
  c.v << 0.0, 0.0, 0.0, 0.2, 0.2, 0.0;  // asks for a rotation the wrist cannot give
  JointCommand out;
  const IkReport r = map.map(c, out);
  EXPECT_EQ(r.status, IkStatus::Damped);
  EXPECT_LT(r.sigma_min, IkOptions{}.sigma_threshold);
  EXPECT_GT(r.lambda, 0.0);
  EXPECT_TRUE(out.qd.allFinite());
  EXPECT_LT(out.qd.norm(), 100.0);  // damped: no blow-up
}

}  // namespace
}  // namespace steady::sim
