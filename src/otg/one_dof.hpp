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

#include "segments.hpp"
#include "steady/otg/feasible_durations.hpp"

namespace steady::otg::detail {

/// How much of a DOF's feasible set step 1 works out.
enum class SetMode {
  Full,         // the minimum and every blocked interval
  MinimumOnly,  // [minimum, inf): nothing is synchronized
  Deferred,     // [minimum, inf) for now; the sorted boundaries kept in out.pending, for
                // resolve_feasible_set once the synchronized duration's lower bound is known
};

/// Sorts the candidates and drops near-duplicates; returns the new count.
inline int sorted_candidates(double* cand, int n) noexcept {
  std::sort(cand, cand + n);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (m > 0 && cand[i] - cand[m - 1] <= 1e-13 * std::max(1.0, cand[i])) continue;
    cand[m++] = cand[i];
  }
  return m;
}

/// The feasible set from sorted boundary candidates and a membership test for durations
/// between them; gaps that end at or below t_from are not tested (taken as feasible: the
/// caller looks only at durations from t_from on). unbounded: durations after the last
/// candidate are known to be feasible (not tested).
template <class Feasible>
bool resolve_feasible_set(const double* cand, int m, Feasible&& feasible_at, FeasibleDurations& out,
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
bool build_feasible_set(double* cand, int n, Feasible&& feasible_at, FeasibleDurations& out,
                        SetMode mode = SetMode::Full, bool unbounded = false) noexcept {
  out.clear();
  out.pending.n = 0;
  if (n == 0) return false;
  if (mode == SetMode::MinimumOnly) return out.add(*std::min_element(cand, cand + n), HUGE_VAL);
  const int m = sorted_candidates(cand, n);
  if (mode == SetMode::Deferred && m <= static_cast<int>(FeasibleDurations::Pending::kCapacity)) {
    std::copy(cand, cand + m, out.pending.t.begin());
    out.pending.n = static_cast<std::uint8_t>(m);
    return out.add(cand[0], HUGE_VAL);
  }
  return resolve_feasible_set(cand, m, feasible_at, out, -HUGE_VAL, unbounded);
}

/// Merges u.s[ub..ue) and l.s[lb..le) (walked forward, or backward from their ends) into
/// segments of jerk lambda*ju + (1-lambda)*jl; a list that ends first continues with zero
/// jerk (the other's cruise). Appends to out (in walking order); returns the new count.
inline int merge_segments(const Segments& u, int ub, int ue, const Segments& l, int lb, int le,
                          double lambda, bool backward, Segment* out, int n) noexcept {
  int iu = backward ? ue - 1 : ub, il = backward ? le - 1 : lb;
  const int step = backward ? -1 : 1;
  auto in_u = [&] { return backward ? iu >= ub : iu < ue; };
  auto in_l = [&] { return backward ? il >= lb : il < le; };
  double ru = in_u() ? u.s[iu].duration : 0.0, rl = in_l() ? l.s[il].duration : 0.0;
  while (in_u() || in_l()) {
    const double ju = in_u() ? u.s[iu].jerk : 0.0, jl = in_l() ? l.s[il].jerk : 0.0;
    const double dt = !in_u() ? rl : !in_l() ? ru : std::min(ru, rl);
    const double j = lambda * ju + (1.0 - lambda) * jl;
    if (dt > 0.0) {
      if (n > 0 && out[n - 1].jerk == j) {
        out[n - 1].duration += dt;
      } else {
        out[n++] = {dt, j};
      }
    }
    if (in_u()) ru -= dt;
    if (in_l()) rl -= dt;
    if (in_u() && ru <= 0.0) {
      iu += step;
      ru = in_u() ? u.s[iu].duration : 0.0;
    }
    if (in_l() && rl <= 0.0) {
      il += step;
      rl = in_l() ? l.s[il].duration : 0.0;
    }
  }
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
    for (int i = cu + 1; i < u.n; ++i) post_u += u.s[i].duration;
    for (int i = cl + 1; i < l.n; ++i) post_l += l.s[i].duration;
    const double middle = u.duration() - std::max(pre_u, pre_l) - std::max(post_u, post_l);
    if (middle > 0.0) {
      int n = merge_segments(u, 0, cu, l, 0, cl, lambda, false, out, 0);
      if (n > 0 && out[n - 1].jerk == 0.0) {
        out[n - 1].duration += middle;
      } else {
        out[n++] = {middle, 0.0};
      }
      Segment tail[16];
      const int m = merge_segments(u, cu + 1, u.n, l, cl + 1, l.n, lambda, true, tail, 0);
      for (int i = m - 1; i >= 0; --i) {
        if (out[n - 1].jerk == tail[i].jerk) {
          out[n - 1].duration += tail[i].duration;
        } else {
          out[n++] = tail[i];
        }
      }
      return n;
    }
  }
  return merge_segments(u, 0, u.n, l, 0, l.n, lambda, false, out, 0);
}

/// The weight of the upper profile that reaches x_f, clamped to [0, 1].
inline double blend_weight(double x_lower, double x_upper, double x_f) noexcept {
  const double span = x_upper - x_lower;
  if (!(span > 0.0)) return 1.0;
  return std::clamp((x_f - x_lower) / span, 0.0, 1.0);
}

}  // namespace steady::otg::detail
