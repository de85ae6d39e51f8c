#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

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
  // Below 3 bins (46.875 Hz for N = 64 at 1 kHz): the window cannot separate the octave under
  // the cutoff. The message says which window would.
  c = config();
  c.cutoff = 46.0;
  try {
    FrequencyDetector(c).configure(f.detector_setup());
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("a window of at least 66 samples"), std::string::npos)
        << e.what();
  }
  c.cutoff = 46.875;
  EXPECT_NO_THROW(FrequencyDetector(c).configure(f.detector_setup()));
}

// The reading of a sinusoid A·sin(2πft + φ) after `settle` cycles and a random number more
// (the reading depends on where the window falls).
double reading(std::size_t window, double cutoff, double f_hz, double amplitude, double phase,
               int extra) {
  testing::ViewFixture fx(1);
  FrequencyDetector::Config c;
  c.window = window;
  c.cutoff = cutoff;
  c.threshold[0] = 1e300;
  FrequencyDetector d(c);
  d.configure(fx.detector_setup());
  return feed(
      d, fx, static_cast<int>(window) + extra,
      [&](double t) { return amplitude * std::sin(2 * std::numbers::pi * f_hz * t + phase); },
      nullptr);
}

// Issue 20.2: the band is kept. The docs' example (cutoff 10 Hz, now with a window of 320
// samples, 3.2 bins): a 5 Hz sinusoid (one octave under) reads under 2.5% of its amplitude
// (the old unwindowed detector read 49% with N = 128), 1 Hz nearly nothing, 20 Hz its
// amplitude.
TEST(FrequencyDetector, KeepsTheBandAtTheDocsExample) {
  for (int extra = 0; extra < 400; extra += 37) {
    EXPECT_LT(reading(320, 10.0, 5.0, 6.1, 0.3, extra), 0.025 * 6.1) << extra;
    EXPECT_LT(reading(320, 10.0, 1.0, 15.0, 1.1, extra), 0.025 * 15.0) << extra;
    EXPECT_NEAR(reading(320, 10.0, 20.0, 3.0, 0.7, extra), 3.0, 0.01 * 3.0) << extra;
  }
}

// Random windows, cutoffs, frequencies, phases: at most 2.5% one octave under the cutoff and
// below; within 1% of the amplitude from one bin above the first band bin up to 1.5 bins
// under Nyquist (the response stated in the header).
TEST(FrequencyDetector, StatedResponseHoldsForRandomDesigns) {
  std::mt19937_64 rng(2020);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  double worst_leak = 0.0;
  double worst_band = 0.0;
  for (int i = 0; i < 400; ++i) {
    const std::size_t n = 16 + static_cast<std::size_t>(u(rng) * (kMaxFrequencyWindow - 16));
    const double bin = 1000.0 / static_cast<double>(n);
    const double cutoff = bin * (3.0 + u(rng) * (static_cast<double>(n) / 2.0 - 6.0));
    const double amplitude = std::exp(10.0 * (u(rng) - 0.5));
    const double phase = 2.0 * std::numbers::pi * u(rng);
    const int extra = static_cast<int>(u(rng) * 2.0 * static_cast<double>(n));
    const double low = cutoff / 2.0 * u(rng);
    const double r_low = reading(n, cutoff, low, amplitude, phase, extra) / amplitude;
    worst_leak = std::max(worst_leak, r_low);
    EXPECT_LE(r_low, 0.025) << "N " << n << " cutoff " << cutoff << " f " << low;
    const double b0 = std::floor(cutoff / bin) + 1.0;
    const double top = static_cast<double>(n) / 2.0 - 1.5;
    if (b0 + 1.0 < top) {
      const double high = bin * (b0 + 1.0 + u(rng) * (top - b0 - 1.0));
      const double r_high = reading(n, cutoff, high, amplitude, phase, extra) / amplitude;
      worst_band = std::max(worst_band, std::abs(r_high - 1.0));
      EXPECT_NEAR(r_high, 1.0, 0.01) << "N " << n << " cutoff " << cutoff << " f " << high;
    }
  }
  std::printf("worst leakage one octave under %.4f, worst band error %.4f\n", worst_leak,
              worst_band);
}

// Issue 20.3: one huge sample's effect ends. 1e16 once in a ~10 N signal: from 2N - 1 cycles
// after it on, the reading is bit for bit that of the same signal without it (the old
// sliding DFT kept a reading of about 15 for ever).
TEST(FrequencyDetector, AHugeSampleLeavesNoTrace) {
  for (const double spike : {1e16, 1e14, -3e300}) {
    testing::ViewFixture fa(1);
    testing::ViewFixture fb(1);
    FrequencyDetector::Config c = config();
    c.window = 128;
    c.cutoff = 40.0;
    c.threshold[0] = 1.0;
    FrequencyDetector a(c);
    FrequencyDetector b(c);
    a.configure(fa.detector_setup());
    b.configure(fb.detector_setup());
    DetectorOutput oa;
    DetectorOutput ob;
    const int at = 1000;
    for (int i = 0; i < 3000; ++i) {
      const double t = static_cast<double>(i) * 0.001;
      const double x = 10.0 + 0.2 * std::sin(2 * std::numbers::pi * 3.0 * t) +
                       0.05 * std::sin(2 * std::numbers::pi * 97.0 * t);
      fa.command[0].a = i == at ? spike : x;
      fb.command[0].a = x;
      a.evaluate(fa.view(), oa);
      b.evaluate(fb.view(), ob);
      fa.advance();
      fb.advance();
      if (i == at) {
        EXPECT_TRUE(oa.fired.contains(0));
      }
      if (i >= at + 2 * 128 - 1) {
        ASSERT_EQ(a.amplitude(0), b.amplitude(0)) << spike << " cycle " << i;
        ASSERT_FALSE(oa.fired.contains(0)) << spike << " cycle " << i;
      }
    }
    EXPECT_NEAR(b.amplitude(0), 0.05, 1e-3);
  }
}

// Issue 20.4: at exactly Nyquist, A·cos(πn + φ) has samples ±A·cos φ and reads √2·A·|cos φ|
// (documented in the header).
TEST(FrequencyDetector, NyquistReading) {
  for (const double phase : {0.0, 0.4, 1.0, 1.5}) {
    testing::ViewFixture f(1);
    FrequencyDetector d(config());
    d.configure(f.detector_setup());
    const double a = feed(
        d, f, 300, [&](double t) { return 2.0 * std::cos(std::numbers::pi * 1000.0 * t + phase); },
        nullptr);
    EXPECT_NEAR(a, std::sqrt(2.0) * 2.0 * std::abs(std::cos(phase)), 1e-9) << phase;
  }
}

}  // namespace
}  // namespace steady::control
