#include "steady/sim/cartesian_to_joint.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

namespace steady::sim {
namespace {

bool all_finite(const Vector6& v) { return v.allFinite(); }

// (X_target, X) => [p_target − p; rotation vector of R_target Rᵀ]
Vector6 pose_error(const Pose& target, const Pose& X) {
  Vector6 e;
  e.head<3>() = target.p_WT - X.p_WT;
  e.tail<3>() = rotation_vector(target.R_WT * X.R_WT.transpose());
  return e;
}

}  // namespace

const char* to_string(IkStatus status) noexcept {
  switch (status) {
    case IkStatus::Ok:
      return "ok";
    case IkStatus::Damped:
      return "singularity";
    case IkStatus::NotConverged:
      return "ik_not_converged";
    case IkStatus::JointLimit:
      return "joint_limit";
    case IkStatus::NonFinite:
      return "non_finite_command";
  }
  return "unknown";
}

CartesianToJoint::CartesianToJoint(ArmDynamics& arm, const Eigen::Matrix3d& R_WR,
                                   const IkOptions& options)
    : arm_(&arm), R_WR_(R_WR), options_(options) {}

void CartesianToJoint::reset(const JointVector& q) {
  last_.q = q;
  last_.qd.setZero();
  last_.qdd.setZero();
}

double CartesianToJoint::damping_for(double sigma_min) const {
  // Maciejewski–Klein: λ² = (1 − (σ/ε)²) λ_max² below the threshold ε, zero above.
  if (sigma_min >= options_.sigma_threshold) return 0.0;
  const double r = sigma_min / options_.sigma_threshold;
  return options_.lambda_max * std::sqrt(1.0 - r * r);
}

CartesianToJoint::Inverse CartesianToJoint::invert(const Matrix6& J) const {
  // σ_min = 1/‖J⁻¹‖₂ ≥ 1/‖J⁻¹‖_F. Far from singularities that bound alone shows σ_min above
  // the threshold (no damping, whatever its exact value), at the cost of one LU instead of a
  // Jacobi SVD (a third of the IK's time). 1 % of slack covers the inverse's rounding.
  Inverse out;
  out.J_inv = Eigen::PartialPivLU<Matrix6>(J).inverse();
  const double bound = 1.0 / out.J_inv.norm();
  if (std::isfinite(bound) && bound >= 1.01 * options_.sigma_threshold) {
    out.sigma_min = bound;
  } else {
    const Eigen::JacobiSVD<Matrix6> svd(J);
    out.sigma_min = svd.singularValues()(5);
  }
  return out;
}

Vector6 CartesianToJoint::solve_damped(const Matrix6& J, const Vector6& twist,
                                       double lambda) const {
  const Matrix6 A = J * J.transpose() + lambda * lambda * Matrix6::Identity();
  return J.transpose() * A.partialPivLu().solve(twist);
}

Vector6 CartesianToJoint::apply_pseudo_inverse(const Matrix6& J, const Inverse& inverse,
                                               double lambda, const Vector6& twist) const {
  // Undamped, J⁺ = Jᵀ (J Jᵀ)⁻¹ = J⁻¹ (σ_min ≥ the threshold: J is well conditioned), from
  // the LU that bounded σ_min; J⁻¹ alone also rounds less than the normal equations.
  if (lambda == 0.0) return inverse.J_inv * twist;
  return solve_damped(J, twist, lambda);
}

IkReport CartesianToJoint::map(const CartesianState& command, JointCommand& out) {
  IkReport report;
  if (!all_finite(command.p) || !all_finite(command.v) || !all_finite(command.a)) {
    report.status = IkStatus::NonFinite;
    last_.qd.setZero();
    last_.qdd.setZero();
    out = last_;
    return report;
  }
  const Pose target = pose_from_dofs(command.p, R_WR_);
  const JointLimits& lim = arm_->description().limits;

  // (x_cmd, q_last) => q_cmd: Newton steps with damped least squares; J and X_WT of each
  // iterate from one pass down the chain.
  JointVector q = last_.q;
  Pose X;
  Matrix6 J = arm_->jacobian(q, X);
  bool clamped = false;
  for (int it = 0; it < options_.max_iterations; ++it) {
    const Vector6 e = pose_error(target, X);
    report.residual = e.norm();
    if (report.residual < options_.tolerance) break;
    const Inverse inverse = invert(J);
    q += apply_pseudo_inverse(J, inverse, damping_for(inverse.sigma_min), e);
    const JointVector q_clamped = q.cwiseMax(lim.q_min).cwiseMin(lim.q_max);
    if (q_clamped != q) clamped = true;
    q = q_clamped;
    J = arm_->jacobian(q, X);
    report.iterations = it + 1;
  }
  report.residual = pose_error(target, X).norm();
  const Inverse inverse = invert(J);
  report.sigma_min = inverse.sigma_min;
  const double lambda = damping_for(report.sigma_min);
  report.lambda = lambda;

  // (ẋ_cmd, ẍ_cmd) => (q̇_cmd, q̈_cmd)
  const Vector6 twist = twist_from_dof_rates(command.p, command.v);
  const JointVector qd = apply_pseudo_inverse(J, inverse, lambda, twist);
  const Vector6 acc = spatial_acceleration_from_dofs(command.p, command.v, command.a);
  const JointVector qdd =
      apply_pseudo_inverse(J, inverse, lambda, acc - arm_->jacobian_dot_qdot(q, qd));

  if (!q.allFinite() || !qd.allFinite() || !qdd.allFinite()) {
    report.status = IkStatus::NonFinite;
    last_.qd.setZero();
    last_.qdd.setZero();
    out = last_;
    return report;
  }
  last_ = {q, qd, qdd};
  out = last_;
  if (clamped) {
    report.status = IkStatus::JointLimit;
  } else if (report.residual > options_.failure_tolerance) {
    report.status = IkStatus::NotConverged;
  } else if (lambda > 0.0) {
    report.status = IkStatus::Damped;
  }
  return report;
}

}  // namespace steady::sim
