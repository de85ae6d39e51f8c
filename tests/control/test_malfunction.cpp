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

}  // namespace
}  // namespace steady::control
