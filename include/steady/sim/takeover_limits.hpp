#pragma once
// a_max at the takeover instant, from the forward dynamics and the torque limits (eqn (11) of
// Kröger & Wahl, read as follows). At the state (q, q̇) the joint torques and the Cartesian
// DOF accelerations ẍ are related by
//
//   τ = W ẍ + c,   W = M J⁻¹ T,   c = M J⁻¹ (Ṫ ẋ − J̇ q̇) + c(q, q̇) + g(q) + friction,
//
// with T = diag(I, E(r)) mapping DOF rates to the twist. The backup OTG may command any ẍ in
// the box |ẍ_k| <= s · a_nominal_k when, for every joint i,
//
//   |c_i| + s Σ_k |W_ik| a_nominal_k  <=  η τ_max,i
//
// so s = min_i (η τ_max,i − |c_i|) / Σ_k |W_ik| a_nominal_k, clamped to [s_min, 1]. η < 1
// leaves torque to the joint feedback. J⁻¹ is the damped inverse near singularities.

#include <cstddef>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/arm_dynamics.hpp"

namespace steady::sim {

struct TakeoverLimitOptions {
  Vector6 a_nominal{Vector6::Constant(1.0)};  ///< the OTG's configured a_max per DOF
  double torque_margin{0.7};                  ///< η
  double min_scale{0.05};                     ///< s_min: never plan with less than this
  double lambda{0.01};                        ///< damping of J⁻¹
};

struct TakeoverLimits {
  Vector6 a_max{Vector6::Zero()};  ///< the box the backup OTG may use
  double scale{0.0};               ///< s
  std::size_t limiting_joint{0};   ///< the i of the minimum
};

/// (q, q̇, x, ẋ) => a_max per Cartesian DOF.
TakeoverLimits takeover_acceleration_limits(ArmDynamics& arm, const JointVector& q,
                                            const JointVector& qd, const Vector6& x,
                                            const Vector6& xd, const TakeoverLimitOptions& options);

}  // namespace steady::sim
