#include "steady/control/detectors/sensor_range.hpp"

#include <cmath>

namespace steady::control {

void SensorRangeDetector::on_configure(const DetectorSetup& /*setup*/) {
  for (std::size_t k : dofs()) {
    if (!std::isfinite(config_.lo[k])) throw_invalid(name(), "lo", k, config_.lo[k]);
    if (!std::isfinite(config_.hi[k])) throw_invalid(name(), "hi", k, config_.hi[k]);
    if (!(config_.lo[k] < config_.hi[k])) {
      throw_invalid(name(), "hi (not above lo)", k, config_.hi[k]);
    }
  }
}

// (reading) => outside (lo, hi) => (fired)
void SensorRangeDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  for (std::size_t k : dofs()) {
    const double x = view.signals.value(config_.channel, k);
    if (x >= config_.hi[k]) {
      out.fire(k, x, config_.hi[k]);
    } else if (!(x > config_.lo[k])) {  // also NaN
      out.fire(k, x, config_.lo[k]);
    }
  }
}

}  // namespace steady::control
