#pragma once
// Kinematic limits of one controlled DOF (SI units of that DOF): the OTG's bounds, upper and
// lower. The lower velocity and acceleration bounds default to the mirrored upper ones
// (-v_max, -a_max); the position bounds default to none (the workspace, issue 18: both
// backups stop inside them).

#include <limits>
#include <optional>

#include "steady/otg/limits.hpp"

namespace steady::control {

/// The range of limit magnitudes the generator supports (otg: error_out_of_range outside):
/// Supervisor::configure and the scenario files refuse v_max, a_max, j_max (and the
/// magnitudes of v_min, a_min) outside it.
inline constexpr double kMinLimit = 1e-12;
inline constexpr double kMaxLimit = 1e12;

struct MotionLimits {
  double v_max{0.0};
  double a_max{0.0};
  double j_max{0.0};
  /// Lower bounds (negative); unset: -v_max and -a_max.
  std::optional<double> v_min{};
  std::optional<double> a_min{};
  /// Position bounds (the workspace of this DOF); infinite: none.
  double p_min{-std::numeric_limits<double>::infinity()};
  double p_max{std::numeric_limits<double>::infinity()};

  /// The lower velocity bound in effect (v_min, or -v_max when unset).
  constexpr double v_lower() const noexcept { return v_min ? *v_min : -v_max; }
  /// The lower acceleration bound in effect (a_min, or -a_max when unset).
  constexpr double a_lower() const noexcept { return a_min ? *a_min : -a_max; }
  /// The OTG's limit record.
  constexpr otg::Limits to_otg() const noexcept {
    return {v_max, v_lower(), a_max, a_lower(), j_max, p_min, p_max};
  }
  /// True when every limit is in the generator's range [kMinLimit, kMaxLimit] (the lower
  /// bounds by magnitude) and the position bounds, where given, are ordered.
  constexpr bool valid() const noexcept {
    return in_range(v_max) && in_range(a_max) && in_range(j_max) && in_range(-v_lower()) &&
           in_range(-a_lower()) && p_min <= p_max;
  }
  static constexpr bool in_range(double x) noexcept { return x >= kMinLimit && x <= kMaxLimit; }
};

}  // namespace steady::control
