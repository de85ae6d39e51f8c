#pragma once
// Faults injected into the sensor readings at chosen times, after the noise:
//   freeze      the value sticks at the last good value; samples keep arriving (stuck)
//   nan         the value is NaN
//   bias        a constant offset is added
//   spikes      at `rate` per second on average, a spike of ±amplitude (random sign)
//   dropout     no new samples (the value is the last one and not fresh: stale)
//   saturation  the value is clipped to [-level, level]
// Each fault acts on a set of channels during [start, end).
//
//   (readings, time, rng) => FaultInjector::apply => (readings with faults)

#include <limits>
#include <random>
#include <string_view>
#include <vector>

#include "steady/sim/sensor_channels.hpp"

namespace steady::sim {

enum class FaultKind : std::uint8_t { Freeze, NaN, Bias, Spikes, Dropout, Saturation };

std::string_view to_string(FaultKind kind) noexcept;
std::optional<FaultKind> fault_kind_from_string(std::string_view name) noexcept;

struct Fault {
  FaultKind kind{FaultKind::Freeze};
  ChannelMask channels{0};
  double start{0.0};                                    ///< [s]
  double end{std::numeric_limits<double>::infinity()};  ///< [s]
  double value{0.0};      ///< bias offset, or saturation level (units of the channel)
  double rate{0.0};       ///< spikes per second
  double amplitude{0.0};  ///< spike height (units of the channel)
};

class FaultInjector {
 public:
  /// Sized once here (the faults of the scenario).
  explicit FaultInjector(std::vector<Fault> faults);

  /// Applies the faults active at `time` to one cycle's readings; dt is the cycle time.
  /// Returns the channels some fault changed.
  ChannelMask apply(double time, double dt, SensorReadings& readings, std::mt19937_64& rng);

  const std::vector<Fault>& faults() const noexcept { return faults_; }
  /// True for the faults that acted in the last apply (to log their start).
  const std::vector<bool>& active() const noexcept { return active_; }

 private:
  std::vector<Fault> faults_;
  std::vector<bool> active_;
  SensorReadings last_output_{};  // the readings of the previous cycle, after the faults
  SensorReadings frozen_{};       // values held by freeze
  std::vector<bool> started_;
};

}  // namespace steady::sim
