#include "synchronization.hpp"

#include <algorithm>
#include <cmath>

#include "exactness.hpp"
#include "lower_order.hpp"
#include "steps.hpp"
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
// as far as the DOF's allowance goes (DofWork::early: a target with a large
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

bool contains_from_start(const DofWork& set, double t) noexcept {
  const double tol_lo = kMultipleStartTolerance * std::max(1.0, t);
  const double tol_hi = std::min(kSynchronizationTolerance * std::max(1.0, t), set.early);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (t >= set[i].lo - tol_lo && t <= set[i].hi + tol_hi) return true;
  }
  return false;
}

bool contains_continuous(const DofWork& set, double t) noexcept {
  const double tol = kSynchronizationTolerance * std::max(1.0, t);
  const double late = std::min(tol, set.early);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (t >= set[i].lo - tol && t <= set[i].hi + late) return true;
  }
  return false;
}

// Time synchronization accepts a duration up to its tolerance (1e-7 relative, floored at one
// second) past the end of a DOF's feasible interval: DOFs that meet at the end of their
// intervals agree on it only that well, and a DOF there may have no profile of exactly T
// (its reachable positions leave the target steeply at the interval's end). It then takes
// the end of its interval and goes on with the target's acceleration (zero jerk) for the
// rest: it arrives at most that much early, and its final position and velocity move by
// the target's velocity and acceleration times the difference.
//
// Only as early as that keeps the final state within a tenth of the precision promised
// (early_allowance): a target with a large acceleration drifts away from the DOF at once
// (af = -2016 m/s^2 held for 1e-11 s moved the final velocity by 2e-8 m/s), while a target
// at rest may be arrived at as early as the tolerance allows (the hold keeps it exactly).
Result arrive_early(const DofProblem& d, int k, double T, DofWork& set, Profile& profile) noexcept {
  const double tol = detail::kSynchronizationWindow * std::max(1.0, T);
  for (std::size_t i = set.size(); i-- > 0;) {
    const double end = set[i].hi;
    if (!(end < T) || T - end > tol || T - end > early_allowance(d)) continue;
    // At the set's minimum with step 1's profile of it (an isolated root, a cruise of 2.4e-8 s
    // to a target 4e-10 m ahead, whose extremals step 2 cannot rebuild at that duration).
    const MinimumProfile* found = end == set.minimum() ? &set.minimum_profile : nullptr;
    if (is_error(step2(d, k, {.duration = end, .minimum_profile = found}, set, profile).result)) {
      break;
    }
    if (T > end && !profile.push(T - end, 0.0)) break;
    return Result::Working;
  }
  return Result::ErrorNumerical;
}

namespace {

// Phase synchronization: when every enabled DOF's start and target differences are the
// same vector direction as the reference DOF's, i.e. (pf - p0, v0, a0, vf, af)_k =
// ratio_k (pf - p0, v0, a0, vf, af)_ref, the reference profile scaled by ratio_k moves
// all DOFs along one straight line. It is used when every scaled profile keeps its DOF's
// limits (the time-synchronized profiles are kept otherwise).
bool collinear_ratio(const DofProblem& ref, const DofProblem& d, double& ratio) noexcept {
  if (ref.interface != d.interface) return false;
  const bool position = d.interface == Interface::Position;
  const double r[5] = {position ? ref.target.p - ref.current.p : 0.0, ref.current.v, ref.current.a,
                       ref.target.v, ref.target.a};
  const double x[5] = {position ? d.target.p - d.current.p : 0.0, d.current.v, d.current.a,
                       d.target.v, d.target.a};
  // A position difference carries the rounding of the positions themselves (cancellation
  // when they are far from zero); the other components are exact inputs.
  constexpr double kEps = detail::kCollinearUlp;
  const double err_r =
      position ? 4.0 * kEps * (std::abs(ref.target.p) + std::abs(ref.current.p)) : 0.0;
  const double err_x = position ? 4.0 * kEps * (std::abs(d.target.p) + std::abs(d.current.p)) : 0.0;
  // The ratio from the component known best relative to its size.
  int best = -1;
  double best_quality = 0.0, scale_x = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double quality = std::abs(r[i]) / (i == 0 ? std::abs(r[i]) * detail::kExactInput + err_r
                                                    : std::abs(r[i]) * detail::kExactInput);
    if (r[i] != 0.0 && (best < 0 || quality > best_quality ||
                        (quality == best_quality && std::abs(r[i]) > std::abs(r[best])))) {
      best = i;
      best_quality = quality;
    }
    scale_x = std::max(scale_x, std::abs(x[i]));
  }
  if (best < 0) return false;
  ratio = x[best] / r[best];
  for (int i = 0; i < 5; ++i) {
    const double tol = detail::kCollinear * std::max(scale_x, detail::kTiny) +
                       (i == 0 ? err_x + std::abs(ratio) * err_r : 0.0);
    if (std::abs(x[i] - ratio * r[i]) > tol) return false;
  }
  return true;
}

// The reference profile scaled to DOF d; false if it breaks d's limits.
bool scaled_profile(const Profile& ref, const DofProblem& d, double ratio, Profile& out) noexcept {
  const Limits& l = d.limits;
  const bool position = d.interface == Interface::Position;
  const double tol_a = detail::kScaledLimits * std::max(l.a_max, -l.a_min);
  // Each velocity bound to its own precision (floored at 1 m/s), plus the rounding of the
  // terms velocities are summed from: the bounds, and a ramp's a t (of the order of a^2 / j
  // for the accelerations the motion reaches: the start's and the target's, or what the
  // velocity band lets it build up).
  const double rounding =
      detail::kSumRounding * std::max({l.v_max, -l.v_min, d.current.a * d.current.a / l.j_max,
                                       d.target.a * d.target.a / l.j_max});
  const double tol_v_hi = detail::kScaledLimits * std::max(1.0, l.v_max) + rounding;
  const double tol_v_lo = detail::kScaledLimits * std::max(1.0, -l.v_min) + rounding;
  out.reset(d.current);
  State x = d.current;
  for (const Segment& s : ref) {
    const double j = ratio * s.jerk;
    if (std::abs(j) > l.j_max * (1.0 + detail::kCollinear)) return false;
    const State y = integrate(x, j, s.duration);
    if (y.a > l.a_max + tol_a || y.a < l.a_min - tol_a) return false;
    if (position) {
      double lo = std::min(x.v, y.v), hi = std::max(x.v, y.v);
      if (j != 0.0) {
        const double tc = -x.a / j;
        if (tc > 0.0 && tc < s.duration) {
          const double vc = x.v - x.a * x.a / (2.0 * j);
          lo = std::min(lo, vc);
          hi = std::max(hi, vc);
        }
      }
      if (hi > l.v_max + tol_v_hi || lo < l.v_min - tol_v_lo) return false;
    }
    if (!out.push(s.duration, j)) return false;
    x = y;
  }
  // Scaled jerks round differently: the cruises and the end made exact again, and checked.
  // The final acceleration to a tenth of the promise: collinearity is judged against the
  // largest component, so a target acceleration of 1e-9 m/s^2 beside velocities of 5e3 m/s
  // may be off the line by half of itself (5.6e-10 m/s^2), which the DOF's own profile of
  // the same duration reaches exactly.
  const State end = finish(out, d, std::max(l.a_max, -l.a_min), l.j_max);
  return reaches_target(d, end) &&
         std::abs(end.a - d.target.a) <=
             detail::kScaledFinalAcceleration * std::max(1.0, std::abs(d.target.a));
}

// Writes path (a profile of the reference DOF) scaled to every enabled DOF, if every
// scaled profile keeps its DOF's limits; leaves the profiles untouched otherwise.
bool scale_to_all(std::span<const DofProblem> problems, std::span<Profile> profiles,
                  std::size_t ref, Profile path) noexcept {
  // Pass 1 checks every DOF without touching the profiles; pass 2 writes.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t k = 0; k < problems.size(); ++k) {
      if (!problems[k].enabled) continue;
      double ratio = 1.0;
      if (k != ref) collinear_ratio(problems[ref], problems[k], ratio);
      Profile scaled;
      if (!scaled_profile(path, problems[k], ratio, scaled)) return false;
      if (pass == 1) profiles[k] = scaled;
    }
  }
  return true;
}

}  // namespace

// Phase synchronization: one profile of the reference DOF under the limits of the whole
// line (each DOF's limits divided by its ratio, intersected), scaled to every DOF. Keeps
// the time-synchronized profiles when the states are not collinear, a start is outside its
// limits, or the line's limits leave nothing to move with.
// keep_duration: the duration may not change (a minimum or a discrete duration was asked), so
// only the time-synchronized profile of the reference DOF is tried scaled.
void apply_phase_synchronization(std::span<const DofProblem> problems, std::span<Profile> profiles,
                                 std::size_t ref, double& duration, bool keep_duration,
                                 double shortest) noexcept {
  for (const DofProblem& d : problems) {
    if (d.enabled && !detail::jerk_limited(d)) return;  // profiles with steps: time sync
  }
  const DofProblem& r = problems[ref];
  DofProblem line = r;
  Limits& l = line.limits;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const DofProblem& d = problems[k];
    if (!d.enabled) continue;
    double ratio = 1.0;
    if (k != ref && !collinear_ratio(r, d, ratio)) return;
    if (ratio == 0.0) continue;
    const double inv = 1.0 / ratio;
    const double v_hi = ratio > 0 ? d.limits.v_max * inv : d.limits.v_min * inv;
    const double v_lo = ratio > 0 ? d.limits.v_min * inv : d.limits.v_max * inv;
    const double a_hi = ratio > 0 ? d.limits.a_max * inv : d.limits.a_min * inv;
    const double a_lo = ratio > 0 ? d.limits.a_min * inv : d.limits.a_max * inv;
    l.v_max = std::min(l.v_max, v_hi);
    l.v_min = std::max(l.v_min, v_lo);
    l.a_max = std::min(l.a_max, a_hi);
    l.a_min = std::max(l.a_min, a_lo);
    l.j_max = std::min(l.j_max, d.limits.j_max * std::abs(inv));
  }
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (problems[k].enabled && profiles[k].brake_size() > 0) return;
  }
  // First the reference DOF's own time-synchronized profile: when it fits every DOF scaled,
  // the line costs no time at all.
  if (scale_to_all(problems, profiles, ref, profiles[ref]) || keep_duration) return;
  ErrorInfo ignored;
  if (is_error(validate(line, static_cast<int>(ref), ignored))) return;
  DofWork set;
  Profile path;
  const int ref_k = static_cast<int>(ref);
  if (is_error(step1(line, ref_k, set, SetMode::MinimumOnly, ignored)) ||
      is_error(step2(line, ref_k,
                     {.duration = set.minimum(), .minimum_profile = &set.minimum_profile}, set,
                     path)
                   .result) ||
      path.brake_size() > 0) {
    return;
  }
  // A line of 4e-12 s for DOFs of which one needs 34 s alone: that DOF's differences were
  // collinear with the others' only within tolerance (a target within 1e-8 of its start, not
  // at it by the solver's test), and the scaled profile ended within the checks' tolerance.
  if (set.minimum() < shortest - kSetMembership * std::max(1.0, shortest)) return;
  if (!scale_to_all(problems, profiles, ref, path)) return;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (problems[k].enabled) continue;
    profiles[k].reset(problems[k].current);
    profiles[k].push(set.minimum(), 0.0);
  }
  duration = set.minimum();
}

}  // namespace detail

}  // namespace steady::otg
