// Hand-derived cases of the velocity interface (the paper's velocity-based OTG), through the
// public calculate() API. Expected numbers are derived in the comment beside each assertion.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "position_limits.hpp"  // detail::profile_of_duration (internal)
#include "test_util.hpp"
#include "velocity_solver.hpp"  // detail::velocity_minimum (internal)

namespace steady::otg::testing {
namespace {

constexpr double kTol = 1e-10;

TEST(VelocitySolver, TrapezoidalAcceleration) {
  // PosTrap: 0 -> 3 with a 1, j 1: ramp 1 s (dv 1/2), plateau 2 s (dv 2), ramp 1 s (dv 1/2).
  // T = dv/a + a/j = 3 + 1 = 4. At t = 1: (v 1/2, a 1); t = 3: (v 5/2, a 1).
  const DofProblem d = make_velocity_dof(0, 0, 3, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_TRUE(near_rel(p.at(0, 1.0).v, 0.5, 1e-9));
  EXPECT_TRUE(near_rel(p.at(0, 1.0).a, 1.0, 1e-9));
  EXPECT_TRUE(near_rel(p.at(0, 3.0).v, 2.5, 1e-9));
  EXPECT_TRUE(near_rel(p.at(0, 4.0).v, 3.0, 1e-9));
  EXPECT_TRUE(near_rel(p.at(0, 4.0).a, 0.0, 1e-9));
  // Position is free but integrates: p(4) = integral of v = 3 * 4 / 2 (symmetric) = 6.
  EXPECT_TRUE(near_rel(p.at(0, 4.0).p, 6.0, 1e-9));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, TriangularAcceleration) {
  // PosTri: 0 -> 1/2 with a 1, j 1: a_max not reached (a^2/j = 1 > 1/2); ramps of
  // tau = sqrt(dv/j) = sqrt(1/2): T = 2 tau = sqrt(2), peak a = tau.
  const DofProblem d = make_velocity_dof(0, 0, 0.5, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), std::sqrt(2.0), kTol));
  // The peak is a double root of the duration equation: a solver in double finds it to about
  // sqrt(eps) = 1.5e-8 (a plateau of length ~2e-8 below the peak costs only ~1e-16 s), so the
  // peak is held to 1e-7 while T and the final state are held to 1e-10 and the checker's.
  EXPECT_TRUE(near_rel(p.at(0, std::sqrt(0.5)).a, std::sqrt(0.5), 1e-7));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, NegativeChangeWithAsymmetricLimits) {
  // NegTrap: 0 -> -3 with a_min -1/2, a_max 2, j 1: a_min reached (a_min^2/j = 1/4 < 3).
  // T = |dv|/|a_min| + |a_min|/j = 6 + 1/2 = 6.5.
  DofProblem d = make_velocity_dof(0, 0, -3, 0, 2, 1);
  d.limits.a_min = -0.5;
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 6.5, kTol));
  EXPECT_TRUE(near_rel(p.at(0, 3.0).a, -0.5, 1e-9));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, HoldTheAccelerationLimit) {
  // (v 0, a 1) -> (v 1, a 1) with a_max 1: dv/dt <= 1 needs T >= 1, and a = 1 held for 1 s
  // does it: T = 1.
  const DofProblem d = make_velocity_dof(0, 1, 1, 1, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1.0, kTol));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, AccelerationChangeOnly) {
  // (v 0, a 1/2) -> (v 0, a -1/2), a 1, j 1: the change of a by 1 needs T >= 1; jerk -1 for
  // 1 s does it and changes v by the mean acceleration (0) times 1: T = 1.
  const DofProblem d = make_velocity_dof(0, 0.5, 0, -0.5, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1.0, kTol));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, AlreadyThere) {
  // At the target velocity with zero acceleration: T = 0 whatever the position.
  const DofProblem d = make_velocity_dof(1.5, 0, 1.5, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 0.0);
  EXPECT_TRUE(near_rel(p.at(0, 2.0).p, 3.0, 1e-12));  // keeps moving at 1.5
}

TEST(VelocitySolver, AccelerationAboveTheLimitThenPlateau) {
  // PosLin then PosTrap: (v 0, a 3), a_max 1, j 1 -> (v 6.5, a 0). The acceleration comes down
  // at full jerk to 1 in 2 s (v rises by (3 + 1)/2 * 2 = 4), holds 1 for t s, then ramps to 0
  // in 1 s (v + 1/2): 4 + t + 1/2 = 6.5 -> t = 2, T = 2 + 2 + 1 = 5.
  const DofProblem d = make_velocity_dof(0, 3, 6.5, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 5.0, kTol));
  EXPECT_TRUE(near_rel(p.at(0, 2.0).v, 4.0, 1e-9));
  EXPECT_TRUE(near_rel(p.at(0, 2.0).a, 1.0, 1e-9));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, OvershootingVelocityComesBack) {
  // NegTri after a positive a0: (v 0, a 1) -> (v 0, a 0), a 1, j 1. Ramping a to 0 takes 1 s
  // and raises v to 1/2; coming back by 1/2 with a triangle takes 2 sqrt(1/2) = sqrt(2).
  // Lower bound: any motion with a(0) = 1 raises v by >= 1/2 first, so T = 1 + sqrt(2).
  const DofProblem d = make_velocity_dof(0, 1, 0, 0, 1, 1);
  const Plan p = plan(d);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 1.0 + std::sqrt(2.0), kTol));
  EXPECT_TRUE(near_rel(p.at(0, 1.0).v, 0.5, 1e-9));
  EXPECT_TRUE(check_plan(d, p).ok()) << check_plan(d, p).str();
}

TEST(VelocitySolver, TimeSynchronizedDofsEndTogether) {
  // Two velocity DOFs: 0 -> 3 (T = 4, first case) and 0 -> 1/2 (T = sqrt(2)); with time
  // synchronization both end at 4 (design.md: every enabled DOF's segments add up to the
  // duration). The slower one's free parameter: a lower plateau.
  const DofProblem dofs[] = {make_velocity_dof(0, 0, 3, 0, 1, 1),
                             make_velocity_dof(0, 0, 0.5, 0, 1, 1)};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, kTol));
  EXPECT_TRUE(near_rel(p.minimum[1], std::sqrt(2.0), kTol));
  CheckOptions o;
  o.sync_velocity_dofs = true;
  const Report r = check_plan(dofs, Synchronization::Time, p, o);
  EXPECT_TRUE(r.ok()) << r.str();
  // Without synchronization DOF 1 takes its own sqrt(2).
  const Plan q = plan(dofs, Synchronization::None);
  ASSERT_EQ(q.result, Result::Working) << q.error.message;
  EXPECT_TRUE(near_rel(q.profiles[1].duration(), std::sqrt(2.0), kTol));
  EXPECT_TRUE(check_plan(dofs, Synchronization::None, q).ok());
}

// One velocity DOF: step 1 keeps the minimum's profile and step 2 takes it instead of solving
// again, only when that gives the very profile step 2 would solve for (the duration after the
// brake, through seconds and back, the same double). So the plan equals, bit for bit, the
// profile of the same duration solved without it (profile_of_duration: the full set, step 2
// from scratch), starts outside the acceleration limits (the brake) included.
TEST(VelocitySolver, KeptMinimumProfileIsStepTwosOwn) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0), limit(0.08, 16.0);
  int braked = 0;
  for (int i = 0; i < 4000; ++i) {
    const double a_max = limit(rng), j_max = limit(rng);
    const double a0 = (i % 4 == 0 ? 2.5 : 0.9) * a_max * u(rng);  // a quarter may start outside
    const DofProblem d =
        make_velocity_dof(3.0 * u(rng), a0, 3.0 * u(rng), 0.9 * a_max * u(rng), a_max, j_max);
    const Plan p = plan(d);
    ASSERT_EQ(p.result, Result::Working) << i << ": " << p.error.message;
    Profile solved;
    detail::DofWork scratch;
    ASSERT_EQ(detail::profile_of_duration(d, 0, p.duration(), solved, scratch), Result::Working)
        << i;
    const Profile& kept = p.profiles[0];
    braked += kept.brake_size() > 0 ? 1 : 0;
    ASSERT_EQ(kept.size(), solved.size()) << i;
    ASSERT_EQ(kept.brake_size(), solved.brake_size()) << i;
    for (std::size_t k = 0; k < kept.size(); ++k) {
      EXPECT_EQ(std::bit_cast<std::uint64_t>(kept[k].duration),
                std::bit_cast<std::uint64_t>(solved[k].duration))
          << i << " segment " << k << ": " << kept[k].duration << " vs " << solved[k].duration;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(kept[k].jerk),
                std::bit_cast<std::uint64_t>(solved[k].jerk))
          << i << " segment " << k;
    }
  }
  EXPECT_GT(braked, 200);  // the brake's path was exercised
}

// velocity_minimum takes one family's candidates in closed form where the target is clear of
// the plain ramp (kClearOfRamp), every candidate otherwise: its minimum is the smallest of all
// of them (velocity_boundaries), bit for bit, on random cases in normalized units (j = 1, the
// larger acceleration bound 1) with targets at, near and far from the ramp's end, both
// accelerations on one side (where the extremals' roots come in pairs), at the bounds and at
// zero. Its closed-form profile ends at (vf, af) within the roundings of its terms.
TEST(VelocitySolver, MinimumInClosedFormIsTheSmallestCandidate) {
  std::mt19937_64 rng(1515);
  std::uniform_real_distribution<double> u(-1.0, 1.0), unit(0.0, 1.0);
  int closed = 0, near = 0;
  for (int i = 0; i < 200000; ++i) {
    detail::VelocityCase c{};
    c.a_hi = unit(rng) < 0.5 ? 1.0 : 0.05 + 0.95 * unit(rng);
    c.a_lo = c.a_hi == 1.0 ? -(0.05 + 0.95 * unit(rng)) : -1.0;
    auto accel = [&] {
      const double k = unit(rng);
      return k < 0.1   ? 0.0
             : k < 0.2 ? c.a_hi
             : k < 0.3 ? c.a_lo
                       : c.a_lo + (c.a_hi - c.a_lo) * unit(rng);
    };
    c.a0 = accel();
    c.af = i % 3 == 0 && c.a0 != 0.0 ? unit(rng) * (c.a0 > 0.0 ? c.a_hi : c.a_lo) : accel();
    c.v0 = (unit(rng) < 0.1 ? 1e4 : 3.0) * u(rng);
    c.v_floor = unit(rng) < 0.2 ? 1e3 : 0.3;
    c.a_floor = unit(rng) < 0.2 ? 1e2 : 0.5;
    const double ramp = c.v0 + 0.5 * (c.a0 + c.af) * std::abs(c.af - c.a0);
    const double k = unit(rng);
    // Far from the ramp's end, near it (inside and outside the clear margin), on it.
    c.vf = k < 0.5   ? ramp + 4.0 * u(rng)
           : k < 0.8 ? ramp * (1.0 + std::pow(10.0, -4.0 - 12.0 * unit(rng)) * u(rng)) +
                           std::pow(10.0, -3.0 - 13.0 * unit(rng)) * u(rng)
           : k < 0.9 ? ramp
                     : c.v0;
    near += std::abs(c.vf - ramp) < 1e-5 ? 1 : 0;
    double cand[12];
    const int n = detail::velocity_boundaries(c, cand);
    const detail::VelocityMinimum m = detail::velocity_minimum(c);
    if (n == 0) {
      ASSERT_EQ(m.T, HUGE_VAL) << i;
      continue;
    }
    const double smallest = *std::min_element(cand, cand + n);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(m.T), std::bit_cast<std::uint64_t>(smallest))
        << i << ": " << m.T << " vs " << smallest << " (closed " << m.closed << ") v0 " << c.v0
        << " a0 " << c.a0 << " vf " << c.vf << " af " << c.af << " a_hi " << c.a_hi << " a_lo "
        << c.a_lo;
    if (!m.closed) continue;
    ++closed;
    Segment s[3];
    const int count = detail::velocity_minimum_profile(m, s);
    State x{0.0, c.v0, c.a0};
    double t = 0.0;
    for (int k2 = 0; k2 < count; ++k2) {
      x = integrate(x, s[k2].jerk, s[k2].duration);
      t += s[k2].duration;
    }
    const double scale = 1.0 + std::abs(c.v0) + std::abs(c.vf) + m.T;
    // A start at its target (T = 0: no motion) is there within at_target's tolerances.
    const double v_tol = m.T == 0.0 ? 1e-12 * std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf)})
                                    : 1e-13 * scale * scale;
    const double a_tol =
        m.T == 0.0 ? 1e-11 * std::max({c.a_floor, std::abs(c.a0), std::abs(c.af)}) : 1e-14;
    EXPECT_NEAR(x.v, c.vf, v_tol) << i;
    EXPECT_NEAR(x.a, c.af, a_tol) << i;
    EXPECT_NEAR(t, m.T, 1e-14 * (1.0 + m.T)) << i;
  }
  // Most in closed form, and the near-ramp cases (the fallback) exercised.
  EXPECT_GT(closed, 100000);
  EXPECT_GT(near, 30000);
}

TEST(VelocitySolver, ATargetOnTheStartsHoldIsReachedByTheHold) {
  // Property.EdgeStates (seed 1700017, case 1852509), DOF 1: from (v 0, a 7221.857 = a_max)
  // to (5.34e-8 m/s, a_max), j 0.5387: the hold of a_max for dv / a = 7.397e-12 s, which is
  // time-optimal (a at its bound). The solver's durations carry an ulp of its time unit
  // (a_max / j = 13,405 s, so 3e-12 s): it found 5.95e-12 s, a motion ending 1e-8 m/s short.
  // In SI the hold is exact to an ulp.
  const double a = 7221.857232064425, vf = 5.341659566353489e-08;
  const DofProblem d = make_velocity_dof(0.0, a, vf, a, a, 0.5387293000649926);
  const Plan p = plan(d, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_NEAR(p.duration(), vf / a, 1e-15 * (vf / a)) << p.duration();
  EXPECT_NEAR(p.profiles[0].final_state().v, vf, 1e-20);
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(VelocitySolver, ATargetOnTheStartsHoldAFewUlpsOffInAccelerationToo) {
  // The same case 1683698, DOF 1: (0, -261720.9317942207) to (-3.24e-6 m/s,
  // -261720.93179422058), two ulps of a apart, j 152.53 (a time unit of 1716 s): a hold of
  // 1.2394e-11 s with a ramp of 7.6e-13 s. The solver's profile of 1.219e-11 s dipped and
  // came back, 5.3e-8 m/s off.
  const double a0 = -261720.9317942207, af = -261720.93179422058, vf = -3.2438395310216304e-06;
  DofProblem d = make_velocity_dof(0.0, a0, vf, af, 27167.296026044274, 152.5300452950763);
  d.limits.a_min = -261720.93179448243;
  const Plan p = plan(d, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_NEAR(p.duration(), vf / a0, 1e-12 * (vf / a0)) << p.duration();
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(VelocitySolver, ARampToTheBoundAndAHoldThereIsTheFastestChange) {
  // Property.EdgeStates (seed 1700018, case 93457), DOF 4: from (0, a0 = a_max - 3.4e-4) to
  // (1.42 m/s, a_max = 504905 m/s^2), j 717.8: +j to a_max (4.76e-7 s), a_max held 2.34e-6 s,
  // the fastest change there is. The solver's durations carry an ulp of its time unit (703 s:
  // 1.6e-13 s), and its minimum's hold came out 7.8e-14 s short, 3.9e-8 m/s.
  const double a_max = 504905.33484709956, j = 717.808113269154, vf = 1.4201374936568179;
  const DofProblem d = make_velocity_dof(0.0, 504905.3345051529, vf, a_max, a_max, j);
  const Plan p = plan(d, Synchronization::None);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
  EXPECT_TRUE(r.ok()) << r.str();
  EXPECT_NEAR(p.profiles[0].final_state().v, vf, 1e-12);
}

// prop-1700018-724077, DOF 3, and prop-1700018-1836797, DOF 1 (mirrored): a start an ulp
// beyond a bound (a0 = -26146.037079907477, a_min = -26146.03707990747), the target at that
// bound with vf - v0 = 8.8e-11 m/s. In the solver's units a0 = -1 - 2.2e-16 and af = -1, and
// x = a0^2 / 2 + af^2 / 2 + dv = 1 + 2.2e-16, whose square root rounds to 1: the peak -1 = af
// was taken for a root, a duration of 2.2e-16 (9.3e-13 s) whose motion is the plain ramp and
// ends 2.4e-8 m/s off vf. The set is [25736.5 s, inf): a must pass zero and come back.
TEST(VelocitySolver, APeakAtTheRampsEndIsARootOnlyWhereTheRampReachesTheTarget) {
  DofProblem below = make_velocity_dof(0.0, -26146.037079907477, 8.7836285765356473e-11,
                                       -26146.03707990747, 6671.2392460518131, 6.2726132046318055);
  below.limits.a_min = -26146.03707990747;
  const DofProblem above =
      make_velocity_dof(0.0, 6632.1136643167147, -2.6435141613559766e-10, 6632.1136643167138,
                        6632.1136643167138, 0.5087026405108529);
  for (const DofProblem& d : {below, above}) {
    const double m = minimum_duration(d);
    EXPECT_GT(m, 1e4) << m;
    FeasibleDurations set;
    ErrorInfo error;
    ASSERT_EQ(feasible_durations(d, set, error), Result::Working) << error.message;
    EXPECT_EQ(set.size(), 1u);
    EXPECT_EQ(set.minimum(), m);
    const Plan p = plan(d, Synchronization::None);
    ASSERT_EQ(p.result, Result::Working) << p.error.message;
    const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::None, p);
    EXPECT_TRUE(r.ok()) << r.str();
  }
}

TEST(VelocitySolver, AFullJerkArcAWhiskerAboveTheSolversMinimumIsTheMinimum) {
  // prop-1700037-64518: from (0, a0 = -45810.322468065307, 3 ulps beyond a_min) to (vf =
  // -0.2175 m/s, af = -45810.322452792396), j 3.2167: the start's own +j arc reaches the target
  // exactly (4.7479389e-6 s, to the bit in SI). No motion is shorter than |af - a0| / j, yet
  // the solver, whose accelerations carry an ulp of 45810 m/s^2 and whose time unit is
  // 14,241 s, found a minimum 9e-13 s shorter, whose profile ended 4.2e-8 m/s off vf; the arc
  // was taken only below that minimum.
  DofProblem d = make_velocity_dof(0.0, -45810.322468065307, -0.2175046110650542,
                                   -45810.322452792396, 6403.3613112760531, 3.2167450628224263);
  d.limits.a_min = -45810.322468065293;
  d.limits.v_max = 0.0015865073130863826;
  d.limits.v_min = -0.00070820400350869674;
  const Plan p = plan(d, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 4.747938878905198e-06);
  EXPECT_NEAR(p.profiles[0].final_state().v, d.target.v, 1e-15);
  const Report r = check_plan(std::span<const DofProblem>(&d, 1), Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
}

}  // namespace
}  // namespace steady::otg::testing
