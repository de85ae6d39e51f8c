#pragma once
// Abstract sensor readings per DOF, the only thing a plant must provide: any plant (the
// MuJoCo arm, the synthetic test plant, a real robot) fills one Signals per cycle.
// Each reading carries its sample stamp and a sequence counter so that stale and stuck
// sensors can be told apart from quiet ones.

#include <array>
#include <cstddef>
#include <cstdint>

#include "steady/control/capacity.hpp"

namespace steady::control {

/// The sensor channels. Feature is the image-feature error e_i of visual servoing, indexed
/// by feature i (not by DOF); the others are indexed by DOF.
enum class Channel : std::uint8_t {
  Force,             ///< force/torque along the DOF [N] or [N m]
  Distance,          ///< distance to a surface along the DOF [m]
  Feature,           ///< image-feature error, feature i (units of the feature)
  MeasuredPosition,  ///< measured position of the DOF
  MeasuredVelocity,  ///< measured velocity of the DOF
  Effort,            ///< actuator force/torque driving the DOF
};
inline constexpr std::size_t kChannelCount = 6;

/// Name of a channel ("force", "distance", ...).
const char* to_string(Channel channel) noexcept;

/// One sample of one sensor.
struct Reading {
  double value{0.0};
  /// When the sensor took the sample [s], on the clock of Signals::time.
  double stamp{0.0};
  /// Incremented by the sensor on every new sample.
  std::uint64_t sequence{0};
};

struct Signals {
  /// Time of this read [s] (the clock of the sample stamps).
  double time{0.0};
  /// Number of DOFs filled; must equal the supervisor's DOF count.
  std::size_t dofs{0};
  /// Number of image features filled (Channel::Feature).
  std::size_t features{0};
  std::array<std::array<Reading, kMaxDofs>, kChannelCount> readings{};

  Reading& operator()(Channel c, std::size_t i) noexcept {
    return readings[static_cast<std::size_t>(c)][i];
  }
  const Reading& operator()(Channel c, std::size_t i) const noexcept {
    return readings[static_cast<std::size_t>(c)][i];
  }
  double value(Channel c, std::size_t i) const noexcept { return (*this)(c, i).value; }

  /// Stores a new sample: value, stamp = time, and the sequence counter advanced.
  void sample(Channel c, std::size_t i, double value) noexcept {
    Reading& r = (*this)(c, i);
    r.value = value;
    r.stamp = time;
    ++r.sequence;
  }
};

}  // namespace steady::control
