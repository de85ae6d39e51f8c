#include "steady/otg/synchronization.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg {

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
  if (options.discretization == DurationDiscretization::Discrete &&
      !(c > 0.0 && c < detail::kUnbounded)) {
    set_error(error, Result::ErrorInvalidCycleTime, -1, c,
              "cycle time %.17g s must be positive and finite for discrete durations", c);
    return Result::ErrorInvalidCycleTime;
  }
  return Result::Working;
}

namespace detail {

// Membership is judged with a relative tolerance of 1e-7 (kSynchronizationTolerance): a
// feasible set can shrink to a single duration (a DOF whose target lies exactly on its current
// constant-jerk arc, as at the end of every plan when it is re-planned), found only to the
// precision of a double root, and DOFs that arrive together must still be recognised as such.
// The continuous duration is then raised to the latest start within the tolerance, so that no
// DOF is asked to arrive before its own set begins.
//
// Discrete durations: the smallest common duration is a multiple, so it cannot be raised to a
// start within the tolerance. Instead a multiple counts for a DOF only from the start of one of
// its intervals on (less the multiple's own rounding tolerance, 1e-11 relative); past an
// interval's end the continuous tolerance holds (step 2 arrives at the end, that little early),
// as far as the DOF's allowance goes (CalculationScratch::early: a target with a large
// acceleration drifts off at once).
// The smallest feasible multiple m is the multiple at or above one of the candidates (the lower
// bound, or an interval start above it): the DOFs' intervals that contain m start at or before
// it, the latest of those starts (or the lower bound) s has [s, m] in every set, and the
// multiple at or above s lies there.

// A quotient within 1e-12 above an integer counts as that integer: t carries the rounding of
// the solvers (far below that), and a duration one cycle longer for it would be no better. The
// multiple may thus lie up to 1e-12 relative below t, inside the solvers' tolerances.
double multiple_at_or_above(double t, double cycle) noexcept {
  const double q = t / cycle;
  return std::ceil(q - kCycleQuotientRounding * std::max(1.0, q)) * cycle;
}

bool contains_from_start(const CalculationScratch& set, double t) noexcept {
  const double tol_lo = kMultipleStartTolerance * std::max(1.0, t);
  const double tol_hi = std::min(kSynchronizationTolerance * std::max(1.0, t), set.early);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (t >= set[i].lo - tol_lo && t <= set[i].hi + tol_hi) return true;
  }
  return false;
}

bool contains_continuous(const CalculationScratch& set, double t) noexcept {
  const double tol = kSynchronizationTolerance * std::max(1.0, t);
  const double late = std::min(tol, set.early);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (t >= set[i].lo - tol && t <= set[i].hi + late) return true;
  }
  return false;
}

}  // namespace detail

}  // namespace steady::otg
