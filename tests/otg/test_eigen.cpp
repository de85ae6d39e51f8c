// The optional Eigen header (eigen.hpp): views and copies between DOF arrays and Eigen
// vectors, fixed and dynamic, without allocation in the loop.

#include <gtest/gtest.h>

#include <Eigen/Core>

#include "allocation_counter.hpp"
#include "steady/otg/eigen.hpp"
#include "steady/otg/generator.hpp"

namespace steady::otg {
namespace {

using test_support::AllocationCounter;

TEST(Eigen, ViewsReadAndWriteInPlace) {
  InputParameters<3> in;
  as_eigen(in.current_position) = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(in.current_position[2], 3.0);
  as_eigen(in.max_jerk).setConstant(5.0);
  EXPECT_EQ(in.max_jerk[0], 5.0);
  const Eigen::Vector3d p = as_eigen(in.current_position);
  EXPECT_EQ(p, Eigen::Vector3d(1.0, 2.0, 3.0));
  static_assert(std::is_same_v<EigenVector<3>, Eigen::Vector3d>);
  static_assert(std::is_same_v<EigenVector<kDynamicDofs>, Eigen::VectorXd>);
}

TEST(Eigen, SizesAreChecked) {
  InputParameters<0> in(2);
  const Eigen::VectorXd three = Eigen::VectorXd::Ones(3), two = Eigen::VectorXd::Ones(2);
  EXPECT_FALSE(set_current_state(in, three, two, two));
  EXPECT_EQ(in.current_position[0], 0.0);  // unchanged
  EXPECT_TRUE(set_current_state(in, two, two, 2.0 * two));
  EXPECT_EQ(in.current_acceleration[1], 2.0);
  Eigen::VectorXd out(3);
  EXPECT_FALSE(assign<0>(out, in.current_position));
}

template <std::size_t N>
void control_loop(Generator<N>& g, InputParameters<N>& in, OutputParameters<N>& out) {
  using V = EigenVector<N>;
  V q = V::Zero(static_cast<Eigen::Index>(in.dofs())), dq = q, ddq = q;
  const V target = V::LinSpaced(static_cast<Eigen::Index>(in.dofs()), 1.0, 2.0);
  ASSERT_TRUE(set_target_state(in, target, V::Zero(q.size()), V::Zero(q.size())));
  ASSERT_TRUE(set_limits(in, V::Constant(q.size(), 1.0), V::Constant(q.size(), 2.0),
                         V::Constant(q.size(), 3.0)));
  long allocations = 0;
  Result r = Result::Working;
  int cycles = 0;
  for (; r == Result::Working && cycles < 10000; ++cycles) {
    AllocationCounter c;
    ASSERT_TRUE(set_current_state(in, q, dq, ddq));
    r = g.update(in, out);
    ASSERT_TRUE(new_state(out, q, dq, ddq));
    allocations += c.count();
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_EQ(allocations, 0);
  EXPECT_NEAR((q - target).norm(), 0.0, 1e-9);
}

TEST(Eigen, ControlLoopFixedSize) {
  Generator<3> g{0.001};
  InputParameters<3> in;
  OutputParameters<3> out;
  control_loop(g, in, out);
}

TEST(Eigen, ControlLoopDynamic) {
  Generator<0> g(4, 0.001);
  InputParameters<0> in(4);
  OutputParameters<0> out(4);
  control_loop(g, in, out);
}

}  // namespace
}  // namespace steady::otg
