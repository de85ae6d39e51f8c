// Distance control holds a set distance to the plant's surface.
#include <gtest/gtest.h>

#include <stdexcept>

#include "continuity.hpp"
#include "plant.hpp"
#include "steady/control/controllers/distance_control.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(DistanceControl, RejectsZeroDirection) {
  testing::ViewFixture f(1);
  DistanceControl::Config c;
  c.gain[0] = 1.0;
  DistanceControl dc(c);
  EXPECT_THROW(dc.configure(f.submodule_setup()), std::invalid_argument);
}

TEST(DistanceControl, HoldsTheDistance) {
  testing::PlantConfig pc;
  pc.dofs = 2;
  pc.surface_position = testing::PlantConfig::filled(0.5);
  testing::Plant plant(pc);
  testing::ViewFixture f(2);
  DistanceControl::Config c;
  c.gain = testing::PlantConfig::filled(5.0);
  c.direction = testing::PlantConfig::filled(1.0);
  DistanceControl dc(c);
  dc.configure(f.submodule_setup());
  dc.set_setpoint(0, {0.1, 0.0, 0.0});
  dc.set_setpoint(1, {0.3, 0.0, 0.0});
  std::array<otg::State, kMaxDofs> cmd{};
  plant.reset({cmd.data(), 2});
  for (int i = 0; i < 4000; ++i) {
    plant.read(f.signals);
    const auto prev = cmd;
    dc.update(f.context(), DofSet{0, 1}, {cmd.data(), 2});
    for (std::size_t k = 0; k < 2; ++k) {
      ASSERT_EQ(testing::check_step(prev[k], cmd[k], f.limits[k].j_max, f.dt), "") << i;
      ASSERT_EQ(testing::check_limits(cmd[k], f.limits[k]), "") << i;
    }
    plant.step({cmd.data(), 2});
    f.advance();
  }
  // Surface at 0.5 m: distance 0.1 m means x = 0.4 m, 0.3 m means x = 0.2 m.
  EXPECT_NEAR(plant.position(0), 0.4, 1e-4);
  EXPECT_NEAR(plant.position(1), 0.2, 1e-4);
}

}  // namespace
}  // namespace steady::control
