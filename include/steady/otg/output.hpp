#pragma once
// What the generator answers each cycle.

#include <cstddef>

#include "steady/otg/dof_array.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg {

template <std::size_t N>
struct OutputParameters {
  using Vector = DofArray<double, N>;

  /// The commanded state for the next cycle.
  Vector new_position, new_velocity, new_acceleration;
  /// The trajectory being followed.
  Trajectory<N> trajectory;
  /// Time since the trajectory started [s] (the time of new_*).
  double time{0.0};
  /// True when this cycle recomputed the trajectory.
  bool new_calculation{false};
  /// Wall-clock time of the calculation in this cycle [µs] (0 when only sampled).
  double calculation_duration_us{0.0};

  OutputParameters() requires(N != kDynamicDofs) = default;
  explicit OutputParameters(std::size_t dofs) requires(N == kDynamicDofs)
      : new_position(dofs, 0.0),
        new_velocity(dofs, 0.0),
        new_acceleration(dofs, 0.0),
        trajectory(dofs) {}

  /// Duration of the trajectory being followed [s].
  double duration() const noexcept { return trajectory.duration(); }

  /// Feeds the new state back as the next current state (the usual control-loop step).
  void pass_to_input(InputParameters<N>& input) const noexcept {
    for (std::size_t k = 0; k < new_position.size(); ++k) {
      input.current_position[k] = new_position[k];
      input.current_velocity[k] = new_velocity[k];
      input.current_acceleration[k] = new_acceleration[k];
    }
  }
};

}  // namespace steady::otg
