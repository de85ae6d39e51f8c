// The on-line generator (generator.hpp): sampling versus recalculation, re-planning every
// cycle, Finished, compile-time and run-time DOF counts, capacity and size errors.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include "steady/otg/generator.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

template <std::size_t N>
InputParameters<N> make_input(const std::vector<DofProblem>& dofs) {
  InputParameters<N> in = [&] {
    if constexpr (N == kDynamicDofs)
      return InputParameters<N>(dofs.size());
    else
      return InputParameters<N>();
  }();
  in.min_velocity = in.max_velocity;
  in.min_acceleration = in.max_acceleration;
  for (std::size_t k = 0; k < dofs.size(); ++k) set_dof(in, k, dofs[k]);
  return in;
}

/// The problems an input describes (to print a failing cycle's input as a JSON line).
template <std::size_t N>
std::vector<DofProblem> problems_of(const InputParameters<N>& in) {
  std::vector<DofProblem> dofs(in.dofs());
  for (std::size_t k = 0; k < in.dofs(); ++k) {
    DofProblem& d = dofs[k];
    d.current = {in.current_position[k], in.current_velocity[k], in.current_acceleration[k]};
    d.target = {in.target_position[k], in.target_velocity[k], in.target_acceleration[k]};
    d.limits = {in.max_velocity[k], in.min_velocity ? (*in.min_velocity)[k] : -in.max_velocity[k],
                in.max_acceleration[k],
                in.min_acceleration ? (*in.min_acceleration)[k] : -in.max_acceleration[k],
                in.max_jerk[k]};
    d.enabled = in.enabled[k];
    d.interface = in.interface[k];
  }
  return dofs;
}

std::vector<DofProblem> rest_to_rest_1() { return {make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1)}; }

/// Six DOFs from a moving state (some outside the limits) to full target states.
std::vector<DofProblem> six_dofs(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 3.0);
  std::vector<DofProblem> dofs;
  for (int k = 0; k < 6; ++k) {
    const double v = pos(rng), a = pos(rng), j = pos(rng);
    const double af = 0.3 * a * u(rng);
    const double vf = 0.5 * (v - af * af / (2 * j)) * u(rng);
    DofProblem d =
        make_dof({4 * u(rng), 0.5 * v * u(rng), 0.5 * a * u(rng)}, {4 * u(rng), vf, af}, v, a, j);
    if (k == 2) d.current.v = 1.5 * v;   // above the velocity limit
    if (k == 4) d.current.a = -1.4 * a;  // below the acceleration limit
    dofs.push_back(d);
  }
  return dofs;
}

TEST(Generator, UnchangedInputOnlySamples) {
  Generator<1> g{0.001};
  auto in = make_input<1>(rest_to_rest_1());
  OutputParameters<1> out;
  ASSERT_EQ(g.update(in, out), Result::Working) << g.error().message;
  EXPECT_TRUE(out.new_calculation);
  EXPECT_GE(out.calculation_duration_us, 0.0);
  EXPECT_DOUBLE_EQ(out.time, 0.001);
  EXPECT_TRUE(near_rel(out.duration(), 8.0, 1e-10));  // see test_position_solver
  for (int i = 2; i <= 1000; ++i) {
    out.pass_to_input(in);
    ASSERT_EQ(g.update(in, out), Result::Working);
    EXPECT_FALSE(out.new_calculation) << "cycle " << i;
    EXPECT_EQ(out.calculation_duration_us, 0.0);
    EXPECT_NEAR(out.time, i * 0.001, 1e-12);
  }
  // 1 s in: jerk 1 for 1 s from rest gives (1/6, 1/2, 1).
  EXPECT_NEAR(out.new_position[0], 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(out.new_velocity[0], 0.5, 1e-9);
  EXPECT_NEAR(out.new_acceleration[0], 1.0, 1e-9);
}

TEST(Generator, ChangedInputRecomputes) {
  Generator<1> g{0.001};
  auto in = make_input<1>(rest_to_rest_1());
  OutputParameters<1> out;
  for (int i = 0; i < 500; ++i) {
    ASSERT_FALSE(is_error(g.update(in, out)));
    out.pass_to_input(in);
  }
  const double p = out.new_position[0], v = out.new_velocity[0], a = out.new_acceleration[0];
  in.target_position[0] = -5.0;
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
  const double dt = g.cycle_time();
  EXPECT_DOUBLE_EQ(out.time, dt);
  // The new trajectory starts at the state given: one cycle on, |da| <= j dt.
  EXPECT_LE(std::abs(out.new_acceleration[0] - a), 1.0 * dt * (1 + 1e-9));
  EXPECT_NEAR(out.new_velocity[0], v + a * dt, dt * dt);
  EXPECT_NEAR(out.new_position[0], p + v * dt, dt * dt);
  // A change of the synchronization recomputes too.
  out.pass_to_input(in);
  in.synchronization = Synchronization::None;
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
  // A change of a limit recomputes.
  out.pass_to_input(in);
  in.max_jerk[0] = 1.5;
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_TRUE(out.new_calculation);
}

// Every field of the input, changed alone in one DOF (the third of six), recomputes; the
// same input fed back does not. Both DOF-count kinds, with and without the optional
// asymmetric bounds (absent, they are the negated maxima: setting them to exactly that is no
// change).
template <std::size_t N>
void every_field_counts() {
  const std::vector<DofProblem> dofs = six_dofs(5);
  using Field = std::function<void(InputParameters<N>&)>;
  const std::vector<std::pair<const char*, Field>> changes = {
      {"current_position", [](auto& in) { in.current_position[2] += 1e-9; }},
      {"current_velocity", [](auto& in) { in.current_velocity[2] += 1e-9; }},
      {"current_acceleration", [](auto& in) { in.current_acceleration[2] += 1e-9; }},
      {"target_position", [](auto& in) { in.target_position[2] += 1e-9; }},
      {"target_velocity", [](auto& in) { in.target_velocity[2] *= 0.5; }},
      {"target_acceleration", [](auto& in) { in.target_acceleration[2] *= 0.5; }},
      {"max_velocity", [](auto& in) { in.max_velocity[2] *= 1.5; }},
      {"max_acceleration", [](auto& in) { in.max_acceleration[2] *= 1.5; }},
      {"max_jerk", [](auto& in) { in.max_jerk[2] *= 1.5; }},
      {"min_velocity",
       [](auto& in) {
         in.min_velocity = in.max_velocity;
         for (double& v : *in.min_velocity) v = -v;
         (*in.min_velocity)[2] *= 1.5;
       }},
      {"min_acceleration",
       [](auto& in) {
         in.min_acceleration = in.max_acceleration;
         for (double& a : *in.min_acceleration) a = -a;
         (*in.min_acceleration)[2] *= 1.5;
       }},
      {"enabled", [](auto& in) { in.enabled[2] = false; }},
      {"interface", [](auto& in) { in.interface[2] = Interface::Velocity; }},
  };
  for (const auto& [name, change] : changes) {
    Generator<N> g = [&] {
      if constexpr (N == kDynamicDofs)
        return Generator<N>(dofs.size(), 0.001);
      else
        return Generator<N>(0.001);
    }();
    InputParameters<N> in = make_input<N>(dofs);
    in.min_velocity.reset();  // absent: the negated maxima
    in.min_acceleration.reset();
    OutputParameters<N> out = [&] {
      if constexpr (N == kDynamicDofs)
        return OutputParameters<N>(dofs.size());
      else
        return OutputParameters<N>();
    }();
    ASSERT_FALSE(is_error(g.update(in, out))) << name;
    for (int i = 0; i < 3; ++i) {
      out.pass_to_input(in);
      ASSERT_FALSE(is_error(g.update(in, out))) << name;
      EXPECT_FALSE(out.new_calculation) << name << ": unchanged, cycle " << i;
    }
    // The optional bounds given as exactly the negated maxima: the same problems.
    out.pass_to_input(in);
    InputParameters<N> same = in;
    same.min_velocity = in.max_velocity;
    for (double& v : *same.min_velocity) v = -v;
    ASSERT_FALSE(is_error(g.update(same, out))) << name;
    EXPECT_FALSE(out.new_calculation) << name << ": explicit symmetric bounds";
    out.pass_to_input(in);
    change(in);
    ASSERT_FALSE(is_error(g.update(in, out))) << name;
    EXPECT_TRUE(out.new_calculation) << name << " changed alone";
  }
}

TEST(Generator, EveryInputFieldCountsAsAChange) {
  every_field_counts<6>();
  every_field_counts<kDynamicDofs>();
}

template <std::size_t N>
void run_to_finish(const std::vector<DofProblem>& dofs, double cycle) {
  Generator<N> g = [&] {
    if constexpr (N == kDynamicDofs)
      return Generator<N>(dofs.size(), cycle);
    else
      return Generator<N>(cycle);
  }();
  auto in = make_input<N>(dofs);
  auto out = [&] {
    if constexpr (N == kDynamicDofs)
      return OutputParameters<N>(dofs.size());
    else
      return OutputParameters<N>();
  }();
  Result r = g.update(in, out);
  ASSERT_FALSE(is_error(r)) << g.error().message;
  const double T = out.duration();
  const Report report = check_trajectory<N>(dofs, in.synchronization, out.trajectory);
  EXPECT_TRUE(report.ok()) << report.str();
  // Cycles needed: the first with time >= T.
  const long expected_cycles = static_cast<long>(std::ceil(T / cycle - 1e-9));
  long cycles = 1;
  std::vector<double> last_a(dofs.size());
  for (std::size_t k = 0; k < dofs.size(); ++k) last_a[k] = out.new_acceleration[k];
  while (r == Result::Working && cycles < expected_cycles + 10) {
    out.pass_to_input(in);
    r = g.update(in, out);
    ++cycles;
    for (std::size_t k = 0; k < dofs.size(); ++k) {
      // Continuity of the commands: |da| <= j_max dt per cycle.
      if (dofs[k].enabled) {
        EXPECT_LE(std::abs(out.new_acceleration[k] - last_a[k]),
                  dofs[k].limits.j_max * cycle * (1 + 1e-9) + 1e-12)
            << "dof " << k << " cycle " << cycles;
      }
      last_a[k] = out.new_acceleration[k];
    }
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_NEAR(static_cast<double>(cycles), static_cast<double>(expected_cycles), 1.0);
  // The last output is the trajectory at its time, which is >= T: the target, integrated with
  // zero jerk for less than one cycle.
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (!dofs[k].enabled || dofs[k].interface != Interface::Position) continue;
    const double over = out.time - T;
    const State& f = dofs[k].target;
    const State want = integrate(f, 0.0, over);
    EXPECT_NEAR(out.new_position[k], want.p, 1e-8 * std::max(1.0, std::abs(f.p))) << k;
    EXPECT_NEAR(out.new_velocity[k], want.v, 1e-8 * std::max(1.0, std::abs(f.v))) << k;
  }
  // Finished stays Finished.
  out.pass_to_input(in);
  EXPECT_EQ(g.update(in, out), Result::Finished);
  EXPECT_FALSE(out.new_calculation);
}

TEST(Generator, FinishedAtTheEnd) {
  run_to_finish<1>(rest_to_rest_1(), 0.001);
  run_to_finish<0>(rest_to_rest_1(), 0.001);
  run_to_finish<6>(six_dofs(1), 0.001);
  run_to_finish<0>(six_dofs(2), 0.004);
}

TEST(Generator, CompileTimeAndRunTimeDofCountsAgree) {
  const auto dofs = six_dofs(3);
  Generator<6> gs{0.001};
  Generator<0> gd(6, 0.001);
  auto is = make_input<6>(dofs);
  auto id = make_input<0>(dofs);
  OutputParameters<6> os;
  OutputParameters<0> od(6);
  EXPECT_EQ(gd.dofs(), 6u);
  for (int i = 0; i < 3000; ++i) {
    const Result rs = gs.update(is, os);
    const Result rd = gd.update(id, od);
    ASSERT_EQ(rs, rd) << i;
    ASSERT_FALSE(is_error(rs)) << gs.error().message;
    for (std::size_t k = 0; k < 6; ++k) {
      ASSERT_EQ(os.new_position[k], od.new_position[k]) << i;
      ASSERT_EQ(os.new_velocity[k], od.new_velocity[k]) << i;
      ASSERT_EQ(os.new_acceleration[k], od.new_acceleration[k]) << i;
    }
    ASSERT_EQ(os.new_calculation, od.new_calculation);
    os.pass_to_input(is);
    od.pass_to_input(id);
  }
}

/// Re-plans every cycle from the previous output and counts the cycles to Finished.
/// fresh: a new generator each cycle; otherwise one generator and a 1-ulp change of the
/// current position each cycle (which forces a recalculation).
template <std::size_t N>
void replan_every_cycle(const std::vector<DofProblem>& dofs, double cycle, bool fresh) {
  auto make_gen = [&] {
    if constexpr (N == kDynamicDofs)
      return Generator<N>(dofs.size(), cycle);
    else
      return Generator<N>(cycle);
  };
  auto make_out = [&] {
    if constexpr (N == kDynamicDofs)
      return OutputParameters<N>(dofs.size());
    else
      return OutputParameters<N>();
  };
  auto in = make_input<N>(dofs);
  Generator<N> first = make_gen();
  auto out = make_out();
  ASSERT_FALSE(is_error(first.update(in, out))) << first.error().message;
  const double T0 = out.duration();
  const long planned = static_cast<long>(std::ceil(T0 / cycle - 1e-9));

  Generator<N> g = make_gen();
  Result r = Result::Working;
  long cycles = 0;
  double worst = 0.0;  // largest |elapsed + remaining - T0|
  while (r == Result::Working && cycles < planned + 50) {
    if (cycles > 0) {
      out.pass_to_input(in);
      if (!fresh) {
        in.current_position[0] = std::nextafter(
            in.current_position[0], cycles % 2 ? std::numeric_limits<double>::infinity() : 0.0);
      }
    }
    if (fresh) g = make_gen();
    r = g.update(in, out);
    ASSERT_FALSE(is_error(r)) << "cycle " << cycles << ": " << g.error().message
                              << "\nthe input of that cycle:\n"
                              << to_json_line("replan-cycle-" + std::to_string(cycles),
                                              problems_of(in), in.synchronization);
    EXPECT_TRUE(out.new_calculation);
    worst = std::max(worst, std::abs(cycles * cycle + out.duration() - T0));
    ++cycles;
  }
  EXPECT_EQ(r, Result::Finished);
  EXPECT_LE(std::abs(cycles - planned), 1)
      << "re-planned every cycle: " << cycles << " cycles, the first plan " << planned
      << " (T0 = " << T0 << "); worst drift of the arrival time " << worst << " s\n"
      << to_json_line("replan", dofs, in.synchronization);
  for (std::size_t k = 0; k < dofs.size(); ++k) {
    if (!dofs[k].enabled || dofs[k].interface != Interface::Position) continue;
    const double over = out.time - out.duration();
    const State want = integrate(dofs[k].target, 0.0, over);
    EXPECT_NEAR(out.new_position[k], want.p, 1e-6 * std::max(1.0, std::abs(want.p))) << k;
    EXPECT_NEAR(out.new_velocity[k], want.v, 1e-6 * std::max(1.0, std::abs(want.v))) << k;
  }
}

TEST(Generator, ReplanEveryCycleArrivesWithTheFirstPlan) {
  replan_every_cycle<1>(rest_to_rest_1(), 0.001, true);
  replan_every_cycle<0>(rest_to_rest_1(), 0.001, false);
  // Out of the limits at the start: the brake is re-planned every cycle too.
  replan_every_cycle<1>({make_dof({0, 3, 0}, {6, 0, 0}, 2, 1, 1)}, 0.001, true);
}

// Six DOFs from moving states (one above its velocity limit, one below its acceleration
// limit) to full target states. In the last part of such a motion every DOF is on its last
// arcs and its feasible set shrinks to isolated durations (a unique velocity change that
// also reaches the position), which a state sampled a rounding off the previous plan must
// still find; the synchronized duration would otherwise jump to the next interval, seconds
// later.
TEST(Generator, ReplanEveryCycleSixDofs) {
  for (std::uint64_t seed = 10; seed < 22; ++seed) {
    replan_every_cycle<6>(six_dofs(seed), seed % 2 ? 0.001 : 0.002, true);
    replan_every_cycle<0>(six_dofs(seed), 0.002, false);
  }
}

/// 1 to 7 DOFs with asymmetric limits, moving (some outside their limits) to full target
/// states; some DOFs on the velocity interface, some disabled.
std::vector<DofProblem> random_dofs(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.5, 3.0), ratio(0.4, 1.0);
  std::uniform_int_distribution<int> count(1, 7), kind(0, 9);
  std::vector<DofProblem> dofs;
  const int n = count(rng);
  for (int k = 0; k < n; ++k) {
    const double v = pos(rng), a = pos(rng), j = pos(rng);
    const double v_lo = -v * ratio(rng), a_lo = -a * ratio(rng);
    const double af = 0.3 * std::min(a, -a_lo) * u(rng);
    const double band = std::min(v, -v_lo) - af * af / (2 * j);
    DofProblem d = make_dof({4 * u(rng), 0.5 * v * u(rng), 0.5 * a * u(rng)},
                            {4 * u(rng), 0.5 * band * u(rng), af}, v, a, j);
    d.limits.v_min = v_lo;
    d.limits.a_min = a_lo;
    const int what = kind(rng);
    if (what == 0) d.current.v = 1.5 * v;     // above the velocity limit
    if (what == 1) d.current.a = 1.4 * a_lo;  // below the acceleration limit
    if (what == 2) d.interface = Interface::Velocity;
    if (what == 3 && n > 1) d.enabled = false;
    dofs.push_back(d);
  }
  return dofs;
}

TEST(Generator, ReplanEveryCycleRandomProblems) {
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    replan_every_cycle<0>(random_dofs(seed), seed % 3 == 0 ? 0.004 : 0.001, true);
  }
}

// The generator keeps working storage per DOF between calculations (its scratch, with notes
// such as a DOF's brake); none of it may carry over. Each problem is calculated once by a
// generator that has solved the ones before, once by a fresh one: the trajectories must be
// the same to the bit. The problems mix, slot by slot, starts inside the limits and starts
// that need a brake, and both interfaces.
TEST(Generator, ACalculationDoesNotDependOnTheOnesBefore) {
  Generator<kDynamicDofs> used(7, 0.001);
  int compared = 0;
  for (std::uint64_t seed = 0; seed < 400; ++seed) {
    const auto dofs = random_dofs(seed);
    if (dofs.size() != 7) continue;
    const auto in = make_input<kDynamicDofs>(dofs);
    Trajectory<kDynamicDofs> after(7), alone(7);
    Generator<kDynamicDofs> fresh(7, 0.001);
    const Result r = used.calculate(in, after);
    ASSERT_EQ(r, fresh.calculate(in, alone)) << seed;
    if (is_error(r)) continue;
    ++compared;
    ASSERT_EQ(after.duration(), alone.duration()) << seed;
    for (std::size_t k = 0; k < 7; ++k) {
      const Profile &x = after.profile(k), &y = alone.profile(k);
      ASSERT_EQ(x.size(), y.size()) << seed << " DOF " << k;
      for (std::size_t i = 0; i < x.size(); ++i) {
        EXPECT_EQ(x[i].duration, y[i].duration) << seed << " DOF " << k << " segment " << i;
        EXPECT_EQ(x[i].jerk, y[i].jerk) << seed << " DOF " << k << " segment " << i;
      }
    }
  }
  EXPECT_GT(compared, 30);
}

TEST(Generator, ReplanEveryCycleVelocityInterface) {
  std::vector<DofProblem> dofs{make_velocity_dof(0, 0, 3, 0, 1, 1),
                               make_velocity_dof(1, 3, 6.5, 0, 1, 1),
                               make_velocity_dof(0, 0.5, -1, 0.25, 1, 2)};
  replan_every_cycle<3>(dofs, 0.001, true);
}

TEST(Generator, CapacityAndSizeMismatch) {
  Generator<0> g(3, 0.001);
  OutputParameters<0> out(3);
  std::vector<DofProblem> four(4, make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1));
  auto in4 = make_input<0>(four);
  EXPECT_EQ(g.update(in4, out), Result::ErrorCapacity);
  EXPECT_EQ(g.error().code, Result::ErrorCapacity);
  std::vector<DofProblem> two(2, make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1));
  auto in2 = make_input<0>(two);
  EXPECT_EQ(g.update(in2, out), Result::ErrorSizeMismatch);
  std::vector<DofProblem> three(3, make_dof({0, 0, 0}, {1, 0, 0}, 1, 1, 1));
  auto in3 = make_input<0>(three);
  in3.max_jerk.resize(2);
  EXPECT_EQ(g.update(in3, out), Result::ErrorSizeMismatch);
  in3 = make_input<0>(three);
  in3.min_velocity->resize(4);
  EXPECT_EQ(g.update(in3, out), Result::ErrorSizeMismatch);
  in3 = make_input<0>(three);
  in3.enabled.resize(1);
  EXPECT_EQ(g.update(in3, out), Result::ErrorSizeMismatch);
  in3 = make_input<0>(three);
  EXPECT_EQ(g.update(in3, out), Result::Working) << g.error().message;
  // calculate() reports the same.
  Trajectory<0> t(3);
  EXPECT_EQ(g.calculate(in4, t), Result::ErrorCapacity);
  EXPECT_EQ(g.calculate(in3, t), Result::Working);
  // A trajectory of another DOF count is refused (the problems are written into it).
  Trajectory<0> small(2), large(4);
  EXPECT_EQ(g.calculate(in3, small), Result::ErrorCapacity);
  EXPECT_EQ(g.calculate(in3, large), Result::ErrorCapacity);
  EXPECT_EQ(g.error().code, Result::ErrorCapacity);
}

TEST(Generator, InvalidCycleTime) {
  Generator<1> g{0.001};
  auto in = make_input<1>(rest_to_rest_1());
  OutputParameters<1> out;
  for (double dt : {0.0, -1e-3, std::numeric_limits<double>::quiet_NaN(),
                    std::numeric_limits<double>::infinity()}) {
    g.set_cycle_time(dt);
    EXPECT_EQ(g.update(in, out), Result::ErrorInvalidCycleTime) << dt;
  }
}

// The cycle time is the generator's, given at construction: each update() advances the
// trajectory by it (0.004 s here, not a default 0.001 s), and a new value takes effect at the
// next call without a recalculation (continuous durations).
TEST(Generator, AdvancesByItsCycleTime) {
  Generator<1> g{0.004};
  EXPECT_EQ(g.cycle_time(), 0.004);
  auto in = make_input<1>(rest_to_rest_1());
  OutputParameters<1> out;
  ASSERT_EQ(g.update(in, out), Result::Working) << g.error().message;
  EXPECT_EQ(out.time, 0.004);
  EXPECT_EQ(out.new_position[0], out.trajectory.at_time(0, 0.004).p);
  out.pass_to_input(in);
  g.set_cycle_time(0.002);
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_EQ(out.time, 0.004 + 0.002);
}

TEST(Generator, CalculateGivesTheTrajectoryUpdateFollows) {
  const auto dofs = six_dofs(7);
  Generator<6> g{0.001};
  auto in = make_input<6>(dofs);
  Trajectory<6> t;
  ASSERT_EQ(g.calculate(in, t), Result::Working) << g.error().message;
  const Report r = check_trajectory<6>(dofs, in.synchronization, t);
  EXPECT_TRUE(r.ok()) << r.str() << to_json_line("g", dofs, in.synchronization);
  OutputParameters<6> out;
  ASSERT_EQ(g.update(in, out), Result::Working);
  EXPECT_EQ(out.duration(), t.duration());
  for (std::size_t k = 0; k < 6; ++k) {
    EXPECT_EQ(out.new_position[k], t.at_time(k, g.cycle_time()).p);
  }
}

// A synchronized DOF's minimum is left unknown by the calculation when it is not the
// limiting one; the trajectory works it out when asked, and it is the DOF's minimum alone.
TEST(Generator, TrajectoryGivesEveryMinimum) {
  for (std::uint64_t seed = 30; seed < 40; ++seed) {
    const auto dofs = six_dofs(seed);
    Generator<6> g{0.001};
    const auto in = make_input<6>(dofs);
    Trajectory<6> t;
    ASSERT_EQ(g.calculate(in, t), Result::Working) << g.error().message;
    double longest = 0.0;
    for (std::size_t k = 0; k < 6; ++k) {
      const Plan alone = plan(dofs[k]);
      ASSERT_EQ(alone.result, Result::Working) << alone.error.message;
      EXPECT_TRUE(near_rel(t.minimum_duration(k), alone.duration(), 1e-12)) << "seed " << seed;
      EXPECT_EQ(t.minimum_duration(k), t.minimum_duration(k));  // the same at every call
      longest = std::max(longest, t.minimum_duration(k));
    }
    EXPECT_GE(t.duration(), longest * (1.0 - 1e-12));
  }
}

}  // namespace
}  // namespace steady::otg::testing
