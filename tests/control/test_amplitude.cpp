#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "steady/control/detectors/amplitude.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(AmplitudeDetector, FiresBeyondTheMaximum) {
  testing::ViewFixture f(2);
  AmplitudeDetector::Config c;
  c.source = Source::CommandedVelocity;
  c.max = {0.5, 1.0};
  AmplitudeDetector d(c);
  d.configure(f.detector_setup());
  f.command[0].v = -0.6;
  f.command[1].v = 0.9;
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{0}));
  EXPECT_DOUBLE_EQ(out.value[0], 0.6);
  EXPECT_EQ(out.threshold[0], 0.5);
  f.command[1].v = std::nan("");
  d.evaluate(f.view(), out);
  EXPECT_TRUE(out.fired.contains(1));  // NaN is never within bounds
}

TEST(AmplitudeDetector, MeasuredSource) {
  testing::ViewFixture f(1);
  AmplitudeDetector::Config c;
  c.source = Source::MeasuredPosition;
  c.max[0] = 0.1;
  AmplitudeDetector d(c);
  d.configure(f.detector_setup());
  f.sample(Channel::MeasuredPosition, 0.2);
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_TRUE(out.fired.contains(0));
}

// Issue 20.8 (docs): a NaN fires, with value NaN (the header says so now).
TEST(AmplitudeDetector, FiresOnNaN) {
  testing::ViewFixture f(1);
  AmplitudeDetector::Config c;
  c.source = Source::CommandedVelocity;
  c.max[0] = 0.5;
  AmplitudeDetector d(c);
  d.configure(f.detector_setup());
  f.command[0].v = std::nan("");
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_TRUE(out.fired.contains(0));
  EXPECT_TRUE(std::isnan(out.value[0]));
  EXPECT_EQ(out.threshold[0], 0.5);
}

TEST(AmplitudeDetector, RejectsZeroMaximum) {
  testing::ViewFixture f(2);
  AmplitudeDetector::Config c;
  c.max = {1.0, 0.0};
  AmplitudeDetector d(c);
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
