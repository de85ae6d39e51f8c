// eqn (11): the box of Cartesian accelerations the torque limits allow at a state.

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/cartesian.hpp"
#include "steady/sim/takeover_limits.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// τ needed for the DOF acceleration xdd at (q, q̇) with the DOF state (x, ẋ), from the
// same model: τ = M q̈ + h with q̈ = J⁻¹ ([v̇; ω̇] − J̇ q̇).
JointVector torque_for(ArmDynamics& arm, const JointVector& q, const JointVector& qd,
                       const Vector6& x, const Vector6& xd, const Vector6& xdd) {
  const Vector6 acc = spatial_acceleration_from_dofs(x, xd, xdd);
  const JointVector qdd = arm.jacobian(q).partialPivLu().solve(acc - arm.jacobian_dot_qdot(q, qd));
  return arm.inverse_dynamics(q, qd, qdd);
}

TEST(TakeoverLimits, EveryCornerOfTheBoxIsWithinTheTorqueMargin) {
  ArmDynamics arm(rx60_controller_description());
  JointVector q;
  q << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  const Eigen::Matrix3d R_WR = arm.tcp_pose(q).R_WT;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector qt = q, qd;
    for (int j = 0; j < 6; ++j) {
      qt[j] += 0.3 * u(rng);
      qd[j] = 0.5 * u(rng);
    }
    const Vector6 x = dofs_from_pose(arm.tcp_pose(qt), R_WR);
    const Vector6 xd = dof_rates_from_twist(x, arm.jacobian(qt) * qd);
    TakeoverLimitOptions o;
    o.a_nominal << 15, 15, 15, 10, 10, 10;
    o.torque_margin = 0.7;
    o.lambda = 0.0;  // exact inverse far from singularities
    const TakeoverLimits lim = takeover_acceleration_limits(arm, qt, qd, x, xd, o);
    ASSERT_GT(lim.scale, 0.0);
    ASSERT_LE(lim.scale, 1.0);
    const JointVector& tau_max = arm.description().limits.tau_max;
    double tightest = 0.0;
    for (int corner = 0; corner < 64; ++corner) {
      Vector6 xdd;
      for (int k = 0; k < 6; ++k) xdd[k] = ((corner >> k) & 1 ? 1.0 : -1.0) * lim.a_max[k];
      const JointVector tau = torque_for(arm, qt, qd, x, xd, xdd);
      const JointVector ratio = tau.cwiseAbs().cwiseQuotient(tau_max);
      EXPECT_LE(ratio.maxCoeff(), 0.7 + 1e-9) << "trial " << trial << " corner " << corner;
      tightest = std::max(tightest, ratio.maxCoeff());
    }
    // When the scale binds (s < 1), some corner uses the whole margin of the limiting joint.
    if (lim.scale < 1.0) {
      EXPECT_NEAR(tightest, 0.7, 1e-6);
    }
  }
}

TEST(TakeoverLimits, ScaleIsClampedAndNeverZero) {
  ArmDynamics arm(rx60_controller_description());
  JointVector q;
  q << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  const Vector6 x = Vector6::Zero();
  TakeoverLimitOptions o;
  o.a_nominal = Vector6::Constant(1e-3);  // tiny: the torques allow all of it
  EXPECT_DOUBLE_EQ(takeover_acceleration_limits(arm, q, JointVector::Zero(), x, x, o).scale, 1.0);
  o.a_nominal = Vector6::Constant(1e6);  // huge: scaled down, but never below min_scale
  const TakeoverLimits l = takeover_acceleration_limits(arm, q, JointVector::Zero(), x, x, o);
  EXPECT_GE(l.scale, o.min_scale);
  EXPECT_LT(l.scale, 1.0);
}

}  // namespace
}  // namespace steady::sim
