#pragma once
// validate()'s common case (problem.cpp), inline for the calculator's direct paths: every
// value finite and in its range, no limit zero, the target inside the limits and reachable.

#include <algorithm>
#include <cmath>

#include "steady/otg/problem.hpp"
#include "tolerances.hpp"

namespace steady::otg::detail {

// A position target arriving at vf with af < 0 means the velocity was vf + af^2/(2 j_max)
// when a was 0 (vf - af^2/(2 j_max) for af > 0): false when that lies outside the velocity
// limits; needed is that velocity.
inline bool arrival_reachable(const DofProblem& d, double& needed) noexcept {
  const Limits& l = d.limits;
  const double peak = d.target.v + d.target.a * d.target.a / (2.0 * l.j_max);
  const double low = d.target.v - d.target.a * d.target.a / (2.0 * l.j_max);
  // std::max, not std::fmax: the same value for every input (a NaN |vf| gives 1.0 either way,
  // (1.0 < NaN) being false), without fmax's library call and the spills around it.
  const double tol = detail::kTargetArrivalRounding * std::max(1.0, std::fabs(d.target.v));
  needed = d.target.a < 0.0 ? peak : low;
  return !((d.target.a < 0.0 && peak > l.v_max + tol) || (d.target.a > 0.0 && low < l.v_min - tol));
}

// The common case, decided without naming anything: every value finite and in its range,
// no limit zero, the target inside the limits and reachable. validate() finds no error
// then; otherwise it looks at each value in turn.
inline bool plainly_valid(const DofProblem& d) noexcept {
  const Limits& l = d.limits;
  auto in_range = [](double m) {
    return m >= detail::kSmallestLimit && m <= detail::kLargestLimit;
  };
  const State& c = d.current;
  if (!(std::fabs(c.p) <= detail::kLargestState && std::fabs(c.v) <= detail::kLargestState &&
        std::fabs(c.a) <= detail::kLargestState)) {
    return false;
  }
  if (!in_range(l.a_max) || !in_range(-l.a_min) || !in_range(l.j_max)) return false;
  if (!(d.target.a <= l.a_max && d.target.a >= l.a_min)) return false;
  if (!(l.p_min == -HUGE_VAL && l.p_max == HUGE_VAL)) return false;  // validate() looks at them
  if (d.interface == Interface::Velocity) return std::isfinite(d.target.v);
  if (!in_range(l.v_max) || !in_range(-l.v_min) || !std::isfinite(d.target.p)) return false;
  if (!(d.target.v <= l.v_max && d.target.v >= l.v_min)) return false;
  double needed;
  return arrival_reachable(d, needed);
}

}  // namespace steady::otg::detail
