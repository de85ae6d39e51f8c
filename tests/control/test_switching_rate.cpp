#include <gtest/gtest.h>

#include <stdexcept>

#include "steady/control/detectors/switching_rate.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(SwitchingRateDetector, CountsSigmaSwitchesInASlidingWindow) {
  testing::ViewFixture f(2);
  SwitchingRateDetector::Config c;
  c.window = 0.1;             // 100 cycles
  c.max_rate = {50.0, 50.0};  // more than 5 switches in 0.1 s
  SwitchingRateDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  // DOF 0 switches every 10 cycles: 10 switches per 100 cycles = 100 Hz > 50 Hz.
  int first_fire = -1;
  for (int i = 0; i < 300; ++i) {
    f.switched = (i % 10 == 0) ? DofSet{0} : DofSet{};
    d.evaluate(f.view(), out);
    if (out.fired.contains(0) && first_fire < 0) first_fire = i;
    EXPECT_FALSE(out.fired.contains(1));
    f.advance();
  }
  // The 6th switch (cycle 50) makes 6 in the window: 60 Hz.
  EXPECT_EQ(first_fire, 50);
  EXPECT_DOUBLE_EQ(out.value[0], 100.0);
  // After the switching stops, the window empties in 100 cycles.
  f.switched = {};
  for (int i = 0; i < 100; ++i) {
    d.evaluate(f.view(), out);
    f.advance();
  }
  EXPECT_FALSE(out.fired.contains(0));
}

TEST(SwitchingRateDetector, SignChangesOfASignalWithDeadBand) {
  testing::ViewFixture f(1);
  SwitchingRateDetector::Config c;
  c.source = Source::CommandedVelocity;
  c.dead_band[0] = 0.01;
  c.window = 0.05;
  c.max_rate[0] = 100.0;  // more than 5 sign changes in 50 ms
  SwitchingRateDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  // Noise inside the dead band never counts.
  for (int i = 0; i < 100; ++i) {
    f.command[0].v = (i % 2 == 0) ? 0.005 : -0.005;
    d.evaluate(f.view(), out);
    EXPECT_FALSE(out.fired.contains(0));
    f.advance();
  }
  // An oscillation at 100 Hz (a sign change every 5 cycles) is 200 changes per second.
  bool fired = false;
  for (int i = 0; i < 100; ++i) {
    f.command[0].v = ((i / 5) % 2 == 0) ? 0.1 : -0.1;
    d.evaluate(f.view(), out);
    fired = fired || out.fired.contains(0);
    f.advance();
  }
  EXPECT_TRUE(fired);
}

TEST(SwitchingRateDetector, RejectsTooLongWindow) {
  testing::ViewFixture f(1);
  SwitchingRateDetector::Config c;
  c.window = 10.0;  // 10000 cycles > kMaxRateWindow
  c.max_rate[0] = 1.0;
  EXPECT_THROW(SwitchingRateDetector(c).configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
