#include "steady/control/detectors/amplitude.hpp"

#include <cmath>

namespace steady::control {

void AmplitudeDetector::on_configure(const DetectorSetup& /*setup*/) {
  for (std::size_t k : dofs()) {
    if (!(config_.max[k] > 0.0)) throw_invalid(name(), "max", k, config_.max[k]);
  }
}

// (source) => |x| > max => (fired)
void AmplitudeDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  for (std::size_t k : dofs()) {
    const double x = std::abs(view.read(config_.source, k));
    if (!(x <= config_.max[k])) out.fire(k, x, config_.max[k]);
  }
}

}  // namespace steady::control
