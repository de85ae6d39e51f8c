#pragma once
// Switching rate: fires for DOF k when more than max_rate·window switches happened within
// the last `window` seconds. A switch is a change of σ_k (Source unset, the default) or a
// sign change of a watched signal beyond a dead band (e.g. the commanded velocity of an
// oscillating force controller). A ring of one bit per cycle and a running count give
// constant cost. value = switches/window [Hz], threshold = max_rate [Hz].

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class SwitchingRateDetector final : public Detector {
 public:
  struct Config {
    /// Watch sign changes of this signal; nullopt: watch the switching signal σ.
    std::optional<Source> source{};
    /// Sign changes smaller than this around zero are ignored (signal mode).
    std::array<double, kMaxDofs> dead_band{};
    /// Sliding window [s] (at most kMaxRateWindow cycles).
    double window{0.1};
    /// Largest tolerated switching frequency per DOF [Hz].
    std::array<double, kMaxDofs> max_rate{};
  };

  explicit SwitchingRateDetector(const Config& config,
                                 std::string_view name = "switching_rate") noexcept
      : Detector(name), config_(config) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  static constexpr std::size_t kWords = kMaxRateWindow / 64;

  Config config_;
  std::size_t window_cycles_{0};
  std::size_t head_{0};  // index of the bit written this cycle
  std::array<std::array<std::uint64_t, kWords>, kMaxDofs> bits_{};
  std::array<std::uint32_t, kMaxDofs> count_{};
  std::array<std::int8_t, kMaxDofs> last_sign_{};
};

}  // namespace steady::control
