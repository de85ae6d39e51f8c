#pragma once
// Kinematic limits of one controlled DOF (symmetric bounds, SI units of that DOF).

#include "steady/otg/limits.hpp"

namespace steady::control {

/// The range of limit magnitudes the generator supports (otg: error_out_of_range outside):
/// Supervisor::configure and the scenario files refuse v_max, a_max, j_max outside it.
inline constexpr double kMinLimit = 1e-12;
inline constexpr double kMaxLimit = 1e12;

struct MotionLimits {
  double v_max{0.0};
  double a_max{0.0};
  double j_max{0.0};

  /// The OTG's limit record with the lower bounds mirrored.
  constexpr otg::Limits to_otg() const noexcept { return {v_max, -v_max, a_max, -a_max, j_max}; }
  /// True when every limit is in the generator's range [kMinLimit, kMaxLimit].
  constexpr bool valid() const noexcept {
    return in_range(v_max) && in_range(a_max) && in_range(j_max);
  }
  static constexpr bool in_range(double x) noexcept { return x >= kMinLimit && x <= kMaxLimit; }
};

}  // namespace steady::control
