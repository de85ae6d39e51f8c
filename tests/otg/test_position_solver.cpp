// Hand-derived cases of the one-DOF position problem, through the public calculate() API.
// Every expected number is derived in the comment beside it (notation: T the duration,
// j, a, v the jerk, acceleration and velocity limits).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr double kTol = 1e-10;

TEST(PositionSolver, RestToRestReachingVelocityAndAccelerationLimits) {
  // 0 -> 10, v 2, a 1, j 1. Accelerating: jerk 1 s (a = 1, v = 1/2, p = 1/6), plateau 1 s
  // (v = 3/2, p = 1/6 + 1/2 + 1/2 = 7/6), jerk -1 for 1 s (a = 0, v = 2, p = 7/6 + 3/2 + 1/2
  // - 1/6 = 3). Decelerating mirrors it (3 covered), cruise covers 4 in 2 s.
  // T = dp/v + v/a + a/j = 5 + 2 + 1 = 8.
  const DofProblem d = make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 8.0, kTol));
  EXPECT_TRUE(near_rel(p.minimum[0], 8.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 1.0, 1.0 / 6.0, 0.5, 1.0));
  EXPECT_TRUE(state_is(p, 0, 2.0, 7.0 / 6.0, 1.5, 1.0));
  EXPECT_TRUE(state_is(p, 0, 3.0, 3.0, 2.0, 0.0));
  EXPECT_TRUE(state_is(p, 0, 5.0, 7.0, 2.0, 0.0));                // 3 + 2 * 2
  EXPECT_TRUE(state_is(p, 0, 6.0, 10.0 - 7.0 / 6.0, 1.5, -1.0));  // mirror of t = 2
  EXPECT_TRUE(state_is(p, 0, 8.0, 10.0, 0.0, 0.0));
  const Report r = check_plan(d, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(PositionSolver, RestToRestReachingNoLimit) {
  // 0 -> 2, v 2, a 2, j 1: jerk +1, -1, -1, +1 for tau each; peak a = tau, peak v = tau^2,
  // distance 2 tau^3 (each half tau^3/6 + 5 tau^3/6) = 2 -> tau = 1 < a, tau^2 = 1 < v.
  // T = 4 tau = 4; at t = 1: (1/6, 1/2, 1); at t = 2: (1, 1, 0).
  const DofProblem d = make_dof({0, 0, 0}, {2, 0, 0}, 2, 2, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 1.0, 1.0 / 6.0, 0.5, 1.0));
  EXPECT_TRUE(state_is(p, 0, 2.0, 1.0, 1.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, RestToRestReachingOnlyTheAccelerationLimit) {
  // a 1, j 1, v 10: ramps of 1 s, plateau t2; peak v = t2 + 1, each half lasts t2 + 2 and
  // covers (t2 + 1)(t2 + 2)/2, so dp = (t2 + 1)(t2 + 2). dp = 6 -> t2 = 1, T = 2 (t2 + 2) = 6;
  // peak v 2 < 10. At t = 2 (plateau end): (7/6, 3/2, 1); at t = 3: (3, 2, 0).
  const DofProblem d = make_dof({0, 0, 0}, {6, 0, 0}, 10, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 6.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 2.0, 7.0 / 6.0, 1.5, 1.0));
  EXPECT_TRUE(state_is(p, 0, 3.0, 3.0, 2.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, RestToRestReachingOnlyTheVelocityLimit) {
  // a 10, j 1, v 1: the acceleration ramps up and down for tau = sqrt(v/j) = 1 (peak a 1 < 10),
  // covering v * 2 tau / 2 = 1; cruise covers 5 - 2 = 3 in 3 s. T = dp/v + 2 sqrt(v/j) = 7.
  const DofProblem d = make_dof({0, 0, 0}, {5, 0, 0}, 1, 10, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 7.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 2.0, 1.0, 1.0, 0.0));
  EXPECT_TRUE(state_is(p, 0, 5.0, 4.0, 1.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, NegativeDirectionWithAsymmetricLimits) {
  // 0 -> -10, v_min -2, a_min -1, v_max 5, a_max 5, j 1. Speeding up (negative a) uses a_min:
  // 3 s, covers 3 (as in the first case). Slowing down uses a_max = 5, not reached
  // (a_max^2/j = 25 > 2): a triangle of tau = sqrt(2/j) = sqrt(2), 2 sqrt(2) s, covering
  // 2 * 2 sqrt(2) / 2 = 2 sqrt(2). Cruise at -2 covers 10 - 3 - 2 sqrt(2) in
  // 3.5 - sqrt(2) s. T = 3 + 3.5 - sqrt(2) + 2 sqrt(2) = 6.5 + sqrt(2).
  DofProblem d = make_dof({0, 0, 0}, {-10, 0, 0}, 5, 5, 1);
  d.limits.v_min = -2;
  d.limits.a_min = -1;
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 6.5 + std::sqrt(2.0), kTol));
  EXPECT_TRUE(state_is(p, 0, 3.0, -3.0, -2.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, AlreadyAtTheTarget) {
  // At rest on the target: nothing to do, T = 0.
  const DofProblem d = make_dof({3, 0, 0}, {3, 0, 0}, 1, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_TRUE(state_is(p, 0, 0.0, 3.0, 0.0, 0.0));
  EXPECT_TRUE(state_is(p, 0, 1.0, 3.0, 0.0, 0.0));  // stays
}

TEST(PositionSolver, VelocityChangeThatLandsOnTheTarget) {
  // (0, 0, 0) -> (1, 1, 0), v 2, a 10, j 1. Reaching v = 1 takes at least 2 sqrt(1/j) = 2 s
  // (triangle, peak a 1); that motion covers 1 * 2 / 2 = 1, exactly the distance: T = 2.
  const DofProblem d = make_dof({0, 0, 0}, {1, 1, 0}, 2, 10, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 1.0, 1.0 / 6.0, 0.5, 1.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, ReachTheVelocityLimitThenCruiseIntoTheTarget) {
  // (0, 0, 0) -> (7, 2, 0), v 2, a 1, j 1: reaching v = 2 takes at least v/a + a/j = 3 s
  // and covers 3; no motion is faster than 2 afterwards, cruise covers 4 in 2 s: T = 5.
  const DofProblem d = make_dof({0, 0, 0}, {7, 2, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 5.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 3.0, 3.0, 2.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, DecelerateFromCruise) {
  // Moving at v_max = 2 with 5 to go, a 1, j 1: braking to rest takes 3 s and covers 3
  // (mirror of the first case); cruise first covers 2 in 1 s: T = 4.
  const DofProblem d = make_dof({0, 2, 0}, {5, 0, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 1.0, 2.0, 2.0, 0.0));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, ReachesATargetAcceleration) {
  // (0, 0, 0) -> (pf, 1/2, 1), v 10, a 1, j 1: the acceleration reaches 1 no sooner than
  // after 1 s of jerk 1, when v = 1/2 and p = 1/6: pf = 1/6 gives T = 1.
  const DofProblem d = make_dof({0, 0, 0}, {1.0 / 6.0, 0.5, 1.0}, 10, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1.0, kTol));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(PositionSolver, StartCarriedPastTheVelocityLimit) {
  // (0, 0.9, 0.8) -> (dp, 1, 0.7), v 1, a 1, j 1. With full jerk -1 the acceleration falls to
  // zero when the velocity is 0.9 + 0.8^2 / 2 = 1.22: the velocity passes v_max whatever the
  // plan, so a brake comes first. On that arc v + a^2 / 2 stays 1.22, and v - a^2 / 2 (the
  // velocity once a is back at zero under +1) falls to 1 where a = -sqrt(0.22), after
  // 0.8 + sqrt(0.22) s. The start is inside the box (v 0.9, a 0.8), so the plan without the
  // brake is tried too (calculator.cpp, brake_may_be_skipped), and has no solution: the
  // target's acceleration cannot be met before the overshoot: every motion from this start
  // passes v_max by t = 0.8 - sqrt(0.44) = 0.137 s (calculator.cpp, near_enough), too soon for
  // 5 m. Beyond some distance the plan cruises at v_max, so each further 45 m adds 45 s.
  double previous = 0.0;
  for (const double dp : {5.0, 50.0, 95.0}) {
    const DofProblem d = make_dof({0, 0.9, 0.8}, {dp, 1.0, 0.7}, 1, 1, 1);
    const Plan p = plan(d);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    ASSERT_GE(p.profiles[0].size(), 2u);
    EXPECT_TRUE(near_rel(p.profiles[0][0].duration, 0.8 + std::sqrt(0.22), kTol)) << dp;
    EXPECT_EQ(p.profiles[0][0].jerk, -1.0) << dp;
    EXPECT_EQ(p.profiles[0].brake_size(), 1u) << dp;
    if (previous > 0.0) {
      EXPECT_TRUE(near_rel(p.duration() - previous, 45.0, kTol)) << dp;
    }
    previous = p.duration();
    const Report r = check_plan(d, p);
    EXPECT_TRUE(r.ok()) << r.str();
  }
  // A target on the start's own arc of jerk -1, 0.05 s ahead (before the velocity passes
  // v_max, at t = 0.8 - sqrt(0.44) = 0.137 s): a = 0.75, v = 0.9 + 0.04 - 0.00125 = 0.93875,
  // p = 0.045 + 0.001 - 0.05^3 / 6. The acceleration needs 0.05 s to fall by 0.05: that arc
  // is the fastest motion, without brake.
  const double p_arc = 0.046 - 0.05 * 0.05 * 0.05 / 6.0;
  const DofProblem d = make_dof({0, 0.9, 0.8}, {p_arc, 0.93875, 0.75}, 1, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 0.05, 1e-7)) << p.duration();
  EXPECT_EQ(p.profiles[0].brake_size(), 0u);
  EXPECT_TRUE(state_is(p, 0, 0.05, p_arc, 0.93875, 0.75));
  const Report r = check_plan(d, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(PositionSolver, ScalesWithTheUnits) {
  // The first case in units of length L and time s: v = 2 L/s, a = L/s^2, j = L/s^3,
  // dp = 10 L. Every duration scales by s: T = 8 s; the 3-s mark is at p = 3 L, v = 2 L/s.
  const double units[][2] = {{1e-4, 1.0},  {1e6, 1.0}, {1.0, 1e-3}, {1.0, 1e2},
                             {1e-4, 1e-2}, {1e3, 1e2}, {1e6, 1e-1}, {1e-3, 30.0}};
  for (const auto& u : units) {
    const double L = u[0], s = u[1];
    const DofProblem d =
        make_dof({0, 0, 0}, {10 * L, 0, 0}, 2 * L / s, L / (s * s), L / (s * s * s));
    const Plan p = plan(d);
    ASSERT_EQ(p.result, Result::Working) << "L " << L << ", s " << s << ": " << p.error.message;
    EXPECT_NEAR(p.duration() / s, 8.0, 1e-10) << "L " << L << ", s " << s;
    const State mid = p.at(0, 3 * s);
    EXPECT_NEAR(mid.p / L, 3.0, 1e-9) << "L " << L << ", s " << s;
    EXPECT_NEAR(mid.v / (L / s), 2.0, 1e-9) << "L " << L << ", s " << s;
    EXPECT_TRUE(check_plan(d, p).ok()) << "L " << L << ", s " << s << "\n"
                                       << check_plan(d, p).str();
  }
}

TEST(PositionSolver, LongCruise) {
  // 0 -> 1e6 at v 1, a 1, j 1: T = dp/v + v/a + a/j = 1e6 + 2 (a velocity triangle: v/a +
  // a/j = 2 with the plateau of length v/a - a/j = 0).
  const DofProblem d = make_dof({0, 0, 0}, {1e6, 0, 0}, 1, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1e6 + 2.0, 1e-12));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

// The largest velocity a profile passes through (at segment ends and where a crosses zero).
double peak_velocity(const Profile& profile) {
  State x = profile.start();
  double peak = x.v;
  for (const Segment& s : profile) {
    if (s.jerk != 0.0) {
      const double t = -x.a / s.jerk;
      if (t > 0.0 && t < s.duration) peak = std::max(peak, integrate(x, s.jerk, t).v);
    }
    x = integrate(x, s.jerk, s.duration);
    peak = std::max(peak, x.v);
  }
  return peak;
}

TEST(PositionSolver, VelocityLimitAtTheMotionsOwnPeak) {
  // A motion planned without a velocity limit peaks at v_p. With v_max at v_p or a little
  // above, the same duration is the minimum; a little below, a cruise at v_max takes a
  // little longer, continuously. The families' parameter ranges are cut where their peak
  // passes v_max (position_step1.cpp, velocity_range): a cut one rounding too tight would
  // lose the root here and jump to a longer profile or fail.
  std::mt19937_64 rng(20261218);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.3, 3.0);
  int tested = 0;
  for (int n = 0; n < 300; ++n) {
    const double a_max = pos(rng), j = pos(rng);
    // Asymmetric acceleration bounds in half the cases: acc0 or acc1 alone.
    const double a_min = u(rng) < 0.0 ? -a_max * pos(rng) : -a_max;
    auto accel = [&] { return a_min + (a_max - a_min) * 0.5 * (u(rng) + 1.0); };
    DofProblem d = make_dof({0, u(rng), accel()}, {pos(rng) * 3.0, u(rng), accel()}, 1e3, a_max, j);
    d.limits.a_min = a_min;
    const Plan free = plan(d);
    ASSERT_EQ(free.result, Result::Working) << free.error.message;
    const double T0 = free.duration(), vp = peak_velocity(free.profiles[0]);
    if (!(vp > 1.001 * std::max({std::abs(d.current.v), std::abs(d.target.v), 0.01}))) continue;
    // Neither the start nor the target may overshoot the new limit on its own arc (the
    // start's is the brake's case, the target's is unreachable).
    if (d.current.v + d.current.a * std::abs(d.current.a) / (2.0 * j) > 0.999 * vp) continue;
    if (d.target.v - d.target.a * std::abs(d.target.a) / (2.0 * j) > 0.999 * vp) continue;
    ++tested;
    for (const double eps : {1e-7, 1e-9, 1e-11, 0.0, -1e-11, -1e-9, -1e-7, -1e-5}) {
      d.limits.v_max = vp * (1.0 + eps);
      const std::string json = to_json_line("peak", {&d, 1}, Synchronization::Time);
      const Plan p = plan(d);
      ASSERT_EQ(p.result, Result::Working) << p.error.message << json;
      if (eps >= 0.0) {
        EXPECT_TRUE(near_rel(p.duration(), T0, 1e-9)) << eps << ": " << p.duration() << json;
      } else {
        EXPECT_GE(p.duration(), T0 * (1.0 - 1e-12)) << eps << json;
        EXPECT_LE(p.duration(), T0 * (1.0 + 1e3 * -eps) + 1e-9) << eps << json;
      }
      const Report r = check_plan(d, p);
      EXPECT_TRUE(r.ok()) << r.str() << json;
    }
  }
  EXPECT_GT(tested, 100);
  RecordProperty("tested", tested);
}

TEST(PositionSolver, APlateauOfMillionsOfTimeUnitsEndsAtTheTargetAcceleration) {
  // BrakeEdges (seed 1700171, case 1658673): v0 = v_min (2.3e-13 beyond it), a0 0.056, a_max
  // 0.0777, a_min -0.237, j 4096, target at rest where the fastest velocity change leaves it.
  // The motion: +j to a_max (5.2e-6 s), a_max held 413.3 s (7.1e6 time units of 5.8e-5 s),
  // -j back to 0 for a_max / j = 1.8981658692e-5 s. Its family (acc0: plateau, then -j to
  // a5 and +j to af) takes a5 from a discriminant of terms 2 j a_max T = 4.7e6 that are 0.1
  // together, so a5 came out 7e-10 above af = 0: the last +j arc was clamped, and the -j arc
  // ended 1.7e-10 m/s^2 off af (the checker asks 1e-10). Within that rounding the last arc
  // is zero and the ramp from the plateau ends at af itself.
  DofProblem d;
  d.current = {0.0, -32.135906203628508, 0.056347972567863031};
  d.target = {-6641.2940974193607, 0.0, 0.0};
  d.limits = {253.62758242926012, -32.135906203628274, 0.077749641558806259, -0.23699677865484739,
              4096.0404366979046};
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(d, p);
  EXPECT_TRUE(r.ok()) << r.str();
  // The last ramp is a_max / j long, to rounding, and ends at a = 0 to the ramp's rounding.
  const Profile& q = p.profiles[0];
  ASSERT_GE(q.size(), 3u);
  const Segment& last = q[q.size() - 1];
  EXPECT_EQ(last.jerk, -d.limits.j_max);
  EXPECT_NEAR(last.duration, d.limits.a_max / d.limits.j_max, 1e-15);
  EXPECT_LE(std::abs(q.final_state().a), 4.0 * 2.2e-16 * d.limits.a_max) << q.final_state().a;
}

TEST(PositionSolver, ADofAtItsTargetCancelsTheDriftOfItsTinyVelocity) {
  // Property.EdgeStates (seed 1700017, case 1392840), DOF 1: at its target (dp = -8e-17 m)
  // with v0 = vf = -1.15e-12 m/s, made to last 35,648.8 s (dof_with_minimum), so it must
  // cancel the 4.1e-8 m that v0 would drift. Its near-mirror extremals blend (lambda 1/2) to
  // ramps to 2.4e-10 m/s^2 held for 0.0048 s: a level below the cruises' residue (1e-13 of
  // the bound 6285 m/s^2), which the output, as the solvers, holds at a = 0: the end was
  // 4.1e-8 m off. The profile cruising at the velocity that reaches dp has full-jerk ramps
  // to and from it (v to rest and back, peaks of 7e-5 m/s^2).
  DofProblem d = make_dof({-0.1801429113809061, -1.1535388998331025e-12, 0.0},
                          {-0.18014291138090618, -1.1535388998331025e-12, 0.0}, 0.10021044306513202,
                          6284.7476542544555, 4391.1679385249927);
  const DofProblem pair[] = {d, dof_with_minimum(35648.822068558526)};
  const Plan p = plan(pair, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(pair, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
  EXPECT_NEAR(p.profiles[0].final_state().p, d.target.p, 1e-12);
}

TEST(PositionSolver, StepOnesKeptProfileEndsAtTheTargetAcceleration) {
  // Property.EdgeStates (seed 1700018, case 920771), DOF 1: from (v -40.54 = v_min, a 0) to
  // (v_max, af 4.5e-14) at the same position, a_max 0.184, j 4478: +j to a_max, a_max held
  // 439.6 s (1.07e7 time units of 4.1e-5 s), -j to af. Step 1's family root, kept as the
  // minimum's profile, left the last ramp 3.8e-14 s short, ending 1.7e-10 m/s^2 off af (the
  // checker asks 1e-10); step 2's extremal of that duration ends at af itself.
  const DofProblem d = make_dof({-0.3708263592172182, -40.54447345190414, 0.0},
                                {-0.3708263592172182, 40.54447345190415, 4.531509133423541e-14},
                                40.54447345190415, 0.18444449516833408, 4477.730929148033);
  const Plan p = plan(d, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
  EXPECT_NEAR(p.profiles[0].final_state().a, d.target.a, 1e-12);
}

TEST(PositionSolver, ACruiseBeginsExactlyAtTheBandsEdge) {
  // Property.BrakeEdges (seed 1700172, case 592211), DOF 0: from v0 = 7522.6 m/s with a0 a
  // rounding beyond a_min, whose own arc to a = 0 ends 1.06e-9 m/s above v_min = -0.0105 m/s
  // (7e-14 in the solver's units, of v0 = 0.5), to a target 5140 m ahead whose arrival passes
  // v_max exactly (vf + af^2 / 2j = v_max). The cruise family's first half, to (v_min, 0), was
  // that arc (a peak of 0 accepted as a touching start within rounding), so the cruise ran
  // 1.06e-9 m/s above v_min while its second half, planned from v_min, ended that much off vf
  // and passed v_max by as much. The exact first half holds a0 for 1.4e-13 s first.
  DofProblem d = make_dof({0.051985094829402279, 7522.6444189725198, -7339.5735443145259},
                          {5140.2271126226033, 0.0052726036674725961, -6.1446594568519606},
                          0.010545207334945192, 7339.573544314524, 3580.4739197075696);
  const Plan p = plan(d, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
  EXPECT_NEAR(p.profiles[0].final_state().v, d.target.v, 1e-12);
}

TEST(PositionSolver, ACruiseFromABrakesRoundingOffItsEdgeHasEveryLongerDuration) {
  // prop-21961396-7978, DOF 3: from -168040 m/s at a_max, braked to a state whose own arc ends
  // 7.7e-19 (in the solver's units; the brake's rounding) below v_max, to a target whose
  // arrival touches v_min exactly (vf - af^2 / 2j = v_min). The cruise family's first half was
  // that arc, accepted within 1e-10 of the velocities; the cruise then ran 7.7e-19 below
  // v_max, and the second half, planned from v_max, passed v_min by as much: no cruise
  // extremal of any longer duration held the limits, and the whole set failed ("no profile
  // found"; under synchronization "no profile of duration T").
  DofProblem d = make_dof({-814.87609736904938, -168040.08302618036, 4698.8267780885762},
                          {-4007256.3799673575, -0.70554183084046418, 15.258829191324704},
                          4.6107597723545402, 4698.8267780885762, 65.693752631555469);
  d.limits.v_min = -2.4776423652387991;
  d.limits.a_min = -46302.014177389741;
  FeasibleDurations set;
  ErrorInfo error;
  ASSERT_EQ(feasible_durations(d, set, error), Result::Working) << error.message;
  const double m = minimum_duration(d);
  EXPECT_EQ(set.minimum(), m);
  EXPECT_EQ(set[set.size() - 1].hi, HUGE_VAL);
  for (double t : {m, 1.5 * m, 3.0 * m}) {
    const DofProblem pair[] = {d, dof_with_minimum(t)};
    const Plan p = plan(pair, Synchronization::Time);
    ASSERT_EQ(p.result, Result::Working) << p.error.message << " at " << t;
    const Report r = check_plan(pair, Synchronization::Time, p);
    EXPECT_TRUE(r.ok()) << r.str();
  }
}

TEST(PositionSolver, AUniqueChangeIsJudgedByTheFinalChecksScale) {
  // prop-1700017-79000, DOF 4: a reversal from -1152.7 m/s to +1152.7 m/s at a0 = af = 97
  // m/s^2, through -6850 m and back to 1.5e-9 m from the start. The fastest velocity change
  // ended 3.4e-5 m off: within 5e-9 of the positions it passed, and so an isolated minimum
  // (22.2597079491811 s) which step 2's final check (1e-8 of max(1 m, |p0|, |pf|)) refused:
  // "no profile of duration T". The interval that reaches the target exactly begins 8e-11 s
  // later.
  const DofProblem d = make_dof({0.0, -1152.7050035448206, 96.974936804579173},
                                {1.5413673957526985e-09, 1152.7050035503071, 96.974936804579173},
                                2599.9278534296132, 107.66908832559388, 1.2530053867060789);
  const Plan p = plan(d, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 22.259707949261692, 1e-12)) << p.duration();
  const Report r = check_plan(d, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

}  // namespace
}  // namespace steady::otg::testing
