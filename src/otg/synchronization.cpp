#include "steady/otg/synchronization.hpp"

#include <algorithm>
#include <cmath>

namespace steady::otg {

bool is_synchronized(Synchronization s, const DofProblem& problem) noexcept {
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

Result validate(const SynchronizationOptions& options, std::size_t dofs,
                ErrorInfo& error) noexcept {
  if (!options.per_dof.empty() && options.per_dof.size() != dofs) {
    set_error(error, Result::ErrorSizeMismatch, -1, static_cast<double>(options.per_dof.size()),
              "%zu per-DOF synchronization values for %zu DOFs", options.per_dof.size(), dofs);
    return Result::ErrorSizeMismatch;
  }
  const double t = options.minimum_duration;
  if (!std::isfinite(t)) {
    set_error(error, Result::ErrorNonFinite, -1, t, "minimum duration is %g", t);
    return Result::ErrorNonFinite;
  }
  if (t < 0.0) {
    set_error(error, Result::ErrorNegativeLimit, -1, t, "minimum duration %.17g s is negative", t);
    return Result::ErrorNegativeLimit;
  }
  const double c = options.cycle_time;
  if (options.discretization == DurationDiscretization::Discrete && !(c > 0.0 && c < 1e300)) {
    set_error(error, Result::ErrorInvalidCycleTime, -1, c,
              "cycle time %.17g s must be positive and finite for discrete durations", c);
    return Result::ErrorInvalidCycleTime;
  }
  return Result::Working;
}

namespace detail {

namespace {

// Membership is judged with a relative tolerance of 1e-7: a feasible set can shrink to a
// single duration (a DOF whose target lies exactly on its current constant-jerk arc, as at the
// end of every plan when it is re-planned), found only to the precision of a double root, and
// DOFs that arrive together must still be recognised as such. The duration is then raised to
// the latest start within the tolerance, so that no DOF is asked to arrive before its own set
// begins.
constexpr double kRelTol = 1e-7;

// Past the end of an interval only as far as the DOF may arrive early (CalculationScratch::
// early): a target with a large acceleration drifts off at once.
bool contains_continuous(const CalculationScratch& s, double t) noexcept {
  const double tol = kRelTol * std::max(1.0, t), late = std::min(tol, s.early);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (t >= s[i].lo - tol && t <= s[i].hi + late) return true;
  }
  return false;
}

double continuous_duration(std::span<const CalculationScratch> sets, double lower) noexcept {
  auto feasible_everywhere = [&](double t) {
    for (const CalculationScratch& s : sets) {
      if (s.synchronized && !contains_continuous(s, t)) return false;
    }
    return true;
  };
  double best = HUGE_VAL;
  if (feasible_everywhere(lower)) {
    best = lower;
  } else {
    // Candidates: every interval start above the lower bound.
    for (const CalculationScratch& s : sets) {
      if (!s.synchronized) continue;
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double t = s[i].lo;
        if (t > lower && t < best && feasible_everywhere(t)) best = t;
      }
    }
  }
  if (!(best < HUGE_VAL)) return best;
  const double t_max = best * (1.0 + 2.0 * kRelTol);
  for (const CalculationScratch& s : sets) {
    if (!s.synchronized) continue;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double t = s[i].lo;
      if (t > best && t <= t_max) best = t;
    }
  }
  return best;
}

// The smallest multiple of the cycle time at or above t. A quotient within 1e-12 above an
// integer counts as that integer: t carries the rounding of the solvers (far below that), and
// a duration one cycle longer for it would be no better. The multiple may thus lie up to 1e-12
// relative below t, inside the solvers' tolerances.
double multiple_at_or_above(double t, double cycle) noexcept {
  const double q = t / cycle;
  return std::ceil(q - 1e-12 * std::max(1.0, q)) * cycle;
}

// Discrete durations: the smallest common duration is a multiple, so it cannot be raised to a
// start within the tolerance as above. Instead a multiple counts for a DOF only when it lies
// in one of its intervals from the interval's start on (less the multiple's own rounding
// tolerance, 1e-11 relative); past an interval's end the continuous tolerance holds (step 2
// arrives at the end, that little early, as far as the DOF's allowance goes).
//
// The smallest feasible multiple m is the multiple at or above one of the candidates (the
// lower bound, or an interval start above it): the DOFs' intervals that contain m start at or
// before it, the latest of those starts (or the lower bound) s has [s, m] in every set, and
// the multiple at or above s lies there.
double discrete_duration(std::span<const CalculationScratch> sets, double lower,
                         double cycle) noexcept {
  auto contains = [](const CalculationScratch& s, double t) {
    const double tol_lo = 1e-11 * std::max(1.0, t);
    const double tol_hi = std::min(kRelTol * std::max(1.0, t), s.early);
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (t >= s[i].lo - tol_lo && t <= s[i].hi + tol_hi) return true;
    }
    return false;
  };
  auto feasible_everywhere = [&](double t) {
    for (const CalculationScratch& s : sets) {
      if (s.synchronized && !contains(s, t)) return false;
    }
    return true;
  };
  double best = multiple_at_or_above(lower, cycle);
  if (feasible_everywhere(best)) return best;
  best = HUGE_VAL;
  for (const CalculationScratch& s : sets) {
    if (!s.synchronized) continue;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (!(s[i].lo > lower)) continue;
      const double t = multiple_at_or_above(s[i].lo, cycle);
      if (t < best && feasible_everywhere(t)) best = t;
    }
  }
  return best;
}

}  // namespace

double synchronized_duration(std::span<const CalculationScratch> sets, double lower,
                             const SynchronizationOptions& options) noexcept {
  for (const CalculationScratch& s : sets) {
    if (s.synchronized) lower = std::max(lower, s.minimum());
  }
  if (options.discretization == DurationDiscretization::Discrete) {
    return discrete_duration(sets, lower, options.cycle_time);
  }
  return continuous_duration(sets, lower);
}

}  // namespace detail

}  // namespace steady::otg
