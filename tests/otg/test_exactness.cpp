// The exactness corrections of a finished profile (src/otg/exactness.hpp, finish()): each test
// builds a profile whose plain segment-by-segment integration misses by a rounding-level amount
// that a long cruise or hold multiplies, and fails if the correction it names is taken out.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "exactness.hpp"
#include "position_solver.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

// make_cruises_exact: a cruise entered with a residue r = 1e-14 m/s^2 (what the ramps before it
// leave in SI) drifts r T^2 / 2 = 5e-5 m over T = 1e5 s. After finish() its head segment ends
// at a = 0 exactly, so the rest of the cruise holds a = 0 and the end is v0 T away, to the
// rounding of that product. (Without the correction the final acceleration is 1e-14 and the
// position 5e-5 m off; make_position_exact alone would not fix the acceleration.)
TEST(Exactness, CruiseEnteredWithAResidueHoldsZeroAcceleration) {
  const double r = 1e-14, T = 1e5, v0 = 0.25;
  DofProblem d = make_dof({0.0, v0, r}, {v0 * T, v0, 0.0}, 1.0, 1.0, 1.0);
  Profile profile(d.current);
  ASSERT_TRUE(profile.push(T, 0.0));
  const State end = detail::finish(profile, d, 1.0, 1.0);
  EXPECT_EQ(end.a, 0.0);
  EXPECT_EQ(profile.final_state().a, 0.0);
  ASSERT_EQ(profile.size(), 2u) << "a head segment before the cruise";
  EXPECT_EQ(integrate(d.current, profile[0].jerk, profile[0].duration).a, 0.0);
  EXPECT_LE(std::abs(end.p - v0 * T), 1e-9);
  EXPECT_LE(std::abs(end.v - v0), 1e-15);
}

// make_position_exact: a cruise of 1e6 s whose velocity carries an error of 3e-13 m/s (a
// rounding of the ramps before it) ends 3e-7 m from the target at 1e5 m: 3e-12 of it, above
// the correction's threshold (kCorrectionSize, 1e-12 relative), and a miss that grows with the
// cruise (at 1e7 s and 3e-12 m/s it is 3e-5 m). The correction moves the cruise's velocity by
// the miss over the time left (a pulse of two power-of-two segments at its start: 0.5 s of
// jerk 1.2e-12 and its mirror) and the end comes within a few roundings of 1e5 (1.5e-11 each).
TEST(Exactness, LongCruiseIsCorrectedToItsTarget) {
  const double T = 1e6, v = 0.1, miss = 3e-7;
  Profile plain(State{0.0, v, 0.0});
  ASSERT_TRUE(plain.push(T, 0.0));
  const double p_target = plain.final_state().p + miss;
  DofProblem d = make_dof({0.0, v, 0.0}, {p_target, v, 0.0}, 1.0, 1.0, 1.0);
  Profile profile = plain;
  const State end = detail::finish(profile, d, 1.0, 1.0);
  EXPECT_EQ(profile.final_state().p, end.p);
  EXPECT_LE(std::abs(end.p - p_target), 1e-9) << "missed by " << end.p - p_target;
  // The velocity moved by the miss over the cruise: 3e-13 m/s, a rounding-level change.
  EXPECT_NEAR(end.v - v, miss / T, 1e-15);
  EXPECT_EQ(end.a, 0.0);
  EXPECT_GT(profile.size(), plain.size()) << "the pulse segments";
}

// make_hold_exact: the velocity interface holding a = 1e-3 m/s^2 for 1e4 s ends 1e-9 m/s from
// a target velocity that the hold's level misses by 1e-13 m/s^2 (the ramp's rounding). The
// level is corrected by a head segment of the correcting jerk, and the final velocity comes
// within a rounding of the target.
TEST(Exactness, LongAccelerationHoldIsCorrectedToItsTargetVelocity) {
  const double a = 1e-3, T = 1e4, miss = 1e-9;
  Profile plain(State{0.0, 0.0, a});
  ASSERT_TRUE(plain.push(T, 0.0));
  const double vf = plain.final_state().v + miss;
  DofProblem d = make_dof({0.0, 0.0, a}, {0.0, vf, a}, 100.0, 1.0, 1.0);
  d.interface = Interface::Velocity;
  Profile profile = plain;
  const State end = detail::finish(profile, d, 1.0, 1.0);
  EXPECT_LE(std::abs(end.v - vf), 1e-14) << "missed by " << end.v - vf;
  EXPECT_LE(std::abs(end.a - a), 1e-12);
  EXPECT_EQ(profile.size(), 2u) << "a head segment before the hold";
}

// A miss far beyond a rounding is not "corrected": finish() leaves a profile that is simply
// wrong alone (the last check then reports it) rather than bend it by more than a rounding.
TEST(Exactness, ALargeMissIsLeftAlone) {
  const double T = 1e3, v = 0.5;
  Profile plain(State{0.0, v, 0.0});
  ASSERT_TRUE(plain.push(T, 0.0));
  DofProblem d = make_dof({0.0, v, 0.0}, {plain.final_state().p + 1.0, v, 0.0}, 1.0, 1.0, 1.0);
  Profile profile = plain;
  const State end = detail::finish(profile, d, 1.0, 1.0);
  EXPECT_EQ(profile.size(), plain.size());
  EXPECT_EQ(end.p, plain.final_state().p);
}

// Step 2's cruise at the right velocity (position_step2.cpp, kBlendSpread), the other exactness
// measure: property case prop-3004245-159591 (seed 4242, ThreeDofs). DOF 2 moves 0.034 m in the
// 40,000 s DOF 0 needs, with bounds of 4.8e5 m/s and 15 m/s^2: its extremals at that duration
// are of order a_max T^2 / 4 = 6e9 m apart, and a blend keeps only 1e-16 of that. Blended, DOF 2
// ends 3.7e-7 m (relative) from its target and the checker fails it (and 4 of the 200,000
// ThreeDofs cases, 46 more of the seed's property cases in all); with the cruise it is within 1e-8.
TEST(Exactness, LongSynchronizedMotionCruisesInsteadOfBlendingFarExtremals) {
  std::vector<DofProblem> dofs = {
      make_dof({64048.735895094789, 0.0053481507596355726, 436.70406520407596},
               {171071.64138459077, 0.0, 0.0}, 2.6754130863608308, 627686.81072487764,
               35712.697100159705),
      make_dof({8.3255055287349631, -0.00040095955472763367, 0.0},
               {37.257172367533826, 0.00054545795172261994, 0.051917520958796474},
               0.00061167021034259667, 17137.345512646098, 4.4154969326387619),
      make_dof({-0.0026371881245525219, 0.0, 0.0}, {0.031591908911688928, 0.0, 0.0},
               478796.60934483755, 15.430401321877707, 899.62622625536278)};
  const Plan p = plan(dofs, Synchronization::Time);
  ASSERT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_GT(p.duration(), 1e4);
  const Report report = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(report.ok()) << report.str();
  const double miss = p.profiles[2].final_state().p - dofs[2].target.p;
  EXPECT_LE(std::abs(miss), 1e-8) << "DOF 2 missed by " << miss;
}

// Step 2's blend must not rely on a level the output holds as a cruise (make_cruises_exact
// zeroes a zero-jerk segment entered below 1e-13 of the bound). Property.EdgeStates (seed
// 1700017, case 830710), DOF 1 under phase synchronization: from (4.862 m, 0, -a_max) to
// (4.862 m, -3.4e-7 m/s, -a_max), a_max 493.95, j 15537, for 27,635.3 s. Its extremals blend
// to a ramp ending at 2.6e-14 of the bound, held 17 time units, and a cruise of 869,000: the
// output zeroed the level and the end was 2.3e-7 m off. The cruise profile instead ends 1e-10
// m off, which its velocity's rounding over that cruise allows, and the output's cruise
// correction then takes.
TEST(Exactness, AStepTwoProfileReliesOnNoLevelBelowTheCruisesResidue) {
  const double j = 15537.323692597545, A = 493.95013473263344, T = 27635.298924065817;
  DofProblem d =
      make_dof({4.8619969238104925, 0.0, -A}, {4.8619969238104925, -3.406965580743015e-07, -A},
               309.3420476255556, A, j);
  // Normalized as the calculator does (steps.cpp, normalize): jerk 1, the bound 1.
  const double tu = A / j, vu = A * tu, pu = vu * tu;
  const detail::PositionCase c{0.0,
                               -1.0,
                               0.0,
                               d.target.v / vu,
                               -1.0,
                               d.limits.v_max / vu,
                               d.limits.v_min / vu,
                               1.0,
                               -1.0,
                               1.0 / pu,
                               1.0 / vu,
                               1e-6 / tu,
                               1.0 / A,
                               std::max(1.0, std::abs(d.current.p)) / pu};
  Segment out[2 * Profile::kCapacity];
  const int n = detail::position_profile(c, T / tu, out);
  ASSERT_GT(n, 0);
  Profile profile(d.current);
  for (int i = 0; i < n; ++i) ASSERT_TRUE(profile.push(out[i].duration * tu, out[i].jerk * j));
  const State end = detail::finish(profile, d, A, j);
  EXPECT_NEAR(end.p, d.target.p, 1e-8 * std::abs(d.target.p));
  EXPECT_NEAR(end.v, d.target.v, 1e-8);
  EXPECT_NEAR(end.a, d.target.a, 1e-10 * A);
}

// A profile too full for the cruise correction (make_position_exact needs a cruise's head and
// a two-segment pulse): Property.FarOutside (seed 8000008, case 1166830), DOF 0, a brake from
// a0 = -5441 m/s^2 (11 times a_min) and a blend, 14 segments, one of them a sliver of
// 1.25e-17 s where two switching instants coincide to rounding, and a cruise of 7.47e6 s at
// 1.1e-6 m/s. Its head took the 16th segment, the pulse had no room, and the end stayed
// 4.2e-7 m off. With the sliver merged into the ramp after it, the pulse fits.
TEST(Exactness, AFullProfileMakesRoomForTheCruiseCorrection) {
  DofProblem d;
  d.current = {0.08941698444125759, 502.783337447216, -5441.167631017494};
  d.target = {-0.032154828707335215, -28.594099505719598, -216.9239764080473};
  d.limits = {87.86352280070108, -215.53608975921802, 866.3438205363888, -484.1631958627659,
              22996.722475547558};
  const Segment segments[] = {
      {0.21555264844481717, 22996.722475547558},   {1.2547460071633383e-17, 9677.173337528939},
      {0.058726064891862294, 16336.947906538247},  {0.09537975874717305, 0},
      {0.021053573889826135, 6659.77456900931},    {0.10997783352161523, 0},
      {0.037672491002036186, -16336.947906538247}, {7469657.106624363, 0},
      {0.009801227191432449, 6659.77456900931},    {0.021053573889826135, -9677.173337528939},
      {0.006817689920777602, 6659.77456900931},    {0.17929113055752935, 0},
      {0.035484559956637365, -6659.77456900931},   {0.01162075246761248, 9677.173337528939}};
  Profile profile(d.current);
  for (const Segment& s : segments) ASSERT_TRUE(profile.push(s.duration, s.jerk));
  const double T = profile.duration();
  const State end = detail::finish(profile, d, 866.3438205363888, d.limits.j_max);
  EXPECT_NEAR(end.p, d.target.p, 1e-10);
  EXPECT_NEAR(end.v, d.target.v, 1e-10);
  EXPECT_NEAR(end.a, d.target.a, 1e-9);
  EXPECT_NEAR(profile.duration(), T, 1e-9 * T);
}

}  // namespace
}  // namespace steady::otg::testing
