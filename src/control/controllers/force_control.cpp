#include "steady/control/controllers/force_control.hpp"

#include <cmath>

#include "steady/control/detectors/detector.hpp"
#include "steady/control/tracking.hpp"

namespace steady::control {

void ForceControl::on_configure(const SubmoduleSetup& setup) {
  for (std::size_t k = 0; k < setup.dofs; ++k) {
    if (!(config_.gain[k] >= 0.0) || !std::isfinite(config_.gain[k])) {
      throw_invalid(name(), "gain", k, config_.gain[k]);
    }
    if (!(config_.damping[k] >= 0.0) || !std::isfinite(config_.damping[k])) {
      throw_invalid(name(), "damping", k, config_.damping[k]);
    }
  }
}

// (force reading, force set-point, last command) => admittance => (command)
SubmoduleStatus ForceControl::on_update(const SubmoduleContext& context, DofSet owned,
                                        std::span<otg::State> command) noexcept {
  SubmoduleStatus status = SubmoduleStatus::Working;
  for (std::size_t k : owned) {
    const double force = context.signals.value(Channel::Force, k);
    if (!std::isfinite(force)) {
      // No valid reading: stop, and let the supervisor hand the DOF to a backup.
      command[k] = step_toward_velocity(command[k], 0.0, limits(k), context.dt);
      mark_failed(k);
      status = SubmoduleStatus::Error;
      continue;
    }
    const double force_error = setpoint(k).value - force;
    const double a_des = config_.gain[k] * force_error - config_.damping[k] * command[k].v;
    command[k] = step_toward_acceleration(command[k], a_des, limits(k), context.dt);
  }
  return status;
}

}  // namespace steady::control
