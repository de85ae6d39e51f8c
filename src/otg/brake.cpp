#include "brake.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

// The velocity tolerance of a state: the rounding of v + a |a| / 2j, a few ulps of the terms
// it is summed from (the state's |v| and a^2 / 2j, and for a state the brake integrated,
// those of the states it was integrated from, m: a ramp from far outside moves v by
// a0^2 / 2j, a hold by its length times the level; the start is exact up to its
// normalization, m = 0), beyond 1e-12 of the band's edges; and never more than 1e-12 of |v|
// and the band, as before (where a hold's rounding exceeds that, the root is looked at a few
// roundings later: first_inside). 1e-12 of |v| alone took a start whose v + a |a| / 2j lay
// 3.8e-8 beyond v_max = 2.2 (4.6e-13 of its a0^2 / 2j = 83714, two thousand of its
// roundings) for inside: an overshoot no motion avoids, which the solvers' box, widened to
// it, then allowed for the whole motion (a synchronized blend passed v_max by 1.1e-8 of it).
double tol_v(const State& s, const BrakeBounds& b, double m) noexcept {
  const double band = std::max({b.v_floor, std::abs(b.v_hi), std::abs(b.v_lo)});
  return std::min(
      kBrakeInside * std::max(band, std::abs(s.v)),
      kBrakeInside * band + kBrakeRounding * std::max({m, std::abs(s.v), s.a * s.a / (2.0 * b.j)}));
}

// The magnitudes the velocity of a state integrated from s is summed from.
double magnitudes(const State& s, const BrakeBounds& b) noexcept {
  return std::max(std::abs(s.v), s.a * s.a / (2.0 * b.j));
}

constexpr double kTolA = kBrakeInside;  // normalized units: |a| bounds are of order 1

bool inside_to(const State& s, const BrakeBounds& b, double m) noexcept {
  if (s.a > b.a_hi + kTolA || s.a < b.a_lo - kTolA) return false;
  if (!b.check_velocity) return true;
  const double tv = tol_v(s, b, m);
  // Velocity where the acceleration reaches zero under full opposing jerk.
  const double v_stop = s.v + s.a * std::abs(s.a) / (2.0 * b.j);
  if (v_stop > b.v_hi + tv || v_stop < b.v_lo - tv) return false;
  // Outside the band the velocity must already be heading into it.
  if (s.v > b.v_hi + tv) return s.a < 0.0;
  if (s.v < b.v_lo - tv) return s.a > 0.0;
  return true;
}

// Roots of c0 + c1 t + c2 t^2 in (0, t_max], appended to out.
void quadratic_roots(double c0, double c1, double c2, double t_max, double* out, int& n) noexcept {
  auto push = [&](double t) {
    if (t > 0.0 && t <= t_max) out[n++] = t;
  };
  if (c2 == 0.0) {
    if (c1 != 0.0) push(-c0 / c1);
    return;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return;
  const double q = -0.5 * (c1 + std::copysign(std::sqrt(disc), c1));
  push(q / c2);
  if (q != 0.0) push(c0 / q);
}

// First instant in (0, t_max] at which the state moving with jerk j from s is inside the
// limits; negative when there is none. Insideness changes only where one of its boundary
// functions crosses its bound; each is a polynomial of degree <= 2 in t.
double first_inside(const State& s, double j, double t_max, const BrakeBounds& b,
                    double m) noexcept {
  double cand[24];
  int n = 0;
  const double J = b.j;
  // a(t) = a + j t against a_hi, a_lo, 0.
  for (double level : {b.a_hi, b.a_lo, 0.0}) quadratic_roots(s.a - level, j, 0.0, t_max, cand, n);
  if (b.check_velocity) {
    // v(t) = v + a t + j t^2 / 2.
    for (double level : {b.v_hi, b.v_lo}) {
      quadratic_roots(s.v - level, s.a, 0.5 * j, t_max, cand, n);
    }
    // v(t) +- a(t)^2 / (2J) = v +- a^2/2J + (a +- a j / J) t + (j / 2 +- j^2 / 2J) t^2.
    for (double sign : {1.0, -1.0}) {
      const double c0 = s.v + sign * s.a * s.a / (2.0 * J);
      const double c1 = s.a + sign * s.a * j / J;
      const double c2 = 0.5 * j + sign * j * j / (2.0 * J);
      for (double level : {b.v_hi, b.v_lo}) quadratic_roots(c0 - level, c1, c2, t_max, cand, n);
    }
  }
  cand[n++] = t_max;
  // Ascending (insertion: a dozen values at most, where std::sort's set-up outweighs them).
  for (int i = 1; i < n; ++i) {
    const double x = cand[i];
    int k = i;
    for (; k > 0 && x < cand[k - 1]; --k) cand[k] = cand[k - 1];
    cand[k] = x;
  }
  // inside_to(integrate(s, j, t), b, m), its acceleration test first without the rest of
  // the integration (integrate's a is s.a + t j): most candidates fail there.
  auto inside_at = [&](double t) {
    const double a = s.a + t * j;
    if (a > b.a_hi + kTolA || a < b.a_lo - kTolA) return false;
    return inside_to(integrate(s, j, t), b, m);
  };
  // A root is found to the rounding of its terms: after a hold of hours at a velocity far
  // beyond a narrow band, v + a t misses the band's edge by more than the band's own
  // tolerance at the root, and is inside a few roundings later (the set, once entered, lasts
  // far longer than that). So a candidate that is not inside is looked at a few roundings
  // later, before any later candidate counts: else a band narrower than a^2 / 2j, missed so
  // at its near edge, would be crossed to its far edge, where only one motion stays inside.
  auto nudged = [&](double c) {
    for (const double nudge : kBrakeRootNudges) {
      const double t = c * (1.0 + nudge);
      if (t <= t_max && inside_at(t)) return t;
    }
    return -1.0;
  };
  for (int i = 0; i < n; ++i) {
    if (!inside_at(cand[i])) continue;
    for (int k = 0; k < i; ++k) {
      const double t = nudged(cand[k]);
      if (t >= 0.0) return t;
    }
    return cand[i];
  }
  for (int i = 0; i < n; ++i) {
    const double t = nudged(cand[i]);
    if (t >= 0.0) return t;
  }
  return -1.0;
}

// The state after the brake's segments so far, integrated as the consumers integrate them:
// in SI one segment after the other, then normalized (without si: in the solver's units).
State integrated(const State& s, const Brake& out, const BrakeUnits* si) noexcept {
  if (!si) {
    State x = s;
    for (int i = 0; i < out.n; ++i) {
      x = integrate(x, out.segments[i].jerk, out.segments[i].duration);
    }
    return x;
  }
  State x = si->start;
  for (int i = 0; i < out.n; ++i) {
    x = integrate(x, out.segments[i].jerk * si->j, out.segments[i].duration * si->t);
  }
  return {x.p / si->p, x.v / si->v, x.a / si->a};
}

// The brake's end state: its segments from s, integrated as the consumers integrate them;
// in SI after a hold (below, where the ramp's rounding grows), else in the solver's units (a
// ramp alone ends within an ulp either way).
void brake_end(const State& s, Brake& out, const BrakeUnits* si) noexcept {
  out.end = integrated(s, out, out.n == 2 ? si : nullptr);
}

}  // namespace

bool inside_limits(const State& s, const BrakeBounds& b) noexcept { return inside_to(s, b, 0.0); }

bool compute_brake(const State& s, const BrakeBounds& b, Brake& out,
                   const BrakeUnits* si) noexcept {
  // All of it set: out may hold another DOF's brake (the calculator's notes).
  out.n = 0;
  out.end = s;
  if (inside_limits(s, b)) return true;
  const double J = b.j;
  double jerk = 0.0, level = 0.0;
  const bool v_check = b.check_velocity;
  if (s.a > b.a_hi) {
    jerk = -J;
    level = v_check && s.v + s.a * s.a / (2.0 * J) > b.v_hi ? b.a_lo : b.a_hi;
  } else if (s.a < b.a_lo) {
    jerk = J;
    level = v_check && s.v - s.a * s.a / (2.0 * J) < b.v_lo ? b.a_hi : b.a_lo;
  } else if (s.v + s.a * std::abs(s.a) / (2.0 * J) > b.v_hi) {
    // Even full opposing jerk leaves the velocity above the band when a reaches zero.
    jerk = -J;
    level = b.a_lo;
  } else {
    // ... or below it.
    jerk = J;
    level = b.a_hi;
  }
  // Ramp to the level at full jerk.
  const double t_ramp = std::max((level - s.a) / jerk, 0.0);
  const double m = magnitudes(s, b);
  double t = first_inside(s, jerk, t_ramp, b, m);
  if (t >= 0.0) {
    out.segments[out.n++] = {t, jerk};
    brake_end(s, out, si);
    return true;
  }
  if (t_ramp > 0.0) out.segments[out.n++] = {t_ramp, jerk};
  // The level held is where the consumers' integration of the ramp ends: an ulp of a start
  // 1000 times beyond the bound off the level, which over a hold of 3,000 s moved the
  // velocity by 2e-9 of a band edge the plan after the brake starts at (and ends at: the
  // property family BrakeEdges overshot v_min by that). Only a rounding off the level: else
  // (a start beyond what the tolerance of the acceleration covers) the level itself.
  State x = si ? integrated(s, out, si) : integrate(s, jerk, t_ramp);
  if (!si || !(std::abs(x.a - level) <= kTolA)) x.a = level;
  // Hold the level until inside. The velocity moves at rate `level`; bound the search by
  // the time to cross the whole velocity band plus the peak margin.
  if (level == 0.0) return false;
  const double span = std::abs(b.v_hi - b.v_lo) + std::abs(x.v - b.v_hi) + std::abs(x.v - b.v_lo) +
                      level * level / J;
  const double t_hold_max = span / std::abs(level);
  const double m_hold = std::max(m, magnitudes(x, b));
  t = first_inside(x, 0.0, t_hold_max, b, m_hold);
  if (t < 0.0) return false;
  out.segments[out.n++] = {t, 0.0};
  brake_end(s, out, si);
  return true;
}

// The acceleration changes at most at j, so entering [a_lo, a_hi] from above takes at least
// t_a = (a - a_hi) / j, and the velocity is then at least v_a = v + (a^2 - a_hi^2) / 2j (it
// rises least under -j). From there it falls at most at -a_lo, and must end in the band.
// Mirrored from below. With a inside its bounds and v outside the band: the way into the
// band at the acceleration bound that helps.
double entry_lower_bound(const State& s, const BrakeBounds& b) noexcept {
  double t_a = 0.0, v = s.v;
  if (s.a > b.a_hi) {
    t_a = (s.a - b.a_hi) / b.j;
    v = s.v + (s.a - b.a_hi) * (s.a + b.a_hi) / (2.0 * b.j);
  } else if (s.a < b.a_lo) {
    t_a = (b.a_lo - s.a) / b.j;
    v = s.v - (b.a_lo - s.a) * -(s.a + b.a_lo) / (2.0 * b.j);
  }
  if (!b.check_velocity) return t_a;
  if (v > b.v_hi) return t_a + (v - b.v_hi) / -b.a_lo;
  if (v < b.v_lo) return t_a + (b.v_lo - v) / b.a_hi;
  return t_a;
}

}  // namespace steady::otg::detail
