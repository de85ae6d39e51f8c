// Jerk-limited one-cycle steps and the stopping distance.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "continuity.hpp"
#include "steady/control/tracking.hpp"
#include "steady/otg/generator.hpp"

namespace steady::control {
namespace {

constexpr double kDt = 0.001;
const MotionLimits kLimits{1.0, 10.0, 100.0};

TEST(StepTowardAcceleration, JerkLimitedAndConsistent) {
  otg::State s{};
  for (int i = 0; i < 50; ++i) {
    const otg::State next = step_toward_acceleration(s, 5.0, kLimits, kDt);
    EXPECT_EQ(testing::check_step(s, next, kLimits.j_max, kDt), "");
    s = next;
  }
  // 50 cycles at j_max = 100 reach 5 m/s² in 0.05 s exactly.
  EXPECT_NEAR(s.a, 5.0, 1e-12);
}

TEST(StepTowardAcceleration, VelocityLimitHoldsWithoutOvershoot) {
  otg::State s{};
  double v_peak = 0.0;
  for (int i = 0; i < 3000; ++i) {
    const otg::State next = step_toward_acceleration(s, 1e6, kLimits, kDt);
    ASSERT_EQ(testing::check_step(s, next, kLimits.j_max, kDt), "") << "cycle " << i;
    ASSERT_EQ(testing::check_limits(next, kLimits), "") << "cycle " << i;
    s = next;
    v_peak = std::max(v_peak, s.v);
  }
  EXPECT_LE(v_peak, kLimits.v_max * (1.0 + 1e-12));
  EXPECT_NEAR(s.v, kLimits.v_max, 1e-6);
  EXPECT_NEAR(s.a, 0.0, 1e-6);
}

TEST(StepTowardAcceleration, NonFiniteDesireIsIgnored) {
  const otg::State s{0.0, 0.2, 1.0};
  const otg::State next = step_toward_acceleration(s, std::nan(""), kLimits, kDt);
  EXPECT_EQ(testing::check_step(s, next, kLimits.j_max, kDt), "");
}

TEST(StepTowardVelocity, ReachesTargetFromRandomStates) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 500; ++trial) {
    otg::State s{0.0, u(rng) * kLimits.v_max, u(rng) * kLimits.a_max};
    const double target = u(rng) * kLimits.v_max;
    // Where the velocity goes at the least if a is released at full jerk: from a start
    // state heading out, a higher peak than v_max cannot be avoided.
    const double settle = std::abs(s.v + s.a * std::abs(s.a) / (2.0 * kLimits.j_max));
    const double v_bound = std::max(kLimits.v_max, settle) + 1e-9;
    for (int i = 0; i < 2000; ++i) {
      const otg::State next = step_toward_velocity(s, target, kLimits, kDt);
      ASSERT_EQ(testing::check_step(s, next, kLimits.j_max, kDt), "") << trial << " " << i;
      ASSERT_LE(std::abs(next.v), v_bound) << trial << " " << i;
      s = next;
    }
    EXPECT_NEAR(s.v, target, 1e-6) << trial;
    EXPECT_NEAR(s.a, 0.0, 1e-4) << trial;
  }
}

// No overshoot; the velocity may dip by less than j·dt² once, in the cycle where a crosses
// zero between two samples (the continuous velocity peaks at the target inside the cycle).
TEST(StepTowardVelocity, ApproachFromRestWithoutOvershoot) {
  otg::State s{};
  for (int i = 0; i < 2000; ++i) {
    const otg::State next = step_toward_velocity(s, 0.5, kLimits, kDt);
    ASSERT_GE(next.v, s.v - kLimits.j_max * kDt * kDt);
    ASSERT_LE(next.v, 0.5 + 1e-9);
    s = next;
  }
  EXPECT_NEAR(s.v, 0.5, 1e-9);
}

TEST(StoppingDistance, HandDerivedCases) {
  // v = 1, a = 0, a_max = 10, j = 100: a_p = sqrt(j·v) = 10, two ramps of 0.1 s:
  // 0.1 - 100·0.1³/6 = 0.083333 then 0.5·0.1 - 10·0.1²/2 + 100·0.1³/6 = 0.016667: 0.1 m.
  EXPECT_NEAR(stopping_distance(1.0, 0.0, 10.0, 100.0), 0.1, 1e-12);
  // v = 10: ramps of 0.1 s and 0.9 s at -10 m/s²; the profile is symmetric, so the mean
  // velocity is 5 m/s over 1.1 s: 5.5 m.
  EXPECT_NEAR(stopping_distance(10.0, 0.0, 10.0, 100.0), 5.5, 1e-12);
  EXPECT_NEAR(stopping_distance(-10.0, 0.0, 10.0, 100.0), -5.5, 1e-12);
  EXPECT_EQ(stopping_distance(0.0, 0.0, 10.0, 100.0), 0.0);
  // Already braking hard: v = 0.1, a = -10: releasing a at +j crosses v = 0 at
  // t = (10 - sqrt(80))/100 = 0.0105573; p = 0.1t - 5t² + (100/6)t³ = 5.1803e-4.
  const double t = (10.0 - std::sqrt(80.0)) / 100.0;
  EXPECT_NEAR(stopping_distance(0.1, -10.0, 10.0, 100.0),
              0.1 * t - 5.0 * t * t + 100.0 / 6.0 * t * t * t, 1e-15);
  // Symmetry.
  EXPECT_DOUBLE_EQ(stopping_distance(0.3, 2.0, 10.0, 100.0),
                   -stopping_distance(-0.3, -2.0, 10.0, 100.0));
}

// Cross-check against the OTG: the velocity interface to v = 0 is the time-optimal stop;
// the farthest position it passes is p + stopping_distance.
TEST(StoppingDistance, MatchesVelocityOtg) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  otg::Generator<1> generator{0.001};
  otg::InputParameters<1> in;
  otg::Trajectory<1> trajectory;
  in.interface[0] = otg::Interface::Velocity;
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double a_max = 1.0 + 20.0 * std::abs(u(rng));
    const double j_max = 10.0 + 1000.0 * std::abs(u(rng));
    const double v = 2.0 * u(rng);
    const double a = 1.5 * a_max * u(rng);  // also outside the limits
    in.current_velocity[0] = v;
    in.current_acceleration[0] = a;
    in.max_velocity[0] = 10.0;
    in.max_acceleration[0] = a_max;
    in.max_jerk[0] = j_max;
    if (otg::is_error(generator.calculate(in, trajectory))) continue;
    const otg::PositionExtrema e = trajectory.profile(0).position_extrema();
    // The first v = 0 is an extremum in the direction of motion.
    const double expected = (v > 0.0 || (v == 0.0 && a > 0.0)) ? e.p_max : e.p_min;
    const double scale = std::max(1.0, std::abs(expected));
    EXPECT_NEAR(stopping_distance(v, a, a_max, j_max), expected, 1e-9 * scale)
        << "v=" << v << " a=" << a << " a_max=" << a_max << " j_max=" << j_max;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "the OTG solved no case (not implemented yet?)";
}

// Asymmetric bounds (issue 14 item 8): the same cross-check with min_acceleration given.
// Moving forward the stop decelerates with a_min, moving back with a_max.
TEST(StoppingDistance, AsymmetricMatchesVelocityOtg) {
  std::mt19937_64 rng(14008);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  otg::Generator<1> generator{0.001};
  otg::InputParameters<1> in;
  otg::Trajectory<1> trajectory;
  in.interface[0] = otg::Interface::Velocity;
  in.min_acceleration = std::array<double, 1>{};
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    MotionLimits l{10.0, 1.0 + 20.0 * std::abs(u(rng)), 10.0 + 1000.0 * std::abs(u(rng))};
    l.a_min = -(1.0 + 20.0 * std::abs(u(rng)));
    const double v = 2.0 * u(rng);
    const double a = u(rng) > 0.0 ? l.a_max * std::abs(u(rng)) : *l.a_min * std::abs(u(rng));
    in.current_velocity[0] = v;
    in.current_acceleration[0] = a;
    in.max_velocity[0] = l.v_max;
    in.max_acceleration[0] = l.a_max;
    (*in.min_acceleration)[0] = *l.a_min;
    in.max_jerk[0] = l.j_max;
    ASSERT_FALSE(otg::is_error(generator.calculate(in, trajectory))) << generator.error().message;
    const otg::PositionExtrema e = trajectory.profile(0).position_extrema();
    const double expected = (v > 0.0 || (v == 0.0 && a > 0.0)) ? e.p_max : e.p_min;
    const double scale = std::max(1.0, std::abs(expected));
    EXPECT_NEAR(stopping_distance(v, a, l), expected, 1e-9 * scale)
        << "v=" << v << " a=" << a << " a_max=" << l.a_max << " a_min=" << *l.a_min
        << " j_max=" << l.j_max;
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

// The one-cycle steps keep to asymmetric bounds: from random states inside them, towards
// random desired values beyond them, v stays in [v_min, v_max] and a in [a_min, a_max], every
// step is jerk-limited, and the velocity settles at the clipped desire.
TEST(StepTowardVelocity, KeepsToAsymmetricBounds) {
  std::mt19937_64 rng(14009);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    MotionLimits l{0.2 + u(rng), 2.0 + 10.0 * u(rng), 100.0 + 400.0 * u(rng)};
    l.v_min = -(0.2 + u(rng));
    l.a_min = -(2.0 + 10.0 * u(rng));
    otg::State s{0.0, *l.v_min + (l.v_max - *l.v_min) * u(rng), 0.0};
    const double v_des = 4.0 * (u(rng) - 0.5);
    const bool by_acceleration = trial % 2 == 1;
    for (int i = 0; i < 4000; ++i) {
      const otg::State next = by_acceleration
                                  ? step_toward_acceleration(s, v_des > s.v ? 1e6 : -1e6, l, kDt)
                                  : step_toward_velocity(s, v_des, l, kDt);
      ASSERT_EQ(testing::check_step(s, next, l.j_max, kDt), "") << "trial " << trial;
      ASSERT_LE(next.v, l.v_max * (1.0 + 1e-9)) << "trial " << trial << " cycle " << i;
      ASSERT_GE(next.v, *l.v_min * (1.0 + 1e-9)) << "trial " << trial << " cycle " << i;
      ASSERT_LE(next.a, l.a_max * (1.0 + 1e-9)) << "trial " << trial << " cycle " << i;
      ASSERT_GE(next.a, *l.a_min * (1.0 + 1e-9)) << "trial " << trial << " cycle " << i;
      s = next;
    }
    if (!by_acceleration) {
      EXPECT_NEAR(s.v, std::clamp(v_des, *l.v_min, l.v_max), 1e-6) << "trial " << trial;
      EXPECT_NEAR(s.a, 0.0, 1e-6) << "trial " << trial;
    }
  }
}

}  // namespace
}  // namespace steady::control
