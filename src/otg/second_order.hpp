#pragma once
// Internal: one DOF whose jerk is unbounded (max_jerk = inf): time-optimal acceleration-limited
// (second-order) motion. The acceleration is a control that may step; the state is (p, v).
//
// Bounds: a in [a_min, a_max] with A = a_max > 0, B = -a_min > 0; the position interface
// also keeps v in [v_min, v_max] (v_min <= 0 <= v_max), and its start and target velocity lie
// inside (the calculator brakes into the band first: lower_order.cpp).
//
// Velocity interface. Reaching vf from v0 takes at least T_v = (vf - v0) / A (vf >= v0) or
// (v0 - vf) / B, and every T >= T_v is reached by the constant acceleration (vf - v0) / T,
// which lies between a_min and a_max. Feasible set [T_v, inf), no blocked interval.
//
// Position interface. For a duration T >= T_v the velocity signals v(t) that start at v0,
// end at vf and keep the bounds form a convex set, and the distance dp = integral of v is
// linear in v: the distances reachable in exactly T form an interval [D_lo(T), D_hi(T)],
// and T is feasible iff D_lo(T) <= dp <= D_hi(T). The extremes are the envelopes
//   U(t) = min(v0 + A t, vf + B (T - t), v_max)      (D_hi = integral of U),
//   L(t) = max(v0 - B t, vf - A (T - t), v_min)      (D_lo = integral of L),
// themselves admissible (each a min or max of lines of slope A, -B, 0). U rises at A to its
// peak P(T) = min(v_max, (B v0 + A vf + A B T) / (A + B)), cruises there while P = v_max,
// and falls at -B to vf. Its area, by the ramps' areas (v2^2 - v1^2) / (2 a):
//   P < v_max:  D_hi = P^2 (A + B) / (2 A B) - v0^2 / (2 A) - vf^2 / (2 B),
//               T    = (P - v0) / A + (P - vf) / B;
//   P = v_max:  D_hi = D_c + v_max (T - T_c), with (D_c, T_c) the two lines above at P = v_max.
// dD_hi/dT = P(T) (one more instant at the peak), which never decreases: D_hi is convex in
// T, so {T >= T_v : D_hi(T) >= dp} is [T_v, r_a] u [r_b, inf) (either part may be missing),
// r_a where D_hi falls through dp (P < 0) and r_b where it rises through it. On the first
// branch D_hi = dp at P = -sqrt(S) (falling) or +sqrt(S) (rising),
//   S = (dp + v0^2 / (2 A) + vf^2 / (2 B)) 2 A B / (A + B),
// valid where max(v0, vf) <= P <= v_max (P >= max(v0, vf) is T >= T_v); beyond it the rising
// root is T_c + (dp - D_c) / v_max. D_lo is the mirror image: the same construction for
// (-v0, -vf, -dp) with the bounds swapped and negated, so {D_lo <= dp} has the same shape.
// The feasible set is the intersection: [T_v, inf) minus at most two blocked intervals (for
// example v0 = vf = 5, dp = 24, A = B = 1 can slow down and speed up again only until
// T = 8, and must turn back to negative velocities to take T >= 12: (8, 12) is blocked).
//
// Step 2 at a feasible T: accelerate at the bound from v0 to a cruise velocity vc, cruise
// for tc, then go to vf at the bound:
//   a1 = A if vc >= v0 else -B,  t1 = (vc - v0) / a1,
//   a3 = A if vf >= vc else -B,  t3 = (vf - vc) / a3,  tc = T - t1 - t3,
//   D(vc) = (vc^2 - v0^2) / (2 a1) + (vf^2 - vc^2) / (2 a3) + vc tc.
// dD/dvc = tc >= 0 (the ramps' area and time terms cancel), so D increases from D_lo(T) at
// vc = trough(T) (L's lowest velocity) to D_hi(T) at vc = P(T): exactly one vc gives dp. On
// each piece between the breakpoints v0 and vf (a1 and a3 fixed) D - dp is the quadratic
//   alpha vc^2 + beta vc + gamma,  alpha = (1/a3 - 1/a1) / 2,  beta = T + v0/a1 - vf/a3,
//   gamma = vf^2 / (2 a3) - v0^2 / (2 a1) - dp,
// whose root with derivative 2 alpha vc + beta = tc >= 0 is taken. At the minimum duration
// this is the time-optimal bang-(cruise)-bang profile; at longer T the cruise is lower (or
// the acceleration arcs shorter), as the rest-to-rest case lowers its cruise velocity.
//
// One side unbounded (a_max = inf or a_min = -inf; the velocity then steps that way, at once):
// everything above holds with 1/A = 0 (or 1/B = 0), so it is written with the inverse bounds
// iA = 1/A, iB = 1/B: T_v = (vf - v0) iA or (v0 - vf) iB, P(T) = (v0 iA + vf iB + T) / (iA + iB),
// D_hi = P^2 (iA + iB) / 2 - (v0^2 iA + vf^2 iB) / 2, T = (P - v0) iA + (P - vf) iB; an arc on
// the unbounded side takes no time (a velocity step, its acceleration reported infinite).

#include "steady/otg/feasible_durations.hpp"

namespace steady::otg::detail {

/// One second-order DOF in SI units, from the state where the bounds hold (after a brake).
struct SecondOrderCase {
  double v0, vf, dp;  // dp = pf - p (position interface)
  double v_max, v_min, a_max, a_min;
  bool position;
};

/// The three arcs of a step-2 profile: acceleration a1 for t1, the cruise at vc for tc
/// (acceleration 0), acceleration a3 for t3 (velocity interface: a1 for t1 alone). An
/// infinite a1 or a3 is a velocity step (t1 or t3 is 0).
struct SecondOrderArcs {
  double t1, a1, tc, vc, t3, a3;
};

/// Step 1: the feasible durations. false when there are none (no motion reaches the target).
bool second_order_feasible(const SecondOrderCase& c, FeasibleDurations& out) noexcept;

/// Step 2: the profile of exactly T (T at least the minimum, within the set's tolerance:
/// the cruise velocity is clamped to what T allows). false when T is too short.
bool second_order_profile(const SecondOrderCase& c, double T, SecondOrderArcs& out) noexcept;

}  // namespace steady::otg::detail
