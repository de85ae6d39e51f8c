#pragma once
// Questions about one DOF's planned motion: where it is in its segments, its jerk, when it
// first reaches a position, its position extrema. The motion is the profile (brake pre-profile
// included) and, after the profile's end, zero jerk from its final state up to the horizon
// (the trajectory's duration: a DOF that ends early holds its final acceleration). Trajectory
// offers each of them per DOF. Allocate nothing, throw nothing.

#include <cstddef>
#include <optional>

#include "steady/otg/profile.hpp"

namespace steady::otg {

/// Index of the segment the profile is in at time t: the segment whose span [start, end]
/// holds t, the earlier one on a boundary (as Profile::at samples it); profile.size() after
/// the last segment (the zero-jerk hold), 0 for t <= 0.
std::size_t segment_index(const Profile& profile, double t) noexcept;

/// Jerk at time t: that of segment_index(profile, t), 0 after the end.
double jerk_at(const Profile& profile, double t) noexcept;

/// The first time in [0, horizon] at which the position is `position`, or nothing when it is
/// never there. A crossing is found to the last bit of its bracket (bisection on the sign of
/// p(t) - position, integrated as Profile::at does); a touch without crossing (a turning point
/// at the position, such as a rest at the target) counts within 1e-12 relative to
/// max(1, |position|), at the touching point.
std::optional<double> first_time_at_position(const Profile& profile, double position,
                                             double horizon) noexcept;

/// Smallest and largest position over [0, horizon] and when they occur (the first time, where
/// the same value recurs); the end points and every turning point (v = 0) inside a segment are
/// the candidates.
PositionExtrema position_extrema(const Profile& profile, double horizon) noexcept;

}  // namespace steady::otg
