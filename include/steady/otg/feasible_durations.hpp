#pragma once
// The set of durations a DOF can reach exactly: [t_min, inf) minus blocked intervals.

#include <array>
#include <cstddef>
#include <cstdint>

namespace steady::otg {

/// A closed interval of durations [lo, hi]; hi may be +infinity. A plain aggregate, as
/// Segment is.
struct DurationInterval {
  double lo;
  double hi;
};

/// Feasible durations of one DOF, as a sorted union of disjoint closed intervals. The last
/// interval is unbounded. The gaps between them are the blocked intervals.
class FeasibleDurations {
 public:
  /// Worst case seen in the analysis: every extremal profile starts or ends an interval;
  /// there are at most a handful per DOF. 8 leaves room.
  static constexpr std::size_t kCapacity = 8;

  void clear() noexcept { count_ = 0; }
  bool add(double lo, double hi) noexcept;
  /// Adds the same constant (a brake's duration) to every bound.
  void shift(double dt) noexcept;
  /// Multiplies every bound by f > 0 (a change of time unit).
  void scale(double f) noexcept;

  std::size_t size() const noexcept { return count_; }
  bool empty() const noexcept { return count_ == 0; }
  const DurationInterval& operator[](std::size_t i) const noexcept { return intervals_[i]; }
  /// The minimum duration (the first interval's lower end).
  double minimum() const noexcept { return intervals_[0].lo; }
  /// True when t lies in one of the intervals, with a relative tolerance.
  bool contains(double t, double rel_tol = 1e-12) const noexcept;

  // The intervals' entries past the count are left unset: a set is declared on every
  // calculation's hot path, where clearing them all cost more than the work.

 private:
  std::array<DurationInterval, kCapacity> intervals_;
  std::uint8_t count_{0};
};

}  // namespace steady::otg
