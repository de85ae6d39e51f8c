#pragma once
// Internal: the calculator's dispatch of a DOF that the jerk-limited solvers do not plan:
// unbounded jerk (second_order.hpp), unbounded jerk and acceleration (first_order.hpp), or a
// zero limit (zero_limits.hpp). Step 1 gives the whole feasible set at once (closed forms,
// no deferred work), step 2 a profile with steps.

#include <cmath>
#include <span>

#include "dof_work.hpp"
#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"

namespace steady::otg::detail {

/// True for a DOF of the jerk-limited solvers: every limit finite and non-zero, for a DOF
/// that validate() accepted (it refuses an unbounded acceleration with a bounded jerk, so
/// the acceleration bounds need no test here). The only test on their path: a few
/// comparisons.
inline bool jerk_limited(const DofProblem& d) noexcept {
  const Limits& l = d.limits;
  return l.j_max > 0.0 && l.j_max < HUGE_VAL && l.a_max > 0.0 && l.a_min < 0.0 &&
         (d.interface == Interface::Velocity || l.v_max != 0.0 || l.v_min != 0.0);
}

/// Validation of the limits particular to these DOFs (validate() calls it for a DOF with an
/// infinite or zero limit): which unbounded limits go together, and the zero-limit rules.
Result validate_lower_order(const DofProblem& d, int dof, ErrorInfo& error) noexcept;

/// Step 1 of a DOF that is not jerk_limited (validated): its feasible durations [s from now].
Result lower_order_feasible(const DofProblem& d, int dof, FeasibleDurations& out,
                            ErrorInfo& error) noexcept;

/// Step 2: its profile of duration T [s] (in its feasible set, within the synchronization's
/// tolerance). error: where a failure is explained (nullptr: a trial); end: the profile's
/// final state (after the free step at the end).
Result lower_order_profile(const DofProblem& d, int dof, double T, Profile& out, ErrorInfo* error,
                           State& end) noexcept;

/// No duration is common to every synchronized DOF: when DOF k's feasible durations (set) end
/// because a zero limit leaves one duration, names it in error (ErrorZeroLimit) and returns true.
bool bounded_set(const DofProblem& problem, const DofWork& set, int k, ErrorInfo& error) noexcept;

}  // namespace steady::otg::detail
