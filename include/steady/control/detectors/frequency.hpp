#pragma once
// Frequency content: fires for DOF k when the part of a signal's spectrum above a cutoff
// frequency exceeds a threshold, measured over the last N samples with a Hann window.
//
// The window's DFT bins b = b0 .. N/2 (b0 the first bin above the cutoff) come from three
// unwindowed bins each, X^hann_b = X_b/2 - X_{b-1}/4 - X_{b+1}/4, and the unwindowed bins
// are sliding sums at absolute phase, S_b = Σ x_m·e^{-i2πbm/N} over the window (the twiddle
// of sample m is a table entry: no rotation error accumulates). Constant cost per sample:
// O(bins) updates and no allocation.
//   value = sqrt(16/3 · Σ_b c_b·|X^hann_b|²) / N    (c_b = 2, 1 for the Nyquist bin)
// is √2 times the RMS of the windowed high band: a sinusoid of amplitude A in the band reads
// A. Threshold in the signal's units.
//
// Response (docs/control.md, figure frequency-response.png): a sinusoid at frequency f
// reads A·R(f) with
//   R <= 0.025 for f <= cutoff/2 (one octave under the cutoff and below, any phase),
//   R within 1% of 1 from one bin above b0 up to 1.5 bins under Nyquist,
// and a transition between (the Hann main lobe, 2 bins either side). This needs a cutoff of
// at least 3 bins, cutoff >= 3/(N·dt) (min_cutoff): configure refuses a lower one, so a
// 10 Hz cutoff at 1 kHz needs N >= 300. At exactly Nyquist the samples of A·cos(πn + φ) are
// ±A·cos φ, and the reading is √2·A·|cos φ| (√2 times their RMS, as for every sinusoid).
//
// One huge sample: the sliding sums subtract a sample when it leaves, which leaves its
// rounding behind; so every N samples the sums are replaced by fresh ones accumulated from
// zero over exactly the current window (a second set, added to every cycle). A sample's
// effect, rounding included, ends at most N cycles after it left the window (at most 2N - 1
// after it arrived); between anchors the error is that of N additions.
//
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
    /// Frequencies above this are "high" [Hz]: at least 3 bins (min_cutoff), below Nyquist.
    double cutoff{50.0};
    /// Largest tolerated high-frequency amplitude per DOF (> 0).
    std::array<double, kMaxDofs> threshold{};
  };

  explicit FrequencyDetector(const Config& config, std::string_view name = "frequency") noexcept
      : Detector(name), config_(config) {}

  /// The lowest cutoff [Hz] a window of `window` samples at `cycle_time` supports: 3 bins.
  static double min_cutoff(std::size_t window, double cycle_time) noexcept;

  /// The current high-frequency amplitude of DOF k (for plots and tests).
  double amplitude(std::size_t dof) const noexcept;

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  // Bins b0 - 1 .. N/2 are kept (the band and its lower neighbour).
  static constexpr std::size_t kMaxBins = kMaxFrequencyWindow / 2 + 1;

  Config config_;
  std::size_t first_bin_{0};  // b0 - 1, the lowest kept bin
  std::size_t bins_{0};       // kept bins, b0 - 1 .. N/2
  std::size_t head_{0};       // absolute sample index mod N
  bool primed_{false};
  std::array<double, kMaxFrequencyWindow> cos_{};  // e^{-i2πj/N} = cos - i·sin
  std::array<double, kMaxFrequencyWindow> sin_{};
  std::array<double, kMaxBins> tw_re_{};  // this cycle's twiddle per kept bin
  std::array<double, kMaxBins> tw_im_{};
  struct Sums {
    std::array<double, kMaxBins> re{};
    std::array<double, kMaxBins> im{};
  };
  std::array<std::array<double, kMaxFrequencyWindow>, kMaxDofs> samples_{};  // ring
  std::array<Sums, kMaxDofs> sums_{};                                        // S_b over the window
  std::array<Sums, kMaxDofs> fresh_{};  // the same, accumulated from zero since the anchor
  std::array<double, kMaxDofs> amplitude_{};
};

}  // namespace steady::control
