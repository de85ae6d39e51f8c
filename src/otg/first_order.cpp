#include "first_order.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

// A duration short of the minimum that step 2 still plans (relative; the velocity is clamped).
constexpr double kShortTol = kLowerOrderShort;

// T_min of the header; HUGE_VAL when the bound in dp's direction is zero.
double minimum_time(const FirstOrderCase& c) noexcept {
  if (!c.position || c.dp == 0.0) return 0.0;
  const double bound = c.dp > 0.0 ? c.v_max : c.v_min;
  return bound == 0.0 ? HUGE_VAL : c.dp / bound;
}

}  // namespace

bool first_order_feasible(const FirstOrderCase& c, FeasibleDurations& out) noexcept {
  out.clear();
  const double t = minimum_time(c);
  if (!(t < HUGE_VAL)) return false;
  return out.add(t, HUGE_VAL);
}

bool first_order_velocity(const FirstOrderCase& c, double T, double& v) noexcept {
  if (!c.position) {
    v = c.vf;
    return true;
  }
  if (c.dp == 0.0) {
    v = 0.0;
    return true;
  }
  if (!(T > 0.0) || T < minimum_time(c) * (1.0 - kShortTol)) return false;
  v = std::clamp(c.dp / T, c.v_min, c.v_max);
  return true;
}

}  // namespace steady::otg::detail
