#include <gtest/gtest.h>

#include <stdexcept>

#include "steady/control/detectors/saturation.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(SaturationDetector, FiresAfterNConsecutiveCycles) {
  testing::ViewFixture f(1);
  SaturationDetector::Config c;
  c.effort_max[0] = 100.0;
  c.fraction = 0.99;
  c.cycles = 3;
  SaturationDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  const double efforts[] = {-99.5, 100.0, 50.0, 99.0, -100.0, 100.0, 100.0};
  const bool expected[] = {false, false, false, false, false, true, true};
  for (int i = 0; i < 7; ++i) {
    f.sample(Channel::Effort, efforts[i]);
    d.evaluate(f.view(), out);
    EXPECT_EQ(out.fired.contains(0), expected[i]) << i;
  }
  EXPECT_EQ(out.threshold[0], 99.0);
  d.reset();
  d.evaluate(f.view(), out);
  EXPECT_FALSE(out.fired.contains(0));  // the run starts over
}

TEST(SaturationDetector, RejectsBadConfig) {
  testing::ViewFixture f(1);
  SaturationDetector::Config c;
  c.effort_max[0] = 10.0;
  c.cycles = 0;
  SaturationDetector d(c);
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
  SaturationDetector::Config c2;
  SaturationDetector d2(c2);  // effort_max 0
  EXPECT_THROW(d2.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
