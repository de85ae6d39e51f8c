// Channel and sensor names: the log's column names and the scenario files' words.

#include <gtest/gtest.h>

#include "steady/sim/sensor_channels.hpp"

namespace steady::sim {
namespace {

TEST(SensorChannels, NamesRoundTrip) {
  for (std::size_t i = 0; i < kSensorChannels; ++i) {
    const auto c = static_cast<SensorChannel>(i);
    EXPECT_EQ(channel_from_string(to_string(c)), c) << i;
  }
  for (std::size_t i = 0; i < kSensors; ++i) {
    const auto s = static_cast<Sensor>(i);
    EXPECT_EQ(sensor_from_string(to_string(s)), s) << i;
  }
  EXPECT_FALSE(channel_from_string("ft_fw"));
  EXPECT_FALSE(sensor_from_string("lidar"));
}

TEST(SensorChannels, EveryChannelBelongsToOneSensor) {
  ChannelMask all = 0;
  for (std::size_t i = 0; i < kSensors; ++i) {
    const ChannelMask m = channels_of(static_cast<Sensor>(i));
    EXPECT_EQ(all & m, 0u);
    all |= m;
  }
  EXPECT_EQ(all, (ChannelMask{1} << kSensorChannels) - 1);
  EXPECT_EQ(sensor_of(SensorChannel::ImageSize), Sensor::Camera);
  EXPECT_EQ(sensor_of(SensorChannel::Tau6), Sensor::JointTorque);
  EXPECT_EQ(sensor_of(SensorChannel::TorqueZ), Sensor::ForceTorque);
}

}  // namespace
}  // namespace steady::sim
