// Fault injection on the sensor readings: each kind, its time window and its channels.

#include <gtest/gtest.h>

#include <cmath>

#include "steady/sim/faults.hpp"

namespace steady::sim {
namespace {

constexpr double kDt = 0.001;

SensorReadings fresh_readings(double value) {
  SensorReadings r;
  r.value.fill(value);
  r.fresh.fill(true);
  return r;
}

Fault fault_on_range(FaultKind kind, double start, double end) {
  Fault f;
  f.kind = kind;
  f.channels = mask_of(SensorChannel::Range);
  f.start = start;
  f.end = end;
  return f;
}

// Runs cycles 0..n-1 with the input value i (a live, changing sensor) and returns the range
// channel's outputs and freshness.
struct Trace {
  std::vector<double> value;
  std::vector<bool> fresh;
};
Trace run(FaultInjector& inj, int n) {
  std::mt19937_64 rng(1);
  Trace t;
  for (int i = 0; i < n; ++i) {
    SensorReadings r = fresh_readings(static_cast<double>(i));
    inj.apply(i * kDt, kDt, r, rng);
    t.value.push_back(r[SensorChannel::Range]);
    t.fresh.push_back(r.fresh[static_cast<std::size_t>(SensorChannel::Range)]);
    // Other channels are untouched.
    EXPECT_EQ(r[SensorChannel::ForceZ], static_cast<double>(i));
  }
  return t;
}

TEST(Faults, NamesRoundTrip) {
  for (FaultKind k : {FaultKind::Freeze, FaultKind::NaN, FaultKind::Bias, FaultKind::Spikes,
                      FaultKind::Dropout, FaultKind::Saturation}) {
    EXPECT_EQ(fault_kind_from_string(to_string(k)), k);
  }
  EXPECT_FALSE(fault_kind_from_string("melt"));
}

TEST(Faults, FreezeHoldsTheLastGoodValueWhileSamplesKeepComing) {
  FaultInjector inj({fault_on_range(FaultKind::Freeze, 0.0045, 0.0085)});
  const Trace t = run(inj, 12);
  // Active in cycles 5..8 (t = 0.005 .. 0.008): the value of cycle 4 stays.
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(t.value[i], (i >= 5 && i <= 8) ? 4.0 : static_cast<double>(i)) << i;
    EXPECT_TRUE(t.fresh[i]);
  }
}

TEST(Faults, NanBiasSaturation) {
  {
    FaultInjector inj({fault_on_range(FaultKind::NaN, 0.002, 0.004)});
    const Trace t = run(inj, 6);
    EXPECT_TRUE(std::isnan(t.value[2]) && std::isnan(t.value[3]));
    EXPECT_EQ(t.value[4], 4.0);
  }
  {
    Fault f = fault_on_range(FaultKind::Bias, 0.0, 1.0);
    f.value = 0.5;
    FaultInjector inj({f});
    EXPECT_EQ(run(inj, 3).value[2], 2.5);
  }
  {
    Fault f = fault_on_range(FaultKind::Saturation, 0.0, 1.0);
    f.value = 3.0;
    FaultInjector inj({f});
    const Trace t = run(inj, 6);
    EXPECT_EQ(t.value[2], 2.0);
    EXPECT_EQ(t.value[5], 3.0);
  }
}

TEST(Faults, DropoutDeliversNoNewSamples) {
  FaultInjector inj({fault_on_range(FaultKind::Dropout, 0.0025, 1.0)});
  const Trace t = run(inj, 8);
  for (int i = 3; i < 8; ++i) {
    EXPECT_EQ(t.value[i], 2.0) << i;
    EXPECT_FALSE(t.fresh[i]) << i;
  }
}

TEST(Faults, SpikesComeAtTheirRateWithTheirAmplitude) {
  Fault f = fault_on_range(FaultKind::Spikes, 0.0, 1e9);
  f.rate = 100.0;  // per second: about 0.1 per 1 ms cycle
  f.amplitude = 7.0;
  FaultInjector inj({f});
  const int n = 20000;
  const Trace t = run(inj, n);
  int spikes = 0;
  for (int i = 0; i < n; ++i) {
    const double d = t.value[i] - i;
    if (d != 0.0) {
      EXPECT_EQ(std::abs(d), 7.0);
      ++spikes;
    }
  }
  // Binomial(20000, 0.1): mean 2000, sd 42.
  EXPECT_GT(spikes, 1800);
  EXPECT_LT(spikes, 2200);
}

TEST(Faults, ChannelsOfASensor) {
  EXPECT_EQ(channels_of(Sensor::Range), mask_of(SensorChannel::Range));
  const ChannelMask ft = channels_of(Sensor::ForceTorque);
  for (SensorChannel c : {SensorChannel::ForceX, SensorChannel::ForceY, SensorChannel::ForceZ,
                          SensorChannel::TorqueX, SensorChannel::TorqueY, SensorChannel::TorqueZ}) {
    EXPECT_NE(ft & mask_of(c), 0u);
  }
  EXPECT_EQ(ft & mask_of(SensorChannel::Range), 0u);
}

}  // namespace
}  // namespace steady::sim
