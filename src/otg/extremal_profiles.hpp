#pragma once
// Internal: the extremal profiles of the position interface (extremal_profiles.cpp) and what
// both of its steps share: the tolerances a profile is judged by, its evaluation, and the
// cruise family's halves. Step 1 (position_step1.cpp) finds the feasible durations as the
// roots of upper(T) = dp and lower(T) = dp; step 2 (position_step2.cpp) blends the two
// extremals of the chosen duration. The maths: position_solver.hpp.

#include <algorithm>
#include <cmath>
#include <new>
#include <type_traits>

#include "one_dof.hpp"
#include "position_solver.hpp"
#include "segments.hpp"
#include "tolerances.hpp"
#include "velocity_solver.hpp"

namespace steady::otg::detail {

inline PositionCase mirrored(const PositionCase& c) noexcept {
  return {-c.v0,   -c.a0,   -c.dp,     -c.vf,     -c.af,     -c.v_lo,   -c.v_hi,
          -c.a_lo, -c.a_hi, c.p_floor, c.v_floor, c.t_floor, c.a_floor, c.p_scale};
}

// Tolerances relative to the magnitudes the motion of duration T passes through, floored
// at one SI unit (what the precision requirement is relative to). The position tolerance
// comes from the profile itself (p_tolerance).
struct Tolerances {
  double t, v_lo, v_hi, v_final, a;
};

inline Tolerances tolerances(const PositionCase& c, double T) noexcept {
  // Each velocity bound to 1e-11 of itself, floored at one SI unit, plus:
  //  * the rounding of the terms a velocity is summed from: the other bound, and a ramp's
  //    own a t and j t^2 / 2, which cancel where a passes zero and leave velocities far
  //    smaller than themselves; they are of the order of a^2 / 2j for the accelerations the
  //    motion reaches, the start's and the target's or what the velocity band lets it
  //    build up (the bounds' term covers that);
  //  * for a start outside the band (a brake's end, heading into it), 1e-11 of how far
  //    outside: the profile's durations carry that relative precision, and the velocity
  //    change back into the band multiplies it.
  const double v_lo = std::abs(c.v_lo), v_hi = std::abs(c.v_hi);
  const double outside = std::max({0.0, c.v0 - c.v_hi, c.v_lo - c.v0});
  const double rounding =
      kSumRounding * std::max({v_lo, v_hi, std::abs(c.v0), c.a0 * c.a0 / kJ, c.af * c.af / kJ}) +
      kLimitTolerance * outside;
  const double v_mot = std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf), T});
  // Durations a little below zero are clamped: a target on a single arc of the start's
  // motion (common when re-planning near the end) is a double root of its family, found to
  // about the square root of the rounding; the end-state checks still guard the result.
  return {kDurationTolerance * std::max(T, c.t_floor),
          kLimitTolerance * std::max(c.v_floor, v_lo) + rounding,
          kLimitTolerance * std::max(c.v_floor, v_hi) + rounding, kFinalVelocityTolerance * v_mot,
          kLimitTolerance};
}

// Reaching dp within this, for a profile passing through positions up to p_scale.
inline double p_tolerance(const PositionCase& c, double p_scale) noexcept {
  return kStepPrecision * std::max({c.p_floor, std::abs(c.dp), p_scale});
}

// A root of a family's equation is accepted within this: a target on a single arc of the
// motion is a double root, found only to about the square root of the rounding, and step 2
// then reaches dp to its own precision.
inline double root_p_tolerance(const PositionCase& c, double p_scale) noexcept {
  return kRootFactor * p_tolerance(c, p_scale);
}

// The cruise family's root: the velocity the ramps end at carries the rounding of the
// largest velocity they pass through, and the cruise multiplies it by its length. On a
// cruise of millions of time units at a velocity band far below the ramps' (a 1e-4 m/s
// limit after a brake from far outside) that exceeds the usual tolerance; it is accepted up
// to 1e-9 of the scales, ten times inside the promised precision. Step 2 then reaches dp
// exactly with a cruise velocity a rounding below the limit (cruise_profile).
inline double cruise_p_tolerance(const PositionCase& c, double p_scale, double cruise) noexcept {
  const double v_scale = std::max({1.0, std::abs(c.v0), std::abs(c.v_hi), std::abs(c.vf)});
  const double rounding = kCruiseRoundingUlps * kUlp * v_scale * std::max(cruise, 0.0);
  const double cap = kCruiseRootCap * std::max({c.p_floor, std::abs(c.dp), p_scale});
  return std::max(p_tolerance(c, p_scale), std::min(rounding, cap));
}

inline Box box_for(const PositionCase& c, const Tolerances& tol) noexcept {
  return {c.v_lo, c.v_hi, c.a_lo, c.a_hi, true, tol.v_lo, tol.v_hi, tol.a, tol.t};
}

// The end of s from the case's start, integrated segment after segment without checks;
// p_max: the largest |position| at a segment's end.
inline State integrate_plain(const PositionCase& c, const Segments& s, double& p_max) noexcept {
  State x{0.0, c.v0, c.a0};
  p_max = 0.0;
  for (int i = 0; i < s.n; ++i) {
    x = advance(x, s.s[i]);
    p_max = std::max(p_max, std::abs(x.p));
  }
  return x;
}

// The largest |position| s passes through from the case's start: the segment ends and the
// turning points inside segments, where the velocity passes zero.
inline double passed_through(const PositionCase& c, const Segments& s) noexcept {
  State x{0.0, c.v0, c.a0};
  double p_max = 0.0;
  for (int i = 0; i < s.n; ++i) {
    const State y = advance(x, s.s[i]);
    double lo, hi;
    velocity_range_of(x, y, s.s[i], lo, hi);
    p_max = std::max({p_max, std::abs(y.p), turning_p(x, s.s[i], lo, hi)});
    x = y;
  }
  return p_max;
}

// Whether s, ending at p, reaches dp within tol(scale): scale first the largest |position| at
// a segment's end (what evaluate gives), and where that misses, what s passes through
// inside its segments too (updated then). A reversal of 1e7 velocity units turns 3e14 out
// within one plateau, and its rounding (0.36) judged against the ends' 5e7 lost the root, so
// the reversal after a blocked interval was never found. (The second look costs only where
// the first misses.)
template <class Tol>
inline bool reaches_dp(const PositionCase& c, const Segments& s, double p, double& scale,
                       Tol&& tol) noexcept {
  if (std::abs(p - c.dp) <= tol(scale)) return true;
  const double wide = passed_through(c, s);
  if (!(wide > scale)) return false;
  scale = wide;
  return std::abs(p - c.dp) <= tol(scale);
}

// Integrates and checks the limits; p_end is the displacement reached.
inline bool evaluate(const PositionCase& c, Segments& s, const Tolerances& tol, double& p_end,
                     double* p_scale = nullptr) noexcept {
  State end;
  if (!integrate_checked(s, State{0.0, c.v0, c.a0}, box_for(c, tol), end, p_scale)) return false;
  if (std::abs(end.v - c.vf) > tol.v_final ||
      std::abs(end.a - c.af) > kFinalAccelerationFactor * tol.a)
    return false;
  p_end = end.p;
  return true;
}

// Already at the target, within rounding: the duration 0 is feasible. The acceleration's
// rounding is taken relative to its own magnitude, floored at one SI unit (not at the larger
// bound: 1e-11 of 1e4 m/s^2 accepted a start at a = 0 for a target at 5.7e-9 m/s^2); a start
// further off is the start's own arc of |af - a0| / j (a unique change), which ends at af.
//
// dp = pf - p0 carries the rounding of the positions themselves: a target an ulp from a
// start at 8e5 m (dp = 1.2e-10 m, a few ulps of p_scale) is at it. Planned as a motion, it
// was 0.0045 s long, and a synchronization that gave the DOF 2e-13 s left it short.
inline bool at_target(const PositionCase& c) noexcept {
  return std::abs(c.dp) <= p_tolerance(c, 0.0) + 4.0 * kUlp * c.p_scale &&
         std::abs(c.v0 - c.vf) <= tolerances(c, 0.0).v_final &&
         std::abs(c.a0 - c.af) <=
             kLimitTolerance * std::max({c.a_floor, std::abs(c.a0), std::abs(c.af)});
}

// Limits held and the target reached within tolerance.
inline bool evaluate_ok(const PositionCase& c, Segments& s, double T) noexcept {
  const Tolerances tol = tolerances(c, T);
  double p, scale;
  return evaluate(c, s, tol, p, &scale) &&
         reaches_dp(c, s, p, scale, [&c](double sc) { return p_tolerance(c, sc); });
}

// The none family's k = (2 j dv + a0^2 - af^2) / 2: its peaks are a1 = (m + k/m) / 2 and
// a5 = (k/m - m) / 2.
inline double none_k(const PositionCase& c) noexcept {
  return 0.5 * (2.0 * kJ * (c.vf - c.v0) + c.a0 * c.a0 - c.af * c.af);
}

// The cruise family: fastest change to (v_hi, 0), cruise, fastest change to (vf, af).
struct Cruise {
  Segments first, second;
  double t1{0.0}, t2{0.0}, d1{0.0}, d2{0.0};
  bool ok{false};
};

// The two velocity changes of the cruise family.
inline VelocityCase first_half(const PositionCase& c) noexcept {
  return {c.v0, c.a0, c.v_hi, 0.0, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
}
inline VelocityCase second_half(const PositionCase& c) noexcept {
  return {c.v_hi, 0.0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
}

// Their durations (HUGE_VAL: none) and which extremal each is: enough to tell whether a
// duration may cruise, before any profile is built.
struct HalfDurations {
  double t[2];
  bool upper[2];
  double total() const noexcept { return t[0] + t[1]; }
};

HalfDurations half_durations(const PositionCase& c) noexcept;

/// The cruise family's two halves at their fastest durations d (ok false: none). distances
/// false: d1 and d2 are left 0 (only step 1's cruise root needs them; step 2's extremals use
/// the halves' segments and durations alone).
Cruise cruise_halves(const PositionCase& c, const HalfDurations& d, bool distances = true) noexcept;

inline void cruise_segments(const Cruise& h, double cruise, Segments& out) noexcept {
  out.n = 0;
  for (int i = 0; i < h.first.n; ++i) out.add(h.first.s[i].duration, h.first.s[i].jerk);
  out.add(cruise, 0.0);
  for (int i = 0; i < h.second.n; ++i) out.add(h.second.s[i].duration, h.second.s[i].jerk);
}

/// The upper extremal of duration T: the candidate of largest final position (false: no
/// candidate keeps the limits and reaches (vf, af)).
bool upper_extremal(const PositionCase& c, const Cruise& h, double T, Segments& out,
                    double& p_end) noexcept;

/// A lower bound of the cruise family's duration (extremal_profiles.cpp).
double peak_bound(const PositionCase& c) noexcept;

// Both directions of one case, with the cruise halves computed once. distances false: the
// halves' distances d1, d2 are not worked out (for the extremals alone: step 2).
struct Prepared {
  PositionCase up, down;
  explicit Prepared(const PositionCase& c, bool distances = true) noexcept
      : up(c), down(mirrored(c)), distances_(distances) {}

  bool extremal(double T, bool upper, Segments& out, double& p_end) const noexcept {
    if (upper) return upper_extremal(up, halves(true, T), T, out, p_end);
    if (!upper_extremal(down, halves(false, T), T, out, p_end)) return false;
    for (int i = 0; i < out.n; ++i) out.s[i].jerk = -out.s[i].jerk;
    p_end = -p_end;
    return true;
  }

  // The cruise halves of a direction, worked out the first time a duration that may hold
  // them is asked for (none: an empty Cruise).
  const Cruise& halves(bool upper, double T) const noexcept {
    const int i = upper ? 0 : 1;
    if (!built_[i]) {
      const PositionCase& c = upper ? up : down;
      // A bound first: each half brings the acceleration to zero (at most j per time unit)
      // and changes the velocity at most at the larger acceleration bound.
      const double A = std::max(c.a_hi, -c.a_lo);
      const double bound = std::max(std::abs(c.a0) / kJ, std::abs(c.v_hi - c.v0) / A) +
                           std::max(std::abs(c.af) / kJ, std::abs(c.vf - c.v_hi) / A);
      if (T < (1.0 - kRangeWidening) * bound) return kNoCruise;
      if (T < (1.0 - kRangeWidening) * peak_bound(c)) return kNoCruise;
      if (!known_[i]) durations_[i] = half_durations(c), known_[i] = true;
      if (T < (1.0 - kRangeWidening) * durations_[i].total()) return kNoCruise;
      new (&cruise_[i].value) Cruise(cruise_halves(c, durations_[i], distances_));
      built_[i] = true;
    }
    return cruise_[i].value;
  }

 private:
  static const Cruise kNoCruise;
  // Storage left unwritten until built (a std::optional's flags, spread between the values,
  // had the constructor clear the whole object).
  union Unbuilt {
    Unbuilt() noexcept {}
    Cruise value;
  };
  static_assert(std::is_trivially_destructible_v<Cruise>);
  bool distances_;
  mutable bool built_[2]{false, false};
  mutable bool known_[2]{false, false};
  mutable Unbuilt cruise_[2];
  mutable HalfDurations durations_[2];
};

inline const Cruise Prepared::kNoCruise{};

}  // namespace steady::otg::detail
