#include "steady/control/detectors/malfunction.hpp"

#include <cmath>

namespace steady::control {

const char* MalfunctionDetector::reason_name(std::uint8_t reason) const noexcept {
  switch (reason) {
    case NonFinite:
      return "nan";
    case Stale:
      return "stale";
    case Stuck:
      return "stuck";
    case Jump:
      return "jump";
    default:
      return "";
  }
}

void MalfunctionDetector::on_configure(const DetectorSetup& /*setup*/) {
  if (!(config_.stale_after > 0.0)) throw_invalid_value(name(), "stale_after", config_.stale_after);
  if (!(config_.stuck_after > 0.0)) throw_invalid_value(name(), "stuck_after", config_.stuck_after);
  for (std::size_t k : dofs()) {
    if (!(config_.max_jump[k] > 0.0)) throw_invalid(name(), "max_jump", k, config_.max_jump[k]);
  }
}

void MalfunctionDetector::on_reset() noexcept { track_.fill(Track{}); }

// (reading, stamp, sequence) => nan / stale / stuck / jump => (fired, reason)
void MalfunctionDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  for (std::size_t k : dofs()) {
    const Reading& r = view.signals(config_.channel, k);
    Track& t = track_[k];
    if (!t.seen) {
      t = {r.sequence, r.value, 0.0, 0.0, true};
      if (!std::isfinite(r.value)) out.fire(k, r.value, 0.0, NonFinite);
      continue;
    }
    const bool fresh = r.sequence != t.sequence;
    const double jump = std::abs(r.value - t.value);
    // Stuck counts only time between new samples: a new sample with a bit-identical value
    // (NaN never is) adds the time since the previous new sample; a cycle without a new
    // sample adds nothing (that is staleness), a new different value starts again at zero.
    if (fresh) t.same_for = r.value == t.value ? t.same_for + t.unchanged_for + view.dt : 0.0;
    t.unchanged_for = fresh ? 0.0 : t.unchanged_for + view.dt;
    t.sequence = r.sequence;
    t.value = r.value;

    const double age = view.signals.time - r.stamp;
    // "Longer than": times summed from dt carry rounding, which must not decide.
    const double stale_after = config_.stale_after * (1.0 + 1e-9);
    const double stuck_after = config_.stuck_after * (1.0 + 1e-9);
    if (!std::isfinite(r.value)) {
      out.fire(k, r.value, 0.0, NonFinite);
    } else if (t.unchanged_for > stale_after) {
      out.fire(k, t.unchanged_for, config_.stale_after, Stale);
    } else if (config_.use_stamps && !(age <= stale_after)) {
      out.fire(k, age, config_.stale_after, Stale);
    } else if (t.same_for > stuck_after) {
      out.fire(k, t.same_for, config_.stuck_after, Stuck);
    } else if (fresh && jump > config_.max_jump[k]) {
      out.fire(k, jump, config_.max_jump[k], Jump);
    }
  }
}

}  // namespace steady::control
