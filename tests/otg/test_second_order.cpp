// Unbounded jerk (second_order.hpp): unit cases with the expected numbers derived beside them,
// and a seeded property family. Property count: STEADY_PROPERTY_COUNT (the total of the
// property suite; this family takes 1/100 of it, at least 2000), seed STEADY_PROPERTY_SEED;
// a failure prints its seed, index and the problem as a batch-format JSON line.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "steady/otg/generator.hpp"
#include "stepped_check.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr double kInf = HUGE_VAL;

DofProblem second_order(State current, State target, double v_max, double a_max) {
  return make_dof(current, target, v_max, a_max, kInf);
}

TEST(SecondOrder, RestToRestTriangle) {
  // dp = 1, a = 1, v_max = 10: peak v = sqrt(dp A B / ((A + B) / 2)) = 1 < v_max, T = 1 + 1.
  const DofProblem d = second_order({0, 0, 0}, {1, 0, 0}, 10, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-14));
  // At 0.5 s: a = 1 from the start, v = 0.5, p = 0.125; at 1.5 s: a = -1, v = 0.5, p = 0.875.
  EXPECT_TRUE(state_is(p, 0, 0.0, 0.0, 0.0, 1.0));
  EXPECT_TRUE(state_is(p, 0, 0.5, 0.125, 0.5, 1.0));
  EXPECT_TRUE(state_is(p, 0, 1.5, 0.875, 0.5, -1.0));
  // After the end: the free step to the target acceleration, then at rest.
  EXPECT_TRUE(state_is(p, 0, 3.0, 1.0, 0.0, 0.0));
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 2.0).ok);
}

TEST(SecondOrder, RestToRestTrapezoid) {
  // dp = 10, a = 1, v_max = 2: ramps of 2 s and 2 m each, the cruise 6 m at 2 m/s: T = 7.
  const DofProblem d = second_order({0, 0, 0}, {10, 0, 0}, 2, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 7.0, 1e-14));
  EXPECT_TRUE(state_is(p, 0, 3.5, 5.0, 2.0, 0.0));
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 7.0).ok);
}

TEST(SecondOrder, AsymmetricAcceleration) {
  // dp = 3, a_max = 2, a_min = -1: peak^2 = dp 2 A B / (A + B) = 3 * 4 / 3 = 4, peak 2:
  // T = 2 / 2 + 2 / 1 = 3.
  DofProblem d = second_order({0, 0, 0}, {3, 0, 0}, 10, 2);
  d.limits.a_min = -1;
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-14));
  EXPECT_TRUE(state_is(p, 0, 1.0, 1.0, 2.0, 2.0));  // end of the rise: p = A t^2 / 2 = 1
}

TEST(SecondOrder, SynchronizedWithALowerCruise) {
  // DOF 0 alone takes 2 s (dp = 1, a = 1); DOF 1 takes 7 s (the trapezoid above). At T = 7,
  // rest to rest with a = 1 and a cruise at vc: dp = vc (T - vc), so
  // vc = (7 - sqrt(49 - 4)) / 2 = 0.14589803375031546.
  const DofProblem dofs[] = {second_order({0, 0, 0}, {1, 0, 0}, 10, 1),
                             second_order({0, 0, 0}, {10, 0, 0}, 2, 1)};
  const Plan p = plan(dofs);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 7.0, 1e-14));
  const double vc = (7.0 - std::sqrt(45.0)) / 2.0;
  EXPECT_TRUE(near_rel(p.at(0, 3.5).v, vc, 1e-12));
  EXPECT_EQ(p.at(0, 3.5).a, 0.0);
  for (int k = 0; k < 2; ++k) EXPECT_TRUE(check_stepped(dofs[k], p.profiles[k], 7.0).ok);
}

TEST(SecondOrder, BlockedIntervalAndJerkLimitedPartner) {
  // v0 = vf = 5, dp = 24, a = 1, |v| <= 10. Trough velocity 5 - T/2, peak 5 + T/2:
  //   D_hi = (5 + T/2)^2 - 25 >= 24  <=>  T >= 4,
  //   D_lo = 25 - (5 - T/2)^2 <= 24  <=>  T <= 8 or T >= 12:
  // feasible [4, 8] u [12, inf) (to take longer than 8 s it must turn back below zero).
  const DofProblem d = second_order({0, 5, 0}, {24, 5, 0}, 10, 1);
  FeasibleDurations set;
  ErrorInfo e;
  ASSERT_EQ(feasible_durations(d, set, e), Result::Working) << e.message;
  ASSERT_EQ(set.size(), 2u);
  EXPECT_TRUE(near_rel(set[0].lo, 4.0, 1e-14));
  EXPECT_TRUE(near_rel(set[0].hi, 8.0, 1e-14));
  EXPECT_TRUE(near_rel(set[1].lo, 12.0, 1e-14));
  EXPECT_TRUE(std::isinf(set[1].hi));
  // With a jerk-limited DOF whose minimum is 10 (and every longer duration): T = 12.
  const DofProblem pair[] = {d, dof_with_minimum(10.0)};
  const Plan p = plan(pair);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 12.0, 1e-12));
  EXPECT_TRUE(check_stepped(pair[0], p.profiles[0], p.duration()).ok);
  EXPECT_TRUE(check_stepped(pair[1], p.profiles[1], p.duration()).ok);
}

TEST(SecondOrder, VelocityInterface) {
  // 0 -> 3 m/s at a_max = 2: 1.5 s. Synchronized to a DOF of minimum 3 s: a = 3 / 3 = 1.
  DofProblem d = second_order({0, 0, 0}, {0, 3, 0}, 10, 2);
  d.interface = Interface::Velocity;
  EXPECT_TRUE(near_rel(plan(d).duration(), 1.5, 1e-14));
  const DofProblem pair[] = {d, dof_with_minimum(3.0)};
  const Plan p = plan(pair);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(p.at(0, 1.0).a, 1.0, 1e-12));
}

TEST(SecondOrder, BrakeFromAboveTheVelocityBound) {
  // v0 = 5 > v_max = 2, a = 1: brake at a = -1 for 3 s (10.5 m), then 2 m/s to rest in 2 s
  // and 2 m: to dp = 12.5 at rest the whole motion is a = -1 for 5 s.
  const DofProblem d = second_order({0, 5, 0}, {12.5, 0, 0}, 2, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 5.0, 1e-13));
  EXPECT_EQ(p.profiles[0].brake_size(), 1u);
  EXPECT_TRUE(state_is(p, 0, 3.0, 10.5, 2.0, -1.0));
  EXPECT_TRUE(state_is(p, 0, 5.0, 12.5, 0.0, -1.0));
}

TEST(SecondOrder, OneSidedUnboundedAcceleration) {
  // a_max = 1, a_min = -inf, rest to rest: up at 1 to a peak P, then a velocity step down to 0
  // at the end: the area P^2 / 2 = dp = 2 gives P = 2 and T = 2.
  DofProblem d = second_order({0, 0, 0}, {2, 0, 0}, 10, 1);
  d.limits.a_min = -kInf;
  Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-14));
  EXPECT_TRUE(state_is(p, 0, 1.0, 0.5, 1.0, 1.0));
  EXPECT_TRUE(state_is(p, 0, 3.0, 2.0, 0.0, 0.0));  // after the end: stepped to rest
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 2.0).ok);
  // Backwards, dp = -2: the step down comes first (to -2 m/s), then up at 1 for 2 s: the area
  // -2 * 2 / 2 = -2, T = 2; the first segment carries the velocity step.
  d.target.p = -2.0;
  p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-14));
  EXPECT_TRUE(state_is(p, 0, 0.0, 0.0, -2.0, 1.0));
  ASSERT_NE(p.profiles[0].step_at(0), nullptr);
  EXPECT_TRUE(p.profiles[0].step_at(0)->sets_v);
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 2.0).ok);
  // A bounded jerk with an unbounded acceleration is refused, naming the DOF.
  d.limits.j_max = 1.0;
  const Plan q = plan(d);
  EXPECT_EQ(q.result, Result::ErrorNonFinite);
  EXPECT_NE(std::string(q.error.message).find("DOF 0"), std::string::npos) << q.error.message;
}

// ---------------------------------------------------------------------------------------
// Property family.

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  return s ? std::strtoull(s, nullptr, 10) : fallback;
}

double rest_to_rest_time(double dp, const Limits& l) {
  // Closed form: peak^2 = |dp| 2 A B / (A + B) with (A, B) the bounds in dp's direction;
  // above the velocity bound V the peak is V and the rest of |dp| cruises at V.
  const double A = dp >= 0 ? l.a_max : -l.a_min, B = dp >= 0 ? -l.a_min : l.a_max;
  const double V = dp >= 0 ? l.v_max : -l.v_min, x = std::abs(dp);
  const double peak = std::sqrt(x * 2 * A * B / (A + B));
  if (peak <= V) return peak / A + peak / B;
  return V / A + V / B + (x - V * V / (2 * A) - V * V / (2 * B)) / V;
}

TEST(SecondOrder, Property) {
  const std::uint64_t count =
      std::max<std::uint64_t>(2000, env_u64("STEADY_PROPERTY_COUNT", 0) / 100);
  const std::uint64_t seed = 0x5EC0 + env_u64("STEADY_PROPERTY_SEED", 0);
  int failures = 0, blocked = 0, mixed = 0, one_sided = 0;
  for (std::uint64_t i = 0; i < count && failures < 5; ++i) {
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + i);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); };
    auto normal = [&](double s) { return std::normal_distribution<>(0.0, s)(rng); };
    const int n = 1 + static_cast<int>(rng() % 3);
    std::vector<DofProblem> dofs(n);
    std::vector<int> kind(n);  // 0: second-order position, 1: second-order velocity, 2: jerk
    for (int k = 0; k < n; ++k) {
      const double r = u(0, 1);
      kind[k] = n > 1 && r < 0.2 ? 2 : r < 0.35 ? 1 : 0;
      const double scale = u(0, 1) < 0.1 ? std::pow(10.0, u(-3, 4)) : 1.0;  // magnitudes
      Limits l;
      l.v_max = u(0.1, 16);
      l.v_min = u(0, 1) < 0.5 ? -l.v_max : -u(0.1, 16);
      l.a_max = u(0.1, 16);
      l.a_min = u(0, 1) < 0.5 ? -l.a_max : -u(0.1, 16);
      l.j_max = kind[k] == 2 ? u(0.1, 16) : kInf;
      l = {l.v_max * scale, l.v_min * scale, l.a_max * scale, l.a_min * scale, l.j_max * scale};
      if (kind[k] != 2 && u(0, 1) < 0.1) {
        (u(0, 1) < 0.5 ? l.a_max : l.a_min) *= kInf;  // one side unbounded: velocity steps
        kind[k] += 3;  // 3, 4: checked by check_stepped only (the envelopes need finite bounds)
        ++one_sided;
      }
      DofProblem& d = dofs[k];
      d.limits = l;
      d.interface = kind[k] % 3 == 1 ? Interface::Velocity : Interface::Position;
      // With unbounded jerk the current acceleration is no state (any value, stepped away at
      // once) and the target's is free at the end (any value inside the bounds).
      const double a0 = kind[k] != 2 && u(0, 1) < 0.3 ? normal(5) : 0.0;
      const double af = kind[k] != 2 && u(0, 1) < 0.3
                            ? u(std::max(l.a_min, -16.0 * scale), std::min(l.a_max, 16.0 * scale))
                            : 0.0;
      d.current = {normal(4), u(0, 1) < 0.8 ? u(l.v_min, l.v_max) : 0.0, a0};
      d.target = {normal(4), u(0, 1) < 0.7 ? u(l.v_min, l.v_max) : 0.0, af};
      if (kind[k] == 2) d.current.v = d.target.v = 0.0;  // a reachable jerk-limited target
      if (kind[k] % 3 == 0 && u(0, 1) < 0.05) d.current.v = l.v_max * u(1.1, 3);  // a brake
      mixed += kind[k] == 2;
    }
    const Plan p = plan(dofs);
    std::string why;
    const double T = p.duration();
    if (is_error(p.result)) {
      why = std::string("error: ") + p.error.message;
    } else {
      for (int k = 0; k < n && why.empty(); ++k) {
        const SteppedReport r = check_stepped(dofs[k], p.profiles[k], T);
        if (!r.ok) why = "DOF " + std::to_string(k) + ": " + r.why;
        const bool braked = dofs[k].current.v > dofs[k].limits.v_max;
        if (kind[k] == 0 && !braked && !reachable_by_envelopes(dofs[k], T, 1e-9)) {
          why = "DOF " + std::to_string(k) + ": the envelopes say T is not reachable";
        }
      }
      // Optimality: a little below T some DOF certainly cannot arrive (T is the smallest
      // duration every DOF reaches, so the edge of some DOF's set).
      const double t_below = T * (1.0 - 1e-6) - 1e-9;
      bool some_cannot = !(t_below > 0.0);
      for (int k = 0; k < n && !some_cannot; ++k) {
        const DofProblem& d = dofs[k];
        if (d.current.v > d.limits.v_max || kind[k] >= 3) {
          some_cannot = true;  // the brake's or a one-sided DOF: not checked independently
        } else if (kind[k] == 0) {
          some_cannot = !reachable_by_envelopes(d, t_below, 1e-9);
        } else if (kind[k] == 1) {
          const double dv = d.target.v - d.current.v;
          some_cannot = t_below < (dv >= 0 ? dv / d.limits.a_max : dv / d.limits.a_min);
        } else {
          some_cannot = probe(d, t_below) > t_below * (1.0 + 1e-9);
        }
      }
      if (why.empty() && !some_cannot) why = "every DOF reaches a shorter duration";
      if (why.empty() && n == 1 && kind[0] == 0 && dofs[0].current.v == 0.0 &&
          dofs[0].target.v == 0.0 &&
          !close_rel(T, rest_to_rest_time(dofs[0].target.p - dofs[0].current.p, dofs[0].limits),
                     1e-12)) {
        why = "not the rest-to-rest closed form";
      }
      if (n == 1 && kind[0] == 0) {
        FeasibleDurations set;
        ErrorInfo e;
        if (!is_error(feasible_durations(dofs[0], set, e)) && set.size() > 1) ++blocked;
      }
    }
    if (!why.empty()) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << why << "\n"
                    << to_json_line("order2-prop-" + std::to_string(i), dofs,
                                    Synchronization::Time);
    }
  }
  // The family reaches what it is meant to: blocked intervals, jerk-limited partners.
  EXPECT_GT(blocked, 0);
  EXPECT_GT(mixed, 0);
  EXPECT_GT(one_sided, 0);
}

TEST(SecondOrder, OnLineReplanningEveryCycle) {
  // The generator re-planned every cycle from its own output (nudged by an ulp), for seeded
  // acceleration-limited DOFs with a velocity DOF and a jerk-limited one: it finishes within a
  // cycle of the first plan's duration, at the target, and each cycle's velocity change stays
  // within the acceleration bound times the cycle.
  std::mt19937_64 rng(0x0E11 + env_u64("STEADY_PROPERTY_SEED", 0));
  auto u = [&](double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); };
  for (int c = 0; c < 20; ++c) {
    Generator<3> g{0.001};
    InputParameters<3> in;
    in.min_velocity = in.max_velocity;
    in.min_acceleration = in.max_acceleration;
    for (std::size_t k = 0; k < 3; ++k) {
      const DofProblem d =
          make_dof({u(-2, 2), u(-0.5, 0.5), 0}, {u(-2, 2), k == 1 ? u(-1, 1) : 0.0, 0}, u(1, 3),
                   u(1, 3), k == 2 ? u(1, 3) : kInf);
      set_dof(in, k, d);
      (*in.min_acceleration)[k] = -u(1, 3);
    }
    in.interface[1] = Interface::Velocity;
    OutputParameters<3> out;
    Result r = g.update(in, out);
    ASSERT_FALSE(is_error(r)) << g.error().message;
    const double T = out.trajectory.duration();
    int cycles = 1;
    double v_prev = out.new_velocity[0];
    for (; r == Result::Working && cycles < 100000; ++cycles) {
      out.pass_to_input(in);
      in.current_position[0] = std::nextafter(in.current_position[0], 1e9);
      r = g.update(in, out);
      ASSERT_FALSE(is_error(r)) << "case " << c << " cycle " << cycles << ": " << g.error().message;
      const double dv = out.new_velocity[0] - v_prev;
      EXPECT_LE(dv, in.max_acceleration[0] * g.cycle_time() * (1 + 1e-9) + 1e-12) << c;
      EXPECT_GE(dv, (*in.min_acceleration)[0] * g.cycle_time() * (1 + 1e-9) - 1e-12) << c;
      v_prev = out.new_velocity[0];
    }
    EXPECT_EQ(r, Result::Finished);
    EXPECT_NEAR(cycles * g.cycle_time(), T, 2 * g.cycle_time()) << "case " << c;
    EXPECT_NEAR(out.new_position[0], in.target_position[0], 1e-8);
    EXPECT_NEAR(out.new_velocity[0], in.target_velocity[0], 1e-8);
    EXPECT_NEAR(out.new_velocity[1], in.target_velocity[1], 1e-8);
    EXPECT_NEAR(out.new_position[2], in.target_position[2], 1e-8);
  }
}

}  // namespace
}  // namespace steady::otg::testing
