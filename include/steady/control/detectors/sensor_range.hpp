#pragma once
// Sensor range: fires for DOF k when a sensor reading leaves its metering range [lo, hi]
// (a reading at the end of the range is saturated and no longer measures). NaN is outside.
// value = the reading, threshold = the bound it crossed.

#include <array>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class SensorRangeDetector final : public Detector {
 public:
  struct Config {
    Channel channel{Channel::Force};
    std::array<double, kMaxDofs> lo{};
    std::array<double, kMaxDofs> hi{};
  };

  explicit SensorRangeDetector(const Config& config,
                               std::string_view name = "sensor_range") noexcept
      : Detector(name), config_(config) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Config config_;
};

}  // namespace steady::control
