#include "steady/sim/takeover_limits.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>

#include "steady/sim/cartesian.hpp"

namespace steady::sim {

TakeoverLimits takeover_acceleration_limits(ArmDynamics& arm, const JointVector& q,
                                            const JointVector& qd, const Vector6& x,
                                            const Vector6& xd,
                                            const TakeoverLimitOptions& options) {
  const Matrix6 J = arm.jacobian(q);
  const Matrix6 M = arm.mass_matrix(q);
  // Damped inverse J⁻¹ ≈ Jᵀ (J Jᵀ + λ² I)⁻¹.
  const Matrix6 J_inv =
      J.transpose() *
      (J * J.transpose() + options.lambda * options.lambda * Matrix6::Identity()).inverse();
  Matrix6 T = Matrix6::Identity();
  T.bottomRightCorner<3, 3>() = angular_velocity_map(x.tail<3>());
  Vector6 Tdot_xd = Vector6::Zero();
  Tdot_xd.tail<3>() = angular_velocity_map_dot_times(x.tail<3>(), xd.tail<3>());

  const Matrix6 W = M * J_inv * T;
  const JointVector bias = arm.inverse_dynamics(q, qd, JointVector::Zero());
  const JointVector c = M * J_inv * (Tdot_xd - arm.jacobian_dot_qdot(q, qd)) + bias;

  const JointVector& tau_max = arm.description().limits.tau_max;
  TakeoverLimits out;
  out.scale = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < kJoints; ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const double demand = W.row(r).cwiseAbs().dot(options.a_nominal);
    const double room = options.torque_margin * tau_max[r] - std::abs(c[r]);
    const double s = demand > 0.0 ? room / demand : std::numeric_limits<double>::infinity();
    if (s < out.scale) {
      out.scale = s;
      out.limiting_joint = i;
    }
  }
  out.scale = std::clamp(out.scale, options.min_scale, 1.0);
  out.a_max = out.scale * options.a_nominal;
  return out;
}

}  // namespace steady::sim
