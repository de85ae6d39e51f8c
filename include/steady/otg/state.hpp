#pragma once
// Kinematic state of one DOF and the piecewise-constant-jerk segment.

namespace steady::otg {

/// Position, velocity, acceleration of one DOF (SI units of that DOF).
struct State {
  double p{0.0};
  double v{0.0};
  double a{0.0};
};

/// One piece of a profile: constant jerk for a duration. A plain aggregate: Segment{} is
/// zero, a default-initialized Segment is left unset (the solvers' scratch lists are not
/// cleared on every use).
struct Segment {
  double duration;
  double jerk;
};

/// Exact integration of constant jerk j over time t from (p, v, a).
constexpr State integrate(const State& s, double j, double t) noexcept {
  return {s.p + t * (s.v + t * (s.a / 2.0 + t * j / 6.0)), s.v + t * (s.a + t * j / 2.0),
          s.a + t * j};
}

}  // namespace steady::otg
