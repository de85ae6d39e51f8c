#include "position_solver.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <type_traits>

#include "one_dof.hpp"
#include "polynomial.hpp"
#include "velocity_solver.hpp"

namespace steady::otg::detail {

namespace {

PositionCase mirrored(const PositionCase& c) noexcept {
  return {-c.v0,   -c.a0,   -c.dp,     -c.vf,     -c.af,     -c.v_lo,  -c.v_hi,
          -c.a_lo, -c.a_hi, c.p_floor, c.v_floor, c.t_floor, c.a_floor};
}

// Tolerances relative to the magnitudes the motion of duration T passes through, floored
// at one SI unit (what the precision requirement is relative to). The position tolerance
// comes from the profile itself (p_tolerance).
struct Tolerances {
  double t, v_lo, v_hi, v_final, a;
};

Tolerances tolerances(const PositionCase& c, double T) noexcept {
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
      1e-14 * std::max({v_lo, v_hi, std::abs(c.v0), c.a0 * c.a0 / kJ, c.af * c.af / kJ}) +
      1e-11 * outside;
  const double v_mot = std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf), T});
  // Durations a little below zero are clamped: a target on a single arc of the start's
  // motion (common when re-planning near the end) is a double root of its family, found to
  // about the square root of the rounding; the end-state checks still guard the result.
  return {1e-8 * std::max(T, c.t_floor), 1e-11 * std::max(c.v_floor, v_lo) + rounding,
          1e-11 * std::max(c.v_floor, v_hi) + rounding, 1e-9 * v_mot, 1e-11};
}

// Reaching dp within this, for a profile passing through positions up to p_scale.
double p_tolerance(const PositionCase& c, double p_scale) noexcept {
  return 1e-10 * std::max({c.p_floor, std::abs(c.dp), p_scale});
}

// A root of a family's equation is accepted within this: a target on a single arc of the
// motion is a double root, found only to about the square root of the rounding, and step 2
// then reaches dp to its own precision.
double root_p_tolerance(const PositionCase& c, double p_scale) noexcept {
  return 10.0 * p_tolerance(c, p_scale);
}

// The cruise family's root: the velocity the ramps end at carries the rounding of the
// largest velocity they pass through, and the cruise multiplies it by its length. On a
// cruise of millions of time units at a velocity band far below the ramps' (a 1e-4 m/s
// limit after a brake from far outside) that exceeds the usual tolerance; it is accepted up
// to 1e-9 of the scales, ten times inside the promised precision. Step 2 then reaches dp
// exactly with a cruise velocity a rounding below the limit (cruise_profile).
double cruise_p_tolerance(const PositionCase& c, double p_scale, double cruise) noexcept {
  const double v_scale = std::max({1.0, std::abs(c.v0), std::abs(c.v_hi), std::abs(c.vf)});
  const double rounding = 64.0 * 2.220446049250313e-16 * v_scale * std::max(cruise, 0.0);
  const double cap = 1e-9 * std::max({c.p_floor, std::abs(c.dp), p_scale});
  return std::max(p_tolerance(c, p_scale), std::min(rounding, cap));
}

Box box_for(const PositionCase& c, const Tolerances& tol) noexcept {
  return {c.v_lo, c.v_hi, c.a_lo, c.a_hi, true, tol.v_lo, tol.v_hi, tol.a, tol.t};
}

// The end of s from the case's start, integrated segment after segment without checks;
// p_max: the largest |position| at a segment's end.
State integrate_plain(const PositionCase& c, const Segments& s, double& p_max) noexcept {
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
double passed_through(const PositionCase& c, const Segments& s) noexcept {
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
bool reaches_dp(const PositionCase& c, const Segments& s, double p, double& scale,
                Tol&& tol) noexcept {
  if (std::abs(p - c.dp) <= tol(scale)) return true;
  const double wide = passed_through(c, s);
  if (!(wide > scale)) return false;
  scale = wide;
  return std::abs(p - c.dp) <= tol(scale);
}

// Integrates and checks the limits; p_end is the displacement reached.
bool evaluate(const PositionCase& c, Segments& s, const Tolerances& tol, double& p_end,
              double* p_scale = nullptr) noexcept {
  State end;
  if (!integrate_checked(s, State{0.0, c.v0, c.a0}, box_for(c, tol), end, p_scale)) return false;
  if (std::abs(end.v - c.vf) > tol.v_final || std::abs(end.a - c.af) > 1e2 * tol.a) return false;
  p_end = end.p;
  return true;
}

// Already at the target, within rounding: the duration 0 is feasible. The acceleration's
// rounding is taken relative to its own magnitude, floored at one SI unit (not at the larger
// bound: 1e-11 of 1e4 m/s^2 accepted a start at a = 0 for a target at 5.7e-9 m/s^2); a start
// further off is the start's own arc of |af - a0| / j (a unique change), which ends at af.
bool at_target(const PositionCase& c) noexcept {
  return std::abs(c.dp) <= p_tolerance(c, 0.0) &&
         std::abs(c.v0 - c.vf) <= tolerances(c, 0.0).v_final &&
         std::abs(c.a0 - c.af) <= 1e-11 * std::max({c.a_floor, std::abs(c.a0), std::abs(c.af)});
}

// Limits held and the target reached within tolerance.
bool evaluate_ok(const PositionCase& c, Segments& s, double T) noexcept {
  const Tolerances tol = tolerances(c, T);
  double p, scale;
  return evaluate(c, s, tol, p, &scale) &&
         reaches_dp(c, s, p, scale, [&c](double sc) { return p_tolerance(c, sc); });
}

// The no-cruise families of the upper extremal (see the header). Each has one parameter x;
// its final-position equation is a polynomial in x whose coefficients are derived offline
// (tools/derive_position_families.py).
struct FamilyInputs {
  double v0, a0, vf, af, dp, ah, al;
};

#include "position_families.inc"

enum class Family { None, Acc0, Acc1, Acc0Acc1 };

// The none family's k = (2 j dv + a0^2 - af^2) / 2: its peaks are a1 = (m + k/m) / 2 and
// a5 = (k/m - m) / 2.
double none_k(const PositionCase& c) noexcept {
  return 0.5 * (2.0 * kJ * (c.vf - c.v0) + c.a0 * c.a0 - c.af * c.af);
}
// Each family's helpers below take it as a template argument: family_roots runs one
// specialized copy per family, without a switch on it in every helper call.

template <Family F>
Poly family_equation(const PositionCase& c) noexcept {
  const FamilyInputs in{c.v0, c.a0, c.vf, c.af, c.dp, c.a_hi, c.a_lo};
  if constexpr (F == Family::None) return none_equation(in);
  if constexpr (F == Family::Acc0) return acc0_equation(in);
  if constexpr (F == Family::Acc1) return acc1_equation(in);
  if constexpr (F == Family::Acc0Acc1) return acc0_acc1_equation(in);
}

// equation(x) = scale(x) * (p(x) - dp): the none family's equation was divided by m^2
// from (2m)^3.
template <Family F>
double equation_scale(double x) noexcept {
  return F == Family::None ? 8.0 * x : 1.0;
}

double acc0_acc1_rhs(const PositionCase& c) noexcept {
  const double ah = c.a_hi, al = c.a_lo;
  return c.vf - c.v0 -
         ((ah * ah - c.a0 * c.a0) + (ah * ah - al * al) + (c.af * c.af - al * al)) / (2.0 * kJ);
}

// The parameter range where every duration can be non-negative.
template <Family F>
void family_range(const PositionCase& c, double& lo, double& hi) noexcept {
  if constexpr (F == Family::None) {  // m = a1 - a5
    lo = 0.0;
    hi = c.a_hi - c.a_lo;
  } else if constexpr (F == Family::Acc0) {  // x = a5
    lo = c.a_lo;
    hi = std::min(c.af, c.a_hi);
  } else if constexpr (F == Family::Acc1) {  // x = a1
    lo = std::max(c.a0, c.a_lo);
    hi = c.a_hi;
  } else {  // acc0+1, x = first plateau
    lo = std::max(0.0, acc0_acc1_rhs(c) / c.a_hi);
    hi = HUGE_VAL;
  }
}

template <Family F>
void family_segments(const PositionCase& c, double x, Segments& out) noexcept {
  const double J = kJ, a0 = c.a0, af = c.af, ah = c.a_hi, al = c.a_lo;
  const double dv = c.vf - c.v0;
  out.n = 0;
  if constexpr (F == Family::None) {
    const double k = none_k(c);
    const double a1 = 0.5 * (x + k / x), a5 = 0.5 * (k / x - x);
    out.add((a1 - a0) / J, J);
    out.add(x / J, -J);
    out.add((af - a5) / J, J);
  } else if constexpr (F == Family::Acc0) {
    out.add((ah - a0) / J, J);
    out.add((2.0 * J * dv - 2.0 * ah * ah + a0 * a0 - af * af + 2.0 * x * x) / (2.0 * J * ah), 0.0);
    out.add((ah - x) / J, -J);
    out.add((af - x) / J, J);
  } else if constexpr (F == Family::Acc1) {
    out.add((x - a0) / J, J);
    out.add((x - al) / J, -J);
    out.add((2.0 * J * dv + a0 * a0 - af * af + 2.0 * al * al - 2.0 * x * x) / (2.0 * J * al), 0.0);
    out.add((af - al) / J, J);
  } else {
    out.add((ah - a0) / J, J);
    out.add(x, 0.0);
    out.add((ah - al) / J, -J);
    out.add((acc0_acc1_rhs(c) - ah * x) / al, 0.0);
    out.add((af - al) / J, J);
  }
}

// The duration of a family's profile at parameter x. Monotone in x over the family's
// range: none 2m / J plus a constant; acc0 falls (dT/da5 = 2 (a5 / a_hi - 1) / J <= 0);
// acc1 grows (dT/da1 = 2 (1 - a1 / a_lo) / J >= 0); acc0+1 grows (dT/dt2 = 1 - a_hi / a_lo).
// The sums of family_segments' durations, in closed form (up to rounding).
template <Family F>
double family_duration(const PositionCase& c, double x) noexcept {
  const double J = kJ, a0 = c.a0, af = c.af, ah = c.a_hi, al = c.a_lo;
  const double dv = c.vf - c.v0;
  if constexpr (F == Family::None) {  // also at the pole m = 0
    return (2.0 * x + af - a0) / J;
  } else if constexpr (F == Family::Acc0) {
    return (2.0 * ah - a0 + af - 2.0 * x) / J +
           (2.0 * J * dv - 2.0 * ah * ah + a0 * a0 - af * af + 2.0 * x * x) / (2.0 * J * ah);
  } else if constexpr (F == Family::Acc1) {
    return (2.0 * x - a0 + af - 2.0 * al) / J +
           (2.0 * J * dv + a0 * a0 - af * af + 2.0 * al * al - 2.0 * x * x) / (2.0 * J * al);
  } else {
    return (2.0 * ah - a0 + af - 2.0 * al) / J + x + (acc0_acc1_rhs(c) - ah * x) / al;
  }
}

// Narrows a family's parameter range [lo, hi] to where its profile keeps the velocity below
// v_hi (widened by far more than any rounding: the rest is left to evaluate). In each family
// the velocity peaks where the acceleration falls through zero on its -j arc, and nowhere
// else above the bound for a start inside the limits (brake.hpp) and a target in them:
//   none    a1 -> a5 = a1 - m on that arc; when a1 > 0 > a5 the peak is
//           v0 + (2 a1^2 - a0^2) / 2j, so a1 <= sqrt(S), S = (2 j (v_hi - v0) + a0^2) / 2,
//           or a5 >= 0 (no crossing). In m (a1 = (m + k/m) / 2, convex with its minimum
//           sqrt(k) at m = sqrt(k), where a5 = 0) both sets start at 0: the union is (0, U].
//   acc1    x = a1, the same peak: x <= sqrt(S).
//   acc0    x = a5, the peak seen from the end: vf + (2 a5^2 - af^2) / 2j when a5 < 0, so
//           x >= -sqrt(R), R = (2 j (v_hi - vf) + af^2) / 2.
//   acc0+1  x = t2 (at a_hi): the peak v0 + (2 a_hi^2 - a0^2) / 2j + a_hi t2 bounds t2.
// A start at the cruise velocity limit meets the cruise family at the range's new end.
// v_hi: the case's bound widened by widened_v_hi.
double widened_v_hi(const PositionCase& c) noexcept {
  return c.v_hi + 1e-9 * std::max({c.v_floor, std::abs(c.v_hi), std::abs(c.v0), std::abs(c.vf)});
}

template <Family F>
void velocity_range(const PositionCase& c, double v_hi, double& lo, double& hi) noexcept {
  const double J = kJ, a0 = c.a0, af = c.af, ah = c.a_hi;
  // Each bound is tested at the range's end first: most ranges keep it, without a root taken.
  if constexpr (F == Family::None) {
    const double S = std::max(0.5 * (2.0 * J * (v_hi - c.v0) + a0 * a0), 0.0);
    const double w = 1e-6 * std::max({1.0, ah, S});
    const double k = none_k(c);
    const double a1 = 0.5 * (hi + k / hi), a5 = a1 - hi;
    if (!(hi > 0.0) || !(a1 > 0.0) || a1 * a1 <= S || a5 >= -w) return;
    const double hv = std::sqrt(S) + w;
    double U = 0.0;
    if (hv * hv - k >= 0.0) U = hv + std::sqrt(hv * hv - k);          // a1 <= hv
    if (w * w + k >= 0.0) U = std::max(U, w + std::sqrt(w * w + k));  // a5 >= -w
    hi = std::min(hi, U);
  } else if constexpr (F == Family::Acc1) {
    const double S = 0.5 * (2.0 * J * (v_hi - c.v0) + a0 * a0);
    const double w = 1e-6 * std::max({1.0, ah, S});
    if (!(hi > 0.0) || hi * hi <= S) return;
    hi = std::min(hi, std::sqrt(std::max(S, 0.0)) + w);
  } else if constexpr (F == Family::Acc0) {
    const double R = 0.5 * (2.0 * J * (v_hi - c.vf) + af * af);
    const double w = 1e-6 * std::max({1.0, ah, R});
    if (!(lo < 0.0) || lo * lo <= R) return;
    lo = std::max(lo, -std::sqrt(std::max(R, 0.0)) - w);
  } else {
    const double t2 = (v_hi - c.v0 - (2.0 * ah * ah - a0 * a0) / (2.0 * J)) / ah;
    hi = std::min(hi, t2 + 1e-6 * std::max(1.0, std::abs(t2)));
  }
}

// The parts of [lo, hi] (at most two, ascending) where the plateau of acc0 or acc1 does not
// last less than zero: acc0's plateau is (K + 2 a5^2) / (2 j a_hi), K = 2 j dv - 2 a_hi^2 +
// a0^2 - af^2, acc1's (K' - 2 a1^2) / (2 j a_lo), K' = 2 j dv + a0^2 - af^2 + 2 a_lo^2: both
// hold where x^2 >= r^2. The band (-r, r) left out is narrowed by far more than the rounding
// of r (a root on its edge is where the family meets another). The none family: the part
// where its peaks keep the acceleration bounds (a1 <= a_hi, a5 >= a_lo), widened by as much.
// Acc0+1: [lo, hi].
template <Family F>
int plateau_pieces(const PositionCase& c, double lo, double hi, double (&pieces)[2][2]) noexcept {
  pieces[0][0] = lo;
  pieces[0][1] = hi;
  if constexpr (F == Family::Acc0Acc1) return 1;
  const double J = kJ, a0 = c.a0, af = c.af, dv = c.vf - c.v0;
  if constexpr (F == Family::None) {
    // a1 = (m + k/m)/2 <= a_hi + w  <=>  m^2 - 2 (a_hi + w) m + k <= 0, and
    // a5 = (k/m - m)/2 >= a_lo - w  <=>  m^2 - 2 (w - a_lo) m - k <= 0 (m > 0).
    const double k = none_k(c);
    const double terms =
        std::abs(2.0 * J * dv) + a0 * a0 + af * af + c.a_hi * c.a_hi + c.a_lo * c.a_lo;
    const double w = 1e-6 * std::max(1.0, std::sqrt(terms));
    const double h = c.a_hi + w, l = w - c.a_lo;
    const double d1 = h * h - k, d2 = l * l + k;
    if (!(d1 >= 0.0 && d2 >= 0.0)) return 0;
    const double r1 = std::sqrt(d1), r2 = std::sqrt(d2);
    pieces[0][0] = std::max({lo, h - r1, l - r2});
    pieces[0][1] = std::min({hi, h + r1, l + r2});
    return pieces[0][0] <= pieces[0][1] ? 1 : 0;
  }
  const double b = F == Family::Acc0 ? c.a_hi : c.a_lo;
  const double r2 = F == Family::Acc0 ? -(2.0 * J * dv - 2.0 * b * b + a0 * a0 - af * af) / 2.0
                                      : (2.0 * J * dv + a0 * a0 - af * af + 2.0 * b * b) / 2.0;
  const double terms = std::abs(2.0 * J * dv) + 2.0 * b * b + a0 * a0 + af * af;
  const double w = 1e-6 * std::max(1.0, std::sqrt(terms));
  if (!(r2 > 0.0)) return 1;
  const double r = std::sqrt(r2);
  if (r <= w) return 1;
  int n = 0;
  if (lo <= -r + w) pieces[n][0] = lo, pieces[n++][1] = std::min(hi, -r + w);
  if (hi >= r - w) pieces[n][0] = std::max(lo, r - w), pieces[n++][1] = hi;
  return n;
}

// The cruise family: fastest change to (v_hi, 0), cruise, fastest change to (vf, af).
struct Cruise {
  Segments first, second;
  double t1{0.0}, t2{0.0}, d1{0.0}, d2{0.0};
  bool ok{false};
};

// The two velocity changes of the cruise family.
VelocityCase first_half(const PositionCase& c) noexcept {
  return {c.v0, c.a0, c.v_hi, 0.0, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
}
VelocityCase second_half(const PositionCase& c) noexcept {
  return {c.v_hi, 0.0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
}

// Their durations (HUGE_VAL: none) and which extremal each is: enough to tell whether a
// duration may cruise, before any profile is built.
struct HalfDurations {
  double t[2];
  bool upper[2];
  double total() const noexcept { return t[0] + t[1]; }
};

HalfDurations half_durations(const PositionCase& c) noexcept {
  HalfDurations d;
  d.t[0] = velocity_fastest_duration(first_half(c), &d.upper[0]);
  d.t[1] = velocity_fastest_duration(second_half(c), &d.upper[1]);
  return d;
}

Cruise cruise_halves(const PositionCase& c, const HalfDurations& d) noexcept {
  Cruise h;
  const VelocityCase halves[2] = {first_half(c), second_half(c)};
  Segments* out[2] = {&h.first, &h.second};
  for (int i = 0; i < 2; ++i) {
    out[i]->n = 0;
    if (d.t[i] == HUGE_VAL) return h;
    if (d.t[i] > 0.0 && !velocity_extremal(halves[i], d.t[i], d.upper[i], *out[i])) return h;
  }
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < h.first.n; ++i) x = advance(x, h.first.s[i]);
  h.d1 = x.p;
  h.t1 = h.first.duration();
  x = State{0.0, c.v_hi, 0.0};
  for (int i = 0; i < h.second.n; ++i) {
    x = advance(x, h.second.s[i]);
  }
  h.d2 = x.p;
  h.t2 = h.second.duration();
  h.ok = true;
  return h;
}

void cruise_segments(const Cruise& h, double cruise, Segments& out) noexcept {
  out.n = 0;
  for (int i = 0; i < h.first.n; ++i) out.add(h.first.s[i].duration, h.first.s[i].jerk);
  out.add(cruise, 0.0);
  for (int i = 0; i < h.second.n; ++i) out.add(h.second.s[i].duration, h.second.s[i].jerk);
}

// The smallest boundary candidate step 1 has found and its profile. Exact: it reaches dp
// within p_tolerance, the precision step 2 gives a profile of that duration; only such a
// profile is handed on to step 2 (CalculationScratch::minimum_profile).
struct Smallest {
  double t{HUGE_VAL};
  Segments s;
  bool exact{false};

  // negate: the profile was found for the mirrored case.
  void offer(double T, const Segments& profile, bool is_exact, bool negate) noexcept {
    if (!(T < t || (T == t && is_exact && !exact))) return;
    t = T;
    exact = is_exact;
    s = profile;
    if (negate) {
      for (int i = 0; i < s.n; ++i) s.s[i].jerk = -s.s[i].jerk;
    }
  }
};

// Durations at which the upper extremal ends exactly at dp, from t_from on (none is
// shorter than the fastest velocity change: see position_feasible): the cruise family's
// (cruise_root) and the others' (family_roots; minimum_only: only families that may hold
// one shorter than the smallest found so far). Offered to smallest (negate: c is the
// mirrored case).
int cruise_root(const PositionCase& c, const Cruise& h, double t_from, double* roots,
                Smallest& smallest, bool negate) noexcept {
  if (!h.ok || !(c.v_hi > 0.0)) return 0;
  const double cruise = (c.dp - h.d1 - h.d2) / c.v_hi;
  Segments s;
  cruise_segments(h, std::max(cruise, 0.0), s);
  const Tolerances tol = tolerances(c, s.duration());
  double p, scale;
  if (cruise >= -tol.t && evaluate(c, s, tol, p, &scale) && s.duration() >= t_from &&
      reaches_dp(c, s, p, scale,
                 [&c, cruise](double sc) { return cruise_p_tolerance(c, sc, cruise); })) {
    roots[0] = s.duration();
    smallest.offer(s.duration(), s, std::abs(p - c.dp) <= p_tolerance(c, scale), negate);
    return 1;
  }
  return 0;
}

// One family's share of family_roots: its roots appended to roots[count ..).
template <Family F>
void roots_of_family(const PositionCase& c, double v_hi_widened, double t_from, bool minimum_only,
                     double* roots, int& count, Smallest& smallest, bool negate) noexcept {
  double f_lo = 0.0, f_hi = -1.0;
  family_range<F>(c, f_lo, f_hi);
  if (!(f_lo <= f_hi)) return;
  constexpr bool none = F == Family::None;
  // Widened a little: a root on the edge of a family's range (two families meeting,
  // common with round-number inputs) must not fall between both by rounding.
  const double lo = none ? f_lo : f_lo - 1e-9 * std::max(1.0, std::abs(f_lo));
  const double hi = std::isfinite(f_hi) ? f_hi + 1e-9 * std::max(1.0, std::abs(f_hi)) : 1e300;
  // The parts of [lo, hi] where the family's plateau lasts (plateau_pieces), and of them
  // those whose durations reach into [t_from, t_to]: each family's duration is monotone in
  // its parameter (family_duration; margin 1e-6 relative).
  const double t_to = minimum_only ? smallest.t : HUGE_VAL;
  double pieces[2][2];
  double v_lo = lo, v_hi = hi;
  velocity_range<F>(c, v_hi_widened, v_lo, v_hi);
  if (!(v_lo <= v_hi)) return;
  const int n_pieces = plateau_pieces<F>(c, v_lo, v_hi, pieces);
  bool searched[2] = {false, false};
  for (int i = 0; i < n_pieces; ++i) {
    const double d_lo = family_duration<F>(c, pieces[i][0]);
    const double d_hi = pieces[i][1] < 1e300 ? family_duration<F>(c, pieces[i][1]) : HUGE_VAL;
    const double margin = 1e-6 * std::max({1.0, std::abs(d_lo), std::abs(d_hi)});
    searched[i] = !(std::max(d_lo, d_hi) < t_from - margin || std::min(d_lo, d_hi) > t_to + margin);
  }
  if (!searched[0] && !searched[1]) return;
  const Poly eq = family_equation<F>(c);  // built in place (a copy of it stalled)
  double xs[2 * Poly::kMaxDegree];
  int nr = 0;
  for (int i = 0; i < n_pieces; ++i) {
    if (searched[i]) nr += real_roots(eq, pieces[i][0], pieces[i][1], xs + nr);
  }
  if (nr == 0) return;
  for (int r = 0; r < nr; ++r) {
    double x = xs[r];
    if (none && !(x > 0.0)) continue;  // m = 0 is the pole of the none family
    Segments s;
    // A root whose profile has a duration far below zero is none: polishing moves it by
    // orders of magnitude less than this.
    family_segments<F>(c, x, s);
    const double t_neg = -1e-6 * std::max(1.0, s.duration());
    if (std::any_of(s.s.begin(), s.s.begin() + s.n,
                    [t_neg](const Segment& g) { return !(g.duration >= t_neg); })) {
      continue;
    }
    // Polish on the exact integration: eq(x) = scale(x) (p(x) - dp). Near a double root
    // (eq' ~ 0) a Newton step can go astray: keep the best iterate.
    // Far below the acceptance tolerance: a polished root stops there.
    const double good_enough = 1e-3 * p_tolerance(c, 0.0);
    // Most roots need no polish: s (of x) is checked as it is first. A profile that breaks
    // a limit is dropped as it is: polishing moves x by the position's error, far less
    // than such a profile is off (it rescued none of 19,000 on the oracle files).
    Tolerances tol = tolerances(c, s.duration());
    double p = 0.0, scale = 0.0;
    bool ok = evaluate(c, s, tol, p, &scale);
    if (!ok) continue;
    if (!(std::abs(p - c.dp) <= good_enough)) {
      const Poly deq = eq.derivative();
      double best_x = x, best_err = HUGE_VAL;
      for (int it = 0; it < 4; ++it) {
        family_segments<F>(c, x, s);
        State end{0.0, c.v0, c.a0};
        for (int i = 0; i < s.n; ++i) end = advance(end, s.s[i]);
        const double err = end.p - c.dp;
        if (std::abs(err) < best_err) best_x = x, best_err = std::abs(err);
        const double slope = deq(x);
        if (std::abs(err) <= good_enough || slope == 0.0) break;
        const double nx = x - err * equation_scale<F>(x) / slope;
        if (!(nx >= lo && nx <= hi) || (none && !(nx > 0.0))) break;
        x = nx;
      }
      x = best_x;
      family_segments<F>(c, x, s);
      tol = tolerances(c, s.duration());
      ok = evaluate(c, s, tol, p, &scale);
    }
    if (ok && reaches_dp(c, s, p, scale, [&c](double sc) { return root_p_tolerance(c, sc); })) {
      const double T = s.duration();  // durations a rounding below zero clamped
      if (T < t_from) continue;
      roots[count++] = T;
      smallest.offer(T, s, std::abs(p - c.dp) <= p_tolerance(c, scale), negate);
    }
  }
}

// The families in order, the most frequent minimum first (none: two thirds of the 1-DOF
// oracle problems): when only the minimum is wanted, its root bounds the others' durations.
int family_roots(const PositionCase& c, double t_from, bool minimum_only, double* roots,
                 Smallest& smallest, bool negate) noexcept {
  int count = 0;
  const double v_hi = widened_v_hi(c);
  roots_of_family<Family::None>(c, v_hi, t_from, minimum_only, roots, count, smallest, negate);
  roots_of_family<Family::Acc0Acc1>(c, v_hi, t_from, minimum_only, roots, count, smallest, negate);
  roots_of_family<Family::Acc0>(c, v_hi, t_from, minimum_only, roots, count, smallest, negate);
  roots_of_family<Family::Acc1>(c, v_hi, t_from, minimum_only, roots, count, smallest, negate);
  return count;
}

// The upper extremal of duration T: the candidate of largest final position.
bool upper_extremal(const PositionCase& c, const Cruise& h, double T, Segments& out,
                    double& p_end) noexcept {
  const double J = kJ, a0 = c.a0, af = c.af, ah = c.a_hi, al = c.a_lo;
  const double dv = c.vf - c.v0;
  const Tolerances tol = tolerances(c, T);
  bool found = false;
  p_end = -HUGE_VAL;
  auto consider = [&](Segments& s) {
    for (int i = 0; i < s.n; ++i) {
      if (!(s.s[i].duration >= -tol.t)) return;  // before integrating: evaluate's first test
    }
    double p;
    if (evaluate(c, s, tol, p) && p > p_end) {
      p_end = p;
      out = s;
      found = true;
    }
  };
  Segments s;
  if (h.ok && T >= h.t1 + h.t2 - tol.t) {
    cruise_segments(h, std::max(T - h.t1 - h.t2, 0.0), s);
    consider(s);
    if (found) return true;  // the cruise at v_hi dominates every slower profile
  }
  {  // none
    const double m = 0.5 * (J * T + a0 - af);
    if (m > 0.0) {
      const double k = none_k(c);
      const double a1 = 0.5 * (m + k / m), a5 = 0.5 * (k / m - m);
      s.n = 0;
      s.add((a1 - a0) / J, J);
      s.add(m / J, -J);
      s.add((af - a5) / J, J);
      consider(s);
    }
  }
  {  // acc0
    const double t1 = (ah - a0) / J;
    const double cc = 2.0 * J * dv + a0 * a0 - af * af + 2.0 * ah * af - 2.0 * J * ah * (T - t1);
    const double disc = ah * ah - 0.5 * cc;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      for (double a5 : {ah - r, ah + r}) {
        s.n = 0;
        s.add(t1, J);
        s.add(T - t1 - (ah - a5) / J - (af - a5) / J, 0.0);
        s.add((ah - a5) / J, -J);
        s.add((af - a5) / J, J);
        consider(s);
      }
    }
  }
  {  // acc1
    const double t4 = (af - al) / J;
    const double cc = 2.0 * J * al * (T - t4) + 2.0 * al * a0 - 2.0 * J * dv - a0 * a0 + af * af;
    const double disc = al * al - 0.5 * cc;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      for (double a1 : {al - r, al + r}) {
        s.n = 0;
        s.add((a1 - a0) / J, J);
        s.add((a1 - al) / J, -J);
        s.add(T - (a1 - a0) / J - (a1 - al) / J - t4, 0.0);
        s.add(t4, J);
        consider(s);
      }
    }
  }
  {  // acc0 + acc1
    const double t1 = (ah - a0) / J, t3 = (ah - al) / J, t5 = (af - al) / J;
    const double R =
        dv - ((ah * ah - a0 * a0) + (ah * ah - al * al) + (af * af - al * al)) / (2.0 * J);
    const double S = T - t1 - t3 - t5;
    const double t2 = (R - al * S) / (ah - al);
    s.n = 0;
    s.add(t1, J);
    s.add(t2, 0.0);
    s.add(t3, -J);
    s.add(S - t2, 0.0);
    s.add(t5, J);
    consider(s);
  }
  return found;
}

// A velocity change (v0, a0) -> (vf, af) at a boundary of its feasible durations (the
// fastest change, or the end of an interval before a blocked one) that ends at dp. At such
// a duration the change is unique, so the reachable positions shrink to one point: the
// upper and lower extremals coincide and the families meet in a double root, which a
// rounding-level offset of the start (a state sampled off the previous plan, as when
// re-planning every cycle near the end, where a DOF is on its last arcs) turns into no
// real root at all. So these durations are tested directly, accepting the position and
// velocity within 5e-9 of their scales: inside the precision the generator promises
// (1e-8), and the offset is kept, not amplified. T_hint < 0: any duration; else only a
// duration close to T_hint, made exactly T_hint.
bool change_reaches(const PositionCase& c, double T_hint, Segments& s, Segments& out) noexcept {
  const double tau = s.duration();
  if (!(tau > 0.0)) return false;
  if (T_hint >= 0.0) {
    // Several DOFs at such a point agree on it only to the synchronization's tolerance
    // (1e-7 relative, floored at one second: calculator.cpp): a DOF asked for a little longer
    // arrives that much early and goes on with the target's acceleration (zero jerk), which keeps a
    // exact and moves p and v by vf and af times the difference (checked below). A duration asked a
    // rounding shorter shortens the last arc.
    const double one_second = 1e6 * c.t_floor, d = T_hint - tau;
    if (d > 2e-7 * std::max(tau, one_second) || -d > 1e-8 * std::max(tau, c.t_floor)) {
      return false;
    }
    if (d > 0.0) {
      s.add(d, 0.0);
    } else {
      s.s[s.n - 1].duration += d;
    }
  }
  const Tolerances tol = tolerances(c, tau);
  State end;
  double scale = 0.0;
  if (!integrate_checked(s, State{0.0, c.v0, c.a0}, box_for(c, tol), end, &scale)) return false;
  const double v_scale = std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf)});
  if (std::abs(end.v - c.vf) <= 5e-9 * v_scale && std::abs(end.a - c.af) <= 1e2 * tol.a &&
      reaches_dp(c, s, end.p, scale, [&c](double sc) {
        return 5e-9 * std::max({c.p_floor, std::abs(c.dp), sc});
      })) {
    out = s;
    return true;
  }
  return false;
}

// What step 1 learns from the velocity changes alone.
struct Changes {
  double t[16];  // durations of the unique changes that reach dp
  int n{0};
  double fastest{0.0};          // the fastest change's duration
  double p_fastest{HUGE_VAL};   // and the position it reaches (HUGE_VAL: none found)
  bool one_interval{false};     // no blocked velocity interval: every T >= fastest changes v
  Smallest* smallest{nullptr};  // offered the durations in t
};

bool unique_velocity_change(const PositionCase& c, double T_hint, Segments& out,
                            Changes* changes = nullptr) noexcept {
  // Asked for a duration: the change closest to it.
  bool found = false;
  double closest = HUGE_VAL;
  // Not asked for a duration, a change is first integrated plainly: one whose end misses
  // (vf, dp) by twice what change_reaches accepts is not looked at further. p_end: the
  // position it ends at.
  const double v_scale = std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf)});
  auto misses = [&](const Segments& s, double& p_end) {
    double p_max;
    const State x = integrate_plain(c, s, p_max);
    p_end = x.p;
    return !(std::abs(x.v - c.vf) <= 1e-8 * v_scale) ||
           !(std::abs(x.p - c.dp) <= 1e-8 * std::max({c.p_floor, std::abs(c.dp), p_max}));
  };
  // p_end: where s ends (the plain integration's result), for the caller.
  auto consider = [&](Segments& s, double& p_end) {
    const double gap = std::abs(s.duration() - T_hint);
    if (T_hint < 0.0 && misses(s, p_end)) return;
    Segments r;
    if (!change_reaches(c, T_hint, s, r)) return;
    if (!found || gap < closest) out = r, closest = gap;
    found = true;
    if (changes) {
      changes->t[changes->n++] = r.duration();
      if (changes->smallest) changes->smallest->offer(r.duration(), r, false, false);
    }
  };
  // A single full-jerk arc is degenerate for the velocity solver too (a rounding-level
  // offset sends it to a profile of another shape): tried on its own.
  // Most arcs end far from vf: the arc of jerk j changes v by (af^2 - a0^2) / 2j, against
  // which misses' test (1e-8 of the velocities) is tested first, with room for the rounding
  // of both.
  const double arc_dv = 0.5 * (c.af * c.af - c.a0 * c.a0) / kJ;
  const double arc_room = 1e-6 * std::max({v_scale, c.a0 * c.a0 / kJ, c.af * c.af / kJ});
  for (const double j : {kJ, -kJ}) {
    if (!((c.af - c.a0) * j > 0.0)) continue;
    if (T_hint < 0.0 && !(std::abs(c.v0 + (j > 0.0 ? arc_dv : -arc_dv) - c.vf) <= arc_room)) {
      continue;
    }
    Segments s;
    s.add((c.af - c.a0) / j, j);
    double p_end;
    consider(s, p_end);
  }
  const VelocityCase vc{c.v0, c.a0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
  // A boundary T of the velocity change's feasible set: far from a duration asked for?
  auto off_hint = [&](double T) {
    return T_hint >= 0.0 && std::abs(T - T_hint) > 2e-7 * std::max(T, 1e6 * c.t_floor);
  };
  // Without a blocked interval the set's only finite boundary is the fastest change, whose
  // profile is an extremal: no set to build, no profile to solve for.
  {
    double T;
    Segments s;
    if (velocity_fastest_unblocked(vc, T, s)) {
      if (!std::isfinite(T)) return found;
      if (changes) {
        changes->fastest = T;
        changes->one_interval = true;
        if (T == 0.0) changes->p_fastest = 0.0;
      }
      if (!(T > 0.0) || off_hint(T)) return found;
      double p_end = HUGE_VAL;
      consider(s, p_end);
      if (changes) {
        if (T_hint >= 0.0) misses(s, p_end);  // not integrated by consider then
        changes->p_fastest = p_end;
      }
      return found;
    }
  }
  CalculationScratch set;
  if (!velocity_feasible(vc, set)) return found;
  if (changes) {
    changes->fastest = set.minimum();
    changes->one_interval = set.size() == 1;
    if (set.minimum() == 0.0) changes->p_fastest = 0.0;
  }
  for (std::size_t i = 0; i < set.size(); ++i) {
    for (const double T : {set[i].lo, set[i].hi}) {
      if (!(T > 0.0) || !std::isfinite(T) || off_hint(T)) continue;
      Segment seg[16];
      const int n = velocity_profile(vc, T, seg);
      if (n <= 0 || n > 8) continue;
      Segments s;
      for (int k = 0; k < n; ++k) s.add(seg[k].duration, seg[k].jerk);
      double p_end = HUGE_VAL;
      consider(s, p_end);
      if (changes && i == 0 && T == set[0].lo) {
        if (T_hint >= 0.0) misses(s, p_end);  // not integrated by consider then
        changes->p_fastest = p_end;
      }
    }
  }
  return found;
}

// A lower bound of the cruise family's duration from the halves' shapes without the
// acceleration bound. For a start inside the limits, v0 + a0 |a0| / 2j <= v_hi, the first
// half rises to a peak ap and falls to zero: v_hi - v0 = (2 ap^2 - a0^2) / 2j, lasting
// (2 ap - a0) / j; for a target in them, vf + af |af| / 2j <= v_hi, the second falls to a
// valley -aq and rises to af: v_hi - vf = (2 aq^2 - af^2) / 2j, lasting (2 aq + af) / j. An
// acceleration bound below the peak only lengthens them. The radicands are lowered by their
// rounding, so the bound never exceeds the exact one.
double peak_bound(const PositionCase& c) noexcept {
  auto ramp = [&c](double dv, double a) {
    const double exact = kJ * dv + 0.5 * a * a;
    const double rounding = 1e-15 * (kJ * (std::abs(c.v_hi) + std::abs(dv)) + a * a);
    return std::sqrt(std::max(exact - rounding, 0.0));
  };
  const double ap = ramp(c.v_hi - c.v0, c.a0), aq = ramp(c.v_hi - c.vf, c.af);
  return (std::max(2.0 * ap - c.a0, 0.0) + std::max(2.0 * aq + c.af, 0.0)) / kJ;
}

// Both directions of one case, with the cruise halves computed once.
struct Prepared {
  PositionCase up, down;
  explicit Prepared(const PositionCase& c) noexcept : up(c), down(mirrored(c)) {}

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
      if (T < (1.0 - 1e-9) * bound) return kNoCruise;
      if (T < (1.0 - 1e-9) * peak_bound(c)) return kNoCruise;
      if (!known_[i]) durations_[i] = half_durations(c), known_[i] = true;
      if (T < (1.0 - 1e-9) * durations_[i].total()) return kNoCruise;
      new (&cruise_[i].value) Cruise(cruise_halves(c, durations_[i]));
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
  mutable bool built_[2]{false, false};
  mutable bool known_[2]{false, false};
  mutable Unbuilt cruise_[2];
  mutable HalfDurations durations_[2];
};

const Cruise Prepared::kNoCruise{};

}  // namespace

bool position_extremal(const PositionCase& c, double T, bool upper, Segments& out,
                       double& p_end) noexcept {
  return Prepared(c).extremal(T, upper, out, p_end);
}

namespace {

// Membership of a duration between two boundaries: the target between the extremals.
bool feasible_at(const Prepared& q, const PositionCase& c, double T) noexcept {
  Segments u, l;
  double pu, pl;
  if (!q.extremal(T, true, u, pu) || !q.extremal(T, false, l, pl)) return false;
  const double tol = p_tolerance(c, std::max(std::abs(pu), std::abs(pl)));
  return pl - tol <= c.dp && c.dp <= pu + tol;
}

// The first feasible duration after t_from (-1: none found), by bisection on the membership
// test: a slow last resort (about 150 pairs of extremals) for when no family gives a root.
double first_feasible(const Prepared& q, const PositionCase& c, double t_from) noexcept {
  double lo = std::max(t_from, 0.0);
  double step = 1e-9 * std::max(lo, c.t_floor);
  double hi = lo + step;
  for (int it = 0; !feasible_at(q, c, hi); ++it, step *= 4.0, hi = lo + step) {
    if (it == 40) return -1.0;
  }
  for (int it = 0; it < 200 && hi - lo > 4e-16 * hi; ++it) {
    const double mid = lo + 0.5 * (hi - lo);
    if (feasible_at(q, c, mid)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

}  // namespace

namespace {

// Rest-to-rest time-optimal duration over a distance D >= 0 with |v| <= v, |a| <= 1 and
// |j| <= 1: the acceleration and the velocity limit each reached or not.
double rest_to_rest(double D, double v) noexcept {
  // No limit reached: D = 2 t^3, T = 4 t, when t <= 1 and t^2 <= v (h = t^3).
  const double h = 0.5 * D;
  if (h <= 1.0 && h * h <= v * v * v) return 4.0 * std::cbrt(h);
  if (h <= 1.0 || v <= 1.0) {
    // The velocity limit before (or without) the acceleration's: cruise at v.
    const double ramp = v <= 1.0 ? 2.0 * std::sqrt(v) : v + 1.0;
    if (D >= v * ramp) return D / v + ramp;
  }
  // The acceleration limit reached: peak velocity vp with D = vp (vp + 1), T = 2 (vp + 1).
  const double vp = 0.5 * (-1.0 + std::sqrt(1.0 + 4.0 * D));
  if (vp <= v) return 2.0 * (vp + 1.0);
  return D / v + v + 1.0;
}

}  // namespace

double position_estimate(const PositionCase& c) noexcept {
  Segments fastest;
  if (!velocity_fastest({c.v0, c.a0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor}, fastest)) {
    return HUGE_VAL;
  }
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < fastest.n; ++i) x = advance(x, fastest.s[i]);
  // The fastest change, and a rest-to-rest motion over the distance it leaves. (The cruise
  // family's root where it exists, exact when the minimum cruises, orders random DOFs no
  // better and costs twice as much.)
  const double v = std::max(std::min(c.v_hi, -c.v_lo), 1e-300);
  return fastest.duration() + rest_to_rest(std::abs(c.dp - x.p), v);
}

bool position_feasible(const PositionCase& c, CalculationScratch& out, SetMode mode,
                       LastResort last_resort) noexcept {
  out.minimum_profile.valid = false;
  // No profile is faster than the fastest velocity change: family roots below it are its
  // double root found to about the square root of the rounding (the exact duration is
  // among the unique changes when it reaches dp). Roots above it are kept: the target a
  // rounding off the unique change's end opens an interval right after it.
  Smallest smallest;
  Changes changes;
  changes.smallest = &smallest;
  Segments unique;
  unique_velocity_change(c, -1.0, unique, &changes);
  const Prepared q(c);
  double cand[80];
  int n = 0;
  if (mode == SetMode::MinimumOnly) {
    // Only the minimum. At the fastest change both extremals end at p_fastest, and while
    // no velocity interval is blocked they move apart continuously as T grows: the first
    // duration that reaches a dp beyond p_fastest is the first root of upper(T) = dp, one
    // before it the first root of lower(T) = dp. So one direction suffices; both are
    // solved when dp is too close to tell, or when that direction finds nothing.
    bool up = true, down = true;
    if (changes.one_interval && std::isfinite(changes.p_fastest)) {
      const double margin =
          1e-6 * std::max({c.p_floor, std::abs(c.dp), std::abs(changes.p_fastest)});
      down = !(c.dp > changes.p_fastest + margin);
      up = !(c.dp < changes.p_fastest - margin);
    }
    auto side = [&](bool upper) {
      const PositionCase& s = upper ? q.up : q.down;
      int m = family_roots(s, changes.fastest, true, cand + n, smallest, !upper);
      const Cruise& h = q.halves(upper, smallest.t);
      return m + cruise_root(s, h, changes.fastest, cand + n + m, smallest, !upper);
    };
    if (up) n += side(true);
    if (down) n += side(false);
    if (n == 0 && up != down) n += side(!up);
  } else {
    for (const bool upper : {true, false}) {
      const PositionCase& s = upper ? q.up : q.down;
      n += cruise_root(s, q.halves(upper, HUGE_VAL), changes.fastest, cand + n, smallest, !upper);
      n += family_roots(s, changes.fastest, false, cand + n, smallest, !upper);
    }
  }
  for (int e = 0; e < changes.n; ++e) cand[n++] = changes.t[e];
  // No motion is decided by at_target alone, the test step 2 makes for it: a family's root
  // at T = 0 (a double root there, accepted to ten times that tolerance) is dropped.
  n = static_cast<int>(std::remove_if(cand, cand + n, [](double t) { return !(t > 0.0); }) - cand);
  if (at_target(c)) {
    cand[n++] = 0.0;
    smallest.offer(0.0, Segments{}, true, false);
  }
  if (n == 0 && last_resort == LastResort::Search) {
    // No boundary found: every family's root lost in the rounding of its equation. That
    // happens where the target is a little off the fastest change's end and the motion
    // passes through positions orders of magnitude larger (a velocity reversal at hundreds
    // of m/s, ending millimetres from its start): the equations' coefficients carry the
    // rounding of those magnitudes. The extremals themselves are integrated to that
    // precision, so the first feasible duration is searched on them directly.
    const double t = first_feasible(q, c, changes.fastest);
    if (t >= 0.0) cand[n++] = t;
  }
  const bool ok = build_feasible_set(
      cand, n, [&q, &c](double T) { return feasible_at(q, c, T); }, out, mode);
  if (ok && smallest.exact && smallest.t == out.minimum()) {
    MinimumProfile& m = out.minimum_profile;
    m.n = static_cast<std::uint8_t>(smallest.s.n);
    for (int i = 0; i < smallest.s.n; ++i) {
      m.duration[i] = smallest.s.s[i].duration;
      m.jerk[i] = smallest.s.s[i].jerk;
    }
    m.valid = true;
  }
  return ok;
}

bool position_resolve(const PositionCase& c, CalculationScratch& out, double t_from) noexcept {
  const Prepared q(c);
  double cand[PendingBoundaries::kCapacity];
  const int m = out.pending.n;
  std::copy(out.pending.t.begin(), out.pending.t.begin() + m, cand);
  out.pending.n = 0;
  return resolve_feasible_set(
      cand, m, [&q, &c](double T) { return feasible_at(q, c, T); }, out, t_from);
}

namespace {

// The fastest change to (vc, 0), a cruise at vc, the fastest change to (vf, af), lasting T;
// f = final position - dp. False when the changes alone last longer than T.
bool cruise_at(const PositionCase& c, double T, double vc, Segments& out, double& f) noexcept {
  Segments first, second;
  if (!velocity_fastest({c.v0, c.a0, vc, 0.0, c.a_hi, c.a_lo, c.v_floor, c.a_floor}, first) ||
      !velocity_fastest({vc, 0.0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor}, second)) {
    return false;
  }
  const double cruise = T - first.duration() - second.duration();
  if (cruise < 0.0) return false;
  out.n = 0;
  for (int i = 0; i < first.n; ++i) out.add(first.s[i].duration, first.s[i].jerk);
  out.add(cruise, 0.0);
  for (int i = 0; i < second.n; ++i) out.add(second.s[i].duration, second.s[i].jerk);
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < out.n; ++i) x = advance(x, out.s[i]);
  f = x.p - c.dp;
  return true;
}

// Step 2 for durations long enough that both extremals cruise: the cruise velocity vc that
// reaches dp (regula falsi, Illinois variant, on the bracket [v_lo, v_hi]). The extremals'
// final positions then differ by about (v_hi - v_lo) T, and a blend of them would lose that
// times 1e-16 of the target's precision; this profile keeps it.
bool cruise_profile(const PositionCase& c, double T, Segments& out) noexcept {
  double a = c.v_lo, b = c.v_hi, fa, fb;
  Segments sa, sb;
  if (!cruise_at(c, T, a, sa, fa) || !cruise_at(c, T, b, sb, fb) || fa > 0.0 || fb < 0.0) {
    // Bracket around the mean velocity instead, widening while the cruise exists.
    const double g = std::clamp(c.dp / T, c.v_lo, c.v_hi);
    double h = std::max(std::abs(g), c.v_floor * 1e-6);
    a = b = g;
    if (!cruise_at(c, T, g, sa, fa)) return false;
    sb = sa;
    fb = fa;
    for (int it = 0; it < 60 && (fa > 0.0 || fb < 0.0); ++it, h *= 2.0) {
      if (fa > 0.0) {
        a = std::max(g - h, c.v_lo);
        if (!cruise_at(c, T, a, sa, fa)) return false;
      }
      if (fb < 0.0) {
        b = std::min(g + h, c.v_hi);
        if (!cruise_at(c, T, b, sb, fb)) return false;
      }
    }
    if (fa > 0.0 || fb < 0.0) return false;
  }
  // Well inside the final check's tolerance: the cruise carries most of the distance.
  const double tol = 1e-3 * p_tolerance(c, 0.0);
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    if (-fa <= tol) return out = sa, evaluate_ok(c, out, T);
    if (fb <= tol) return out = sb, evaluate_ok(c, out, T);
    double x = (a * fb - b * fa) / (fb - fa);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    Segments sx;
    double fx;
    if (!cruise_at(c, T, x, sx, fx)) return false;
    if (fx < 0.0) {
      a = x, fa = fx, sa = sx;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = x, fb = fx, sb = sx;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (b - a <= 1e-15 * std::max(std::abs(a), std::abs(b))) break;
  }
  out = std::abs(fa) < std::abs(fb) ? sa : sb;
  return evaluate_ok(c, out, T);
}

}  // namespace

int position_profile(const PositionCase& c, double T, Segment* out) noexcept {
  // No motion: only for a DOF already at its target (step 1's own test; a synchronized
  // duration of 0 asks every DOF for it, and one that is at its target only to the looser
  // precision of the final check has a longer minimum).
  if (T <= 0.0) return at_target(c) ? 0 : -1;
  const double T_asked = T;
  // T is one of the isolated durations of a unique velocity change, found with an offset.
  auto unique_change = [&c, T_asked, out] {
    Segments arc;
    if (!unique_velocity_change(c, T_asked, arc)) return -1;
    for (int i = 0; i < arc.n; ++i) out[i] = arc.s[i];
    return arc.n;
  };
  const Prepared q(c);
  Segments u, l;
  double pu, pl;
  bool has_u = q.extremal(T, true, u, pu), has_l = q.extremal(T, false, l, pl);
  // An isolated feasible duration (found to double-root precision) may sit a rounding
  // above T: look a few ulps later before giving up.
  for (int it = 0; it < 4 && !has_u && !has_l; ++it) {
    T *= 1.0 + 4e-16 * (1 << (3 * it));
    has_u = q.extremal(T, true, u, pu);
    has_l = q.extremal(T, false, l, pl);
  }
  if (!has_u || !has_l) {
    // At the end of a feasible interval the reachable set is one point and one family can
    // degenerate (a zero-length arc); the other extremal alone is the profile then.
    const Segments& one = has_u ? u : l;
    const double p_one = has_u ? pu : pl;
    if ((!has_u && !has_l) || std::abs(p_one - c.dp) > root_p_tolerance(c, std::abs(p_one))) {
      return unique_change();
    }
    for (int i = 0; i < one.n; ++i) out[i] = one.s[i];
    return one.n;
  }
  // A blend keeps about 1e-16 (pu - pl) of precision: fine unless the extremals are far
  // apart, as on long durations, where a profile cruising at the right velocity is found.
  const double spread = pu - pl;
  if (spread > 1e4 * std::max({c.p_floor, std::abs(c.dp)})) {
    Segments s;
    if (cruise_profile(c, T, s)) {
      for (int i = 0; i < s.n; ++i) out[i] = s.s[i];
      return s.n;
    }
  }
  double tol = root_p_tolerance(c, std::max(std::abs(pu), std::abs(pl)));
  if (c.dp < pl - tol || c.dp > pu + tol) {
    // Judged against the positions the extremals pass through, as step 1 judged the root
    // (evaluate's scale): a motion far out and back (a reversal at thousands of m/s ending
    // where it started) ends only to the rounding of those positions.
    tol = root_p_tolerance(c, std::max(passed_through(c, u), passed_through(c, l)));
    if (c.dp < pl - tol || c.dp > pu + tol)
      return unique_change();  // outside by more than rounding
  }
  return blend(u, l, blend_weight(pl, pu, c.dp), out);
}

}  // namespace steady::otg::detail
