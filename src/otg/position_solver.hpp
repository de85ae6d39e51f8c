#pragma once
// Internal: the position interface for one DOF, as the calculator calls it. The code is in
// three files named for what they do: extremal_profiles.cpp (the upper and lower extremal of a
// duration, with the tolerances both steps judge a profile by: extremal_profiles.hpp),
// position_step1.cpp (step 1: the family roots, the unique velocity changes and the feasible
// durations with their blocked intervals) and position_step2.cpp (step 2: the profile of one
// duration).
//
// The position interface reaches (pf, vf, af) from (p0, v0, a0)
// with v in [v_lo, v_hi], a in [a_lo, a_hi], |jerk| <= j = kJ, starting inside the limits
// (the brake pre-profile, brake.hpp, gets it there first).
//
// Extremal profiles at a fixed duration T (final v and a fixed):
//   upper (largest final position): +j, [a_hi], -j, [cruise at v_hi], -j, [a_lo], +j;
//   lower (smallest): the mirror image.
// By Pontryagin's principle the costate of the acceleration is a convex quadratic between
// constrained arcs for the maximization, so the jerk signs run +, -, + with plateaus only
// where a bound is active: the "up-down-down-up" family. Without a cruise the family splits
// by which acceleration plateaus exist:
//   none     parameter m = a1 - a5            p(m) * (2m)^3 is a sextic
//   acc0     parameter a5 (a1 = a_hi)         quartic
//   acc1     parameter a1 (a5 = a_lo)         quartic
//   acc0+1   parameter t2 (first plateau)     quadratic
// and with a cruise the two halves are the time-optimal velocity changes to and from
// (v_hi, 0), the cruise length following linearly from the distance.

#include "dof_work.hpp"
#include "one_dof.hpp"
#include "segments.hpp"

namespace steady::otg::detail {

struct PositionCase {
  double v0, a0, dp, vf, af;      // dp = pf - p0
  double v_hi, v_lo, a_hi, a_lo;  // the jerk bound is kJ (one_dof.hpp)
  // One SI unit (m, m/s, m/s^2) and one microsecond in these units: floors of the tolerances.
  double p_floor{1e-12}, v_floor{1e-12}, t_floor{1e-12};
  double a_floor{1e-12};  // one SI unit of acceleration
  // The scale the final checks judge the position by, max(1 m, |p0|, |pf|) in these units
  // (0: p_floor alone): dp = pf - p0 is known only to its rounding.
  double p_scale{0.0};
};

/// Extremal profile of duration T; false when no profile of duration T reaches (vf, af).
bool position_extremal(const PositionCase& c, double T, bool upper, Segments& out,
                       double& p_end) noexcept;

/// An estimate of the minimum duration, for ordering DOFs (kJ == 1 and the larger
/// acceleration bound 1, as the calculator normalizes).
double position_estimate(const PositionCase& c) noexcept;

/// Whether position_feasible, finding no boundary candidate at all, searches the extremals
/// directly for the first feasible duration (a slow last resort against roots lost in
/// rounding), or reports an empty set: for a plan the caller can do without.
enum class LastResort : unsigned char { Search, None };

/// Feasible durations: the minimum and the blocked intervals, as much of them as mode asks
/// (one_dof.hpp).
bool position_feasible(const PositionCase& c, DofWork& out, SetMode mode = SetMode::Full,
                       LastResort last_resort = LastResort::Search) noexcept;

/// Resolves a set that position_feasible deferred (out.pending), testing only the gaps that
/// end after t_from.
bool position_resolve(const PositionCase& c, DofWork& out, double t_from) noexcept;

/// A profile of exactly duration T (T feasible). out has room for 16 segments.
int position_profile(const PositionCase& c, double T, Segment* out) noexcept;

}  // namespace steady::otg::detail
