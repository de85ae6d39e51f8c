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
inline int blend(const Segments& u, const Segments& l, double lambda, Segment* out) noexcept {
  int iu = 0, il = 0, n = 0;
  double ru = u.n > 0 ? u.s[0].duration : 0.0;
  double rl = l.n > 0 ? l.s[0].duration : 0.0;
  while (iu < u.n && il < l.n) {
    const double dt = std::min(ru, rl);
    const double j = lambda * u.s[iu].jerk + (1.0 - lambda) * l.s[il].jerk;
    if (dt > 0.0) {
      if (n > 0 && out[n - 1].jerk == j) {
        out[n - 1].duration += dt;
      } else {
        out[n++] = {dt, j};
      }
    }
    ru -= dt;
    rl -= dt;
    if (ru <= 0.0) {
      if (++iu < u.n) ru = u.s[iu].duration;
    }
    if (rl <= 0.0) {
      if (++il < l.n) rl = l.s[il].duration;
    }
  }
  // Rounding may leave a sliver on one side; keep its jerk blended with zero from the other.
  for (; iu < u.n; ++iu, ru = iu < u.n ? u.s[iu].duration : 0.0) {
    if (ru > 0.0) out[n++] = {ru, lambda * u.s[iu].jerk};
  }
  for (; il < l.n; ++il, rl = il < l.n ? l.s[il].duration : 0.0) {
    if (rl > 0.0) out[n++] = {rl, (1.0 - lambda) * l.s[il].jerk};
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
