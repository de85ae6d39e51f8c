#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "steady/control/detectors/sensor_range.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(SensorRangeDetector, FiresAtAndBeyondTheEndsOfTheRange) {
  testing::ViewFixture f(3);
  SensorRangeDetector::Config c;
  c.channel = Channel::Distance;
  c.lo = {0.01, 0.01, 0.01};
  c.hi = {0.5, 0.5, 0.5};
  SensorRangeDetector d(c);
  d.configure(f.detector_setup());
  f.signals.sample(Channel::Distance, 0, 0.5);  // at the end: saturated
  f.signals.sample(Channel::Distance, 1, 0.2);  // fine
  f.signals.sample(Channel::Distance, 2, 0.0);  // below
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{0, 2}));
  EXPECT_EQ(out.threshold[0], 0.5);
  EXPECT_EQ(out.threshold[2], 0.01);
  f.signals.sample(Channel::Distance, 1, std::nan(""));
  d.evaluate(f.view(), out);
  EXPECT_TRUE(out.fired.contains(1));
}

TEST(SensorRangeDetector, RejectsEmptyRange) {
  testing::ViewFixture f(1);
  SensorRangeDetector::Config c;
  c.lo[0] = 1.0;
  c.hi[0] = 1.0;
  SensorRangeDetector d(c);
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
