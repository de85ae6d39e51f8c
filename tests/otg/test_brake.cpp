// The brake pre-profile: a start outside the limits enters them as fast as the jerk allows,
// and from then on the limits hold. Through the public calculate() API (and compute_brake
// itself where rounding is the point); expected numbers are derived beside each assertion.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "brake.hpp"
#include "steady/otg/generator.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr double kTol = 1e-10;

/// The state at the end of the brake pre-profile of DOF k.
double brake_duration(const Plan& p, std::size_t k) {
  double t = 0.0;
  for (std::size_t i = 0; i < p.profiles[k].brake_size(); ++i) t += p.profiles[k][i].duration;
  return t;
}

State brake_end(const Plan& p, std::size_t k) { return p.at(k, brake_duration(p, k)); }

TEST(Brake, VelocityAboveTheLimit) {
  // v0 = 3 > v_max = 2, a 1, j 1, target at rest 6 ahead. The fastest stop from (3, 0): jerk -1
  // for 1 s (a -1, v 5/2), a = -1 for 2 s (v 1/2), jerk +1 for 1 s (v 0): 4 s, and no stop is
  // faster (the velocity change alone needs |dv|/a + a/j = 4 s). It covers 3 * 4 / 2 = 6
  // (a symmetric trapezoid of a): T = 4 with the target 6 ahead.
  // The limits are entered as soon as v <= 2: jerk -1 for 1 s (v 5/2), then 1/2 s at a = -1:
  // the brake lasts at most 1.5 s and leaves v = 2, a = -1 (if it ends at v = v_max).
  const DofProblem d = make_dof({0, 3, 0}, {6, 0, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_LE(p.profiles[0].brake_size(), 2u);
  EXPECT_LE(brake_duration(p, 0), 1.5 + 1e-12);
  // The brake ends as soon as the velocity is heading into its band and will enter it:
  // a within its bounds, v above v_max with a < 0, and v - a^2/(2j) (the velocity when a
  // reaches 0 under full opposing jerk) inside the band. Here after 1 s: v = 5/2, a = -1,
  // 5/2 - 1/2 = 2 <= v_max. The main profile then enters the band; the checker holds the
  // limits from the first segment end inside them, as verify_otg.py does.
  const State end = brake_end(p, 0);
  EXPECT_TRUE(end.a >= -1.0 - 1e-12 && end.a <= 1.0 + 1e-12) << end.a;
  EXPECT_TRUE(end.v <= 2.0 + 1e-12 || end.a < 0.0) << end.v << " " << end.a;
  EXPECT_LE(end.v - end.a * end.a / 2.0, 2.0 + 1e-12)
      << "brake ends at v " << end.v << ", a " << end.a << " after " << brake_duration(p, 0)
      << " s (" << p.profiles[0].brake_size() << " segments)";
  for (std::size_t i = 0; i < p.profiles[0].brake_size(); ++i) {
    // A brake runs at full jerk or holds the acceleration bound.
    const double j = p.profiles[0][i].jerk;
    EXPECT_TRUE(j == 0.0 || std::abs(std::abs(j) - 1.0) < 1e-12) << j;
  }
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, VelocityBelowTheMinimum) {
  // The mirror of the first case with v_min = -2: v0 = -3, target 6 behind: T = 4.
  const DofProblem d = make_dof({0, -3, 0}, {-6, 0, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, AccelerationAboveTheLimit) {
  // a0 = 2 > a_max = 1, j 1, v_max 10, from rest. The acceleration must come down at full jerk:
  // it is inside after (a0 - a_max)/j = 1 s (v 3/2). Target: the state after 2 s of jerk -1,
  // v = 2*2 - 2^2/2 = 2, a = 0, p = integral of 2t - t^2/2 = 4 - 4/3 = 8/3. No motion reaches
  // a = 0 from a = 2 in less than 2 s, so T = 2.
  const DofProblem d = make_dof({0, 0, 2}, {8.0 / 3.0, 2, 0}, 10, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 2.0, kTol));
  EXPECT_TRUE(state_is(p, 0, 1.0, 1.0 - 1.0 / 6.0, 1.5, 1.0));  // p = 1 - 1/6
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, AccelerationBelowTheLimitVelocityInterface) {
  // Velocity interface, a0 = -3 < a_min = -1, j 1 -> (v -4.5, a 0): jerk +1 for 3 s gives
  // v = -3*3 + 9/2 = -4.5 and a = 0; a from -3 to 0 needs >= 3 s: T = 3.
  const DofProblem d = make_velocity_dof(0, -3, -4.5, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 3.0, kTol));
  EXPECT_TRUE(near_rel(p.at(0, 2.0).a, -1.0, 1e-9));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, UnavoidableVelocityOvershoot) {
  // (v 1.8, a 1), v_max 2, a 1, j 1: v + a^2/(2j) = 2.3 > 2, the overshoot is unavoidable.
  // The fastest stop: jerk -1 for 1 s (a 0, v 2.3, covers 1.8 + 1/2 - 1/6 = 32/15), jerk -1 for
  // 1 s (a -1, v 1.8, covers 2.3 - 1/6 = 32/15), a = -1 for 1.3 s (v 1/2, covers
  // 1.8*1.3 - 1.69/2 = 1.495), jerk +1 for 1 s (v 0, covers 1/2 - 1/2 + 1/6). Lower bound: the
  // velocity change alone needs these 4.3 s. Target 64/15 + 1.495 + 1/6 = 3557/600 ahead:
  // T = 4.3. The limits are entered when v falls back to 2: 1.8 + t - t^2/2 = 2 at
  // t = 1 + sqrt(0.6).
  const DofProblem d = make_dof({0, 1.8, 1}, {3557.0 / 600.0, 0, 0}, 2, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.3, kTol));
  EXPECT_LE(brake_duration(p, 0), 1.0 + std::sqrt(0.6) + 1e-9);
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, NotNeededWhenTheTargetComesBeforeTheOvershoot) {
  // (v 0, a -1), v_min -0.3, j 1: v - a^2/(2j) = -0.5 < -0.3, the brake's criterion. But the
  // target (vf -0.22, af -1.2) lies on the start's own arc of jerk -1 after 0.2 s, before
  // the velocity gets near -0.3: the motion is that arc, without brake. Re-planning from
  // the last arc of a plan that arrives with a large acceleration is this case.
  const double pf = -0.02 - 0.008 / 6.0;
  DofProblem d = make_dof({0, 0, -1}, {pf, -0.22, -1.2}, 1, 2, 1);
  d.limits.v_min = -0.3;
  for (const Synchronization sync : {Synchronization::Time, Synchronization::None}) {
    const Plan p = plan(d, sync);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    EXPECT_TRUE(near_rel(p.duration(), 0.2, kTol)) << p.duration();
    EXPECT_EQ(p.profiles[0].brake_size(), 0u);
    EXPECT_TRUE(check_plan({&d, 1}, sync, p).ok()) << check_plan({&d, 1}, sync, p).str();
  }
  // With a second DOF asking for a longer motion, the arc no longer fits: it then brakes,
  // and still arrives with the other DOF.
  const std::vector<DofProblem> both{d, make_dof({0, 0, 0}, {3, 0, 0}, 1, 1, 1)};
  const Plan q = plan(both);
  ASSERT_EQ(q.result, Result::Working) << q.error.message;
  EXPECT_GT(q.duration(), 1.0);
  EXPECT_GT(q.profiles[0].brake_size(), 0u);
  const Report r = check_plan(both, Synchronization::Time, q);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Brake, NotNeededOnAnArcThatKeepsTheOvershootConstant) {
  // (v 0, a 1), j 1, v_max 0.45: v + a^2/(2j) = 0.5 > 0.45, the brake's criterion. On the arc
  // of jerk -1 that v + a^2/2 stays 0.5: after t, a = 1 - t, v = t - t^2/2. A target there
  // is that arc, without brake, for every t before v reaches 0.45 (t = 1 - sqrt(0.1)); the
  // solver must not rule such a target out (its v + a^2/2 equals the start's only up to
  // rounding).
  for (const double t : {0.05, 0.2, 0.4, 0.6}) {
    const State end{t * t / 2.0 - t * t * t / 6.0, t - t * t / 2.0, 1.0 - t};
    const DofProblem d = make_dof({0, 0, 1}, {end.p, end.v, end.a}, 0.45, 2, 1);
    const Plan p = plan(d, Synchronization::None);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    EXPECT_TRUE(near_rel(p.duration(), t, 1e-9)) << t << ": " << p.duration();
    EXPECT_EQ(p.profiles[0].brake_size(), 0u) << t;
    EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
  }
}

TEST(Brake, BothAboveTheLimits) {
  // v0 = 4 > v_max = 1 and a0 = 2 > a_max = 1, j 1. The checker verifies that once inside,
  // the limits hold; the end state is the target at rest, and no stop can be faster than the
  // velocity change: from (4, 2) to rest with a >= -1: jerk -1 for 3 s (a 2 -> -1, v rises by
  // 2*3 - 9/2 = 3/2 to 5.5), a = -1 for t, jerk +1 for 1 s (v - 1/2): 5.5 - t - 0.5 = 0,
  // t = 5, T_stop = 9. With the target at that stop distance, T = 9:
  // distance = [4*3 + 2*9/2 - 27/6] + [5.5*5 - 25/2] + [1/2 - 1/2 + 1/6]
  //          = 16.5 + 15 + 1/6.
  const double pf = 16.5 + 15.0 + 1.0 / 6.0;
  const DofProblem d = make_dof({0, 4, 2}, {pf, 0, 0}, 1, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 9.0, kTol));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, HoursFromFarOutside) {
  // v0 = 1000 with v_max 1, a 0.01, j 1: the stop is a trapezoid of a, T = v0/a + a/j =
  // 1e5 + 0.01 s (plateau v0/a - a/j > 0), covering v0 * T / 2 = 50000005 (symmetric).
  const DofProblem d = make_dof({0, 1000, 0}, {50000005.0, 0, 0}, 1, 0.01, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  // The target is exactly the stopping point: any rounding that puts the remaining
  // distance short by d makes the stop reverse, which costs about (d / j)^(1/3); with the
  // brake's distance of 5e7 m computed to 1e-16 relative (d ~ 1e-8 m) that is below 1e-7
  // relative. Asked more precisely, the problem is ill-conditioned.
  EXPECT_TRUE(near_rel(p.duration(), 1e5 + 0.01, 1e-7));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, AHoldOfAnHourIsPlannedFromTheAccelerationConsumersIntegrate) {
  // a0 = 4653.69 with a_max 4.656, j 669.78 (BrakeEdges, seed 1700171, case 174417): the ramp
  // to a_min lasts (a0 - a_min) / j = 6.955 s, and integrated in SI, a0 + j t ends an ulp of
  // a0 (9e-13) off a_min, while in the solver's units it ends off by another rounding. The
  // hold at that level lasts 3472 s (the velocity falls by a0^2 / 2j = 16,166 m/s), so the
  // two differ by 2e-9 m/s at the brake's end. Planned from the solver's own end, the motion
  // after it ended at vf = v_min 1.7e-9 m/s beyond the bound (1.5e-9 of it). Planned from the
  // end the consumers integrate, it keeps the bound to the check's 1e-9.
  const double v = 1.1576529099849879, a = 4.655956489777461, j = 669.77861290328315;
  const DofProblem d =
      make_dof({0.018346877165789473, 0, 4653.6938890420161}, {28144128.561185468, -v, 0}, v, a, j);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  ASSERT_EQ(p.profiles[0].brake_size(), 2u);
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(Brake, BeyondTheSupportedDurationIsAnError) {
  // From 1e8 ahead of the target moving away at 1000 with v_max 1, a 0.01, j 1: stop (1e5 s,
  // 5e7 further), then 1.5e8 back at most 1 per second: T > 1.5e8 s > kMaxDuration (1e7).
  const DofProblem d = make_dof({1e8, 1000, 0}, {0, 0, 0}, 1, 0.01, 1);
  const Plan p = plan(d);
  EXPECT_EQ(p.result, Result::ErrorDurationTooLong) << p.error.message;
}

// Starts far outside narrow limits: motions that cannot fit kMaxDuration (1e7 s) get
// ErrorDurationTooLong with the DOF and a lower bound of the duration, not ErrorNumerical.

TEST(Brake, FarOutsideNarrowLimitsIsTooLongNotADefect) {
  // a0 = -76,500 with a_max 5,455 and j 0.055: the acceleration alone takes 1.3e6 s to come
  // back within its bound, while the velocity falls by about a0^2 / 2j = 5e10 m/s; the brake
  // then ends at speeds of that order, far from the target, and coming back at v_max 1.6e-3
  // takes about 1e18 s.
  DofProblem d = make_dof({-0.059764079837018716, -0.007866530100941873, -76500.7089251913},
                          {2206.8929614344147, 0.0002217802059387188, 0}, 0.0016431073864210015,
                          5454.589527836538, 0.055235322650650225);
  const Plan p = plan(d);
  EXPECT_EQ(p.result, Result::ErrorDurationTooLong) << p.error.message;
  EXPECT_EQ(p.error.dof, 0);
  EXPECT_GT(p.error.value, kMaxDuration);
  EXPECT_NE(std::string(p.error.message).find("at least"), std::string::npos) << p.error.message;
}

TEST(Brake, EnteringALimitBandBelowDoublePrecisionIsTooLong) {
  // In normalized units (jerk 1, the larger acceleration bound 1) this start has a = 22 and
  // a velocity band 8.5e-19 wide: the brake would hold a_min until v + a|a| / 2j lands in a
  // window of 8e-18 time units after a hold of thousands, which no double can hit. Its first
  // ramp alone, (a0 - a_max) / j = 1.75e11 s, is beyond kMaxDuration.
  DofProblem d = make_dof({0, -0.005545478104605627, 4304777.633624767}, {1, 0, 0},
                          0.00021570714947440902, 195926.22842265203, 2.3434650842256604e-05);
  d.limits.v_min = -0.0011813277664412315;
  d.limits.a_min = -21148.36213320023;
  const Plan p = plan(d);
  EXPECT_EQ(p.result, Result::ErrorDurationTooLong) << p.error.message;
  EXPECT_GT(p.error.value, 1.7e11);
  EXPECT_NE(std::string(p.error.message).find("entering the limits"), std::string::npos)
      << p.error.message;
}

// A DOF's limits and start (SI) in the solver's units, as the calculator normalizes them
// (jerk 1, the larger acceleration bound 1).
struct NormalizedStart {
  detail::BrakeBounds b;
  State s;
};
NormalizedStart normalized(double v_max, double v_min, double a_max, double a_min, double j,
                           double v0, double a0) {
  const double A = std::max(a_max, -a_min), t_unit = A / j, v_unit = A * t_unit;
  return {{v_max / v_unit, v_min / v_unit, a_max / A, a_min / A, 1.0, true, 1.0 / v_unit},
          {0.0, v0 / v_unit, a0 / A}};
}

// The brake's end state (as the solvers start from it) is still decelerating and lies where
// a ramp of a to zero at full jerk ends on the band's upper edge: v + a|a| / 2 = v_hi, to tol.
void expect_ends_on_upper_edge(const detail::Brake& brake, const detail::BrakeBounds& b,
                               double tol) {
  const State& e = brake.end;
  EXPECT_LT(e.a, 0.0);
  EXPECT_NEAR(e.v + e.a * std::abs(e.a) / 2.0, b.v_hi, tol) << e.v << " " << e.a;
}

TEST(Brake, EntersABandEdgeFoundToRounding) {
  // Normalized: v0 1.03e-4, a0 7.98, band [-4.5e-6, 1.05e-5], a_lo -0.0617. The ramp to a_lo
  // leaves v = 31.9; the hold at a_lo brings v - a^2 / 2 into the band after about 516 time
  // units, where v + a t carries a rounding of 31.9 * 1e-16, more than the band's tolerance
  // there. The brake must still end (a few roundings after the root, where the plainly
  // integrated state is inside), on the band's edge to the rounding of those velocities.
  const auto [b, s] =
      normalized(0.4940252240265384, -0.21009299233001014, 20271.90963109117, -1251.6899888642129,
                 8760.366008557638, 4.852029840621932, 161859.1562574311);
  detail::Brake brake;
  ASSERT_TRUE(detail::compute_brake(s, b, brake));
  ASSERT_EQ(brake.n, 2);
  EXPECT_EQ(brake.segments[0].jerk, -1.0);
  EXPECT_EQ(brake.segments[1].jerk, 0.0);
  EXPECT_NEAR(brake.segments[1].duration, 516.0, 2.0);
  // The end state the solvers start from (integrated as the consumers do): v + a|a| / 2 on the
  // upper edge of the band, to 1e-13 of the velocities the hold started from.
  expect_ends_on_upper_edge(brake, b, 1e-13 * 31.9);
}

TEST(Brake, ANearEdgeMissedByRoundingIsNotCrossedToTheFarEdge) {
  // Normalized: a0 25.7, band [-1.73e-3, 6.35e-4] (narrower than a_lo^2 / 2 = 4.17e-3),
  // a_lo -0.0914. The hold at a_lo brings v - a^2 / 2 to the band's upper edge after about
  // 3601.525 time units, where the plainly integrated state misses it by 8e-15, above the
  // band's tolerance there; a few roundings later it is inside. Taking the next candidate
  // instead (v - a^2 / 2 at the lower edge, 0.026 later) left a start from which only one
  // motion stays inside, and the position solver found none (a property case of 2026-12-18).
  const auto [b, s] =
      normalized(0.1118559032761447, -0.3044317662021934, 12198.277162796561, -1114.5795752682868,
                 844234.2496121406, -2.584751849161129, 312952.6211440671);
  detail::Brake brake;
  ASSERT_TRUE(detail::compute_brake(s, b, brake));
  ASSERT_EQ(brake.n, 2);
  EXPECT_EQ(brake.segments[1].jerk, 0.0);
  EXPECT_NEAR(brake.segments[1].duration, 3601.525, 1e-3);
  expect_ends_on_upper_edge(brake, b, 1e-13 * 330.0);
}

TEST(Brake, TheStartOfThatCaseIsPlanned) {
  // The whole problem of the test above, through the generator: it has a trajectory, and the
  // checker integrates it itself: the jerk bound, the limits from the first segment end
  // inside them on (the brake enters them), the target state reached, the duration the
  // DOF's own minimum (synchronization none), and Trajectory::at_time continuous at every
  // segment boundary.
  DofProblem d;
  d.current = {-0.07933000345325666, -2.584751849161129, 312952.6211440671};
  d.target = {0.7901536175593612, -0.08974874180929814, 418.77307165851187};
  d.limits = {0.1118559032761447, -0.3044317662021934, 12198.277162796561, -1114.5795752682868,
              844234.2496121406};
  Generator<1> g{0.001};
  InputParameters<1> in;
  in.min_velocity = std::array<double, 1>{};
  in.min_acceleration = std::array<double, 1>{};
  set_dof(in, 0, d);
  in.synchronization = Synchronization::None;
  Trajectory<1> t;
  ASSERT_FALSE(is_error(g.calculate(in, t))) << g.error().message;
  const Report report =
      check_trajectory(std::span<const DofProblem>(&d, 1), Synchronization::None, t);
  EXPECT_TRUE(report.ok()) << report.str();
  // The acceleration starts 2.6e4 times above its bound: the brake is not empty.
  EXPECT_GT(t.profile(0).brake_size(), 0u);
}

TEST(Brake, AnOvershootBeyondItsRoundingIsBraked) {
  // BrakeEdges (seed 1700171, case 107184, DOF 1): v0 = -83712.13 below v_min -7.14 with
  // a0 = a_max = 2620.55 and j 41.016, so that the ramp of a to zero at full jerk ends at
  // P = v0 + a0^2 / 2j = v_max + 3.83e-8 (exact: 4.6e-13 of a0^2 / 2j = 83714, but 1.7e-8
  // of v_max = 2.21). P's own rounding is an ulp of those terms, 2e-11: the overshoot is
  // real. Accepted as inside (1e-12 of |v0|), the solvers' box was widened to P for the
  // whole motion, and a synchronized profile of 2e6 s, a blend with the extremal that cruises
  // at P, passed v_max by 1.1e-8 near its end. The brake now goes on past a = 0 until
  // v + a|a| / 2j is at v_max: about sqrt(3.83e-8 / j) = 3.06e-5 s more.
  const auto [b, s] =
      normalized(2.2098933970758949, -7.1441159095445554, 2620.5511977302026, -1650.8353093735266,
                 41.016203564978696, -83712.127161747019, 2620.5511977302026);
  detail::Brake brake;
  ASSERT_TRUE(detail::compute_brake(s, b, brake));
  EXPECT_EQ(brake.n, 1);
  EXPECT_EQ(brake.segments[0].jerk, -1.0);
  // a0 / j = 1 in these units, plus the 3.06e-5 s (t_unit = 2620.55 / 41.016 = 63.89 s).
  EXPECT_NEAR(brake.segments[0].duration, 1.0 + 3.06e-5 / 63.890632724666304, 1e-8);
  expect_ends_on_upper_edge(brake, b, 2e-10 * b.v_floor);

  // The whole DOF, made to last the 2016583.38 s of its case by a second DOF: the checker
  // holds v_max (to 1e-9 of it) from the first segment end inside the limits on.
  DofProblem d;
  d.current = {-114.34193955873852, -83712.127161747019, 2620.5511977302026};
  d.target = {-1782991.2001410646, 2.2098933970758949, 0.0};
  d.limits = {2.2098933970758949, -7.1441159095445554, 2620.5511977302026, -1650.8353093735266,
              41.016203564978696};
  const DofProblem pair[] = {d, dof_with_minimum(2016583.384570109)};
  const Plan p = plan(pair, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_NEAR(p.duration(), 2016583.384570109, 1e-9 * 2016583.384570109);
  const Report r = check_plan(pair, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

}  // namespace
}  // namespace steady::otg::testing
