#pragma once
// Forward kinematics and the TCP Jacobian of the six-joint chain of an ArmDescription,
// written out for revolute joints: the IK calls them several times a cycle, where KDL's
// general solvers were a tenth of a run. ArmDynamics keeps KDL's as the reference of the
// tests.
//
// Link i's frame is X_{i−1,i} = (R_i = Rot(z_i, q_i), p_i); X_W6 = X_01 ⋯ X_56, the TCP at
// p_6T in link 6. With z_i^W = R_W,i z_i and o_i the origin of link i in W, column i of J is
//   [z_i^W × (p_WT − o_i); z_i^W]   (linear rows first, world frame, reference point T).

#include <Eigen/Core>
#include <array>

#include "steady/sim/arm_description.hpp"

namespace steady::sim {

class ChainKinematics {
 public:
  explicit ChainKinematics(const ArmDescription& description);

  /// (q) => X_WT. No allocation.
  void tcp_pose(const JointVector& q, Eigen::Vector3d& p_WT, Eigen::Matrix3d& R_WT) const noexcept;
  /// (q) => J. No allocation.
  Matrix6 jacobian(const JointVector& q) const noexcept;
  /// (q) => J and X_WT, which J passes through: the same bits as tcp_pose, without its
  /// second pass down the chain (the IK wants both at each of its iterates).
  Matrix6 jacobian(const JointVector& q, Eigen::Vector3d& p_WT,
                   Eigen::Matrix3d& R_WT) const noexcept;
  /// (q, q̇) => J̇ q̇, the TCP's twist rate at q̈ = 0 in J's representation. With ω_i the
  /// angular velocity of the link that carries axis i (Σ_{j<i} z_j q̇_j), ż_i = ω_i × z_i,
  /// ȯ_i the velocity of o_i and ṗ that of the TCP:
  ///   J̇ q̇ = Σ_i q̇_i [ż_i × (p_WT − o_i) + z_i × (ṗ − ȯ_i); ż_i].   No allocation.
  Vector6 jacobian_dot_qdot(const JointVector& q, const JointVector& qd) const noexcept;

 private:
  std::array<Eigen::Vector3d, kJoints> p_;  ///< joint positions in the parent link
  std::array<Eigen::Vector3d, kJoints> z_;  ///< unit joint axes
  Eigen::Vector3d p_6T_;
};

/// Rot(z, θ) for a unit axis z (Rodrigues).
Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& z, double theta) noexcept;

}  // namespace steady::sim
