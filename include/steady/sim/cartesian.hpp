#pragma once
// The six Cartesian DOFs the supervisor drives: x, y, z of the TCP in the world W, and three
// rotation angles (rx, ry, rz) relative to a reference orientation R_WR:
//
//   R_WT = Rz(rz) · Ry(ry) · Rx(rx) · R_WR        (rotations about the world axes)
//
// so that all six are zero-centred scalars without wrap-around near the working orientation.
// Their rates map to the angular velocity by ω_W = E(r) · ṙ.

#include <Eigen/Core>
#include <array>
#include <string_view>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/arm_dynamics.hpp"

namespace steady::sim {

/// DOF names in log and scenario order.
inline constexpr std::array<std::string_view, kCartesianDofs> kCartesianDofNames = {
    "x", "y", "z", "rx", "ry", "rz"};

/// Command or measurement of the six Cartesian DOFs: position, velocity, acceleration.
struct CartesianState {
  Vector6 p{Vector6::Zero()};
  Vector6 v{Vector6::Zero()};
  Vector6 a{Vector6::Zero()};
};

/// Rz(r2) · Ry(r1) · Rx(r0).
Eigen::Matrix3d rotation_from_angles(const Eigen::Vector3d& r);
/// Inverse of rotation_from_angles for |ry| < 90°.
Eigen::Vector3d angles_from_rotation(const Eigen::Matrix3d& R);
/// E(r): ω = E(r) ṙ. Columns Rz Ry e_x, Rz e_y, e_z.
Eigen::Matrix3d angular_velocity_map(const Eigen::Vector3d& r);
/// Ė(r, ṙ) ṙ, the part of ω̇ that does not come from r̈.
Eigen::Vector3d angular_velocity_map_dot_times(const Eigen::Vector3d& r, const Eigen::Vector3d& rd);

/// The six DOFs of a TCP pose.
Vector6 dofs_from_pose(const Pose& X_WT, const Eigen::Matrix3d& R_WR);
/// The TCP pose of six DOFs.
Pose pose_from_dofs(const Vector6& x, const Eigen::Matrix3d& R_WR);
/// Twist [v; ω] from DOF rates.
Vector6 twist_from_dof_rates(const Vector6& x, const Vector6& xd);
/// DOF rates from a twist [v; ω].
Vector6 dof_rates_from_twist(const Vector6& x, const Vector6& twist);
/// Spatial acceleration [v̇; ω̇] from DOF position, rate and acceleration.
Vector6 spatial_acceleration_from_dofs(const Vector6& x, const Vector6& xd, const Vector6& xdd);
/// Rotation vector (axis · angle) of R, |angle| <= π.
Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R);

}  // namespace steady::sim
