#include "steady/control/detectors/frequency.hpp"

#include <cmath>
#include <numbers>

namespace steady::control {

void FrequencyDetector::on_configure(const DetectorSetup& setup) {
  const std::size_t n = config_.window;
  if (n < 4 || n > kMaxFrequencyWindow) {
    throw_invalid_value(name(), "window (4 .. kMaxFrequencyWindow samples)",
                        static_cast<double>(n));
  }
  const double sample_rate = 1.0 / setup.cycle_time;
  const double bin_width = sample_rate / static_cast<double>(n);
  if (!(config_.cutoff >= bin_width && config_.cutoff < sample_rate / 2.0)) {
    throw_invalid_value(name(), "cutoff [Hz] (one bin .. Nyquist)", config_.cutoff);
  }
  // Bins strictly above the cutoff, up to Nyquist.
  first_bin_ = static_cast<std::size_t>(std::floor(config_.cutoff / bin_width)) + 1;
  const std::size_t last_bin = n / 2;
  if (first_bin_ > last_bin) {
    throw_invalid_value(name(), "cutoff [Hz] (no bin above it)", config_.cutoff);
  }
  bins_ = last_bin - first_bin_ + 1;
  for (std::size_t b = 0; b < bins_; ++b) {
    const std::size_t bin = first_bin_ + b;
    const double w = 2.0 * std::numbers::pi * static_cast<double>(bin) / static_cast<double>(n);
    twiddle_re_[b] = std::cos(w);
    twiddle_im_[b] = std::sin(w);
    weight_[b] = (n % 2 == 0 && bin == n / 2) ? 1.0 : 2.0;
  }
  for (std::size_t k : dofs()) {
    if (!(config_.threshold[k] > 0.0) || !std::isfinite(config_.threshold[k])) {
      throw_invalid(name(), "threshold", k, config_.threshold[k]);
    }
  }
}

void FrequencyDetector::on_reset() noexcept {
  primed_ = false;
  head_ = 0;
  for (auto& s : re_) s.fill(0.0);
  for (auto& s : im_) s.fill(0.0);
  amplitude_.fill(0.0);
}

double FrequencyDetector::amplitude(std::size_t dof) const noexcept { return amplitude_[dof]; }

// (source) => sliding DFT, bins above the cutoff => amplitude > threshold => (fired)
void FrequencyDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  const std::size_t n = config_.window;
  const double scale = std::sqrt(2.0) / static_cast<double>(n);
  for (std::size_t k : dofs()) {
    double x = view.read(config_.source, k);
    if (!std::isfinite(x)) x = 0.0;
    auto& samples = samples_[k];
    if (!primed_) {
      // A constant window: no content outside DC, so every band bin starts at zero.
      for (std::size_t i = 0; i < n; ++i) samples[i] = x;
    }
    const double delta = x - samples[head_];
    samples[head_] = x;
    auto& re = re_[k];
    auto& im = im_[k];
    double energy = 0.0;
    for (std::size_t b = 0; b < bins_; ++b) {
      // X <- (X + delta) · e^{iω}, written out (std::complex's operator* checks for NaN).
      const double r = re[b] + delta;
      const double i = im[b];
      re[b] = r * twiddle_re_[b] - i * twiddle_im_[b];
      im[b] = r * twiddle_im_[b] + i * twiddle_re_[b];
      energy += weight_[b] * (re[b] * re[b] + im[b] * im[b]);
    }
    amplitude_[k] = scale * std::sqrt(energy);
    if (amplitude_[k] > config_.threshold[k]) out.fire(k, amplitude_[k], config_.threshold[k]);
  }
  primed_ = true;
  head_ = head_ + 1 == n ? 0 : head_ + 1;
}

}  // namespace steady::control
