// The synchronization options (synchronization.hpp): a minimum duration, discrete durations
// (multiples of the cycle time), per-DOF synchronization and time-if-necessary. Unit tests with
// derived numbers, then seeded random property tests:
//   * minimum duration: the result is feasible (independent checker, time-synchronized), lasts
//     at least max(the duration without it, the minimum duration), and when it lasts longer,
//     some DOF cannot reach the durations in between (the feasibility probe of test_util.hpp);
//   * discrete: the duration is a multiple of the cycle time, at least the continuous duration
//     with the same minimum, and the smaller multiples down to that are blocked for some DOF;
//   * per DOF: unsynchronized DOFs (none, or time-if-necessary with a zero target velocity and
//     acceleration) end at their own minimum, synchronized ones at the duration, which is the
//     latest DOF's end, and the smallest common one above every DOF's minimum.
// Count: STEADY_PROPERTY_COUNT=N (the total of the property tests, as test_property.cpp; these
// take 1/500 of it each, at least 200) or STEADY_SYNC_COUNT=N (each test's count directly);
// STEADY_PROPERTY_SEED shifts the seeds. A failure prints its seed, index and the problem as a
// batch-format JSON line (steady-otg batch replays it).

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "steady/otg/generator.hpp"
#include "steady/otg/synchronization.hpp"
#include "synchronization.hpp"  // internal: synchronized_duration
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

// ---------------------------------------------------------------------------------------
// One calculation with options.

Plan plan_with(std::span<const DofProblem> problems, const SynchronizationOptions& options) {
  Plan p;
  p.profiles.resize(problems.size());
  p.minimum.assign(problems.size(), 0.0);
  p.feasible.resize(problems.size());
  p.result = calculate(problems, options, p.profiles, p.minimum, p.feasible, p.summary, p.error);
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (std::isnan(p.minimum[k])) p.minimum[k] = minimum_duration(problems[k]);
  }
  return p;
}

SynchronizationOptions with_minimum(double t) {
  SynchronizationOptions o;
  o.minimum_duration = t;
  return o;
}

SynchronizationOptions discrete(double cycle, double minimum = 0.0) {
  SynchronizationOptions o;
  o.discretization = DurationDiscretization::Discrete;
  o.cycle_time = cycle;
  o.minimum_duration = minimum;
  return o;
}

// Every enabled DOF ends at the duration, within the limits and at its target.
Report check_synchronized(std::span<const DofProblem> problems, const Plan& p) {
  CheckOptions options;
  options.sync_velocity_dofs = true;
  return check_plan(problems, Synchronization::Time, p, options);
}

// Limits and final states of every DOF, whatever its end (the ends are checked by the caller).
Report check_limits(std::span<const DofProblem> problems, const Plan& p) {
  const std::vector<double> unknown(problems.size(), std::numeric_limits<double>::quiet_NaN());
  std::vector<const Profile*> profiles;
  for (const Profile& q : p.profiles) profiles.push_back(&q);
  return check_profiles(problems, Synchronization::None, p.duration(), profiles, unknown);
}

// ---------------------------------------------------------------------------------------
// Unit tests.

TEST(Synchronization, IsSynchronized) {
  DofProblem d = dof_with_minimum(2.0);
  EXPECT_TRUE(is_synchronized(Synchronization::Time, d));
  EXPECT_TRUE(is_synchronized(Synchronization::Phase, d));
  EXPECT_FALSE(is_synchronized(Synchronization::None, d));
  EXPECT_FALSE(is_synchronized(Synchronization::TimeIfNecessary, d));  // vf = af = 0
  d.target.v = 0.1;
  EXPECT_TRUE(is_synchronized(Synchronization::TimeIfNecessary, d));
  d.target.v = 0.0;
  d.target.a = -0.1;
  EXPECT_TRUE(is_synchronized(Synchronization::TimeIfNecessary, d));
}

TEST(Synchronization, MinimumDurationStretchesEveryDof) {
  // Minima 2 and 3 (dof_with_minimum: every longer duration reachable): a minimum duration of
  // 5 is the duration, and both DOFs arrive then.
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0), dof_with_minimum(3.0)};
  const Plan p = plan_with(dofs, with_minimum(5.0));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_DOUBLE_EQ(p.duration(), 5.0);
  EXPECT_TRUE(near_rel(p.minimum[1], 3.0, 1e-12));
  const Report r = check_synchronized(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Synchronization, MinimumDurationBelowTheMinimumIsInactive) {
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0), dof_with_minimum(3.0)};
  const Plan p = plan_with(dofs, with_minimum(1.0));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-12));
}

TEST(Synchronization, MinimumDurationOfOneDof) {
  // One DOF (not the single-DOF fast path then): its own minimum 2, stretched to 2.5.
  const DofProblem d = dof_with_minimum(2.0);
  const Plan p = plan_with(std::span<const DofProblem>(&d, 1), with_minimum(2.5));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_DOUBLE_EQ(p.duration(), 2.5);
  EXPECT_TRUE(near_rel(p.minimum[0], 2.0, 1e-12));
  const Report r = check_synchronized(std::span<const DofProblem>(&d, 1), p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// The blocked case of test_feasible_durations ((0, 1, 0) -> (1, 1, 0), j 1): reachable at 1
// (the constant velocity 1), and not in (1.048, 2 sqrt 2], where the DOF would have to slow
// down and can only be back at v = 1 and p = 1 after a longer dip.
DofProblem blocked_dof() { return make_dof({0, 1, 0}, {1, 1, 0}, 10, 10, 1); }

TEST(Synchronization, MinimumDurationInsideABlockedIntervalTakesItsEnd) {
  // The gap of the blocked DOF ends at 2 sqrt 2 or later (test_feasible_durations derives the
  // bound): a minimum duration in the middle of the gap gives the gap's end, the start of the
  // DOF's next feasible interval.
  const DofProblem d = blocked_dof();
  FeasibleDurations set;
  ErrorInfo error;
  ASSERT_EQ(feasible_durations(d, set, error), Result::Working) << error.message;
  ASSERT_GE(set.size(), 2u);
  const double gap_lo = set[0].hi, gap_hi = set[1].lo;
  ASSERT_LT(gap_lo, 1.05);
  ASSERT_GE(gap_hi, 2.0 * std::sqrt(2.0));
  const std::vector<DofProblem> dofs{d, dof_with_minimum(0.5)};
  const Plan p = plan_with(dofs, with_minimum(0.5 * (gap_lo + gap_hi)));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), gap_hi, 1e-9));
  const Report r = check_synchronized(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
  // Below the gap the minimum duration itself.
  const Plan q = plan_with(dofs, with_minimum(1.02));
  ASSERT_EQ(q.result, Result::Working) << q.error.message;
  EXPECT_DOUBLE_EQ(q.duration(), 1.02);
}

TEST(Synchronization, DiscreteRoundsUpToTheCycle) {
  // Minimum 2.0005 s: 2000.5 cycles of 1 ms, so 2001 cycles = 2.001 s.
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0005), dof_with_minimum(1.0)};
  const Plan p = plan_with(dofs, discrete(0.001));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.001, 1e-13));
  const Report r = check_synchronized(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
  // With a minimum duration of 2.0103 s and 4 ms cycles: 502.575 cycles, so 503 = 2.012 s.
  const Plan q = plan_with(dofs, discrete(0.004, 2.0103));
  ASSERT_EQ(q.result, Result::Working) << q.error.message;
  EXPECT_TRUE(near_rel(q.duration(), 2.012, 1e-13));
}

TEST(Synchronization, DiscreteKeepsAnExactMultiple) {
  // Minimum 2 s (to rounding), 10 ms cycles: 200 cycles, not 201.
  const DofProblem d = dof_with_minimum(2.0);
  const Plan p = plan_with(std::span<const DofProblem>(&d, 1), discrete(0.01));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, 1e-12));
}

TEST(Synchronization, DiscreteStepsOverABlockedInterval) {
  // The blocked DOF with a partner of minimum 1.2: the multiples of 0.1 s in the gap
  // (1.048, gap end) are blocked, so the duration is the first multiple at or after the gap's
  // end.
  const DofProblem d = blocked_dof();
  FeasibleDurations set;
  ErrorInfo error;
  ASSERT_EQ(feasible_durations(d, set, error), Result::Working) << error.message;
  ASSERT_GE(set.size(), 2u);
  const double expected = std::ceil(set[1].lo / 0.1) * 0.1;
  ASSERT_GT(expected, 2.8);
  const std::vector<DofProblem> dofs{d, dof_with_minimum(1.2)};
  const Plan p = plan_with(dofs, discrete(0.1));
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), expected, 1e-12));
  const Report r = check_synchronized(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Synchronization, DiscreteWithoutSynchronizedDofsStretchesTheLongest) {
  // Both DOFs unsynchronized: the longer (minimum 1.23 s) goes to 1.3 s with 0.1 s cycles, the
  // other ends at its own minimum of 0.77 s.
  const std::vector<DofProblem> dofs{dof_with_minimum(0.77), dof_with_minimum(1.23)};
  SynchronizationOptions o = discrete(0.1);
  o.synchronization = Synchronization::None;
  const Plan p = plan_with(dofs, o);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1.3, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[0].duration(), 0.77, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[1].duration(), 1.3, 1e-12));
}

TEST(Synchronization, PerDof) {
  // Minima 2 (time), 3 (none), 1 (time-if-necessary, rest to rest), 1.5 (time-if-necessary,
  // target velocity 0.1: synchronized). The duration is the latest DOF's, 3; the synchronized
  // DOFs 0 and 3 arrive then, DOFs 1 and 2 at their own minima.
  DofProblem moving = make_dof({0, 0, 0}, {1, 0.1, 0}, 2, 2, 2);
  const double t_moving = minimum_duration(moving);
  ASSERT_LT(t_moving, 3.0);
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0), dof_with_minimum(3.0),
                                     dof_with_minimum(1.0), moving};
  const Synchronization per_dof[] = {Synchronization::Time, Synchronization::None,
                                     Synchronization::TimeIfNecessary,
                                     Synchronization::TimeIfNecessary};
  SynchronizationOptions o;
  o.per_dof = per_dof;
  const Plan p = plan_with(dofs, o);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[0].duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[1].duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[2].duration(), 1.0, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[3].duration(), 3.0, 1e-12));
  const Report r = check_limits(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
  // A minimum duration counts for the synchronized DOFs only.
  o.minimum_duration = 4.0;
  const Plan q = plan_with(dofs, o);
  ASSERT_EQ(q.result, Result::Working) << q.error.message;
  EXPECT_DOUBLE_EQ(q.duration(), 4.0);
  EXPECT_TRUE(near_rel(q.profiles[1].duration(), 3.0, 1e-12));
  EXPECT_DOUBLE_EQ(q.profiles[3].duration(), 4.0);
}

TEST(Synchronization, PhaseWithAMinimumDurationKeepsTheLine) {
  // DOF 1 is DOF 0 scaled by 2 (start, target and limits): phase-synchronized, DOF 0's profile
  // of the minimum duration 5 s scaled by 2 is DOF 1's, so both move on one line and arrive at
  // 5 s (the duration may not change: the line's own minimum, 2, is not taken).
  const DofProblem d0 = dof_with_minimum(2.0);
  DofProblem d1 = d0;
  d1.target.p *= 2.0;
  d1.limits = {2 * d0.limits.v_max, 2 * d0.limits.v_min, 2 * d0.limits.a_max, 2 * d0.limits.a_min,
               2 * d0.limits.j_max};
  const std::vector<DofProblem> dofs{d0, d1};
  SynchronizationOptions o = with_minimum(5.0);
  o.synchronization = Synchronization::Phase;
  const Plan p = plan_with(dofs, o);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_DOUBLE_EQ(p.duration(), 5.0);
  for (int i = 0; i <= 50; ++i) {
    const double t = 0.1 * i;
    EXPECT_NEAR(p.at(1, t).p, 2.0 * p.at(0, t).p, 1e-12) << t;
  }
  const Report r = check_synchronized(dofs, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Synchronization, GlobalTimeIfNecessary) {
  // Rest-to-rest DOFs end at their own minima: the duration is the longest, 3.
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0), dof_with_minimum(3.0)};
  SynchronizationOptions o;
  o.synchronization = Synchronization::TimeIfNecessary;
  const Plan p = plan_with(dofs, o);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[0].duration(), 2.0, 1e-12));
}

TEST(Synchronization, InvalidOptions) {
  const std::vector<DofProblem> dofs{dof_with_minimum(2.0), dof_with_minimum(3.0)};
  EXPECT_EQ(plan_with(dofs, with_minimum(-1.0)).result, Result::ErrorNegativeLimit);
  EXPECT_EQ(plan_with(dofs, with_minimum(std::numeric_limits<double>::quiet_NaN())).result,
            Result::ErrorNonFinite);
  EXPECT_EQ(plan_with(dofs, with_minimum(HUGE_VAL)).result, Result::ErrorNonFinite);
  EXPECT_EQ(plan_with(dofs, discrete(0.0)).result, Result::ErrorInvalidCycleTime);
  EXPECT_EQ(plan_with(dofs, with_minimum(2e7)).result, Result::ErrorDurationTooLong);
  const Synchronization one[] = {Synchronization::Time};
  SynchronizationOptions o;
  o.per_dof = one;
  const Plan p = plan_with(dofs, o);
  EXPECT_EQ(p.result, Result::ErrorSizeMismatch);
  EXPECT_NE(std::string(p.error.message).find("per-DOF"), std::string::npos) << p.error.message;
  // The message names the value.
  const Plan q = plan_with(dofs, with_minimum(-1.5));
  EXPECT_NE(std::string(q.error.message).find("-1.5"), std::string::npos) << q.error.message;
}

TEST(Synchronization, GeneratorRecalculatesWhenAnOptionChanges) {
  Generator<2> g{0.001};
  InputParameters<2> in;
  in.min_velocity = in.max_velocity;
  in.min_acceleration = in.max_acceleration;
  set_dof(in, 0, dof_with_minimum(2.0));
  set_dof(in, 1, dof_with_minimum(3.0));
  OutputParameters<2> out;
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_TRUE(out.new_calculation);
  EXPECT_TRUE(near_rel(out.trajectory.duration(), 3.0, 1e-12));
  out.pass_to_input(in);
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_FALSE(out.new_calculation);
  out.pass_to_input(in);
  // The cycle time alone changes nothing while durations are continuous.
  g.set_cycle_time(0.002);
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_FALSE(out.new_calculation);
  out.pass_to_input(in);
  in.minimum_duration = 6.0;
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_TRUE(out.new_calculation);
  EXPECT_TRUE(near_rel(out.trajectory.duration(), 6.0, 1e-12));
  out.pass_to_input(in);
  in.duration_discretization = DurationDiscretization::Discrete;
  g.set_cycle_time(0.7);  // at least 6 s from now: 8.57 cycles of 0.7 s, so 9 = 6.3 s
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_TRUE(out.new_calculation);
  EXPECT_TRUE(near_rel(out.trajectory.duration(), 6.3, 1e-12));
  out.pass_to_input(in);
  in.per_dof_synchronization = std::array{Synchronization::None, Synchronization::Time};
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_TRUE(out.new_calculation);
  out.pass_to_input(in);
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_FALSE(out.new_calculation);
  in.per_dof_synchronization = std::array{Synchronization::None, Synchronization::None};
  ASSERT_FALSE(is_error(g.update(in, out)));
  EXPECT_TRUE(out.new_calculation);
  in.minimum_duration = -1.0;
  EXPECT_EQ(g.update(in, out), Result::ErrorNegativeLimit);
}

// ---------------------------------------------------------------------------------------
// Property tests.

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
double normal(Rng& rng, double sigma) { return std::normal_distribution<double>(0.0, sigma)(rng); }

std::uint64_t env(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 10) : fallback;
}

std::uint64_t count() {
  if (const std::uint64_t n = env("STEADY_SYNC_COUNT", 0); n > 0) return n;
  return std::max<std::uint64_t>(200, env("STEADY_PROPERTY_COUNT", 2'000'000) / 500);
}

std::uint64_t case_seed(std::uint64_t s, std::uint64_t i) {  // SplitMix64, as test_property
  std::uint64_t z = s + env("STEADY_PROPERTY_SEED", 0) + 0x9E3779B97F4A7C15ull * (i + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// One DOF as the oracle files for the optional fields draw it (oracle README), with on top a
// velocity interface w.p. 0.2, a start outside the velocity or acceleration limits w.p. 0.1
// (or inside them but heading past the velocity bound: the brake may be skipped, w.p. 0.1),
// and w.p. 0.2 the "discrete" magnitudes (states in {-1, 0, 1}, limits in {1, 2}), whose
// durations are often round numbers and blocked intervals common.
DofProblem random_dof(Rng& rng) {
  DofProblem d;
  d.interface = chance(rng, 0.2) ? Interface::Velocity : Interface::Position;
  if (chance(rng, 0.2)) {
    auto pick = [&] { return static_cast<double>(std::uniform_int_distribution<int>(-1, 1)(rng)); };
    auto limit = [&] { return static_cast<double>(std::uniform_int_distribution<int>(1, 2)(rng)); };
    for (;;) {
      d.current = {pick(), pick(), pick()};
      d.target = {pick(), pick(), pick()};
      d.limits.v_max = limit() + std::abs(d.target.v);
      d.limits.a_max = limit() + std::abs(d.target.a);
      d.limits.j_max = limit();
      d.limits.v_min = -d.limits.v_max;
      d.limits.a_min = -d.limits.a_max;
      const bool reachable =
          d.interface == Interface::Velocity ||
          !(d.target.v - d.target.a * std::abs(d.target.a) / (2 * d.limits.j_max) >
                d.limits.v_max ||
            d.target.v - d.target.a * std::abs(d.target.a) / (2 * d.limits.j_max) < d.limits.v_min);
      if (reachable && std::abs(d.current.v) <= d.limits.v_max) return d;
    }
  }
  for (;;) {
    d.current.p = normal(rng, 4.0);
    d.target.p = normal(rng, 4.0);
    d.target.v = chance(rng, 0.7) ? normal(rng, 0.8) : 0.0;
    d.target.a = chance(rng, 0.6) ? normal(rng, 0.8) : 0.0;
    d.limits.v_max = uniform(rng, 0.08, 16) + std::abs(d.target.v);
    d.limits.a_max = uniform(rng, 0.08, 16) + std::abs(d.target.a);
    d.limits.j_max = uniform(rng, 0.08, 16);
    d.limits.v_min = -d.limits.v_max;
    d.limits.a_min = -d.limits.a_max;
    const double vf_reach = d.target.v - d.target.a * std::abs(d.target.a) / (2 * d.limits.j_max);
    if (d.interface == Interface::Position &&
        (vf_reach > d.limits.v_max || vf_reach < d.limits.v_min)) {
      continue;
    }
    break;
  }
  for (;;) {
    d.current.v = chance(rng, 0.9) ? normal(rng, 0.8) : 0.0;
    d.current.a = chance(rng, 0.8) ? normal(rng, 0.8) : 0.0;
    if (std::abs(d.current.v) <= d.limits.v_max && std::abs(d.current.a) <= d.limits.a_max) break;
  }
  if (d.interface == Interface::Position && chance(rng, 0.1)) {
    // Inside the limits but past the brake's velocity criterion (v + a^2 / 2j beyond v_max,
    // for large a^2 / j): the calculator also tries the motion without the brake.
    const double s = chance(rng, 0.5) ? 1.0 : -1.0;
    d.current.v = s * uniform(rng, 0.5, 0.99) * d.limits.v_max;
    d.current.a = s * uniform(rng, 0.5, 0.99) * d.limits.a_max;
  } else if (chance(rng, 0.1)) {
    const double f = uniform(rng, 1.05, 2.0) * (chance(rng, 0.5) ? 1.0 : -1.0);
    if (d.interface == Interface::Position && chance(rng, 0.5)) {
      d.current.v = f * d.limits.v_max;
    } else {
      d.current.a = f * d.limits.a_max;
    }
  }
  return d;
}

std::vector<DofProblem> random_problems(Rng& rng, std::size_t n) {
  std::vector<DofProblem> dofs(n);
  for (DofProblem& d : dofs) d = random_dof(rng);
  return dofs;
}

const char* sync_name(Synchronization s) {
  switch (s) {
    case Synchronization::Time:
      return "time";
    case Synchronization::Phase:
      return "phase";
    case Synchronization::None:
      return "none";
    case Synchronization::TimeIfNecessary:
      return "time_if_necessary";
  }
  return "?";
}

// The problem as a batch line with the options (the interface and synchronization per DOF).
std::string batch_line(const std::string& id, std::span<const DofProblem> problems,
                       const SynchronizationOptions& o) {
  std::string line = to_json_line(id, problems, Synchronization::Time);
  auto replace = [&](const std::string& from, const std::string& to) {
    const std::size_t at = line.find(from);
    if (at != std::string::npos) line.replace(at, from.size(), to);
  };
  std::string interfaces = "\"interface\": [", syncs = "\"synchronization\": [";
  for (std::size_t k = 0; k < problems.size(); ++k) {
    interfaces += k ? ", " : "";
    interfaces += problems[k].interface == Interface::Position ? "\"position\"" : "\"velocity\"";
    syncs += k ? ", \"" : "\"";
    syncs += sync_name(o.of(k));
    syncs += "\"";
  }
  replace("\"interface\": \"position\"", interfaces + "]");
  replace("\"interface\": \"velocity\"", interfaces + "]");
  replace("\"synchronization\": \"time\"", syncs + "]");
  char extra[160];
  std::snprintf(extra, sizeof extra, ", \"minimum_duration\": %.17g, \"cycle_time\": %.17g%s}",
                o.minimum_duration, o.cycle_time,
                o.discretization == DurationDiscretization::Discrete
                    ? ", \"duration_discretization\": \"discrete\""
                    : "");
  line.pop_back();  // '}'
  return line + extra;
}

// Whether DOF d can reach duration T (the feasibility probe: d time-synchronized with a DOF of
// minimum T). Far from any minimum the probe is exact; the tolerance is that of the probe.
bool reaches(const DofProblem& d, double T) {
  const double got = probe(d, T);
  return std::abs(got - T) <= 1e-9 * std::max(1.0, T);
}

// Some DOF of the synchronized ones cannot reach T.
template <class Synced>
bool someone_blocks(std::span<const DofProblem> dofs, double T, Synced synced) {
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (synced(k) && !reaches(dofs[k], T)) return true;
  }
  return false;
}

struct Failures {
  int count = 0;
  void add(std::uint64_t seed, std::uint64_t i, const std::string& what, const std::string& line) {
    if (++count <= 8) {
      ADD_FAILURE() << "seed " << seed << ", case " << i << ": " << what << "\n  " << line;
    }
  }
  ~Failures() { EXPECT_EQ(count, 0) << "failing cases"; }
};

constexpr std::uint64_t kMinimumSeed = 1400001, kDiscreteSeed = 1400002, kPerDofSeed = 1400003;

TEST(SynchronizationProperty, MinimumDuration) {
  Failures failures;
  const std::uint64_t n = count();
  std::uint64_t active = 0, blocked = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    Rng rng(case_seed(kMinimumSeed, i));
    const std::vector<DofProblem> dofs = random_problems(rng, 1 + i % 4);
    const Plan plain = plan_with(dofs, {});
    if (is_error(plain.result)) {
      failures.add(kMinimumSeed, i, std::string("without minimum: ") + plain.error.message,
                   batch_line("mindur", dofs, {}));
      continue;
    }
    const SynchronizationOptions o = with_minimum(uniform(rng, 0.0, 2.0) * plain.duration());
    const std::string line = batch_line("mindur", dofs, o);
    const Plan p = plan_with(dofs, o);
    if (is_error(p.result)) {
      failures.add(kMinimumSeed, i, p.error.message, line);
      continue;
    }
    const Report r = check_synchronized(dofs, p);
    if (!r.ok()) failures.add(kMinimumSeed, i, r.str(), line);
    const double lower = std::max(plain.duration(), o.minimum_duration);
    const double T = p.duration();
    char buffer[200];
    if (T < lower * (1 - 1e-12)) {
      std::snprintf(buffer, sizeof buffer, "duration %.17g below max(%.17g, %.17g)", T,
                    plain.duration(), o.minimum_duration);
      failures.add(kMinimumSeed, i, buffer, line);
    }
    if (o.minimum_duration > plain.duration()) ++active;
    if (T > lower * (1 + 1e-9) + 1e-12) {
      // Longer than needed: some DOF must be unable to reach the durations in between.
      ++blocked;
      for (double t : {lower, 0.5 * (lower + T)}) {
        if (!someone_blocks(dofs, t, [&](std::size_t k) { return dofs[k].enabled; })) {
          std::snprintf(buffer, sizeof buffer, "duration %.17g but every DOF reaches %.17g", T, t);
          failures.add(kMinimumSeed, i, buffer, line);
        }
      }
    }
  }
  std::printf("[ minimum ] %llu cases, minimum active in %llu, beyond it (blocked) %llu\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(active),
              static_cast<unsigned long long>(blocked));
}

TEST(SynchronizationProperty, Discrete) {
  Failures failures;
  const std::uint64_t n = count();
  std::uint64_t stepped = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    Rng rng(case_seed(kDiscreteSeed, i));
    const std::vector<DofProblem> dofs = random_problems(rng, 1 + i % 4);
    const double cycles[] = {0.001, 0.004, 0.01, 0.1};
    double cycle = cycles[std::uniform_int_distribution<int>(0, 3)(rng)];
    if (chance(rng, 0.3)) cycle = uniform(rng, 1e-4, 0.3);
    SynchronizationOptions o = discrete(cycle);
    if (chance(rng, 0.3)) o.minimum_duration = uniform(rng, 0.0, 10.0);
    const std::string line = batch_line("cycles", dofs, o);
    // The continuous duration with the same minimum.
    const Plan c = plan_with(dofs, with_minimum(o.minimum_duration));
    const Plan p = plan_with(dofs, o);
    if (is_error(c.result) || is_error(p.result)) {
      failures.add(kDiscreteSeed, i,
                   std::string(is_error(c.result) ? c.error.message : p.error.message), line);
      continue;
    }
    const Report r = check_synchronized(dofs, p);
    if (!r.ok()) failures.add(kDiscreteSeed, i, r.str(), line);
    const double T = p.duration(), q = T / cycle;
    char buffer[240];
    if (std::abs(q - std::round(q)) > 1e-9 * std::max(1.0, q)) {
      std::snprintf(buffer, sizeof buffer, "duration %.17g is %.12g cycles of %.17g", T, q, cycle);
      failures.add(kDiscreteSeed, i, buffer, line);
    }
    if (T < c.duration() * (1 - 1e-11)) {
      std::snprintf(buffer, sizeof buffer, "duration %.17g below the continuous %.17g", T,
                    c.duration());
      failures.add(kDiscreteSeed, i, buffer, line);
    }
    // No smaller multiple down to the continuous duration is reachable by every DOF: the first
    // one after the continuous duration and the one before T are probed (the continuous
    // duration itself is the smallest feasible one, so smaller multiples are blocked anyway).
    const long m = std::lround(q);
    const long first = static_cast<long>(std::ceil(c.duration() / cycle * (1 + 1e-9)));
    if (m - 1 >= first) {
      ++stepped;
      for (long k : {first, m - 1}) {
        const double t = static_cast<double>(k) * cycle;
        if (!someone_blocks(dofs, t, [&](std::size_t j) { return dofs[j].enabled; })) {
          std::snprintf(buffer, sizeof buffer,
                        "duration %.17g (%ld cycles), but every DOF reaches %ld cycles", T, m, k);
          failures.add(kDiscreteSeed, i, buffer, line);
        }
      }
    }
  }
  std::printf("[ discrete ] %llu cases, %llu beyond the first multiple\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(stepped));
}

TEST(SynchronizationProperty, PerDof) {
  Failures failures;
  const std::uint64_t n = count();
  std::uint64_t early = 0, blocked = 0;
  for (std::uint64_t i = 0; i < n; ++i) {
    Rng rng(case_seed(kPerDofSeed, i));
    const std::size_t dofs_n = 1 + i % 4;
    std::vector<DofProblem> dofs = random_problems(rng, dofs_n);
    for (DofProblem& d : dofs) {
      if (chance(rng, 0.4)) d.target.v = d.target.a = 0.0;  // still reachable: at rest
      d.enabled = dofs_n == 1 || chance(rng, 0.9);
    }
    std::vector<Synchronization> per_dof(dofs_n);
    for (Synchronization& s : per_dof) {
      s = std::array{
          Synchronization::Time, Synchronization::None,
          Synchronization::TimeIfNecessary}[std::uniform_int_distribution<int>(0, 2)(rng)];
    }
    SynchronizationOptions o;
    if (chance(rng, 0.2)) {
      o.synchronization =
          chance(rng, 0.5) ? Synchronization::TimeIfNecessary : Synchronization::None;
    } else {
      o.per_dof = per_dof;
    }
    const std::string line = batch_line("perdof", dofs, o);
    const Plan p = plan_with(dofs, o);
    if (is_error(p.result)) {
      failures.add(kPerDofSeed, i, p.error.message, line);
      continue;
    }
    const Report r = check_limits(dofs, p);
    if (!r.ok()) failures.add(kPerDofSeed, i, r.str(), line);
    auto synced = [&](std::size_t k) {
      return dofs[k].enabled && is_synchronized(o.of(k), dofs[k]);
    };
    const double T = p.duration();
    const double tol = 1e-9 * std::max(1.0, T);
    double latest = 0.0, longest_minimum = 0.0;
    bool any_synced = false;
    char buffer[200];
    for (std::size_t k = 0; k < dofs_n; ++k) {
      if (!dofs[k].enabled) continue;
      const double own = minimum_duration(dofs[k]);
      const double end = p.profiles[k].duration();
      latest = std::max(latest, end);
      longest_minimum = std::max(longest_minimum, own);
      any_synced = any_synced || synced(k);
      if (synced(k) && std::abs(end - T) > tol) {
        std::snprintf(buffer, sizeof buffer, "synchronized DOF %zu ends at %.17g, not at %.17g", k,
                      end, T);
        failures.add(kPerDofSeed, i, buffer, line);
      }
      if (!synced(k)) {
        if (std::abs(end - own) > 1e-9 * std::max(1.0, own)) {
          std::snprintf(buffer, sizeof buffer,
                        "unsynchronized DOF %zu ends at %.17g, its minimum is %.17g", k, end, own);
          failures.add(kPerDofSeed, i, buffer, line);
        }
        if (end < T - tol) ++early;
      }
    }
    if (std::abs(latest - T) > tol) {
      std::snprintf(buffer, sizeof buffer, "duration %.17g, the latest DOF ends at %.17g", T,
                    latest);
      failures.add(kPerDofSeed, i, buffer, line);
    }
    if (any_synced && T > longest_minimum * (1 + 1e-9) + 1e-12) {
      ++blocked;
      for (double t : {longest_minimum, 0.5 * (longest_minimum + T)}) {
        if (!someone_blocks(dofs, t, synced)) {
          std::snprintf(buffer, sizeof buffer,
                        "duration %.17g but every synchronized DOF reaches %.17g", T, t);
          failures.add(kPerDofSeed, i, buffer, line);
        }
      }
    }
  }
  std::printf("[ per-DOF ] %llu cases, %llu unsynchronized DOFs end early, %llu blocked\n",
              static_cast<unsigned long long>(n), static_cast<unsigned long long>(early),
              static_cast<unsigned long long>(blocked));
}

}  // namespace
}  // namespace steady::otg::testing

namespace steady::otg::testing {
namespace {

// synchronized_duration on sets given directly (the sets of prop-1700017-945370 and -79377,
// property_regressions.jsonl).
template <std::size_t N>
double common_duration(std::array<detail::DofWork, N>& sets, double& raised) {
  return detail::synchronized_duration(
      sets, [](std::size_t) { return true; }, 0.0, SynchronizationOptions{}, raised);
}

template <std::size_t N>
double common_duration(std::array<detail::DofWork, N>& sets) {
  double raised = 0.0;
  const double t = common_duration(sets, raised);
  EXPECT_EQ(raised, HUGE_VAL);
  return t;
}

// A DOF's isolated duration (a unique change) with another DOF's interval starting 3.8e-8 s
// later: within the membership tolerance (1e-7 s, floored at one second) but not within 2e-7
// of 0.112 s relative. The duration is raised to that start, which both sets hold exactly.
TEST(Synchronization, IsolatedDurationIsRaisedToAStartWithinTheWindow) {
  std::array<detail::DofWork, 3> sets;
  sets[0].add(1.9153962575982528e-08, 1.9153965834394643e-08);
  sets[0].add(0.1124874628608476, 0.1124874628608476);
  sets[0].add(0.11248750116883226, HUGE_VAL);
  sets[1].add(1.9153962575982528e-08, 1.9153965834394643e-08);
  sets[1].add(0.11248750116883226, HUGE_VAL);
  sets[2].add(7.6038492506091739e-06, HUGE_VAL);
  EXPECT_EQ(common_duration(sets), 0.11248750116883226);
}

// The sets of DOFs 0 and 1 of prop-1700018-512334 (velocity DOFs whose target lies on the
// start's own arc): the minimum, the arc's end, is an isolated duration every set holds, with
// a second root 2.8e-12 s later. The isolated minimum is planned first; the later start only
// when some DOF has no profile of it.
TEST(Synchronization, AnIsolatedDurationEverySetHoldsIsPlannedFirst) {
  std::array<detail::DofWork, 2> sets;
  for (auto& set : sets) {
    set.add(0.00059100737986625537, 0.00059100737986625537);
    set.add(0.00059100738271356153, 0.00059100738271356153);
    set.add(11541.207133537315, HUGE_VAL);
  }
  double raised = 0.0;
  EXPECT_EQ(common_duration(sets, raised), 0.00059100737986625537);
  EXPECT_EQ(raised, 0.00059100738271356153);
}

// Every DOF at its target (0 feasible), with unique changes of 1e-12 s: 0 is kept, not raised
// to one DOF's change (shorter than the others', longer than a DOF with a large target
// acceleration may arrive early at).
TEST(Synchronization, ZeroHeldByEveryDofIsKept) {
  std::array<detail::DofWork, 3> sets;
  for (int k = 0; k < 2; ++k) {
    sets[k].add(0.0, 0.0);
    sets[k].add(2.3105154850035075e-12, 2.3105154850035075e-12);
    sets[k].add(41622.546709182228, HUGE_VAL);
  }
  sets[2].add(0.0, 0.0);
  sets[2].add(1.008597084882778e-12, 1.008597084882778e-12);
  sets[2].add(18169.269822580191, HUGE_VAL);
  sets[2].early = 7e-14;
  EXPECT_EQ(common_duration(sets), 0.0);
}

// The sets of DOFs 1 and 2 of prop-1700018-600702: DOF 1's unique change of 4.67e-10 s, DOF 2
// at its target (0) whose next duration is its unique change of 7.36e-10 s. Membership takes
// 4.67e-10 s for DOF 2 (within 1e-7 s below its change), yet no duration of the window has
// begun for both: DOF 2 cannot arrive at 4.67e-10 s (0 lies further back than it may arrive
// early), DOF 1 not at 7.36e-10 s. The search goes on past the window, to the first duration
// both sets hold from an interval's start on.
TEST(Synchronization, AWindowBegunNowhereIsPassed) {
  std::array<detail::DofWork, 2> sets;
  sets[0].add(4.6743604045278164e-10, 4.6743604045278164e-10);
  sets[0].add(1050.8182206253673, HUGE_VAL);
  sets[0].early = 1.2524663149285037e-10;
  sets[1].add(0.0, 0.0);
  sets[1].add(7.3606011229731281e-10, 7.3606011229731281e-10);
  sets[1].add(1654.6977779641329, HUGE_VAL);
  sets[1].early = 3.0018780747352927e-10;
  EXPECT_EQ(common_duration(sets), 1654.6977779641329);
}

}  // namespace
}  // namespace steady::otg::testing
