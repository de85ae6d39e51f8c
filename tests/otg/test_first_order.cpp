// Unbounded jerk and acceleration (first_order.hpp): unit cases with the expected numbers
// derived beside them, and a seeded property family with the exact optimum
// T = max over DOFs of |dp| / (the velocity bound in dp's direction). Count and seed as in
// test_second_order.cpp (STEADY_PROPERTY_COUNT / 100, at least 2000; STEADY_PROPERTY_SEED).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "stepped_check.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr double kInf = HUGE_VAL;

DofProblem first_order(State current, State target, double v_max) {
  return make_dof(current, target, v_max, kInf, kInf);
}

TEST(FirstOrder, VelocityStepsAndAFreeStepAtTheEnd) {
  // dp = 6 at v_max = 2: T = 3 at 2 m/s (a step from v0 = -1), then the step to vf = 0.5.
  const DofProblem d = first_order({0, -1, 0}, {6, 0.5, 0}, 2);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-15));
  EXPECT_TRUE(state_is(p, 0, 0.0, 0.0, 2.0, 0.0));
  EXPECT_TRUE(state_is(p, 0, 1.5, 3.0, 2.0, 0.0));
  EXPECT_TRUE(state_is(p, 0, 4.0, 6.0 + 0.5, 0.5, 0.0));  // after the end at vf
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 3.0).ok);
}

TEST(FirstOrder, AsymmetricBoundsAndSynchronization) {
  // DOF 0: dp = -4 with v_min = -1: 4 s. DOF 1: dp = 3 with v_max = 3: 1 s alone, at 4 s it
  // moves at 3 / 4 = 0.75 m/s.
  DofProblem a = first_order({0, 0, 0}, {-4, 0, 0}, 5);
  a.limits.v_min = -1;
  const DofProblem dofs[] = {a, first_order({1, 0, 0}, {4, 0, 0}, 3)};
  const Plan p = plan(dofs);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, 1e-15));
  EXPECT_TRUE(near_rel(p.at(1, 2.0).v, 0.75, 1e-15));
  EXPECT_TRUE(near_rel(p.at(1, 2.0).p, 2.5, 1e-15));
}

TEST(FirstOrder, VelocityInterfaceTakesNoTime) {
  DofProblem d = first_order({0, 1, 0}, {0, -3, 0}, 5);
  d.interface = Interface::Velocity;
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_TRUE(state_is(p, 0, 1.0, -3.0, -3.0, 0.0));
}

TEST(FirstOrder, ZeroBoundInTheDirectionOfTheTarget) {
  // v_max = 0, v_min = -1: a target ahead cannot be reached; the error names the DOF.
  DofProblem d = first_order({0, 0, 0}, {1, 0, 0}, 0);
  d.limits.v_min = -1;
  const Plan p = plan(d);
  EXPECT_EQ(p.result, Result::ErrorTargetUnreachable);
  EXPECT_NE(std::string(p.error.message).find("DOF 0"), std::string::npos) << p.error.message;
}

std::uint64_t env_u64(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  return s ? std::strtoull(s, nullptr, 10) : fallback;
}

TEST(FirstOrder, Property) {
  const std::uint64_t count =
      std::max<std::uint64_t>(2000, env_u64("STEADY_PROPERTY_COUNT", 0) / 100);
  const std::uint64_t seed = 0xF1A5 + env_u64("STEADY_PROPERTY_SEED", 0);
  int failures = 0, mixed = 0;
  for (std::uint64_t i = 0; i < count && failures < 5; ++i) {
    std::mt19937_64 rng(seed * 0x9E3779B97F4A7C15ull + i);
    auto u = [&](double lo, double hi) { return std::uniform_real_distribution<>(lo, hi)(rng); };
    auto normal = [&](double s) { return std::normal_distribution<>(0.0, s)(rng); };
    const int n = 1 + static_cast<int>(rng() % 3);
    std::vector<DofProblem> dofs(n);
    double expected = 0.0;  // the exact optimum
    bool jerk = false;
    for (int k = 0; k < n; ++k) {
      DofProblem& d = dofs[k];
      const double v_max = u(0.1, 16), v_min = u(0, 1) < 0.5 ? -v_max : -u(0.1, 16);
      if (n > 1 && k == n - 1 && u(0, 1) < 0.25) {
        // A jerk-limited partner at rest to rest: every duration from its minimum on.
        d = make_dof({normal(4), 0, 0}, {normal(4), 0, 0}, v_max, u(0.1, 16), u(0.1, 16));
        expected = std::max(expected, minimum_duration(d));
        jerk = true;
        continue;
      }
      d = first_order({normal(4), normal(2), 0}, {normal(4), u(v_min, v_max), 0}, v_max);
      d.limits.v_min = v_min;
      if (u(0, 1) < 0.05) d.target.p = d.current.p;
      const double dp = d.target.p - d.current.p;
      expected = std::max(expected, dp >= 0 ? dp / v_max : dp / v_min);
    }
    mixed += jerk;
    const Plan p = plan(dofs);
    std::string why;
    if (is_error(p.result)) {
      why = std::string("error: ") + p.error.message;
    } else {
      if (!close_rel(p.duration(), expected, 1e-12)) {
        why = "duration " + std::to_string(p.duration()) + ", optimum " + std::to_string(expected);
      }
      for (int k = 0; k < n && why.empty(); ++k) {
        const SteppedReport r = check_stepped(dofs[k], p.profiles[k], p.duration());
        if (!r.ok) why = "DOF " + std::to_string(k) + ": " + r.why;
      }
    }
    if (!why.empty()) {
      ++failures;
      ADD_FAILURE() << "seed " << seed << " case " << i << ": " << why << "\n"
                    << to_json_line("order1-prop-" + std::to_string(i), dofs,
                                    Synchronization::Time);
    }
  }
  EXPECT_GT(mixed, 0);
}

}  // namespace
}  // namespace steady::otg::testing
