#pragma once
// Sensor malfunction on one channel, per DOF (or feature):
//   nan    the reading is NaN or infinite;
//   stale  no new sample (sequence counter unchanged) for longer than stale_after [s], or
//          (use_stamps) a sample stamp older than stale_after;
//   stuck  new samples whose value stays bit-identical for longer than stuck_after [s]
//          (a live sensor has noise); only the time between new samples counts, from the
//          first of the identical samples to the latest one, so that a live sensor slower
//          than the cycle is not stuck and one that stops sending is stale, not stuck;
//   jump   |x - x_prev| > max_jump between consecutive samples.
// A check with an infinite threshold is off. value/threshold: the reading and 0 (nan),
// the age and stale_after (stale), the time unchanged and stuck_after (stuck), the jump and
// max_jump (jump).

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/detectors/detector.hpp"

namespace steady::control {

class MalfunctionDetector final : public Detector {
 public:
  enum Reason : std::uint8_t { NonFinite = 1, Stale = 2, Stuck = 3, Jump = 4 };

  struct Config {
    Channel channel{Channel::Force};
    double stale_after{std::numeric_limits<double>::infinity()};
    /// Also judge staleness by the sample stamp: Signals::time - stamp > stale_after.
    bool use_stamps{false};
    double stuck_after{std::numeric_limits<double>::infinity()};
    std::array<double, kMaxDofs> max_jump = infinities();
  };

  explicit MalfunctionDetector(const Config& config, std::string_view name = "malfunction") noexcept
      : Detector(name), config_(config) {}

  const char* reason_name(std::uint8_t reason) const noexcept override;

  static constexpr std::array<double, kMaxDofs> infinities() noexcept {
    std::array<double, kMaxDofs> a{};
    a.fill(std::numeric_limits<double>::infinity());
    return a;
  }

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_reset() noexcept override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  struct Track {
    std::uint64_t sequence{0};
    double value{0.0};
    double unchanged_for{0.0};  // time the sequence stood still [s]
    double same_for{0.0};       // time the value stayed identical over new samples [s]
    bool seen{false};
  };

  Config config_;
  std::array<Track, kMaxDofs> track_{};
};

}  // namespace steady::control
