#pragma once
// Frequency content: fires for DOF k when the part of a signal's spectrum above a cutoff
// frequency exceeds a threshold. A sliding DFT over the last N samples updates the bins
// from the cutoff up to the Nyquist frequency in O(bins) per sample:
//   X_b <- (X_b + x_new - x_old) · e^{i 2π b / N}
// value = sqrt(2·Σ_b w_b·|X_b|²)/N (w_b = 2, 1 for the Nyquist bin): √2 times the RMS of
// the high-frequency part, so a sinusoid of amplitude A in the band gives A; threshold in
// the signal's units.
// Watch a signal without a strong trend (a velocity, an acceleration, a force): a ramp
// leaks into every bin. Non-finite samples enter as zero (the malfunction detector reports
// them).

#include <array>
#include <cstddef>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class FrequencyDetector final : public Detector {
 public:
  struct Config {
    Source source{Source::CommandedAcceleration};
    /// Window length N in samples (4 .. kMaxFrequencyWindow).
    std::size_t window{64};
    /// Frequencies above this are "high" [Hz] (below Nyquist, above one bin).
    double cutoff{20.0};
    /// Largest tolerated high-frequency amplitude per DOF (> 0).
    std::array<double, kMaxDofs> threshold{};
  };

  explicit FrequencyDetector(const Config& config, std::string_view name = "frequency") noexcept
      : Detector(name), config_(config) {}

  /// The current high-frequency amplitude of DOF k (for plots and tests).
  double amplitude(std::size_t dof) const noexcept;

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  static constexpr std::size_t kMaxBins = kMaxFrequencyWindow / 2 + 1;

  Config config_;
  std::size_t first_bin_{0};
  std::size_t bins_{0};  // bins from first_bin_ up to N/2
  std::size_t head_{0};
  bool primed_{false};
  std::array<double, kMaxBins> twiddle_re_{};  // e^{i 2π bin / N}
  std::array<double, kMaxBins> twiddle_im_{};
  std::array<double, kMaxBins> weight_{};  // 1 for the Nyquist bin, 2 otherwise
  std::array<std::array<double, kMaxFrequencyWindow>, kMaxDofs> samples_{};  // ring
  std::array<std::array<double, kMaxBins>, kMaxDofs> re_{};                  // X_b per DOF
  std::array<std::array<double, kMaxBins>, kMaxDofs> im_{};
  std::array<double, kMaxDofs> amplitude_{};
};

}  // namespace steady::control
