#include "steady/sim/sensor_channels.hpp"

namespace steady::sim {
namespace {

constexpr std::array<std::string_view, kSensorChannels> kChannelNames = {
    "ft_fx", "ft_fy",    "ft_fz", "ft_tx", "ft_ty", "ft_tz", "range", "img_u",
    "img_v", "img_size", "jt_1",  "jt_2",  "jt_3",  "jt_4",  "jt_5",  "jt_6"};
constexpr std::array<std::string_view, kSensors> kSensorNames = {"ft", "range", "camera",
                                                                 "joint_torque"};

}  // namespace

std::string_view to_string(SensorChannel channel) noexcept {
  return kChannelNames[static_cast<std::size_t>(channel)];
}

std::optional<SensorChannel> channel_from_string(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kSensorChannels; ++i) {
    if (kChannelNames[i] == name) return static_cast<SensorChannel>(i);
  }
  return std::nullopt;
}

std::string_view to_string(Sensor sensor) noexcept {
  return kSensorNames[static_cast<std::size_t>(sensor)];
}

std::optional<Sensor> sensor_from_string(std::string_view name) noexcept {
  for (std::size_t i = 0; i < kSensors; ++i) {
    if (kSensorNames[i] == name) return static_cast<Sensor>(i);
  }
  return std::nullopt;
}

Sensor sensor_of(SensorChannel channel) noexcept {
  const auto i = static_cast<std::size_t>(channel);
  if (i <= static_cast<std::size_t>(SensorChannel::TorqueZ)) return Sensor::ForceTorque;
  if (channel == SensorChannel::Range) return Sensor::Range;
  if (i <= static_cast<std::size_t>(SensorChannel::ImageSize)) return Sensor::Camera;
  return Sensor::JointTorque;
}

ChannelMask channels_of(Sensor sensor) noexcept {
  ChannelMask m = 0;
  for (std::size_t i = 0; i < kSensorChannels; ++i) {
    if (sensor_of(static_cast<SensorChannel>(i)) == sensor) m |= ChannelMask{1} << i;
  }
  return m;
}

}  // namespace steady::sim
