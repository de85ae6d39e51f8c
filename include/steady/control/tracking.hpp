#pragma once
// One-cycle, jerk-limited motion steps that closed-loop submodules use to turn a desired
// acceleration or velocity into a consistent command (p, v, a): the jerk is constant over
// the cycle and clipped to ±j_max, the state is integrated exactly, so |Δa| <= j_max·dt and
// p, v are the integrals of a. Also the stopping distance used by predictive detectors.

#include "steady/control/limits.hpp"
#include "steady/otg/state.hpp"

namespace steady::control {

/// One cycle towards the desired acceleration a_des: a_des is clipped to [a_min, a_max] and
/// so that the velocity can still settle inside [v_min, v_max] (the lower bounds mirrored
/// when unset), then j = clip((a_des - a)/dt, ±j_max). The acceleration never moves further
/// outside [a_min, a_max] than it already is.
otg::State step_toward_acceleration(const otg::State& s, double a_des, const MotionLimits& limits,
                                    double dt) noexcept;

/// One cycle towards the desired velocity v_des (clipped to [v_min, v_max]): the acceleration that
/// reaches v_des with a = 0 as fast as the jerk allows, linear near the target (time
/// constant 10·dt) so that it settles without chatter.
otg::State step_toward_velocity(const otg::State& s, double v_des, const MotionLimits& limits,
                                double dt) noexcept;

/// Signed distance travelled by the time-optimal jerk-limited stop (to v = 0, a = 0) from
/// (v, a) with the deceleration bound a_max and j_max, up to the instant the velocity first
/// reaches zero: the farthest the DOF can get along its direction of motion. Constant cost
/// (at most four segments).
double stopping_distance(double v, double a, double a_max, double j_max) noexcept;
/// The same with asymmetric bounds: moving forward the stop decelerates with a_min (-a_max
/// when unset), moving back with a_max.
double stopping_distance(double v, double a, const MotionLimits& limits) noexcept;

}  // namespace steady::control
