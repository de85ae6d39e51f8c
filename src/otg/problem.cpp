#include "steady/otg/problem.hpp"

#include <cmath>
#include <cstdarg>
#include <cstdio>

#include "lower_order.hpp"
#include "plain_validity.hpp"
#include "tolerances.hpp"

namespace steady::otg {

void set_error(ErrorInfo& error, Result code, int dof, double value, const char* format,
               ...) noexcept {
  error.code = code;
  error.dof = dof;
  error.value = value;
  va_list args;
  va_start(args, format);
  std::vsnprintf(error.message, sizeof(error.message), format, args);
  va_end(args);
}

namespace {

struct Named {
  const char* name;
  double value;
};

// Every value in turn, named (out of line: the plainly valid common case of validate() does
// not pay for this function's frame, 30 instructions of it).
[[gnu::noinline]] Result validate_each(const DofProblem& d, int dof, ErrorInfo& error) noexcept {
  const bool position = d.interface == Interface::Position;
  const Named state[] = {{"current position", d.current.p},
                         {"current velocity", d.current.v},
                         {"current acceleration", d.current.a}};
  for (const Named& n : state) {
    if (!std::isfinite(n.value)) {
      set_error(error, Result::ErrorNonFinite, dof, n.value, "DOF %d: %s is %g", dof, n.name,
                n.value);
      return Result::ErrorNonFinite;
    }
  }
  // Unbounded jerk and acceleration are allowed values (lower_order.hpp): +inf for a max
  // limit, -inf for a min limit.
  struct Checked {
    const char* name;
    double value;
    double unbounded;  // the infinity allowed (0: none)
  };
  const Checked values[] = {{"target position", position ? d.target.p : 0.0, 0.0},
                            {"target velocity", d.target.v, 0.0},
                            {"target acceleration", d.target.a, 0.0},
                            {"max velocity", position ? d.limits.v_max : 0.0, 0.0},
                            {"min velocity", position ? d.limits.v_min : 0.0, 0.0},
                            {"max acceleration", d.limits.a_max, HUGE_VAL},
                            {"min acceleration", d.limits.a_min, -HUGE_VAL},
                            {"max jerk", d.limits.j_max, HUGE_VAL}};
  for (const Checked& n : values) {
    if (std::isnan(n.value) || (std::isinf(n.value) && n.value != n.unbounded)) {
      set_error(error, Result::ErrorNonFinite, dof, n.value, "DOF %d: %s is %g", dof, n.name,
                n.value);
      return Result::ErrorNonFinite;
    }
  }
  const Limits& l = d.limits;
  const Named positive[] = {{"max velocity", position ? l.v_max : 1.0},
                            {"max acceleration", l.a_max},
                            {"max jerk", l.j_max},
                            {"min velocity (negated)", position ? -l.v_min : 1.0},
                            {"min acceleration (negated)", -l.a_min}};
  for (const Named& n : positive) {
    if (n.value < 0.0) {
      set_error(error, Result::ErrorNegativeLimit, dof, n.value,
                "DOF %d: %s is %.17g; limits must be >= 0 (min limits <= 0)", dof, n.name, n.value);
      return Result::ErrorNegativeLimit;
    }
  }
  // Supported magnitudes: limits in [1e-12, 1e12] (when not zero), states up to 1e15.
  // Beyond them the normalized units of the solver under- or overflow: an explicit error
  // rather than a silently wrong trajectory.
  const Named ranged[] = {{"max velocity", position ? l.v_max : 1.0},
                          {"min velocity", position ? l.v_min : 1.0},
                          {"max acceleration", l.a_max},
                          {"min acceleration", l.a_min},
                          {"max jerk", l.j_max}};
  for (const Named& n : ranged) {
    const double m = std::fabs(n.value);
    if (m != 0.0 && m != HUGE_VAL && (m < detail::kSmallestLimit || m > detail::kLargestLimit)) {
      set_error(error, Result::ErrorOutOfRange, dof, n.value,
                "DOF %d: %s %g outside the supported magnitudes [1e-12, 1e12]", dof, n.name,
                n.value);
      return Result::ErrorOutOfRange;
    }
  }
  for (const Named& n : state) {
    if (std::fabs(n.value) > detail::kLargestState) {
      set_error(error, Result::ErrorOutOfRange, dof, n.value,
                "DOF %d: %s %g beyond the supported magnitude 1e15", dof, n.name, n.value);
      return Result::ErrorOutOfRange;
    }
  }
  const bool zero = l.a_max == 0.0 || l.a_min == 0.0 || l.j_max == 0.0 ||
                    (position && l.v_max == 0.0 && l.v_min == 0.0);
  if (!detail::jerk_limited(d) || std::isinf(l.a_max) || std::isinf(l.a_min)) {
    const Result r = detail::validate_lower_order(d, dof, error);
    if (is_error(r)) return r;
  }
  if (position && (d.target.v > l.v_max || d.target.v < l.v_min)) {
    set_error(error, Result::ErrorTargetOutsideLimits, dof, d.target.v,
              "DOF %d: target velocity %.17g outside [%.17g, %.17g]", dof, d.target.v, l.v_min,
              l.v_max);
    return Result::ErrorTargetOutsideLimits;
  }
  if (d.target.a > l.a_max || d.target.a < l.a_min) {
    set_error(error, Result::ErrorTargetOutsideLimits, dof, d.target.a,
              "DOF %d: target acceleration %.17g outside [%.17g, %.17g]", dof, d.target.a, l.a_min,
              l.a_max);
    return Result::ErrorTargetOutsideLimits;
  }
  if (std::isnan(l.p_min) || std::isnan(l.p_max) || l.p_min == HUGE_VAL || l.p_max == -HUGE_VAL) {
    const double bad = std::isnan(l.p_min) || l.p_min == HUGE_VAL ? l.p_min : l.p_max;
    set_error(error, Result::ErrorNonFinite, dof, bad,
              "DOF %d: position limits [%g, %g]: min_position must be < +inf and max_position "
              "> -inf",
              dof, l.p_min, l.p_max);
    return Result::ErrorNonFinite;
  }
  if (l.p_min > l.p_max) {
    set_error(error, Result::ErrorPositionLimits, dof, l.p_min,
              "DOF %d: min_position %.17g above max_position %.17g", dof, l.p_min, l.p_max);
    return Result::ErrorPositionLimits;
  }
  // Rounding of a position fed back from a trajectory that touches a limit is allowed.
  const double p_tol = detail::kPositionLimitRounding *
                       std::fmax(1.0, std::fmax(std::fabs(d.current.p), std::fabs(d.target.p)));
  if (d.current.p < l.p_min - p_tol || d.current.p > l.p_max + p_tol) {
    const bool low = d.current.p < l.p_min;
    set_error(error, Result::ErrorPositionLimits, dof, d.current.p,
              "DOF %d: current position %.17g outside the position limits: %s_position %.17g", dof,
              d.current.p, low ? "min" : "max", low ? l.p_min : l.p_max);
    return Result::ErrorPositionLimits;
  }
  if (position && (d.target.p < l.p_min - p_tol || d.target.p > l.p_max + p_tol)) {
    const bool low = d.target.p < l.p_min;
    set_error(error, Result::ErrorPositionLimits, dof, d.target.p,
              "DOF %d: target position %.17g outside the position limits: %s_position %.17g", dof,
              d.target.p, low ? "min" : "max", low ? l.p_min : l.p_max);
    return Result::ErrorPositionLimits;
  }
  double needed;
  if (position && !zero && !detail::arrival_reachable(d, needed)) {
    set_error(error, Result::ErrorTargetUnreachable, dof, d.target.a,
              "DOF %d: target (v %.17g, a %.17g) needs a velocity of %.17g just before, "
              "outside [%.17g, %.17g]",
              dof, d.target.v, d.target.a, needed, l.v_min, l.v_max);
    return Result::ErrorTargetUnreachable;
  }
  return Result::Working;
}

}  // namespace

Result validate(const DofProblem& d, int dof, ErrorInfo& error) noexcept {
  if (detail::plainly_valid(d)) return Result::Working;
  return validate_each(d, dof, error);
}

}  // namespace steady::otg
