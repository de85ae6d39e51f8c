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

/// Builds the feasible set from the candidate boundary durations (all roots of both
/// extremal equations, unsorted) and a membership test for durations between them.
template <class Feasible>
bool build_feasible_set(double* cand, int n, Feasible&& feasible_at,
                        FeasibleDurations& out) noexcept {
  out.clear();
  if (n == 0) return false;
  std::sort(cand, cand + n);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (m > 0 && cand[i] - cand[m - 1] <= 1e-13 * std::max(1.0, cand[i])) continue;
    cand[m++] = cand[i];
  }
  double open_lo = 0.0;
  bool open = false;
  for (int i = 0; i < m; ++i) {
    if (!open) {
      open_lo = cand[i];
      open = true;
    }
    const double next = i + 1 < m ? cand[i + 1] : 2.0 * cand[i] + 1.0;
    const bool gap_feasible = feasible_at(0.5 * (cand[i] + next));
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

/// Jerk signal lambda*u + (1-lambda)*l over the merged switching instants of two profiles
/// of the same duration. out receives at most u.n + l.n - 1 segments.
///
/// Switching instants of u and l closer than rounding (1e-12 of the duration) are taken as
/// one: long profiles often end with the same ramps in both, whose instants then differ by
/// an ulp of the duration; kept apart they would leave slivers of blended jerk that shift
/// the final acceleration by j_max times that ulp.
inline int blend(const Segments& u, const Segments& l, double lambda, Segment* out) noexcept {
  if (lambda >= 1.0 || lambda <= 0.0) {
    const Segments& only = lambda >= 1.0 ? u : l;
    for (int i = 0; i < only.n; ++i) out[i] = only.s[i];
    return only.n;
  }
  const double total = u.duration();
  const double snap = 1e-12 * std::max(total, 1e-300);
  // Boundaries (end times) of both, walked in order; the end of both is the end of u.
  double tu = 0.0, tl = 0.0, t = 0.0;
  int iu = 0, il = 0, n = 0;
  if (u.n > 0) tu = u.s[0].duration;
  if (l.n > 0) tl = l.s[0].duration;
  while (iu < u.n && il < l.n) {
    const bool last_u = iu == u.n - 1, last_l = il == l.n - 1;
    const double end_u = last_u ? total : tu, end_l = last_l ? total : tl;
    double next;
    bool step_u = false, step_l = false;
    if (std::abs(end_u - end_l) <= snap) {
      next = end_u;
      step_u = step_l = true;
    } else if (end_u < end_l) {
      next = end_u;
      step_u = true;
    } else {
      next = end_l;
      step_l = true;
    }
    const double dt = next - t;
    const double j = lambda * u.s[iu].jerk + (1.0 - lambda) * l.s[il].jerk;
    if (dt > 0.0) {
      if (n > 0 && out[n - 1].jerk == j) {
        out[n - 1].duration += dt;
      } else {
        out[n++] = {dt, j};
      }
      t = next;
    }
    if (step_u && ++iu < u.n) tu += u.s[iu].duration;
    if (step_l && ++il < l.n) tl += l.s[il].duration;
  }
  return n;
}

/// The weight of the upper profile that reaches x_f, clamped to [0, 1].
inline double blend_weight(double x_lower, double x_upper, double x_f) noexcept {
  const double span = x_upper - x_lower;
  if (!(span > 0.0)) return 1.0;
  return std::clamp((x_f - x_lower) / span, 0.0, 1.0);
}

}  // namespace steady::otg::detail
