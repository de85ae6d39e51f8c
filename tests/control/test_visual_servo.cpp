// Visual servoing through the pseudo-inverse of the interaction matrix.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "continuity.hpp"
#include "plant.hpp"
#include "steady/control/controllers/visual_servo.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(VisualServo, PseudoInverseOfATallMatrix) {
  testing::ViewFixture f(2);
  VisualServo::Config c;
  c.features = 3;
  // L = [[1, 0], [0, 2], [1, 1]] (3 × 2). LᵀL = [[2, 1], [1, 5]], det 9,
  // (LᵀL)⁻¹ = [[5, -1], [-1, 2]]/9, L⁺ = (LᵀL)⁻¹Lᵀ = [[5, -2, 4], [-1, 4, 1]]/9.
  const double l[] = {1, 0, 0, 2, 1, 1};
  for (int i = 0; i < 6; ++i) c.interaction[static_cast<std::size_t>(i)] = l[i];
  VisualServo vs(c);
  vs.configure(f.submodule_setup());
  const double expected[2][3] = {{5, -2, 4}, {-1, 4, 1}};
  for (std::size_t a = 0; a < 2; ++a) {
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(vs.pseudo_inverse(a, i), expected[a][i] / 9.0, 1e-14);
    }
  }
}

TEST(VisualServo, RejectsRankDeficientMatrix) {
  testing::ViewFixture f(2);
  VisualServo::Config c;
  c.features = 2;
  c.interaction[0] = 1.0;
  c.interaction[1] = 2.0;
  c.interaction[2] = 2.0;
  c.interaction[3] = 4.0;
  VisualServo vs(c);
  EXPECT_THROW(vs.configure(f.submodule_setup()), std::invalid_argument);
}

TEST(VisualServo, DrivesFeatureErrorToZero) {
  testing::PlantConfig pc;
  pc.dofs = 3;
  pc.feature_target = {0.2, -0.1, 0.05};
  testing::Plant plant(pc);
  testing::ViewFixture f(3);
  VisualServo::Config c;  // identity: the features are the pose error
  c.gain = 4.0;
  VisualServo vs(c);
  vs.configure(f.submodule_setup());
  std::array<otg::State, kMaxDofs> cmd{};
  plant.reset({cmd.data(), 3});
  for (int i = 0; i < 4000; ++i) {
    plant.read(f.signals);
    const auto prev = cmd;
    vs.update(f.context(), DofSet{0, 1, 2}, {cmd.data(), 3});
    for (std::size_t k = 0; k < 3; ++k) {
      ASSERT_EQ(testing::check_step(prev[k], cmd[k], f.limits[k].j_max, f.dt), "") << i;
    }
    plant.step({cmd.data(), 3});
    f.advance();
  }
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(plant.position(k), pc.feature_target[k], 1e-4) << k;
  }
}

}  // namespace
}  // namespace steady::control
