// Step 2 of the position interface: a profile of exactly the duration T that step 1 found
// feasible, the blend of the two extremals of duration T (one_dof.hpp), or on long durations
// a profile cruising at the velocity that reaches dp.

#include <algorithm>
#include <cmath>

#include "extremal_profiles.hpp"
#include "position_step1.hpp"

namespace steady::otg::detail {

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
    double h = std::max(std::abs(g), c.v_floor * kCruiseBracketFloor);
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
  const double tol = kPolishTarget * p_tolerance(c, 0.0);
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
    if (b - a <= kCruiseVelocityResolution * std::max(std::abs(a), std::abs(b))) break;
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
    T *= 1.0 + kIsolatedDurationNudge * (1 << (3 * it));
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
  if (spread > kBlendSpread * std::max({c.p_floor, std::abs(c.dp)})) {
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
