#pragma once
// The simulated sensors' scalar channels, in log order, and one cycle's readings.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace steady::sim {

enum class SensorChannel : std::uint8_t {
  ForceX,
  ForceY,
  ForceZ,  ///< force the tool applies to the environment, world [N]
  TorqueX,
  TorqueY,
  TorqueZ,  ///< torque it applies, about the TCP, world [N m]
  Range,    ///< rangefinder distance [m]
  ImageU,
  ImageV,     ///< target centroid in the image [px]
  ImageSize,  ///< target side length in the image [px]
  Tau1,
  Tau2,
  Tau3,
  Tau4,
  Tau5,
  Tau6,  ///< joint torque sensors [N m]
};
inline constexpr std::size_t kSensorChannels = 16;

/// Which physical sensor a channel belongs to (rate, latency, noise are per sensor).
enum class Sensor : std::uint8_t { ForceTorque, Range, Camera, JointTorque };
inline constexpr std::size_t kSensors = 4;

/// Column name of a channel: ft_fx, ft_fy, ft_fz, ft_tx, ft_ty, ft_tz, range, img_u, img_v,
/// img_size, jt_1 .. jt_6.
std::string_view to_string(SensorChannel channel) noexcept;
std::optional<SensorChannel> channel_from_string(std::string_view name) noexcept;
/// Sensor name: "ft", "range", "camera", "joint_torque".
std::string_view to_string(Sensor sensor) noexcept;
std::optional<Sensor> sensor_from_string(std::string_view name) noexcept;
Sensor sensor_of(SensorChannel channel) noexcept;

/// A set of channels as a bit mask.
using ChannelMask = std::uint32_t;
/// Every channel of a sensor.
ChannelMask channels_of(Sensor sensor) noexcept;
constexpr ChannelMask mask_of(SensorChannel c) noexcept {
  return ChannelMask{1} << static_cast<unsigned>(c);
}

/// One cycle of every channel: the value the controller sees, and whether it is a new
/// sample this cycle (false: the sensor delivered nothing; the value is the last one).
struct SensorReadings {
  std::array<double, kSensorChannels> value{};
  std::array<bool, kSensorChannels> fresh{};

  double& operator[](SensorChannel c) noexcept { return value[static_cast<std::size_t>(c)]; }
  double operator[](SensorChannel c) const noexcept { return value[static_cast<std::size_t>(c)]; }
};

}  // namespace steady::sim
