// Step 1 of the position interface: the feasible durations of one DOF. Their boundaries are
// the roots of upper(T) = dp and lower(T) = dp, solved per profile family (the cruise family
// and the four without a cruise), and the durations of the unique velocity changes that end
// at dp; the blocked intervals between them are found by testing the extremals in each gap
// (one_dof.hpp, build_feasible_set).

#include "position_step1.hpp"

#include <algorithm>
#include <cmath>

#include "extremal_profiles.hpp"
#include "polynomial.hpp"

namespace steady::otg::detail {

// The smallest boundary candidate step 1 has found and its profile. Exact: it reaches dp
// within p_tolerance, the precision step 2 gives a profile of that duration; only such a
// profile is handed on to step 2 (DofWork::minimum_profile).
struct Smallest {
  double t{HUGE_VAL};
  Segments s;
  bool exact{false};
  // The blocked intervals of the velocity change (open: no motion of a duration strictly
  // inside one changes (v0, a0) into (vf, af)). A family root there is the rounding of a
  // double root at its edge, and no candidate; the edges are the unique changes.
  DurationInterval gaps[FeasibleDurations::kCapacity];
  int n_gaps{0};
  // Roots accepted only against the positions their profile passes through (a reversal far
  // out and back), not within p_tolerance of their segment ends: polished on the extremal
  // itself afterwards (polish_root). upper: a root of the upper extremal (else the lower).
  struct Loose {
    double t;
    bool upper;
  };
  Loose loose[8];
  int n_loose{0};

  bool blocked(double T) const noexcept {
    for (int g = 0; g < n_gaps; ++g) {
      if (T > gaps[g].lo && T < gaps[g].hi) return true;
    }
    return false;
  }

  // A root of duration T found to precision exact (negate: of the mirrored case, so of the
  // lower extremal).
  void found(double T, const Segments& profile, bool is_exact, bool negate) noexcept {
    offer(T, profile, is_exact, negate);
    if (!is_exact && n_loose < 8) loose[n_loose++] = {T, !negate};
  }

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

// What step 1 learns from the velocity changes alone.
struct Changes {
  double t[16];  // durations of the unique changes that reach dp
  int n{0};
  double fastest{0.0};          // the fastest change's duration
  double p_fastest{HUGE_VAL};   // and the position it reaches (HUGE_VAL: none found)
  bool one_interval{false};     // no blocked velocity interval: every T >= fastest changes v
  Smallest* smallest{nullptr};  // offered the durations in t
};

namespace {

// The no-cruise families of the upper extremal (see the header). Each has one parameter x;
// its final-position equation is a polynomial in x whose coefficients are derived offline
// (tools/derive_position_families.py).
struct FamilyInputs {
  double v0, a0, vf, af, dp, ah, al;
};

#include "position_families.inc"

enum class Family { None, Acc0, Acc1, Acc0Acc1 };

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
  return c.v_hi +
         kRangeWidening * std::max({c.v_floor, std::abs(c.v_hi), std::abs(c.v0), std::abs(c.vf)});
}

template <Family F>
void velocity_range(const PositionCase& c, double v_hi, double& lo, double& hi) noexcept {
  const double J = kJ, a0 = c.a0, af = c.af, ah = c.a_hi;
  // Each bound is tested at the range's end first: most ranges keep it, without a root taken.
  if constexpr (F == Family::None) {
    const double S = std::max(0.5 * (2.0 * J * (v_hi - c.v0) + a0 * a0), 0.0);
    const double w = kSearchMargin * std::max({1.0, ah, S});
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
    const double w = kSearchMargin * std::max({1.0, ah, S});
    if (!(hi > 0.0) || hi * hi <= S) return;
    hi = std::min(hi, std::sqrt(std::max(S, 0.0)) + w);
  } else if constexpr (F == Family::Acc0) {
    const double R = 0.5 * (2.0 * J * (v_hi - c.vf) + af * af);
    const double w = kSearchMargin * std::max({1.0, ah, R});
    if (!(lo < 0.0) || lo * lo <= R) return;
    lo = std::max(lo, -std::sqrt(std::max(R, 0.0)) - w);
  } else {
    const double t2 = (v_hi - c.v0 - (2.0 * ah * ah - a0 * a0) / (2.0 * J)) / ah;
    hi = std::min(hi, t2 + kSearchMargin * std::max(1.0, std::abs(t2)));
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
    const double w = kSearchMargin * std::max(1.0, std::sqrt(terms));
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
  const double w = kSearchMargin * std::max(1.0, std::sqrt(terms));
  if (!(r2 > 0.0)) return 1;
  const double r = std::sqrt(r2);
  if (r <= w) return 1;
  int n = 0;
  if (lo <= -r + w) pieces[n][0] = lo, pieces[n++][1] = std::min(hi, -r + w);
  if (hi >= r - w) pieces[n][0] = std::max(lo, r - w), pieces[n++][1] = hi;
  return n;
}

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
  if (!(cruise >= -tol.t) || !evaluate(c, s, tol, p, &scale)) return 0;
  const double T = s.duration();  // after evaluate: durations a rounding below zero clamped
  if (T >= t_from && !smallest.blocked(T) && reaches_dp(c, s, p, scale, [&c, cruise](double sc) {
        return cruise_p_tolerance(c, sc, cruise);
      })) {
    roots[0] = T;
    smallest.found(T, s, std::abs(p - c.dp) <= p_tolerance(c, scale), negate);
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
  const double lo = none ? f_lo : f_lo - kRangeWidening * std::max(1.0, std::abs(f_lo));
  const double hi =
      std::isfinite(f_hi) ? f_hi + kRangeWidening * std::max(1.0, std::abs(f_hi)) : kUnbounded;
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
    const double d_hi = pieces[i][1] < kUnbounded ? family_duration<F>(c, pieces[i][1]) : HUGE_VAL;
    const double margin = kSearchMargin * std::max({1.0, std::abs(d_lo), std::abs(d_hi)});
    searched[i] = !(std::max(d_lo, d_hi) < t_from - margin || std::min(d_lo, d_hi) > t_to + margin);
  }
  if (!searched[0] && !searched[1]) return;
  if constexpr (none) {
    // Its duration is linear in m, (2 m + af - a0) / j, and a root shorter than t_from is
    // dropped below anyway: the pieces start at the m of t_from less the search margin. The
    // spurious roots near the pole m = 0 no longer make Descartes' count uncertain there (a
    // search through the derivative's roots). (Clipping acc0 and acc1 likewise, whose
    // durations are convex in their parameters, gained nothing on the oracle problems.)
    const double m_from =
        0.5 * (kJ * (t_from - kSearchMargin * std::max(1.0, std::abs(t_from))) - c.af + c.a0);
    for (int i = 0; i < n_pieces; ++i) {
      pieces[i][0] = std::max(pieces[i][0], m_from);
      if (!(pieces[i][0] <= pieces[i][1])) searched[i] = false;
    }
    if (!searched[0] && !searched[1]) return;
  }
  const Poly eq = family_equation<F>(c);  // built in place (a copy of it stalled)
  double xs[2 * Poly::kMaxDegree];
  int nr = 0;
  // A none family equation without a constant term has the root m = 0, its pole (dropped
  // below): a change with v0 = vf and a0 = af, as from rest to rest. That root at the
  // interval's end left Descartes' count uncertain, and the quartic was searched through its
  // derivative's roots; deflated by m (exact: the coefficients shift), the cubic holds the
  // other roots. (A root within kSameRoot of 0 is the quartic's zero root: real_roots would
  // have merged them.)
  const bool deflate = none && eq[0] == 0.0 && eq.degree() > 1;
  for (int i = 0; i < n_pieces; ++i) {
    if (!searched[i]) continue;
    nr += deflate ? real_roots(eq.deflated(), pieces[i][0], pieces[i][1], xs + nr)
                  : real_roots(eq, pieces[i][0], pieces[i][1], xs + nr);
  }
  if (nr == 0) return;
  for (int r = 0; r < nr; ++r) {
    double x = xs[r];
    if (none && !(x > (deflate ? kSameRoot : 0.0))) continue;  // m = 0: the none family's pole
    Segments s;
    // A root whose profile has a duration far below zero is none: polishing moves it by
    // orders of magnitude less than this.
    family_segments<F>(c, x, s);
    const double t_s = s.duration();
    const double t_neg = -kSearchMargin * std::max(1.0, t_s);
    if (std::any_of(s.s.begin(), s.s.begin() + s.n,
                    [t_neg](const Segment& g) { return !(g.duration >= t_neg); })) {
      continue;
    }
    // Polish on the exact integration: eq(x) = scale(x) (p(x) - dp). Near a double root
    // (eq' ~ 0) a Newton step can go astray: keep the best iterate.
    // Far below the acceptance tolerance: a polished root stops there.
    const double good_enough = kPolishTarget * p_tolerance(c, 0.0);
    // Most roots need no polish: s (of x) is checked as it is first. A profile that breaks
    // a limit is dropped as it is: polishing moves x by the position's error, far less
    // than such a profile is off (it rescued none of 19,000 on the oracle files).
    Tolerances tol = tolerances(c, t_s);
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
      if (T < t_from || smallest.blocked(T)) continue;
      roots[count++] = T;
      smallest.found(T, s, std::abs(p - c.dp) <= p_tolerance(c, scale), negate);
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
    // Asked for longer than the window, the DOF arrives early all the same when its tail at
    // the target's acceleration keeps it at the target to the tolerance below (a DOF at rest
    // a rounding off vf, reached within it by the arc of 6.5e-8 s to af, asked for 4e-6 s,
    // before which no profile reaches vf exactly: the gap was no gap to step 1, and step 2
    // had no profile). A target in motion moves off by vf and af times the tail, and fails.
    const double d = T_hint - tau;
    if (-d > kDurationTolerance * std::max(tau, c.t_floor)) return false;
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
  if (std::abs(end.v - c.vf) <= kUniqueChangeTolerance * v_scale &&
      std::abs(end.a - c.af) <= kFinalAccelerationFactor * tol.a &&
      reaches_dp(c, s, end.p, scale, [&c](double sc) {
        // The positions passed widen it no further than the final check's scale (p_scale,
        // max(1 m, |p0|, |pf|)): a reversal at 1152 m/s through 6850 m, ending within 3.4e-5 m
        // of a target 1.5e-9 m from its start, was a minimum step 2 had no profile of (its
        // final check asks 1e-8 m), 8e-11 s before the interval that reaches it exactly
        // (prop-1700017-79000).
        const double passed = c.p_scale > 0.0 ? std::min(sc, c.p_scale) : sc;
        return kUniqueChangeTolerance * std::max({c.p_floor, std::abs(c.dp), passed});
      })) {
    out = s;
    return true;
  }
  return false;
}

}  // namespace

bool unique_velocity_change(const PositionCase& c, double T_hint, Segments& out,
                            Changes* changes) noexcept {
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
    return !(std::abs(x.v - c.vf) <= kUniqueChangeScreen * v_scale) ||
           !(std::abs(x.p - c.dp) <=
             kUniqueChangeScreen * std::max({c.p_floor, std::abs(c.dp), p_max}));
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
  // Only the jerk of af - a0's sign has an arc of positive duration ((af - a0) j > 0): that
  // one alone is looked at (kJ > 0).
  if (c.af > c.a0 || c.af < c.a0) {
    const double j = c.af > c.a0 ? kJ : -kJ;
    const double arc_dv = 0.5 * (c.af * c.af - c.a0 * c.a0) / kJ;
    const double arc_room = kSearchMargin * std::max({v_scale, c.a0 * c.a0 / kJ, c.af * c.af / kJ});
    if (T_hint >= 0.0 || std::abs(c.v0 + (j > 0.0 ? arc_dv : -arc_dv) - c.vf) <= arc_room) {
      Segments s;
      s.add((c.af - c.a0) / j, j);
      double p_end;
      consider(s, p_end);
    }
  }
  const VelocityCase vc{c.v0, c.a0, c.vf, c.af, c.a_hi, c.a_lo, c.v_floor, c.a_floor};
  // A boundary T of the velocity change's feasible set: far from a duration asked for?
  // (One before it is looked at: change_reaches judges its tail.)
  auto off_hint = [&](double T) {
    return T_hint >= 0.0 &&
           T - T_hint > kSynchronizationWindow * std::max(T, kMicrosecondsPerSecond * c.t_floor);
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
  DofWork set;
  if (!velocity_feasible(vc, set)) return found;
  if (changes) {
    changes->fastest = set.minimum();
    changes->one_interval = set.size() == 1;
    if (set.minimum() == 0.0) changes->p_fastest = 0.0;
    if (Smallest* sm = changes->smallest) {
      for (std::size_t i = 0; i + 1 < set.size(); ++i) {
        sm->gaps[sm->n_gaps++] = {set[i].hi, set[i + 1].lo};
      }
    }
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
  double step = kBisectionStart * std::max(lo, c.t_floor);
  double hi = lo + step;
  for (int it = 0; !feasible_at(q, c, hi); ++it, step *= 4.0, hi = lo + step) {
    if (it == 40) return -1.0;
  }
  for (int it = 0; it < 200 && hi - lo > kBisectionEnd * hi; ++it) {
    const double mid = lo + 0.5 * (hi - lo);
    if (feasible_at(q, c, mid)) {
      hi = mid;
    } else {
      lo = mid;
    }
  }
  return hi;
}

// A boundary T of the feasible set where one extremal ends at dp, refined by the secant
// method on that extremal's final position: the integrated profile, the one step 2 builds
// at T. A root accepted only to the rounding of the positions its motion passes through
// (a reversal at hundreds of m/s ending millimetres from its start turns 1e6 m out, and its
// family equation carries that rounding) ends 1e-10 of those positions off dp, far more
// than the final checks allow relative to its segment ends; the integration itself keeps
// about an ulp of them. Returns the best duration found and its profile, exact when it ends
// within 1e-9 of its segment ends' scale (as the cruise root: ten times inside the promised
// precision).
bool polish_root(const Prepared& q, const PositionCase& c, bool upper, double& T, Segments& out,
                 bool& exact) noexcept {
  Segments s;
  double p;
  if (!q.extremal(T, upper, s, p)) return false;
  double t0 = T, f0 = p - c.dp;
  double best_t = t0, best_f = std::abs(f0);
  out = s;
  double t1 = T + kSecantStep * std::max(T, c.t_floor);
  for (int it = 0; it < 40 && best_f > 0.0; ++it) {
    if (!(t1 > 0.0) || !q.extremal(t1, upper, s, p)) break;
    const double f1 = p - c.dp;
    if (std::abs(f1) < best_f) best_t = t1, best_f = std::abs(f1), out = s;
    if (f1 == f0) break;
    const double t2 = t1 - f1 * (t1 - t0) / (f1 - f0);
    t0 = t1, f0 = f1;
    if (t2 == t1 || !std::isfinite(t2)) break;
    t1 = t2;
  }
  T = best_t;
  double ends;
  integrate_plain(c, out, ends);
  exact = best_f <= kCruiseRootCap * std::max({c.p_floor, std::abs(c.dp), ends});
  return true;
}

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
  const double v = std::max(std::min(c.v_hi, -c.v_lo), kTiny);
  return fastest.duration() + rest_to_rest(std::abs(c.dp - x.p), v);
}

namespace {

// Whether the cruise family is likely to hold the minimum of c (its upper side): dp beyond
// what the two velocity changes to v_hi and back to vf cover, estimated from the velocity
// changes alone at the acceleration bounds (a0 and af left out). Only an ordering (the cruise
// root found first prunes the families' search): wrong either way, it costs time, not the
// result.
bool cruise_likely(const PositionCase& c) noexcept {
  if (!(c.v_hi > 0.0)) return false;
  // Only for a start inside the velocity band, away from its edges, and a target in it,
  // where the estimate is meant to hold.
  const double edge = kSearchMargin * std::max({c.v_floor, std::abs(c.v_hi), std::abs(c.v_lo)});
  if (!(c.v0 > c.v_lo + edge && c.v0 < c.v_hi - edge && c.vf >= c.v_lo && c.vf <= c.v_hi)) {
    return false;
  }
  auto change = [](double dv, double a) {  // duration of a velocity change dv >= 0 at a > 0
    return dv >= a * a / kJ ? dv / a + a / kJ : 2.0 * std::sqrt(std::max(dv, 0.0) / kJ);
  };
  const double t1 = change(std::abs(c.v_hi - c.v0), c.a_hi);
  const double t2 = change(std::abs(c.v_hi - c.vf), -c.a_lo);
  const double covered = 0.5 * (c.v0 + c.v_hi) * t1 + 0.5 * (c.v_hi + c.vf) * t2;
  return c.dp > covered;
}

}  // namespace

bool position_feasible(const PositionCase& c, DofWork& out, SetMode mode,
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
          kSearchMargin * std::max({c.p_floor, std::abs(c.dp), std::abs(changes.p_fastest)});
      down = !(c.dp > changes.p_fastest + margin);
      up = !(c.dp < changes.p_fastest - margin);
    }
    // decided: the side dp lies beyond p_fastest on (not the other one, solved only when
    // it finds nothing), whose extremal reaches dp first.
    auto side = [&](bool upper, bool decided) {
      const PositionCase& s = upper ? q.up : q.down;
      if (decided && cruise_likely(s)) {
        // The cruise family first: its root, when there is one, bounds the families' search.
        // It is not taken as the minimum without them: from a brake's end heading into the
        // band a family root came at 1.16 s before a cruise root at 4.64 s (the test
        // Calculator.ACruiseAfterAnEarlierRootIsNotTheMinimum), and no proof that it cannot
        // happen from inside the band is written down.
        const Cruise& h = q.halves(upper, HUGE_VAL);
        const int m = cruise_root(s, h, changes.fastest, cand + n, smallest, !upper);
        return m + family_roots(s, changes.fastest, true, cand + n + m, smallest, !upper);
      }
      int m = family_roots(s, changes.fastest, true, cand + n, smallest, !upper);
      const Cruise& h = q.halves(upper, smallest.t);
      return m + cruise_root(s, h, changes.fastest, cand + n + m, smallest, !upper);
    };
    // The cruise family first only where one side is decided (an ordering). The up side, the
    // down side, then the other one when the decided side found nothing: one call of side in
    // a loop, which GCC inlines (three calls it kept out of line).
    const bool decided = up != down;
    for (int pass = 0; pass < 3; ++pass) {
      bool upper = pass == 0, first = decided;
      if (pass == 0 && !up) continue;
      if (pass == 1 && !down) continue;
      if (pass == 2) {
        if (!(n == 0 && decided)) break;
        upper = !up;
        first = false;
      }
      n += side(upper, first);
    }
  } else {
    for (const bool upper : {true, false}) {
      const PositionCase& s = upper ? q.up : q.down;
      n += cruise_root(s, q.halves(upper, HUGE_VAL), changes.fastest, cand + n, smallest, !upper);
      n += family_roots(s, changes.fastest, false, cand + n, smallest, !upper);
    }
  }
  // Loose roots polished on their extremal: the candidate and, when it is the smallest, the
  // profile handed on.
  for (int i = 0; i < smallest.n_loose; ++i) {
    double t = smallest.loose[i].t;
    Segments s;
    bool exact = false;
    const bool has_extremal = polish_root(q, c, smallest.loose[i].upper, t, s, exact);
    const double was = smallest.loose[i].t;
    if (!has_extremal) {
      // No extremal of that duration: no boundary there (a double root near T = 0, found to
      // about the square root of the rounding, of a target a rounding off the start).
      n = static_cast<int>(std::remove(cand, cand + n, was) - cand);
      continue;
    }
    std::replace(cand, cand + n, was, t);
    if (smallest.t == was && exact) smallest.t = t, smallest.s = s, smallest.exact = true;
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
    double t = first_feasible(q, c, changes.fastest);
    if (t >= 0.0) {
      // The bisection ends where the target enters the band to within its tolerance: the
      // nearer extremal, polished, is the minimum's profile.
      Segments u, l, s;
      double pu, pl;
      const bool has_u = q.extremal(t, true, u, pu), has_l = q.extremal(t, false, l, pl);
      const bool upper = has_u && (!has_l || std::abs(pu - c.dp) < std::abs(pl - c.dp));
      bool exact = false;
      if ((has_u || has_l) && polish_root(q, c, upper, t, s, exact)) {
        smallest.offer(t, s, exact, false);
      }
      cand[n++] = t;
    }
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

bool position_resolve(const PositionCase& c, DofWork& out, double t_from) noexcept {
  const Prepared q(c);
  double cand[PendingBoundaries::kCapacity];
  const int m = out.pending.n;
  std::copy(out.pending.t.begin(), out.pending.t.begin() + m, cand);
  out.pending.n = 0;
  return resolve_feasible_set(
      cand, m, [&q, &c](double T) { return feasible_at(q, c, T); }, out, t_from);
}

}  // namespace steady::otg::detail
