#include "steady/sim/joint_controller.hpp"

#include <numbers>

namespace steady::sim {

JointGains JointGains::critically_damped(double bandwidth_hz) {
  const double w = 2.0 * std::numbers::pi * bandwidth_hz;
  JointGains g;
  g.kp = JointVector::Constant(w * w);
  g.kd = JointVector::Constant(2.0 * w);
  return g;
}

JointController::JointController(ArmDynamics& arm, const JointGains& gains,
                                 const JointVector& tau_max)
    : arm_(&arm), gains_(gains), tau_max_(tau_max) {}

JointCommand JointController::interpolate(const JointCommand& c, double elapsed) {
  JointCommand r;
  r.q = c.q + elapsed * c.qd + 0.5 * elapsed * elapsed * c.qdd;
  r.qd = c.qd + elapsed * c.qdd;
  r.qdd = c.qdd;
  return r;
}

JointTorques JointController::update(const JointCommand& ref, const JointVector& q,
                                     const JointVector& qd) {
  const JointVector qdd_star =
      ref.qdd + gains_.kp.cwiseProduct(ref.q - q) + gains_.kd.cwiseProduct(ref.qd - qd);
  JointTorques out;
  out.demand = arm_->inverse_dynamics(q, qd, qdd_star);
  out.tau = out.demand.cwiseMax(-tau_max_).cwiseMin(tau_max_);
  for (int k = 0; k < 6; ++k) out.saturated[k] = out.tau[k] != out.demand[k];
  return out;
}

}  // namespace steady::sim
