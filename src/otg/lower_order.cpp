#include "lower_order.hpp"

#include <algorithm>
#include <cmath>

#include "first_order.hpp"
#include "second_order.hpp"
#include "zero_limits.hpp"

namespace steady::otg::detail {

namespace {

enum class Order { Acceleration, Velocity, Zero };

// Unbounded jerk with one acceleration bound unbounded is second order too: that side's
// arcs are velocity steps (second_order.hpp).
Order order_of(const DofProblem& d) noexcept {
  if (has_zero_limit(d)) return Order::Zero;
  const bool up = std::isinf(d.limits.a_max), down = std::isinf(d.limits.a_min);
  return up && down ? Order::Velocity : Order::Acceleration;
}

// A second-order position DOF whose velocity is outside its band brakes into it at the
// acceleration bound that helps (the jerk is unbounded: at once): from v0 > v_max at a_min
// for (v0 - v_max) / -a_min, mirrored below v_min. The velocity interface has no band.
struct SecondOrderBrake {
  double t{0.0}, a{0.0}, dp{0.0}, v_end{0.0};
};

SecondOrderBrake second_order_brake(const DofProblem& d) noexcept {
  const Limits& l = d.limits;
  const double v0 = d.current.v;
  SecondOrderBrake b;
  b.v_end = v0;
  if (d.interface != Interface::Position) return b;
  if (v0 > l.v_max) {
    b = {(v0 - l.v_max) / -l.a_min, l.a_min, 0.0, l.v_max};
  } else if (v0 < l.v_min) {
    b = {(l.v_min - v0) / l.a_max, l.a_max, 0.0, l.v_min};
  }
  b.dp = 0.5 * (v0 + b.v_end) * b.t;
  return b;
}

SecondOrderCase second_order_case(const DofProblem& d, const SecondOrderBrake& b) noexcept {
  const Limits& l = d.limits;
  return {b.v_end, d.target.v, (d.target.p - d.current.p) - b.dp, l.v_max, l.v_min,
          l.a_max, l.a_min,    d.interface == Interface::Position};
}

FirstOrderCase first_order_case(const DofProblem& d) noexcept {
  return {d.target.p - d.current.p, d.target.v, d.limits.v_max, d.limits.v_min,
          d.interface == Interface::Position};
}

Result unreachable(const DofProblem& d, int dof, ErrorInfo& error) noexcept {
  set_error(error, Result::ErrorTargetUnreachable, dof, d.target.p,
            "DOF %d: no motion within the velocity bounds [%.17g, %.17g] reaches the target "
            "position %.17g",
            dof, d.limits.v_min, d.limits.v_max, d.target.p);
  return Result::ErrorTargetUnreachable;
}

Result no_profile(int dof, double T, ErrorInfo* error) noexcept {
  if (error) {
    set_error(*error, Result::ErrorNumerical, dof, T,
              "DOF %d: no profile of duration %.17g s (a solver defect; please report)", dof, T);
  }
  return Result::ErrorNumerical;
}

}  // namespace

Result validate_lower_order(const DofProblem& d, int dof, ErrorInfo& error) noexcept {
  const Limits& l = d.limits;
  const bool inf_a_max = std::isinf(l.a_max), inf_a_min = std::isinf(l.a_min);
  if ((inf_a_max || inf_a_min) && !std::isinf(l.j_max)) {
    const double a = inf_a_max ? l.a_max : l.a_min;
    set_error(error, Result::ErrorNonFinite, dof, a,
              "DOF %d: %s acceleration is %g but max jerk is %.17g: an unbounded acceleration "
              "needs an unbounded jerk",
              dof, inf_a_max ? "max" : "min", a, l.j_max);
    return Result::ErrorNonFinite;
  }
  if (has_zero_limit(d)) {
    FeasibleDurations unused;
    return zero_limit_feasible(d, dof, unused, error);
  }
  return Result::Working;
}

Result lower_order_feasible(const DofProblem& d, int dof, FeasibleDurations& out,
                            ErrorInfo& error) noexcept {
  switch (order_of(d)) {
    case Order::Zero:
      return zero_limit_feasible(d, dof, out, error);
    case Order::Velocity:
      if (!first_order_feasible(first_order_case(d), out)) return unreachable(d, dof, error);
      return Result::Working;
    case Order::Acceleration:
      break;
  }
  const SecondOrderBrake b = second_order_brake(d);
  if (!second_order_feasible(second_order_case(d, b), out)) return unreachable(d, dof, error);
  out.shift(b.t);
  return Result::Working;
}

Result lower_order_profile(const DofProblem& d, int dof, double T, Profile& out, ErrorInfo* error,
                           State& end) noexcept {
  const double af = d.target.a;
  switch (order_of(d)) {
    case Order::Zero:
      zero_limit_profile(d, T, out);
      break;
    case Order::Velocity: {
      double v = 0.0;
      if (!first_order_velocity(first_order_case(d), T, v)) return no_profile(dof, T, error);
      out.reset(d.current);
      if (T > 0.0) {
        out.push_step({0.0, v, true});
        out.push(T, 0.0);
      }
      out.push_step({af, d.target.v, true});
      break;
    }
    case Order::Acceleration: {
      const SecondOrderBrake b = second_order_brake(d);
      SecondOrderArcs arcs;
      if (!second_order_profile(second_order_case(d, b), std::max(T - b.t, 0.0), arcs)) {
        return no_profile(dof, T, error);
      }
      // An arc on an unbounded side is a velocity step (its acceleration infinite, its
      // duration 0); the free step at the end then sets the target velocity too.
      const bool one_sided = std::isinf(d.limits.a_max) || std::isinf(d.limits.a_min);
      out.reset(d.current);
      if (b.t > 0.0) {
        out.push_step({b.a, 0.0, false});
        out.push(b.t, 0.0);
        out.mark_brake();
      } else if (b.v_end != d.current.v) {
        out.push_step({0.0, b.v_end, true});  // the brake a step
      }
      out.push_step(std::isinf(arcs.a1) ? Step{0.0, arcs.vc, true} : Step{arcs.a1, 0.0, false});
      out.push(arcs.t1, 0.0);
      out.push_step({0.0, 0.0, false});
      out.push(arcs.tc, 0.0);
      out.push_step(std::isinf(arcs.a3) ? Step{0.0, d.target.v, true} : Step{arcs.a3, 0.0, false});
      out.push(arcs.t3, 0.0);
      out.push_step({af, d.target.v, one_sided});
      break;
    }
  }
  end = out.final_state();
  return Result::Working;
}

bool bounded_set(const DofProblem& problem, const DofWork& set, int k, ErrorInfo& error) noexcept {
  if (set.empty() || !has_zero_limit(problem)) return false;
  const double last = set[set.size() - 1].hi;
  if (!(last < HUGE_VAL)) return false;
  set_error(error, Result::ErrorZeroLimit, k, last,
            "DOF %d: %s, it arrives only at %.17g s, and the synchronized duration must be longer",
            k, zero_limit_name(problem), last);
  return true;
}

}  // namespace steady::otg::detail
