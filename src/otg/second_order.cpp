#include "second_order.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

// Tolerances, relative: a distance equal to dp (the areas' rounding, a few ulps of the largest
// term); durations that meet (the intersection of the two envelope sets); a duration short of
// the shortest that step 2 still plans (the synchronization's membership tolerance is far
// larger: it clamps the cruise), and a velocity reached.
constexpr double kAreaTol = kAreaRounding;
constexpr double kMeetTol = kDurationsMeet;
constexpr double kShortTol = kLowerOrderShort;

// At most two intervals of durations, sorted.
struct Intervals {
  DurationInterval i[2];
  int n{0};
  void add(double lo, double hi) noexcept { i[n++] = {lo, hi}; }
};

// The shortest duration that changes v0 into vf with a in [-B, A]; iA = 1/A, iB = 1/B.
double velocity_change_time(double v0, double vf, double iA, double iB) noexcept {
  return vf >= v0 ? (vf - v0) * iA : (v0 - vf) * iB;
}

// {T >= T_v : D_hi(T) >= dp} for the upper envelope of bounds (A, B, v_max) (header), with
// iA = 1/A and iB = 1/B (0 for an unbounded side: its ramp is a step).
// tol_p: a distance that counts as equal to dp (the rounding of the areas).
Intervals upper_set(double v0, double vf, double dp, double v_max, double iA, double iB, double T_v,
                    double tol_p) noexcept {
  Intervals out;
  const double k = 0.5 * (iA + iB);
  const double c = 0.5 * (v0 * v0 * iA + vf * vf * iB);
  const double hi = std::max(v0, vf);
  const double D_v = k * hi * hi - c;  // D_hi(T_v): U is the single ramp, its peak is hi
  const double S = (dp + c) / k;
  auto t_of = [&](double P) { return (P - v0) * iA + (P - vf) * iB; };
  // The rising root: P = +sqrt(S) on the first branch, else on the cruise at v_max.
  auto rising = [&](double& r) {
    const double P = std::sqrt(std::max(S, 0.0));
    if (P <= v_max) {
      r = std::max(T_v, t_of(std::max(P, hi)));
      return true;
    }
    if (!(v_max > 0.0)) return false;  // D_hi stops growing at P = v_max = 0
    const double T_c = t_of(v_max), D_c = k * v_max * v_max - c;
    r = std::max(T_v, T_c + (dp - D_c) / v_max);
    return true;
  };
  double r_b = 0.0;
  if (D_v >= dp - tol_p) {
    // Feasible at T_v. D_hi falls while P < 0: through dp at P = -sqrt(S) if that lies on
    // the branch (P >= hi); with hi < 0 and S < hi^2 (D_v at rounding level above dp) it
    // starts below it at once.
    double r_a = HUGE_VAL;
    if (S >= 0.0 && -std::sqrt(S) >= hi) {
      r_a = t_of(-std::sqrt(S));
    } else if (S >= 0.0 && hi < 0.0 && hi * hi < S) {
      r_a = T_v;
    }
    if (r_a == HUGE_VAL) {
      out.add(T_v, HUGE_VAL);
      return out;
    }
    out.add(T_v, r_a);
    if (rising(r_b)) out.add(std::max(r_b, r_a), HUGE_VAL);
    return out;
  }
  if (rising(r_b)) out.add(r_b, HUGE_VAL);
  return out;
}

}  // namespace

bool second_order_feasible(const SecondOrderCase& c, FeasibleDurations& out) noexcept {
  out.clear();
  const double iA = 1.0 / c.a_max, iB = -1.0 / c.a_min;
  const double T_v = velocity_change_time(c.v0, c.vf, iA, iB);
  if (!c.position) return out.add(T_v, HUGE_VAL);
  // Areas of order v^2 / a; their rounding is a few ulps of the largest term.
  const double v_scale = std::max({std::abs(c.v0), std::abs(c.vf), c.v_max, -c.v_min});
  const double tol_p =
      kAreaTol * std::max({std::abs(c.dp), v_scale * v_scale * std::max(iA, iB), kTiny});
  const Intervals hi = upper_set(c.v0, c.vf, c.dp, c.v_max, iA, iB, T_v, tol_p);
  const Intervals lo = upper_set(-c.v0, -c.vf, -c.dp, -c.v_min, iB, iA, T_v, tol_p);
  // The intersection, in order; an overlap short of a rounding counts (a target exactly on
  // the single ramp is reached at T_v alone).
  DurationInterval both[4];
  int m = 0;
  for (int i = 0; i < hi.n; ++i) {
    for (int j = 0; j < lo.n; ++j) {
      const double l = std::max(hi.i[i].lo, lo.i[j].lo), h = std::min(hi.i[i].hi, lo.i[j].hi);
      if (l <= h + kMeetTol * std::max(1.0, l)) both[m++] = {l, std::max(l, h)};
    }
  }
  // Insertion sort (std::sort on four draws GCC 12's array-bounds warning).
  for (int i = 1; i < m; ++i) {
    for (int j = i; j > 0 && both[j].lo < both[j - 1].lo; --j) std::swap(both[j], both[j - 1]);
  }
  for (int i = 0; i < m; ++i) {
    if (!out.add(both[i].lo, both[i].hi)) return false;
  }
  return !out.empty();
}

bool second_order_profile(const SecondOrderCase& c, double T, SecondOrderArcs& out) noexcept {
  const double iA = 1.0 / c.a_max, iB = -1.0 / c.a_min;
  const double v0 = c.v0, vf = c.vf;
  out = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  if (!c.position) {
    // One arc of constant acceleration (vf - v0) / T, within the bounds for T >= T_v; T = 0:
    // no arc (the step to vf at the end, where that side is unbounded).
    if (!(T > 0.0)) return vf == v0 || velocity_change_time(v0, vf, iA, iB) == 0.0;
    const double a = std::clamp((vf - v0) / T, c.a_min, c.a_max);
    out.t1 = T;
    out.a1 = a;
    return std::abs(v0 + a * T - vf) <= kShortTol * std::max({1.0, std::abs(v0), std::abs(vf)});
  }
  const double T_v = velocity_change_time(v0, vf, iA, iB);
  if (T < T_v * (1.0 - kShortTol) - kMeetTol) return false;
  // P(T) and trough(T) of the header, numerator and denominator divided by A B.
  const double peak = std::min(c.v_max, (v0 * iA + vf * iB + T) / (iA + iB));
  const double trough = std::max(c.v_min, (v0 * iB + vf * iA - T) / (iA + iB));
  const double lo_b = std::min(v0, vf), hi_b = std::max(v0, vf);
  // The arcs' inverse accelerations 1/a1 and 1/a3 for a cruise velocity in each piece, and
  // D(vc) - dp there.
  auto arcs = [&](double vc, double& i1, double& i3) {
    i1 = vc >= v0 ? iA : -iB;
    i3 = vf >= vc ? iA : -iB;
  };
  auto excess = [&](double vc) {
    double i1, i3;
    arcs(vc, i1, i3);
    const double t1 = (vc - v0) * i1, t3 = (vf - vc) * i3;
    return 0.5 * (vc * vc - v0 * v0) * i1 + 0.5 * (vf * vf - vc * vc) * i3 + vc * (T - t1 - t3) -
           c.dp;
  };
  // The piece that holds the root (D increases with vc).
  double from = trough, to = peak;
  if (excess(lo_b) >= 0.0) {
    to = lo_b;
  } else if (excess(hi_b) >= 0.0) {
    from = lo_b;
    to = hi_b;
  } else {
    from = hi_b;
  }
  if (to < from) to = from;
  double i1, i3;
  arcs(0.5 * (from + to), i1, i3);
  const double alpha = 0.5 * (i3 - i1);
  const double beta = T + v0 * i1 - vf * i3;
  const double gamma = 0.5 * (vf * vf * i3 - v0 * v0 * i1) - c.dp;
  double vc;
  if (alpha == 0.0) {
    vc = beta > 0.0 ? -gamma / beta : from;  // beta = 0: tc = 0, every vc of the piece
  } else {
    const double root = std::sqrt(std::max(beta * beta - 4.0 * alpha * gamma, 0.0));
    vc = beta > 0.0 ? -2.0 * gamma / (beta + root) : (root - beta) / (2.0 * alpha);
  }
  vc = std::clamp(vc, from, to);
  // An arc on an unbounded side (1/a = 0) is a step: its acceleration is reported infinite.
  out.a1 = vc >= v0 ? c.a_max : c.a_min;
  out.a3 = vf >= vc ? c.a_max : c.a_min;
  out.vc = vc;
  out.t1 = std::max((vc - v0) * i1, 0.0);
  out.t3 = std::max((vf - vc) * i3, 0.0);
  out.tc = std::max(T - out.t1 - out.t3, 0.0);
  return true;
}

}  // namespace steady::otg::detail
