#include <gtest/gtest.h>

#include <stdexcept>

#include "steady/control/detectors/workspace.hpp"
#include "steady/control/tracking.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

TEST(WorkspaceDetector, BoundsWithMargin) {
  testing::ViewFixture f(2);
  WorkspaceDetector::Config c;
  c.lo = {-1.0, -1.0};
  c.hi = {1.0, 1.0};
  c.margin = 0.1;
  c.predictive = false;
  WorkspaceDetector d(c);
  d.configure(f.detector_setup());
  f.command[0].p = 0.95;
  f.command[1].p = -0.85;
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_EQ(out.fired, (DofSet{0}));
  EXPECT_DOUBLE_EQ(out.threshold[0], 0.9);
}

TEST(WorkspaceDetector, PredictiveUsesTheStoppingDistance) {
  testing::ViewFixture f(1);
  f.limits[0] = {2.0, 10.0, 100.0};
  WorkspaceDetector::Config c;
  c.lo[0] = -1.0;
  c.hi[0] = 1.0;
  WorkspaceDetector d(c);
  d.configure(f.detector_setup());
  // At v = 1 m/s (a_max 10, j_max 100) the stop takes 0.1 m (test_tracking derives it);
  // the detector looks one cycle ahead at full jerk, which adds about 2 mm: v·dt = 1 mm
  // for the cycle, and v·(a/j) = 1 mm to take back the a = j·dt = 0.1 m/s² gained. From
  // 0.85 the stop would end near 0.952, inside; from 0.95 near 1.052, outside.
  f.command[0] = {0.85, 1.0, 0.0};
  DetectorOutput out;
  d.evaluate(f.view(), out);
  EXPECT_FALSE(out.fired.contains(0));
  f.command[0] = {0.95, 1.0, 0.0};
  d.evaluate(f.view(), out);
  ASSERT_TRUE(out.fired.contains(0));
  EXPECT_NEAR(out.value[0], 1.052, 1e-4);
  // Moving away from the bound predicts nothing bad.
  f.command[0] = {0.95, -1.0, 0.0};
  d.evaluate(f.view(), out);
  EXPECT_FALSE(out.fired.contains(0));
}

TEST(WorkspaceDetector, RejectsNonPositionSource) {
  testing::ViewFixture f(1);
  WorkspaceDetector::Config c;
  c.source = Source::CommandedVelocity;
  c.lo[0] = -1;
  c.hi[0] = 1;
  WorkspaceDetector d(c);
  EXPECT_THROW(d.configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
