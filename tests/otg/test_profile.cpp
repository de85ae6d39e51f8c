// Profile: segments, sampling, final state and position extrema, with hand-derived numbers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "steady/otg/profile.hpp"
#include "steady/otg/state.hpp"

namespace steady::otg {
namespace {

TEST(Profile, IntegrateIsExact) {
  // From (1, 2, 3) with j = 6 for 1 s: p = 1 + 2 + 3/2 + 6/6 = 5.5, v = 2 + 3 + 6/2 = 8, a = 9.
  const State s = integrate({1, 2, 3}, 6, 1);
  EXPECT_DOUBLE_EQ(s.p, 5.5);
  EXPECT_DOUBLE_EQ(s.v, 8.0);
  EXPECT_DOUBLE_EQ(s.a, 9.0);
}

TEST(Profile, PushDropsEmptySegmentsAndStopsWhenFull) {
  Profile p(State{0, 0, 0});
  EXPECT_TRUE(p.push(0.0, 1.0));   // dropped
  EXPECT_TRUE(p.push(-1.0, 1.0));  // dropped
  EXPECT_EQ(p.size(), 0u);
  for (std::size_t i = 0; i < Profile::kCapacity; ++i) EXPECT_TRUE(p.push(1.0, 0.0));
  EXPECT_EQ(p.size(), Profile::kCapacity);
  EXPECT_FALSE(p.push(1.0, 0.0));
  EXPECT_EQ(p.size(), Profile::kCapacity);
  EXPECT_DOUBLE_EQ(p.duration(), static_cast<double>(Profile::kCapacity));
  p.reset(State{1, 0, 0});
  EXPECT_EQ(p.size(), 0u);
  EXPECT_EQ(p.brake_size(), 0u);
  EXPECT_EQ(p.start().p, 1.0);
}

TEST(Profile, BrakeMark) {
  Profile p(State{0, 3, 0});
  p.push(1.0, -1.0);
  p.mark_brake();
  p.push(2.0, 0.0);
  EXPECT_EQ(p.brake_size(), 1u);
  EXPECT_EQ(p.size(), 2u);
}

TEST(Profile, SamplingAcrossSegmentsAndAfterTheEnd) {
  // Rest, jerk 1 for 1 s -> (1/6, 1/2, 1); jerk -1 for 1 s -> (1/6 + 1/2 + 1/2 - 1/6, 1, 0)
  // = (1, 1, 0). After the end the motion goes on with zero jerk: at t = 3, (2, 1, 0).
  Profile p(State{0, 0, 0});
  p.push(1.0, 1.0);
  p.push(1.0, -1.0);
  const State s1 = p.at(1.0);
  EXPECT_DOUBLE_EQ(s1.p, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(s1.v, 0.5);
  EXPECT_DOUBLE_EQ(s1.a, 1.0);
  const State s2 = p.at(2.0);
  EXPECT_NEAR(s2.p, 1.0, 1e-15);
  EXPECT_NEAR(s2.v, 1.0, 1e-15);
  EXPECT_NEAR(s2.a, 0.0, 1e-15);
  const State s3 = p.at(3.0);
  EXPECT_NEAR(s3.p, 2.0, 1e-15);
  EXPECT_NEAR(s3.v, 1.0, 1e-15);
  EXPECT_NEAR(s3.a, 0.0, 1e-15);
  const State f = p.final_state();
  EXPECT_NEAR(f.p, 1.0, 1e-15);
  EXPECT_NEAR(f.v, 1.0, 1e-15);
  // At t = 1.5: from (1/6, 1/2, 1), j = -1, 1/2 s: p = 1/6 + 1/4 + 1/8 - 1/48 = 25/48,
  // v = 1/2 + 1/2 - 1/8 = 7/8, a = 1/2.
  const State h = p.at(1.5);
  EXPECT_NEAR(h.p, 25.0 / 48.0, 1e-15);
  EXPECT_NEAR(h.v, 0.875, 1e-15);
  EXPECT_NEAR(h.a, 0.5, 1e-15);
}

// Sampling with a cursor gives at(t) bit for bit: forward in small and large steps, on
// segment ends, past the end, and jumping back.
TEST(Profile, CursorSamplingIsBitForBit) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> duration(0.0, 2.0), jerk(-5.0, 5.0), u(-1.0, 1.0);
  std::size_t samples = 0;
  for (int n = 0; n < 200; ++n) {
    Profile p(State{u(rng), u(rng), u(rng)});
    const int segments = 1 + static_cast<int>(rng() % Profile::kCapacity);
    for (int i = 0; i < segments; ++i) p.push(duration(rng), jerk(rng));
    Profile::Cursor cursor;
    std::vector<double> times;
    double end = 0.0;
    for (const Segment& s : p) times.push_back(end += s.duration);  // segment ends exactly
    for (double t = 0.0; t < end + 1.0; t += 0.001 + 0.05 * duration(rng)) times.push_back(t);
    std::sort(times.begin(), times.end());
    times.push_back(0.5 * end);  // back in time
    times.push_back(end + 3.0);
    for (const double t : times) {
      const State a = p.at(t), b = p.at(t, cursor);
      ASSERT_EQ(a.p, b.p) << "t " << t;
      ASSERT_EQ(a.v, b.v) << "t " << t;
      ASSERT_EQ(a.a, b.a) << "t " << t;
      ++samples;
    }
  }
  EXPECT_GT(samples, 10000u);
}

TEST(Profile, PositionExtremaInsideASegment) {
  // From (0, 1, 0) with j = -6 for 2 s: v = 1 - 3 t^2, p = t - t^3. The maximum is at
  // t = 1/sqrt(3): p = 2 / (3 sqrt(3)); the minimum at the end: p(2) = 2 - 8 = -6.
  Profile p(State{0, 1, 0});
  p.push(2.0, -6.0);
  const PositionExtrema e = p.position_extrema();
  EXPECT_NEAR(e.p_max, 2.0 / (3.0 * std::sqrt(3.0)), 1e-15);
  EXPECT_NEAR(e.t_max, 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(e.p_min, -6.0, 1e-14);
  EXPECT_NEAR(e.t_min, 2.0, 1e-14);
}

TEST(Profile, PositionExtremaAtTheStart) {
  // From (5, 1, 0) with j = 0 for 2 s: monotone, min 5 at 0, max 7 at 2.
  Profile p(State{5, 1, 0});
  p.push(2.0, 0.0);
  const PositionExtrema e = p.position_extrema();
  EXPECT_DOUBLE_EQ(e.p_min, 5.0);
  EXPECT_DOUBLE_EQ(e.t_min, 0.0);
  EXPECT_DOUBLE_EQ(e.p_max, 7.0);
  EXPECT_DOUBLE_EQ(e.t_max, 2.0);
}

}  // namespace
}  // namespace steady::otg

namespace steady::otg {
namespace {

// A second-order profile from (0, 0, 0): a = 2 for 1 s, a = 0 for 2 s, a = -1 for 2 s, then
// the free step to a = 0.5 at the end. By hand: after 1 s (1, 2, 2); after 3 s (5, 2, 0);
// after 5 s p = 5 + 2 * 2 - 4 / 2 = 7, v = 0; then a = 0.5.
Profile stepped() {
  Profile p(State{0.0, 0.0, 0.0});
  p.push_step({2.0, 0.0, false});
  p.push(1.0, 0.0);
  p.push_step({0.0, 0.0, false});
  p.push(2.0, 0.0);
  p.push_step({-1.0, 0.0, false});
  p.push(2.0, 0.0);
  p.push_step({0.5, 0.0, false});
  return p;
}

TEST(ProfileSteps, SamplingReportsTheSteppedValues) {
  const Profile p = stepped();
  ASSERT_TRUE(p.has_steps());
  const State s0 = p.at(0.0);  // the first arc's acceleration from t = 0 on
  EXPECT_EQ(s0.a, 2.0);
  const State s1 = p.at(0.5);  // (a t^2 / 2, a t, a) = (0.25, 1, 2)
  EXPECT_DOUBLE_EQ(s1.p, 0.25);
  EXPECT_DOUBLE_EQ(s1.v, 1.0);
  const State s2 = p.at(4.0);  // 1 s into the last arc: (5 + 2 - 0.5, 1, -1)
  EXPECT_DOUBLE_EQ(s2.p, 6.5);
  EXPECT_DOUBLE_EQ(s2.v, 1.0);
  EXPECT_EQ(s2.a, -1.0);
  const State f = p.final_state();  // (7, 0, 0.5): the step at the end applied
  EXPECT_DOUBLE_EQ(f.p, 7.0);
  EXPECT_NEAR(f.v, 0.0, 1e-15);
  EXPECT_EQ(f.a, 0.5);
  const State after = p.at(7.0);  // 2 s after the end at a = 0.5: p + a t^2 / 2 = 8
  EXPECT_DOUBLE_EQ(after.p, 8.0);
  EXPECT_DOUBLE_EQ(after.v, 1.0);
  // The cursor gives the same bits sampling forward.
  Profile::Cursor c;
  for (double t = 0.0; t < 8.0; t += 0.01) {
    const State a = p.at(t), b = p.at(t, c);
    EXPECT_EQ(a.p, b.p);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(a.a, b.a);
  }
  EXPECT_DOUBLE_EQ(p.position_extrema().p_max, 7.0);
}

TEST(ProfileSteps, VelocityStepsAndReplacedSteps) {
  // A velocity step to 3 (a = 0) held 2 s; a second step before the next segment replaces
  // the first; a step before a dropped (zero) segment carries over to the next one.
  Profile p(State{1.0, -1.0, 0.0});
  p.push_step({0.0, 5.0, true});
  p.push_step({0.0, 3.0, true});
  p.push(2.0, 0.0);
  p.push_step({0.0, 1.0, true});
  p.push(0.0, 0.0);
  p.push(1.0, 0.0);
  ASSERT_NE(p.step_at(0), nullptr);
  EXPECT_EQ(p.step_at(0)->v, 3.0);
  ASSERT_NE(p.step_at(1), nullptr);
  EXPECT_EQ(p.step_at(1)->v, 1.0);
  EXPECT_EQ(p.step_at(2), nullptr);
  const State f = p.final_state();  // 1 + 3 * 2 + 1 * 1 = 8
  EXPECT_DOUBLE_EQ(f.p, 8.0);
  EXPECT_EQ(f.v, 1.0);
  // A split keeps each step at its segment: segment 0 split, the second step moves to 2.
  ASSERT_TRUE(p.split(0, {1.0, 0.0}, {1.0, 0.0}));
  EXPECT_NE(p.step_at(0), nullptr);
  EXPECT_EQ(p.step_at(1), nullptr);
  ASSERT_NE(p.step_at(2), nullptr);
  EXPECT_DOUBLE_EQ(p.final_state().p, 8.0);
  // reset forgets the steps.
  p.reset(State{});
  EXPECT_FALSE(p.has_steps());
}

}  // namespace
}  // namespace steady::otg
