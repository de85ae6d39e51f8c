#pragma once
// Internal: the brake pre-profile. From a state outside the limits (|a| beyond its bound,
// |v| beyond its bound, or an acceleration that makes the velocity overshoot unavoidably),
// ramp the acceleration at full jerk towards the bound that helps, hold it there, and stop
// at the first instant the state is inside the set from which the limits can be held:
//   a in [a_lo, a_hi],  v + a^2/(2j) <= v_hi when a > 0,  v - a^2/(2j) >= v_lo when a < 0,
//   v in [v_lo, v_hi].
// At most two segments. The velocity interface only brings the acceleration back.

#include "steady/otg/state.hpp"

namespace steady::otg::detail {

struct BrakeBounds {
  double v_hi, v_lo, a_hi, a_lo, j;
  bool check_velocity;    // false for the velocity interface
  double v_floor{1e-12};  // one SI unit of velocity in these units (tolerance floor)
};

/// A brake pre-profile (below), in the DOF's solver units: at most two segments.
struct Brake {
  Segment segments[2]{};
  int n{0};
  State end{};
  double duration() const noexcept {
    return n == 0 ? 0.0 : segments[0].duration + (n > 1 ? segments[1].duration : 0.0);
  }
};

/// The SI units the brake's segments are handed on in (durations times t, jerks times j), and
/// the start in SI with p = 0. Every consumer integrates the SI segments one after the other,
/// and over a hold of hours that integration's rounding of the ramp's end acceleration (an ulp
/// of a start far beyond the bound) grows into 1e-9 of the velocity band: with these, the
/// brake's hold and end state are those the consumers integrate, normalized.
struct BrakeUnits {
  State start;  // SI, p = 0
  double t, j, a, v, p;
};

/// True when (v, a) lies inside the limits in the sense above, to the rounding of v + a|a|/2j
/// (a few ulps of |v| and a^2 / 2j) beyond 1e-12 of the band: for the start, which is exact.
bool inside_limits(const State& s, const BrakeBounds& b) noexcept;

/// Computes the brake from s; false if the limits cannot be entered (a velocity band too
/// narrow for the acceleration bound, or too narrow for double precision at the velocities
/// the brake passes through). With si, the hold and the end state are planned from the state
/// the consumers integrate in SI (BrakeUnits).
bool compute_brake(const State& s, const BrakeBounds& b, Brake& out,
                   const BrakeUnits* si = nullptr) noexcept;

/// A lower bound of the time any motion from s takes to enter the limits (a position DOF's
/// velocity band included when b.check_velocity), in b's units: for explaining a brake that
/// cannot be computed.
double entry_lower_bound(const State& s, const BrakeBounds& b) noexcept;

}  // namespace steady::otg::detail
