// The view of the arm: off-screen frames are produced without a display, show the scene (not
// one flat colour), change as the arm moves, and repeat for the same state; the MP4 and the
// key-frame strip are written. Three frames only (software rendering is slow).

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>

#include "sim_paths.hpp"
#include "steady/sim/mujoco_arm.hpp"
#include "steady/sim/video.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// The spread of the bytes of a frame: 0 for one flat colour.
double byte_spread(const Frame& f) {
  double sum = 0.0, sum2 = 0.0;
  for (std::uint8_t b : f.rgb) {
    sum += b;
    sum2 += double(b) * b;
  }
  const double n = static_cast<double>(f.rgb.size());
  return std::sqrt(std::max(sum2 / n - (sum / n) * (sum / n), 0.0));
}

TEST(Video, FramesAreProducedAndFollowTheArm) {
  const MujocoArmModel model(test::model_path());
  MujocoArm arm(model);
  JointVector q0;
  q0 << 0, 30 * kDeg, 90 * kDeg, 0, 60 * kDeg, 0;
  arm.reset(q0);
  OffscreenRenderer renderer(model.get());
  // The model's off-screen size (no <visual><global offwidth offheight>: 640x480).
  EXPECT_EQ(renderer.width(), model.get()->vis.global.offwidth);
  EXPECT_EQ(renderer.height(), model.get()->vis.global.offheight);

  Frame start, again, moved;
  renderer.render(arm.data(), "t = 0", "", start);
  renderer.render(arm.data(), "t = 0", "", again);
  // 0.3 s of a torque on the base joint on top of gravity compensation: the arm turns.
  JointVector tau;
  for (int k = 0; k < 6; ++k) tau[k] = arm.data()->qfrc_bias[k];
  tau[0] += 20.0;
  for (int step = 0; step < 3000; ++step) arm.step(tau, step % 10 == 9);
  EXPECT_GT(std::abs(arm.q()[0]), 5 * kDeg);
  renderer.render(arm.data(), "t = 0", "", moved);

  ASSERT_EQ(start.rgb.size(), std::size_t(3) * 640 * 480);
  EXPECT_GT(byte_spread(start), 10.0);  // a scene, not a blank image
  EXPECT_EQ(mean_abs_difference(start, again), 0.0);
  const double change = mean_abs_difference(start, moved);
  EXPECT_GT(change, 0.5) << "the frames do not follow the arm";
  std::printf("[ video ] byte spread %.1f, change over 0.3 s %.2f per byte\n", byte_spread(start),
              change);

  const auto dir = std::filesystem::temp_directory_path() / "steady_sim_test_video";
  std::filesystem::create_directories(dir);
  {
    VideoEncoder encoder((dir / "v.mp4").string(), start.width, start.height, 30.0);
    for (const Frame* f : {&start, &again, &moved}) encoder.add(*f);
    encoder.finish();
    EXPECT_EQ(encoder.frames(), 3u);
  }
  EXPECT_GT(std::filesystem::file_size(dir / "v.mp4"), 1000u);
  write_strip_png((dir / "k.png").string(), {downscaled(start, 2), downscaled(moved, 2)});
  std::ifstream png(dir / "k.png", std::ios::binary);
  char signature[8] = {};
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  EXPECT_THROW(write_strip_png((dir / "k.png").string(), {start, downscaled(moved, 2)}),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace steady::sim
