#pragma once
// Actuator saturation: fires for DOF k when |effort_k| >= fraction·effort_max_k for at
// least `cycles` consecutive cycles (Channel::Effort). value = |effort|, threshold =
// fraction·effort_max.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class SaturationDetector final : public Detector {
 public:
  struct Config {
    /// Largest actuator force/torque per DOF (> 0).
    std::array<double, kMaxDofs> effort_max{};
    /// Share of effort_max that counts as saturated (0 < fraction <= 1).
    double fraction{0.99};
    /// Consecutive saturated cycles before firing (>= 1).
    std::size_t cycles{5};
  };

  explicit SaturationDetector(const Config& config, std::string_view name = "saturation") noexcept
      : Detector(name), config_(config) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override { run_.fill(0); }
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Config config_;
  std::array<std::uint32_t, kMaxDofs> run_{};
};

}  // namespace steady::control
