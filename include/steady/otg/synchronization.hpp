#pragma once
// How the DOFs' durations are chosen: which DOFs are synchronized, the minimum duration, and
// durations that are multiples of the cycle time. The choice itself (the smallest duration
// every synchronized DOF can reach) is synchronized_duration().

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "steady/otg/calculation_scratch.hpp"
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

namespace detail {

/// Membership tolerance of the synchronization (relative, floored at 1 s): synchronization.cpp.
inline constexpr double kSynchronizationTolerance = 1e-7;

/// The smallest multiple of cycle at or above t, counting a quotient within 1e-12 above an
/// integer as that integer (synchronization.cpp).
double multiple_at_or_above(double t, double cycle) noexcept;

/// Whether t lies in one of set's intervals: from 1e-11 (relative) below an interval's start to
/// kSynchronizationTolerance past its end, but no further than set.early (discrete durations,
/// synchronization.cpp).
bool contains_from_start(const CalculationScratch& set, double t) noexcept;

/// Whether t lies in one of set's intervals within kSynchronizationTolerance, past an
/// interval's end no further than set.early (continuous durations, synchronization.cpp).
bool contains_continuous(const CalculationScratch& set, double t) noexcept;

/// The smallest duration at or above lower that every synchronized DOF's feasible set contains
/// (synchronized(k): DOF k takes part; sets[k] is what is known of its set so far,
/// calculation_scratch.hpp), or with DurationDiscretization::Discrete the smallest such multiple
/// of the cycle time; HUGE_VAL if there is none. Why the candidates suffice and how membership is
/// judged: synchronization.cpp.
template <class Synchronized>
double synchronized_duration(std::span<const CalculationScratch> sets, Synchronized synchronized,
                             double lower, const SynchronizationOptions& options) noexcept {
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (synchronized(k)) lower = std::max(lower, sets[k].minimum());
  }
  const bool discrete = options.discretization == DurationDiscretization::Discrete;
  auto feasible_everywhere = [&](double t) {
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (!synchronized(k)) continue;
      if (discrete ? !contains_from_start(sets[k], t) : !contains_continuous(sets[k], t)) {
        return false;
      }
    }
    return true;
  };
  auto rounded = [&](double t) {
    return discrete ? multiple_at_or_above(t, options.cycle_time) : t;
  };
  double best = rounded(lower);
  if (!feasible_everywhere(best)) {
    // Candidates: every interval start above the lower bound (rounded up to a multiple).
    best = HUGE_VAL;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (!synchronized(k)) continue;
      for (std::size_t i = 0; i < sets[k].size(); ++i) {
        if (!(sets[k][i].lo > lower)) continue;
        const double t = rounded(sets[k][i].lo);
        if (t < best && feasible_everywhere(t)) best = t;
      }
    }
  }
  if (!(best < HUGE_VAL) || discrete) return best;
  // Continuous: raised to the latest start within the tolerance.
  const double t_max = best * (1.0 + 2.0 * kSynchronizationTolerance);
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (!synchronized(k)) continue;
    for (std::size_t i = 0; i < sets[k].size(); ++i) {
      const double t = sets[k][i].lo;
      if (t > best && t <= t_max) best = t;
    }
  }
  return best;
}

}  // namespace detail

}  // namespace steady::otg
