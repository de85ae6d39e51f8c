// Trajectory queries (queries.hpp, Trajectory's per-DOF forms) and stepping an offline
// trajectory (sampler.hpp): unit tests with derived numbers, and a seeded property test.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

#include "steady/otg/generator.hpp"
#include "steady/otg/queries.hpp"
#include "steady/otg/sampler.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

TEST(Queries, SegmentIndexAndJerk) {
  // Segments (1 s, +2), (2 s, 0), (1 s, -2): boundaries at 1, 3 and 4 s; a boundary belongs to
  // the segment that ends there (as Profile::at samples it); after 4 s the hold (index 3).
  Profile p({0, 0, 0});
  p.push(1.0, 2.0);
  p.push(2.0, 0.0);
  p.push(1.0, -2.0);
  EXPECT_EQ(segment_index(p, 0.0), 0u);
  EXPECT_EQ(segment_index(p, 0.5), 0u);
  EXPECT_EQ(segment_index(p, 1.0), 0u);
  EXPECT_EQ(segment_index(p, 1.5), 1u);
  EXPECT_EQ(segment_index(p, 3.5), 2u);
  EXPECT_EQ(segment_index(p, 5.0), 3u);
  EXPECT_EQ(jerk_at(p, 0.5), 2.0);
  EXPECT_EQ(jerk_at(p, 2.0), 0.0);
  EXPECT_EQ(jerk_at(p, 3.9), -2.0);
  EXPECT_EQ(jerk_at(p, 7.0), 0.0);
}

TEST(Queries, FirstTimeAtPosition) {
  // Jerk 6 from rest for 1 s: p = t^3, so p = 0.125 at t = 0.5 and p = 1 at the end; then the
  // hold from (1, 3, 6): p(1 + s) = 1 + 3 s + 3 s^2, which is 7 at s = 1.
  Profile p({0, 0, 0});
  p.push(1.0, 6.0);
  EXPECT_NEAR(*first_time_at_position(p, 0.125, 1.0), 0.5, 1e-15);
  EXPECT_NEAR(*first_time_at_position(p, 1.0, 1.0), 1.0, 1e-15);
  EXPECT_NEAR(*first_time_at_position(p, 7.0, 5.0), 2.0, 1e-14);
  EXPECT_FALSE(first_time_at_position(p, 7.0, 1.5));  // beyond the horizon
  EXPECT_FALSE(first_time_at_position(p, -0.1, 5.0));
  EXPECT_EQ(*first_time_at_position(p, 0.0, 1.0), 0.0);
}

TEST(Queries, FirstTimeAtATurningPoint) {
  // From (0, 1, -1) with zero jerk: p = t - t^2 / 2 turns at t = 1, p = 0.5 (a touch, not a
  // crossing): found there; 0 is crossed again at t = 2.
  Profile p({0, 1, -1});
  p.push(3.0, 0.0);
  EXPECT_NEAR(*first_time_at_position(p, 0.5, 3.0), 1.0, 1e-6);
  EXPECT_NEAR(*first_time_at_position(p, -0.5, 3.0), 1.0 + std::sqrt(2.0), 1e-14);
  EXPECT_FALSE(first_time_at_position(p, 0.6, 3.0));
}

TEST(Queries, PositionExtremaIncludeTheHold) {
  // From (0, 1, -1) with no segment, up to 3 s: the maximum 0.5 at t = 1, the minimum at the
  // horizon, 3 - 4.5 = -1.5.
  const Profile p({0, 1, -1});
  const PositionExtrema e = position_extrema(p, 3.0);
  EXPECT_NEAR(e.p_max, 0.5, 1e-15);
  EXPECT_NEAR(e.t_max, 1.0, 1e-15);
  EXPECT_NEAR(e.p_min, -1.5, 1e-15);
  EXPECT_NEAR(e.t_min, 3.0, 1e-15);
}

TEST(Queries, FirstTimeThroughABrake) {
  // v0 = 2 above v_max = 1: the brake goes on forward while the velocity falls, then the DOF
  // returns to its target at -1. -0.5 is reached only on the way back; 0.1 on the way out.
  const DofProblem d = make_dof({0, 2, 0}, {-1, 0, 0}, 1, 1, 1);
  Generator<1> g{0.001};
  InputParameters<1> in;
  in.min_velocity = in.max_velocity;
  in.min_acceleration = in.max_acceleration;
  set_dof(in, 0, d);
  Trajectory<1> t;
  ASSERT_EQ(g.calculate(in, t), Result::Working) << g.error().message;
  ASSERT_GT(t.profile(0).brake_size(), 0u);
  const std::optional<double> out = t.first_time_at_position(0, 0.1);
  const std::optional<double> back = t.first_time_at_position(0, -0.5);
  ASSERT_TRUE(out && back);
  // Out: v = 2 at the start, so about 0.05 s.
  EXPECT_NEAR(*out, 0.05, 0.01);
  EXPECT_NEAR(t.at_time(0, *out).p, 0.1, 1e-12);
  EXPECT_NEAR(t.at_time(0, *back).p, -0.5, 1e-12);
  const PositionExtrema e = t.position_extrema(0);
  EXPECT_GT(e.p_max, 1.0);  // at least the brake's travel, v^2 / 2a over 1 m/s of slowing
  EXPECT_LT(e.t_max, *back);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_GT(t.at_time(0, *back * i / 1000.0).p, -0.5) << i;
  }
}

TEST(Sampler, StepsAsUpdateDoes) {
  // The same trajectory through update() (fed back, so only sampled) and through the
  // sampler: the same states bit for bit, Finished on the same cycle.
  const std::vector<DofProblem> dofs{make_dof({0, 0.5, 0}, {1, 0, 0}, 1, 2, 10),
                                     make_dof({1, -0.2, 0}, {-1, 0.3, 0}, 2, 2, 8)};
  Generator<0> g(2, 0.001), offline(2, 0.001);
  InputParameters<0> in(2);
  in.min_velocity = in.max_velocity;
  in.min_acceleration = in.max_acceleration;
  for (std::size_t k = 0; k < 2; ++k) set_dof(in, k, dofs[k]);
  Trajectory<0> t(2);
  ASSERT_EQ(offline.calculate(in, t), Result::Working);
  TrajectorySampler<0> sampler(t, g.cycle_time());
  OutputParameters<0> out(2);
  std::vector<double> p(2), v(2), a(2);
  Result r = Result::Working, s = Result::Working;
  int cycles = 0;
  for (; r == Result::Working && cycles < 100000; ++cycles) {
    r = g.update(in, out);
    s = sampler.step(p, v, a);
    ASSERT_EQ(r, s) << "cycle " << cycles;
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(out.new_position[k], p[k]) << "cycle " << cycles;
      ASSERT_EQ(out.new_velocity[k], v[k]);
      ASSERT_EQ(out.new_acceleration[k], a[k]);
    }
    out.pass_to_input(in);
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(sampler.time(), out.time);
  sampler.restart();
  EXPECT_EQ(sampler.step(p, v, a), Result::Working);
  EXPECT_EQ(sampler.time(), g.cycle_time());
}

// Property: random 3-DOF plans (positions N(0, 4^2), velocities and accelerations inside
// limits U(0.1, 10)); per DOF, a position between its extrema is reached first at a time t*
// where the sampled position is that position, and no sample before t* lies beyond it; the
// extrema bound every sample and are attained at their times. Count: STEADY_QUERY_COUNT
// (default 400). A failure prints its seed, case and JSON line.
TEST(QueriesProperty, FirstTimeAndExtrema) {
  const char* env = std::getenv("STEADY_QUERY_COUNT");
  const std::uint64_t count = env != nullptr ? std::strtoull(env, nullptr, 10) : 400;
  constexpr std::uint64_t kSeed = 1400007;
  int failures = 0;
  for (std::uint64_t i = 0; i < count && failures < 5; ++i) {
    std::mt19937_64 rng(kSeed + 0x9E3779B97F4A7C15ull * (i + 1));
    auto u = [&](double lo, double hi) {
      return std::uniform_real_distribution<double>(lo, hi)(rng);
    };
    std::vector<DofProblem> dofs;
    for (int k = 0; k < 3; ++k) {
      const double v_max = u(0.1, 10), a_max = u(0.1, 10), j_max = u(0.1, 10);
      // Current state inside, or outside w.p. 0.2 (a brake); targets at rest.
      const double f = u(0, 1) < 0.2 ? 1.5 : 0.9;
      dofs.push_back(make_dof({u(-4, 4), f * u(-v_max, v_max), 0.9 * u(-a_max, a_max)},
                              {u(-4, 4), 0, 0}, v_max, a_max, j_max));
    }
    const Plan plan_ = plan(dofs, Synchronization::Time);
    if (is_error(plan_.result)) continue;  // not what is tested here
    const double T = plan_.duration();
    for (std::size_t k = 0; k < 3; ++k) {
      const Profile& pr = plan_.profiles[k];
      const PositionExtrema e = position_extrema(pr, T);
      const double scale = std::max({1.0, std::abs(e.p_min), std::abs(e.p_max)});
      bool bad = false;
      for (int s = 0; s <= 4000; ++s) {
        const double p = pr.at(T * s / 4000.0).p;
        bad = bad || p < e.p_min - 1e-12 * scale || p > e.p_max + 1e-12 * scale;
      }
      bad = bad || std::abs(pr.at(e.t_min).p - e.p_min) > 1e-12 * scale ||
            std::abs(pr.at(e.t_max).p - e.p_max) > 1e-12 * scale;
      const double target = e.p_min + u(0.001, 0.999) * (e.p_max - e.p_min);
      const std::optional<double> t = first_time_at_position(pr, target, T);
      bad = bad || !t || std::abs(pr.at(*t).p - target) > 1e-12 * scale;
      if (t) {
        const bool above = pr.start().p > target;
        for (int s = 0; s < 4000 && !bad; ++s) {
          const double p = pr.at(*t * s / 4000.0).p;
          bad = above ? p < target - 1e-12 * scale : p > target + 1e-12 * scale;
        }
      }
      if (bad) {
        ++failures;
        ADD_FAILURE() << "seed " << kSeed << ", case " << i << ", DOF " << k << ", position "
                      << target << "\n  " << to_json_line("query", dofs, Synchronization::Time);
      }
    }
  }
  EXPECT_EQ(failures, 0);
}

}  // namespace
}  // namespace steady::otg::testing
