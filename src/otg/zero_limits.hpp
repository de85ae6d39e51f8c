#pragma once
// Internal: a DOF with a zero limit (j_max = 0, a_max = 0 or a_min = 0, or a position DOF
// whose velocity bounds are both 0). Where that limit leaves only one motion, the DOF is
// planned on it: the current motion with the zero derivative held,
//   x(t) = (p0 + v0 t + a t^2 / 2,  v0 + a t,  a),
// a = a0 (bounded jerk) or a = 0 (unbounded jerk: the acceleration is a control, and a zero
// acceleration bound holds it at 0). It is the only motion when
//   * j_max = 0: the acceleration cannot change;
//   * a_max = a_min = 0: the acceleration is 0 throughout;
//   * one acceleration bound is 0 (say a_max = 0, a_min < 0) and the motion is at constant
//     velocity (a0 = af = 0, v0 = vf): a <= 0 throughout and its integral v(T) - v0 = 0, so
//     a = 0 throughout (other targets of such a DOF are refused: not supported);
//   * v_max = v_min = 0 (position interface): the DOF is at rest throughout.
// On it the target velocity is reached at
//   T* = (vf - v0) / a  (a != 0: needs T* >= 0),
// or, with a = 0, everywhere when vf = v0 (else never). The position interface needs the
// position there to be pf: with a != 0 the one duration T*; with a = 0 and v0 != 0 the one
// duration T* = (pf - p0) / v0 >= 0; with a = 0 and v0 = 0 every duration when pf = p0.
// The feasible set is that single duration [T*, T*] or [0, inf); the target acceleration
// must be a (unbounded jerk: any, stepped to at the end). Anything else is ErrorZeroLimit
// with the reason.

#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"

namespace steady::otg::detail {

/// True when the DOF has a zero limit in the sense above.
inline bool has_zero_limit(const DofProblem& d) noexcept {
  const Limits& l = d.limits;
  return l.j_max == 0.0 || l.a_max == 0.0 || l.a_min == 0.0 ||
         (d.interface == Interface::Position && l.v_max == 0.0 && l.v_min == 0.0);
}

/// Which zero limit it is, for messages ("max jerk is 0", ...).
const char* zero_limit_name(const DofProblem& d) noexcept;

/// Validation and step 1 of a DOF with a zero limit: its feasible set, or ErrorZeroLimit
/// naming the DOF and why the target is not on the one motion it has.
Result zero_limit_feasible(const DofProblem& d, int dof, FeasibleDurations& out,
                           ErrorInfo& error) noexcept;

/// Step 2: the motion above for duration T (a feasible one).
void zero_limit_profile(const DofProblem& d, double T, Profile& out) noexcept;

}  // namespace steady::otg::detail
