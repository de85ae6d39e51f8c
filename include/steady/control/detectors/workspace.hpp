#pragma once
// Workspace: fires for DOF k when its position leaves [lo + margin, hi - margin] (per-DOF
// bounds; on Cartesian DOFs a box). Predictive: the farthest position the DOF would reach
// if it braked one cycle from now, after one more cycle at full jerk towards the bound,
//   s1 = integrate(command, ±j_max, dt),  p = s1.p + stopping_distance(s1.v, s1.a, ..),
// with the system's limits. The detector sees the command of the previous cycle and the
// backup starts from it, so looking one cycle ahead lets the velocity backup (each DOF
// stopping in its shortest distance) end inside the bounds.
// value = the (predicted) position, threshold = the bound it crossed, margin included:
// hi - margin or lo + margin. A NaN position fires on the lower bound.

#include <array>
#include <cstddef>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"
#include "steady/otg/state.hpp"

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
  double predict(const otg::State& s, double sign, std::size_t k, double dt) const noexcept;

  Config config_;
  std::array<MotionLimits, kMaxDofs> limits_{};
};

}  // namespace steady::control
