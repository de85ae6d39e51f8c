#include "extremal_profiles.hpp"

#include <algorithm>
#include <cmath>

namespace steady::otg::detail {

HalfDurations half_durations(const PositionCase& c) noexcept {
  HalfDurations d;
  d.t[0] = velocity_fastest_duration(first_half(c), &d.upper[0]);
  d.t[1] = velocity_fastest_duration(second_half(c), &d.upper[1]);
  return d;
}

Cruise cruise_halves(const PositionCase& c, const HalfDurations& d, bool distances) noexcept {
  Cruise h;
  const VelocityCase halves[2] = {first_half(c), second_half(c)};
  Segments* out[2] = {&h.first, &h.second};
  for (int i = 0; i < 2; ++i) {
    out[i]->n = 0;
    if (d.t[i] == HUGE_VAL) return h;
    if (d.t[i] > 0.0 && !velocity_extremal(halves[i], d.t[i], d.upper[i], *out[i])) return h;
  }
  h.t1 = h.first.duration();
  h.t2 = h.second.duration();
  h.ok = true;
  if (!distances) return h;
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < h.first.n; ++i) x = advance(x, h.first.s[i]);
  h.d1 = x.p;
  x = State{0.0, c.v_hi, 0.0};
  for (int i = 0; i < h.second.n; ++i) x = advance(x, h.second.s[i]);
  h.d2 = x.p;
  return h;
}

namespace {

// The rounding of r = sqrt(disc), the plateau families' root (acc0, acc1), whose
// discriminant sums terms of up to `hold` (2 j a T, the plateau's velocity over the whole
// duration: 1e7 time units make it 5e6 where the discriminant is 0.1) and of 2 j |v|.
double root_rounding(const PositionCase& c, double disc, double r, double hold) noexcept {
  const double terms =
      std::max({std::abs(hold), 2.0 * kJ * std::abs(c.v0), 2.0 * kJ * std::abs(c.vf), c.a0 * c.a0,
                c.af * c.af, c.a_hi * c.a_hi, c.a_lo * c.a_lo, std::abs(disc)});
  const double d = kPlateauRootUlps * kUlp * terms;
  return d / std::max(2.0 * r, std::sqrt(d));
}

}  // namespace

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
    // A profile of duration T: evaluate clamps durations a little below zero, which
    // lengthens it; more than a rounding of T, and it is a profile of another duration (a
    // cruise of -0.9 s clamped on a reversal of 3e10 s had the extremal miss dp by 6e9).
    if (evaluate(c, s, tol, p) && p > p_end &&
        s.duration() <= T + kExtremalDurationRounding * std::max(T, c.t_floor)) {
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
      // The none profile is the largest final position of every motion of duration T from
      // (v0, a0) to (vf, af) under the jerk bound alone: that maximum exists (bounded jerk,
      // a linear system), and its costate of a is, in s = T - t, s^2 / 2 + nu_v s + nu_a
      // (the costate of p is 1, of v nu_v + s), a quadratic of positive leading term, so the
      // jerk is +J, -J, +J with some pieces possibly empty; durations t1 + t2 + t3 = T and
      // the final a fix t2 = m / J, the final v then a1 (above): that is this profile. (An
      // abnormal maximum, costate of p 0, has the reachable positions one point: all
      // candidates end there.) Every other candidate is a motion of that set, so none
      // ends beyond it; keeping the limits, it is the extremal, and they are not built.
      // (Only a tie to rounding, a plateau of rounding length, could pick another before.)
      if (found) return true;
    }
  }
  {  // acc0
    const double t1 = (ah - a0) / J;
    const double hold = 2.0 * J * ah * (T - t1);
    const double cc = 2.0 * J * dv + a0 * a0 - af * af + 2.0 * ah * af - hold;
    const double disc = ah * ah - 0.5 * cc;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      const double rr = root_rounding(c, disc, r, hold);
      for (double a5 : {ah - r, ah + r}) {
        // A last arc a rounding of the root below zero (a5 beyond af): the ramp from the
        // plateau ends at af itself, the hold taking the rounding (clamped, the profile
        // ended off af by that: 1e-10 of the bound after a hold of 1e7 units).
        if (a5 > af && a5 - af <= rr) a5 = af;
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
    const double hold = 2.0 * J * al * (T - t4);
    const double cc = hold + 2.0 * al * a0 - 2.0 * J * dv - a0 * a0 + af * af;
    const double disc = al * al - 0.5 * cc;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      const double rr = root_rounding(c, disc, r, hold);
      for (double a1 : {al - r, al + r}) {
        // The first arc a rounding of the root below zero (a1 short of a0): the ramp to the
        // plateau starts at a0 itself (as acc0's last arc, above).
        if (a1 < a0 && a0 - a1 <= rr) a1 = a0;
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
    const double rounding = kPeakBoundRounding * (kJ * (std::abs(c.v_hi) + std::abs(dv)) + a * a);
    return std::sqrt(std::max(exact - rounding, 0.0));
  };
  const double ap = ramp(c.v_hi - c.v0, c.a0), aq = ramp(c.v_hi - c.vf, c.af);
  return (std::max(2.0 * ap - c.a0, 0.0) + std::max(2.0 * aq + c.af, 0.0)) / kJ;
}

bool position_extremal(const PositionCase& c, double T, bool upper, Segments& out,
                       double& p_end) noexcept {
  return Prepared(c).extremal(T, upper, out, p_end);
}

}  // namespace steady::otg::detail
