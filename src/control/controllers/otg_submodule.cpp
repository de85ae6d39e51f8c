#include "steady/control/controllers/otg_submodule.hpp"

#include "steady/control/tracking.hpp"

namespace steady::control {

void OtgSubmodule::on_configure(const SubmoduleSetup& setup) {
  const std::size_t n = setup.dofs;
  generator_.emplace(n, setup.cycle_time);
  input_.emplace(n);
  output_.emplace(n);
  input_->set_interface(interface_);
  input_->synchronization = synchronization_;
  // The lower and position bounds are always given (sized here, once): an unset lower
  // bound is the mirrored upper one, an unset position bound infinite (none).
  input_->min_velocity = input_->max_velocity;
  input_->min_acceleration = input_->max_acceleration;
  input_->min_position = input_->max_velocity;
  input_->max_position = input_->max_velocity;
  for (std::size_t k = 0; k < n; ++k) {
    write_limits(k, setup.limits[k]);
    input_->enabled[k] = false;
  }
  last_result_ = otg::Result::Working;
}

const otg::ErrorInfo& OtgSubmodule::last_error() const noexcept {
  static const otg::ErrorInfo none{};
  return generator_ ? generator_->error() : none;
}

double OtgSubmodule::duration() const noexcept { return output_ ? output_->duration() : 0.0; }

double OtgSubmodule::time() const noexcept { return output_ ? output_->time : 0.0; }

// Owned DOFs start from the last command; the others are disabled and held at zero so that
// they never count as a change of the input.
void OtgSubmodule::load_input(DofSet owned, std::span<const otg::State> command,
                              double dt) noexcept {
  Input& in = *input_;
  const bool velocity = interface_ == otg::Interface::Velocity;
  for (std::size_t k = 0; k < dofs(); ++k) {
    const bool mine = owned.contains(k);
    const otg::State s = mine ? command[k] : otg::State{};
    const Setpoint target = mine ? setpoint(k) : Setpoint{};
    in.enabled[k] = mine;
    in.current_position[k] = s.p;
    in.current_velocity[k] = s.v;
    in.current_acceleration[k] = s.a;
    in.target_position[k] = velocity ? 0.0 : target.value;
    in.target_velocity[k] = target.velocity;
    in.target_acceleration[k] = velocity ? 0.0 : target.acceleration;
    write_limits(k, limits(k));
  }
  generator_->set_cycle_time(dt);
}

// The OTG's bounds of DOF k: upper, lower (mirrored when unset) and position (the
// workspace: the velocity interface stops before it, the position interface stays inside).
void OtgSubmodule::write_limits(std::size_t k, const MotionLimits& limits) noexcept {
  Input& in = *input_;
  const otg::Limits l = limits.to_otg();
  in.max_velocity[k] = l.v_max;
  (*in.min_velocity)[k] = l.v_min;
  in.max_acceleration[k] = l.a_max;
  (*in.min_acceleration)[k] = l.a_min;
  in.max_jerk[k] = l.j_max;
  (*in.min_position)[k] = l.p_min;
  (*in.max_position)[k] = l.p_max;
}

// (last command, set-points, limits) => Generator::update => (command, finished)
SubmoduleStatus OtgSubmodule::on_update(const SubmoduleContext& context, DofSet owned,
                                        std::span<otg::State> command) noexcept {
  load_input(owned, command, context.dt);
  last_result_ = generator_->update(*input_, *output_);
  if (otg::is_error(last_result_)) {
    // No valid trajectory: a jerk-limited stop keeps the command continuous and safe.
    for (std::size_t k : owned) {
      const MotionLimits& l = limits(k).valid() ? limits(k) : configured_limits(k);
      command[k] = step_toward_velocity(command[k], 0.0, l, context.dt);
    }
    set_finished(DofSet{});
    return SubmoduleStatus::Error;
  }
  const Output& out = *output_;
  for (std::size_t k : owned) {
    command[k] = {out.new_position[k], out.new_velocity[k], out.new_acceleration[k]};
  }
  const bool done = last_result_ == otg::Result::Finished;
  set_finished(done ? owned : DofSet{});
  return done ? SubmoduleStatus::Finished : SubmoduleStatus::Working;
}

}  // namespace steady::control
