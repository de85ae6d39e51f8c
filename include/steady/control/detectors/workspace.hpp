#pragma once
// Workspace: fires for DOF k when its position leaves [lo + margin, hi - margin] (per-DOF
// bounds; on Cartesian DOFs a box). Predictive: the position the DOF would reach if it
// braked now, p + stopping_distance(v, a, a_max, j_max) with the system's limits, is used
// instead, so that the velocity backup still stops inside the bounds.
// value = the (predicted) position, threshold = the bound.

#include <array>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class WorkspaceDetector final : public Detector {
 public:
  struct Config {
    /// CommandedPosition (uses the commanded v, a for prediction) or MeasuredPosition
    /// (uses MeasuredVelocity and a = 0).
    Source source{Source::CommandedPosition};
    std::array<double, kMaxDofs> lo{};
    std::array<double, kMaxDofs> hi{};
    /// Distance kept from the bounds (>= 0).
    double margin{0.0};
    bool predictive{true};
  };

  explicit WorkspaceDetector(const Config& config, std::string_view name = "workspace") noexcept
      : Detector(name), config_(config) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Config config_;
  std::array<MotionLimits, kMaxDofs> limits_{};
};

}  // namespace steady::control
