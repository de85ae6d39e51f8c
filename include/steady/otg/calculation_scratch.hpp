#pragma once
// Working storage of calculate(), one per DOF: what step 1 found of the DOF's feasible
// durations, and the calculator's notes on them. A caller of calculate() provides the storage
// (Generator<N> holds its own); the contents are the calculator's and may change between
// versions. The public result of step 1 is FeasibleDurations (feasible_durations()).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/state.hpp"

namespace steady::otg {

namespace detail {

/// Step 1's boundary durations (sorted, in the DOF's solver units) whose gaps are tested
/// only when time synchronization needs them.
struct PendingBoundaries {
  static constexpr std::size_t kCapacity = 32;
  std::array<double, kCapacity> t;  // t[0 .. n) are set
  std::uint8_t n{0};
  bool minimum_only{false};  // step 1 found the minimum alone: [minimum, inf) is a guess
  bool unknown{false};       // step 1 not run: [0, inf) is a guess, estimate orders the DOFs
  double estimate{0.0};
  bool reached{false};  // this plan's profile was checked to reach the target (step 2 trial)
};

/// The profile step 1 found for the minimum (in the DOF's solver units), kept when it
/// reaches the target to step 2's precision. Step 2 asked for exactly the minimum takes it
/// instead of solving again.
struct MinimumProfile {
  static constexpr std::size_t kCapacity = 10;   // 2 brake segments and 8 more
  std::array<double, kCapacity> duration, jerk;  // [0 .. n) are set
  std::uint8_t n{0};
  std::uint8_t brake_n{0};  // the first brake_n segments are the brake pre-profile
  bool valid{false};
  // Negative: the profile is the minimum's, whatever duration step 2 computes for it. Else
  // the duration after the brake (solver units) it was made for: step 2 takes it only when
  // the duration it would solve for is exactly this one (the velocity solver keeps what step
  // 2 would compute, which the round trip through seconds may change by a rounding).
  double main_duration{-1.0};
};

/// A brake pre-profile (src/otg/brake.hpp), in the DOF's solver units: at most two segments.
struct Brake {
  Segment segments[2]{};
  int n{0};
  State end{};
  double end_p_low{0.0};  // end.p + end_p_low is the end position to twice the precision
  double duration() const noexcept {
    return n == 0 ? 0.0 : segments[0].duration + (n > 1 ? segments[1].duration : 0.0);
  }
};

/// The DOF's brake, worked out once per calculation: step 1, its estimate and step 2 each
/// need it, and for a start outside the limits it costs as much as a solver call.
struct BrakeNote {
  Brake brake;
  bool known{false};  // brake and ok are set (calculate() clears this first)
  bool ok{false};     // the limits can be entered
};

}  // namespace detail

/// One DOF's working storage of calculate(): the feasible set as far as step 1 worked it out,
/// with its notes. Its arrays' entries past their counts are left unset (a scratch is
/// declared on every calculation's hot path).
struct CalculationScratch : FeasibleDurations {
  detail::PendingBoundaries pending;
  detail::MinimumProfile minimum_profile;
  detail::BrakeNote brake_note;
  // How far past the end of one of its intervals the DOF may be asked to arrive [s]: it
  // arrives at the end and holds the target's acceleration, within the precision promised.
  double early{HUGE_VAL};
};

}  // namespace steady::otg
