// Position limits (Limits::p_min, p_max): unit cases with derived numbers, each new error,
// the velocity interface, and a seeded property family that draws problems on purpose where
// the unconstrained optimum leaves the limits.
//
// Count: `--count N` or STEADY_POSLIM_COUNT=N (cases per property test; default 300, the CI share);
// `--seed S` shifts the seeds. A failure prints its seed, index and the JSON line.
// The independent optimality check (a linear program over a fine grid of jerk values finds no
// clearly shorter motion inside) is tests/otg/poslim_lp_check.py.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "steady/otg/generator.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

std::uint64_t g_count = 300;
std::uint64_t g_seed = 0;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Rng = std::mt19937_64;
double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
double normal(Rng& rng, double s) { return std::normal_distribution<double>(0.0, s)(rng); }
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }

DofProblem with_limits(DofProblem d, double p_min, double p_max) {
  d.limits.p_min = p_min;
  d.limits.p_max = p_max;
  return d;
}

// Position range of a profile (dense sampling plus the segment ends: the test's own view).
void sampled_range(const Profile& p, double& lo, double& hi) {
  lo = hi = p.start().p;
  const double T = p.duration();
  for (int i = 0; i <= 4000; ++i) {
    const double x = p.at(T * i / 4000).p;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
}

// ---------------------------------------------------------------------------------------
// Unit cases.

TEST(PositionLimits, InactiveLimitsChangeNothing) {
  // Rest to rest over 1 with v 1, a 1, j 1: the motion stays in [0, 1], so limits at 0 and 1
  // (touched at the ends only) leave the time-optimal motion as it is.
  const DofProblem free = make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1);
  const DofProblem limited = with_limits(free, 0.0, 1.0);
  const Plan a = plan(free), b = plan(limited);
  ASSERT_FALSE(is_error(b.result)) << b.error.message;
  EXPECT_EQ(a.duration(), b.duration());
  EXPECT_TRUE(check_plan(limited, b).ok()) << check_plan(limited, b).str();
}

TEST(PositionLimits, StartTooFastToTurnIsAnError) {
  // From (0, v 1, a 0) with a 1, j 1: the fastest turn ramps a to -1 in 1 s (v 1/2, p 5/6),
  // then holds -1 for 1/2 s until v = 0: p = 5/6 + 1/2 * 1/2 - 1/2 * 1/4 = 23/24. Every motion
  // passes 23/24 (its velocity is never below the fastest turn's), so max_position 0.95 is an
  // error naming DOF 0 and max_position; 0.96 leaves room.
  const DofProblem d = make_dof({0, 1, 0}, {0, 0, 0}, 2, 1, 1);
  const Plan bad = plan(with_limits(d, -10, 0.95));
  EXPECT_EQ(bad.result, Result::ErrorPositionLimits);
  EXPECT_EQ(bad.error.dof, 0);
  EXPECT_EQ(bad.error.value, 0.95);
  EXPECT_NE(std::strstr(bad.error.message, "max_position"), nullptr) << bad.error.message;
  const DofProblem ok = with_limits(d, -10, 0.96);
  const Plan good = plan(ok);
  ASSERT_FALSE(is_error(good.result)) << good.error.message;
  EXPECT_TRUE(check_plan(ok, good).ok()) << check_plan(ok, good).str();
  double lo, hi;
  sampled_range(good.profiles[0], lo, hi);
  EXPECT_LE(hi, 0.96 + 1e-9);
  EXPECT_GE(hi, 23.0 / 24.0 - 1e-6);  // no motion turns sooner (sampled: within 1e-6)
}

TEST(PositionLimits, TargetReachedOnlyFromBeyondIsAnError) {
  // Arriving at rest with a = -1 (a 1, j 1): going back in time the acceleration rises to 1
  // at most as fast as +1 per second, so 2 s before the arrival every motion was at or below
  // p_f - 2^2/2 + 2^3/6 = p_f - 2/3. With min_position p_f - 1/2 that is beyond the limit.
  const DofProblem d = make_dof({0, 0, 0}, {0, 0, -1}, 2, 1, 1);
  const Plan bad = plan(with_limits(d, -0.5, 10));
  EXPECT_EQ(bad.result, Result::ErrorPositionLimits);
  EXPECT_EQ(bad.error.dof, 0);
  EXPECT_EQ(bad.error.value, -0.5);
  EXPECT_NE(std::strstr(bad.error.message, "min_position"), nullptr) << bad.error.message;
  // With min_position -0.7 the dip fits: a motion exists and keeps the limit.
  const DofProblem ok = with_limits(d, -0.7, 10);
  const Plan good = plan(ok);
  ASSERT_FALSE(is_error(good.result)) << good.error.message;
  EXPECT_TRUE(check_plan(ok, good).ok()) << check_plan(ok, good).str();
  double lo, hi;
  sampled_range(good.profiles[0], lo, hi);
  EXPECT_GE(lo, -0.7 - 1e-9);
  EXPECT_LE(lo, -2.0 / 3.0 + 1e-6);
}

TEST(PositionLimits, ForcedFirstTurnIsDecided) {
  // From (0, v 1, a -2) with j 1 (v_max, a_max 10): a^2 = 4 > 2 j v = 2, so the velocity
  // reaches zero whatever the jerk (a forced turn). The latest turn (jerk +1) comes at
  // t = 2 - sqrt(2) with a = -sqrt(2) and p = 0.276; every forced turn is at or below it with
  // |a| >= sqrt(2), so the motion then passes at least rho = 2 * 2^(3/2) / 3 = 1.886 below it
  // before its velocity can be zero again (a turn or rest). A target at rest at -1 is 1.276
  // below: reached only after a turn below -1.61, so min_position -1.5 leaves no motion (a
  // proven error; the envelope test proves this one too); -10 leaves room.
  const DofProblem d = make_dof({0, 1, -2}, {-1, 0, 0}, 10, 10, 1);
  const Plan bad = plan(with_limits(d, -1.5, 10));
  EXPECT_EQ(bad.result, Result::ErrorPositionLimits);
  EXPECT_EQ(bad.error.dof, 0);
  EXPECT_NE(std::strstr(bad.error.message, "must pass"), nullptr) << bad.error.message;
  const DofProblem ok = with_limits(d, -10, 10);
  const Plan good = plan(ok);
  ASSERT_FALSE(is_error(good.result)) << good.error.message;
  EXPECT_TRUE(check_plan(ok, good).ok()) << check_plan(ok, good).str();
  double lo, hi;
  sampled_range(good.profiles[0], lo, hi);
  EXPECT_LE(lo, 0.276 - 1.886 + 1e-6);  // its second turn is at least rho below the first
}

TEST(PositionLimitsRegression, BrakeStartAndForcedTurnOfTheFamily) {
  // The property family's undecided cases on main 17cedc1 (seed 7001): index 6 starts with a
  // brake (a -0.88 with j 0.1 drives the velocity to -3.9 against v_max 1.73), whose end
  // lies just inside min_position, and every motion from there passes it; index 153 starts
  // with a forced turn (v 0.36, a -0.66, j 0.22) 0.094 below max_position. Both proven now
  // (the LP check finds no motion inside at 1 to 8 times the unconstrained duration).
  struct Case {
    State current, target;
    double v_max, a_max, j_max, p_min, p_max;
    const char* named;
  };
  const Case cases[] = {{{7.013672592789658, 0, -0.8841772715125344},
                         {0.019623694092040938, 0, 0.3413785919957433},
                         1.7289420490895493,
                         8.60782238766831,
                         0.10125553191982373,
                         -37.940850230153856,
                         7.042362355750974,
                         "must pass min_position"},
                        {{0.4200486784130593, 0.361075784714312, -0.6629406661078192},
                         {0.10954194470814056, 0, 0},
                         14.053847551135174,
                         13.564592484094065,
                         0.22375145805457058,
                         -1.5827818898901813,
                         0.5136885413843769,
                         "must pass max_position"}};
  for (const Case& c : cases) {
    const DofProblem d =
        with_limits(make_dof(c.current, c.target, c.v_max, c.a_max, c.j_max), c.p_min, c.p_max);
    const Plan p = plan(d);
    EXPECT_EQ(p.result, Result::ErrorPositionLimits);
    EXPECT_NE(std::strstr(p.error.message, c.named), nullptr) << p.error.message;
  }
}

TEST(PositionLimitsRegression, MinimumDurationThroughRestWithATurnAtTheLimit) {
  // MinimumDurationKeepsTheLimits, seed shift 5, index 641, DOF 2 alone: its own shortest
  // motion takes 4.52 s; at the minimum duration 10.08 s it is planned through rest, whose
  // last piece turns at max_position. That turn, reached to the pieces' arrival tolerance,
  // lay 1.0e-9 above the limit, so the composed motion failed its check and no duration up to
  // 22.6 s was found; the turns pulled inside by 8 arrival tolerances give one at 10.08 s.
  const DofProblem d =
      with_limits(make_dof({-0.65796821763128543, 0.59633202424532938, -0.002857661813702797},
                           {-0.44193941249832608, -1.1875882594953568, -0.73571781414487847},
                           16.70662247561652, 14.803580927937212, 2.4287075073305227),
                  -0.91398377448851087, 0.072163094888544374);
  const Plan free = plan(d);
  ASSERT_FALSE(is_error(free.result)) << free.error.message;
  EXPECT_NEAR(free.duration(), 4.5218336880200019, 1e-9);
  SynchronizationOptions options;
  options.minimum_duration = 10.084062565534525;
  Plan p;
  p.profiles.resize(1);
  p.minimum.assign(1, 0.0);
  p.feasible.resize(1);
  p.result = calculate(std::span<const DofProblem>(&d, 1), options, p.profiles, p.minimum,
                       p.feasible, p.summary, p.error);
  ASSERT_FALSE(is_error(p.result)) << p.error.message;
  EXPECT_NEAR(p.duration(), options.minimum_duration, 1e-9);
  p.minimum[0] = std::nan("");
  const Report r = check_plan(std::vector<DofProblem>{d}, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
  double lo, hi;
  sampled_range(p.profiles[0], lo, hi);
  EXPECT_LE(hi, d.limits.p_max + 1e-9);
  EXPECT_GE(lo, d.limits.p_min - 1e-9);
}

TEST(PositionLimits, InvalidLimitsAreErrors) {
  const DofProblem d = make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1);
  Plan p = plan(with_limits(d, 2, 1));  // min above max
  EXPECT_EQ(p.result, Result::ErrorPositionLimits);
  p = plan(with_limits(d, 0.5, 2));  // current position below min_position
  EXPECT_EQ(p.result, Result::ErrorPositionLimits);
  EXPECT_EQ(p.error.value, 0.0);
  p = plan(with_limits(d, -1, 0.5));  // target above max_position
  EXPECT_EQ(p.result, Result::ErrorPositionLimits);
  EXPECT_EQ(p.error.value, 1.0);
  p = plan(with_limits(d, std::nan(""), 2));
  EXPECT_EQ(p.result, Result::ErrorNonFinite);
  EXPECT_STREQ(to_string(Result::ErrorPositionLimits), "error_position_limits");
}

TEST(PositionLimits, OvershootIsCutAtTheLimit) {
  // A start heading down past min_position -1.47 and a target it must approach from above
  // (arriving with v < 0): the unconstrained optimum (3.352 s) turns below -1.47; inside, the
  // motion turns at the limit (v = 0 there) and comes back. An independent linear program
  // over 240 constant-jerk steps (tests/otg/poslim_lp_check.py; node constraints only) finds
  // motions inside down to 4.111 s and none at 4.110 s; the touch family gives 4.1303 s.
  DofProblem d = make_dof({-0.18020453994385593, -1.7183557787166184, 0.001860426483128421},
                          {-0.89696655225301, -0.5717246762422751, 0.0}, 5.853876014623062,
                          12.216590436243566, 2.711244310428424);
  const Plan a = plan(d);
  ASSERT_FALSE(is_error(a.result));
  EXPECT_NEAR(a.duration(), 3.3522026647886327, 1e-9);
  d.limits.p_min = -1.4703844977573188;
  d.limits.p_max = 0.0225569515913841;
  const Plan b = plan(d);
  ASSERT_FALSE(is_error(b.result)) << b.error.message;
  EXPECT_TRUE(check_plan(d, b).ok()) << check_plan(d, b).str();
  EXPECT_GE(b.duration(), 4.110);
  EXPECT_LE(b.duration(), 4.111 * 1.005);
  double lo, hi;
  sampled_range(b.profiles[0], lo, hi);
  EXPECT_GE(lo, d.limits.p_min - 1e-9);
  EXPECT_NEAR(lo, d.limits.p_min, 1e-6);  // it touches the limit
}

TEST(PositionLimits, VelocityInterfaceStopsAtTheLimit) {
  // A velocity DOF from rest to v 1 (a 1, j 1) passes p 1 after 2 s (1 s of ramps: p 1/6 +
  // ... ); with max_position 0.5 it stops at rest at 0.5 instead.
  DofProblem d = make_velocity_dof(0, 0, 1, 0, 1, 1);
  d.limits.p_max = 0.5;
  const DofProblem pair[] = {d, make_dof({0, 0, 0}, {4, 0, 0}, 1, 1, 1)};
  const Plan p = plan(pair);
  ASSERT_FALSE(is_error(p.result)) << p.error.message;
  double lo, hi;
  sampled_range(p.profiles[0], lo, hi);
  EXPECT_LE(hi, 0.5 + 1e-9);
  const State end = p.profiles[0].at(p.duration());
  EXPECT_NEAR(end.p, 0.5, 1e-9);
  EXPECT_NEAR(end.v, 0.0, 1e-9);
  EXPECT_NEAR(end.a, 0.0, 1e-9);
  EXPECT_NEAR(p.profiles[0].duration(), p.duration(), 1e-9);
}

TEST(PositionLimits, VelocityInterfaceStopsAtTheLimitAfterItsEnd) {
  // From rest to v 0.5 (a 1, j 1): two ramps of sqrt(0.5) s, p 0.5 sqrt(2) / 2 at the end,
  // inside max_position 2; after its end the DOF would go on at 0.5 and pass 2. It cruises at
  // 0.5 instead and stops at rest at 2: ramps 2 sqrt(0.5) s each way (0.35355339 each), the
  // rest (2 - 0.70710678) / 0.5 = 2.58578644 s of cruise: 5.41421356 s.
  DofProblem d = make_velocity_dof(0, 0, 0.5, 0, 1, 1);
  d.limits.p_max = 2.0;
  const Plan p = plan(std::span<const DofProblem>(&d, 1));
  ASSERT_FALSE(is_error(p.result)) << p.error.message;
  double lo, hi;
  sampled_range(p.profiles[0], lo, hi);
  EXPECT_LE(hi, 2.0 + 1e-9);
  const State end = p.profiles[0].final_state();
  EXPECT_NEAR(end.p, 2.0, 1e-9);
  EXPECT_NEAR(end.v, 0.0, 1e-9);
  EXPECT_NEAR(end.a, 0.0, 1e-9);
  EXPECT_NEAR(p.duration(), 4.0 * std::sqrt(0.5) + (2.0 - std::sqrt(0.5)) / 0.5, 1e-9);
  double v_hi = 0.0;
  for (int i = 0; i <= 2000; ++i)
    v_hi = std::max(v_hi, p.profiles[0].at(p.duration() * i / 2000).v);
  EXPECT_LE(v_hi, 0.5 + 1e-9);
  // A final velocity away from the only limit: the plan without it (2 sqrt(0.5) s).
  d.limits.p_max = kInf;
  d.limits.p_min = -1.0;
  const Plan away = plan(std::span<const DofProblem>(&d, 1));
  ASSERT_FALSE(is_error(away.result)) << away.error.message;
  EXPECT_NEAR(away.duration(), 2.0 * std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(away.profiles[0].final_state().v, 0.5, 1e-12);
  // A final acceleration towards a limit passes it too (v 0, a 0.5 at the end: the velocity
  // grows without bound afterwards): the DOF stops at p_min -1 instead of drifting below it.
  DofProblem down = make_velocity_dof(0, 0, 0, -0.5, 1, 1);
  down.limits.p_min = -1.0;
  const Plan pd = plan(std::span<const DofProblem>(&down, 1));
  ASSERT_FALSE(is_error(pd.result)) << pd.error.message;
  sampled_range(pd.profiles[0], lo, hi);
  EXPECT_GE(lo, -1.0 - 1e-9);
  EXPECT_NEAR(pd.profiles[0].final_state().p, -1.0, 1e-9);
  EXPECT_NEAR(pd.profiles[0].final_state().v, 0.0, 1e-9);
  // Its speed bound: what a 0.5 gains over the metre left, sqrt(0.5); a few seconds, not the
  // crawl of a zero bound.
  EXPECT_LT(pd.duration(), 10.0);
}

TEST(PositionLimits, SynchronizedVelocityStopRestsAtItsOwnStopPoint) {
  // Two velocity DOFs to rest, time-synchronized: DOF 1 (v 1, a 0.5) needs 2.0025 s, DOF 0
  // (v 0.5, a 5, j 200) stops in 0.125 s after v^2/2a + v a/2j = 0.03125. Stretched to 2 s
  // without limits it drifts 0.5 far; with max_position 0.05 it stops at 0.03125 and rests
  // there until the end. The velocity interface ignores target_position (set to 0.02 here,
  // which the DOF must not go to; it did before).
  DofProblem d = make_velocity_dof(0.5, 0, 0, 0, 5, 200);
  d.target.p = 0.02;
  const DofProblem free_pair[] = {d, make_velocity_dof(1, 0, 0, 0, 0.5, 200)};
  const Plan unlimited = plan(free_pair);
  ASSERT_FALSE(is_error(unlimited.result)) << unlimited.error.message;
  EXPECT_GT(unlimited.profiles[0].final_state().p, 0.05);  // the stretched stop leaves
  d.limits.p_min = -1.0;
  d.limits.p_max = 0.05;
  const DofProblem pair[] = {d, free_pair[1]};
  const Plan p = plan(pair);
  ASSERT_FALSE(is_error(p.result)) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), unlimited.duration(), 1e-12));
  EXPECT_TRUE(near_rel(p.profiles[0].duration(), p.duration(), 1e-12));
  // Its own stop, then at rest: never further than the stop point, never back.
  const PositionExtrema e = p.profiles[0].position_extrema();
  EXPECT_TRUE(near_rel(e.p_max, 0.03125, 1e-9)) << e.p_max;
  EXPECT_GE(e.p_min, 0.0);
  const State stopped = p.profiles[0].at(0.125);
  EXPECT_TRUE(near_rel(stopped.p, 0.03125, 1e-9)) << stopped.p;
  EXPECT_NEAR(stopped.v, 0.0, 1e-12);
  const State end = p.profiles[0].at(p.duration());
  EXPECT_TRUE(near_rel(end.p, 0.03125, 1e-9)) << end.p;
  EXPECT_NEAR(end.v, 0.0, 1e-12);
  EXPECT_NEAR(end.a, 0.0, 1e-12);
}

TEST(PositionLimits, AccelerationLimitedDof) {
  // Unbounded jerk, a 1: from (0, v 1) the fastest turn holds a = -1 from the start, so every
  // motion passes v^2 / 2a = 1/2. max_position 0.45 cannot be kept; with 0.5 (plus a rounding)
  // the time-optimal motion itself stays inside.
  DofProblem d = make_dof({0, 1, 0}, {0, 0, 0}, 2, 1, HUGE_VAL);
  const Plan bad = plan(with_limits(d, -10, 0.45));
  EXPECT_EQ(bad.result, Result::ErrorPositionLimits);
  EXPECT_EQ(bad.error.dof, 0);
  const DofProblem ok = with_limits(d, -10, 0.5 + 1e-12);
  const Plan good = plan(ok);
  ASSERT_FALSE(is_error(good.result)) << good.error.message;
  // (check_plan does not take a stepped profile: its own extrema and final state instead.)
  const PositionExtrema e = good.profiles[0].position_extrema();
  EXPECT_LE(e.p_max, 0.5 + 1e-9);
  const State end = good.profiles[0].final_state();
  EXPECT_NEAR(end.p, 0.0, 1e-9);
  EXPECT_NEAR(end.v, 0.0, 1e-9);
  EXPECT_EQ(good.duration(), plan(d).duration());
}

TEST(PositionLimits, GeneratorAndInput) {
  Generator<2> g{0.001};
  InputParameters<2> in;
  in.current_position = {0, 0};
  in.current_velocity = {1, 0};
  in.target_position = {0, 1};
  in.max_velocity = {2, 1};
  in.max_acceleration = {1, 1};
  in.max_jerk = {1, 1};
  in.min_position = InputParameters<2>::Vector{-10, -10};
  in.max_position = InputParameters<2>::Vector{0.95, 10};
  OutputParameters<2> out;
  EXPECT_EQ(g.update(in, out), Result::ErrorPositionLimits);  // 23/24 > 0.95 (above)
  (*in.max_position)[0] = 1.0;
  ASSERT_FALSE(is_error(g.update(in, out))) << g.error().message;
  // Followed cycle by cycle, the motion keeps the limit.
  double hi = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Result r = g.update(in, out);
    ASSERT_FALSE(is_error(r)) << g.error().message;
    hi = std::max(hi, out.new_position[0]);
    out.pass_to_input(in);
    if (r == Result::Finished) break;
  }
  EXPECT_LE(hi, 1.0 + 1e-9);
}

// ---------------------------------------------------------------------------------------
// Property family: the unconstrained optimum leaves the limits.

// The extremes every motion from s passes: the peak of the integral of max(a0 - j t, a_min)
// (where its velocity turns from + to -) and, mirrored, the trough of that of
// min(a0 + j t, a_max). In closed form: during the ramp v = v0 + a0 t - j t^2 / 2 is zero at
// its larger root; after the ramp (t1 = (a0 - a_min) / j) at t1 - v1 / a_min.
double forced_peak(State s, double a_min, double j) {
  const double t1 = (s.a - a_min) / j;
  const double disc = s.a * s.a + 2 * j * s.v;
  if (disc < 0) return s.p;  // the velocity is never positive
  const double t = (s.a + std::sqrt(disc)) / j;
  if (t <= 0) return s.p;
  if (t <= t1) return integrate(s, -j, t).p;
  const State x = integrate(s, -j, t1);
  return std::max(s.p, integrate(x, 0, -x.v / a_min).p);
}

void forced_extremes(const State& s, const Limits& l, double& lo, double& hi) {
  hi = forced_peak(s, std::min(l.a_min, s.a), l.j_max);
  lo = -forced_peak({-s.p, -s.v, -s.a}, std::min(-l.a_max, -s.a), l.j_max);
}

struct Drawn {
  std::vector<DofProblem> dofs;
  double unconstrained{0.0};
};

// One DOF as the oracle's random category draws it, with position limits cutting into the
// unconstrained optimum's range (between what every motion must pass and that range), on
// at least one side. False when the draw has no such cut.
bool draw_dof(Rng& rng, DofProblem& d) {
  d = {};
  const double vf = chance(rng, 0.7) ? normal(rng, 0.8) : 0.0;
  const double af = chance(rng, 0.6) ? normal(rng, 0.8) : 0.0;
  d.limits.v_max = uniform(rng, 0.08, 16) + std::abs(vf);
  d.limits.v_min = -d.limits.v_max;
  d.limits.a_max = uniform(rng, 0.08, 16) + std::abs(af);
  d.limits.a_min = -d.limits.a_max;
  d.limits.j_max = uniform(rng, 0.08, 16);
  const Limits& l = d.limits;
  if (af < 0 && vf + af * af / (2 * l.j_max) > l.v_max) return false;
  if (af > 0 && vf - af * af / (2 * l.j_max) < l.v_min) return false;
  d.current = {normal(rng, 4), chance(rng, 0.9) ? normal(rng, 0.8) : 0.0,
               chance(rng, 0.8) ? normal(rng, 0.8) : 0.0};
  d.target = {normal(rng, 4), vf, af};
  if (std::abs(d.current.v) > l.v_max || std::abs(d.current.a) > l.a_max) return false;
  const Plan free = plan(d);
  if (is_error(free.result)) return false;
  double lo, hi;
  sampled_range(free.profiles[0], lo, hi);
  double f_lo, f_hi, b_lo, b_hi;
  forced_extremes(d.current, l, f_lo, f_hi);
  forced_extremes({d.target.p, -d.target.v, d.target.a}, l, b_lo, b_hi);
  const double need_hi = std::max({d.current.p, d.target.p, f_hi, b_hi});
  const double need_lo = std::min({d.current.p, d.target.p, f_lo, b_lo});
  const bool cut_hi = hi - need_hi > 1e-3, cut_lo = need_lo - lo > 1e-3;
  if (!cut_hi && !cut_lo) return false;
  d.limits.p_max = cut_hi ? need_hi + uniform(rng, 0, 1) * (hi - need_hi)
                          : (chance(rng, 0.3) ? kInf : hi + uniform(rng, 0, 1));
  d.limits.p_min = cut_lo ? need_lo - uniform(rng, 0, 1) * (need_lo - lo)
                          : (chance(rng, 0.3) ? -kInf : lo - uniform(rng, 0, 1));
  return true;
}

std::string json_of(const std::vector<DofProblem>& dofs, std::uint64_t seed, std::uint64_t i) {
  return to_json_line("poslim-" + std::to_string(seed) + "-" + std::to_string(i), dofs,
                      Synchronization::Time);
}

struct Tally {
  std::uint64_t ok = 0, proven = 0, not_found = 0, failed = 0;
  // Planned with the duration of the slowest DOF's own shortest motion inside: no common
  // duration can be shorter than that DOF's (the shortest the search shows).
  std::uint64_t at_slowest = 0;
  std::string shown;
  void fail(const std::string& what, const std::vector<DofProblem>& dofs, std::uint64_t seed,
            std::uint64_t i) {
    if (++failed <= 8)
      shown += "  seed " + std::to_string(seed) + " index " + std::to_string(i) + ": " + what +
               "\n  " + json_of(dofs, seed, i) + "\n";
  }
};

void run_family(std::size_t n_dofs, std::uint64_t base_seed, Tally& t) {
  const std::uint64_t seed = base_seed + g_seed;
  Rng rng;
  for (std::uint64_t i = 0; i < g_count; ++i) {
    rng.seed(seed * 0x9E3779B97F4A7C15ull + i);
    std::vector<DofProblem> dofs(n_dofs);
    for (DofProblem& d : dofs) {
      while (!draw_dof(rng, d)) {
      }
    }
    std::vector<DofProblem> free = dofs;
    for (DofProblem& d : free) d.limits.p_min = -kInf, d.limits.p_max = kInf;
    const Plan u = plan(free);
    const Plan p = plan(dofs);
    if (p.result == Result::ErrorPositionLimits) {
      const bool proven = std::strstr(p.error.message, "must pass") != nullptr;
      ++(proven ? t.proven : t.not_found);
      // STEADY_POSLIM_DUMP=F appends the problems without a motion to F (all of them with
      // STEADY_POSLIM_DUMP_ALL=1, else the not found ones), for tests/otg/poslim_lp_check.py.
      if (const char* f = std::getenv("STEADY_POSLIM_DUMP");
          f && (!proven || std::getenv("STEADY_POSLIM_DUMP_ALL"))) {
        if (FILE* out = std::fopen(f, "a")) {
          std::fprintf(out, "%s\n", json_of(dofs, seed, i).c_str());
          std::fclose(out);
        }
      }
      continue;
    }
    if (is_error(p.result)) {
      t.fail(std::string(to_string(p.result)) + ": " + p.error.message, dofs, seed, i);
      continue;
    }
    ++t.ok;
    // STEADY_POSLIM_DUMP_OK=F appends the problems with a motion to F (for the bench).
    if (const char* f = std::getenv("STEADY_POSLIM_DUMP_OK")) {
      if (FILE* out = std::fopen(f, "a")) {
        std::fprintf(out, "%s\n", json_of(dofs, seed, i).c_str());
        std::fclose(out);
      }
    }
    const Report r = check_plan(dofs, Synchronization::Time, p);
    if (!r.ok()) t.fail(r.str(), dofs, seed, i);
    double slowest = 0.0;
    for (double m : p.minimum) slowest = std::max(slowest, m);
    if (p.duration() <= slowest * (1 + 1e-12)) ++t.at_slowest;
    // No motion inside is shorter than the unconstrained optimum.
    if (p.duration() < u.duration() * (1 - 1e-9)) {
      t.fail("shorter than the unconstrained optimum", dofs, seed, i);
    }
    for (std::size_t k = 0; k < n_dofs; ++k) {
      double lo, hi;
      sampled_range(p.profiles[k], lo, hi);
      const double tol = 1e-8 * std::max({1.0, std::abs(lo), std::abs(hi)});
      if (hi > dofs[k].limits.p_max + tol || lo < dofs[k].limits.p_min - tol) {
        t.fail("sampled position outside the limits", dofs, seed, i);
      }
    }
  }
}

// A proven error must be one: the envelope argument checked by the test's own integration.
// (Covered in the family by construction: limits at or beyond what every motion passes; a
// proven error is then the target's reachability within the envelopes, which the family does
// not decide independently, so proven errors are only counted.)

TEST(PositionLimitsProperty, OneDofLeavesTheLimits) {
  Tally t;
  run_family(1, 7001, t);
  std::printf(
      "[ poslim   ] 1 DOF: %llu cases: %llu ok, %llu proven infeasible, %llu not found, "
      "%llu failed\n",
      static_cast<unsigned long long>(g_count), static_cast<unsigned long long>(t.ok),
      static_cast<unsigned long long>(t.proven), static_cast<unsigned long long>(t.not_found),
      static_cast<unsigned long long>(t.failed));
  EXPECT_EQ(t.failed, 0u) << t.shown;
  EXPECT_GE(t.ok, g_count / 4);
  // Every case is decided: a motion inside or a proven error (STEADY_POSLIM_DUMP=F writes
  // the others).
  EXPECT_EQ(t.not_found, 0u);
}

// Velocity-interface DOFs between two finite limits: every motion found stays inside up to
// its end and does not drift out afterwards (zero jerk from its final state): it ends at its
// target velocity when that keeps it inside for ever (v = a = 0), else at rest at a limit.
TEST(PositionLimitsProperty, VelocityInterfaceKeepsTheLimitsForEver) {
  Rng rng;
  std::uint64_t ok = 0, errors = 0, proven_errors = 0, stopped = 0;
  std::string shown;
  int failed = 0;
  for (std::uint64_t i = 0; i < g_count; ++i) {
    rng.seed((7005 + g_seed) * 0x9E3779B97F4A7C15ull + i);
    const double a_max = uniform(rng, 0.08, 16), j_max = uniform(rng, 0.08, 16);
    const double a0 = chance(rng, 0.8) ? std::clamp(normal(rng, 0.8), -a_max, a_max) : 0.0;
    const double vf = chance(rng, 0.7) ? normal(rng, 0.8) : 0.0;
    const double af = chance(rng, 0.3) ? std::clamp(normal(rng, 0.8), -a_max, a_max) : 0.0;
    DofProblem d =
        make_velocity_dof(chance(rng, 0.9) ? normal(rng, 0.8) : 0.0, a0, vf, af, a_max, j_max);
    d.current.p = normal(rng, 4);
    d.limits.p_min = d.current.p - uniform(rng, 0.2, 6);
    d.limits.p_max = d.current.p + uniform(rng, 0.2, 6);
    const Plan p = plan(std::span<const DofProblem>(&d, 1));
    if (p.result == Result::ErrorPositionLimits) {
      ++errors;
      if (std::strstr(p.error.message, "must pass")) ++proven_errors;
      continue;
    }
    auto fail = [&](const std::string& why) {
      if (++failed <= 4) shown += "  index " + std::to_string(i) + ": " + why + "\n";
    };
    if (is_error(p.result)) {
      fail(std::string(to_string(p.result)) + ": " + p.error.message);
      continue;
    }
    ++ok;
    double lo, hi;
    sampled_range(p.profiles[0], lo, hi);
    const double tol = 1e-8 * std::max({1.0, std::abs(lo), std::abs(hi)});
    if (hi > d.limits.p_max + tol || lo < d.limits.p_min - tol) fail("outside the limits");
    const State e = p.profiles[0].final_state();
    const bool at_rest = std::abs(e.v) <= 1e-9 && std::abs(e.a) <= 1e-9;
    if (!at_rest) {
      fail("ends moving (v " + std::to_string(e.v) + ", a " + std::to_string(e.a) +
           "): it drifts out of the limits after its end");
    } else if (!(vf == 0.0 && af == 0.0)) {
      ++stopped;
      if (std::abs(e.p - d.limits.p_max) > tol && std::abs(e.p - d.limits.p_min) > tol)
        fail("stopped away from a limit");
    }
  }
  std::printf(
      "[ poslim   ] velocity DOFs: %llu cases: %llu ok (%llu stopped at a limit), %llu "
      "errors (%llu proven), %d failed\n",
      static_cast<unsigned long long>(g_count), static_cast<unsigned long long>(ok),
      static_cast<unsigned long long>(stopped), static_cast<unsigned long long>(errors),
      static_cast<unsigned long long>(proven_errors), failed);
  EXPECT_EQ(failed, 0) << shown;
  EXPECT_GE(stopped, g_count / 4);
}

// A minimum duration above the limited plan's: every DOF is planned at that longer duration,
// which must keep the limits too (a profile of more time may swing further out).
TEST(PositionLimitsProperty, MinimumDurationKeepsTheLimits) {
  Rng rng;
  std::uint64_t ok = 0, longer = 0, not_found = 0;
  std::string shown;
  int failed = 0;
  for (std::uint64_t i = 0; i < g_count; ++i) {
    rng.seed((7007 + g_seed) * 0x9E3779B97F4A7C15ull + i);
    std::vector<DofProblem> dofs(3);
    for (DofProblem& d : dofs) {
      while (!draw_dof(rng, d)) {
      }
    }
    const Plan first = plan(dofs);
    if (is_error(first.result)) continue;
    SynchronizationOptions options;
    options.minimum_duration = first.duration() * uniform(rng, 1.0, 2.5);
    Plan p;
    p.profiles.resize(3);
    p.minimum.assign(3, 0.0);
    p.feasible.resize(3);
    p.result = calculate(dofs, options, p.profiles, p.minimum, p.feasible, p.summary, p.error);
    if (p.result == Result::ErrorPositionLimits) {
      ++not_found;  // no motion inside of a duration at or above the minimum found
      if (std::getenv("STEADY_POSLIM_SHOW")) {
        std::printf("  not found %llu: %s (min %.17g)\n  %s\n", static_cast<unsigned long long>(i),
                    p.error.message, options.minimum_duration, json_of(dofs, 7007, i).c_str());
      }
      continue;
    }
    auto fail = [&](const std::string& why) {
      if (++failed <= 4)
        shown +=
            "  index " + std::to_string(i) + ": " + why + "\n  " + json_of(dofs, 7007, i) + "\n";
    };
    if (is_error(p.result)) {
      fail(std::string(to_string(p.result)) + ": " + p.error.message);
      continue;
    }
    ++ok;
    if (p.duration() < options.minimum_duration * (1 - 1e-9)) fail("shorter than the minimum");
    if (p.duration() > options.minimum_duration * (1 + 1e-9)) ++longer;
    for (std::size_t k = 0; k < 3; ++k) p.minimum[k] = std::nan("");
    const Report r = check_plan(dofs, Synchronization::Time, p);
    if (!r.ok()) fail(r.str());
    for (std::size_t k = 0; k < 3; ++k) {
      double lo, hi;
      sampled_range(p.profiles[k], lo, hi);
      const double tol = 1e-8 * std::max({1.0, std::abs(lo), std::abs(hi)});
      if (hi > dofs[k].limits.p_max + tol || lo < dofs[k].limits.p_min - tol)
        fail("sampled position outside the limits");
    }
  }
  std::printf(
      "[ poslim   ] minimum duration, 3 DOFs: %llu ok (%llu beyond the minimum), %llu "
      "not found, %d failed\n",
      static_cast<unsigned long long>(ok), static_cast<unsigned long long>(longer),
      static_cast<unsigned long long>(not_found), failed);
  EXPECT_EQ(failed, 0) << shown;
}

TEST(PositionLimitsProperty, ThreeDofsSynchronized) {
  Tally t;
  run_family(3, 7003, t);
  std::printf(
      "[ poslim   ] 3 DOFs: %llu cases: %llu ok (%llu at the slowest DOF's own shortest), %llu "
      "proven infeasible, %llu not found, %llu failed\n",
      static_cast<unsigned long long>(g_count), static_cast<unsigned long long>(t.ok),
      static_cast<unsigned long long>(t.at_slowest), static_cast<unsigned long long>(t.proven),
      static_cast<unsigned long long>(t.not_found), static_cast<unsigned long long>(t.failed));
  EXPECT_EQ(t.failed, 0u) << t.shown;
}

}  // namespace
}  // namespace steady::otg::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  using steady::otg::testing::g_count;
  using steady::otg::testing::g_seed;
  if (const char* s = std::getenv("STEADY_POSLIM_COUNT")) g_count = std::strtoull(s, nullptr, 10);
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--count") == 0)
      g_count = std::strtoull(argv[++i], nullptr, 10);
    else if (std::strcmp(argv[i], "--seed") == 0)
      g_seed = std::strtoull(argv[++i], nullptr, 10);
  }
  return RUN_ALL_TESTS();
}
