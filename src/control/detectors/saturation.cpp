#include "steady/control/detectors/saturation.hpp"

#include <cmath>

namespace steady::control {

void SaturationDetector::on_configure(const DetectorSetup& /*setup*/) {
  for (std::size_t k : dofs()) {
    const double e = config_.effort_max[k];
    if (!(e > 0.0) || !std::isfinite(e)) throw_invalid(name(), "effort_max", k, e);
  }
  if (!(config_.fraction > 0.0 && config_.fraction <= 1.0)) {
    throw_invalid_value(name(), "fraction", config_.fraction);
  }
  if (config_.cycles == 0) throw_invalid_value(name(), "cycles", 0.0);
}

// (effort) => |effort| >= fraction·max for N cycles => (fired)
void SaturationDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  for (std::size_t k : dofs()) {
    const double e = std::abs(view.signals.value(Channel::Effort, k));
    const double limit = config_.fraction * config_.effort_max[k];
    run_[k] = e >= limit ? run_[k] + 1 : 0;
    if (run_[k] >= config_.cycles) out.fire(k, e, limit);
  }
}

}  // namespace steady::control
