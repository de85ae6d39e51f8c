#pragma once
// The 1 kHz map from the supervisor's Cartesian command (p, v, a) to the joint command
// (q, q̇, q̈) the 10 kHz joint controllers follow:
//
//   (x_cmd) => IK, damped least squares, warm-started at the last q_cmd => q_cmd
//   (ẋ_cmd) => q̇_cmd = J⁺_λ [v; ω]
//   (ẍ_cmd) => q̈_cmd = J⁺_λ ([v̇; ω̇] − J̇ q̇_cmd)
//
// with J⁺_λ = Jᵀ (J Jᵀ + λ² I)⁻¹ and λ growing from 0 as the smallest singular value of J
// falls below a threshold. Failures never produce NaN: the last finite command is held and
// the report says why.

#include <Eigen/Core>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/cartesian.hpp"

namespace steady::sim {

/// What the joint controllers follow.
struct JointCommand {
  JointVector q{JointVector::Zero()};
  JointVector qd{JointVector::Zero()};
  JointVector qdd{JointVector::Zero()};
};

enum class IkStatus {
  Ok,            ///< converged, far from singularities
  Damped,        ///< converged or close, with damping (near a singularity)
  NotConverged,  ///< residual above the failure tolerance after the iterations
  JointLimit,    ///< the solution had to be clamped to a joint range
  NonFinite,     ///< the Cartesian command held NaN or Inf; the last command is held
};

const char* to_string(IkStatus status) noexcept;

struct IkOptions {
  int max_iterations{6};
  double tolerance{1e-10};         ///< stop iterating below this residual [m, rad]
  double failure_tolerance{1e-4};  ///< report NotConverged above this residual [m, rad]
  double sigma_threshold{0.03};    ///< damping starts below this singular value
  double lambda_max{0.06};         ///< damping at a singularity
};

struct IkReport {
  IkStatus status{IkStatus::Ok};
  double residual{0.0};  ///< |pose error| after the iterations
  /// The smallest singular value of J at the solution when it is below sigma_threshold
  /// (damped); above, a lower bound of it that is itself above the threshold.
  double sigma_min{0.0};
  double lambda{0.0};  ///< damping used
  int iterations{0};
};

class CartesianToJoint {
 public:
  CartesianToJoint(ArmDynamics& arm, const Eigen::Matrix3d& R_WR, const IkOptions& options);

  /// Seeds the iteration and the held command (activate from the measured joints).
  void reset(const JointVector& q);
  /// One 1 kHz cycle.
  IkReport map(const CartesianState& command, JointCommand& out);

  const Eigen::Matrix3d& reference_orientation() const noexcept { return R_WR_; }

 private:
  /// J⁻¹ and σ_min of J, or a lower bound of σ_min when that bound already rules out
  /// damping.
  struct Inverse {
    Matrix6 J_inv;
    double sigma_min{0.0};
  };
  // (J) => J⁻¹ (one LU), σ_min
  Inverse invert(const Matrix6& J) const;
  // (J, λ, twist) => J⁺_λ twist: J⁻¹ twist undamped, else by the damped normal equations.
  Vector6 apply_pseudo_inverse(const Matrix6& J, const Inverse& inverse, double lambda,
                               const Vector6& twist) const;
  Vector6 solve_damped(const Matrix6& J, const Vector6& twist, double lambda) const;
  double damping_for(double sigma_min) const;

  ArmDynamics* arm_;
  Eigen::Matrix3d R_WR_;
  IkOptions options_;
  JointCommand last_;
};

}  // namespace steady::sim
