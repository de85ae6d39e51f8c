#include "velocity_solver.hpp"

#include <algorithm>
#include <cmath>

#include "one_dof.hpp"
#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

double tol_for(const VelocityCase& c, double T) noexcept {
  return kVelocityReached * std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf), T});
}

// Already there, within rounding (kVelocityReached, kVelocityAccelerationReached).
bool at_target(const VelocityCase& c) noexcept {
  return std::abs(c.v0 - c.vf) <= tol_for(c, 0.0) &&
         std::abs(c.a0 - c.af) <=
             kVelocityAccelerationReached * std::max({c.a_floor, std::abs(c.a0), std::abs(c.af)});
}

// +j to a_p, plateau at a_p, -j to af, lasting T. Lower: the lower extremal, the upper one of
// the mirror image (velocities and accelerations negated, the acceleration bounds swapped)
// with its jerks negated, without building the image: the same
// arithmetic on the negated values, and the negated jerks written directly (-0.0 for the
// plateau's, as negating it gives).
template <bool Lower = false>
bool upper_extremal(const VelocityCase& c, double T, Segments& out) noexcept {
  out.n = 0;
  const double a0 = Lower ? -c.a0 : c.a0, af = Lower ? -c.af : c.af;
  const double a_hi = Lower ? -c.a_lo : c.a_hi;
  const double tol_t = kVelocityDurationRounding * std::max(1.0, T);
  double ap = 0.5 * (kJ * T + a0 + af);
  double plateau = 0.0;
  if (ap > a_hi) {
    ap = a_hi;
    plateau = T - (2.0 * a_hi - a0 - af) / kJ;
  }
  const double t1 = (ap - a0) / kJ;
  const double t3 = (ap - af) / kJ;
  if (t1 < -tol_t || t3 < -tol_t || plateau < -tol_t) return false;
  out.add(std::max(t1, 0.0), Lower ? -kJ : kJ);
  out.add(std::max(plateau, 0.0), Lower ? -0.0 : 0.0);
  out.add(std::max(t3, 0.0), Lower ? kJ : -kJ);
  return true;
}

double final_velocity(const VelocityCase& c, const Segments& s) noexcept {
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < s.n; ++i) x = integrate(x, s.s[i].jerk, s.s[i].duration);
  return x.v;
}

// The start's own full-jerk arc, the plain ramp from a0 to af, ends at vf: within 1e-10 of
// the velocities' scale, floored at one SI unit (enough for the offsets re-planning leaves
// and for the rounding a0 and af carry from their normalization, an ulp each times the
// mean acceleration: a target 6.6e-12 m/s off its arc was missed by 2e-11 m/s in those
// units; tight enough not to cut a from-scratch problem short of its exact solution by
// more than a hundredth of the precision promised). Its velocity change is the mean
// acceleration times the duration, exact for a constant jerk, not a0 tau + j tau^2 / 2,
// whose terms cancel. The mirror image gives the same answer (every term negated exactly).
bool ramp_reaches(const VelocityCase& c) noexcept {
  const double tau = std::abs(c.af - c.a0) / kJ;
  const double v_end = c.v0 + 0.5 * (c.a0 + c.af) * tau;
  return std::abs(v_end - c.vf) <=
         kStepPrecision * std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf)});
}

// One family's view of the case: the upper extremal's (v0, a0, vf, af) with the upper
// acceleration bound a_top, or the lower one's as the upper extremal of the mirror image
// (velocities and accelerations negated, the acceleration bounds swapped); dv = vf - v0,
// x = a0^2/2 + af^2/2 + j dv and its tolerance x_tol (the mirror image shares a0^2 + af^2 and
// x_tol).
struct FamilyArgs {
  double a0, af, a_top, dv, x, x_tol;
};
FamilyArgs family_args(const VelocityCase& c, bool upper) noexcept {
  const double squares = c.a0 * c.a0 + c.af * c.af;
  const double x_tol = kTouchRounding * (squares + kJ * (std::abs(c.vf) + std::abs(c.v0)));
  if (upper) {
    const double dv = c.vf - c.v0;
    return {c.a0, c.af, c.a_hi, dv, 0.5 * squares + kJ * dv, x_tol};
  }
  const double dv = -c.vf - -c.v0;
  return {-c.a0, -c.af, -c.a_lo, dv, 0.5 * squares + kJ * dv, x_tol};
}

// Durations where the family's extremal (f) ends at vf, each given to take; c: the case
// itself, for ramp_reaches (the same for its mirror image).
template <class Take>
[[gnu::always_inline]] inline void each_upper_root(const FamilyArgs& f, const VelocityCase& c,
                                                   Take&& take) noexcept {
  const auto [a0, af, a_top, dv, x, x_tol] = f;
  const double tol_a = kPeakRounding;
  // Without plateau: 2 a_p^2 = a0^2 + af^2 + 2 j (vf - v0). A touching start (the velocity
  // reaches vf exactly as the acceleration reaches zero) gives x = 0 up to the rounding of
  // its terms.
  if (x >= -x_tol) {
    // The target's velocity less the plain ramp's end (as ramp_reaches computes it), and the
    // rounding of the terms it is summed from.
    const double ramp_dv = 0.5 * (a0 + af) * (std::abs(af - a0) / kJ);
    const double gap = dv - ramp_dv;
    const double r = std::sqrt(std::max(x, 0.0));
    for (double ap : {r, -r}) {
      if (ap >= std::max(a0, af) - tol_a && ap <= a_top + tol_a) {
        // Never shorter than the plain ramp from a0 to af (rounding in ap can make it so).
        const double T = std::max(std::abs(af - a0) / kJ, (2.0 * ap - a0 - af) / kJ);
        // A peak below max(a0, af) leaves the plain ramp, which ends at vf only when ap
        // was a rounding of it (the start's own arc: boundary_candidates tests that one
        // too, within ramp_reaches' 1e-10). So is a peak at or above it that the gap puts
        // below: a peak top + d has 2 top d + d^2 = gap, the target's velocity less the
        // ramp's end (the ramp's dv is top^2 - (a0^2 + af^2) / 2), so for a peak of top's
        // sign d has the sign of gap / top, and for top = 0 there is no peak when gap < 0.
        // Such a root is the ramp, taken only where it ends at vf to the rounding of its
        // terms (kRampRounding): its velocity is the end of a cruise half of the position
        // solver, whose second half is planned from the band's edge itself.
        //  * a0 = 1 - 4e-16 to af = -1 + 1e-12 peaked at 1 - 5e-13: its ramp ends 1e-12
        //    above vf, 1.5e-6 m/s at a velocity unit of 1.5e6 m/s.
        //  * a0 = -1 - 2.2e-16 to af = -1 with dv = 8e-19: x = 1 + 2.2e-16, whose square
        //    root rounds to 1, gave the peak -1 = af and a duration of 9.3e-13 s, the ramp,
        //    2.4e-8 m/s off vf (a velocity unit of 1.1e8 m/s; prop-1700018-724077).
        //  * a0 = 1 + 2.2e-16 to af = 0, 7e-14 short of the band's edge after a ramp from
        //    7522 m/s: x, the gap summed another way, was accepted as a touching start; the
        //    cruise ran 1.06e-9 m/s inside v_lo and its second half ended that far off vf,
        //    past v_max (prop-1700172-592211).
        //  * a brake's end 7.7e-19 (its rounding, 3e-18 within ramp_reaches) below the ramp
        //    that ends at v_hi, with the target on the arrival's edge at v_lo: the second
        //    half, planned from v_hi, passed v_lo by 7.7e-19, beyond the box's 7.6e-19, and
        //    every cruise extremal failed (prop-21961396-7978, "no profile of duration T").
        //    The exact root peaks at 8.8e-10 and is 1.8e-9 longer.
        const double top = std::max(a0, af);
        const bool below =
            ap < top || (ap * top > 0.0 && gap * top < 0.0) || (top == 0.0 && gap < 0.0);
        if (below && !(std::abs(gap) <= kRampRounding * std::max({std::abs(c.v0), std::abs(c.vf),
                                                                  std::abs(ramp_dv)}))) {
          continue;
        }
        take(T);
      }
    }
  }
  // With a plateau at a_top. Its length, the same expression as family_fastest's, is
  // negative where x lies kPlateauOutOfReach below a_top^2 whatever the roundings
  // (kPlateauOutOfReach says why): not worked out there.
  if (a_top > 0.0 && !(x < a_top * a_top - kPlateauOutOfReach)) {
    const double dv_ramps = (2.0 * a_top * a_top - a0 * a0 - af * af) / (2.0 * kJ);
    const double plateau = (dv - dv_ramps) / a_top;
    if (plateau >= 0.0) take((2.0 * a_top - a0 - af) / kJ + plateau);
  }
}

// The upper extremal's roots, then the lower one's (the upper extremal's of the mirror image:
// the same arithmetic on negated values, so the same bits as a second call on the mirror
// image): take(T, upper). Inline in both callers: velocity_fastest_duration runs it for every
// cruise half.
template <class Take>
[[gnu::always_inline]] inline void each_root(const VelocityCase& c, Take&& take) noexcept {
  each_upper_root(family_args(c, true), c, [&](double T) { take(T, true); });
  each_upper_root(family_args(c, false), c, [&](double T) { take(T, false); });
}

// both roots' list; returns the count, n_upper: how many are the upper one's (the first).
int both_roots(const VelocityCase& c, double* roots, int& n_upper) noexcept {
  int n = 0;
  n_upper = 0;
  each_root(c, [&](double T, bool upper) {
    roots[n++] = T;
    n_upper += upper ? 1 : 0;
  });
  return n;
}

// The fastest of one family (f), for a target clear of the plain ramp on the family's side:
// each_upper_root's root +r and its plateau candidate, the same bits, and the profile of the
// smaller into m. false where more than these could be candidates (the root -r, or +r a rounding
// below max(a0, af)) or where there is none: every candidate is computed then.
bool family_fastest(const FamilyArgs& f, VelocityMinimum& m) noexcept {
  const auto [a0, af, a_top, dv, x, x_tol] = f;
  m.T = HUGE_VAL;
  const double tol_a = kPeakRounding;
  const double top = std::max(a0, af);
  if (x >= -x_tol) {
    const double r = std::sqrt(std::max(x, 0.0));
    if (-r >= top - tol_a && -r <= a_top + tol_a) return false;
    if (r >= top - tol_a && r <= a_top + tol_a) {
      if (r < top) return false;
      m.T = std::max(std::abs(af - a0) / kJ, (2.0 * r - a0 - af) / kJ);
      m.t1 = (r - a0) / kJ;
      m.hold = 0.0;
      m.t3 = (r - af) / kJ;
    }
  }
  // The plateau's length is (x - a_top^2) / a_top, computed as dv less the ramps' change: with
  // x below a_top^2 by kPlateauOutOfReach it is negative whatever their roundings (below).
  if (a_top > 0.0 && !(x < a_top * a_top - kPlateauOutOfReach)) {
    const double dv_ramps = (2.0 * a_top * a_top - a0 * a0 - af * af) / (2.0 * kJ);
    const double plateau = (dv - dv_ramps) / a_top;
    const double T = (2.0 * a_top - a0 - af) / kJ + plateau;
    if (plateau >= 0.0 && T < m.T) {
      m.T = T;
      m.t1 = (a_top - a0) / kJ;
      m.hold = plateau;
      m.t3 = (a_top - af) / kJ;
    }
  }
  return m.T != HUGE_VAL;
}

}  // namespace

bool velocity_extremal(const VelocityCase& c, double T, bool upper, Segments& out) noexcept {
  return upper ? upper_extremal(c, T, out) : upper_extremal<true>(c, T, out);
}

namespace {

// What a boundary candidate of the feasible set is: a root of the upper or the lower
// extremal's equation, the start's own full-jerk arc, or no motion at all.
enum class Boundary : unsigned char { Upper, Lower, Arc, Zero };

// The boundary candidates of the feasible set (unsorted, at most 8), and what each is.
// kind may be null: the candidates alone.
int boundary_candidates(const VelocityCase& c, double* cand, Boundary* kind) noexcept {
  int n = 0;
  const int m = both_roots(c, cand, n);
  if (kind) {
    for (int i = 0; i < m; ++i) kind[i] = i < n ? Boundary::Upper : Boundary::Lower;
  }
  n = m;
  // A target on the start's own full-jerk arc is an isolated duration where the extremals
  // meet in a double root: a start a rounding off it (a state sampled off the previous plan
  // when re-planning every cycle) loses the root. The arc is tested directly (ramp_reaches:
  // its final velocity within kStepPrecision of the scale).
  if (c.af != c.a0 && ramp_reaches(c)) {
    if (kind) kind[n] = Boundary::Arc;
    cand[n++] = std::abs(c.af - c.a0) / kJ;
  }
  if (at_target(c)) {
    if (kind) kind[n] = Boundary::Zero;
    cand[n++] = 0.0;
  }
  return n;
}

// Unless a0 and af are both non-zero on the same side, every duration after the minimum is
// feasible: a profile then has a = 0 somewhere (at its start, at its end, or between by
// continuity), and a hold of any length inserted there keeps every limit and the end state.
bool may_block(const VelocityCase& c) noexcept {
  return (c.a0 > 0.0 && c.af > 0.0) || (c.a0 < 0.0 && c.af < 0.0);
}

}  // namespace

bool no_own_arc(const VelocityCase& c) noexcept {
  const double tau = std::abs(c.af - c.a0) / kJ;
  const double gap = c.vf - (c.v0 + 0.5 * (c.a0 + c.af) * tau);
  const double clear = kClearOfRamp * (1.0 + c.v_floor + std::abs(c.v0) + std::abs(c.vf));
  return (gap > clear || gap < -clear) &&
         std::min({c.a_hi - c.a0, c.a_hi - c.af, c.a0 - c.a_lo, c.af - c.a_lo}) > kHoldNearBound;
}

VelocityMinimum velocity_minimum(const VelocityCase& c) noexcept {
  VelocityMinimum m;
  // Every candidate but Zero is at least the plain ramp's duration tau, where the extremals
  // meet (their final velocities differ by (T^2 - tau^2) / 2 without plateaus, more with them),
  // and each is feasible, so no smaller than the minimum. A target above the ramp's end is
  // first reached by the upper extremal, at its root +r or its plateau; below, by the lower
  // one. A candidate of the other family ties with it only next to the ramp.
  const double tau = std::abs(c.af - c.a0) / kJ;
  const double gap = c.vf - (c.v0 + 0.5 * (c.a0 + c.af) * tau);  // as ramp_reaches
  const double clear = kClearOfRamp * (1.0 + c.v_floor + std::abs(c.v0) + std::abs(c.vf));
  // Zero is a candidate where the start is at the target (at_target, its acceleration first).
  const bool a_apart =
      std::abs(c.a0 - c.af) >
      kVelocityAccelerationReached * std::max({c.a_floor, std::abs(c.a0), std::abs(c.af)});
  const bool at_rest = !a_apart && std::abs(c.v0 - c.vf) <= tol_for(c, 0.0);  // at_target
  if (at_rest) {
    // Zero is a candidate, and none is smaller (each is at least +0): the empty profile (as
    // velocity_profile gives it for T = 0), and no own arc shorter than that.
    m.T = 0.0;
    m.closed = true;  // own_arc: a hold a rounding long may reach the target
    return m;
  }
  if (gap > clear || gap < -clear) {
    // The one family, as both_roots sees it.
    const bool found = family_fastest(family_args(c, gap > 0.0), m);
    m.jerk = gap > 0.0 ? kJ : -kJ;
    if (found) {
      m.closed = true;
      // The full-jerk arc ends at the ramp's end, which the target is clear of; a hold only
      // where it is about as fast (kHoldNearBound).
      m.own_arc = m.hold > 0.0 && std::min(m.t1, m.t3) <= kHoldNearBound;
      return m;
    }
  }
  double cand[12];  // at most 8 used
  const int n = boundary_candidates(c, cand, nullptr);
  m = VelocityMinimum{};
  if (n > 0) m.T = *std::min_element(cand, cand + n);
  return m;
}

int velocity_boundaries(const VelocityCase& c, double* cand) noexcept {
  return boundary_candidates(c, cand, nullptr);
}

int velocity_minimum_profile(const VelocityMinimum& m, Segment* out) noexcept {
  int n = 0;
  if (m.t1 > 0.0) out[n++] = {m.t1, m.jerk};
  if (m.hold > 0.0) out[n++] = {m.hold, 0.0};
  if (m.t3 > 0.0) out[n++] = {m.t3, -m.jerk};
  return n;
}

int velocity_minimum_main(const VelocityCase& c, const VelocityMinimum& m, Segment* out) noexcept {
  return m.closed ? velocity_minimum_profile(m, out) : velocity_profile(c, m.T, out);
}

bool velocity_feasible(const VelocityCase& c, DofWork& out, SetMode mode) noexcept {
  // A set asked for its minimum alone keeps the profile of that minimum (below). With a full
  // set (time synchronization of several DOFs) the minimum is rarely the duration planned.
  const bool keep = mode == SetMode::MinimumOnly;
  MinimumProfile& m = out.minimum_profile;
  m.valid = false;
  m.for_duration = false;
  // Every duration after the last boundary is feasible: with T the upper extremal's final
  // velocity grows without bound (a_hi per time unit), the lower one's falls (a_lo). Without
  // a possible block (may_block), so is every duration after the minimum: the set is
  // [minimum, inf), the minimum as build_feasible_set takes it (the smallest candidate).
  if (keep || !may_block(c)) {
    out.clear();
    out.pending.n = 0;
    const VelocityMinimum fastest = velocity_minimum(c);
    if (fastest.T == HUGE_VAL || !out.add(fastest.T, HUGE_VAL)) return false;
    if (!keep) return true;
    // The minimum's profile, as step 2 makes it for a duration that is exactly the minimum
    // (velocity_minimum_main): step 2 takes it then (it is asked for no other), the same bits.
    Segment s[16];
    const int count = velocity_minimum_main(c, fastest, s);
    // Room for the brake's two segments before it.
    if (count >= 0 && count + 2 <= static_cast<int>(MinimumProfile::kCapacity)) {
      for (int i = 0; i < count; ++i) {
        m.duration[i] = s[i].duration;
        m.jerk[i] = s[i].jerk;
      }
      m.n = static_cast<std::uint8_t>(count);
      m.brake_n = 0;
      m.valid = true;
    }
    return true;
  }
  double cand[24];  // at most 8 used; room keeps GCC's bounds analysis of std::sort quiet
  const int n = boundary_candidates(c, cand, nullptr);
  auto feasible_at = [&c](double T) {
    const double tol = tol_for(c, T);
    Segments u, l;
    if (!velocity_extremal(c, T, true, u) || !velocity_extremal(c, T, false, l)) return false;
    const double vu = final_velocity(c, u), vl = final_velocity(c, l);
    return vl - tol <= c.vf && c.vf <= vu + tol;
  };
  return build_feasible_set(cand, n, feasible_at, out, SetMode::Full, true);
}

bool velocity_fastest_unblocked(const VelocityCase& c, double& T, Segments& out) noexcept {
  out.n = 0;
  if (may_block(c)) return false;
  double cand[12];  // at most 8 used
  Boundary kind[12];
  const int n = boundary_candidates(c, cand, kind);
  if (n == 0) {
    T = HUGE_VAL;  // velocity_feasible finds no set either
    return true;
  }
  const int best = static_cast<int>(std::min_element(cand, cand + n) - cand);
  T = cand[best];
  switch (kind[best]) {
    case Boundary::Zero:
      return true;
    case Boundary::Arc:
      out.add(T, c.af >= c.a0 ? kJ : -kJ);
      return true;
    case Boundary::Upper:
    case Boundary::Lower:
      if (velocity_extremal(c, T, kind[best] == Boundary::Upper, out)) return true;
      break;
  }
  return false;
}

// Step 2: ramp to a level c, hold it, ramp to af, lasting T. The final velocity
//   v(c) = v0 + c T - s1 (c - a0)^2 / 2 - s3 (c - af)^2 / 2,  s1 = sgn(c - a0), s3 = sgn(c - af)
// grows with c (dv/dc = T - |c - a0| - |c - af| is the hold time, >= 0), from the lower
// extremal to the upper one, so a feasible T has exactly one level. Unlike a blend of the
// two extremals (whose velocities differ by about a_max T), it keeps the precision of the
// final velocity for long durations. In normalized units (kJ == 1, as the calculator
// passes).
int velocity_profile(const VelocityCase& c, double T, Segment* out) noexcept {
  if (T <= 0.0) return 0;  // already at the target (0 is in the feasible set)
  const double dv = c.vf - c.v0;
  auto v_of = [&](double x) {
    const double d1 = x - c.a0, d3 = x - c.af;
    // d |d| is copysign(d d, d) bit for bit, in fewer instructions.
    return x * T - 0.5 * (d1 * std::abs(d1)) - 0.5 * (d3 * std::abs(d3));
  };
  // Levels with a non-negative hold: |c - a0| + |c - af| <= T, inside the bounds.
  const double mid_lo = std::min(c.a0, c.af), mid_hi = std::max(c.a0, c.af);
  const double spare = T - (mid_hi - mid_lo);
  // Shorter than the ramp from a0 to af: a DOF at its target within rounding (for which 0 is
  // feasible) holds its start's acceleration while that keeps it there (a target 3e-11 off in
  // a asked for 5e-12 by the synchronization had no profile). Also within the ramp's rounding
  // below it: the ramp would last longer than T (a ramp of 1e-13 units asked for 2.6e-16, as
  // rounding floored at 1, lasted 1.4e-9 s of a trajectory of 3.6e-12 s).
  if (spare < 0.0 && at_target(c) && std::abs(c.v0 + c.a0 * T - c.vf) <= tol_for(c, 0.0)) {
    out[0] = {T, 0.0};
    return 1;
  }
  if (spare < -kVelocityDurationRounding * std::max(1.0, T)) return -1;
  double lo = std::max(c.a_lo, mid_lo - 0.5 * std::max(spare, 0.0));
  double hi = std::min(c.a_hi, mid_hi + 0.5 * std::max(spare, 0.0));
  if (lo > hi) return -1;
  // Monotone: bisection on the sign, then one exact solve in the final piece.
  double x;
  if (v_of(lo) - dv >= 0.0) {
    x = lo;
  } else if (v_of(hi) - dv <= 0.0) {
    x = hi;
  } else {
    // Split at the kinks a0 and af so that v is one quadratic on [lo, hi]. At a kink one of
    // v_of's terms is 0.5 (0 * 0) = +0 and the other +-h, h = (mid_hi - mid_lo)^2 / 2 (a - b
    // and b - a round alike): v_of(mid_lo) = mid_lo T + h, v_of(mid_hi) = mid_hi T - h, the
    // same bits (subtracting +0, or -h for adding h, is exact).
    const double gap = mid_hi - mid_lo;
    const double h = 0.5 * (gap * gap);
    if (mid_lo > lo && mid_lo < hi) {
      if (mid_lo * T + h - dv >= 0.0) {
        hi = mid_lo;
      } else {
        lo = mid_lo;
      }
    }
    if (mid_hi > lo && mid_hi < hi) {
      if (mid_hi * T - h - dv >= 0.0) {
        hi = mid_hi;
      } else {
        lo = mid_hi;
      }
    }
    const double m = 0.5 * (lo + hi);
    const double s1 = m >= c.a0 ? 1.0 : -1.0, s3 = m >= c.af ? 1.0 : -1.0;
    // -(s1 + s3)/2 x^2 + (T + s1 a0 + s3 af) x - (s1 a0^2 + s3 af^2)/2 - dv = 0
    const double qa = -0.5 * (s1 + s3), qb = T + s1 * c.a0 + s3 * c.af;
    const double qc = -0.5 * (s1 * c.a0 * c.a0 + s3 * c.af * c.af) - dv;
    if (qa == 0.0) {
      // Linear, with the hold time as its slope: with no hold left (T the plain ramp from
      // a0 to af, up to rounding) every level is as good, and the ramp's end is taken.
      x = std::abs(qb) > kVelocityDurationRounding * std::max(1.0, T) ? -qc / qb
          : std::abs(v_of(lo) - dv) <= std::abs(v_of(hi) - dv)        ? lo
                                                                      : hi;
    } else {
      const double disc = std::max(qb * qb - 4.0 * qa * qc, 0.0);
      const double q = -0.5 * (qb + std::copysign(std::sqrt(disc), qb));
      // The root in [lo, hi]; rounding can put it just outside, so take the root whose
      // clamped value fits the equation best.
      // qa is -1 or +1 here (s1 = s3), so q / qa is q * qa, exactly: a product, not a division.
      const double r1 = std::clamp(q * qa, lo, hi);
      const double r2 = std::clamp(q != 0.0 ? qc / q : q * qa, lo, hi);
      x = std::abs(v_of(r1) - dv) <= std::abs(v_of(r2) - dv) ? r1 : r2;
    }
    x = std::clamp(x, lo, hi);
  }
  const double t1 = std::abs(x - c.a0), t3 = std::abs(c.af - x);
  int n = 0;
  if (t1 > 0.0) out[n++] = {t1, x >= c.a0 ? kJ : -kJ};
  const double hold = T - t1 - t3;
  if (hold > 0.0) out[n++] = {hold, 0.0};
  if (t3 > 0.0) out[n++] = {t3, c.af >= x ? kJ : -kJ};
  return n;
}

}  // namespace steady::otg::detail

namespace steady::otg::detail {

// The smallest of both_roots' durations: the upper family's, unless the lower one's is
// smaller (the order in which a scan of both_roots' list would take them).
double velocity_fastest_duration(const VelocityCase& c, bool* upper) noexcept {
  if (upper) *upper = true;
  if (c.v0 == c.vf && c.a0 == c.af) return 0.0;
  double best_u = HUGE_VAL, best_l = HUGE_VAL;  // both roots' smallest, without the list
  each_root(c, [&](double T, bool up) {
    double& best = up ? best_u : best_l;
    best = std::min(best, T);
  });
  if (best_l < best_u) {
    if (upper) *upper = false;
    return best_l;
  }
  return best_u;
}

bool velocity_fastest(const VelocityCase& c, Segments& out) noexcept {
  out.n = 0;
  bool upper = true;
  const double best = velocity_fastest_duration(c, &upper);
  if (best == 0.0) return true;
  if (best == HUGE_VAL) return false;
  return velocity_extremal(c, best, upper, out);
}

}  // namespace steady::otg::detail
