// Zero limits (zero_limits.hpp): a DOF planned on the one motion its zero limit leaves, and
// the errors that say which DOF and why. Expected numbers derived beside each case.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "stepped_check.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

::testing::AssertionResult says(const Plan& p, Result code, int dof, const char* word) {
  const std::string m = p.error.message;
  if (p.result != code) return ::testing::AssertionFailure() << to_string(p.result) << ": " << m;
  if (m.find("DOF " + std::to_string(dof)) == std::string::npos ||
      m.find(word) == std::string::npos) {
    return ::testing::AssertionFailure() << "message: " << m;
  }
  return ::testing::AssertionSuccess();
}

TEST(ZeroLimits, ZeroJerkConstantAcceleration) {
  // j_max = 0, a0 = af = 1, v0 = 0 -> vf = 2: T* = (2 - 0) / 1 = 2 and p(2) = 1 * 4 / 2 = 2.
  const DofProblem d = make_dof({0, 0, 1}, {2, 2, 1}, 5, 2, 0);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-15));
  EXPECT_TRUE(state_is(p, 0, 1.0, 0.5, 1.0, 1.0));
  EXPECT_TRUE(check_stepped(d, p.profiles[0], 2.0).ok);
}

TEST(ZeroLimits, ZeroJerkTargetOffTheMotion) {
  // The same motion reaches v = 2 at p = 2, not 3; a different af; a velocity behind.
  EXPECT_TRUE(
      says(plan(make_dof({0, 0, 1}, {3, 2, 1}, 5, 2, 0)), Result::ErrorZeroLimit, 0, "position"));
  EXPECT_TRUE(says(plan(make_dof({0, 0, 1}, {2, 2, 0}, 5, 2, 0)), Result::ErrorZeroLimit, 0,
                   "acceleration"));
  EXPECT_TRUE(
      says(plan(make_dof({0, 0, 1}, {2, -1, 1}, 5, 2, 0)), Result::ErrorZeroLimit, 0, "velocity"));
}

TEST(ZeroLimits, ZeroAccelerationConstantVelocity) {
  // a_max = a_min = 0, v0 = vf = 2, dp = 6: T* = 6 / 2 = 3.
  const DofProblem d = make_dof({1, 2, 0}, {7, 2, 0}, 5, 0, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-15));
  EXPECT_TRUE(state_is(p, 0, 1.5, 4.0, 2.0, 0.0));
  // Behind the motion, or another velocity: refused.
  EXPECT_TRUE(
      says(plan(make_dof({1, 2, 0}, {-7, 2, 0}, 5, 0, 1)), Result::ErrorZeroLimit, 0, "behind"));
  EXPECT_TRUE(
      says(plan(make_dof({1, 2, 0}, {7, 1, 0}, 5, 0, 1)), Result::ErrorZeroLimit, 0, "velocity"));
}

TEST(ZeroLimits, OneSidedZeroAccelerationBound) {
  // a_max = 0, a_min = -1, v0 = vf = 1, a0 = af = 0: a <= 0 and its integral 0, so a = 0:
  // dp = 4 at 1 m/s takes 4 s. A different target velocity is refused.
  DofProblem d = make_dof({0, 1, 0}, {4, 1, 0}, 5, 1, 1);
  d.limits.a_max = 0.0;
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, 1e-15));
  d.target.v = 0.5;
  EXPECT_TRUE(says(plan(d), Result::ErrorZeroLimit, 0, "max acceleration is 0"));
}

TEST(ZeroLimits, AtRestEveryDurationSynchronizes) {
  // Zero jerk at rest on its target: [0, inf), so it follows its partner's 3 s at rest.
  const DofProblem dofs[] = {make_dof({2, 0, 0}, {2, 0, 0}, 1, 1, 0), dof_with_minimum(3.0)};
  const Plan p = plan(dofs);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-12));
  EXPECT_TRUE(state_is(p, 0, 3.0, 2.0, 0.0, 0.0));
}

TEST(ZeroLimits, SingleDurationThatThePartnerCannotMeet) {
  // DOF 1 arrives only at T* = 2 (zero jerk), DOF 0 needs at least 3: no common duration.
  const DofProblem dofs[] = {dof_with_minimum(3.0), make_dof({0, 0, 1}, {2, 2, 1}, 5, 2, 0)};
  const Plan p = plan(dofs);
  EXPECT_TRUE(says(p, Result::ErrorZeroLimit, 1, "only"));
}

TEST(ZeroLimits, UnboundedJerkWithZeroAcceleration) {
  // j_max = inf, a_max = a_min = 0: a = 0 (a0 = 0.5 steps to 0 at once), v0 = vf = -1,
  // dp = -2: T* = 2.
  const DofProblem d = make_dof({0, -1, 0.5}, {-2, -1, 0}, 5, 0, HUGE_VAL);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-15));
  EXPECT_TRUE(state_is(p, 0, 0.0, 0.0, -1.0, 0.0));
}

}  // namespace
}  // namespace steady::otg::testing
