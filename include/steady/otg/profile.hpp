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

/// A step at a segment's start: the acceleration (and, with `sets_v`, the velocity) jumps to
/// the values given, which hold from that instant on. Only a DOF whose jerk is unbounded has
/// acceleration steps, and only one whose acceleration is unbounded too has velocity steps
/// (second_order.hpp, first_order.hpp); the position never steps.
struct Step {
  double a{0.0};
  double v{0.0};
  bool sets_v{false};
};

/// One DOF's trajectory. Capacity: 2 brake segments + 13 segments of a blend of two
/// 7-segment extremal profiles (their switching instants interleave) + 1 spare. Steps: a
/// profile of unbounded jerk has at most 5 (a brake, the three arcs of a second-order
/// profile, the free step to the target at the end); 6 leaves one spare.
class Profile {
 public:
  static constexpr std::size_t kCapacity = 16;
  static constexpr std::size_t kStepCapacity = 6;

  Profile() = default;
  explicit Profile(const State& start) noexcept : start_(start) {}

  void reset(const State& start) noexcept {
    start_ = start;
    count_ = 0;
    brake_count_ = 0;
    step_count_ = 0;
  }
  /// Appends a segment; zero-length segments are dropped. Returns false when full.
  bool push(double duration, double jerk) noexcept {
    if (!(duration > 0.0)) return true;
    if (count_ >= kCapacity) return false;
    segments_[count_++] = {duration, jerk};
    return true;
  }
  /// The next segment pushed (or, if none follows, the end of the profile) starts with a
  /// step to `step`. A second step before that segment is composed with the first (its
  /// acceleration, and its velocity where it sets one, else the first's). Returns false when
  /// the steps are full.
  bool push_step(const Step& step) noexcept {
    if (step_count_ > 0 && steps_[step_count_ - 1].segment == count_) {
      Step& last = steps_[step_count_ - 1].step;
      last.a = step.a;
      if (step.sets_v) last.v = step.v;
      last.sets_v = last.sets_v || step.sets_v;
      return true;
    }
    if (step_count_ >= kStepCapacity) return false;
    steps_[step_count_++] = {step, count_};
    return true;
  }
  /// The step at the start of segment i (i == size(): the free step at the end, to the
  /// target), or nullptr when the motion goes on there without one.
  const Step* step_at(std::size_t i) const noexcept {
    for (std::size_t s = 0; s < step_count_; ++s) {
      if (steps_[s].segment == i) return &steps_[s].step;
    }
    return nullptr;
  }
  bool has_steps() const noexcept { return step_count_ > 0; }
  /// x with the step at segment i's start applied (x itself without one).
  State enter(std::size_t i, State x) const noexcept {
    if (const Step* s = step_at(i)) {
      x.a = s->a;
      if (s->sets_v) x.v = s->v;
    }
    return x;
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
  /// State at time t >= 0 since the start; after the end the motion goes on with zero jerk
  /// (from the end's step, if any). Segment k is sampled at t - (d_0 + ... + d_{k-1}), the
  /// sum taken in that order; from its start on it has its step's values.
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
  /// State after the last segment (and the step at the end).
  State final_state() const noexcept;
  /// Smallest and largest position over [0, duration()] and when they occur.
  PositionExtrema position_extrema() const noexcept;

 private:
  State start_{};
  std::array<Segment, kCapacity> segments_{};
  struct PlacedStep {
    Step step;
    std::uint8_t segment;  // the step is at this segment's start
  };
  // at() for a profile with steps (kept apart: the jerk-limited loop stays as it was).
  State at_stepped(double t, Cursor& cursor) const noexcept;

  std::uint8_t count_{0};
  std::uint8_t brake_count_{0};
  std::uint8_t step_count_{0};
  std::array<PlacedStep, kStepCapacity> steps_;  // [0 .. step_count_) are set, by segment
};

}  // namespace steady::otg
