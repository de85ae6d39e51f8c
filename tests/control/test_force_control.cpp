// Force control (admittance) against the plant's spring contact.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "continuity.hpp"
#include "plant.hpp"
#include "steady/control/controllers/force_control.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(ForceControl, RejectsNegativeGain) {
  testing::ViewFixture f(2);
  ForceControl::Config c;
  c.gain[1] = -0.1;
  ForceControl fc(c);
  try {
    fc.configure(f.submodule_setup());
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gain of DOF 1 is -0.1"), std::string::npos) << e.what();
  }
}

TEST(ForceControl, AccelerationFollowsForceError) {
  testing::ViewFixture f(1);
  ForceControl::Config c;
  c.gain[0] = 0.5;
  c.damping[0] = 0.0;
  ForceControl fc(c);
  fc.configure(f.submodule_setup());
  fc.set_setpoint(0, {10.0, 0.0, 0.0});
  f.signals.sample(Channel::Force, 0, 4.0);
  std::array<otg::State, kMaxDofs> cmd{};
  // a_des = 0.5·(10 - 4) = 3 m/s²; one cycle of j_max = 100 gives a = 0.1 m/s².
  fc.update(f.context(), DofSet{0}, {cmd.data(), 1});
  EXPECT_NEAR(cmd[0].a, 0.1, 1e-12);
}

// A well-tuned admittance settles on the force set-point against a stiff wall.
TEST(ForceControl, SettlesOnTheSetpointAgainstAWall) {
  testing::PlantConfig pc;
  pc.dofs = 1;
  pc.wall_position[0] = 0.01;
  pc.wall_stiffness = 2e4;
  testing::Plant plant(pc);
  testing::ViewFixture f(1);
  f.limits[0] = {0.2, 5.0, 200.0};
  ForceControl::Config c;
  // Outer loop: ω² = gain·k = 2e-3·2e4 = 40 (6.3 rad/s), damping 2ζω with ζ ≈ 1.
  c.gain[0] = 2e-3;
  c.damping[0] = 12.0;
  ForceControl fc(c);
  fc.configure(f.submodule_setup());
  fc.set_setpoint(0, {20.0, 0.0, 0.0});
  std::array<otg::State, kMaxDofs> cmd{};
  plant.reset({cmd.data(), 1});
  for (int i = 0; i < 6000; ++i) {
    plant.read(f.signals);
    const otg::State prev = cmd[0];
    fc.update(f.context(), DofSet{0}, {cmd.data(), 1});
    ASSERT_EQ(testing::check_step(prev, cmd[0], f.limits[0].j_max, f.dt), "") << i;
    ASSERT_EQ(testing::check_limits(cmd[0], f.limits[0]), "") << i;
    plant.step({cmd.data(), 1});
    f.advance();
  }
  // 20 N against 2e4 N/m: 1 mm into the wall.
  EXPECT_NEAR(plant.contact_force(0), 20.0, 0.5);
  EXPECT_NEAR(plant.position(0), 0.011, 5e-5);
}

}  // namespace
}  // namespace steady::control
