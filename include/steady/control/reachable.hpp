#pragma once
// The states one cycle of bounded jerk can reach: what the supervisor's guard checks every
// submodule's command against.
//
// From s = (p, v, a), with a jerk j(t) in [-J, J] (constant or varying) over [0, T]:
//   a1 = a + ∫j             lies in [a - J·T, a + J·T];
// given a1, the acceleration a(t) is J-Lipschitz with a(0) = a and a(T) = a1, so
//   l(t) = max(a - J·t, a1 - J·(T - t)) <= a(t) <= u(t) = min(a + J·t, a1 + J·(T - t)),
// where u is itself a motion (jerk +J up to t_u = (a1 - a + J·T)/(2J), then -J) and so is l
// (jerk -J up to t_l = (a - a1 + J·T)/(2J), then +J). Both
//   v1 = v + ∫a(t) dt   and   p1 = p + v·T + ∫(T - t)·a(t) dt
// grow with a(·) (weights 1 and T - t >= 0), so, given a1,
//   v1 in [v(l), v(u)]   and   p1 in [p(l), p(u)],
// the ends reached exactly by the motions l and u. Every reachable (p1, v1, a1) lies in
// this box; each bound is attained (the set of reachable (v1, p1) is a subset of the box,
// touching each of its sides), so no reachable state is refused and the check is exact for
// each variable on its own.

#include "steady/otg/state.hpp"

namespace steady::control {

struct Interval {
  double lo{0.0};
  double hi{0.0};
  constexpr bool contains(double x) const noexcept { return x >= lo && x <= hi; }
};

struct OneCycleReach {
  Interval a;  ///< [a - J·T, a + J·T]
  Interval v;  ///< velocities reachable with the final acceleration a1
  Interval p;  ///< positions reachable with the final acceleration a1
  /// The state the constant jerk (a1 - a)/T reaches: the middle path, from which a jump
  /// is measured.
  otg::State reference;
};

/// The box above from s over T = dt with jerk bound j_max, given the final acceleration
/// a1 (clamped into the reachable acceleration interval first). Constant cost, no
/// allocation.
OneCycleReach reachable_in_one_cycle(const otg::State& s, double a1, double j_max,
                                     double dt) noexcept;

}  // namespace steady::control
