#include "steps.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>

#include "brake.hpp"
#include "exactness.hpp"
#include "lower_order.hpp"
#include "position_solver.hpp"
#include "steady/otg/calculator.hpp"
#include "tolerances.hpp"
#include "velocity_solver.hpp"

namespace steady::otg::detail {

namespace {

// The units of acceleration, jerk and time (the larger acceleration bound, j_max, and
// their ratio): what normalize() starts from, and all step 2 needs to scale a profile that
// step 1 found.
struct Units {
  double a, j, t;
};

Units units(const Limits& l) noexcept {
  const double A = std::max(l.a_max, -l.a_min);
  return {A, l.j_max, A / l.j_max};
}

// Position: the position fields (dp, p_scale) and the velocity bounds too; the velocity
// interface's direct paths read no position field, and the velocity bounds only for a brake
// (direct_brake), and leave out their divisions.
// lean_case (below) repeats normalize, direct_brake's single ramp and velocity_case for the
// velocity interface's common cases, expression for expression: a change here is one there
// (test_direct_paths compares the two paths bit for bit).
template <bool Position = true>
Normalized normalize(const DofProblem& d) noexcept {
  Normalized n;
  const Limits& l = d.limits;
  n.position = d.interface == Interface::Position;
  const Units u = units(l);
  const double A = u.a;
  if (!(A > 0.0) || !(u.j > 0.0) || !(l.a_max > 0.0) || !(l.a_min < 0.0) || !(u.j < HUGE_VAL) ||
      (n.position && l.v_max == 0.0 && l.v_min == 0.0)) {
    n.trivial = true;  // as !detail::jerk_limited(d), without testing the common case twice
    return n;
  }
  n.j_unit = u.j;
  n.a_unit = A;
  n.t_unit = u.t;
  n.v_unit = A * n.t_unit;
  n.p_unit = n.v_unit * n.t_unit;
  n.start = {0.0, d.current.v / n.v_unit, d.current.a / n.a_unit};
  n.si_start = {0.0, d.current.v, d.current.a};
  if constexpr (Position) {
    n.bounds = {l.v_max / n.v_unit, l.v_min / n.v_unit, l.a_max / A, l.a_min / A, 1.0,
                n.position,         1.0 / n.v_unit};
  } else {
    n.bounds = {HUGE_VAL, -HUGE_VAL, l.a_max / A, l.a_min / A, 1.0, n.position, 1.0 / n.v_unit};
  }
  n.vf = d.target.v / n.v_unit;
  n.af = d.target.a / A;
  if constexpr (Position) {
    n.dp = (d.target.p - d.current.p) / n.p_unit;
    n.p_scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)}) / n.p_unit;
  }
  return n;
}

// The bounds the solvers get: the DOF's own, widened to contain exactly what lies inside
// them only up to a rounding. The brake hands on a state inside the limits up to 1e-12 of
// their scales (brake.cpp, inside_limits), and validation accepts a target whose arrival
// needs a velocity up to 1e-12 of vf beyond the band (problem.cpp). The solvers' own
// tolerances are of other kinds (durations, roots of 1e-12 in the acceleration), and such a
// start or target a rounding outside their box left a family, or a whole feasible interval,
// without a profile. Widened by at most those roundings, far inside the checks' 1e-9.
struct SolverBounds {
  double v_hi, v_lo, a_hi, a_lo;
};

inline SolverBounds solver_bounds(const Normalized& n, const State& s) noexcept {
  const detail::BrakeBounds& b = n.bounds;
  SolverBounds w{b.v_hi, b.v_lo, b.a_hi, b.a_lo};
  if (s.a > w.a_hi && s.a <= w.a_hi + detail::kBrakeInside) w.a_hi = s.a;
  if (s.a < w.a_lo && s.a >= w.a_lo - detail::kBrakeInside) w.a_lo = s.a;
  if (!n.position) return w;
  // The velocity reached when a is brought to zero at full jerk (kJ = 1 here), and the
  // velocity the target is arrived at from (vf + af |af| / 2), as validate() accepts it.
  const double up = s.a > 0.0 ? s.v + 0.5 * s.a * s.a : s.v;
  const double down = s.a < 0.0 ? s.v - 0.5 * s.a * s.a : s.v;
  const double need = n.vf + 0.5 * n.af * std::abs(n.af);
  if (!(up > w.v_hi || down < w.v_lo || need > w.v_hi || need < w.v_lo)) return w;
  const double scale = std::max({b.v_floor, std::abs(b.v_hi), std::abs(b.v_lo)});
  const double tol_v = detail::kBrakeInside * std::max(scale, std::abs(s.v));
  if (up > w.v_hi && up <= w.v_hi + tol_v) w.v_hi = up;
  if (down < w.v_lo && down >= w.v_lo - tol_v) w.v_lo = down;
  const double tol_f = detail::kTargetArrivalWidening * std::max(scale, std::abs(n.vf));
  if (n.af < 0.0 && need > w.v_hi && need <= w.v_hi + tol_f) w.v_hi = need;
  if (n.af > 0.0 && need < w.v_lo && need >= w.v_lo - tol_f) w.v_lo = need;
  return w;
}

detail::PositionCase position_case(const Normalized& n, const Brake& b) noexcept {
  const State& s = b.end;
  const SolverBounds w = solver_bounds(n, s);
  return {s.v,
          s.a,
          n.dp - s.p,
          n.vf,
          n.af,
          w.v_hi,
          w.v_lo,
          w.a_hi,
          w.a_lo,
          1.0 / n.p_unit,
          1.0 / n.v_unit,
          detail::kOneMicrosecond / n.t_unit,
          1.0 / n.a_unit,
          n.p_scale};
}

detail::VelocityCase velocity_case(const Normalized& n, const State& s) noexcept {
  const SolverBounds w = solver_bounds(n, s);
  return {s.v, s.a, n.vf, n.af, w.a_hi, w.a_lo, 1.0 / n.v_unit, 1.0 / n.a_unit};
}

// The brake's criterion for the velocity (v + a|a|/2j beyond the band) assumes the motion
// goes on until a = 0. A position target with a non-zero acceleration can be reached before
// that overshoot, from a start inside the box: the last arc of a plan that arrives with a
// large acceleration near a velocity bound is such a state, and re-planning from it must
// find that arc again. So for such a start the motion without brake is tried as well: its
// durations join the feasible set, and step 2 prefers it.
//
// Only when the target can be on such an arc at all: while a > 0, P = v + a^2 / 2j (the
// velocity reached if a fell at full jerk from now on) never decreases, its rate being
// a (1 + jerk / j) >= 0. So from a start with P beyond v_hi, a stays positive to the end
// (v = P > v_hi where it reached zero), and the target's own P is no smaller than the
// start's; mirrored for a < 0 below v_lo. On the plan's last arc (jerk -j) P is constant:
// compared with a margin far above its rounding.
//
// And only when the target is near enough to be reached before the overshoot. No jerk holds
// the velocity's rise back more than -j does: every motion has v(t) >= v0 + a0 t - j t^2 / 2,
// which passes v_hi (plus a margin far above the limits' tolerance) at t1. So a motion
// without brake ends by t1, having moved at most max(v_hi, -v_lo) t1. Mirrored for a < 0.
bool near_enough(const Normalized& n, double v_bound, double sign) noexcept {
  const detail::BrakeBounds& b = n.bounds;
  const double v0 = sign * n.start.v, a0 = sign * n.start.a, v_hi = sign * v_bound;
  const double w = detail::kBrakeSkipMargin *
                   std::max({b.v_floor, std::abs(b.v_hi), std::abs(b.v_lo), std::abs(v0)});
  const double room = v_hi - v0 + w;  // j = 1: v0 + a0 t - t^2 / 2 = v_hi + w
  const double d = a0 * a0 - 2.0 * room;
  if (!(room > 0.0 && d > 0.0)) return true;
  const double t1 = 2.0 * room / (a0 + std::sqrt(d));
  return std::abs(n.dp) <= (1.0 + detail::kBrakeSkipMargin) * std::max(b.v_hi, -b.v_lo) * t1;
}

bool brake_may_be_skipped(const Normalized& n, const Brake& brake) noexcept {
  const detail::BrakeBounds& b = n.bounds;
  const State& s = n.start;
  if (!(n.position && brake.n > 0 && s.v <= b.v_hi && s.v >= b.v_lo && s.a <= b.a_hi &&
        s.a >= b.a_lo)) {
    return false;
  }
  const double p0 = s.v + 0.5 * s.a * std::abs(s.a), pf = n.vf + 0.5 * n.af * std::abs(n.af);
  const double margin = detail::kBrakeSkipMargin * std::max({1.0, std::abs(p0), std::abs(pf)});
  if (s.a > 0.0 && p0 > b.v_hi) return pf >= p0 - margin && near_enough(n, b.v_hi, 1.0);
  if (s.a < 0.0 && p0 < b.v_lo) return pf <= p0 + margin && near_enough(n, b.v_lo, -1.0);
  return true;
}

// The DOF's brake (nullptr: the limits cannot be entered), from the set's note when this
// calculation has worked it out before.
const Brake* brake_of(const Normalized& n, DofWork& set) noexcept {
  BrakeNote& note = set.brake_note;
  if (!note.known) {
    const detail::BrakeUnits si{n.si_start, n.t_unit, n.j_unit, n.a_unit, n.v_unit, n.p_unit};
    note.ok = compute_brake(n.start, n.bounds, note.brake, n.position ? &si : nullptr);
    note.known = true;
  }
  return note.ok ? &note.brake : nullptr;
}

Brake no_brake(const Normalized& n) noexcept {
  Brake none;
  none.end = n.start;
  return none;
}

// Union of two feasible sets (false when it does not fit: a keeps its own then).
bool unite(FeasibleDurations& a, const FeasibleDurations& b) noexcept {
  DurationInterval all[2 * FeasibleDurations::kCapacity];
  std::size_t m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) all[m++] = a[i];
  for (std::size_t i = 0; i < b.size(); ++i) all[m++] = b[i];
  std::sort(all, all + m,
            [](const DurationInterval& x, const DurationInterval& y) { return x.lo < y.lo; });
  FeasibleDurations u;
  for (std::size_t i = 0; i < m; ++i) {
    if (!u.add(all[i].lo, all[i].hi)) return false;
  }
  a = u;
  return true;
}

// Puts the brake's segments before the profile step 1 found for the minimum (capacity
// permitting: it is dropped otherwise).
void with_brake(detail::MinimumProfile& m, const Brake& brake) noexcept {
  m.brake_n = 0;
  if (!m.valid || brake.n == 0) return;
  if (static_cast<std::size_t>(m.n + brake.n) > detail::MinimumProfile::kCapacity) {
    m.valid = false;
    return;
  }
  for (int i = m.n - 1; i >= 0; --i) {
    m.duration[i + brake.n] = m.duration[i];
    m.jerk[i + brake.n] = m.jerk[i];
  }
  for (int i = 0; i < brake.n; ++i) {
    m.duration[i] = brake.segments[i].duration;
    m.jerk[i] = brake.segments[i].jerk;
  }
  m.n = static_cast<std::uint8_t>(m.n + brake.n);
  m.brake_n = static_cast<std::uint8_t>(brake.n);
}

// A lower bound of the DOF's duration [s], for any motion that starts with its brake and
// then keeps the limits: a in [a_min, a_max] throughout, and v in [v_min, v_max] from the
// moment it enters that band (the brake may end outside it, heading in).
//   position: ending above v_max at v_b, the velocity falls at most at -a_min, so it takes at
//     least t_over = (v_b - v_max) / -a_min to enter, moving forward at least
//     d_over = (v_b^2 - v_max^2) / (2 (-a_min)) meanwhile; what is left beyond the target then
//     takes at least its length over max(v_max, -v_min). Mirrored below v_min. Ending inside
//     the band: the whole distance left at that speed.
//   velocity: the change left at the larger acceleration bound.
double duration_lower_bound(const DofProblem& d, const Normalized& n, const Brake& brake) noexcept {
  const Limits& l = d.limits;
  const double t_brake = brake.duration() * n.t_unit;
  const double v = brake.end.v * n.v_unit;
  if (!n.position) return t_brake + std::abs(d.target.v - v) / std::max(l.a_max, -l.a_min);
  const double left = (n.dp - brake.end.p) * n.p_unit;  // signed
  const double speed = std::max(l.v_max, -l.v_min);
  if (v > l.v_max) {
    const double t_over = (v - l.v_max) / -l.a_min;
    const double d_over = (v - l.v_max) * (v + l.v_max) / (2.0 * -l.a_min);
    return t_brake + t_over + std::max(0.0, d_over - left) / speed;
  }
  if (v < l.v_min) {
    const double t_over = (l.v_min - v) / l.a_max;
    const double d_over = (l.v_min - v) * -(v + l.v_min) / (2.0 * l.a_max);
    return t_brake + t_over + std::max(0.0, d_over + left) / speed;
  }
  return t_brake + std::abs(left) / speed;
}

// Step 1's failure to find a profile: an explicit ErrorDurationTooLong when the DOF's motion
// cannot fit the supported duration anyway (motions of astronomical length, such as a brake
// of a thousand hours that leaves the DOF 1e16 m from its target at millimetres per second,
// lose the solver's precision long before), else ErrorNumerical, a solver defect.
Result no_profile(const DofProblem& d, int k, const Normalized& n, const Brake& brake,
                  ErrorInfo& error) noexcept {
  const double bound = duration_lower_bound(d, n, brake);
  if (bound > kMaxDuration) {
    set_error(error, Result::ErrorDurationTooLong, k, bound,
              "DOF %d: the motion would last at least %.17g s, more than the supported %.17g s", k,
              bound, kMaxDuration);
    return Result::ErrorDurationTooLong;
  }
  set_error(error, Result::ErrorNumerical, k, d.target.p,
            "DOF %d: no profile found (a solver defect; please report the input)", k);
  return Result::ErrorNumerical;
}

// The brake cannot be computed: ErrorDurationTooLong when any motion into the limits takes
// longer than kMaxDuration anyway (a start far outside narrow limits: the brake would pass
// through velocities that leave a band of 1e-19 in its units below double precision), else
// ErrorNumerical.
Result no_brake_found(const DofProblem& d, int k, const Normalized& n, ErrorInfo& error) noexcept {
  const double bound = detail::entry_lower_bound(n.start, n.bounds) * n.t_unit;
  if (bound > kMaxDuration) {
    set_error(error, Result::ErrorDurationTooLong, k, bound,
              "DOF %d: entering the limits from (v %.17g, a %.17g) takes at least %.17g s, more "
              "than the supported %.17g s",
              k, d.current.v, d.current.a, bound, kMaxDuration);
    return Result::ErrorDurationTooLong;
  }
  set_error(error, Result::ErrorNumerical, k, d.current.v,
            "DOF %d: cannot bring (v %.17g, a %.17g) inside the limits", k, d.current.v,
            d.current.a);
  return Result::ErrorNumerical;
}

// A velocity DOF whose target lies on its start's own arc of full jerk, judged in SI. A target
// sampled off that arc after t has vf = v0 + a0 t + j t^2 / 2 to the rounding of the
// velocities, but af = a0 + j t only to the rounding of the accelerations, which over an arc
// of 1e-6 s at 2e4 m/s^2 is 1e-7 of the arc's change of a; in the solver's units each is
// rounded again, and its arc test (1e-12 of the velocities) lost such an arc: the minimum
// came out 6280 s instead of 1.1e-6 s. So the arc's duration is taken from the velocity,
// and the arc counts when it ends at af to the rounding of the accelerations (4 ulps of the
// larger). It then starts the set (an isolated duration: a profile of it exists, and step 1
// found the rest) and is the minimum's profile. Only for a start inside the limits (no
// brake): the arc keeps them, a moving linearly between a0 and af.
//
// The same for a target on the start's arc of zero jerk, a hold of a0 (with the ramp to af
// when af is a few ulps off a0): (v 0, a 7222 m/s^2 = a_max) to (5.3e-8 m/s, a_max) is a
// hold of 7.4e-12 s, where the solver, whose durations carry an ulp of its time unit
// (13,405 s here), found 6.0e-12 s and ended 1e-8 m/s short. A hold that keeps a at a bound
// is time-optimal; off it the fastest motion is shorter by j t^2 / 4 a0 of velocity, far
// below any rounding while the hold is within the solver's rounding of its minimum, and
// only then does a hold count (below, shorter_than).
struct OwnArc {
  Segment piece[2];  // SI; jerk 0 (the hold) or +-j_max
  int n{0};
  double duration() const noexcept {
    return n == 0 ? 0.0 : piece[0].duration + (n > 1 ? piece[1].duration : 0.0);
  }
};

// The arc (own.n > 0) when it is shorter than shorter_than, or above it by no more than the
// solver's rounding of it (16 ulps of its time unit or of itself): the full-jerk arc lasts
// |af - a0| / j to the rounding of the accelerations it ends at, and no motion changes a from
// a0 to af faster, so it is a lower bound of every motion to its target; a hold when it is
// such a lower bound to that rounding and known far more precisely (below). The minimum is
// known to that rounding only, and the arc or hold is then the minimum. (The full-jerk arc's
// own duration carries the rounding of v0 - vf: at 1.4e8 m/s, 1.5e-12 s of an arc of 2e-4 s,
// more than the solver's: shorter, it is taken as before.)
bool own_arc(const DofProblem& d, double shorter_than, OwnArc& own) noexcept {
  own.n = 0;
  const double a0 = d.current.a, af = d.target.a, da = af - a0;
  const Limits& l = d.limits;
  const double t_unit = std::max(l.a_max, -l.a_min) / l.j_max;
  const double rounding = 16.0 * kUlp * std::max(t_unit, shorter_than);
  const double within = shorter_than + rounding;
  const double v_scale = std::max({1.0, std::abs(d.current.v), std::abs(d.target.v)});
  auto reaches = [&](const State& e) {
    return std::abs(e.v - d.target.v) <= kVelocityReached * v_scale &&
           std::abs(e.a - af) <= 4.0 * kUlp * std::max(std::abs(a0), std::abs(af));
  };
  const double j = da >= 0.0 ? l.j_max : -l.j_max;
  if (da != 0.0) {
    // The root of j t^2 / 2 + a0 t + (v0 - vf) = 0 nearest da / j (the smaller in magnitude,
    // without cancellation).
    const double c = d.current.v - d.target.v, disc = a0 * a0 - 2.0 * j * c;
    if (disc >= 0.0) {
      const double q = a0 + std::copysign(std::sqrt(disc), a0 != 0.0 ? a0 : j);
      double t = q == 0.0 ? 0.0 : -2.0 * c / q;
      if (q != 0.0 && !(t > 0.0)) t = -q / j;  // the other root (a passing 0)
      // Also above the solver's minimum by no more than its rounding (within, above), where the
      // arc's duration, the rounding of v0 - vf over |q| / 2, is far more precise than that:
      // a start 3 ulps beyond a_min = -45810 m/s^2 (a time unit of 14,241 s) whose target lies
      // on its arc (4.7479389e-6 s, exact to the bit in SI) got the solver's minimum 9e-13 s
      // shorter than the arc, below |af - a0| / j, a normalization artifact whose profile
      // ended 4.2e-8 m/s off vf (prop-1700037-64518). An arc from 1.4e8 m/s, 1.6e-12 s above
      // the solver's minimum by its own rounding, was taken for it (prop-1700017-62971).
      const double arc_rounding =
          q == 0.0
              ? HUGE_VAL
              : 8.0 * kUlp * std::max(std::abs(d.current.v), std::abs(d.target.v)) / std::abs(q);
      // An arc of exactly the solver's minimum is left to the solver, as before: nothing is
      // above it to correct, and the direct paths (which ask own_arc whether to stand aside)
      // stay on for the targets that lie on their arc at the minimum itself (discrete problems:
      // a0 = -1, af = 1, v0 = vf, j = 1 took the general path at 2.5 times the time).
      const bool above_within = t > shorter_than && t < within && 16.0 * arc_rounding <= rounding;
      if (t > 0.0 && (t < shorter_than || above_within) && reaches(integrate(d.current, j, t))) {
        own.piece[0] = {t, j};
        own.n = 1;
        return true;
      }
    }
  }
  // The hold at the larger of |a0| and |af|, with the ramp between them before or after it.
  const bool first = std::abs(a0) >= std::abs(af);
  const double level = first ? a0 : af, t_r = std::abs(da) / l.j_max;
  if (level == 0.0) return false;
  const double ramp_dv = a0 * t_r + 0.5 * j * t_r * t_r;
  const double t_h = (d.target.v - d.current.v - ramp_dv) / level;
  // Beyond the solver's minimum only a hold that is a lower bound to that rounding: its ramp
  // within it, and the fastest motion's gain over the hold, j t^2 / 4 |a| of time, too.
  // And only where the hold, from the velocities in SI, is far more precise than that.
  const double t = t_h + t_r;
  const double own_rounding =
      4.0 * kUlp * std::max({std::abs(d.current.v), std::abs(d.target.v)}) / std::abs(level);
  // A hold at the bound the velocity changes towards is the fastest change itself (the ramp
  // to it before, or from it after: prop-1700018-93457, a ramp of 4.8e-7 s to a_max = 5e5
  // m/s^2 and a hold of 2.3e-6 s, where the solver's durations carry 1.6e-13 s).
  const double dv = d.target.v - d.current.v;
  const bool at_bound = (dv > 0.0 && level == l.a_max) || (dv < 0.0 && level == l.a_min);
  const bool bound =
      (at_bound || (t_r <= rounding && l.j_max * t * t <= 4.0 * std::abs(level) * rounding)) &&
      16.0 * own_rounding <= rounding;
  if (!(t_h > 0.0 && t < (bound ? within : shorter_than))) return false;
  const Segment hold{t_h, 0.0}, ramp{t_r, j};
  State e = d.current;
  own.n = 0;
  for (const Segment& piece : first ? std::array{hold, ramp} : std::array{ramp, hold}) {
    if (piece.duration == 0.0) continue;
    own.piece[own.n++] = piece;
    e = integrate(e, piece.jerk, piece.duration);
  }
  if (!reaches(e)) {
    own.n = 0;
    return false;
  }
  return true;
}

// The arc's duration when there is such an arc (own_arc), else 0.
double own_arc(const DofProblem& d, double shorter_than) noexcept {
  OwnArc own;
  return own_arc(d, shorter_than, own) ? own.duration() : 0.0;
}

void with_own_arc(const DofProblem& d, const Normalized& n, DofWork& out) noexcept {
  if (out.pending.n != 0) return;
  OwnArc own;
  if (!own_arc(d, out.minimum(), own)) return;
  const double t = own.duration();
  if (t < out.minimum()) {
    FeasibleDurations arc;
    arc.add(t, t);
    if (!unite(out, arc)) return;
  } else {
    // Within the solver's rounding above its minimum: the set starts at the arc.
    FeasibleDurations from;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (out[i].hi < t) continue;
      if (!from.add(std::max(out[i].lo, t), out[i].hi)) return;
    }
    if (from.size() == 0 || from[0].lo != t) {
      FeasibleDurations arc;
      arc.add(t, t);
      if (!unite(from, arc)) return;
    }
    static_cast<FeasibleDurations&>(out) = from;
  }
  detail::MinimumProfile& m = out.minimum_profile;
  m.n = static_cast<std::uint8_t>(own.n);
  m.brake_n = 0;
  for (int i = 0; i < own.n; ++i) {
    m.duration[i] = own.piece[i].duration / n.t_unit;
    m.jerk[i] = own.piece[i].jerk / n.j_unit;
  }
  m.for_duration = false;
  m.valid = true;
}

// Step 1 of one DOF: brake and feasible durations, in seconds from now, as much of them as
// mode asks (one_dof.hpp).
template <bool Prepared>
Result step1_sets(const DofProblem& d, int k, DofWork& out, detail::SetMode mode, ErrorInfo& error,
                  bool& trivial, const PreparedDof* prepared) noexcept {
  out.pending.n = 0;
  out.minimum_profile.valid = false;
  out.minimum_profile.for_duration = false;
  // The estimate's normalization when it made one (as step2 takes it).
  alignas(Normalized) unsigned char normalized[sizeof(Normalized)];
  const Normalized& n =
      Prepared ? prepared->n : *::new (static_cast<void*>(normalized)) Normalized(normalize(d));
  trivial = n.trivial;
  if (n.trivial) return detail::lower_order_feasible(d, k, out, error);  // the whole set
  const Brake* found_brake = brake_of(n, out);
  if (!found_brake) return no_brake_found(d, k, n, error);
  const Brake& brake = *found_brake;  // out.brake_note, kept when out is overwritten below
  const bool alternative = brake_may_be_skipped(n, brake);
  if (alternative && mode == detail::SetMode::Deferred) mode = detail::SetMode::Full;
  const bool ok = n.position ? detail::position_feasible(
                                   Prepared ? prepared->c : position_case(n, brake), out, mode)
                             : detail::velocity_feasible(velocity_case(n, brake.end), out, mode);
  with_brake(out.minimum_profile, brake);
  if (ok && !out.empty()) {
    out.scale(n.t_unit);
    out.shift(brake.duration() * n.t_unit);
    if (!n.position && brake.n == 0) with_own_arc(d, n, out);
  }
  if (alternative) {
    // Without the brake the set is bounded (long motions overshoot): the solver reports
    // that its last interval ends, which is no defect here. Often there is no such motion
    // at all (the start's acceleration carries it past the velocity bound before any
    // target can be met), and then no family has a root: the plan with the brake stands,
    // without the solver's last-resort search of the extremals (it costs ten times a
    // calculation, and found nothing in any such case of the property runs).
    DofWork direct;
    detail::position_feasible(position_case(n, no_brake(n)), direct, mode,
                              detail::LastResort::None);
    if (!direct.empty()) {
      direct.scale(n.t_unit);
      if (!ok || out.empty() ||
          (mode == detail::SetMode::MinimumOnly && direct.minimum() <= out.minimum())) {
        // The set and its notes are the plan's; the brake and the early-arrival allowance
        // (set by calculate()) stay the DOF's.
        const detail::BrakeNote note = out.brake_note;
        const double early = out.early;
        out = direct;
        out.brake_note = note;
        out.early = early;
      } else if (mode != detail::SetMode::MinimumOnly) {
        if (direct.minimum() <= out.minimum()) out.minimum_profile = direct.minimum_profile;
        // Its last interval is reported unbounded after one membership test beyond the
        // last boundary; without the brake long motions overshoot, so only its start is kept.
        FeasibleDurations bounded;
        for (std::size_t i = 0; i < direct.size(); ++i) {
          bounded.add(direct[i].lo, std::isinf(direct[i].hi) ? direct[i].lo : direct[i].hi);
        }
        unite(out, bounded);
      }
      return Result::Working;
    }
  }
  if (!ok || out.empty()) return no_profile(d, k, n, brake, error);
  return Result::Working;
}

// Appends normalized segments in SI units; false when the profile is full.
bool push_scaled(Profile& profile, const Segment* segments, int count,
                 const Normalized& n) noexcept {
  for (int i = 0; i < count; ++i) {
    if (!profile.push(segments[i].duration * n.t_unit, segments[i].jerk * n.j_unit)) return false;
  }
  return true;
}

// The solver durations t (after the brake) that the set's map to seconds, t * t_unit plus
// the brake's seconds (step1_sets: scale, then shift), takes to T: [bottom, top], the
// smallest with an image >= T and the largest with an image <= T (the two neighbours when
// no duration maps onto T exactly). t0 is T's quotient, which lies within a few roundings.
struct SolverDurations {
  double bottom, top;
};

SolverDurations solver_durations(double T, const Normalized& n, const Brake& brake,
                                 double t0) noexcept {
  const double t_brake = brake.duration() * n.t_unit;
  auto image = [&](double t) { return t * n.t_unit + t_brake; };
  // A bracket well beyond the roundings of the quotient, of the brake's seconds and of T.
  const double w = 16.0 * kUlp * (T / n.t_unit + brake.duration() + t0);
  const double lo = std::max(t0 - w, 0.0), hi = t0 + w;
  if (!(image(lo) <= T && image(hi) >= T)) return {t0, t0};
  // On durations >= 0 the bit patterns are ordered as the values: bisect on them.
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  auto value = [](std::uint64_t b) { return std::bit_cast<double>(b); };
  auto first_with = [&](auto&& pred) {  // the smallest t in [lo, hi] with pred(t) (pred(hi))
    std::uint64_t a = bits(lo), b = bits(hi);
    if (pred(value(a))) return value(a);
    while (b - a > 1) {
      const std::uint64_t m = a + (b - a) / 2;
      (pred(value(m)) ? b : a) = m;
    }
    return value(b);
  };
  const double bottom = first_with([&](double t) { return image(t) >= T; });
  const double above = first_with([&](double t) { return image(t) > T; });
  const double top = image(above) > T && above > lo ? std::nextafter(above, 0.0) : above;
  return {bottom, top};
}

// The largest (start) or smallest (!start) solver duration that the set's map to seconds
// takes to T, from T's quotient t0. Without a brake the map is t * t_unit, and they lie
// within an ulp or two of t0: stepped to. After a brake, bisected (solver_durations).
double boundary_duration(double T, const Normalized& n, const Brake& brake, double t0,
                         bool start) noexcept {
  if (brake.n > 0) {
    const SolverDurations pre = solver_durations(T, n, brake, t0);
    return start ? pre.top : pre.bottom;
  }
  double t = t0;
  for (int k = 0; k < 4; ++k) {
    const double next = std::nextafter(t, start ? HUGE_VAL : 0.0);
    if (start ? !(next * n.t_unit <= T) : !(next * n.t_unit >= T)) break;
    t = next;
  }
  return t;
}

State finish(Profile& profile, const DofProblem& d, const Normalized& n) noexcept {
  return detail::finish(profile, d, n.a_unit, n.j_unit);
}

}  // namespace

Result step1(const DofProblem& d, int k, DofWork& out, detail::SetMode mode, ErrorInfo& error,
             const PreparedDof* prepared) noexcept {
  bool trivial = false;
  // (Two instances: the one-DOF calculation's, without an estimate, tests no pointer.)
  const Result r = prepared ? step1_sets<true>(d, k, out, mode, error, trivial, prepared)
                            : step1_sets<false>(d, k, out, mode, error, trivial, nullptr);
  // A trivial DOF (lower_order.hpp) has its whole set either way.
  if (mode == SetMode::MinimumOnly && !trivial) {
    out.knowledge = SetKnowledge::MinimumOnly;
  } else {
    out.knowledge = mode == SetMode::Deferred ? SetKnowledge::Deferred : SetKnowledge::Complete;
  }
  return r;
}

double estimated_minimum(const DofProblem& d, DofWork& set) noexcept {
  const Normalized n = normalize(d);
  if (n.trivial) return 0.0;
  const Brake* brake = brake_of(n, set);
  if (!brake) return HUGE_VAL;
  return (brake->duration() + position_estimate(position_case(n, *brake))) * n.t_unit;
}

bool estimated_minimum(const DofProblem& d, DofWork& set, double& estimate,
                       PreparedDof& prepared) noexcept {
  Normalized& n = prepared.n;
  n = normalize(d);
  if (n.trivial) {
    estimate = 0.0;
    return false;
  }
  const Brake* brake = brake_of(n, set);
  if (!brake) {
    estimate = HUGE_VAL;
    return false;
  }
  prepared.c = position_case(n, *brake);
  estimate = (brake->duration() + position_estimate(prepared.c)) * n.t_unit;
  return true;
}

Result resolve_step1(const DofProblem& d, int k, DofWork& out, double t_from,
                     ErrorInfo& error) noexcept {
  out.knowledge = SetKnowledge::Complete;
  if (out.pending.n == 0) return Result::Working;
  const Normalized n = normalize(d);
  const Brake* found_brake = brake_of(n, out);
  if (!found_brake) return Result::ErrorNumerical;  // step 1 explained it
  const Brake& brake = *found_brake;
  const double t_brake = brake.duration() * n.t_unit;
  if (out.pending.t[out.pending.n - 1] * n.t_unit + t_brake <= t_from) {
    out.pending.n = 0;  // every boundary lies before t_from: [minimum, inf) is the answer
    return Result::Working;
  }
  if (!detail::position_resolve(position_case(n, brake), out, (t_from - t_brake) / n.t_unit) ||
      out.empty()) {
    return no_profile(d, k, n, brake, error);
  }
  out.scale(n.t_unit);
  out.shift(t_brake);
  return Result::Working;
}

// The profile ends at the target within the precision promised (the solver may accept a
// unique velocity change a little off: position_step1.cpp).
Step2Result step2(const DofProblem& d, int k, const Step2Request& request, DofWork& set,
                  Profile& profile) noexcept {
  const double T = request.duration;
  const MinimumProfile* found = request.minimum_profile;
  ErrorInfo* error = request.explain;
  Step2Result out{Result::Working, State{}};
  profile.reset(d.current);
  bool kept_off_af = false;  // the kept profile fits but ends off af: the fallback
  // The kept profile of the minimum, pushed in SI (false: it does not fit the profile).
  auto push_kept = [&](const Units& u) {
    for (int i = 0; i < found->n; ++i) {
      if (!profile.push(found->duration[i] * u.t, found->jerk[i] * u.j)) return false;
      if (i + 1 == found->brake_n) profile.mark_brake();
    }
    return true;
  };
  if (found && found->valid) {  // only the jerk-limited solvers keep one
    // The units alone (a valid profile means the DOF was not trivial).
    const Units u = units(d.limits);
    // A profile made for one duration after the brake: only when T gives exactly that one.
    const double t_brake =
        found->brake_n == 0 ? 0.0
                            : found->duration[0] + (found->brake_n > 1 ? found->duration[1] : 0.0);
    bool fits = !found->for_duration ||
                std::max(T / u.t - t_brake, 0.0) == found->duration[MinimumProfile::kDurationSlot];
    if (fits && d.interface == Interface::Position) {
      // Only a profile that ends at af to a few roundings (as step 2's own, ends_at_af below):
      // step 1's family root leaves a plateau's last ramp a rounding of the root short (after
      // a plateau of 1e7 time units, 9e-10 of the bound: 1.7e-10 m/s^2 off af), where step 2's
      // extremal of that duration ends at af itself. The kept one stays the fallback.
      const double a0 = d.current.a / u.a, af = d.target.a / u.a;
      double a = a0;
      for (int i = 0; i < found->n; ++i) a += found->jerk[i] * found->duration[i];
      kept_off_af =
          !(std::abs(a - af) <= 16.0 * kUlp * std::max({1.0, std::abs(a0), std::abs(af)}));
      fits = !kept_off_af;
    }
    for (int i = 0; i < found->n && fits; ++i) {
      fits = profile.push(found->duration[i] * u.t, found->jerk[i] * u.j);
      if (i + 1 == found->brake_n) profile.mark_brake();
    }
    if (fits) {
      out.end = finish(profile, d, u.a, u.j);
      return out;
    }
    profile.reset(d.current);
  }
  // The estimate's normalization when it made one (the same function of d), else made here.
  // (Bytes, not a Normalized: its default initializers would be stores for nothing.)
  alignas(Normalized) unsigned char normalized[sizeof(Normalized)];
  const Normalized& n = request.prepared
                            ? request.prepared->n
                            : *::new (static_cast<void*>(normalized)) Normalized(normalize(d));
  if (n.trivial) {
    out.result = lower_order_profile(d, k, T, profile, error, out.end);
    return out;
  }
  const Brake* found_brake = brake_of(n, set);
  if (!found_brake) {
    out.result = error ? no_brake_found(d, k, n, *error) : Result::ErrorNumerical;
    return out;
  }
  const Brake& brake = *found_brake;
  if (brake_may_be_skipped(n, brake)) {
    // Without the brake when a motion of duration T reaches the target directly.
    Segment main[2 * Profile::kCapacity];
    const int count = detail::position_profile(position_case(n, no_brake(n)), T / n.t_unit, main);
    const bool fits = count >= 0 && push_scaled(profile, main, count, n);
    if (fits && reaches_target(d, profile.final_state())) {
      out.end = finish(profile, d, n);
      return out;
    }
    profile.reset(d.current);
  }
  push_scaled(profile, brake.segments, brake.n, n);
  profile.mark_brake();
  const double t_main = std::max(T / n.t_unit - brake.duration(), 0.0);
  Segment main[2 * Profile::kCapacity];
  // (The estimate's solver case is position_case(n, brake) for this brake: the calculation's
  // brake note, which both read.)
  auto solve = [&](double t) {
    if (!n.position) return detail::velocity_profile(velocity_case(n, brake.end), t, main);
    if (request.prepared) return detail::position_profile(request.prepared->c, t, main);
    return detail::position_profile(position_case(n, brake), t, main);
  };
  // The main profile's final acceleration is af to a few roundings (bounds of order one).
  auto ends_at_af = [&](int m) {
    double a = brake.end.a;
    for (int i = 0; i < m; ++i) a += main[i].jerk * main[i].duration;
    return std::abs(a - n.af) <=
           16.0 * kUlp * std::max({1.0, std::abs(brake.end.a), std::abs(n.af)});
  };
  // A velocity DOF asked for exactly its minimum: that one's profile (velocity_minimum_main,
  // as step 1 keeps it), whichever solver duration the quotient gives.
  int count = -1;
  bool minimum = false;
  if (!n.position && !set.empty() && T == set.minimum()) {
    const VelocityCase c = velocity_case(n, brake.end);
    const VelocityMinimum fastest = velocity_minimum(c);
    minimum = fastest.T != HUGE_VAL && fastest.T * n.t_unit + brake.duration() * n.t_unit == T;
    if (minimum) count = velocity_minimum_main(c, fastest, main);
  }
  if (!minimum) count = solve(t_main);
  if (n.position && !(count >= 0 && ends_at_af(count))) {
    // T at a boundary of the set, as step 1 mapped it to seconds: the solver duration of
    // that boundary lies among those T stands for, and the quotient may miss it by an ulp,
    // or after a brake by ulps of the brake's length (a brake of 1e9 units put it 2e-7 below
    // a minimum that is the fastest velocity change, which has no profile below it; without
    // a brake, an ulp below left an extremal with its last arc 9e-10 short). An interval's
    // start is taken at the largest of them, its end at the smallest.
    for (std::size_t i = 0; i < set.size(); ++i) {
      const bool lo = T == set[i].lo, hi = T == set[i].hi;
      if (!lo && !hi) continue;
      const double t = boundary_duration(T, n, brake, t_main, lo);
      if (t == t_main) break;
      Segment kept[2 * Profile::kCapacity];
      std::copy(main, main + std::max(count, 0), kept);
      const int at_boundary = solve(t);
      if (at_boundary >= 0 && (count < 0 || ends_at_af(at_boundary))) {
        count = at_boundary;
      } else {
        std::copy(kept, kept + std::max(count, 0), main);
      }
      break;
    }
  }
  if (count < 0 && request.neighbours) {
    // T stands for every solver duration that step 1's set maps onto it: the one step 1
    // found may lie an ulp above T's quotient, where no profile is shorter.
    const SolverDurations pre = solver_durations(T, n, brake, t_main);
    if (pre.top != t_main) count = solve(pre.top);
    if (count < 0 && pre.bottom != t_main && pre.bottom != pre.top) count = solve(pre.bottom);
  }
  if (count < 0 && kept_off_af) {
    // No profile of T but the kept one (an isolated duration of 2.4e-14 s, whose extremals
    // step 2 cannot rebuild): it stands.
    profile.reset(d.current);
    const Units u = units(d.limits);
    if (push_kept(u)) {
      out.end = finish(profile, d, u.a, u.j);
      return out;
    }
    profile.reset(d.current);
  }
  if (count < 0) {
    if (error) {
      set_error(*error, Result::ErrorNumerical, k, T,
                "DOF %d: no profile of duration %.17g s (a solver defect; please report)", k, T);
    }
    out.result = Result::ErrorNumerical;
    return out;
  }
  if (!push_scaled(profile, main, count, n)) {
    if (error) {
      set_error(*error, Result::ErrorNumerical, k, T, "DOF %d: profile capacity exceeded", k);
    }
    out.result = Result::ErrorNumerical;
    return out;
  }
  out.end = finish(profile, d, n);
  if (kept_off_af && !reaches_target(d, out.end)) {
    // The kept profile, off af by more than a few roundings only, stands.
    profile.reset(d.current);
    const Units u = units(d.limits);
    if (push_kept(u)) out.end = finish(profile, d, u.a, u.j);
  }
  return out;
}

// The brake of a velocity DOF normalized by normalize<false> (into brake; false: none found),
// as compute_brake gives it with the whole bounds: a start inside the limits (for the velocity
// interface the acceleration alone is tested) needs none, and the velocity bounds are worked
// out only for one outside, where compute_brake may read them.
bool direct_brake(const DofProblem& d, Normalized& n, Brake& brake) noexcept {
  if (inside_limits(n.start, n.bounds)) {
    brake.n = 0;
    brake.end = n.start;
    return true;
  }
  // An acceleration beyond a bound: compute_brake's ramp back at full jerk to that bound (for
  // the velocity interface its level; the roots of a(t) at the other levels lie beyond the
  // ramp's end, and that end is its first candidate), when the ramp's end is inside. The
  // same duration and end, bit for bit (-(x) / j and (-x) / j are the same division).
  const State& s = n.start;
  const BrakeBounds& b = n.bounds;
  const bool above = s.a > b.a_hi;
  if (above || s.a < b.a_lo) {
    const double jerk = above ? -b.j : b.j;
    const double t = std::max(((above ? b.a_hi : b.a_lo) - s.a) / jerk, 0.0);
    const State end = integrate(s, jerk, t);
    if (t > 0.0 && inside_limits(end, b)) {
      brake.segments[0] = {t, jerk};
      brake.n = 1;
      brake.end = end;
      return true;
    }
  }
  n.bounds.v_hi = d.limits.v_max / n.v_unit;
  n.bounds.v_lo = d.limits.v_min / n.v_unit;
  return compute_brake(n.start, n.bounds, brake);
}

// finish_velocity (exactness.hpp) for a velocity DOF's profile: the same profile, final
// velocity and acceleration. Every arc is entered with |a| at most a_passed, the larger of
// |a0| and a_unit (the velocity interface's brake ramps a back to a bound and may hold it there;
// the solver keeps a within the bounds up to its widening of 1e-12), so with a_passed^2 / j
// below half kNoFarTurn no turn is split; and make_hold_exact corrects only a hold of 1 s or
// more. Without a turn (and without steps) one pass integrates the final state (as
// make_hold_exact integrates it) and finds the first of the longest zero-jerk segments if it is
// 1 s or longer (make_hold_exact's hold then), and only such a hold goes on to the correction
// (correct_velocity_hold), without make_hold_exact's own pass. That pass is made as the
// segments are pushed (DirectPass).
// The pass of finish_direct, made while the segments are pushed (DirectPass::push): the
// final state and the hold from the values pushed, without reading the profile back.
struct DirectPass {
  bool turns;  // finish_velocity's turns: the general finish (after the pushes) instead
  double v, a, v_hold{0.0}, a_hold{0.0};
  double longest{0x1.fffffffffffffp-1};  // below 1 by an ulp: a hold is one of 1 s or more
  std::size_t hold{SIZE_MAX};

  DirectPass(const Profile& profile, double a_unit, double j_unit, double a0) noexcept
      : turns(!(std::max(std::abs(a0), a_unit) * std::max(std::abs(a0), a_unit) <=
                0.5 * kNoFarTurn * j_unit)),
        v(profile.start().v),
        a(profile.start().a) {}

  // Profile::push, and the pass's step for the segment pushed (as finish_direct's loop takes
  // it from the profile: the same values, the dropped empty segments left out).
  bool push(Profile& profile, double t, double jerk) noexcept {
    if (!(t > 0.0)) return true;
    if (!profile.push(t, jerk)) return false;
    if (jerk == 0.0 && t > longest) {
      hold = profile.size() - 1;
      longest = t;
      v_hold = v;
      a_hold = a;
    }
    v = v + t * (a + t * jerk / 2.0);
    a = a + t * jerk;
    return true;
  }

  // finish_direct's result (the profile has no steps: only pushes made it).
  State finish(Profile& profile, double vf, double a_unit, double j_unit) const noexcept {
    if (turns) return finish_velocity(profile, vf, a_unit, j_unit, true);
    if (hold == SIZE_MAX) return {0.0, v, a};
    return correct_velocity_hold(profile, hold, {0.0, v, a}, {0.0, v_hold, a_hold}, vf, a_unit,
                                 j_unit);
  }
};

// The solver's case of a velocity DOF that is jerk-limited (normalize's test) and starts inside
// its acceleration bounds (inside_limits: no brake) or beyond one, with the brake of a single
// ramp back to it (direct_brake's first), as normalize, direct_brake and velocity_case make
// them, with the units of time and acceleration; false for any other DOF (the outputs
// unspecified).
bool lean_case(const DofProblem& d, VelocityCase& c, double& t_unit, double& a_unit,
               Brake& brake) noexcept {
  const Limits& l = d.limits;
  const double A = std::max(l.a_max, -l.a_min);
  if (!(A > 0.0 && l.j_max > 0.0 && l.a_max > 0.0 && l.a_min < 0.0 && l.j_max < HUGE_VAL)) {
    return false;
  }
  t_unit = A / l.j_max;
  a_unit = A;
  const double v_unit = A * t_unit;
  const double a_hi = l.a_max / A, a_lo = l.a_min / A;
  const State start{0.0, d.current.v / v_unit, d.current.a / A};
  brake.n = 0;
  brake.end = start;
  if (!(start.a <= a_hi + kBrakeInside && start.a >= a_lo - kBrakeInside)) {
    const bool above = start.a > a_hi;
    const double jerk = above ? -1.0 : 1.0;
    const double t = std::max(((above ? a_hi : a_lo) - start.a) / jerk, 0.0);
    const State end = integrate(start, jerk, t);
    if (!(t > 0.0 && end.a <= a_hi + kBrakeInside && end.a >= a_lo - kBrakeInside)) return false;
    brake.segments[0] = {t, jerk};
    brake.n = 1;
    brake.end = end;
  }
  const State& e = brake.end;
  c = {e.v, e.a, d.target.v / v_unit, d.target.a / A, a_hi, a_lo, 1.0 / v_unit, 1.0 / A};
  if (e.a > a_hi && e.a <= a_hi + kBrakeInside) c.a_hi = e.a;  // solver_bounds
  if (e.a < a_lo && e.a >= a_lo - kBrakeInside) c.a_lo = e.a;
  return true;
}

// As step1_sets and step2 compute it for a velocity DOF asked for its minimum: the minimum
// is the smallest boundary candidate (velocity_minimum, as velocity_feasible takes it), in
// seconds as the set's scale() and shift() make it; step 2 takes step 1's kept profile of the
// minimum (velocity_minimum_main) after the brake, and makes the same one when none is kept.
//
// The case from lean_case where it has it, without the normalized DOF's structure; a minimum
// in closed form pushed directly (push drops the empty segments, as velocity_minimum_profile
// does).
bool velocity_direct(const DofProblem& d, Profile& profile, double& T) noexcept {
  VelocityCase c;
  Brake brake;
  double t_unit, a_unit;
  if (!lean_case(d, c, t_unit, a_unit, brake)) {
    Normalized n = normalize<false>(d);
    if (n.trivial) return false;
    if (!direct_brake(d, n, brake)) return false;
    c = velocity_case(n, brake.end);
    t_unit = n.t_unit;
    a_unit = n.a_unit;
  }
  const double j = d.limits.j_max;  // the jerk unit
  const VelocityMinimum fastest = velocity_minimum(c);
  if (fastest.T == HUGE_VAL) return false;
  const double t_brake = brake.duration();
  T = fastest.T * t_unit + t_brake * t_unit;
  if (!(T <= kMaxDuration)) return false;
  // A target on the start's own arc or hold is step 1's (with_own_arc): the general path's.
  // velocity_minimum rules it out where it can.
  if (brake.n == 0 && fastest.own_arc && own_arc(d, T) != 0.0) return false;
  profile.reset(d.current);
  DirectPass pass(profile, a_unit, j, d.current.a);
  for (int i = 0; i < brake.n; ++i) {
    pass.push(profile, brake.segments[i].duration * t_unit, brake.segments[i].jerk * j);
  }
  profile.mark_brake();
  // Step 1's kept profile, the minimum's (velocity_minimum_main).
  if (fastest.closed) {
    pass.push(profile, fastest.t1 * t_unit, fastest.jerk * j);
    pass.push(profile, fastest.hold * t_unit, 0.0 * j);
    pass.push(profile, fastest.t3 * t_unit, -fastest.jerk * j);
  } else {
    Segment main[2 * Profile::kCapacity];
    const int count = velocity_profile(c, fastest.T, main);
    if (count < 0) return false;
    for (int i = 0; i < count; ++i) {
      if (!pass.push(profile, main[i].duration * t_unit, main[i].jerk * j)) return false;
    }
  }
  // The final position is not needed: reaches_target looks at a velocity DOF's v and a alone.
  return reaches_target(d, pass.finish(profile, d.target.v, a_unit, j));
}

// As step1_sets for a velocity DOF in SetMode::Full (velocity_feasible keeps no minimum
// profile then, so with_brake adds nothing).
bool velocity_direct_set(const DofProblem& d, DofWork& set, VelocityDirect& v, double& minimum,
                         bool& unbounded) noexcept {
  if (lean_case(d, v.c, v.t_unit, v.a_unit, v.brake)) {
    v.j_unit = d.limits.j_max;
  } else {
    Normalized n = normalize<false>(d);
    if (n.trivial) return false;
    if (!direct_brake(d, n, v.brake)) return false;
    v.c = velocity_case(n, v.brake.end);
    v.t_unit = n.t_unit;
    v.a_unit = n.a_unit;
    v.j_unit = n.j_unit;
  }
  const VelocityCase& c = v.c;
  const double t_brake = v.brake.duration() * v.t_unit;
  unbounded = !((c.a0 > 0.0 && c.af > 0.0) || (c.a0 < 0.0 && c.af < 0.0));
  if (unbounded) {
    // No duration after the minimum can be blocked (velocity_solver.cpp, may_block): the set
    // is [minimum, inf), the minimum the smallest boundary candidate, as velocity_feasible
    // builds it then; in seconds as scale() and shift() make it.
    v.fastest = velocity_minimum(c);
    v.fastest_known = true;
    if (v.fastest.T == HUGE_VAL) return false;
    minimum = v.fastest.T * v.t_unit + t_brake;
    v.minimum = minimum;
    // A target on the start's own arc or hold is step 1's (with_own_arc): the general path's.
    // velocity_minimum rules it out where it can.
    return v.brake.n != 0 || !v.fastest.own_arc || own_arc(d, minimum) == 0.0;
  }
  v.fastest_known = false;
  set.pending.n = 0;
  if (!velocity_feasible(c, set, SetMode::Full) || set.empty()) return false;
  set.scale(v.t_unit);
  set.shift(t_brake);
  minimum = set.minimum();
  v.minimum = minimum;
  // A target on the start's own arc or hold is step 1's (with_own_arc): the general path's.
  return v.brake.n != 0 || no_own_arc(c) || own_arc(d, minimum) == 0.0;
}

// As step2 without a kept profile: the brake, then the velocity solver's profile of the rest
// (the fastest one in closed form for the DOF's minimum).
bool velocity_direct_profile(const DofProblem& d, const VelocityDirect& v, double T,
                             Profile& profile) noexcept {
  Segment main[2 * Profile::kCapacity];
  int count = -1;
  bool minimum = false;
  if (T == v.minimum) {  // as step2 decides it
    const VelocityMinimum fastest = v.fastest_known ? v.fastest : velocity_minimum(v.c);
    minimum = fastest.T != HUGE_VAL && fastest.T * v.t_unit + v.brake.duration() * v.t_unit == T;
    if (minimum) count = velocity_minimum_main(v.c, fastest, main);
  }
  if (!minimum) {
    count = velocity_profile(v.c, std::max(T / v.t_unit - v.brake.duration(), 0.0), main);
  }
  if (count < 0) return false;
  // The units in locals: the profile's stores could alias v's, which would be read again after
  // each push.
  const double t_unit = v.t_unit, j_unit = v.j_unit;
  profile.reset(d.current);
  DirectPass pass(profile, v.a_unit, j_unit, d.current.a);
  for (int i = 0; i < v.brake.n; ++i) {
    pass.push(profile, v.brake.segments[i].duration * t_unit, v.brake.segments[i].jerk * j_unit);
  }
  profile.mark_brake();
  for (int i = 0; i < count; ++i) {
    if (!pass.push(profile, main[i].duration * t_unit, main[i].jerk * j_unit)) return false;
  }
  return reaches_target(d, pass.finish(profile, d.target.v, v.a_unit, j_unit));
}

Result misses_target(const DofProblem& d, int k, const Profile& pr, ErrorInfo& error) noexcept {
  double scale_p = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
  double scale_v = std::max({1.0, std::abs(d.current.v), std::abs(d.target.v)});
  State e = pr.start();  // integrated as Profile::final_state does
  for (std::size_t i = 0; i < pr.size(); ++i) {
    if (pr.has_steps()) e = pr.enter(i, e);
    e = integrate(e, pr[i].jerk, pr[i].duration);
    scale_p = std::max(scale_p, std::abs(e.p));
    scale_v = std::max(scale_v, std::abs(e.v));
  }
  if (pr.has_steps()) e = pr.enter(pr.size(), e);
  const bool off =
      (d.interface == Interface::Position &&
       !(std::abs(e.p - d.target.p) <= detail::kLastCheck * scale_p)) ||
      !(std::abs(e.v - d.target.v) <= detail::kLastCheck * scale_v) ||
      !(std::abs(e.a - d.target.a) <= detail::kLastCheck * std::max(1.0, std::abs(d.target.a)));
  if (!off) return Result::Working;
  set_error(error, Result::ErrorNumerical, k, e.p,
            "DOF %d: the planned motion ends at (%.17g, %.17g, %.17g), not at the target "
            "(a solver defect; please report the input)",
            k, e.p, e.v, e.a);
  return Result::ErrorNumerical;
}

}  // namespace steady::otg::detail
