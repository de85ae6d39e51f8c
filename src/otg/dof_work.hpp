#pragma once
// Internal: one DOF's working state in a calculation, the storage behind the public
// CalculationScratch (steady/otg/calculation_scratch.hpp): what step 1 found of the DOF's
// feasible durations, how much of them that is (SetKnowledge), and what the steps hand on to
// each other (the brake, step 1's profile of the minimum, the deferred boundaries).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>

#include "brake.hpp"
#include "steady/otg/calculation_scratch.hpp"
#include "steady/otg/feasible_durations.hpp"

namespace steady::otg::detail {

/// How much of a DOF's feasible set the calculation has worked out. Step 1 is run only as far
/// as the synchronization needs (calculator.cpp): a DOF's set is a guess until then, and a
/// synchronized DOF is tried at the common duration with step 2 directly.
enum class SetKnowledge : std::uint8_t {
  Estimated,    // step 1 not run: the set is taken as [0, inf), the estimate orders the DOFs
  MinimumOnly,  // step 1 found the minimum alone: the set is taken as [minimum, inf)
  Deferred,     // the minimum and the boundaries (PendingBoundaries), the gaps not yet tested
  Complete,     // the minimum and every blocked interval
};

/// Step 1's boundary durations (sorted, in the DOF's solver units) whose gaps are tested
/// only when time synchronization needs them.
struct PendingBoundaries {
  static constexpr std::size_t kCapacity = 32;
  std::array<double, kCapacity> t;  // t[0 .. n) are set
  std::uint8_t n{0};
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
  // False: the profile is the minimum's, whatever duration step 2 computes for it. True: it
  // was made for one duration after the brake (solver units), kept in the last slot,
  // duration[kCapacity - 1] (free: such a profile, the velocity solver's, has at most five
  // segments with its brake), and step 2 takes it only when the duration it would solve for
  // is exactly that one (the round trip through seconds may change it by a rounding). In the
  // padding, not a field of its own: a larger DofWork made position 1-DOF calculations 6%
  // slower with the same instructions.
  bool for_duration{false};
  static constexpr std::size_t kDurationSlot = kCapacity - 1;
};

/// The DOF's brake, worked out once per calculation: step 1, its estimate and step 2 each
/// need it, and for a start outside the limits it costs as much as a solver call.
struct BrakeNote {
  Brake brake;
  bool known{false};  // brake and ok are set (calculate() clears this first)
  bool ok{false};     // the limits can be entered
};

/// One DOF's working state: its feasible set as far as step 1 worked it out, with the notes.
/// Its arrays' entries past their counts are left unset (one is declared on every
/// calculation's hot path). Copied as plain bytes (CalculationScratch copies it so).
struct DofWork : FeasibleDurations {
  SetKnowledge knowledge{SetKnowledge::Complete};
  double estimate{0.0};  // SetKnowledge::Estimated: the estimate of the minimum [s]
  PendingBoundaries pending;
  MinimumProfile minimum_profile;
  BrakeNote brake_note;
  // How far past the end of one of its intervals the DOF may be asked to arrive [s]: it
  // arrives at the end and holds the target's acceleration, within the precision promised.
  double early{HUGE_VAL};
  // This calculation's profile of the DOF was checked to reach the target to the precision
  // promised (the last check can skip it).
  bool checked{false};
};

static_assert(std::is_trivially_copyable_v<DofWork>);
static_assert(sizeof(DofWork) <= CalculationScratch::kBytes &&
                  alignof(DofWork) <= CalculationScratch::kAlignment,
              "CalculationScratch's storage must hold a DofWork");

/// The DofWork a CalculationScratch holds (constructed by CalculationScratch's constructor).
inline DofWork& work(CalculationScratch& scratch) noexcept {
  return *std::launder(reinterpret_cast<DofWork*>(scratch.bytes_));
}
inline const DofWork& work(const CalculationScratch& scratch) noexcept {
  return *std::launder(reinterpret_cast<const DofWork*>(scratch.bytes_));
}

}  // namespace steady::otg::detail
