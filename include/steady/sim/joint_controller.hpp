#pragma once
// The 10 kHz joint controllers: computed torque on the controller-side model, with the
// actuator torque limits. With an exact model the tracking error obeys
// ë + Kd ė + Kp e = 0, Lyapunov-stable for Kp, Kd > 0; with the model mismatch they remain
// stable for the gains used here (critically damped, 20 Hz).
//
//   (q_ref, q̇_ref, q̈_ref, q, q̇) => τ = clamp(ID(q, q̇, q̈_ref + Kp e + Kd ė), ±τ_max)

#include <Eigen/Core>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/cartesian_to_joint.hpp"

namespace steady::sim {

struct JointGains {
  JointVector kp;  ///< [1/s²]
  JointVector kd;  ///< [1/s]
  /// Critically damped gains of the given bandwidth (Hz) on every joint.
  static JointGains critically_damped(double bandwidth_hz);
};

/// Torque of one 10 kHz step, and which joints hit their limit.
struct JointTorques {
  JointVector tau{JointVector::Zero()};     ///< applied, within ±τ_max
  JointVector demand{JointVector::Zero()};  ///< before the limit
  Eigen::Matrix<bool, 6, 1> saturated{Eigen::Matrix<bool, 6, 1>::Constant(false)};
};

class JointController {
 public:
  JointController(ArmDynamics& arm, const JointGains& gains, const JointVector& tau_max);

  /// The 1 kHz command extrapolated to `elapsed` seconds after it was given (constant q̈).
  static JointCommand interpolate(const JointCommand& command, double elapsed);

  /// One 10 kHz step.
  JointTorques update(const JointCommand& reference, const JointVector& q, const JointVector& qd);

  const JointVector& tau_max() const noexcept { return tau_max_; }

 private:
  ArmDynamics* arm_;
  JointGains gains_;
  JointVector tau_max_;
};

}  // namespace steady::sim
