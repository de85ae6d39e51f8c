#pragma once
// Internal: what the one-DOF solvers share: the extremal-profile view of feasibility.
//
// For a fixed duration T the set of final values x(T) (position for the position
// interface, velocity for the velocity interface) that a DOF can reach while arriving with
// the target's remaining components is an interval [lower(T), upper(T)]: the dynamics are
// linear and the limits convex. upper(T) and lower(T) are attained by extremal profiles of
// known shape. Hence:
//   * T is feasible iff lower(T) <= x_f <= upper(T);
//   * the boundary points of the feasible set are the roots of upper(T) = x_f and
//     lower(T) = x_f (step 1 solves for them per profile family);
//   * at a feasible T, the blend lambda*upper + (1-lambda)*lower of the two extremal jerk
//     signals is again within every limit and reaches x_f exactly (step 2).

#include <algorithm>
#include <cmath>

#include "dof_work.hpp"
#include "segments.hpp"
#include "tolerances.hpp"

namespace steady::otg::detail {

/// The jerk bound in the solvers' units: the calculator normalizes every DOF to jerk 1 and
/// the larger acceleration bound 1 (steps.cpp, normalize). A constant rather than a
/// field, so the formulas keep their j at no cost (a division by it is none).
inline constexpr double kJ = 1.0;

/// How much of a DOF's feasible set step 1 works out.
enum class SetMode {
  Full,         // the minimum and every blocked interval
  MinimumOnly,  // [minimum, inf): nothing is synchronized
  Deferred,     // [minimum, inf) for now; the sorted boundaries kept in out.pending, for
                // resolve_feasible_set once the synchronized duration's lower bound is known
};

/// Sorts the candidates and drops near-duplicates; returns the new count. The duration 0 (no
/// motion, for a DOF at its target within rounding) stays apart from the positive ones: a
/// target whose acceleration is 4e-14 off the start's is reached at 0 and after the arc of
/// 4e-14 between them, and merged the blocked interval between was lost.
inline int sorted_candidates(double* cand, int n) noexcept {
  std::sort(cand, cand + n);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (m > 0 && cand[m - 1] > 0.0 &&
        cand[i] - cand[m - 1] <= kSameCandidate * std::max(1.0, cand[i])) {
      continue;
    }
    cand[m++] = cand[i];
  }
  return m;
}

/// The feasible set from sorted boundary candidates and a membership test for durations
/// between them; gaps that end at or below t_from are not tested (taken as feasible: the
/// caller looks only at durations from t_from on). unbounded: durations after the last
/// candidate are known to be feasible (not tested).
template <class Feasible>
bool resolve_feasible_set(const double* cand, int m, Feasible&& feasible_at, DofWork& out,
                          double t_from = -HUGE_VAL, bool unbounded = false) noexcept {
  out.clear();
  if (m == 0) return false;
  double open_lo = 0.0;
  bool open = false;
  for (int i = 0; i < m; ++i) {
    if (!open) {
      open_lo = cand[i];
      open = true;
    }
    const double next = i + 1 < m ? cand[i + 1] : 2.0 * cand[i] + 1.0;
    const bool gap_feasible =
        next <= t_from || (unbounded && i + 1 == m) || feasible_at(0.5 * (cand[i] + next));
    if (!gap_feasible) {
      if (!out.add(open_lo, cand[i])) return false;
      open = false;
    }
  }
  if (open) return out.add(open_lo, HUGE_VAL);
  // The last gap tested infeasible: cannot happen for a valid problem (upper(T) grows
  // without bound). Report the defect rather than a wrong set.
  return false;
}

/// Builds the feasible set from the candidate boundary durations (all roots of both
/// extremal equations, unsorted) and a membership test for durations between them. Every
/// candidate is itself feasible (a profile of that duration was checked), so the smallest
/// is the minimum. unbounded: as for resolve_feasible_set.
template <class Feasible>
bool build_feasible_set(double* cand, int n, Feasible&& feasible_at, DofWork& out,
                        SetMode mode = SetMode::Full, bool unbounded = false) noexcept {
  out.clear();
  out.pending.n = 0;
  if (n == 0) return false;
  if (mode == SetMode::MinimumOnly) return out.add(*std::min_element(cand, cand + n), HUGE_VAL);
  const int m = sorted_candidates(cand, n);
  if (mode == SetMode::Deferred && m <= static_cast<int>(detail::PendingBoundaries::kCapacity)) {
    std::copy(cand, cand + m, out.pending.t.begin());
    out.pending.n = static_cast<std::uint8_t>(m);
    return out.add(cand[0], HUGE_VAL);
  }
  return resolve_feasible_set(cand, m, feasible_at, out, -HUGE_VAL, unbounded);
}

/// Appends a segment of duration dt > 0 to out[0 .. n), joined to the last one when its
/// jerk is the same.
inline void append_joined(Segment* out, int& n, double dt, double j) noexcept {
  if (!(dt > 0.0)) return;
  if (n > 0 && out[n - 1].jerk == j) {
    out[n - 1].duration += dt;
  } else {
    out[n++] = {dt, j};
  }
}

/// Merges u[0 .. nu) and l[0 .. nl) into segments of jerk lambda*ju + (1-lambda)*jl; the list
/// that ends first continues with zero jerk (the other's cruise). Appends to out (joined as
/// append_joined does); returns the new count.
inline int merge_segments(const Segment* u, int nu, const Segment* l, int nl, double lambda,
                          Segment* out, int n) noexcept {
  const double mu = 1.0 - lambda;
  int iu = 0, il = 0;
  double ru = nu > 0 ? u[0].duration : 0.0, rl = nl > 0 ? l[0].duration : 0.0;
  // Each list's weighted jerk, kept while its segment lasts (the same products, summed as
  // before).
  double ju = nu > 0 ? lambda * u[0].jerk : 0.0, jl = nl > 0 ? mu * l[0].jerk : 0.0;
  while (iu < nu && il < nl) {
    const double dt = std::min(ru, rl);
    append_joined(out, n, dt, ju + jl);
    ru -= dt;
    rl -= dt;
    if (ru <= 0.0 && ++iu < nu) ru = u[iu].duration, ju = lambda * u[iu].jerk;
    if (rl <= 0.0 && ++il < nl) rl = l[il].duration, jl = mu * l[il].jerk;
  }
  for (; iu < nu; ru = ++iu < nu ? u[iu].duration : 0.0)
    append_joined(out, n, ru, lambda * u[iu].jerk);
  for (; il < nl; rl = ++il < nl ? l[il].duration : 0.0) append_joined(out, n, rl, mu * l[il].jerk);
  return n;
}

/// Jerk signal lambda*u + (1-lambda)*l of two profiles of the same duration. out receives
/// at most u.n + l.n segments.
///
/// Both totals equal the duration only up to rounding, and times accumulated through a long
/// cruise carry an ulp of the duration. So the parts before the cruises are merged from the
/// start, the parts after them from the end, and the cruises' common part (zero jerk in
/// both) takes what is left: the rounding then moves only the position, by v times an ulp,
/// instead of leaving slivers of ramp that shift the final acceleration by j_max times it.
inline int blend(const Segments& u, const Segments& l, double lambda, Segment* out) noexcept {
  if (lambda >= 1.0 || lambda <= 0.0) {
    const Segments& only = lambda >= 1.0 ? u : l;
    for (int i = 0; i < only.n; ++i) out[i] = only.s[i];
    return only.n;
  }
  auto longest_coast = [](const Segments& s) {
    int best = -1;
    for (int i = 0; i < s.n; ++i) {
      if (s.s[i].jerk == 0.0 && (best < 0 || s.s[i].duration > s.s[best].duration)) best = i;
    }
    return best;
  };
  const int cu = longest_coast(u), cl = longest_coast(l);
  if (cu >= 0 && cl >= 0) {
    double pre_u = 0.0, pre_l = 0.0, post_u = 0.0, post_l = 0.0;
    for (int i = 0; i < cu; ++i) pre_u += u.s[i].duration;
    for (int i = 0; i < cl; ++i) pre_l += l.s[i].duration;
    // The tails after the coasts, reversed (merged from the end).
    Segment tail_u[8], tail_l[8];
    const int nu = u.n - cu - 1, nl = l.n - cl - 1;
    for (int i = 0; i < nu; ++i) tail_u[i] = u.s[u.n - 1 - i], post_u += tail_u[i].duration;
    for (int i = 0; i < nl; ++i) tail_l[i] = l.s[l.n - 1 - i], post_l += tail_l[i].duration;
    const double middle = u.duration() - std::max(pre_u, pre_l) - std::max(post_u, post_l);
    if (middle > 0.0) {
      int n = merge_segments(u.s.data(), cu, l.s.data(), cl, lambda, out, 0);
      if (n > 0 && out[n - 1].jerk == 0.0) {
        out[n - 1].duration += middle;
      } else {
        out[n++] = {middle, 0.0};
      }
      Segment tail[16];
      const int m = merge_segments(tail_u, nu, tail_l, nl, lambda, tail, 0);
      for (int i = m - 1; i >= 0; --i) append_joined(out, n, tail[i].duration, tail[i].jerk);
      return n;
    }
  }
  return merge_segments(u.s.data(), u.n, l.s.data(), l.n, lambda, out, 0);
}

/// The weight of the upper profile that reaches x_f, clamped to [0, 1].
inline double blend_weight(double x_lower, double x_upper, double x_f) noexcept {
  const double span = x_upper - x_lower;
  if (!(span > 0.0)) return 1.0;
  return std::clamp((x_f - x_lower) / span, 0.0, 1.0);
}

}  // namespace steady::otg::detail
