// The interfaces around the non-throwing core: Generator::reset() and the throwing offline
// convenience (offline.hpp).

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "steady/otg/generator.hpp"
#include "steady/otg/offline.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

// Two rest-to-rest DOFs of minima 2 and 3 s (dof_with_minimum): time-synchronized, 3 s.
template <std::size_t N>
InputParameters<N> two_dofs(InputParameters<N> in) {
  in.min_velocity = in.max_velocity;
  in.min_acceleration = in.max_acceleration;
  set_dof(in, 0, dof_with_minimum(2.0));
  set_dof(in, 1, dof_with_minimum(3.0));
  return in;
}

TEST(Generator, ResetRecalculatesAnUnchangedInput) {
  Generator<2> g{0.001};
  InputParameters<2> in = two_dofs(InputParameters<2>());
  OutputParameters<2> out;
  ASSERT_EQ(g.update(in, out), Result::Working);
  ASSERT_TRUE(out.new_calculation);
  EXPECT_DOUBLE_EQ(out.time, 0.001);
  // Not fed back: the robot stayed where it was. Without reset the input is not the stored
  // trajectory's advanced state, so it recalculates anyway; fed back, it only samples.
  out.pass_to_input(in);
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_DOUBLE_EQ(out.time, 0.002);
  out.pass_to_input(in);
  g.reset();
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
  EXPECT_DOUBLE_EQ(out.time, 0.001);  // the new trajectory's first cycle
  EXPECT_NEAR(out.trajectory.duration(), 3.0 - 0.002, 1e-9);
}

TEST(Offline, PlanReturnsTheTrajectory) {
  const Trajectory<2> t = plan(two_dofs(InputParameters<2>()), 0.001);
  EXPECT_TRUE(near_rel(t.duration(), 3.0, 1e-12));
  const Trajectory<0> d = plan(two_dofs(InputParameters<0>(2)), 0.001);
  EXPECT_TRUE(near_rel(d.duration(), 3.0, 1e-12));
  EXPECT_TRUE(near_rel(d.at_time(0, 3.0).p, dof_with_minimum(2.0).target.p, 1e-12));
}

TEST(Offline, PlanThrowsWithTheErrorMessage) {
  InputParameters<2> in = two_dofs(InputParameters<2>());
  in.max_jerk[1] = -2.0;
  try {
    (void)plan(in, 0.001);
    FAIL() << "no exception";
  } catch (const PlanningError& e) {
    EXPECT_EQ(e.code(), Result::ErrorNegativeLimit);
    EXPECT_EQ(e.dof(), 1);
    const std::string what = e.what();
    EXPECT_NE(what.find("error_negative_limit"), std::string::npos) << what;
    EXPECT_NE(what.find("DOF 1"), std::string::npos) << what;
  }
  // An invalid_argument for callers that do not know PlanningError.
  EXPECT_THROW((void)plan(in, 0.001), std::invalid_argument);
}

TEST(Offline, CalculateOrThrowKeepsTheGenerator) {
  Generator<0> g(2, 0.001);
  Trajectory<0> t(2);
  InputParameters<0> in = two_dofs(InputParameters<0>(2));
  calculate_or_throw(g, in, t);
  EXPECT_TRUE(near_rel(t.duration(), 3.0, 1e-12));
  in.minimum_duration = -1.0;
  EXPECT_THROW(calculate_or_throw(g, in, t), PlanningError);
  in.minimum_duration = 4.0;
  calculate_or_throw(g, in, t);
  EXPECT_DOUBLE_EQ(t.duration(), 4.0);
}

}  // namespace
}  // namespace steady::otg::testing
