#include "steady/otg/calculator.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "brake.hpp"
#include "lower_order.hpp"
#include "position_limits.hpp"
#include "position_solver.hpp"
#include "tolerances.hpp"
#include "velocity_solver.hpp"

namespace steady::otg {

namespace {

using detail::Brake;
using detail::BrakeBounds;

// One DOF in normalized units: jerk 1 and the larger acceleration bound 1, positions
// relative to the start. Keeps every solver's numbers of order one whatever the SI
// magnitudes (limits from 1e-4 to 1e6).
struct Normalized {
  double t_unit{1.0}, a_unit{1.0}, v_unit{1.0}, p_unit{1.0}, j_unit{1.0};
  State start;  // normalized, p = 0
  detail::BrakeBounds bounds{};
  double vf{0.0}, af{0.0}, dp{0.0};
  bool position{true};
  // Not for the jerk-limited solvers (lower_order.hpp, jerk_limited): an unbounded jerk or a
  // zero limit. Nothing else of Normalized is set then.
  bool trivial{false};
};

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
  n.bounds = {l.v_max / n.v_unit, l.v_min / n.v_unit, l.a_max / A, l.a_min / A, 1.0,
              n.position,         1.0 / n.v_unit};
  n.vf = d.target.v / n.v_unit;
  n.af = d.target.a / A;
  n.dp = (d.target.p - d.current.p) / n.p_unit;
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
          (n.dp - s.p) - b.end_p_low,
          n.vf,
          n.af,
          w.v_hi,
          w.v_lo,
          w.a_hi,
          w.a_lo,
          1.0 / n.p_unit,
          1.0 / n.v_unit,
          detail::kOneMicrosecond / n.t_unit,
          1.0 / n.a_unit};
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

// The DOF's brake (nullptr: the limits cannot be entered), from its note when this
// calculation has worked it out before; notes may be null (nothing kept).
const Brake* brake_of(const Normalized& n, CalculationScratch* notes, Brake& local) noexcept {
  if (!notes) return detail::compute_brake(n.start, n.bounds, local) ? &local : nullptr;
  detail::BrakeNote& note = notes->brake_note;
  if (!note.known) {
    note.ok = detail::compute_brake(n.start, n.bounds, note.brake);
    note.known = true;
  }
  return note.ok ? &note.brake : nullptr;
}

// An estimate of a position DOF's minimum duration [s] (its order among the DOFs is what
// counts): the brake, then position_estimate.
double estimated_minimum(const DofProblem& d, CalculationScratch& notes) noexcept {
  const Normalized n = normalize(d);
  if (n.trivial) return 0.0;
  Brake local;
  const Brake* brake = brake_of(n, &notes, local);
  if (!brake) return HUGE_VAL;
  return (brake->duration() + detail::position_estimate(position_case(n, *brake))) * n.t_unit;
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
  const double left = ((n.dp - brake.end.p) - brake.end_p_low) * n.p_unit;  // signed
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

// Step 1 of one DOF: brake and feasible durations, in seconds from now, as much of them as
// mode asks (one_dof.hpp).
Result step1_sets(const DofProblem& d, int k, CalculationScratch& out, detail::SetMode mode,
                  ErrorInfo& error, bool& trivial) noexcept {
  out.pending.n = 0;
  out.minimum_profile.valid = false;
  out.minimum_profile.main_duration = -1.0;
  const Normalized n = normalize(d);
  trivial = n.trivial;
  if (n.trivial) return detail::lower_order_feasible(d, k, out, error);  // the whole set
  Brake local;
  const Brake* found_brake = brake_of(n, &out, local);
  if (!found_brake) return no_brake_found(d, k, n, error);
  const Brake& brake = *found_brake;  // out.brake_note, kept when out is overwritten below
  const bool alternative = brake_may_be_skipped(n, brake);
  if (alternative && mode == detail::SetMode::Deferred) mode = detail::SetMode::Full;
  const bool ok = n.position ? detail::position_feasible(position_case(n, brake), out, mode)
                             : detail::velocity_feasible(velocity_case(n, brake.end), out, mode);
  with_brake(out.minimum_profile, brake);
  if (ok && !out.empty()) {
    out.scale(n.t_unit);
    out.shift(brake.duration() * n.t_unit);
  }
  if (alternative) {
    // Without the brake the set is bounded (long motions overshoot): the solver reports
    // that its last interval ends, which is no defect here. Often there is no such motion
    // at all (the start's acceleration carries it past the velocity bound before any
    // target can be met), and then no family has a root: the plan with the brake stands,
    // without the solver's last-resort search of the extremals (it costs ten times a
    // calculation, and found nothing in any such case of the property runs).
    CalculationScratch direct;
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

Result step1(const DofProblem& d, int k, CalculationScratch& out, detail::SetMode mode,
             ErrorInfo& error) noexcept {
  bool trivial = false;
  const Result r = step1_sets(d, k, out, mode, error, trivial);
  out.pending.unknown = false;
  // A trivial DOF (lower_order.hpp) has its whole set either way.
  out.pending.minimum_only = mode == detail::SetMode::MinimumOnly && !trivial;
  return r;
}

// Completes a set that step 1 deferred, from t_from [s] on: the gaps before it are not
// tested, as no synchronized duration lies there.
Result resolve_step1(const DofProblem& d, int k, CalculationScratch& out, double t_from,
                     ErrorInfo& error) noexcept {
  if (out.pending.n == 0) return Result::Working;
  const Normalized n = normalize(d);
  Brake local;
  const Brake* found_brake = brake_of(n, &out, local);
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

// A zero-jerk segment meant to hold a = 0 (a cruise) must hold exactly a = 0 when the
// segments are integrated one after the other in floating point, as every consumer does:
// a residue r of 1e-16 m/s^2 over a cruise of hours moves the end by micrometres. The
// cruise's first 2^k seconds get the jerk -r / 2^k: dividing and multiplying by a power of
// two is exact, so that sub-segment ends at a = r - r = 0 exactly.
// Returns the final state, integrated as Profile::final_state does.
State make_cruises_exact(Profile& profile, double a_scale, double j_max) noexcept {
  State x = profile.start();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Segment s = profile[i];
    if (s.jerk == 0.0 && x.a != 0.0 && std::abs(x.a) <= detail::kCruiseResidue * a_scale) {
      // The head changes the velocity by r head / 2, which the rest of the cruise (T) turns
      // into r head T / 2 of position: the head is kept short enough for 1e-12 m of that
      // (the precision is relative to magnitudes floored at 1 m) and to a millionth of the
      // cruise, but long enough for a jerk below 1e-9 j_max (a power of two either way).
      const double r = std::abs(x.a);
      const double bound =
          std::min(std::ldexp(s.duration, -20), detail::kCruiseHeadShift / (r * s.duration));
      const double shortest = r / (detail::kCorrectionJerk * j_max);
      const double head = std::ldexp(1.0, std::max(std::ilogb(bound), std::ilogb(shortest) + 1));
      const Segment fix{head, -x.a / head};
      if (head < s.duration && profile.split(i, fix, {s.duration - head, 0.0})) {
        x = integrate(x, fix.jerk, fix.duration);
        continue;  // the zero-jerk remainder is next
      }
    }
    x = integrate(x, s.jerk, s.duration);
  }
  return x;
}

// std::ldexp(1.0, std::ilogb(t) - 20) for t >= 1 (a normal double), bit for bit: the exponent
// bits of t alone are 2^ilogb(t), and the product with 2^-20 is exact. Without the two libm
// calls (about 70 instructions), on every hold or cruise that a correction is tried for.
double millionth_power_of_two(double t) noexcept {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) & 0x7ff0000000000000ULL) * 0x1p-20;
}

// The longest zero-jerk segment (profile.size(): none); at_rest: only one entered at a = 0
// exactly (a cruise, not an acceleration plateau).
std::size_t longest_hold(const Profile& profile, bool at_rest) noexcept {
  std::size_t hold = profile.size();
  State x = profile.start();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (profile[i].jerk == 0.0 && (!at_rest || x.a == 0.0) &&
        (hold == profile.size() || profile[i].duration > profile[hold].duration)) {
      hold = i;
    }
    if (at_rest) x = integrate(x, profile[i].jerk, profile[i].duration);
  }
  return hold;
}

// The velocity interface's long acceleration hold: its level comes out of the ramp before
// it with the rounding of that ramp's larger accelerations (a - a0 = j t in SI), and a hold
// of hours turns 1e-13 m/s^2 into 1e-8 m/s of final velocity. The level is corrected by the
// final velocity's error over the hold's duration, with a short head segment of the
// correcting jerk (a power of two long: a millionth of the hold), when that is a rounding-
// level correction and makes the end closer. Returns the final state.
State make_hold_exact(Profile& profile, double vf, double a_scale, double j_max) noexcept {
  const std::size_t hold = longest_hold(profile, false);
  const State end = profile.final_state();
  if (hold == profile.size()) return end;
  const double T_h = profile[hold].duration;
  const double error = end.v - vf;
  const double da = -error / T_h;
  if (error == 0.0 || !(std::abs(da) <= detail::kCorrectionSize * a_scale) || T_h < 1.0) return end;
  const double head = millionth_power_of_two(T_h);
  const Segment fix{head, da / head};
  if (!(std::abs(fix.jerk) <= detail::kCorrectionJerk * j_max)) return end;
  if (profile.size() >= Profile::kCapacity) return end;  // no room to split
  const Segment rest{T_h - head, 0.0};
  // The corrected profile's end, integrated as its final_state() would (a profile without
  // steps: segment after segment), without a copy of the profile: the split is made only
  // when it brings the end closer.
  State corrected_end = profile.start();
  if (profile.has_steps()) {
    Profile corrected = profile;
    corrected.split(hold, fix, rest);
    corrected_end = corrected.final_state();
  } else {
    for (std::size_t i = 0; i < profile.size(); ++i) {
      if (i == hold) {
        corrected_end = integrate(corrected_end, fix.jerk, fix.duration);
        corrected_end = integrate(corrected_end, rest.jerk, rest.duration);
      } else {
        corrected_end = integrate(corrected_end, profile[i].jerk, profile[i].duration);
      }
    }
  }
  if (!(std::abs(corrected_end.v - vf) < std::abs(error))) return end;
  profile.split(hold, fix, rest);
  return corrected_end;
}

// The position interface's long cruise: the segments in SI carry the rounding of the
// velocities their ramps pass through (1e-16 of them), and a cruise multiplies the error of
// its velocity into the final position: 1e-14 m/s over 1e6 s is 1e-8 m. When the profile,
// integrated as every consumer does, misses p_target, the velocity of the longest cruise is
// corrected by the miss over the time from there to the end, with a pulse at the cruise's
// start: jerk +jc then -jc, each for a power of two tau (a millionth of the cruise), so that
// the second segment undoes the first's acceleration exactly. A cruise is a zero-jerk
// segment entered at a = 0 exactly (make_cruises_exact), not an acceleration plateau. Only a
// rounding-level correction is made (below 1e-12 of v_scale, the acceleration it passes
// through below 1e-12 of a_scale, |jc| below 1e-9 j_max), and only when it brings the end
// closer. Takes and returns the final state.
State make_position_exact(Profile& profile, const State& end, double p_target, double v_scale,
                          double a_scale, double j_max) noexcept {
  const double error = end.p - p_target;
  // Far inside the precision promised (1e-8): nothing to correct.
  if (!(std::abs(error) >
        detail::kCorrectionSize * std::max({1.0, std::abs(p_target), std::abs(end.p)}))) {
    return end;
  }
  const std::size_t hold = longest_hold(profile, true);
  if (hold == profile.size() || profile[hold].duration < 1.0) return end;
  const double T_h = profile[hold].duration;
  const double tau = millionth_power_of_two(T_h);
  double rest = 0.0;  // from the pulse's middle to the end
  for (std::size_t i = hold; i < profile.size(); ++i) rest += profile[i].duration;
  rest -= tau;
  const double dv = -error / rest;
  const double jc = dv / (tau * tau);
  if (!(std::abs(dv) <= detail::kCorrectionSize * v_scale) ||
      !(std::abs(jc * tau) <= detail::kCorrectionSize * a_scale) ||
      !(std::abs(jc) <= detail::kCorrectionJerk * j_max)) {
    return end;
  }
  Profile corrected = profile;
  if (!corrected.split(hold, {tau, jc}, {T_h - tau, 0.0}) ||
      !corrected.split(hold + 1, {tau, -jc}, {T_h - 2.0 * tau, 0.0})) {
    return end;
  }
  const State corrected_end = corrected.final_state();
  if (!(std::abs(corrected_end.p - p_target) < std::abs(error))) return end;
  profile = corrected;
  return corrected_end;
}

// Step 2 of one DOF: the profile of exactly duration T [s].
// Appends normalized segments in SI units; false when the profile is full.
bool push_scaled(Profile& profile, const Segment* segments, int count,
                 const Normalized& n) noexcept {
  for (int i = 0; i < count; ++i) {
    if (!profile.push(segments[i].duration * n.t_unit, segments[i].jerk * n.j_unit)) return false;
  }
  return true;
}

// The cruises or the hold made exact (above), as the interface asks. Returns the final
// state, integrated as Profile::final_state does.
State finish(Profile& profile, const DofProblem& d, double a_scale, double j_max) noexcept {
  // The velocity interface's hold level is intended, however small; only the position
  // interface cruises at a = 0.
  if (d.interface == Interface::Position) {
    const Limits& l = d.limits;
    const double v_scale =
        std::max({1.0, std::abs(d.current.v), std::abs(d.target.v), l.v_max, -l.v_min});
    return make_position_exact(profile, make_cruises_exact(profile, a_scale, j_max), d.target.p,
                               v_scale, a_scale, j_max);
  }
  return make_hold_exact(profile, d.target.v, a_scale, j_max);
}

State finish(Profile& profile, const DofProblem& d, const Normalized& n) noexcept {
  return finish(profile, d, n.a_unit, n.j_unit);
}

// The profile ends at the target within the precision promised (the solver may accept a
// unique velocity change a little off: position_step1.cpp).
bool reaches_target(const DofProblem& d, const State& e) noexcept {
  const double scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
  return (d.interface == Interface::Velocity ||
          std::abs(e.p - d.target.p) <= detail::kPromisedPrecision * scale) &&
         std::abs(e.v - d.target.v) <=
             detail::kPromisedPrecision * std::max(1.0, std::abs(d.target.v)) &&
         std::abs(e.a - d.target.a) <=
             detail::kPromisedAccelerationPrecision * std::max(1.0, std::abs(d.target.a));
}

// found: step 1's profile of the minimum, when T is exactly that minimum.
// error: where a failure is explained (nullptr: a trial, whose failure needs no message;
// formatting one costs more than the trial). end (if given): the profile's final state,
// integrated as Profile::final_state does. notes: the DOF's scratch, for its brake (may be
// null).
Result step2(const DofProblem& d, int k, double T, Profile& profile, ErrorInfo* error,
             const detail::MinimumProfile* found = nullptr, State* end = nullptr,
             CalculationScratch* notes = nullptr) noexcept {
  State reached;
  if (!end) end = &reached;
  profile.reset(d.current);
  if (found && found->valid) {  // only the jerk-limited solvers keep one
    // The units alone (a valid profile means the DOF was not trivial).
    const Units u = units(d.limits);
    // A profile made for one duration after the brake: only when T gives exactly that one.
    const double t_brake =
        found->brake_n == 0 ? 0.0
                            : found->duration[0] + (found->brake_n > 1 ? found->duration[1] : 0.0);
    bool fits =
        found->main_duration < 0.0 || std::max(T / u.t - t_brake, 0.0) == found->main_duration;
    for (int i = 0; i < found->n && fits; ++i) {
      fits = profile.push(found->duration[i] * u.t, found->jerk[i] * u.j);
      if (i + 1 == found->brake_n) profile.mark_brake();
    }
    if (fits) {
      *end = finish(profile, d, u.a, u.j);
      return Result::Working;
    }
    profile.reset(d.current);
  }
  const Normalized n = normalize(d);
  if (n.trivial) return detail::lower_order_profile(d, k, T, profile, error, *end);
  Brake local;
  const Brake* found_brake = brake_of(n, notes, local);
  if (!found_brake) return error ? no_brake_found(d, k, n, *error) : Result::ErrorNumerical;
  const Brake& brake = *found_brake;
  if (brake_may_be_skipped(n, brake)) {
    // Without the brake when a motion of duration T reaches the target directly.
    Segment main[2 * Profile::kCapacity];
    const int count = detail::position_profile(position_case(n, no_brake(n)), T / n.t_unit, main);
    const bool fits = count >= 0 && push_scaled(profile, main, count, n);
    if (fits && reaches_target(d, profile.final_state())) {
      *end = finish(profile, d, n);
      return Result::Working;
    }
    profile.reset(d.current);
  }
  push_scaled(profile, brake.segments, brake.n, n);
  profile.mark_brake();
  const double t_main = std::max(T / n.t_unit - brake.duration(), 0.0);
  Segment main[2 * Profile::kCapacity];
  const int count = n.position
                        ? detail::position_profile(position_case(n, brake), t_main, main)
                        : detail::velocity_profile(velocity_case(n, brake.end), t_main, main);
  if (count < 0) {
    if (error) {
      set_error(*error, Result::ErrorNumerical, k, T,
                "DOF %d: no profile of duration %.17g s (a solver defect; please report)", k, T);
    }
    return Result::ErrorNumerical;
  }
  if (!push_scaled(profile, main, count, n)) {
    if (error) {
      set_error(*error, Result::ErrorNumerical, k, T, "DOF %d: profile capacity exceeded", k);
    }
    return Result::ErrorNumerical;
  }
  *end = finish(profile, d, n);
  return Result::Working;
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
double early_allowance(const DofProblem& d) noexcept {
  const double af = std::abs(d.target.a), vf = std::abs(d.target.v);
  const double prec_v = detail::kEarlyArrivalPrecision * std::max(1.0, vf);
  double dt = af > 0.0 ? prec_v / af : HUGE_VAL;
  if (d.interface == Interface::Position) {
    const double prec_p = detail::kEarlyArrivalPrecision *
                          std::max({1.0, std::abs(d.target.p), std::abs(d.current.p)});
    if (vf > 0.0) dt = std::min(dt, prec_p / vf);
    if (af > 0.0) dt = std::min(dt, std::sqrt(2.0 * prec_p / af));
  }
  return dt;
}

Result step2_early(const DofProblem& d, int k, double T, CalculationScratch& set,
                   Profile& profile) noexcept {
  const double tol = detail::kSynchronizationWindow * std::max(1.0, T);
  for (std::size_t i = set.size(); i-- > 0;) {
    const double end = set[i].hi;
    if (!(end < T) || T - end > tol || T - end > early_allowance(d)) continue;
    if (is_error(step2(d, k, end, profile, nullptr, nullptr, nullptr, &set))) break;
    if (T > end && !profile.push(T - end, 0.0)) break;
    return Result::Working;
  }
  return Result::ErrorNumerical;
}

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
  return reaches_target(d, finish(out, d, std::max(l.a_max, -l.a_min), l.j_max));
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

// Phase synchronization: one profile of the reference DOF under the limits of the whole
// line (each DOF's limits divided by its ratio, intersected), scaled to every DOF. Keeps
// the time-synchronized profiles when the states are not collinear, a start is outside its
// limits, or the line's limits leave nothing to move with.
// keep_duration: the duration may not change (a minimum or a discrete duration was asked), so
// only the time-synchronized profile of the reference DOF is tried scaled.
void apply_phase_synchronization(std::span<const DofProblem> problems, std::span<Profile> profiles,
                                 std::size_t ref, double& duration,
                                 bool keep_duration = false) noexcept {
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
  CalculationScratch set;
  Profile path;
  if (is_error(step1(line, static_cast<int>(ref), set, detail::SetMode::MinimumOnly, ignored)) ||
      is_error(
          step2(line, static_cast<int>(ref), set.minimum(), path, nullptr, &set.minimum_profile)) ||
      path.brake_size() > 0) {
    return;
  }
  if (!scale_to_all(problems, profiles, ref, path)) return;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (problems[k].enabled) continue;
    profiles[k].reset(problems[k].current);
    profiles[k].push(set.minimum(), 0.0);
  }
  duration = set.minimum();
}

}  // namespace

double minimum_duration(const DofProblem& problem) noexcept {
  ErrorInfo error;
  if (!problem.enabled) return 0.0;
  if (is_error(validate(problem, 0, error))) return std::numeric_limits<double>::quiet_NaN();
  CalculationScratch set;
  if (is_error(step1(problem, 0, set, detail::SetMode::MinimumOnly, error))) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return set.minimum();
}

Result feasible_durations(const DofProblem& problem, FeasibleDurations& out,
                          ErrorInfo& error) noexcept {
  out.clear();
  const Result r = validate(problem, 0, error);
  if (is_error(r)) return r;
  CalculationScratch set;
  const Result s = step1(problem, 0, set, detail::SetMode::Full, error);
  if (!is_error(s)) out = set;  // the set alone
  return s;
}

// The last line of defence for one DOF's profile (1e-6 relative: far outside the solver's
// own precision): ErrorNumerical when it misses the target.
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

Result duration_too_long(double T, std::size_t limiting_dof, ErrorInfo& error) noexcept {
  set_error(error, Result::ErrorDurationTooLong, static_cast<int>(limiting_dof), T,
            "the motion would last %.17g s, more than the supported %.17g s", T, kMaxDuration);
  return Result::ErrorDurationTooLong;
}

// Step 2 of an enabled DOF whose set is known, at the calculation's duration T (t_k: its own
// minimum when nothing is synchronized; found: step 1's profile of t_k, or null). T just past
// the end of one of the DOF's intervals (within the synchronization's tolerance): the DOF
// arrives at that end, a little early. Profiles of exactly T may exist there too, but only
// within the solver's tolerances, and re-planned every cycle their errors would add up; the
// early arrival keeps the DOF on its motion. Sets scratch.pending.reached when the profile
// was checked against the target as tightly as a trial's (the final check can skip it).
Result plan_at(const DofProblem& d, int k, double T, double t_k, bool synchronized,
               const detail::MinimumProfile* found, Profile& profile, CalculationScratch& scratch,
               ErrorInfo& error) noexcept {
  Result r = Result::ErrorNumerical;
  if (synchronized && !scratch.contains(T, 0.0)) r = step2_early(d, k, T, scratch, profile);
  State end;
  bool with_end = false;  // end is the profile's final state
  if (is_error(r)) {
    // Explained only if nothing else works.
    r = step2(d, k, t_k, profile, synchronized ? nullptr : &error, found, &end, &scratch);
    with_end = true;
  }
  if (is_error(r) && synchronized) {
    r = step2_early(d, k, T, scratch, profile);
    with_end = false;
    if (is_error(r)) {
      r = step2(d, k, t_k, profile, &error, found, &end, &scratch);
      with_end = true;
    }
  }
  scratch.pending.reached = !is_error(r) && with_end && reaches_target(d, end);
  return r;
}

// calculate() for a single enabled DOF (validated): the general flow below without its
// bookkeeping for several DOFs. Its minimum is the duration, so step 2 plans that, with step
// 1's profile of it.
Result calculate_one(std::span<const DofProblem> problems, Synchronization synchronization,
                     bool synchronized, std::span<Profile> profiles, double& minimum_duration,
                     CalculationScratch& scratch, CalculationSummary& summary,
                     ErrorInfo& error) noexcept {
  const DofProblem& d = problems[0];
  Profile& profile = profiles[0];
  summary = {};
  minimum_duration = 0.0;
  scratch.brake_note.known = false;  // the notes are this calculation's
  Result r = step1(d, 0, scratch, detail::SetMode::MinimumOnly, error);
  if (is_error(r)) return r;
  double T = scratch.minimum();  // phase synchronization may adjust it
  minimum_duration = T;
  if (T > kMaxDuration) return duration_too_long(T, 0, error);
  r = plan_at(d, 0, T, T, synchronized, &scratch.minimum_profile, profile, scratch, error);
  if (is_error(r)) return r;
  if (!scratch.pending.reached) {
    r = misses_target(d, 0, profile, error);
    if (is_error(r)) return r;
  }
  if (synchronization == Synchronization::Phase) {
    apply_phase_synchronization(problems.first(1), profiles.first(1), 0, T);
  }
  summary.duration = T;
  return Result::Working;
}

Result calculate(std::span<const DofProblem> problems, Synchronization synchronization,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept {
  SynchronizationOptions options;
  options.synchronization = synchronization;
  return calculate(problems, options, profiles, minimum_durations, scratch, summary, error);
}

Result detail::calculate_unlimited(std::span<const DofProblem> problems,
                                   const SynchronizationOptions& options,
                                   std::span<Profile> profiles, std::span<double> minimum_durations,
                                   std::span<CalculationScratch> scratch,
                                   CalculationSummary& summary, ErrorInfo& error) noexcept {
  const std::size_t n = problems.size();
  if (profiles.size() < n || minimum_durations.size() < n || scratch.size() < n) {
    set_error(error, Result::ErrorCapacity, -1, static_cast<double>(n), "%zu DOFs but room for %zu",
              n, profiles.size());
    return Result::ErrorCapacity;
  }
  for (std::size_t k = 0; k < n; ++k) {
    // Disabled DOFs are validated too: their targets must be reachable when enabled later.
    const Result r = validate(problems[k], static_cast<int>(k), error);
    if (is_error(r)) return r;
  }
  // The default options (the common case) need no check.
  const bool defaults = options.minimum_duration == 0.0 && options.per_dof.empty() &&
                        options.discretization == DurationDiscretization::Continuous;
  if (!defaults) {
    const Result r = validate(options, n, error);
    if (is_error(r)) return r;
  }
  const bool constrained = !defaults && options.constrained();
  if (n == 1 && problems[0].enabled && !constrained) {
    const Synchronization s = options.of(0);
    return calculate_one(problems, s, s != Synchronization::None && is_synchronized(s, problems[0]),
                         profiles, minimum_durations[0], scratch[0], summary, error);
  }
  // Step 1: per DOF, its minimum duration. Without synchronization, or with one DOF, that is
  // all. Synchronized, the duration must be at least every DOF's minimum and blocked for
  // none, but only the longest minimum is needed: the position DOF whose minimum is
  // estimated longest gets step 1, and each other DOF is tried at that duration with step 2
  // directly; a profile of it that reaches the target proves the DOF's minimum no longer
  // (that minimum is left for Trajectory::minimum_duration to work out when asked). A DOF
  // without one gets step 1: a longer minimum raises the duration, a shorter one means the
  // duration is blocked for it, and its set is worked out from the longest minimum on.
  // Velocity DOFs' sets are cheap: complete from the start.
  //
  // Only the synchronized DOFs (synchronization.hpp) share the duration; every other DOF takes
  // its own minimum, which the duration is no shorter than. So is a minimum duration asked. With
  // a discrete duration and no synchronized DOF, the DOF of the longest minimum is synchronized
  // alone (to the next multiple it can reach).
  summary = {};
  double longest = 0.0;
  bool any = false;
  std::size_t enabled = 0, synchronized_count = 0;
  std::size_t stretched = n;  // the DOF synchronized alone (see above), once known
  auto synchronized = [&](std::size_t k) {
    return problems[k].enabled && (k == stretched || is_synchronized(options.of(k), problems[k]));
  };
  for (std::size_t k = 0; k < n; ++k) {
    scratch[k].early = synchronized(k) ? early_allowance(problems[k]) : HUGE_VAL;
    enabled += problems[k].enabled ? 1 : 0;
    synchronized_count += synchronized(k) ? 1 : 0;
  }
  const bool discrete = options.discretization == DurationDiscretization::Discrete;
  const bool stretch_longest = synchronized_count == 0 && discrete && enabled > 0;
  const bool minimum_only = (synchronized_count == 0 && !stretch_longest) ||
                            (enabled <= 1 && synchronized_count == enabled && !constrained);
  auto known = [&](std::size_t k) {
    minimum_durations[k] = scratch[k].minimum();
    if (!any || minimum_durations[k] > longest) {
      longest = minimum_durations[k];
      summary.limiting_dof = k;
    }
    any = true;
  };
  std::size_t first = n;  // the position DOF estimated longest (synchronized only)
  for (std::size_t k = 0; k < n; ++k) {
    minimum_durations[k] = 0.0;
    scratch[k].brake_note.known = false;  // the notes are this calculation's
    if (!problems[k].enabled) continue;
    if (!minimum_only && synchronized(k) && problems[k].interface == Interface::Position &&
        detail::jerk_limited(problems[k])) {
      scratch[k].clear();
      scratch[k].add(0.0, HUGE_VAL);
      detail::PendingBoundaries& pending = scratch[k].pending;
      pending.n = 0;
      pending.reached = false;
      pending.unknown = pending.minimum_only = true;
      pending.estimate = estimated_minimum(problems[k], scratch[k]);
      scratch[k].minimum_profile.valid = false;
      minimum_durations[k] = std::numeric_limits<double>::quiet_NaN();
      if (first == n || scratch[k].pending.estimate > scratch[first].pending.estimate) first = k;
      continue;
    }
    const detail::SetMode mode = minimum_only || !synchronized(k)
                                     ? detail::SetMode::MinimumOnly
                                     : detail::SetMode::Full;  // velocity DOFs
    const Result r = step1(problems[k], static_cast<int>(k), scratch[k], mode, error);
    if (is_error(r)) return r;
    known(k);
  }
  // One DOF's step 1 when its minimum was left unknown.
  auto minimum_of = [&](std::size_t k) {
    const Result r =
        step1(problems[k], static_cast<int>(k), scratch[k], detail::SetMode::MinimumOnly, error);
    if (!is_error(r)) known(k);
    return r;
  };
  if (first < n) {
    const Result r = minimum_of(first);
    if (is_error(r)) return r;
  }
  if (stretch_longest) stretched = summary.limiting_dof;
  // What the synchronized duration is at least besides the synchronized DOFs' own minima.
  double lower = 0.0;
  if (!minimum_only) {
    lower = options.minimum_duration;
    for (std::size_t k = 0; k < n; ++k) {
      if (problems[k].enabled && !synchronized(k)) {
        lower = std::max(lower, minimum_durations[k]);
      }
    }
  }
  double T = 0.0;
  auto too_long = [&] {
    if (T <= kMaxDuration) return false;
    duration_too_long(T, summary.limiting_dof, error);
    return true;
  };
  // Step 2 of one DOF: a profile of the chosen duration. A synchronized DOF whose set is a
  // guess (pending.minimum_only: its minimum alone, or nothing yet) is tried at T as it is:
  // when it has no profile of T that reaches its target to the promised precision, T is not
  // in its set, and blocked names it (ErrorNumerical, no message).
  auto plan_dof = [&](std::size_t k, std::size_t& blocked) {
    const DofProblem& d = problems[k];
    if (!d.enabled) {
      profiles[k].reset(d.current);
      profiles[k].push(T, 0.0);
      return Result::Working;
    }
    const bool synced = synchronized(k);
    const double t_k = synced ? T : minimum_durations[k];
    const detail::MinimumProfile* found =
        t_k == scratch[k].minimum() ? &scratch[k].minimum_profile : nullptr;
    if (!minimum_only && synced && scratch[k].pending.minimum_only) {
      State end;
      if (is_error(
              step2(d, static_cast<int>(k), t_k, profiles[k], nullptr, found, &end, &scratch[k])) ||
          !reaches_target(d, end)) {
        blocked = k;
        return Result::ErrorNumerical;
      }
      scratch[k].pending.reached = true;
      return Result::Working;
    }
    return plan_at(d, static_cast<int>(k), T, t_k, synced, found, profiles[k], scratch[k], error);
  };
  // Every DOF: those whose minimum is unknown first, the longest estimated first (a DOF whose
  // minimum turns out longer ends the round: the earlier the less work is lost), then the rest.
  auto plan = [&](std::size_t& blocked) {
    blocked = n;
    double last = HUGE_VAL;
    std::size_t last_k = n;
    for (;;) {
      std::size_t next = n;
      for (std::size_t k = 0; k < n; ++k) {
        if (!problems[k].enabled || !scratch[k].pending.unknown) continue;
        const double e = scratch[k].pending.estimate;
        const bool after = e < last || (e == last && (last_k == n || k > last_k));
        if (after && (next == n || e > scratch[next].pending.estimate)) next = k;
      }
      if (next == n) break;
      last = scratch[next].pending.estimate;
      last_k = next;
      const Result r = plan_dof(next, blocked);
      if (is_error(r)) return r;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (problems[k].enabled && scratch[k].pending.unknown) continue;
      const Result r = plan_dof(k, blocked);
      if (is_error(r)) return r;
    }
    return Result::Working;
  };
  Result r = Result::Working;
  T = longest;
  // Each round either plans every DOF, fails, or learns one more DOF's minimum or completes
  // one more DOF's set: at most 2 n + 1 rounds.
  for (;;) {
    if (!minimum_only) {
      T = detail::synchronized_duration(std::span<const CalculationScratch>(scratch.first(n)),
                                        synchronized, lower, options);
    }
    if (!(T < HUGE_VAL)) {
      for (std::size_t k = 0; k < n; ++k) {
        if (synchronized(k) &&
            detail::bounded_set(problems[k], scratch[k], static_cast<int>(k), error)) {
          return error.code;
        }
      }
    }
    if (too_long()) return Result::ErrorDurationTooLong;
    std::size_t blocked = n;
    r = plan(blocked);
    if (!is_error(r) || blocked == n) break;
    // Its minimum first, when unknown: a longer one than T is the usual reason. Otherwise T
    // is blocked for it (or reached only within tolerance): its set.
    if (scratch[blocked].pending.unknown) {
      r = minimum_of(blocked);
      if (is_error(r)) return r;
      if (minimum_durations[blocked] > T) continue;
    }
    // No synchronized duration is shorter than the longest minimum (less the membership
    // tolerance of synchronized_duration): the set needs no gap before it.
    const double from = std::max(longest, lower);
    const double t_from = from - detail::kResolveMargin * std::max(1.0, from);
    const int k = static_cast<int>(blocked);
    r = step1(problems[blocked], k, scratch[blocked], detail::SetMode::Deferred, error);
    if (!is_error(r)) r = resolve_step1(problems[blocked], k, scratch[blocked], t_from, error);
    if (is_error(r)) return r;
  }
  if (is_error(r)) return r;
  // The last line of defence: a trajectory that misses its target is an error, never a
  // silent result. Profiles checked more tightly already (reaches_target: every trial's, and
  // others' where step 2 gave the final state) are not integrated again.
  for (std::size_t k = 0; k < n; ++k) {
    if (!problems[k].enabled || scratch[k].pending.reached) continue;
    const Result off = misses_target(problems[k], static_cast<int>(k), profiles[k], error);
    if (is_error(off)) return off;
  }
  // Phase synchronization when every enabled DOF asks for it.
  bool phase = any && !stretch_longest;
  for (std::size_t k = 0; k < n; ++k) {
    if (problems[k].enabled && options.of(k) != Synchronization::Phase) phase = false;
  }
  if (phase) {
    apply_phase_synchronization(problems, profiles.first(n), summary.limiting_dof, T, constrained);
  }
  summary.duration = T;
  return Result::Working;
}

Result calculate(std::span<const DofProblem> problems, const SynchronizationOptions& options,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept {
  const Result r = detail::calculate_unlimited(problems, options, profiles, minimum_durations,
                                               scratch, summary, error);
  if (is_error(r)) return r;
  for (const DofProblem& d : problems) {
    if (detail::has_position_limits(d)) {
      return detail::enforce_position_limits(problems, options, profiles, minimum_durations,
                                             scratch, summary, error);
    }
  }
  return r;
}

Result detail::profile_of_duration(const DofProblem& d, int k, double T, Profile& profile,
                                   CalculationScratch& scratch) noexcept {
  ErrorInfo error;
  scratch.brake_note.known = false;
  if (is_error(step1(d, k, scratch, detail::SetMode::Full, error))) return Result::ErrorNumerical;
  bool member = scratch.contains(T, detail::kSetMembership);
  for (std::size_t i = 0; i < scratch.size() && !member; ++i) {
    member =
        scratch[i].hi < T && T - scratch[i].hi <= detail::kSynchronizationWindow * std::max(1.0, T);
  }
  if (!member) return Result::ErrorNumerical;
  const double t_k = std::max(T, scratch.minimum());
  const Result r = plan_at(d, k, t_k, t_k, true, nullptr, profile, scratch, error);
  if (is_error(r)) return r;
  if (!scratch.pending.reached && is_error(misses_target(d, k, profile, error))) {
    return Result::ErrorNumerical;
  }
  return Result::Working;
}

}  // namespace steady::otg
