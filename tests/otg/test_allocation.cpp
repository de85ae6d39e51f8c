// No heap allocation in the per-cycle call (Drake's LimitMalloc idea): this binary links
// tests/support/allocation_counter, which replaces the global operator new and delete with
// counting versions, and counts the allocations inside Generator::update for recalculating,
// sampling and error cycles (and Trajectory::minimum_duration, which may work a minimum out),
// with 1 and 6 DOFs, compile-time and run-time DOF counts, also with the synchronization options
// (minimum and discrete durations, per-DOF synchronization). The count must be zero.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "steady/otg/generator.hpp"

namespace steady::otg {
namespace {

using test_support::AllocationCounter;

template <std::size_t N>
struct Loop {
  std::size_t dofs;
  Generator<N> generator;
  InputParameters<N> input;
  OutputParameters<N> output;

  explicit Loop(std::size_t n) requires(N == kDynamicDofs)
      : dofs(n), generator(n, 0.001), input(n), output(n) {
    fill();
  }
  Loop() requires(N != kDynamicDofs) : dofs(N), generator(0.001) { fill(); }

  void fill() {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 3.0);
    for (std::size_t k = 0; k < dofs; ++k) {
      input.max_velocity[k] = pos(rng) + 1.0;
      input.max_acceleration[k] = pos(rng) + 1.0;
      input.max_jerk[k] = pos(rng);
      input.current_position[k] = 3 * u(rng);
      input.current_velocity[k] = 0.3 * u(rng);
      input.current_acceleration[k] = 0.3 * u(rng);
      input.target_position[k] = 3 * u(rng);
      input.target_velocity[k] = 0.3 * u(rng);
      input.target_acceleration[k] = 0.2 * u(rng);
    }
    if (dofs > 1) input.current_velocity[1] = 2 * input.max_velocity[1];  // brake
  }
};

template <class L>
void expect_no_allocation(L& loop) {
  // Recalculating cycles: a new target every cycle.
  for (int i = 0; i < 50; ++i) {
    loop.input.target_position[0] += 0.01;
    Result r;
    long n;
    double minima = 0.0;
    {
      AllocationCounter c;
      r = loop.generator.update(loop.input, loop.output);
      // The minima a synchronized calculation left unknown are worked out here.
      for (std::size_t k = 0; k < loop.dofs; ++k) {
        minima += loop.output.trajectory.minimum_duration(k);
      }
      n = c.count();
    }
    ASSERT_FALSE(is_error(r)) << loop.generator.error().message;
    ASSERT_TRUE(loop.output.new_calculation);
    EXPECT_TRUE(std::isfinite(minima));
    EXPECT_EQ(n, 0) << "allocations in a recalculating cycle (and the minima), DOFs " << loop.dofs;
    loop.output.pass_to_input(loop.input);
  }
  // Sampling cycles.
  for (int i = 0; i < 200; ++i) {
    Result r;
    long n;
    {
      AllocationCounter c;
      r = loop.generator.update(loop.input, loop.output);
      n = c.count();
    }
    ASSERT_FALSE(is_error(r));
    ASSERT_FALSE(loop.output.new_calculation);
    EXPECT_EQ(n, 0) << "allocations in a sampling cycle, DOFs " << loop.dofs;
    loop.output.pass_to_input(loop.input);
  }
  // Error cycles (the message is formatted into fixed storage).
  const double saved = loop.input.max_jerk[0];
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), -1.0, 0.0}) {
    loop.input.max_jerk[0] = bad;
    long n;
    {
      AllocationCounter c;
      const Result r = loop.generator.update(loop.input, loop.output);
      n = c.count();
      EXPECT_TRUE(is_error(r));
    }
    EXPECT_EQ(n, 0) << "allocations in an error cycle, DOFs " << loop.dofs;
  }
  loop.input.max_jerk[0] = saved;
  // Target outside the limits.
  const double vf = loop.input.target_velocity[0];
  loop.input.target_velocity[0] = 1e9;
  {
    AllocationCounter c;
    EXPECT_TRUE(is_error(loop.generator.update(loop.input, loop.output)));
    EXPECT_EQ(c.count(), 0);
  }
  loop.input.target_velocity[0] = vf;
}

TEST(Allocation, CounterCounts) {
  // The counter itself must see an allocation, or the tests below prove nothing.
  long n;
  {
    AllocationCounter c;
    std::vector<double>* v = new std::vector<double>(100);
    n = c.count();
    delete v;
  }
  EXPECT_GE(n, 2);
}

TEST(Allocation, OneDofCompileTime) {
  Loop<1> loop;
  expect_no_allocation(loop);
}

TEST(Allocation, SixDofsCompileTime) {
  Loop<6> loop;
  expect_no_allocation(loop);
}

TEST(Allocation, OneDofRunTime) {
  Loop<0> loop(1);
  expect_no_allocation(loop);
}

TEST(Allocation, SixDofsRunTime) {
  Loop<0> loop(6);
  expect_no_allocation(loop);
}

// The velocity interface (the calculator's direct paths, calculator.cpp), time-synchronized
// and not.
template <class L>
void use_velocity_interface(L& loop, Synchronization synchronization) {
  for (std::size_t k = 0; k < loop.dofs; ++k) loop.input.interface[k] = Interface::Velocity;
  loop.input.synchronization = synchronization;
}

TEST(Allocation, VelocityInterfaceOneDofRunTime) {
  Loop<0> loop(1);
  use_velocity_interface(loop, Synchronization::Time);
  expect_no_allocation(loop);
}

TEST(Allocation, VelocityInterfaceSixDofsCompileTime) {
  Loop<6> loop;
  use_velocity_interface(loop, Synchronization::Time);
  expect_no_allocation(loop);
}

TEST(Allocation, VelocityInterfaceSixDofsRunTimeUnsynchronized) {
  Loop<0> loop(6);
  use_velocity_interface(loop, Synchronization::None);
  expect_no_allocation(loop);
}

// The synchronization options: a minimum duration (a DOF's whole feasible set is then worked
// out more often), discrete durations and per-DOF synchronization with time-if-necessary.
TEST(Allocation, SynchronizationOptionsCompileTime) {
  Loop<6> loop;
  loop.input.minimum_duration = 4.0;
  loop.input.duration_discretization = DurationDiscretization::Discrete;
  loop.generator.set_cycle_time(0.004);
  loop.input.per_dof_synchronization =
      std::array{Synchronization::Time,  Synchronization::None, Synchronization::TimeIfNecessary,
                 Synchronization::Phase, Synchronization::Time, Synchronization::TimeIfNecessary};
  loop.input.target_velocity[2] = loop.input.target_acceleration[2] = 0.0;  // not synchronized
  expect_no_allocation(loop);
}

TEST(Allocation, SynchronizationOptionsRunTime) {
  Loop<0> loop(6);
  loop.input.minimum_duration = 1.5;
  loop.input.synchronization = Synchronization::TimeIfNecessary;
  loop.input.target_velocity[3] = loop.input.target_acceleration[3] = 0.0;
  expect_no_allocation(loop);
  loop.input.per_dof_synchronization = std::vector<Synchronization>(6, Synchronization::None);
  (*loop.input.per_dof_synchronization)[4] = Synchronization::Time;
  loop.input.duration_discretization = DurationDiscretization::Discrete;
  expect_no_allocation(loop);
}

TEST(Allocation, ReplannedEveryCycleToTheEnd) {
  // Each cycle from the previous output, nudged by an ulp (a recalculation every cycle),
  // until Finished: the end of a motion takes step 1's unique velocity changes and step 2's
  // early arrival, which must not allocate either. One DOF starts inside the box but past
  // the brake's velocity criterion, with its target on its own arc (no brake needed).
  Loop<6> loop;
  loop.input.min_velocity = loop.input.max_velocity;
  for (std::size_t k = 0; k < 6; ++k) (*loop.input.min_velocity)[k] = -loop.input.max_velocity[k];
  loop.input.current_position[3] = 0.0;
  loop.input.current_velocity[3] = 0.0;
  loop.input.current_acceleration[3] = -1.0;
  loop.input.target_position[3] = -0.02 - 0.008 / 6.0;
  loop.input.target_velocity[3] = -0.22;
  loop.input.target_acceleration[3] = -1.2;
  loop.input.max_velocity[3] = 1.0;
  (*loop.input.min_velocity)[3] = -0.3;
  loop.input.max_acceleration[3] = 2.0;
  loop.input.max_jerk[3] = 1.0;
  Result r = Result::Working;
  long worst = 0;
  int cycles = 0;
  for (; r == Result::Working && cycles < 20000; ++cycles) {
    {
      AllocationCounter c;
      r = loop.generator.update(loop.input, loop.output);
      worst = std::max(worst, c.count());
    }
    ASSERT_FALSE(is_error(r)) << "cycle " << cycles << ": " << loop.generator.error().message;
    loop.output.pass_to_input(loop.input);
    loop.input.current_position[0] = std::nextafter(loop.input.current_position[0], 1e9);
  }
  EXPECT_EQ(r, Result::Finished) << cycles << " cycles";
  EXPECT_EQ(worst, 0) << "allocations in a cycle";
}

TEST(Allocation, UnboundedAndZeroLimits) {
  // DOF 0 acceleration-limited (unbounded jerk), DOF 1 velocity-limited (unbounded jerk and
  // acceleration), DOF 2 jerk-limited, all synchronized; then DOF 2 with zero jerk on its
  // own constant-acceleration motion, and an error (zero jerk off that motion): recalculating
  // and sampling cycles (steps sampled) allocate nothing.
  Loop<3> loop;
  loop.input.max_jerk[0] = HUGE_VAL;
  loop.input.max_jerk[1] = HUGE_VAL;
  loop.input.max_acceleration[1] = HUGE_VAL;
  long worst = 0;
  for (int i = 0; i < 300; ++i) {
    if (i % 3 == 0) loop.input.target_position[0] += 0.01;  // a recalculation
    Result r;
    {
      AllocationCounter c;
      r = loop.generator.update(loop.input, loop.output);
      worst = std::max(worst, c.count());
    }
    ASSERT_FALSE(is_error(r)) << "cycle " << i << ": " << loop.generator.error().message;
    loop.output.pass_to_input(loop.input);
  }
  EXPECT_EQ(worst, 0) << "allocations with unbounded limits";
  // Zero jerk at a0 = 1 from v0 = 0 to vf = 1: T* = 1, p = 0.5 ahead (unsynchronized: the
  // other DOFs take longer).
  loop.input.synchronization = Synchronization::None;
  loop.input.max_jerk[2] = 0.0;
  loop.input.current_velocity[2] = 0.0;
  loop.input.current_acceleration[2] = 1.0;
  loop.input.target_velocity[2] = 1.0;
  loop.input.target_acceleration[2] = 1.0;
  loop.input.target_position[2] = loop.input.current_position[2] + 0.5;
  loop.input.max_velocity[2] = 2.0;
  loop.input.max_acceleration[2] = 2.0;
  for (double shift : {0.0, 1.0}) {  // on the motion, then off it (an error)
    loop.input.target_position[2] += shift;
    AllocationCounter c;
    const Result r = loop.generator.update(loop.input, loop.output);
    EXPECT_EQ(c.count(), 0);
    if (shift == 0.0) {
      EXPECT_FALSE(is_error(r)) << loop.generator.error().message;
    } else {
      EXPECT_EQ(r, Result::ErrorZeroLimit);
    }
  }
}

TEST(Allocation, PositionLimits) {
  // Position limits, compile-time and run-time DOF counts: limits the plain plan keeps; limits
  // it leaves, so that the search replaces DOF 0's plan (its start heads down past
  // min_position at 1.72 m/s, and the target must be approached from above: the motion turns
  // at the limit, tests/otg/test_position_limits.cpp OvershootIsCutAtTheLimit); and a limit
  // no motion keeps (the fastest turn passes -1.47 < -1.0): the error.
  auto run = [](auto& loop) {
    const std::size_t n = loop.dofs;
    loop.input.min_position = loop.input.current_position;
    loop.input.max_position = loop.input.current_position;
    for (std::size_t k = 0; k < n; ++k) {
      (*loop.input.min_position)[k] = -100.0;
      (*loop.input.max_position)[k] = 100.0;
    }
    loop.input.current_position[0] = -0.18020453994385593;
    loop.input.current_velocity[0] = -1.7183557787166184;
    loop.input.current_acceleration[0] = 0.001860426483128421;
    loop.input.target_position[0] = -0.89696655225301;
    loop.input.target_velocity[0] = -0.5717246762422751;
    loop.input.target_acceleration[0] = 0.0;
    loop.input.max_velocity[0] = 5.853876014623062;
    loop.input.max_acceleration[0] = 12.216590436243566;
    loop.input.max_jerk[0] = 2.711244310428424;
    const double limits[][2] = {
        {-100.0, 100.0}, {-1.4703844977573188, 0.0225569515913841}, {-1.0, 100.0}};
    for (const auto& l : limits) {
      (*loop.input.min_position)[0] = l[0];
      (*loop.input.max_position)[0] = l[1];
      Result r;
      long count;
      {
        AllocationCounter c;
        r = loop.generator.update(loop.input, loop.output);
        count = c.count();
      }
      if (l[0] == -1.0) {
        EXPECT_EQ(r, Result::ErrorPositionLimits);
      } else {
        EXPECT_FALSE(is_error(r)) << loop.generator.error().message;
        if (l[1] < 1.0) {
          EXPECT_GT(loop.output.trajectory.duration(), 4.1);  // the search's plan
        }
      }
      EXPECT_EQ(count, 0) << "allocations with min_position " << l[0] << ", DOFs " << n;
    }
  };
  Loop<1> one;
  run(one);
  Loop<0> six(6);
  run(six);
}

// The decision's paths and the synchronization through rest, from the property family of
// tests/otg/test_position_limits.cpp: a brake start (seed 7001, index 6) and a forced first
// turn (index 153), both proven infeasible; three DOFs (seed 7003, index 287) whose DOF 0 is
// synchronized through a hold at rest.
TEST(Allocation, PositionLimitsDecisionAndRest) {
  struct Dof {
    double p0, v0, a0, pf, vf, af, v_max, a_max, j_max, p_min, p_max;
  };
  auto set = [](auto& loop, std::size_t k, const Dof& d) {
    loop.input.current_position[k] = d.p0;
    loop.input.current_velocity[k] = d.v0;
    loop.input.current_acceleration[k] = d.a0;
    loop.input.target_position[k] = d.pf;
    loop.input.target_velocity[k] = d.vf;
    loop.input.target_acceleration[k] = d.af;
    loop.input.max_velocity[k] = d.v_max;
    loop.input.max_acceleration[k] = d.a_max;
    loop.input.max_jerk[k] = d.j_max;
    (*loop.input.min_position)[k] = d.p_min;
    (*loop.input.max_position)[k] = d.p_max;
  };
  const Dof errors[] = {{7.013672592789658, 0, -0.8841772715125344, 0.019623694092040938, 0,
                         0.3413785919957433, 1.7289420490895493, 8.60782238766831,
                         0.10125553191982373, -37.940850230153856, 7.042362355750974},
                        {0.4200486784130593, 0.361075784714312, -0.6629406661078192,
                         0.10954194470814056, 0, 0, 14.053847551135174, 13.564592484094065,
                         0.22375145805457058, -1.5827818898901813, 0.5136885413843769}};
  for (const Dof& d : errors) {
    Loop<1> loop;
    loop.input.min_position = loop.input.current_position;
    loop.input.max_position = loop.input.current_position;
    set(loop, 0, d);
    AllocationCounter c;
    const Result r = loop.generator.update(loop.input, loop.output);
    const long count = c.count();
    EXPECT_EQ(r, Result::ErrorPositionLimits);
    EXPECT_NE(std::strstr(loop.generator.error().message, "must pass"), nullptr)
        << loop.generator.error().message;
    EXPECT_EQ(count, 0) << "allocations on the decision's path";
  }
  const Dof three[] = {
      {0.592646463575685, -1.9443625682862127, 0, -0.07224378146190588, -0.9374651028015963,
       -0.4773133696160959, 13.917265603600496, 9.756782466809273, 3.8689886662666813,
       -0.7079398260223952, 0.6948166825588717},
      {-3.231365410033468, 0.014087831013171244, 1.0517318676654526, -1.3862054113224556,
       1.3746615284992894, -0.22947403317939608, 8.837346479013757, 5.59696868415056,
       0.7234129686930244, -3.68886275762546, -0.6278998733325798},
      {2.249858692361093, -0.6716925984150334, 0, 0.31148633745943216, -0.8925907083224005,
       0.671302672881469, 8.415349861441268, 4.8775548472338865, 0.7338517428918546, -1e+300,
       2.761641817757276}};
  Loop<3> loop;
  loop.input.min_position = loop.input.current_position;
  loop.input.max_position = loop.input.current_position;
  for (std::size_t k = 0; k < 3; ++k) set(loop, k, three[k]);
  AllocationCounter c;
  const Result r = loop.generator.update(loop.input, loop.output);
  const long count = c.count();
  EXPECT_FALSE(is_error(r)) << loop.generator.error().message;
  EXPECT_GT(loop.output.trajectory.duration(), 8.7);  // DOF 1's own 8.71 s
  EXPECT_EQ(count, 0) << "allocations on the synchronization through rest";
}

TEST(Allocation, CalculateOnly) {
  Generator<0> g(6, 0.001);
  Loop<0> loop(6);
  Trajectory<0> t(6);
  AllocationCounter c;
  for (int i = 0; i < 20; ++i) {
    loop.input.target_position[2] += 0.1;
    EXPECT_FALSE(is_error(g.calculate(loop.input, t)));
  }
  EXPECT_EQ(c.count(), 0);
}

}  // namespace
}  // namespace steady::otg
