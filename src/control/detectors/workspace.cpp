#include "steady/control/detectors/workspace.hpp"

#include <algorithm>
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
    throw_invalid_value(name(), "margin", config_.margin);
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

// The farthest position in direction `sign` after one more cycle at full jerk that way and
// then the shortest stop.
double WorkspaceDetector::predict(const otg::State& s, double sign, std::size_t k,
                                  double dt) const noexcept {
  const otg::State s1 = otg::integrate(s, sign * limits_[k].j_max, dt);
  return s1.p + stopping_distance(s1.v, s1.a, limits_[k]);
}

// (position, velocity, acceleration) => predicted stop outside the bounds => (fired)
void WorkspaceDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  const bool commanded = config_.source == Source::CommandedPosition;
  for (std::size_t k : dofs()) {
    const double p = view.read(config_.source, k);
    double p_up = p;
    double p_down = p;
    if (config_.predictive) {
      const otg::State s =
          commanded ? view.command[k] : otg::State{p, view.read(Source::MeasuredVelocity, k), 0.0};
      p_up = std::max(p, predict(s, 1.0, k, view.dt));
      p_down = std::min(p, predict(s, -1.0, k, view.dt));
    }
    const double hi = config_.hi[k] - config_.margin;
    const double lo = config_.lo[k] + config_.margin;
    if (p_up > hi) {
      out.fire(k, p_up, hi);
    } else if (!(p_down >= lo)) {  // also NaN
      out.fire(k, p_down, lo);
    }
  }
}

}  // namespace steady::control
