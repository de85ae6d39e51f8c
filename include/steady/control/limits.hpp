#pragma once
// Kinematic limits of one controlled DOF (symmetric bounds, SI units of that DOF).

#include "steady/otg/limits.hpp"

namespace steady::control {

struct MotionLimits {
  double v_max{0.0};
  double a_max{0.0};
  double j_max{0.0};

  /// The OTG's limit record with the lower bounds mirrored.
  constexpr otg::Limits to_otg() const noexcept { return {v_max, -v_max, a_max, -a_max, j_max}; }
  /// True when every limit is finite and positive.
  constexpr bool valid() const noexcept {
    return v_max > 0.0 && a_max > 0.0 && j_max > 0.0 && v_max < kHuge && a_max < kHuge &&
           j_max < kHuge;
  }

 private:
  static constexpr double kHuge = 1e300;
};

}  // namespace steady::control
