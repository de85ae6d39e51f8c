// The six Cartesian DOFs: angles, their rates and the spatial acceleration.

#include <gtest/gtest.h>

#include <random>

#include "steady/sim/cartesian.hpp"

namespace steady::sim {
namespace {

Eigen::Vector3d random_angles(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.2, 1.2);  // |ry| < 90°
  return {u(rng), u(rng), u(rng)};
}

TEST(Cartesian, AnglesRoundTrip) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d r = random_angles(rng);
    EXPECT_LT((angles_from_rotation(rotation_from_angles(r)) - r).norm(), 1e-12);
  }
}

TEST(Cartesian, PoseRoundTripAboutAReferenceOrientation) {
  std::mt19937_64 rng(2);
  const Eigen::Matrix3d R_WR = rotation_from_angles({3.0, 0.2, -0.4});  // tool pointing down
  for (int i = 0; i < 100; ++i) {
    Vector6 x;
    x << 0.4, -0.1, 0.3, random_angles(rng);
    const Vector6 back = dofs_from_pose(pose_from_dofs(x, R_WR), R_WR);
    EXPECT_LT((back - x).norm(), 1e-12);
  }
  // The reference itself is the zero of the rotation DOFs.
  Pose X;
  X.R_WT = R_WR;
  EXPECT_LT(dofs_from_pose(X, R_WR).tail<3>().norm(), 1e-15);
}

TEST(Cartesian, AngularVelocityMapMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector3d r = random_angles(rng);
    const Eigen::Vector3d rd = random_angles(rng);
    // ω from Ṙ Rᵀ with a central difference, error O(h²).
    const double h = 1e-6;
    const Eigen::Matrix3d Rd =
        (rotation_from_angles(r + h * rd) - rotation_from_angles(r - h * rd)) / (2 * h);
    const Eigen::Matrix3d W = Rd * rotation_from_angles(r).transpose();
    const Eigen::Vector3d w(W(2, 1), W(0, 2), W(1, 0));
    EXPECT_LT((angular_velocity_map(r) * rd - w).norm(), 1e-8);
    // Ė ṙ: d/dt (E ṙ) at constant ṙ.
    const Eigen::Vector3d dE =
        (angular_velocity_map(r + h * rd) - angular_velocity_map(r - h * rd)) / (2 * h) * rd;
    EXPECT_LT((angular_velocity_map_dot_times(r, rd) - dE).norm(), 1e-8);
  }
}

TEST(Cartesian, TwistAndRatesAreInverse) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 50; ++i) {
    Vector6 x, xd;
    x << 0.1, 0.2, 0.3, random_angles(rng);
    xd << 0.5, -0.2, 0.1, random_angles(rng);
    EXPECT_LT((dof_rates_from_twist(x, twist_from_dof_rates(x, xd)) - xd).norm(), 1e-12);
  }
}

TEST(Cartesian, RotationVectorIsAxisTimesAngle) {
  const Eigen::Vector3d w(0.3, -0.2, 0.5);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  EXPECT_LT((rotation_vector(R) - w).norm(), 1e-12);
  EXPECT_LT(rotation_vector(Eigen::Matrix3d::Identity()).norm(), 1e-15);
}

}  // namespace
}  // namespace steady::sim
