#pragma once
// Controller-side kinematics and dynamics of the arm (orocos-KDL underneath, chain built in
// code from an ArmDescription): forward kinematics of the TCP, its Jacobian and J̇q̇, the
// inverse dynamics and the joint-space mass matrix.
//
// ArmDescription is the immutable model; ArmDynamics owns the solvers and their scratch
// (allocated once in the constructor), so its methods are not const.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/chain_kinematics.hpp"
#include "steady/sim/newton_euler.hpp"

namespace steady::sim {

/// Pose of the TCP T in the world W.
struct Pose {
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d R_WT{Eigen::Matrix3d::Identity()};
};

class ArmDynamics {
 public:
  explicit ArmDynamics(const ArmDescription& description);
  ~ArmDynamics();
  ArmDynamics(const ArmDynamics&) = delete;
  ArmDynamics& operator=(const ArmDynamics&) = delete;

  const ArmDescription& description() const noexcept { return description_; }

  /// (q) => X_WT
  Pose tcp_pose(const JointVector& q);
  /// (q) => X_WF, the flange (force/torque sensor frame).
  Pose flange_pose(const JointVector& q);
  /// (q) => J with [v_WT; ω_W] = J q̇ (linear rows first, world frame, reference point T).
  Matrix6 jacobian(const JointVector& q);
  /// (q) => J and X_WT together (one pass down the chain; X_WT bit for bit tcp_pose's).
  Matrix6 jacobian(const JointVector& q, Pose& X_WT);
  /// The same two by KDL's general solvers: the references of the tests.
  Pose tcp_pose_kdl(const JointVector& q);
  Matrix6 jacobian_kdl(const JointVector& q);
  /// (q, q̇) => J̇ q̇ in the same representation (ChainKinematics).
  Vector6 jacobian_dot_qdot(const JointVector& q, const JointVector& qd);
  /// The same by KDL's general solver: the reference of the tests.
  Vector6 jacobian_dot_qdot_kdl(const JointVector& q, const JointVector& qd);
  /// (q, q̇, q̈) => τ = M(q) q̈ + c(q, q̇) + g(q) + friction(q̇), armature included.
  /// By NewtonEuler (no allocation).
  JointVector inverse_dynamics(const JointVector& q, const JointVector& qd, const JointVector& qdd);
  /// The same by KDL's general solver: the reference of the tests.
  JointVector inverse_dynamics_kdl(const JointVector& q, const JointVector& qd,
                                   const JointVector& qdd);
  /// (q) => M(q), armature included.
  Matrix6 mass_matrix(const JointVector& q);
  /// (q) => g(q)
  JointVector gravity(const JointVector& q);

 private:
  struct Solvers;
  ArmDescription description_;
  ChainKinematics kinematics_;
  NewtonEuler newton_euler_;
  std::unique_ptr<Solvers> solvers_;
};

}  // namespace steady::sim
