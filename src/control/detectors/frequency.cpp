#include "steady/control/detectors/frequency.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace steady::control {

double FrequencyDetector::min_cutoff(std::size_t window, double cycle_time) noexcept {
  return 3.0 / (static_cast<double>(window) * cycle_time);
}

void FrequencyDetector::on_configure(const DetectorSetup& setup) {
  const std::size_t n = config_.window;
  if (n < 4 || n > kMaxFrequencyWindow) {
    throw_invalid_value(name(), "window (4 .. kMaxFrequencyWindow samples)",
                        static_cast<double>(n));
  }
  const double sample_rate = 1.0 / setup.cycle_time;
  const double bin_width = sample_rate / static_cast<double>(n);
  const double lowest = min_cutoff(n, setup.cycle_time);
  if (!(config_.cutoff >= lowest && config_.cutoff < sample_rate / 2.0)) {
    char what[200];
    std::snprintf(what, sizeof what,
                  "cutoff [Hz] (from 3 bins, %g Hz for a window of %zu samples, to below "
                  "Nyquist, %g Hz; a window of at least %.0f samples for this cutoff)",
                  lowest, n, sample_rate / 2.0, std::ceil(3.0 * sample_rate / config_.cutoff));
    throw_invalid_value(name(), what, config_.cutoff);
  }
  // Bins strictly above the cutoff, up to Nyquist, and the one below (Hann's neighbour).
  const std::size_t b0 = static_cast<std::size_t>(std::floor(config_.cutoff / bin_width)) + 1;
  const std::size_t last_bin = n / 2;
  if (b0 > last_bin) throw_invalid_value(name(), "cutoff [Hz] (no bin above it)", config_.cutoff);
  first_bin_ = b0 - 1;
  bins_ = last_bin - first_bin_ + 1;
  for (std::size_t j = 0; j < n; ++j) {
    const double w = 2.0 * std::numbers::pi * static_cast<double>(j) / static_cast<double>(n);
    cos_[j] = std::cos(w);
    sin_[j] = std::sin(w);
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
  sums_.fill(Sums{});
  fresh_.fill(Sums{});
  amplitude_.fill(0.0);
}

double FrequencyDetector::amplitude(std::size_t dof) const noexcept { return amplitude_[dof]; }

// (source) => sliding sums S_b and fresh sums at absolute phase => Hann bins above the
// cutoff => amplitude > threshold => (fired)
void FrequencyDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  const std::size_t n = config_.window;
  const std::size_t m = head_;     // this sample's absolute index mod N
  const bool anchor = m + 1 == n;  // the fresh sums then cover exactly the window
  // Window-relative phase of the oldest sample, index (m + 1) mod N: r = e^{i2π(m+1)/N}.
  const std::size_t oldest = anchor ? 0 : m + 1;
  const double r_re = cos_[oldest];
  const double r_im = sin_[oldest];
  const double scale = std::sqrt(16.0 / 3.0) / static_cast<double>(n);
  const std::size_t last = bins_ - 1;                 // bin N/2
  const double last_weight = n % 2 == 0 ? 1.0 : 2.0;  // the Nyquist bin counts once
  // Twiddles of this sample, the same for every DOF: e^{-i2πbm/N} at table index b·m mod N.
  std::size_t j = (first_bin_ * m) % n;
  for (std::size_t i = 0; i < bins_; ++i) {
    tw_re_[i] = cos_[j];
    tw_im_[i] = sin_[j];
    j += m;
    if (j >= n) j -= n;
  }
  for (std::size_t k : dofs()) {
    double x = view.read(config_.source, k);
    if (!std::isfinite(x)) x = 0.0;
    auto& samples = samples_[k];
    if (!primed_) {
      // A constant window before the first sample: no content outside DC, so every kept bin
      // starts at zero (the constant's absolute-phase sums over a full period vanish).
      for (std::size_t i = 0; i < n; ++i) samples[i] = x;
    }
    const double delta = x - samples[m];
    samples[m] = x;
    Sums& s = sums_[k];
    Sums& f = fresh_[k];
    for (std::size_t i = 0; i < bins_; ++i) {
      s.re[i] += delta * tw_re_[i];
      s.im[i] -= delta * tw_im_[i];
      f.re[i] += x * tw_re_[i];
      f.im[i] -= x * tw_im_[i];
    }
    if (anchor) {
      s = f;
      f = Sums{};
    }
    // Hann bins b0 .. N/2: |S_b/2 - (conj(r)·S_{b-1} + r·S_{b+1})/4|; for the last bin, S_{b+1}
    // lies past N/2 and is conj(S_{N-b-1}) (a real signal).
    const auto hann = [&](std::size_t i, double hi_re, double hi_im) {
      const double lo_re = s.re[i - 1];
      const double lo_im = s.im[i - 1];
      // conj(r)·lo + r·hi
      const double side_re = (r_re * lo_re + r_im * lo_im) + (r_re * hi_re - r_im * hi_im);
      const double side_im = (r_re * lo_im - r_im * lo_re) + (r_re * hi_im + r_im * hi_re);
      const double h_re = 0.5 * s.re[i] - 0.25 * side_re;
      const double h_im = 0.5 * s.im[i] - 0.25 * side_im;
      return h_re * h_re + h_im * h_im;
    };
    double energy = 0.0;
    for (std::size_t i = 1; i < last; ++i) energy += 2.0 * hann(i, s.re[i + 1], s.im[i + 1]);
    const std::size_t mirror = n - (first_bin_ + last) - 1 - first_bin_;
    energy += last_weight * hann(last, s.re[mirror], -s.im[mirror]);
    amplitude_[k] = scale * std::sqrt(energy);
    if (amplitude_[k] > config_.threshold[k]) out.fire(k, amplitude_[k], config_.threshold[k]);
  }
  primed_ = true;
  head_ = anchor ? 0 : m + 1;
}

}  // namespace steady::control
