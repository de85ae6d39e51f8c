#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "steady/control/detectors/frequency.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

// Feeds x(t) to the detector for `cycles` cycles and returns the last amplitude of DOF 0.
template <class F>
double feed(FrequencyDetector& d, testing::ViewFixture& f, int cycles, F x, bool* fired) {
  DetectorOutput out;
  for (int i = 0; i < cycles; ++i) {
    f.command[0].a = x(static_cast<double>(i) * f.dt);
    d.evaluate(f.view(), out);
    f.advance();
  }
  if (fired != nullptr) *fired = out.fired.contains(0);
  return d.amplitude(0);
}

FrequencyDetector::Config config() {
  FrequencyDetector::Config c;
  c.source = Source::CommandedAcceleration;
  c.window = 64;
  c.cutoff = 50.0;  // 1 kHz, N = 64: bins of 15.625 Hz; bins 4..32 (62.5 .. 500 Hz)
  c.threshold[0] = 0.5;
  return c;
}

TEST(FrequencyDetector, SinusoidInTheBandGivesItsAmplitude) {
  testing::ViewFixture f(1);
  FrequencyDetector d(config());
  d.configure(f.detector_setup());
  // 125 Hz is bin 8 exactly: amplitude 2 in the band.
  bool fired = false;
  const double a = feed(
      d, f, 500, [](double t) { return 2.0 * std::sin(2 * std::numbers::pi * 125 * t); }, &fired);
  EXPECT_NEAR(a, 2.0, 1e-9);
  EXPECT_TRUE(fired);
}

TEST(FrequencyDetector, LowFrequencyAndConstantAreIgnored) {
  testing::ViewFixture f(1);
  FrequencyDetector d(config());
  d.configure(f.detector_setup());
  // 15.625 Hz (bin 1) of amplitude 3 plus an offset: nothing above 50 Hz.
  bool fired = true;
  const double a = feed(
      d, f, 500, [](double t) { return 4.0 + 3.0 * std::sin(2 * std::numbers::pi * 15.625 * t); },
      &fired);
  EXPECT_LT(a, 1e-9);
  EXPECT_FALSE(fired);
}

TEST(FrequencyDetector, StaysAccurateOverAMillionSamples) {
  testing::ViewFixture f(1);
  FrequencyDetector d(config());
  d.configure(f.detector_setup());
  const double a = feed(
      d, f, 1000000,
      [](double t) {
        // 15.625 Hz is bin 1 exactly: no leakage, so any error is numerical drift.
        return 0.3 * std::sin(2 * std::numbers::pi * 250 * t) +
               std::sin(2 * std::numbers::pi * 15.625 * t);
      },
      nullptr);
  EXPECT_NEAR(a, 0.3, 1e-9);
}

TEST(FrequencyDetector, NonFiniteSamplesEnterAsZero) {
  testing::ViewFixture f(1);
  FrequencyDetector d(config());
  d.configure(f.detector_setup());
  feed(
      d, f, 10, [](double) { return std::nan(""); }, nullptr);
  EXPECT_TRUE(std::isfinite(d.amplitude(0)));
}

TEST(FrequencyDetector, RejectsBadWindowAndCutoff) {
  testing::ViewFixture f(1);
  FrequencyDetector::Config c = config();
  c.window = 1000;
  EXPECT_THROW(FrequencyDetector(c).configure(f.detector_setup()), std::invalid_argument);
  c = config();
  c.cutoff = 600.0;  // above Nyquist
  EXPECT_THROW(FrequencyDetector(c).configure(f.detector_setup()), std::invalid_argument);
  c = config();
  c.threshold[0] = 0.0;
  EXPECT_THROW(FrequencyDetector(c).configure(f.detector_setup()), std::invalid_argument);
}

}  // namespace
}  // namespace steady::control
