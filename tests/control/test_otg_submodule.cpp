// The OTG submodules: velocity backup, position backup, trajectory follower.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "continuity.hpp"
#include "steady/control/controllers/otg_submodule.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

// Runs `sub` on `owned` from `cmd` until finished (or max cycles); checks every cycle.
int run_until_finished(OtgSubmodule& sub, testing::ViewFixture& f, DofSet owned,
                       std::array<otg::State, kMaxDofs>& cmd, int max_cycles) {
  for (int i = 0; i < max_cycles; ++i) {
    const auto prev = cmd;
    const SubmoduleStatus s = sub.update(f.context(), owned, {cmd.data(), f.dofs});
    EXPECT_NE(s, SubmoduleStatus::Error) << sub.last_error().message;
    if (s == SubmoduleStatus::Error) return -1;
    for (std::size_t k : owned) {
      EXPECT_EQ(testing::check_step(prev[k], cmd[k], f.limits[k].j_max, f.dt), "")
          << "DOF " << k << " cycle " << i;
    }
    f.advance();
    if (s == SubmoduleStatus::Finished) return i + 1;
  }
  return max_cycles;
}

TEST(VelocityOtg, StopsFromTheCommandedState) {
  testing::ViewFixture f(3);
  VelocityOtg v;
  v.configure(f.submodule_setup());
  EXPECT_EQ(v.name(), "velocity_otg");
  std::array<otg::State, kMaxDofs> cmd{};
  cmd[0] = {0.1, 0.8, 3.0};
  cmd[2] = {-0.2, -0.5, -8.0};
  const otg::State untouched = {7.0, 0.3, 0.0};
  cmd[1] = untouched;
  v.activate(DofSet{0, 2}, {cmd.data(), 3}, f.signals);
  const int cycles = run_until_finished(v, f, DofSet{0, 2}, cmd, 5000);
  ASSERT_GT(cycles, 0);
  EXPECT_LT(cycles, 5000);
  for (std::size_t k : DofSet{0, 2}) {
    EXPECT_NEAR(cmd[k].v, 0.0, 1e-8);
    EXPECT_NEAR(cmd[k].a, 0.0, 1e-8);
  }
  EXPECT_EQ(cmd[1].p, untouched.p);  // not owned
  EXPECT_EQ(v.finished(), (DofSet{0, 2}));
  // Holds: more cycles keep it at rest.
  const double p = cmd[0].p;
  run_until_finished(v, f, DofSet{0, 2}, cmd, 10);
  EXPECT_NEAR(cmd[0].p, p, 1e-9);
}

// The backups plan with the OTG's whole limit record (MotionLimits::to_otg): a forward stop
// decelerates with a_min (here -1, a_max 10), a backward one with a_max. From v 0.8 at rest
// in a, with j 100: forward 0.8/1 + 1/100 = 0.81 s, never below a = -1; backward 0.8/10 +
// 10/100 = 0.18 s.
TEST(VelocityOtg, StopsWithTheAsymmetricBounds) {
  testing::ViewFixture f(2);
  f.limits[0].a_min = -1.0;
  f.limits[1].a_min = -1.0;
  VelocityOtg v;
  v.configure(f.submodule_setup());
  std::array<otg::State, kMaxDofs> cmd{};
  cmd[0] = {0.0, 0.8, 0.0};
  cmd[1] = {0.0, -0.8, 0.0};
  v.activate(DofSet{0}, {cmd.data(), 2}, f.signals);
  double lowest = 0.0;
  int cycles = 0;
  for (; cycles < 2000; ++cycles) {
    const SubmoduleStatus s = v.update(f.context(), DofSet{0}, {cmd.data(), 2});
    ASSERT_NE(s, SubmoduleStatus::Error) << v.last_error().message;
    lowest = std::min(lowest, cmd[0].a);
    f.advance();
    if (s == SubmoduleStatus::Finished) break;
  }
  EXPECT_NEAR(lowest, -1.0, 1e-12);
  EXPECT_NEAR(cycles + 1, 810, 1);
  VelocityOtg back;
  back.configure(f.submodule_setup());
  back.activate(DofSet{1}, {cmd.data(), 2}, f.signals);
  const int back_cycles = run_until_finished(back, f, DofSet{1}, cmd, 2000);
  EXPECT_NEAR(back_cycles, 180, 1);
  EXPECT_NEAR(cmd[1].v, 0.0, 1e-9);
}

TEST(VelocityOtg, TargetVelocityFromSetpoint) {
  testing::ViewFixture f(1);
  VelocityOtg v;
  v.configure(f.submodule_setup());
  v.set_setpoint(0, {0.0, 0.4, 0.0});
  std::array<otg::State, kMaxDofs> cmd{};
  ASSERT_GT(run_until_finished(v, f, DofSet{0}, cmd, 3000), 0);
  EXPECT_NEAR(cmd[0].v, 0.4, 1e-8);
  EXPECT_NEAR(cmd[0].a, 0.0, 1e-8);
}

TEST(PositionOtg, AllDofsArriveTogetherAtTheSafePose) {
  testing::ViewFixture f(3);
  PositionOtg p;
  p.configure(f.submodule_setup());
  EXPECT_EQ(p.name(), "position_otg");
  std::array<otg::State, kMaxDofs> cmd{};
  cmd[0] = {0.0, 0.5, 0.0};
  cmd[1] = {0.3, 0.0, 0.0};
  cmd[2] = {-0.1, -0.2, 2.0};
  const double pose[3] = {0.2, 0.0, 0.4};
  for (std::size_t k = 0; k < 3; ++k) p.set_setpoint(k, {pose[k], 0.0, 0.0});
  p.activate(DofSet::first(3), {cmd.data(), 3}, f.signals);
  // Record when each DOF reaches its target: with time synchronization, the same cycle.
  std::array<int, 3> arrived{-1, -1, -1};
  for (int i = 0; i < 5000; ++i) {
    const auto prev = cmd;
    const SubmoduleStatus s = p.update(f.context(), DofSet::first(3), {cmd.data(), 3});
    ASSERT_NE(s, SubmoduleStatus::Error) << p.last_error().message;
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(testing::check_step(prev[k], cmd[k], f.limits[k].j_max, f.dt), "") << i;
      ASSERT_EQ(testing::check_limits(cmd[k], f.limits[k]), "") << i;
      const bool there = std::abs(cmd[k].p - pose[k]) < 1e-8 && std::abs(cmd[k].v) < 1e-8;
      if (there && arrived[k] < 0) arrived[k] = i;
      if (!there) arrived[k] = -1;
    }
    f.advance();
    if (s == SubmoduleStatus::Finished) break;
  }
  EXPECT_GE(arrived[0], 0);
  EXPECT_EQ(arrived[0], arrived[1]);
  EXPECT_EQ(arrived[1], arrived[2]);
}

TEST(TrajectoryFollower, NewTargetReplansContinuously) {
  testing::ViewFixture f(2);
  TrajectoryFollower t;
  t.configure(f.submodule_setup());
  std::array<otg::State, kMaxDofs> cmd{};
  t.set_setpoint(0, {0.5, 0.0, 0.0});
  t.set_setpoint(1, {-0.5, 0.0, 0.0});
  run_until_finished(t, f, DofSet{0, 1}, cmd, 200);  // partway
  t.set_setpoint(0, {-0.2, 0.0, 0.0});               // a new target mid-motion
  ASSERT_GT(run_until_finished(t, f, DofSet{0, 1}, cmd, 5000), 0);
  EXPECT_NEAR(cmd[0].p, -0.2, 1e-8);
  EXPECT_NEAR(cmd[1].p, -0.5, 1e-8);
}

// An OTG error never leaves the command discontinuous: a non-finite target makes the
// generator refuse, and the DOF gets a jerk-limited stop.
TEST(OtgSubmodule, ErrorGivesAContinuousStop) {
  testing::ViewFixture f(1);
  VelocityOtg v;
  v.configure(f.submodule_setup());
  v.set_setpoint(0, {0.0, std::nan(""), 0.0});
  std::array<otg::State, kMaxDofs> cmd{};
  cmd[0] = {0.0, 0.5, 2.0};
  for (int i = 0; i < 2000; ++i) {
    const auto prev = cmd;
    EXPECT_EQ(v.update(f.context(), DofSet{0}, {cmd.data(), 1}), SubmoduleStatus::Error);
    ASSERT_EQ(testing::check_step(prev[0], cmd[0], f.limits[0].j_max, f.dt), "") << i;
    f.advance();
  }
  EXPECT_TRUE(otg::is_error(v.last_result()));
  EXPECT_NEAR(cmd[0].v, 0.0, 1e-6);
}

}  // namespace
}  // namespace steady::control
