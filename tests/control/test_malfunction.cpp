#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "steady/control/detectors/malfunction.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

MalfunctionDetector::Config config() {
  MalfunctionDetector::Config c;
  c.channel = Channel::Force;
  c.stale_after = 0.005;
  c.stuck_after = 0.010;
  c.max_jump[0] = 5.0;
  return c;
}

struct Feed {
  testing::ViewFixture f{1};
  MalfunctionDetector d{config()};
  DetectorOutput out;
  Feed() { d.configure(f.detector_setup()); }
  // One cycle; `sample` false keeps the old sample (no new sequence number).
  bool cycle(double value, bool sample = true) {
    if (sample) f.signals.sample(Channel::Force, 0, value);
    d.evaluate(f.view(), out);
    f.advance();
    return out.fired.contains(0);
  }
  const char* reason() const { return d.reason_name(out.reason[0]); }
};

TEST(MalfunctionDetector, NaNAndInfinity) {
  Feed r;
  EXPECT_FALSE(r.cycle(1.0));
  EXPECT_TRUE(r.cycle(std::nan("")));
  EXPECT_STREQ(r.reason(), "nan");
  EXPECT_TRUE(r.cycle(std::numeric_limits<double>::infinity()));
  EXPECT_STREQ(r.reason(), "nan");
}

TEST(MalfunctionDetector, StaleAfterNoNewSamples) {
  Feed r;
  EXPECT_FALSE(r.cycle(1.0));
  // 5 cycles of 1 ms without a sample reach 5 ms, not beyond; the 6th exceeds.
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(r.cycle(0.0, false)) << i;
  EXPECT_TRUE(r.cycle(0.0, false));
  EXPECT_STREQ(r.reason(), "stale");
  EXPECT_FALSE(r.cycle(1.01));  // a new sample clears it
}

TEST(MalfunctionDetector, StaleByStamp) {
  MalfunctionDetector::Config c = config();
  c.use_stamps = true;
  testing::ViewFixture f(1);
  MalfunctionDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  f.signals.time = 1.0;
  f.signals(Channel::Force, 0) = {1.0, 0.990, 1};  // 10 ms old
  d.evaluate(f.view(), out);
  f.signals(Channel::Force, 0) = {1.1, 0.991, 2};
  d.evaluate(f.view(), out);
  ASSERT_TRUE(out.fired.contains(0));
  EXPECT_STREQ(d.reason_name(out.reason[0]), "stale");
}

TEST(MalfunctionDetector, StuckWhenNewSamplesRepeatTheValue) {
  Feed r;
  EXPECT_FALSE(r.cycle(2.0));
  for (int i = 0; i < 10; ++i) EXPECT_FALSE(r.cycle(2.0)) << i;
  EXPECT_TRUE(r.cycle(2.0));
  EXPECT_STREQ(r.reason(), "stuck");
  EXPECT_FALSE(r.cycle(2.0001));
}

TEST(MalfunctionDetector, JumpBetweenSamples) {
  Feed r;
  EXPECT_FALSE(r.cycle(0.0));
  EXPECT_FALSE(r.cycle(4.9));
  EXPECT_TRUE(r.cycle(10.0));
  EXPECT_STREQ(r.reason(), "jump");
  EXPECT_DOUBLE_EQ(r.out.value[0], 5.1);
}

TEST(MalfunctionDetector, RejectsNonPositiveThresholds) {
  testing::ViewFixture f(1);
  MalfunctionDetector::Config c = config();
  c.stale_after = 0.0;
  EXPECT_THROW(MalfunctionDetector(c).configure(f.detector_setup()), std::invalid_argument);
  c = config();
  c.max_jump[0] = -1.0;
  EXPECT_THROW(MalfunctionDetector(c).configure(f.detector_setup()), std::invalid_argument);
}

// Issue 20.1: stuck counts only the time between new samples.
TEST(MalfunctionDetector, SlowLiveSensorIsNotStuck) {
  // A live sensor sampling every 25 ms (a new, different value each time) at 1 kHz with
  // stuck_after 10 ms and stale_after 30 ms: never stuck, never stale (the old timer fired
  // in cycle 11).
  MalfunctionDetector::Config c = config();
  c.stale_after = 0.030;
  c.max_jump[0] = 1e9;
  testing::ViewFixture f(1);
  MalfunctionDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  for (int i = 0; i < 1000; ++i) {
    if (i % 25 == 0) f.signals.sample(Channel::Force, 0, 1.0 + 0.001 * i);
    d.evaluate(f.view(), out);
    f.advance();
    ASSERT_FALSE(out.fired.contains(0)) << "cycle " << i << " " << d.reason_name(out.reason[0]);
  }
}

TEST(MalfunctionDetector, SensorThatStopsIsStaleNotStuck) {
  // stuck_after (10 ms) shorter than stale_after (20 ms): a sensor that stops sending is
  // reported stale after 20 ms, and never stuck before.
  MalfunctionDetector::Config c = config();
  c.stale_after = 0.020;
  testing::ViewFixture f(1);
  MalfunctionDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  f.signals.sample(Channel::Force, 0, 1.0);
  for (int i = 0; i <= 20; ++i) {
    d.evaluate(f.view(), out);
    f.advance();
    EXPECT_FALSE(out.fired.contains(0)) << i << " " << d.reason_name(out.reason[0]);
  }
  d.evaluate(f.view(), out);  // 21 ms without a new sample
  EXPECT_TRUE(out.fired.contains(0));
  EXPECT_STREQ(d.reason_name(out.reason[0]), "stale");
}

TEST(MalfunctionDetector, StuckCountsTimeBetweenIdenticalSamples) {
  // A sensor sending the same value every 4 ms: the identical samples span 4, 8, 12 ms
  // after the first; stuck_after 10 ms is exceeded at the fourth sample (12 ms), in cycle
  // 12 (the cycles between add nothing).
  MalfunctionDetector::Config c = config();
  c.stale_after = 1.0;
  testing::ViewFixture f(1);
  MalfunctionDetector d(c);
  d.configure(f.detector_setup());
  DetectorOutput out;
  int first = -1;
  for (int i = 0; i < 40 && first < 0; ++i) {
    if (i % 4 == 0) f.signals.sample(Channel::Force, 0, 2.5);
    d.evaluate(f.view(), out);
    f.advance();
    if (out.fired.contains(0)) first = i;
  }
  EXPECT_EQ(first, 12);
  EXPECT_STREQ(d.reason_name(out.reason[0]), "stuck");
  EXPECT_NEAR(out.value[0], 0.012, 1e-12);
}

}  // namespace
}  // namespace steady::control
