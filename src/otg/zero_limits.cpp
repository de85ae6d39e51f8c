#include "zero_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tolerances.hpp"

namespace steady::otg::detail {

const char* zero_limit_name(const DofProblem& d) noexcept {
  const Limits& l = d.limits;
  if (l.j_max == 0.0) return "max jerk is 0";
  if (l.a_max == 0.0 && l.a_min == 0.0) return "the acceleration bounds are 0";
  if (l.a_max == 0.0) return "max acceleration is 0";
  if (l.a_min == 0.0) return "min acceleration is 0";
  return "the velocity bounds are 0";
}

namespace {

// Tolerances, relative: two velocities (or accelerations) that are the same, and the position
// the motion passes against the target's (far below the final check's 1e-8).
constexpr double kSameTol = kZeroLimitsSame;
constexpr double kPositionTol = kZeroLimitsPosition;

// The held acceleration.
double held_acceleration(const DofProblem& d) noexcept {
  return std::isinf(d.limits.j_max) ? 0.0 : d.current.a;
}

bool close(double x, double y) noexcept {
  return std::abs(x - y) <= kSameTol * std::max({1.0, std::abs(x), std::abs(y)});
}

}  // namespace

Result zero_limit_feasible(const DofProblem& d, int dof, FeasibleDurations& out,
                           ErrorInfo& error) noexcept {
  out.clear();
  const Limits& l = d.limits;
  const bool position = d.interface == Interface::Position;
  const double a = held_acceleration(d);
  const double v0 = d.current.v, vf = d.target.v;
  auto refuse = [&](double value, const char* why, double x, double y) {
    char reason[128];
    std::snprintf(reason, sizeof reason, why, x, y);
    set_error(error, Result::ErrorZeroLimit, dof, value, "DOF %d: %s, %s", dof, zero_limit_name(d),
              reason);
    return Result::ErrorZeroLimit;
  };
  if (a > l.a_max || a < l.a_min) {
    return refuse(a, "but the acceleration %.17g is above it or below %.17g", a, l.a_min);
  }
  if (!std::isinf(l.j_max) && !close(d.target.a, a)) {
    return refuse(d.target.a, "so the acceleration stays %.17g, not the target's %.17g", a,
                  d.target.a);
  }
  const bool one_sided = l.j_max != 0.0 && (l.a_max == 0.0) != (l.a_min == 0.0);
  if (one_sided && !(a == 0.0 && close(v0, vf))) {
    return refuse(vf, "and only a motion at constant velocity is planned (v %.17g to %.17g)", v0,
                  vf);
  }
  if (position && (v0 > l.v_max || v0 < l.v_min)) {
    return refuse(v0, "and the velocity %.17g is outside its bounds (max %.17g)", v0, l.v_max);
  }
  double t = 0.0;  // T*
  if (a != 0.0) {
    t = (vf - v0) / a;
    if (t < 0.0 && !close(vf, v0)) {
      return refuse(vf, "so the velocity %.17g moves away from the target's %.17g", v0, vf);
    }
    t = std::max(t, 0.0);
  } else if (!close(v0, vf)) {
    return refuse(vf, "so the velocity stays %.17g, not the target's %.17g", v0, vf);
  } else if (!position || (v0 == 0.0 && close(d.current.p, d.target.p))) {
    out.add(0.0, HUGE_VAL);
    return Result::Working;
  } else if (v0 == 0.0) {
    return refuse(d.target.p, "so the position stays %.17g, not the target's %.17g", d.current.p,
                  d.target.p);
  } else {
    t = (d.target.p - d.current.p) / v0;
    if (t < 0.0) {
      return refuse(d.target.p, "and the target position %.17g lies behind the motion from %.17g",
                    d.target.p, d.current.p);
    }
  }
  if (position) {
    const double p = d.current.p + t * (v0 + 0.5 * a * t);
    const double scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
    if (!(std::abs(p - d.target.p) <= kPositionTol * scale)) {
      return refuse(d.target.p,
                    "so the motion reaches the target velocity at position %.17g, "
                    "not the target's %.17g",
                    p, d.target.p);
    }
  }
  out.add(t, t);
  return Result::Working;
}

void zero_limit_profile(const DofProblem& d, double T, Profile& out) noexcept {
  out.reset(d.current);
  const bool stepped = std::isinf(d.limits.j_max);
  if (stepped) out.push_step({held_acceleration(d), d.current.v, false});
  out.push(T, 0.0);
  if (stepped) out.push_step({d.target.a, 0.0, false});
}

}  // namespace steady::otg::detail
