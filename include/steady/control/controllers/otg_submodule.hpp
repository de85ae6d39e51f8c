#pragma once
// Submodules driven by the on-line trajectory generator:
//   - VelocityOtg ("velocity_otg"): the velocity-based backup, to the set-point velocity
//     (default 0) with a = 0, using a_max and j_max; by default each DOF independently
//     (Synchronization::None), so every DOF stops in its shortest distance;
//   - PositionOtg ("position_otg"): the position-based backup, to a safe pose (set-point
//     value, velocity, acceleration; default v = a = 0) with v_max, a_max, j_max, all owned
//     DOFs arriving together;
//   - TrajectoryFollower ("trajectory"): ordinary motion to a target pose.
//
// One generator spans every DOF of the system; the DOFs the submodule does not own are
// disabled in its selection vector. Each cycle the owned DOFs' current state is the last
// commanded state, so a DOF that just switched in starts from the command of the previous
// submodule and the DOFs already owned continue their trajectory (an unchanged input only
// samples it). When the generator returns an error the DOF gets a jerk-limited stop
// instead (step_toward_velocity to zero) and the status is Error.
//
// The limits are the OTG's whole record (MotionLimits::to_otg): upper and lower velocity and
// acceleration bounds, and the position bounds (the workspace). With position bounds a stop
// of the velocity OTG ends before the bound and the position OTG moves inside them. Where no
// motion inside exists (a DOF at the bound too fast to turn before it: ErrorPositionLimits)
// the DOFs get the jerk-limited stop above, the fastest stop there is, which crosses the bound
// by the least that the limits allow; the supervisor reports a submodule_error event.
//
//   (last command, set-points, limits) => Generator::update => (command, finished)

#include <cstddef>
#include <optional>
#include <string_view>

#include "steady/control/submodule.hpp"
#include "steady/otg/generator.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/limits.hpp"
#include "steady/otg/output.hpp"
#include "steady/otg/result.hpp"

namespace steady::control {

class OtgSubmodule : public Submodule {
 public:
  OtgSubmodule(std::string_view name, otg::Interface interface,
               otg::Synchronization synchronization) noexcept
      : Submodule(name), interface_(interface), synchronization_(synchronization) {}

  otg::Interface interface() const noexcept { return interface_; }
  otg::Synchronization synchronization() const noexcept { return synchronization_; }
  /// Takes effect at the next configure.
  void set_synchronization(otg::Synchronization value) noexcept { synchronization_ = value; }
  /// Result of the generator in the last update (Working when it was not called).
  otg::Result last_result() const noexcept { return last_result_; }
  /// Details of the generator's last error.
  const otg::ErrorInfo& last_error() const noexcept;
  /// Duration of the trajectory being followed [s] and the time since it started [s].
  double duration() const noexcept;
  double time() const noexcept;

 protected:
  void on_configure(const SubmoduleSetup& setup) override;
  SubmoduleStatus on_update(const SubmoduleContext& context, DofSet owned,
                            std::span<otg::State> command) noexcept override;

 private:
  using Generator = otg::Generator<otg::kDynamicDofs>;
  using Input = otg::InputParameters<otg::kDynamicDofs>;
  using Output = otg::OutputParameters<otg::kDynamicDofs>;

  void load_input(DofSet owned, std::span<const otg::State> command, double dt) noexcept;
  void write_limits(std::size_t dof, const MotionLimits& limits) noexcept;

  otg::Interface interface_;
  otg::Synchronization synchronization_;
  // Sized once at configure for the system's DOF count.
  std::optional<Generator> generator_;
  std::optional<Input> input_;
  std::optional<Output> output_;
  otg::Result last_result_{otg::Result::Working};
};

class VelocityOtg final : public OtgSubmodule {
 public:
  explicit VelocityOtg(otg::Synchronization synchronization = otg::Synchronization::None,
                       std::string_view name = "velocity_otg") noexcept
      : OtgSubmodule(name, otg::Interface::Velocity, synchronization) {}
};

class PositionOtg final : public OtgSubmodule {
 public:
  explicit PositionOtg(otg::Synchronization synchronization = otg::Synchronization::Time,
                       std::string_view name = "position_otg") noexcept
      : OtgSubmodule(name, otg::Interface::Position, synchronization) {}
};

class TrajectoryFollower final : public OtgSubmodule {
 public:
  explicit TrajectoryFollower(otg::Synchronization synchronization = otg::Synchronization::Time,
                              std::string_view name = "trajectory") noexcept
      : OtgSubmodule(name, otg::Interface::Position, synchronization) {}
};

}  // namespace steady::control
