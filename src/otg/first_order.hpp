#pragma once
// Internal: one DOF whose jerk and acceleration are unbounded (max_jerk = max_acceleration =
// inf, min_acceleration = -inf): time-optimal velocity-limited (first-order) motion. The
// velocity is a control that may step; the state is the position alone.
//
// Position interface, v in [v_min, v_max] (v_min <= 0 <= v_max). In a duration T the
// distances reachable are exactly [v_min T, v_max T] (every constant velocity in the band is
// admissible, and no velocity signal inside it gets further), so T is feasible iff
//   v_min T <= dp <= v_max T,
// that is T >= T_min = dp / v_max (dp > 0), dp / v_min (dp < 0), 0 (dp = 0), and every
// longer T is feasible: [T_min, inf), no blocked interval (dp != 0 with the bound in its
// direction zero: no motion). Step 2 at T: the constant velocity dp / T, then the free step
// to the target velocity (T = 0: the step alone).
//
// Velocity interface: the step to the target velocity at once, T_min = 0; a longer T holds
// the target velocity from the start.

#include "steady/otg/feasible_durations.hpp"

namespace steady::otg::detail {

/// One first-order DOF in SI units.
struct FirstOrderCase {
  double dp;  // pf - p0 (position interface)
  double vf;
  double v_max, v_min;
  bool position;
};

/// Step 1: the feasible durations. false when there are none.
bool first_order_feasible(const FirstOrderCase& c, FeasibleDurations& out) noexcept;

/// Step 2: the velocity to hold for exactly T (T >= the minimum, within the set's tolerance:
/// the velocity is then clamped to its bound). false when T is far too short.
bool first_order_velocity(const FirstOrderCase& c, double T, double& v) noexcept;

}  // namespace steady::otg::detail
