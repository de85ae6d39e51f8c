#pragma once
// How the DOFs' durations are chosen: which DOFs are synchronized, the minimum duration, and
// durations that are multiples of the cycle time. The choice itself (the smallest duration
// every synchronized DOF can reach) is the calculator's (src/otg/synchronization.hpp).

#include <cstddef>
#include <span>

#include "steady/otg/limits.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/result.hpp"

namespace steady::otg {

/// What the calculation is asked of the durations, besides the DOFs' problems.
struct SynchronizationOptions {
  Synchronization synchronization{Synchronization::Time};
  /// One value per DOF instead of synchronization for all (empty: not given).
  std::span<const Synchronization> per_dof{};
  /// The synchronized duration is at least this [s] (0: no minimum).
  double minimum_duration{0.0};
  DurationDiscretization discretization{DurationDiscretization::Continuous};
  /// The duration's unit with DurationDiscretization::Discrete [s].
  double cycle_time{0.001};

  /// DOF k's synchronization.
  Synchronization of(std::size_t k) const noexcept {
    return per_dof.empty() ? synchronization : per_dof[k];
  }
  /// A minimum duration or a discrete duration is asked.
  bool constrained() const noexcept {
    return minimum_duration > 0.0 || discretization == DurationDiscretization::Discrete;
  }
};

/// True when a DOF with synchronization s and this problem arrives at the common duration:
/// Time and Phase always, TimeIfNecessary unless its target velocity and acceleration are
/// both zero (it then rests at its target from its own minimum on), None never.
inline bool is_synchronized(Synchronization s, const DofProblem& problem) noexcept {
  // Inline: the calculator asks it for every DOF several times per calculation.
  switch (s) {
    case Synchronization::Time:
    case Synchronization::Phase:
      return true;
    case Synchronization::TimeIfNecessary:
      return !(problem.target.v == 0.0 && problem.target.a == 0.0);
    case Synchronization::None:
      return false;
  }
  return true;
}

/// Checks the options for dofs DOFs: a finite minimum duration, not negative; with discrete
/// durations a cycle time positive and finite; one per-DOF value a DOF. On failure fills error.
Result validate(const SynchronizationOptions& options, std::size_t dofs, ErrorInfo& error) noexcept;

}  // namespace steady::otg
