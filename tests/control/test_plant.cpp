// The synthetic plant itself: a stable inner loop, sensors, faults.
#include <gtest/gtest.h>

#include <cmath>

#include "plant.hpp"

namespace steady::control::testing {
namespace {

TEST(Plant, InnerLoopIsLyapunovStable) {
  PlantConfig pc;
  pc.dofs = 2;
  Plant plant(pc);
  std::array<otg::State, kMaxDofs> start{};
  start[0] = {0.1, 0.5, 0.0};
  start[1] = {-0.2, 0.0, 0.0};
  plant.reset({start.data(), 2});
  std::array<otg::State, kMaxDofs> cmd{};  // hold p = 0
  for (std::size_t k = 0; k < 2; ++k) {
    double v_prev = plant.lyapunov(k, 0.0);
    const double v0 = v_prev;
    Plant p(pc);
    p.reset({start.data(), 2});
    for (int i = 0; i < 200; ++i) {
      p.step({cmd.data(), 2});
      const double v = p.lyapunov(k, 0.0);
      // V̇ = -kd·ẋ² <= 0; semi-implicit Euler keeps it within a small ripple.
      EXPECT_LE(v, v_prev * 1.02 + 1e-15) << "DOF " << k << " cycle " << i;
      v_prev = v;
    }
    EXPECT_LT(v_prev, 1e-6 * v0) << k;
  }
}

TEST(Plant, TracksAMovingCommand) {
  PlantConfig pc;
  Plant plant(pc);
  std::array<otg::State, kMaxDofs> cmd{};
  plant.reset({cmd.data(), 1});
  for (int i = 0; i < 1000; ++i) {
    const double t = (i + 1) * pc.cycle_time;
    cmd[0] = {0.1 * std::sin(t), 0.1 * std::cos(t), -0.1 * std::sin(t)};
    plant.step({cmd.data(), 1});
  }
  EXPECT_NEAR(plant.position(0), cmd[0].p, 1e-4);
}

TEST(Plant, SensorsAndContact) {
  PlantConfig pc;
  pc.dofs = 1;
  pc.wall_position[0] = 0.0;
  pc.surface_position[0] = 0.3;
  pc.feature_target[0] = 0.05;
  Plant plant(pc);
  std::array<otg::State, kMaxDofs> s{};
  s[0] = {0.001, 0.0, 0.0};  // 1 mm into a 2e4 N/m wall: 20 N
  plant.reset({s.data(), 1});
  Signals sig;
  plant.read(sig);
  EXPECT_NEAR(sig.value(Channel::Force, 0), 20.0, 0.01);
  EXPECT_NEAR(sig.value(Channel::Distance, 0), 0.299, 1e-5);
  EXPECT_NEAR(sig.value(Channel::Feature, 0), -0.049, 1e-5);
  EXPECT_NEAR(sig.value(Channel::MeasuredPosition, 0), 0.001, 1e-6);
  EXPECT_EQ(sig(Channel::Force, 0).sequence, 1u);
  Signals again;
  plant.read(again);
  EXPECT_NE(again.value(Channel::Force, 0), sig.value(Channel::Force, 0));  // noise
}

TEST(Plant, Faults) {
  PlantConfig pc;
  Plant plant(pc);
  std::array<otg::State, kMaxDofs> s{};
  plant.reset({s.data(), 1});
  Signals a, b;
  plant.read(a);
  plant.inject(Channel::Force, 0, SensorFault::Freeze);
  plant.inject(Channel::Distance, 0, SensorFault::Stale);
  plant.inject(Channel::Feature, 0, SensorFault::NaN);
  plant.inject(Channel::MeasuredPosition, 0, SensorFault::Jump, 1.0);
  plant.read(b);
  EXPECT_EQ(b.value(Channel::Force, 0), a.value(Channel::Force, 0));
  EXPECT_EQ(b(Channel::Force, 0).sequence, 2u);
  EXPECT_EQ(b(Channel::Distance, 0).sequence, 1u);
  EXPECT_TRUE(std::isnan(b.value(Channel::Feature, 0)));
  EXPECT_NEAR(b.value(Channel::MeasuredPosition, 0), 1.0, 1e-5);
  plant.clear_faults();
  plant.read(b);
  EXPECT_TRUE(std::isfinite(b.value(Channel::Feature, 0)));
}

TEST(Plant, ActuatorSaturates) {
  PlantConfig pc;
  pc.u_max[0] = 5.0;
  Plant plant(pc);
  std::array<otg::State, kMaxDofs> cmd{};
  plant.reset({cmd.data(), 1});
  cmd[0] = {1.0, 0.0, 0.0};  // a far step
  plant.step({cmd.data(), 1});
  EXPECT_EQ(plant.effort(0), 5.0);
}

}  // namespace
}  // namespace steady::control::testing
