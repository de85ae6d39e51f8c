#pragma once
// The motion of one DOF: a start state and a short list of constant-jerk segments.

#include <array>
#include <cstddef>
#include <cstdint>

#include "steady/otg/state.hpp"

namespace steady::otg {

/// Position extremum of a profile and when it occurs.
struct PositionExtrema {
  double p_min{0.0};
  double t_min{0.0};
  double p_max{0.0};
  double t_max{0.0};
};

/// One DOF's trajectory. Capacity: 2 brake segments + 13 segments of a blend of two
/// 7-segment extremal profiles (their switching instants interleave) + 1 spare.
class Profile {
 public:
  static constexpr std::size_t kCapacity = 16;

  Profile() = default;
  explicit Profile(const State& start) noexcept : start_(start) {}

  void reset(const State& start) noexcept {
    start_ = start;
    count_ = 0;
    brake_count_ = 0;
  }
  /// Appends a segment; zero-length segments are dropped. Returns false when full.
  bool push(double duration, double jerk) noexcept {
    if (!(duration > 0.0)) return true;
    if (count_ >= kCapacity) return false;
    segments_[count_++] = {duration, jerk};
    return true;
  }
  /// Replaces segment i by two (used to make accelerations exact, see calculator).
  /// Returns false when full.
  bool split(std::size_t i, const Segment& first, const Segment& second) noexcept;
  /// Marks the segments pushed so far as the brake pre-profile.
  void mark_brake() noexcept { brake_count_ = count_; }

  const State& start() const noexcept { return start_; }
  std::size_t size() const noexcept { return count_; }
  std::size_t brake_size() const noexcept { return brake_count_; }
  const Segment& operator[](std::size_t i) const noexcept { return segments_[i]; }
  const Segment* begin() const noexcept { return segments_.data(); }
  const Segment* end() const noexcept { return segments_.data() + count_; }

  /// Sum of the segment durations.
  double duration() const noexcept;
  /// State at time t >= 0 since the start; after the end the motion goes on with zero jerk.
  /// Segment k is sampled at t - (d_0 + ... + d_{k-1}), the sum taken in that order.
  State at(double t) const noexcept;

  /// Where the last sample with it fell: the segment, its start time and state, and the
  /// time sampled.
  struct Cursor {
    std::size_t index{0};
    double t_start{0.0};
    double t_last{0.0};
    State start{};
    bool valid{false};
  };
  /// at(t), bit for bit, for a caller that samples forward in time (a control loop): a t no
  /// earlier than the last starts at the cursor's segment instead of integrating every
  /// segment before it, and moves the cursor; an earlier t starts from the beginning.
  State at(double t, Cursor& cursor) const noexcept;
  /// State after the last segment.
  State final_state() const noexcept;
  /// Smallest and largest position over [0, duration()] and when they occur.
  PositionExtrema position_extrema() const noexcept;

 private:
  State start_{};
  std::array<Segment, kCapacity> segments_{};
  std::uint8_t count_{0};
  std::uint8_t brake_count_{0};
};

}  // namespace steady::otg
