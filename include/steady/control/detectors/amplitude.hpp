#pragma once
// Amplitude: fires for DOF k when |x_k| > max_k, x a commanded or measured motion variable
// (p, v or a), and when x_k is NaN (not within the bound). value = |x| (NaN then),
// threshold = max.

#include <array>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class AmplitudeDetector final : public Detector {
 public:
  struct Config {
    Source source{Source::CommandedVelocity};
    /// Largest tolerated magnitude per DOF (> 0).
    std::array<double, kMaxDofs> max{};
  };

  explicit AmplitudeDetector(const Config& config, std::string_view name = "amplitude") noexcept
      : Detector(name), config_(config) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Config config_;
};

}  // namespace steady::control
