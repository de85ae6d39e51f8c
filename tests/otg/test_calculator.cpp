// Synchronization across DOFs (calculator.cpp): time, phase and none, disabled DOFs and the
// capacity check of calculate(), with hand-derived durations.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr double kTol = 1e-10;

// DOF 0: 0 -> 10, v 2, a 1, j 1: T = 8 (see test_position_solver). DOF 1: 0 -> 2, v 2, a 2,
// j 1: T = 4 (the four-segment triangle). Rest to rest has no blocked interval: with time
// synchronization both last max(8, 4) = 8.
std::vector<DofProblem> two_rest_to_rest() {
  return {make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1), make_dof({0, 0, 0}, {2, 0, 0}, 2, 2, 1)};
}

TEST(Calculator, TimeSynchronization) {
  const auto dofs = two_rest_to_rest();
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 8.0, kTol));
  EXPECT_TRUE(near_rel(p.minimum[0], 8.0, kTol));
  EXPECT_TRUE(near_rel(p.minimum[1], 4.0, kTol));
  EXPECT_EQ(p.summary.limiting_dof, 0u);
  EXPECT_TRUE(near_rel(p.profiles[1].duration(), 8.0, kTol));
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, NoSynchronization) {
  const auto dofs = two_rest_to_rest();
  const Plan p = plan(dofs, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 8.0, kTol));
  EXPECT_TRUE(near_rel(p.profiles[1].duration(), 4.0, kTol));
  // DOF 1 stays at its target after its own 4 s.
  EXPECT_TRUE(state_is(p, 1, 6.0, 2.0, 0.0, 0.0));
  const Report r = check_plan(dofs, Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, PhaseSynchronizationMovesOnAStraightLine) {
  // DOF 1 goes half as far with the same limits: the start and target differences are
  // collinear ((10, 5)), so phase synchronization scales DOF 0's profile by 1/2:
  // p1(t) = p0(t) / 2 at every t, and T = 8 (DOF 0 is limiting; the scaled profile needs
  // half the limits, which DOF 1 has).
  const std::vector<DofProblem> dofs{make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1),
                                     make_dof({0, 0, 0}, {5, 0, 0}, 2, 1, 1)};
  const Plan p = plan(dofs, Synchronization::Phase);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 8.0, kTol));
  for (double t = 0.0; t <= 8.0; t += 0.25) {
    const State s0 = p.at(0, t), s1 = p.at(1, t);
    EXPECT_NEAR(s1.p, s0.p / 2, 1e-9) << "t = " << t;
    EXPECT_NEAR(s1.v, s0.v / 2, 1e-9) << "t = " << t;
    EXPECT_NEAR(s1.a, s0.a / 2, 1e-9) << "t = " << t;
  }
  const Report r = check_plan(dofs, Synchronization::Phase, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, PhaseFallsBackToTimeWhenNotCollinear) {
  // DOF 1 moving at the start: not collinear with DOF 0's (10, 0, 0) -> phase = time: T = 8.
  auto dofs = two_rest_to_rest();
  dofs[1].current.v = 0.3;
  const Plan phase = plan(dofs, Synchronization::Phase);
  const Plan time = plan(dofs, Synchronization::Time);
  ASSERT_EQ(phase.result, Result::Working) << phase.error.message;
  ASSERT_EQ(time.result, Result::Working) << time.error.message;
  EXPECT_TRUE(near_rel(phase.duration(), time.duration(), 1e-12));
  const Report r = check_plan(dofs, Synchronization::Phase, phase);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, DisabledDofKeepsItsStateWithZeroJerk) {
  // DOF 1 disabled, moving at (p 1, v 0.5, a 0.25): it is not driven, its state goes on with
  // zero jerk: at t = 8, p = 1 + 0.5*8 + 0.25*64/2 = 13, v = 0.5 + 0.25*8 = 2.5, a = 0.25.
  // Only DOF 0 decides the duration: 8. (Its limits are still validated: calculator.cpp
  // checks disabled DOFs too, so that they can be enabled later.)
  auto dofs = two_rest_to_rest();
  dofs[1].current = {1.0, 0.5, 0.25};
  dofs[1].enabled = false;
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 8.0, kTol));
  EXPECT_TRUE(state_is(p, 1, 8.0, 13.0, 2.5, 0.25));
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, AllDisabled) {
  auto dofs = two_rest_to_rest();
  dofs[0].enabled = dofs[1].enabled = false;
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 0.0);
}

// Time-synchronized, the limiting DOF's minimum is found and the other's left NaN: a
// profile of the synchronized duration shows it is no longer. minimum_duration() gives it.
TEST(Calculator, MinimaTheSynchronizationDoesNotNeedAreLeftUnknown) {
  const auto dofs = two_rest_to_rest();
  std::vector<Profile> profiles(2);
  std::vector<double> minimum(2, 0.0);
  std::vector<CalculationScratch> scratch(2);
  CalculationSummary summary;
  ErrorInfo error;
  ASSERT_EQ(calculate(dofs, Synchronization::Time, profiles, minimum, scratch, summary, error),
            Result::Working)
      << error.message;
  EXPECT_TRUE(near_rel(summary.duration, 8.0, kTol));
  EXPECT_TRUE(near_rel(minimum[0], 8.0, kTol));
  EXPECT_TRUE(std::isnan(minimum[1]));
  EXPECT_TRUE(near_rel(minimum_duration(dofs[1]), 4.0, kTol));
  // Without synchronization every DOF needs its own.
  ASSERT_EQ(calculate(dofs, Synchronization::None, profiles, minimum, scratch, summary, error),
            Result::Working);
  EXPECT_TRUE(near_rel(minimum[1], 4.0, kTol));
}

// A start below the velocity band, heading into it, with the target above it: the lower
// extremal reaches dp at 1.16 s (a profile that accelerates all the way) and again at a cruise
// at v_min (4.64 s). Step 1 solving the cruise family first took the cruise root for the
// minimum while the start lay outside the band (position_step1.cpp, cruise_likely).
TEST(Calculator, ACruiseAfterAnEarlierRootIsNotTheMinimum) {
  DofProblem d = make_dof({0.0, -0.28042526888624525, 1.0},
                          {0.32300618344351861, 0.78733291289156915, 0.60315063851918538},
                          1.0589602196296153, 1.0, 1.0);
  d.limits.v_min = -0.124857369136035;
  d.limits.a_min = -0.83334129058319728;
  EXPECT_TRUE(near_rel(minimum_duration(d), 1.159960886332692, 1e-12)) << minimum_duration(d);
}

// minimum_duration() of a problem calculate() would reject is NaN, never a number; of a
// disabled DOF 0.
TEST(Calculator, MinimumDurationOfABadProblemIsNaN) {
  DofProblem d = make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1);
  d.limits.j_max = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(minimum_duration(d)));
  d.limits.j_max = -1.0;
  EXPECT_TRUE(std::isnan(minimum_duration(d)));
  d.limits.j_max = 1.0;
  d.target.v = 2.0;  // outside v_max
  EXPECT_TRUE(std::isnan(minimum_duration(d)));
  d.enabled = false;
  EXPECT_EQ(minimum_duration(d), 0.0);
}

TEST(Calculator, TooLittleRoom) {
  const auto dofs = two_rest_to_rest();
  std::vector<Profile> profiles(1);
  std::vector<double> minimum(2);
  std::vector<CalculationScratch> scratch(2);
  CalculationSummary summary;
  ErrorInfo error;
  EXPECT_EQ(calculate(dofs, Synchronization::Time, profiles, minimum, scratch, summary, error),
            Result::ErrorCapacity);
}

TEST(Calculator, SynchronizedDurationSkipsABlockedInterval) {
  // DOF 0 is the blocked case of test_feasible_durations ((0, 1, 0) -> (1, 1, 0), j 1):
  // reachable at 1, not in (1.048, 2 sqrt 2]. DOF 1 is rest to rest with a minimum of exactly
  // 2 and no blocked interval. Time synchronization cannot use 2: T >= 2 sqrt 2.
  const std::vector<DofProblem> dofs{make_dof({0, 1, 0}, {1, 1, 0}, 10, 10, 1),
                                     dof_with_minimum(2.0)};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_GE(p.duration(), 2.0 * std::sqrt(2.0));
  EXPECT_TRUE(near_rel(p.minimum[1], 2.0, 1e-12));
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// prop-21961242-21762: DOF 0 is a ramp to a_max = af and a hold there, whose exact hold is
// (vf - v_ramp) / af = 9.39e-6 s (its minimum 1.6494e-4 s); DOF 1 reaches 1.6420e-4 s. DOF
// 0's trial at 1.6420e-4 s, a hold 7.4e-7 s shorter, ends 1.3e-9 m/s off vf = 9e-8 m/s,
// inside the solvers' floor of 1e-9 m/s (the rounding of 1 m/s), and was taken to show that
// its minimum is no longer: the synchronized duration lay below it.
TEST(Calculator, ATrialWithinTheVelocityFloorAloneShowsNoMinimum) {
  std::vector<DofProblem> dofs(2);
  dofs[0] = make_dof({-0.0058075947543892188, 0.0, -0.00078097982893741578},
                     {-0.0058075947529571265, 9.0366460796873209e-08, 0.0017335785559114249},
                     56.190056088523406, 0.0017335785559114249, 16.165903715209797);
  dofs[1] = make_dof({-0.00094284398845913568, 0.0, -0.00011377788657535022},
                     {-0.00094284398822664023, 1.3897544143505832e-08, 0.00025255825694283799},
                     8.6415222863673655, 0.00025255825694283799, 2.2310293818556208);
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const double m0 = minimum_duration(dofs[0]);
  EXPECT_TRUE(near_rel(m0, 0.00016493772946864988, 1e-12)) << m0;
  EXPECT_GE(p.duration(), m0 * (1.0 - 1e-12)) << p.duration();
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// prop-1700018-512334: two equal velocity DOFs whose target lies on the start's own arc (a
// constant jerk of -j for da / j = 5.9e-4 s), far outside the velocity band. The set is that
// arc's end, an isolated duration, then a second root 2.8e-12 s later, then [11541 s, inf).
// The synchronized duration was raised to the second root, longer than the minimum every DOF
// reaches: the isolated minimum is planned first.
TEST(Calculator, AnIsolatedMinimumEveryDofReachesIsTheDuration) {
  DofProblem d = make_velocity_dof(654018.96720110823, 13.158056008530906, 654018.97497761564,
                                   13.158053313316461, 25.573752223370533, 0.0045603735674700479);
  d.limits.v_max = 83.638845215983366;
  d.limits.v_min = -83.638845215983366;
  const std::vector<DofProblem> dofs{d, d};
  const double m = minimum_duration(d);
  EXPECT_TRUE(near_rel(m, 0.00059100737986625537, 1e-15)) << m;
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), m);
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// prop-1700018-1615623: a DOF whose start's v + a|a|/2j lies 2.5e-9 (relative) beyond v_min,
// and its copy scaled by 1/32 (every duration the same in exact arithmetic). The brake's
// tolerance, floored at 1 m/s, takes the copy's start for inside and brakes the original's:
// the original's minimum is 5.9e-7 s longer. Its trial at the copy's minimum ended 9e-10 m
// off its target (a cruise that much shorter), within the promised precision, and was taken
// to show its minimum no longer. The synchronized duration is no shorter than each minimum.
TEST(Calculator, ATrialWithinThePositionFloorAloneShowsNoMinimum) {
  const DofProblem a =
      make_dof({-0.02351779096802439, 0.15899305807444816, -0.048374203814875567},
               {-0.035983443162619193, 0.00010017898512285637, -0.0033263336067031845},
               0.0015178840117272671, 0.080872237240754319, 0.0072894207841956507);
  DofProblem b = a;
  for (double* x :
       {&b.current.p, &b.current.v, &b.current.a, &b.target.p, &b.target.v, &b.target.a,
        &b.limits.v_max, &b.limits.v_min, &b.limits.a_max, &b.limits.a_min, &b.limits.j_max}) {
    *x *= 0.03125;
  }
  const double m = minimum_duration(a);
  EXPECT_TRUE(near_rel(m, 243.66438104303174, 1e-12)) << m;
  for (const std::vector<DofProblem>& dofs :
       {std::vector<DofProblem>{a, b}, std::vector<DofProblem>{a, a, b}}) {
    const Plan p = plan(dofs, Synchronization::Time);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    EXPECT_GE(p.duration(), m * (1.0 - 1e-12)) << dofs.size();
    const Report r = check_plan(dofs, Synchronization::Time, p);
    EXPECT_TRUE(r.ok()) << r.str();
  }
}

// prop-21961243-7695: DOF 0 is 3e-10 m from its target at -19728 m (84 ulps: not at it by step
// 1's test, its minimum a three-arc move of 3.6e-4 s); DOF 1's minimum is an isolated 1.9e-4
// s. DOF 0's trial at 1.9e-4 s moved 4.9e-11 m, ending 2.6e-10 m off: 1.3e-14 of |p|, so
// within every tolerance relative to the positions, and taken to show its minimum no longer.
// Judged against the motion it is not a profile of 1.9e-4 s.
TEST(Calculator, ATrialIsJudgedAgainstTheMotionNotThePositions) {
  DofProblem a = make_dof({-19728.191919502817, 0.0, 0.0}, {-19728.191919503119, 0.0, 0.0},
                          120.27713013230822, 4657.2608978897333, 215.46445121009586);
  a.limits.v_min = -15.684210443469945;
  a.limits.a_min = -1122.1313229206155;
  const DofProblem b = make_dof({-4.2367894495266688e-08, 0.0, -0.11784026713601423},
                                {-4.2367894495266688e-08, 0.0, 0.0}, 0.0017838923520518003,
                                0.12124754802873997, 1467.1974207648198);
  const double m = minimum_duration(a);
  EXPECT_TRUE(near_rel(m, 0.00035528008928248296, 1e-12)) << m;
  EXPECT_LT(minimum_duration(b), 0.0002);
  for (Synchronization sync : {Synchronization::Time, Synchronization::Phase}) {
    const std::vector<DofProblem> dofs{a, b};
    const Plan p = plan(dofs, sync);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    EXPECT_GE(p.duration(), m * (1.0 - 1e-12));
    const Report r = check_plan(dofs, sync, p);
    EXPECT_TRUE(r.ok()) << r.str();
  }
}

// prop-1700024-17895: DOF 0 is 1.9e-10 m from its target at rest (its minimum 0.01456 s),
// DOF 1's minimum is 0.01417 s. DOF 0's trial at 0.01417 s, 2.6% short, moved 92.5% of the
// way and ended 1.4e-11 m off: within 1e-10 of 1 m, the floor the trial's position test had.
// Judged against the motion itself (1.9e-10 m) it is not a profile of 0.01417 s.
TEST(Calculator, ATrialOfATinyMotionIsJudgedWithoutAFloor) {
  const DofProblem a = make_dof({0.0, -7.9477833153576357e-15, 0.0},
                                {-1.8854363139146789e-10, -7.9477833153576357e-15, 0.0},
                                0.028191820039486559, 5.8926347110067345, 0.0019551840937150951);
  const DofProblem b = make_dof({-0.010000201374532208, 0.0, -3.7247347439824526e-09},
                                {-0.010000201374532208, 0.02150461343753194, 6.1478257884815051},
                                0.045527182730667713, 38.259802939445009, 830.1801178674408);
  const double m = minimum_duration(a);
  EXPECT_TRUE(near_rel(m, 0.014558768531242964, 1e-12)) << m;
  EXPECT_LT(minimum_duration(b), m);
  const std::vector<DofProblem> dofs{a, b};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_GE(p.duration(), m * (1.0 - 1e-12));
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// prop-1700028-70814: two DOFs at rest 7.4e-9 m and 1.4e-9 m from their targets, their
// accelerations at a bound: DOF 0's set {4.18e-4 s} and [8.80e-4 s, inf), DOF 1's {8.09e-4 s}
// and [1.70e-3 s, inf). DOF 1, whose minimum alone was known, was tried at DOF 0's 8.80e-4 s,
// inside its gap, ended 3.1e-10 m off (22% of its motion) and passed within 1e-8 of 1 m: the
// synchronized duration lay in a blocked interval, reached only by tolerance (and so did
// shorter ones). Judged against the motion, the trial works out DOF 1's whole set.
TEST(Calculator, ATrialAfterTheMinimumIsJudgedAgainstTheMotionToo) {
  DofProblem a = make_dof({-0.0049181495500741227, 0.0, 0.37058094284159437},
                          {-0.0049181421198445114, 5.5307895464332688e-06, -0.12411977867973832},
                          13.888538045091662, 0.37058094284159437, 2130.5853430572092);
  a.limits.v_min = -131.11874260569823;
  a.limits.a_min = -0.12411977867973832;
  DofProblem b = make_dof({-0.00095146401813845608, 0.0, 0.019142984763926896},
                          {-0.00095146258068803903, 5.5289891599275461e-07, -0.0064116168898189826},
                          1.3884017038412475, 0.019142984763926899, 56.871341601571345);
  b.limits.v_min = -13.107606074032388;
  b.limits.a_min = -0.0064116168898189826;
  FeasibleDurations set;
  ErrorInfo error;
  ASSERT_EQ(feasible_durations(b, set, error), Result::Working) << error.message;
  ASSERT_EQ(set.size(), 2u);
  const std::vector<DofProblem> dofs{a, b};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), set[1].lo);
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

// prop-1700025-19469: a DOF held at a0 = -a_max for 1235.5 s (a reversal from v_max to v_min
// that ends where it began), then ramped to af over 2.3e-13 s, below its duration's ulp in the
// solver's units (3.15e6 time units), and an exact copy of it. The copy, tried at the first's
// minimum, ended 2.7e-10 m/s^2 off af, beyond the checks' 1e-10; the minimum's own profile
// (step 1's) is exact, and a trial off af now finds it.
TEST(Calculator, ATrialOffTheTargetAccelerationShowsNoMinimum) {
  const DofProblem d = make_dof({0.1740390967288268, 361.3860897144043, -0.5849871362681844},
                                {0.1740390967288268, -361.38608971440436, -0.5849871359195293},
                                361.38608971440436, 0.5849871362681844, 1493.6420952048725);
  const std::vector<DofProblem> dofs{d, d};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_NEAR(p.profiles[k].final_state().a, d.target.a, 1e-10) << k;
  }
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Calculator, SlowCruiseAfterFastRampsEndsExactlyAtItsTarget) {
  // DOF 1 starts at 20-40 m/s with a large acceleration bound, stops within a few
  // centimetres and then, synchronized with DOF 0 (rest to rest over 3e5-9e5 m at 1 m/s),
  // creeps for days at micrometres per second to a target about a metre away. The ramps'
  // segments in SI carry about 1e-16 of 40 m/s of rounding into the creep's velocity, which
  // its 1e6 s turn into 1e-9 m and more: the cruise's velocity is corrected at its start
  // (exactness.cpp, make_position_exact), so the profile integrated as a consumer does ends
  // within the promised 1e-8.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 100; ++n) {
    const double far = 3e5 + 6e5 * u(rng);
    const double v0 = (u(rng) < 0.5 ? -1.0 : 1.0) * (20.0 + 20.0 * u(rng));
    const double p0 = u(rng) - 0.5, pf = u(rng) - 0.5;
    const std::vector<DofProblem> dofs{make_dof({0, 0, 0}, {far, 0, 0}, 1, 1, 1),
                                       make_dof({p0, v0, 0}, {pf, 0, 0}, 50, 1e4, 1e6)};
    const Plan p = plan(dofs, Synchronization::Time);
    const std::string json = to_json_line("creep", dofs, Synchronization::Time);
    ASSERT_EQ(p.result, Result::Working) << p.error.message << json;
    const Report r = check_plan(dofs, Synchronization::Time, p);
    EXPECT_TRUE(r.ok()) << r.str() << json;
    worst = std::max(worst, std::abs(p.profiles[1].final_state().p - pf));
  }
  RecordProperty("worst_final_p_error", std::to_string(worst));
}

}  // namespace
}  // namespace steady::otg::testing
