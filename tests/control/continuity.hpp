#pragma once
// Physical checks on a command stream, shared by the tests: continuity at every cycle
// (|Δa| <= j_max·dt, and p, v consistent with integrating a) and the limits.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "steady/control/limits.hpp"
#include "steady/otg/state.hpp"

namespace steady::control::testing {

/// Checks one DOF over one cycle. Empty when fine, else what is wrong.
///   |a1 - a0| <= j·dt;
///   v1 - v0 = ∫a: for a piecewise-linear a with |slope| <= j, the trapezoid rule
///     dt·(a0 + a1)/2 misses by at most j·dt²/4 (a tent of height j·dt/2);
///   p1 - p0 = ∫v: with constant jerk exactly v0·dt + dt²·(2·a0 + a1)/6; with jerk changing
///     within the cycle off by at most j·dt³/3 (a generous bound of the same tent).
inline std::string check_step(const otg::State& s0, const otg::State& s1, double j_max, double dt) {
  const double rel = 1e-9;
  const auto tol = [&](double scale) { return rel * (1.0 + std::abs(scale)); };
  char buf[256];
  if (!std::isfinite(s1.p) || !std::isfinite(s1.v) || !std::isfinite(s1.a)) {
    std::snprintf(buf, sizeof buf, "not finite: p=%g v=%g a=%g", s1.p, s1.v, s1.a);
    return buf;
  }
  const double da = std::abs(s1.a - s0.a);
  if (da > j_max * dt * (1.0 + rel) + tol(s0.a) * 1e-3) {
    std::snprintf(buf, sizeof buf, "|Δa| = %.9g > j_max·dt = %.9g", da, j_max * dt);
    return buf;
  }
  const double dv = std::abs(s1.v - s0.v - dt * (s0.a + s1.a) / 2.0);
  if (dv > j_max * dt * dt / 4.0 * (1.0 + rel) + tol(s0.v) * 1e-3) {
    std::snprintf(buf, sizeof buf, "v inconsistent with a: off by %.9g (bound %.9g)", dv,
                  j_max * dt * dt / 4.0);
    return buf;
  }
  const double dp = std::abs(s1.p - s0.p - s0.v * dt - dt * dt * (2.0 * s0.a + s1.a) / 6.0);
  if (dp > j_max * dt * dt * dt / 3.0 * (1.0 + rel) + tol(s0.p) * 1e-3) {
    std::snprintf(buf, sizeof buf, "p inconsistent with v, a: off by %.9g (bound %.9g)", dp,
                  j_max * dt * dt * dt / 3.0);
    return buf;
  }
  return {};
}

/// |v| <= v_max and |a| <= a_max (relative tolerance 1e-9). Empty when fine.
inline std::string check_limits(const otg::State& s, const MotionLimits& l) {
  char buf[160];
  if (s.v > l.v_max * (1.0 + 1e-9) + 1e-12) {
    std::snprintf(buf, sizeof buf, "v = %.12g > v_max = %.12g", s.v, l.v_max);
    return buf;
  }
  if (s.v < l.v_lower() * (1.0 + 1e-9) - 1e-12) {
    std::snprintf(buf, sizeof buf, "v = %.12g < v_min = %.12g", s.v, l.v_lower());
    return buf;
  }
  if (s.a > l.a_max * (1.0 + 1e-9) + 1e-12) {
    std::snprintf(buf, sizeof buf, "a = %.12g > a_max = %.12g", s.a, l.a_max);
    return buf;
  }
  if (s.a < l.a_lower() * (1.0 + 1e-9) - 1e-12) {
    std::snprintf(buf, sizeof buf, "a = %.12g < a_min = %.12g", s.a, l.a_lower());
    return buf;
  }
  return {};
}

}  // namespace steady::control::testing
