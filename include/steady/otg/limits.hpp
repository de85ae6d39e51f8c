#pragma once
// Kinematic limits of one DOF and the enums that select what the generator does.

#include <limits>

namespace steady::otg {

/// Which target a DOF is driven to.
enum class Interface {
  Position,  ///< reach target p with target v and a
  Velocity,  ///< reach target v and a; the position is free and v_max unused
};

/// How the DOFs' durations relate.
enum class Synchronization {
  Time,   ///< all enabled DOFs arrive together at the smallest common duration
  Phase,  ///< one straight line in DOF space where the states allow it, else Time
  None,   ///< every DOF takes its own minimum duration
  /// Time, except for a DOF whose target velocity and acceleration are zero: it takes its own
  /// minimum duration (it rests at its target after that)
  TimeIfNecessary,
};

/// Whether the duration is any real number or a multiple of the cycle time.
enum class DurationDiscretization {
  Continuous,  ///< the smallest feasible duration
  Discrete,    ///< the smallest feasible integer multiple of the cycle time
};

/// Bounds of one DOF. v_min and a_min are negative (or zero for v_min); asymmetric bounds
/// are allowed.
struct Limits {
  double v_max{0.0};
  double v_min{0.0};
  double a_max{0.0};
  double a_min{0.0};
  double j_max{0.0};
  /// Position limits: the motion stays inside [p_min, p_max] (infinite: none).
  double p_min{-std::numeric_limits<double>::infinity()};
  double p_max{std::numeric_limits<double>::infinity()};
};

}  // namespace steady::otg
