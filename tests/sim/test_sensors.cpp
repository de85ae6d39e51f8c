// Sensor models: force/torque compensation, camera projection, rates, latency, noise, range.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim_paths.hpp"
#include "steady/sim/mujoco_arm.hpp"
#include "steady/sim/sensors.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

class SensorsTest : public ::testing::Test {
 protected:
  SensorsTest()
      : model_(test::model_path()), arm_(model_), plant_(describe_mujoco_arm(model_.get())) {
    JointVector q;
    q << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
    arm_.reset(q);
  }
  MujocoArmModel model_;
  MujocoArm arm_;
  ArmDescription plant_;
};

TEST_F(SensorsTest, ForceTorqueCompensatesTheToolWeight) {
  // With the plant's own tool numbers, a free arm at rest reads no force and no torque.
  SensorSuite exact(SensorSuiteConfig{}, plant_.tool, plant_.p_6T - plant_.p_6F, 0.001);
  const auto v = exact.physical(arm_.readout());
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(v[i], 0.0, 1e-9) << to_string(static_cast<SensorChannel>(i));
  // With the controller's 2.4 kg estimate of the 2.5 kg tool: 0.1 kg · 9.81 upwards is left.
  const ArmDescription ctrl = rx60_controller_description();
  SensorSuite est(SensorSuiteConfig{}, ctrl.tool, ctrl.p_6T - ctrl.p_6F, 0.001);
  EXPECT_NEAR(est.physical(arm_.readout())[2], 0.1 * 9.81, 1e-9);
}

TEST_F(SensorsTest, CameraSeesTheTargetAndProjectsLikeAPinhole) {
  SensorSuite s(SensorSuiteConfig{}, plant_.tool, plant_.p_6T - plant_.p_6F, 0.001);
  const PlantReadout r = arm_.readout();
  const auto v = s.physical(r);
  const double u = v[static_cast<std::size_t>(SensorChannel::ImageU)];
  const double w = v[static_cast<std::size_t>(SensorChannel::ImageV)];
  const double side = v[static_cast<std::size_t>(SensorChannel::ImageSize)];
  EXPECT_TRUE(u > 0 && u < 640 && w > 0 && w < 480);
  // A 40 mm square at depth Z spans f · 0.04 / Z pixels (the camera looks straight down).
  const double depth = s.project(r, r.p_W_markers[0]).z();
  EXPECT_NEAR(side, 600.0 * 0.04 / depth, 1e-6);
  // A point on the optical axis lands on the principal point.
  const Eigen::Vector3d on_axis = r.p_WC + 0.3 * r.R_WC.col(2);
  const Eigen::Vector3d p = s.project(r, on_axis);
  EXPECT_NEAR(p.x(), 320.0, 1e-9);
  EXPECT_NEAR(p.y(), 240.0, 1e-9);
  // Behind the camera: NaN.
  EXPECT_TRUE(std::isnan(s.project(r, r.p_WC - 0.1 * r.R_WC.col(2)).x()));
}

TEST_F(SensorsTest, RateLatencyNoiseAndRange) {
  SensorSuiteConfig c;
  c.camera.rate = 50.0;  // a new frame every 20 cycles
  c.camera.latency = 3;
  c.range.noise = 0.0;
  c.range.hi = 0.1;  // the 0.122 m reading saturates at the top of the range
  SensorSuite s(c, plant_.tool, plant_.p_6T - plant_.p_6F, 0.001);
  std::mt19937_64 rng(1);
  int frames = 0;
  for (std::uint64_t k = 0; k < 100; ++k) {
    SensorReadings r;
    s.read(arm_.readout(), Eigen::Vector3d::Zero(), k, rng, r);
    const bool fresh = r.fresh[static_cast<std::size_t>(SensorChannel::ImageU)];
    EXPECT_EQ(fresh, k % 20 == 0) << k;
    frames += fresh;
    EXPECT_EQ(r[SensorChannel::Range], 0.1);
    EXPECT_TRUE(r.fresh[static_cast<std::size_t>(SensorChannel::ForceZ)]);
  }
  EXPECT_EQ(frames, 5);
}

TEST_F(SensorsTest, BadSpecsAreRejected) {
  SensorSuiteConfig c;
  c.range.rate = 2000.0;  // faster than the 1 kHz control cycle
  EXPECT_THROW(SensorSuite(c, plant_.tool, plant_.p_6T, 0.001), std::invalid_argument);
  c = SensorSuiteConfig{};
  c.camera.latency = kMaxLatency;
  EXPECT_THROW(SensorSuite(c, plant_.tool, plant_.p_6T, 0.001), std::invalid_argument);
}

}  // namespace
}  // namespace steady::sim
