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
bool cruise_at(const PositionCase& c, double T, double vc, Segments& out, double& f,
               double* p_max = nullptr, double* cruise_length = nullptr) noexcept {
  Segments first, second;
  if (!velocity_fastest({c.v0, c.a0, vc, 0.0, c.a_hi, c.a_lo, c.v_floor, c.a_floor}, first) ||
      !velocity_fastest({vc, 0.0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor}, second)) {
    return false;
  }
  const double cruise = T - first.duration() - second.duration();
  if (cruise < 0.0) return false;
  if (cruise_length) *cruise_length = cruise;
  out.n = 0;
  for (int i = 0; i < first.n; ++i) out.add(first.s[i].duration, first.s[i].jerk);
  out.add(cruise, 0.0);
  for (int i = 0; i < second.n; ++i) out.add(second.s[i].duration, second.s[i].jerk);
  State x{0.0, c.v0, c.a0};
  double p = 0.0;
  for (int i = 0; i < out.n; ++i) {
    x = advance(x, out.s[i]);
    p = std::max(p, std::abs(x.p));
  }
  f = x.p - c.dp;
  if (p_max) *p_max = p;
  return true;
}

// Step 2 for durations long enough that both extremals cruise: the cruise velocity vc that
// reaches dp (regula falsi, Illinois variant, on the bracket [v_lo, v_hi]). The extremals'
// final positions then differ by about (v_hi - v_lo) T, and a blend of them would lose that
// times 1e-16 of the target's precision; this profile keeps it.
//
// rounding: the final position judged as step 1 judges the cruise family's root, to the
// rounding that the cruise multiplies the ramps' velocities into (cruise_p_tolerance): the
// cruise velocity is known only to ulps of the velocities the ramps pass, and a cruise of
// 869,000 time units at 5e-14 left adjacent velocities 2.6e-10 (of 1 m) apart in position,
// against the blend's 2e-10. The output's cruise correction (make_position_exact) takes
// that residue.
bool cruise_profile(const PositionCase& c, double T, Segments& out,
                    bool rounding = false) noexcept {
  auto accept = [&c, T, rounding](Segments& s) {
    if (!rounding) return evaluate_ok(c, s, T);
    double cruise = 0.0;
    for (int i = 0; i < s.n; ++i) {
      if (s.s[i].jerk == 0.0) cruise = std::max(cruise, s.s[i].duration);
    }
    const Tolerances tol = tolerances(c, T);
    double p, scale;
    return evaluate(c, s, tol, p, &scale) && reaches_dp(c, s, p, scale, [&c, cruise](double sc) {
             return cruise_p_tolerance(c, sc, cruise);
           });
  };
  double a = c.v_lo, b = c.v_hi, fa, fb, pa = 0.0, pb = 0.0;
  Segments sa, sb;
  // A bracket near the root first: the mean velocity g and a Newton step from it, the
  // cruise's length as the slope (the end moves by about that per unit of cruise velocity;
  // the halves' changes move it less). Where they do not bracket the root, the band's ends.
  bool near = false;
  {
    const double g = std::clamp(c.dp / T, c.v_lo, c.v_hi);
    double fg, pg, length;
    Segments sg;
    if (cruise_at(c, T, g, sg, fg, &pg, &length) && length > 0.0) {
      const double x = std::clamp(g - fg / length, c.v_lo, c.v_hi);
      double fx, px;
      Segments sx;
      if (fg == 0.0) {
        a = b = g, fa = fb = fg, pa = pb = pg, sa = sb = sg;
        near = true;
      } else if (x != g && cruise_at(c, T, x, sx, fx, &px) && (fx < 0.0) != (fg < 0.0)) {
        if (fg < 0.0) {
          a = g, fa = fg, pa = pg, sa = sg, b = x, fb = fx, pb = px, sb = sx;
        } else {
          a = x, fa = fx, pa = px, sa = sx, b = g, fb = fg, pb = pg, sb = sg;
        }
        near = true;
      }
    }
  }
  if (!near && (!cruise_at(c, T, a, sa, fa, &pa) || !cruise_at(c, T, b, sb, fb, &pb) || fa > 0.0 ||
                fb < 0.0)) {
    // Bracket around the mean velocity instead, widening while the cruise exists.
    const double g = std::clamp(c.dp / T, c.v_lo, c.v_hi);
    double h = std::max(std::abs(g), c.v_floor * kCruiseBracketFloor);
    a = b = g;
    if (!cruise_at(c, T, g, sa, fa, &pa)) return false;
    sb = sa;
    fb = fa;
    pb = pa;
    for (int it = 0; it < 60 && (fa > 0.0 || fb < 0.0); ++it, h *= 2.0) {
      if (fa > 0.0) {
        a = std::max(g - h, c.v_lo);
        if (!cruise_at(c, T, a, sa, fa, &pa)) return false;
      }
      if (fb < 0.0) {
        b = std::min(g + h, c.v_hi);
        if (!cruise_at(c, T, b, sb, fb, &pb)) return false;
      }
    }
    if (fa > 0.0 || fb < 0.0) return false;
  }
  // Well inside the final check's tolerance: the cruise carries most of the distance.
  const double tol = kPolishTarget * p_tolerance(c, 0.0);
  // An end is also settled within the rounding of its own evaluation, which the iteration
  // cannot get below: the velocity the cruise holds is the first change's end, known to ulps
  // of the velocities it passes from v0 to v (not v itself), and the cruise multiplies that
  // by T; the positions add ulps of the largest one passed (p). The final position is a step
  // function of v at that scale (a cruise of 240,871 units took two levels 5.3e-11 apart
  // over hundreds of ulps of v, and the bracket was narrowed for 17 more steps between them);
  // an end within kCruiseSettledUlps of those roundings is as close as any: taken.
  // (Judged by the ends' own residues ea, eb: fa and fb are halved by the Illinois steps.)
  const double v_ends = std::max(std::abs(c.v0), std::abs(c.vf));
  auto settled = [&](double e, double v, double p) {
    return e <= kCruiseSettledUlps * kUlp * (std::max(v_ends, std::abs(v)) * T + p);
  };
  double ea = -fa, eb = fb;
  int side = 0;
  for (int it = 0; it < 100; ++it) {
    if (-fa <= tol || settled(ea, a, pa)) return out = sa, accept(out);
    if (fb <= tol || settled(eb, b, pb)) return out = sb, accept(out);
    double x = (a * fb - b * fa) / (fb - fa);
    if (!(x > a && x < b)) x = 0.5 * (a + b);
    Segments sx;
    double fx, px;
    if (!cruise_at(c, T, x, sx, fx, &px)) return false;
    if (fx < 0.0) {
      a = x, fa = fx, sa = sx, pa = px, ea = -fx;
      if (side == -1) fb *= 0.5;
      side = -1;
    } else {
      b = x, fb = fx, sb = sx, pb = px, eb = fx;
      if (side == 1) fa *= 0.5;
      side = 1;
    }
    if (b - a <= kCruiseVelocityResolution * std::max(std::abs(a), std::abs(b))) break;
  }
  out = std::abs(fa) < std::abs(fb) ? sa : sb;
  return accept(out);
}

// A DOF at its target within rounding (step 1's at_target, for which 0 is feasible) holds
// its start's acceleration for T when that keeps it at the target within the same
// precision: the durations between 0 and the first exact one (a velocity 6e-15 m/s off
// the start's takes 1e-7 s to reach exactly) are feasible to that precision too, and a
// synchronized duration among them had no profile. -1: not at the target.
int hold(const PositionCase& c, double T, Segment* out) noexcept {
  if (!at_target(c)) return -1;
  Segments s;
  s.add(T, 0.0);
  if (!evaluate_ok(c, s, T)) return -1;
  out[0] = s.s[0];
  return 1;
}

// Whether s, from (v0, a0), ends at af to a few roundings of the accelerations it passes
// (the bounds are of order one here): not so when a segment of the wrong sign was clamped.
bool ends_at_af(const PositionCase& c, const Segments& s) noexcept {
  double a = c.a0;
  for (int i = 0; i < s.n; ++i) a += s.s[i].jerk * s.s[i].duration;
  return std::abs(a - c.af) <= 16.0 * kUlp * std::max({1.0, std::abs(c.a0), std::abs(c.af)});
}

// Whether the blend out[0, n) reaches dp only by holding an acceleration level that the
// solvers and the output take for a cruise's residue: a zero-jerk segment entered with
// |a| <= kZeroAcceleration is integrated at a = 0 (advance), and the output zeroes it
// (make_cruises_exact). The near-mirror extremals of a DOF at its target with a tiny velocity
// (v0 = vf = -1.2e-12 m/s over 35,649 s, whose drift v T the motion must cancel) blend to
// ramps to 3.8e-14 held for 0.0033 time units: held as a cruise, the end was 4.1e-8 m off.
// Only where that moves the end by more than a tenth of the promise (smaller misses the
// output's cruise correction takes: make_position_exact).
bool holds_a_level_below_cruises(const PositionCase& c, const Segment* out, int n) noexcept {
  // The accelerations alone first (integrate's own a + j t): most blends hold no such level.
  // (A zero-jerk segment leaves a as it is: adding its 0 could only turn -0 into +0, which
  // neither test sees, so it is skipped.)
  bool small = false;
  double a = c.a0;
  for (int i = 0; i < n; ++i) {
    if (out[i].jerk != 0.0) {
      a += out[i].duration * out[i].jerk;
    } else if (a != 0.0 && std::abs(a) <= kZeroAcceleration) {
      small = true;
      break;
    }
  }
  if (!small) return false;
  State x{0.0, c.v0, c.a0}, y = x;  // y: integrated as the solvers do
  double p_max = 0.0;
  for (int i = 0; i < n; ++i) {
    x = integrate(x, out[i].jerk, out[i].duration);
    y = advance(y, out[i]);
    p_max = std::max({p_max, std::abs(x.p), std::abs(y.p)});
  }
  return std::abs(y.p - x.p) >
         kSubResidueLevelMiss * std::max({c.p_floor, c.p_scale, std::abs(c.dp), p_max});
}

}  // namespace

int position_profile(const PositionCase& c, double T, Segment* out) noexcept {
  // No motion: only for a DOF already at its target (step 1's own test; a synchronized
  // duration of 0 asks every DOF for it, and one that is at its target only to the looser
  // precision of the final check has a longer minimum).
  const double T_asked = std::max(T, 0.0);
  // T is one of the isolated durations of a unique velocity change, found with an offset.
  auto unique_change = [&c, T_asked, out] {
    Segments arc;
    if (!unique_velocity_change(c, T_asked, arc)) return -1;
    for (int i = 0; i < arc.n; ++i) out[i] = arc.s[i];
    return arc.n;
  };
  // A duration of 0: at the target, or a unique change that short (an arc of a denormal's
  // length, which step 1 accepted as reaching the target: the same test here).
  if (T <= 0.0) return at_target(c) ? 0 : unique_change();
  const Prepared q(c, false);  // the extremals alone: no cruise distances
  Segments u, l;
  double pu, pl;
  const bool has_u = q.extremal(T, true, u, pu), has_l = q.extremal(T, false, l, pl);
  if (!has_u || !has_l) {
    // At the end of a feasible interval the reachable set is one point and one family can
    // degenerate (a zero-length arc); the other extremal alone is the profile then, unless
    // it ends with the acceleration off af beyond rounding: the extremal of a T a rounding
    // short of that end clamps an arc of the wrong sign to zero (9e-10 of the bound, after a
    // brake whose end came back from seconds an ulp short), and the unique velocity change
    // of the end, when it reaches the target, is that point's own motion.
    const Segments& one = has_u ? u : l;
    const double p_one = has_u ? pu : pl;
    if ((!has_u && !has_l) || std::abs(p_one - c.dp) > root_p_tolerance(c, std::abs(p_one))) {
      const int n = unique_change();
      return n >= 0 ? n : hold(c, T_asked, out);
    }
    if (!ends_at_af(c, one)) {
      if (const int n = unique_change(); n >= 0) return n;
    }
    for (int i = 0; i < one.n; ++i) out[i] = one.s[i];
    return one.n;
  }
  // Extremals that coincide to the precision a root is accepted to: T is within a rounding
  // of a boundary of the velocity change's durations (a double root), where the reachable
  // positions shrink to one point and the extremals' formulas keep only half the digits (an
  // arc of -2e-10 clamped to zero, the final acceleration that much off); the unique change
  // of that boundary, when it reaches the target, is the motion itself.
  if (pu - pl <= root_p_tolerance(c, std::max(std::abs(pu), std::abs(pl))) &&
      !(ends_at_af(c, u) && ends_at_af(c, l))) {
    if (const int n = unique_change(); n >= 0) return n;
  }
  // A blend keeps about 1e-16 (pu - pl) of precision: fine unless the extremals are far
  // apart, as on long durations, where a profile cruising at the right velocity is found.
  // So too for a DOF at its target within rounding whose acceleration is of the size the
  // calculator's cruise correction takes for a residue (kCruiseResidue of the larger bound,
  // make_cruises_exact): its extremals are near mirror images whose arcs differ by that
  // acceleration, and their blend is a dozen slivers of jerk around levels of 1e-15, which
  // the correction zeroed one by one, leaving a = 2e-15 m/s^2 over 6000 s (5e-8 m). The
  // cruise profile ramps the acceleration to zero once.
  auto residue = [](double a) { return a != 0.0 && std::abs(a) <= kCruiseResidue; };
  // (At the target in p and v: the acceleration may be further off than at_target allows, a
  // start at 1.5e-15 m/s^2 for a target at -2.3e-11 m/s^2 had the same slivers.)
  const bool at_pv = std::abs(c.dp) <= p_tolerance(c, 0.0) + 4.0 * kUlp * c.p_scale &&
                     std::abs(c.v0 - c.vf) <= tolerances(c, 0.0).v_final;
  const bool tiny_a = at_pv && (residue(c.a0) || residue(c.af));
  const double spread = pu - pl;
  if (spread > kBlendSpread * std::max({c.p_floor, std::abs(c.dp)}) || tiny_a) {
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
  const int n = blend(u, l, blend_weight(pl, pu, c.dp), out);
  if (holds_a_level_below_cruises(c, out, n)) {
    Segments s;
    if (cruise_profile(c, T, s, true)) {
      for (int i = 0; i < s.n; ++i) out[i] = s.s[i];
      return s.n;
    }
  }
  return n;
}

}  // namespace steady::otg::detail
