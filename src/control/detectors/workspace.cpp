#include "steady/control/detectors/workspace.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "steady/control/tracking.hpp"

namespace steady::control {

void WorkspaceDetector::on_configure(const DetectorSetup& setup) {
  if (config_.source != Source::CommandedPosition && config_.source != Source::MeasuredPosition) {
    throw std::invalid_argument(std::string(name()) + ": source " + to_string(config_.source) +
                                " is not a position");
  }
  if (!(config_.margin >= 0.0) || !std::isfinite(config_.margin)) {
    throw_invalid(name(), "margin", 0, config_.margin);
  }
  for (std::size_t k : dofs()) {
    if (!std::isfinite(config_.lo[k])) throw_invalid(name(), "lo", k, config_.lo[k]);
    if (!std::isfinite(config_.hi[k])) throw_invalid(name(), "hi", k, config_.hi[k]);
    if (!(config_.hi[k] - config_.lo[k] > 2.0 * config_.margin)) {
      throw_invalid(name(), "hi (not above lo + 2 margin)", k, config_.hi[k]);
    }
    if (config_.predictive) {
      if (setup.limits.size() <= k || !setup.limits[k].valid()) {
        throw_invalid(name(), "limits for the prediction", k,
                      setup.limits.size() > k ? setup.limits[k].a_max : 0.0);
      }
      limits_[k] = setup.limits[k];
    }
  }
}

// (position, velocity, acceleration) => p + stopping distance outside the bounds => (fired)
void WorkspaceDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  const bool commanded = config_.source == Source::CommandedPosition;
  for (std::size_t k : dofs()) {
    double p = view.read(config_.source, k);
    if (config_.predictive) {
      const double v = commanded ? view.command[k].v : view.read(Source::MeasuredVelocity, k);
      const double a = commanded ? view.command[k].a : 0.0;
      p += stopping_distance(v, a, limits_[k].a_max, limits_[k].j_max);
    }
    const double hi = config_.hi[k] - config_.margin;
    const double lo = config_.lo[k] + config_.margin;
    if (p > hi) {
      out.fire(k, p, hi);
    } else if (!(p >= lo)) {  // also NaN
      out.fire(k, p, lo);
    }
  }
}

}  // namespace steady::control
