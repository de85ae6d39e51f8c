#pragma once
// What the generator is asked: per DOF the current and target state, the limits, whether
// the DOF is enabled and which interface drives it; for all DOFs the synchronization and
// how the duration is chosen. The cycle time is the generator's (Generator's constructor).

#include <cstddef>
#include <optional>

#include "steady/otg/dof_array.hpp"
#include "steady/otg/limits.hpp"

namespace steady::otg {

template <std::size_t N>
struct InputParameters {
  using Vector = DofArray<double, N>;

  Vector current_position, current_velocity, current_acceleration;
  Vector target_position, target_velocity, target_acceleration;
  Vector max_velocity, max_acceleration, max_jerk;
  /// Asymmetric lower bounds; absent means minus the maximum.
  std::optional<Vector> min_velocity, min_acceleration;
  /// Position limits; absent means unbounded (an entry may be infinite).
  std::optional<Vector> min_position, max_position;
  /// The selection vector: a disabled DOF keeps its state, integrated with zero jerk.
  DofArray<bool, N> enabled;
  DofArray<Interface, N> interface;

  Synchronization synchronization{Synchronization::Time};
  /// One synchronization per DOF instead of `synchronization` for all (synchronization.hpp).
  std::optional<DofArray<Synchronization, N>> per_dof_synchronization;
  /// The synchronized duration is the smallest feasible one at or above this [s].
  std::optional<double> minimum_duration;
  /// Discrete: the duration is a multiple of the generator's cycle time.
  DurationDiscretization duration_discretization{DurationDiscretization::Continuous};

  /// Compile-time DOF count.
  InputParameters() requires(N != kDynamicDofs) : InputParameters(N, 0) {}
  /// Run-time DOF count.
  explicit InputParameters(std::size_t dofs) requires(N == kDynamicDofs)
      : InputParameters(dofs, 0) {}

  std::size_t dofs() const noexcept { return current_position.size(); }

  /// Sets every DOF's interface.
  void set_interface(Interface value) noexcept {
    for (auto& i : interface) i = value;
  }

  bool operator==(const InputParameters&) const = default;

 private:
  InputParameters(std::size_t dofs, int /*tag*/)
      : current_position(make_dof_array<double, N>(dofs, 0.0)),
        current_velocity(make_dof_array<double, N>(dofs, 0.0)),
        current_acceleration(make_dof_array<double, N>(dofs, 0.0)),
        target_position(make_dof_array<double, N>(dofs, 0.0)),
        target_velocity(make_dof_array<double, N>(dofs, 0.0)),
        target_acceleration(make_dof_array<double, N>(dofs, 0.0)),
        max_velocity(make_dof_array<double, N>(dofs, 0.0)),
        max_acceleration(make_dof_array<double, N>(dofs, 0.0)),
        max_jerk(make_dof_array<double, N>(dofs, 0.0)),
        enabled(make_dof_array<bool, N>(dofs, true)),
        interface(make_dof_array<Interface, N>(dofs, Interface::Position)) {}
};

}  // namespace steady::otg
