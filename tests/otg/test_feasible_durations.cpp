// FeasibleDurations (the set of durations a DOF can reach) and the blocked intervals step 1
// finds, checked from outside with the feasibility probe: the time-synchronized duration of
// the DOF together with a DOF whose minimum is exactly T equals T iff the DOF can reach T.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

TEST(FeasibleDurations, AddMergesTouchingIntervals) {
  FeasibleDurations f;
  EXPECT_TRUE(f.empty());
  EXPECT_TRUE(f.add(1.0, 2.0));
  EXPECT_TRUE(f.add(2.0, 3.0));  // touches: merged
  EXPECT_EQ(f.size(), 1u);
  EXPECT_EQ(f[0].hi, 3.0);
  EXPECT_TRUE(f.add(5.0, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(f.size(), 2u);
  EXPECT_EQ(f.minimum(), 1.0);
  EXPECT_TRUE(f.contains(2.5));
  EXPECT_FALSE(f.contains(4.0));  // blocked (3, 5)
  EXPECT_TRUE(f.contains(1e9));
  EXPECT_FALSE(f.contains(0.5));
  // Relative tolerance at the ends: 1e-12 * max(1, t).
  EXPECT_TRUE(f.contains(3.0 + 1e-12));
  EXPECT_FALSE(f.contains(3.0 + 1e-10));
  f.shift(0.5);
  EXPECT_EQ(f.minimum(), 1.5);
  EXPECT_FALSE(f.contains(1.2));
  EXPECT_TRUE(f.contains(3.4));
  f.clear();
  EXPECT_TRUE(f.empty());
}

TEST(FeasibleDurations, CapacityIsBounded) {
  FeasibleDurations f;
  for (std::size_t i = 0; i < FeasibleDurations::kCapacity; ++i) {
    EXPECT_TRUE(f.add(2.0 * i, 2.0 * i + 1.0));
  }
  EXPECT_FALSE(f.add(100.0, 101.0));
  EXPECT_EQ(f.size(), FeasibleDurations::kCapacity);
}

TEST(FeasibleDurations, ProbeDofHasTheRequestedMinimum) {
  // dof_with_minimum(T): 4 segments of tau = T/4 over 2 tau^3, minimum T, no blocked interval.
  for (double T : {1e-3, 0.5, 1.0, 7.0, 123.0, 1e4}) {
    const Plan p = plan(dof_with_minimum(T));
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    EXPECT_TRUE(near_rel(p.duration(), T, 1e-12)) << T;
    FeasibleDurations set;
    ErrorInfo error;
    ASSERT_EQ(feasible_durations(dof_with_minimum(T), set, error), Result::Working);
    ASSERT_EQ(set.size(), 1u) << "rest to rest has no blocked interval";
    EXPECT_TRUE(near_rel(set.minimum(), T, 1e-12)) << T;
  }
}

// (p 0, v 1, a 0) -> (p 1, v 1, a 0), j 1, a and v limits out of reach (10).
//  * T = 1 is feasible: pure cruise. Faster is feasible too (speed up, slow down): T_min < 1.
//  * With v >= 0 throughout: v(t) >= 1 - t^2/2 from the start and v(T - s) >= 1 - s^2/2 from
//    the end (|j| <= 1, a = 0 at both ends), so the distance is at least
//    2 * integral_0^{T/2} (1 - t^2/2) dt = T - T^3/24 (for T <= 2 sqrt 2), which exceeds 1 for
//    T > 1.048 (1.048 - 1.048^3/24 = 1.00004).
//  * With v < 0 somewhere: the first zero of v comes no sooner than sqrt(2) (v >= 1 - t^2/2),
//    the last no later than T - sqrt(2): T > 2 sqrt(2).
// So every T in (1.048, 2 sqrt 2] is blocked, and T = 1.01 is reachable (a small symmetric
// dip: each dip of depth s^2 lasting 4 s covers 4 s - 2 s^3, with cruise T = 1 + 2 s^3).
DofProblem blocked_case() { return make_dof({0, 1, 0}, {1, 1, 0}, 10, 10, 1); }

TEST(FeasibleDurations, BlockedIntervalFromTheProbe) {
  const DofProblem d = blocked_case();
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_LT(p.duration(), 1.0);
  for (double T : {1.0, 1.01, 1.03}) {
    Report r;
    EXPECT_TRUE(near_rel(probe(d, T, &r), T, 1e-9)) << "T = " << T << " is reachable";
    EXPECT_TRUE(r.ok()) << r.str();
  }
  for (double T : {1.05, 1.5, 2.0, 2.8}) {
    Report r;
    const double t = probe(d, T, &r);
    EXPECT_GE(t, 2.0 * std::sqrt(2.0)) << "T = " << T << " is blocked up to at least 2 sqrt 2";
    EXPECT_TRUE(r.ok()) << r.str();
  }
}

TEST(FeasibleDurations, BlockedIntervalReportedByStepOne) {
  // Step 1's feasible durations (feasible_durations(), as time synchronization sees them):
  // the blocked interval found above must be a gap there.
  const DofProblem d = blocked_case();
  FeasibleDurations f;
  ErrorInfo error;
  ASSERT_EQ(feasible_durations(d, f, error), Result::Working) << error.message;
  const Plan p = plan(blocked_case());
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  ASSERT_GE(f.size(), 2u);
  EXPECT_TRUE(f.contains(1.0));
  EXPECT_TRUE(f.contains(1.01));
  for (double T : {1.05, 1.5, 2.0, 2.8}) EXPECT_FALSE(f.contains(T)) << T;
  EXPECT_TRUE(std::isinf(f[f.size() - 1].hi));
  EXPECT_TRUE(near_rel(f.minimum(), p.duration(), 1e-12));
}

TEST(FeasibleDurations, ReportedSetAgreesWithTheProbe) {
  // For random DOFs: durations the reported set contains are reached exactly (and the profile
  // passes the checker); durations in a reported gap give a longer synchronized duration, at
  // least the gap's end.
  std::mt19937_64 rng(20261212);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 3.0);
  int gaps = 0;
  for (int n = 0; n < 400; ++n) {
    const double v_max = pos(rng) + 1.0, a_max = pos(rng) + 1.0, j = pos(rng);
    DofProblem d = make_dof({u(rng) * 2, u(rng) * 0.5, u(rng) * 0.5},
                            {u(rng) * 2, u(rng) * 0.5, 0.0}, v_max, a_max, j);
    FeasibleDurations f;
    ErrorInfo error;
    ASSERT_EQ(feasible_durations(d, f, error), Result::Working)
        << error.message << to_json_line("f", {&d, 1}, Synchronization::Time);
    for (std::size_t i = 0; i < f.size(); ++i) {
      const double lo = f[i].lo;
      const double hi = std::isinf(f[i].hi) ? lo * 2 + 1 : f[i].hi;
      for (double T : {lo + (hi - lo) * 0.25, lo + (hi - lo) * 0.75}) {
        Report r;
        EXPECT_TRUE(near_rel(probe(d, T, &r), T, 1e-9))
            << "T = " << T
            << " in the reported set: " << to_json_line("f", {&d, 1}, Synchronization::Time);
        EXPECT_TRUE(r.ok()) << r.str() << to_json_line("f", {&d, 1}, Synchronization::Time);
      }
      if (i + 1 < f.size()) {
        ++gaps;
        const double T = 0.5 * (f[i].hi + f[i + 1].lo);
        EXPECT_GE(probe(d, T), f[i + 1].lo * (1 - 1e-12))
            << "T = " << T
            << " in a reported gap: " << to_json_line("f", {&d, 1}, Synchronization::Time);
      }
    }
  }
  RecordProperty("gaps", gaps);
}

TEST(FeasibleDurations, VelocityChangesThroughZeroAccelerationBlockNothing) {
  // A velocity change whose start and target accelerations are not both non-zero on the same
  // side passes through a = 0, where a hold of any length fits: every duration after the
  // minimum is reachable, and step 1 reports the one interval without testing gaps. Checked
  // with the probe at random durations; the same-side cases, drawn alike, do have gaps (the
  // count below shows the probe tells them apart).
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.2, 3.0), stretch(1.0, 4.0);
  int same_side_gaps = 0;
  for (int n = 0; n < 600; ++n) {
    const double a_max = pos(rng), j = pos(rng);
    double a0 = u(rng) * a_max, af = u(rng) * a_max;
    const int kind = n % 4;  // a0 = 0, af = 0, opposite sides, same side
    if (kind == 0) a0 = 0.0;
    if (kind == 1) af = 0.0;
    if (kind == 2 && (a0 > 0.0) == (af > 0.0)) af = -af;
    if (kind == 3 && (a0 > 0.0) != (af > 0.0)) af = -af;
    const DofProblem d = make_velocity_dof(u(rng) * 2.0, a0, u(rng) * 2.0, af, a_max, j);
    const std::string json = to_json_line("v", {&d, 1}, Synchronization::Time);
    FeasibleDurations f;
    ErrorInfo error;
    ASSERT_EQ(feasible_durations(d, f, error), Result::Working) << error.message << json;
    if (kind == 3) {
      same_side_gaps += f.size() > 1 ? 1 : 0;
      continue;
    }
    ASSERT_EQ(f.size(), 1u) << json;
    EXPECT_TRUE(std::isinf(f[0].hi)) << json;
    for (int i = 0; i < 3; ++i) {
      const double T = f.minimum() * stretch(rng) + 0.01;
      Report r;
      EXPECT_TRUE(near_rel(probe(d, T, &r), T, 1e-9)) << "T = " << T << ": " << json;
      EXPECT_TRUE(r.ok()) << r.str() << json;
    }
  }
  EXPECT_GT(same_side_gaps, 0);
  RecordProperty("same_side_gaps", same_side_gaps);
}

}  // namespace
}  // namespace steady::otg::testing
