#include "steady/control/submodule.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "steady/control/detectors/detector.hpp"

namespace steady::control {

void Submodule::configure(const SubmoduleSetup& setup) {
  if (setup.dofs == 0 || setup.dofs > kMaxDofs) {
    throw std::invalid_argument(std::string(name()) + ": DOF count " + std::to_string(setup.dofs) +
                                " is not in 1.." + std::to_string(kMaxDofs));
  }
  if (!(setup.cycle_time > 0.0) || !std::isfinite(setup.cycle_time)) {
    throw_invalid_value(name(), "cycle time", setup.cycle_time);
  }
  if (setup.limits.size() < setup.dofs) {
    throw std::invalid_argument(std::string(name()) + ": " + std::to_string(setup.limits.size()) +
                                " limits given for " + std::to_string(setup.dofs) + " DOFs");
  }
  for (std::size_t k = 0; k < setup.dofs; ++k) {
    const MotionLimits& l = setup.limits[k];
    if (!(l.v_max > 0.0) || !std::isfinite(l.v_max)) throw_invalid(name(), "v_max", k, l.v_max);
    if (!(l.a_max > 0.0) || !std::isfinite(l.a_max)) throw_invalid(name(), "a_max", k, l.a_max);
    if (!(l.j_max > 0.0) || !std::isfinite(l.j_max)) throw_invalid(name(), "j_max", k, l.j_max);
    if (!(l.v_lower() < 0.0) || !std::isfinite(l.v_lower())) {
      throw_invalid(name(), "v_min (negative)", k, l.v_lower());
    }
    if (!(l.a_lower() < 0.0) || !std::isfinite(l.a_lower())) {
      throw_invalid(name(), "a_min (negative)", k, l.a_lower());
    }
    if (std::isnan(l.p_min) || l.p_min == HUGE_VAL) throw_invalid(name(), "p_min", k, l.p_min);
    if (std::isnan(l.p_max) || l.p_max == -HUGE_VAL) throw_invalid(name(), "p_max", k, l.p_max);
    if (!(l.p_min <= l.p_max)) throw_invalid(name(), "p_max (below p_min)", k, l.p_max);
  }
  on_configure(setup);
  dofs_ = setup.dofs;
  cycle_time_ = setup.cycle_time;
  for (std::size_t k = 0; k < setup.dofs; ++k) {
    configured_limits_[k] = setup.limits[k];
    limits_[k] = setup.limits[k];
  }
  finished_.clear();
}

void Submodule::activate(DofSet dofs, std::span<const otg::State> commanded,
                         const Signals& signals) noexcept {
  finished_ -= dofs;
  on_activate(dofs, commanded, signals);
}

SubmoduleStatus Submodule::update(const SubmoduleContext& context, DofSet owned,
                                  std::span<otg::State> command) noexcept {
  failed_.clear();
  return on_update(context, owned, command);
}

void Submodule::set_setpoint(std::size_t dof, const Setpoint& setpoint) noexcept {
  setpoints_[dof] = setpoint;
}

void Submodule::restore_limits(DofSet dofs) noexcept {
  for (std::size_t k : dofs) limits_[k] = configured_limits_[k];
}

}  // namespace steady::control
