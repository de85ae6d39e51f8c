#include "steady/control/detectors/switching_rate.hpp"

#include <cmath>

namespace steady::control {

void SwitchingRateDetector::on_configure(const DetectorSetup& setup) {
  const double cycles = std::round(config_.window / setup.cycle_time);
  if (!(cycles >= 1.0 && cycles <= static_cast<double>(kMaxRateWindow))) {
    throw_invalid_value(name(), "window (1 .. kMaxRateWindow cycles)", config_.window);
  }
  window_cycles_ = static_cast<std::size_t>(cycles);
  for (std::size_t k : dofs()) {
    if (!(config_.max_rate[k] > 0.0) || !std::isfinite(config_.max_rate[k])) {
      throw_invalid(name(), "max_rate", k, config_.max_rate[k]);
    }
    if (!(config_.dead_band[k] >= 0.0) || !std::isfinite(config_.dead_band[k])) {
      throw_invalid(name(), "dead_band", k, config_.dead_band[k]);
    }
  }
  config_.window = static_cast<double>(window_cycles_) * setup.cycle_time;
}

void SwitchingRateDetector::on_reset() noexcept {
  for (auto& ring : bits_) ring.fill(0);
  count_.fill(0);
  last_sign_.fill(0);
  head_ = 0;
}

// (σ changes or sign changes) => ring of one bit per cycle, running count => (fired)
void SwitchingRateDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  head_ = head_ + 1 == window_cycles_ ? 0 : head_ + 1;  // the oldest bit, overwritten now
  const std::size_t word = head_ / 64;
  const std::uint64_t mask = std::uint64_t{1} << (head_ % 64);
  for (std::size_t k : dofs()) {
    bool switched = false;
    if (!config_.source) {
      switched = view.switched.contains(k);
    } else {
      const double x = view.read(*config_.source, k);
      const std::int8_t sign = x > config_.dead_band[k] ? 1 : (x < -config_.dead_band[k] ? -1 : 0);
      switched = sign != 0 && last_sign_[k] != 0 && sign != last_sign_[k];
      if (sign != 0) last_sign_[k] = sign;
    }
    std::uint64_t& bits = bits_[k][word];
    if ((bits & mask) != 0) --count_[k];
    if (switched) {
      bits |= mask;
      ++count_[k];
    } else {
      bits &= ~mask;
    }
    const double rate = static_cast<double>(count_[k]) / config_.window;
    if (rate > config_.max_rate[k]) out.fire(k, rate, config_.max_rate[k]);
  }
}

}  // namespace steady::control
