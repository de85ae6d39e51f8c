#include "steady/control/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steady::control {
namespace {

// The largest acceleration a' at the end of this cycle (jerk constant over the cycle, so
// v' = v + dt·(a + a')/2) that keeps the velocity at or below v_hi, now and while braking
// at full jerk J afterwards.
//   a' >= 0: v rises through the cycle; braking afterwards adds a'²/(2J), so
//            v' + a'²/(2J) <= v_hi. With c = v + a·dt/2 - v_hi this is
//            a'²/(2J) + a'·dt/2 + c <= 0  ->  a' <= J·(-dt/2 + sqrt(dt²/4 - 2c/J)),
//            possible when c <= 0.
//   a' <  0: v ends lower, v' <= v_hi: a' <= 2·(v_hi - v)/dt - a; and when a > 0 the
//            velocity peaks inside the cycle at v + a²/(2|j|), |j| = (a - a')/dt, so
//            a' <= a - a²·dt/(2·(v_hi - v)).
// A state on the a' >= 0 boundary stays on it under jerk -J (v + a²/(2J) is constant),
// so the bound is always reachable once reached.
double envelope_upper(double v, double a, double v_hi, double j, double dt) noexcept {
  const double c = v + a * dt / 2.0 - v_hi;
  if (c <= 0.0) return j * (-dt / 2.0 + std::sqrt(dt * dt / 4.0 - 2.0 * c / j));
  const double room = v_hi - v;
  double bound = 2.0 * room / dt - a;
  if (a > 0.0) bound = room > 0.0 ? std::min(bound, a - a * a * dt / (2.0 * room)) : -a;
  return bound;
}

// Mirror image for the lower bound v_lo.
double envelope_lower(double v, double a, double v_lo, double j, double dt) noexcept {
  return -envelope_upper(-v, -a, -v_lo, j, dt);
}

// One cycle with the jerk that moves a towards a_target, clipped to ±j_max.
otg::State step_with_target(const otg::State& s, double a_target, double j_max,
                            double dt) noexcept {
  const double j = std::clamp((a_target - s.a) / dt, -j_max, j_max);
  return otg::integrate(s, j, dt);
}

// First t in (0, t_end] with v + a t + j t²/2 = 0, or a negative number when none.
double first_velocity_zero(double v, double a, double j, double t_end) noexcept {
  double best = -1.0;
  const auto consider = [&](double t) {
    if (t > 0.0 && t <= t_end && (best < 0.0 || t < best)) best = t;
  };
  if (j == 0.0) {
    if (a != 0.0) consider(-v / a);
    return best;
  }
  const double disc = a * a - 2.0 * j * v;
  if (disc < 0.0) return best;
  const double root = std::sqrt(disc);
  // Numerically stable pair of roots of (j/2) t² + a t + v.
  const double q = -(a + std::copysign(root, a));
  if (q != 0.0) {
    consider(q / j);
    consider(2.0 * v / q);
  }
  return best;
}

// The acceleration target within [lo, hi] (the velocity envelope and the acceleration
// bounds), or, when both bounds are violated at once, halfway between them; never further
// outside [a_min, a_max] than the current acceleration already is, so that the command
// keeps to the acceleration bounds the guard checks (reachable.hpp).
double acceleration_target(const otg::State& s, double a_des, double lo, double hi,
                           const MotionLimits& limits) noexcept {
  if (lo > hi) lo = hi = (lo + hi) / 2.0;
  const double target = std::clamp(a_des, lo, hi);
  return std::clamp(target, std::min(limits.a_lower(), s.a), std::max(limits.a_max, s.a));
}

}  // namespace

otg::State step_toward_acceleration(const otg::State& s, double a_des, const MotionLimits& limits,
                                    double dt) noexcept {
  const double j = limits.j_max;
  const double hi = std::min(limits.a_max, envelope_upper(s.v, s.a, limits.v_max, j, dt));
  const double lo = std::max(limits.a_lower(), envelope_lower(s.v, s.a, limits.v_lower(), j, dt));
  if (!std::isfinite(a_des)) a_des = 0.0;
  return step_with_target(s, acceleration_target(s, a_des, lo, hi, limits), j, dt);
}

otg::State step_toward_velocity(const otg::State& s, double v_des, const MotionLimits& limits,
                                double dt) noexcept {
  const double j = limits.j_max;
  if (!std::isfinite(v_des)) v_des = 0.0;
  v_des = std::clamp(v_des, limits.v_lower(), limits.v_max);
  // Linear near the target so that it settles; the envelope below makes the approach as
  // fast as the jerk allows far from it.
  const double tau = 10.0 * dt;
  const double a_des = std::clamp((v_des - s.v) / tau, limits.a_lower(), limits.a_max);
  const bool rising = v_des >= s.v;
  const double v_hi = rising ? v_des : limits.v_max;
  const double v_lo = rising ? limits.v_lower() : v_des;
  const double hi = std::min(limits.a_max, envelope_upper(s.v, s.a, v_hi, j, dt));
  const double lo = std::max(limits.a_lower(), envelope_lower(s.v, s.a, v_lo, j, dt));
  return step_with_target(s, acceleration_target(s, a_des, lo, hi, limits), j, dt);
}

double stopping_distance(double v, double a, const MotionLimits& limits) noexcept {
  // Moving forward (v > 0, or at rest with a > 0) the stop decelerates with a_min; moving
  // back (v < 0, or at rest with a < 0) with a_max.
  const bool back = v < 0.0 || (v == 0.0 && a < 0.0);
  return back ? -stopping_distance(-v, -a, limits.a_max, limits.j_max)
              : stopping_distance(v, a, -limits.a_lower(), limits.j_max);
}

double stopping_distance(double v, double a, double a_max, double j_max) noexcept {
  if (v < 0.0 || (v == 0.0 && a < 0.0)) return -stopping_distance(-v, -a, a_max, j_max);
  const double j = j_max;
  otg::State s{0.0, v, a};
  // A deceleration beyond the limit first comes back to -a_max at +J; the velocity may
  // reach zero on the way.
  if (s.a < -a_max) {
    const double t = (-a_max - s.a) / j;
    const double t_zero = first_velocity_zero(s.v, s.a, j, t);
    if (t_zero >= 0.0) return otg::integrate(s, j, t_zero).p;
    s = otg::integrate(s, j, t);
  }
  // Already decelerating enough: releasing the acceleration at +J ends at or past v = 0.
  if (s.a < 0.0 && s.v <= s.a * s.a / (2.0 * j)) {
    const double t = -s.a / j;
    const double t_zero = first_velocity_zero(s.v, s.a, j, t);
    return otg::integrate(s, j, t_zero >= 0.0 ? t_zero : t).p;
  }
  // Otherwise down to the peak deceleration a_p at -J, hold, release at +J; the velocity
  // stays positive until it is zero at the end. Without a hold v + a²/(2J) - a_p²/J = 0.
  const double a_p = std::min(std::sqrt(std::max(0.0, j * s.v + s.a * s.a / 2.0)), a_max);
  const double t_hold =
      a_p > 0.0 ? std::max(0.0, (s.v + s.a * s.a / (2.0 * j) - a_p * a_p / j) / a_p) : 0.0;
  s = otg::integrate(s, -j, (s.a + a_p) / j);
  s = otg::integrate(s, 0.0, t_hold);
  return otg::integrate(s, j, a_p / j).p;
}

}  // namespace steady::control
