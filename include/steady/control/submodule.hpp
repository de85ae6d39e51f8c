#pragma once
// A submodule produces, for the DOFs it owns, the next command state (p, v, a) each cycle.
//
// Lifecycle (ros2_control style):
//   configure(setup)               allocate, validate; may throw std::invalid_argument
//   activate(dofs, commanded, ..)  seed the DOFs that switch to it from the last command
//   update(context, owned, cmd)    real-time: no allocation, exception or I/O
//   deactivate(dofs)               the DOFs leave it (switched to another submodule)
//
// The supervisor calls deactivate(dofs) with exactly the DOFs that leave the submodule,
// in the cycle they leave and before the new owner's activate, from update() (a takeover,
// a guard takeover, a primitive's switch, a release, an escalation) and from
// Supervisor::activate (every DOF returns to the velocity OTG). It is never called for a
// DOF the submodule does not own, nor when a DOF is re-activated on the submodule that
// already drives it (a backup retargeted by a takeover), nor from configure. Like
// on_activate and on_update, on_deactivate runs on the real-time thread: it must not
// allocate, throw, block or print; a DOF it was told about is no longer updated by it.
//
// The supervisor calls update with `command` holding the last command of every DOF; the
// submodule overwrites the entries of the DOFs it owns and leaves the others alone.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/fixed_name.hpp"
#include "steady/control/limits.hpp"
#include "steady/control/signals.hpp"
#include "steady/otg/state.hpp"

namespace steady::control {

/// What configure needs: DOF count, nominal cycle time, limits per DOF.
struct SubmoduleSetup {
  std::size_t dofs{0};
  double cycle_time{0.001};
  std::span<const MotionLimits> limits;
};

/// What update needs besides the owned DOFs and the command.
struct SubmoduleContext {
  const Signals& signals;
  /// Supervisor time of the command being computed minus dt [s].
  double time{0.0};
  /// Cycle time of this update [s].
  double dt{0.0};
  std::uint64_t cycle{0};
};

/// The set-point of one DOF. What it means depends on the submodule: a force (force
/// control), a distance (distance control), a target state (OTG submodules: value = p,
/// velocity = v, acceleration = a; the velocity OTG uses velocity only).
struct Setpoint {
  double value{0.0};
  double velocity{0.0};
  double acceleration{0.0};
};

enum class SubmoduleStatus : std::uint8_t {
  Working,   ///< commands computed
  Finished,  ///< commands computed and every owned DOF has reached its set-point
  Error,     ///< a DOF could not be computed; the command of that DOF is a safe stop
};

class Submodule {
 public:
  explicit Submodule(std::string_view name) noexcept : name_(name) {}
  virtual ~Submodule() = default;
  Submodule(const Submodule&) = delete;
  Submodule& operator=(const Submodule&) = delete;

  std::string_view name() const noexcept { return name_.view(); }
  const char* c_name() const noexcept { return name_.c_str(); }

  /// Validates and allocates. Throws std::invalid_argument naming the DOF and the value.
  void configure(const SubmoduleSetup& setup);
  bool configured() const noexcept { return dofs_ != 0; }
  std::size_t dofs() const noexcept { return dofs_; }
  double cycle_time() const noexcept { return cycle_time_; }

  /// Seeds `dofs` from their last commanded states (one entry per DOF of the system).
  void activate(DofSet dofs, std::span<const otg::State> commanded,
                const Signals& signals) noexcept;
  /// Tells the submodule that `dofs` (which it owned) leave it.
  void deactivate(DofSet dofs) noexcept { on_deactivate(dofs); }
  /// Computes the next command of the DOFs in `owned` into `command`.
  SubmoduleStatus update(const SubmoduleContext& context, DofSet owned,
                         std::span<otg::State> command) noexcept;

  void set_setpoint(std::size_t dof, const Setpoint& setpoint) noexcept;
  const Setpoint& setpoint(std::size_t dof) const noexcept { return setpoints_[dof]; }

  /// Limits used from now on (the supervisor sets them at a takeover).
  void set_limits(std::size_t dof, const MotionLimits& limits) noexcept { limits_[dof] = limits; }
  const MotionLimits& limits(std::size_t dof) const noexcept { return limits_[dof]; }
  /// The limits given at configure.
  const MotionLimits& configured_limits(std::size_t dof) const noexcept {
    return configured_limits_[dof];
  }
  /// Restores the limits given at configure.
  void restore_limits(DofSet dofs) noexcept;

  /// DOFs whose motion is complete after the last update (set-point reached and held).
  DofSet finished() const noexcept { return finished_; }
  /// DOFs the last update could not compute (e.g. a non-finite sensor reading). Their
  /// command is a safe stop; the supervisor hands them to a backup in the same cycle.
  DofSet failed() const noexcept { return failed_; }

 protected:
  virtual void on_configure(const SubmoduleSetup& /*setup*/) {}
  virtual void on_activate(DofSet /*dofs*/, std::span<const otg::State> /*commanded*/,
                           const Signals& /*signals*/) noexcept {}
  /// The DOFs leave this submodule (real-time: no allocation, exception or I/O).
  virtual void on_deactivate(DofSet /*dofs*/) noexcept {}
  /// Writes command[k] for every k in owned; marks finished DOFs with set_finished and DOFs
  /// it cannot compute with mark_failed.
  virtual SubmoduleStatus on_update(const SubmoduleContext& context, DofSet owned,
                                    std::span<otg::State> command) noexcept = 0;

  void set_finished(std::size_t dof, bool finished) noexcept { finished_.set(dof, finished); }
  void set_finished(DofSet dofs) noexcept { finished_ = dofs; }
  void mark_failed(std::size_t dof) noexcept { failed_.insert(dof); }

 private:
  FixedName name_;
  std::size_t dofs_{0};
  double cycle_time_{0.0};
  std::array<MotionLimits, kMaxDofs> configured_limits_{};
  std::array<MotionLimits, kMaxDofs> limits_{};
  std::array<Setpoint, kMaxDofs> setpoints_{};
  DofSet finished_{};
  DofSet failed_{};
};

}  // namespace steady::control
