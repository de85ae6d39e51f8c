#pragma once
// Internal: step 1 and step 2 of one DOF, in SI units, for every interface and kind of limits.
// Each calls normalizes the DOF (jerk 1, the larger acceleration bound 1), brings it inside its
// limits with the brake pre-profile (brake.hpp) and hands it to the solver of its kind: the
// position interface (position_solver.hpp), the velocity interface (velocity_solver.hpp), or
// lower_order.hpp for a DOF without jerk-limited profiles. Only the calculator
// (calculator.cpp) and the synchronization (synchronization.hpp) see all DOFs.

#include <algorithm>
#include <cmath>

#include "brake.hpp"
#include "dof_work.hpp"
#include "one_dof.hpp"
#include "position_solver.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/state.hpp"
#include "tolerances.hpp"
#include "velocity_solver.hpp"

namespace steady::otg::detail {

/// One DOF in normalized units: jerk 1 and the larger acceleration bound 1, positions
/// relative to the start. Keeps every solver's numbers of order one whatever the SI
/// magnitudes (limits from 1e-4 to 1e6). (steps.cpp, normalize.)
struct Normalized {
  double t_unit{1.0}, a_unit{1.0}, v_unit{1.0}, p_unit{1.0}, j_unit{1.0};
  State start;     // normalized, p = 0
  State si_start;  // the start in SI with p = 0 (for the brake, BrakeUnits)
  BrakeBounds bounds{};
  double vf{0.0}, af{0.0}, dp{0.0};
  double p_scale{1.0};  // max(1 m, |p0|, |pf|), normalized: the final checks' position scale
  bool position{true};
  // Not for the jerk-limited solvers (lower_order.hpp, jerk_limited): an unbounded jerk or a
  // zero limit. Nothing else of Normalized is set then.
  bool trivial{false};
};

/// What estimated_minimum works out of a position DOF that step 2 of the same calculation
/// needs again: its normalization and its solver case after its brake (the calculation's brake
/// note), so that step 2 does not make them a second time (Step2Request::prepared).
struct PreparedDof {
  Normalized n;
  PositionCase c;
};

/// Step 1: DOF k's feasible durations [s from now] into set, as much of them as mode asks
/// (one_dof.hpp), and step 1's profile of the minimum (set.minimum_profile); set.knowledge
/// says how much it is. The brake is worked out once per calculation: set.brake_note (cleared
/// by the caller when a calculation starts) keeps it. On failure explains it in error.
/// prepared: the DOF's normalization and solver case from this calculation's estimate, or none.
Result step1(const DofProblem& d, int k, DofWork& set, SetMode mode, ErrorInfo& error,
             const PreparedDof* prepared = nullptr) noexcept;

/// Completes a set that step 1 left SetKnowledge::Deferred, from t_from [s] on: the gaps
/// before t_from are not tested, as no synchronized duration lies there.
Result resolve_step1(const DofProblem& d, int k, DofWork& set, double t_from,
                     ErrorInfo& error) noexcept;

/// An estimate of a position DOF's minimum duration [s] without step 1 (the brake and
/// position_estimate): only its order among the DOFs counts. Works out set.brake_note.
double estimated_minimum(const DofProblem& d, DofWork& set) noexcept;

/// estimated_minimum, also filling prepared; false when the DOF has no jerk-limited profiles or
/// no brake (prepared is then not filled: step 2 normalizes it itself).
bool estimated_minimum(const DofProblem& d, DofWork& set, double& estimate,
                       PreparedDof& prepared) noexcept;

/// What step 2 is asked besides the DOF's problem.
struct Step2Request {
  double duration{0.0};  // T [s], in the DOF's feasible set
  /// Step 1's profile of the minimum when T is exactly that minimum (taken instead of solving
  /// again), or none.
  const MinimumProfile* minimum_profile{nullptr};
  /// The DOF's normalization and solver case from this calculation's estimate, or none.
  const PreparedDof* prepared{nullptr};
  /// Where a failure is explained, or none for a trial: its failure needs no message, and
  /// formatting one costs more than the trial.
  ErrorInfo* explain{nullptr};
  /// Whether the solver durations next to T's quotient (solver_durations, steps.cpp) are
  /// solved for when the quotient itself has no profile. They stand for T because step 1's
  /// set maps them onto it; a DOF without step 1 (SetKnowledge::Estimated) has no such set,
  /// and its trial leaves them (calculator.cpp, plan_dof, says why nothing is lost).
  bool neighbours{true};
};

/// What step 2 gives besides the profile.
struct Step2Result {
  Result result{Result::Working};
  State end{};  // the profile's final state, integrated as Profile::final_state does
};

/// Step 2: DOF k's profile of exactly request.duration, made exact (exactness.hpp). set is the
/// DOF's step 1 storage: its brake note is used (and worked out if not yet).
Step2Result step2(const DofProblem& d, int k, const Step2Request& request, DofWork& set,
                  Profile& profile) noexcept;

/// The velocity interface's time-optimal plan of one DOF, step 1 and step 2 in one pass: its
/// minimum duration T [s] and the profile of it, the same bits as step 1 (SetMode::MinimumOnly)
/// and step 2 of that minimum make them, normalized once, with no set built. false (profile
/// unspecified) for whatever the general path must handle: a DOF without jerk-limited profiles,
/// no brake or no set, a duration beyond kMaxDuration, no profile, or a final state that misses
/// the target by more than the precision promised. d: an enabled velocity DOF, validated.
bool velocity_direct(const DofProblem& d, Profile& profile, double& T) noexcept;

/// What the direct path for several velocity DOFs keeps of one DOF between its set and its
/// profile (velocity_direct_set, velocity_direct_profile): its case in solver units, its brake,
/// its units, its minimum [s] and, when its set was not built (fastest_known), the solver's
/// minimum with its closed-form profile.
struct VelocityDirect {
  VelocityCase c;
  Brake brake;
  double t_unit, a_unit, j_unit;
  double minimum;
  VelocityMinimum fastest;
  bool fastest_known;
};

/// Step 1 of a velocity DOF (SetMode::Full) as step1 makes it: its minimum [s], and unbounded
/// when its set is [minimum, inf) (set is not written then), else its set into set (its
/// intervals alone: the minimum profile, the brake note and set.early are not set); what its
/// profile needs into v. false where step 1 would not give a set this way (as velocity_direct).
bool velocity_direct_set(const DofProblem& d, DofWork& set, VelocityDirect& v, double& minimum,
                         bool& unbounded) noexcept;

/// Step 2 of that DOF at T [s] (in its set), as step2 makes it without a kept minimum
/// profile; false when it has none or its final state misses the target by more than the
/// precision promised (profile unspecified).
bool velocity_direct_profile(const DofProblem& d, const VelocityDirect& v, double T,
                             Profile& profile) noexcept;

/// The final state e reaches d's target within the precision promised (kPromisedPrecision:
/// the solver may accept a unique velocity change a little off, position_step1.cpp).
inline bool reaches_target(const DofProblem& d, const State& e) noexcept {
  auto scale = [&d] { return std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)}); };
  return (d.interface == Interface::Velocity ||
          std::abs(e.p - d.target.p) <= kPromisedPrecision * scale()) &&
         std::abs(e.v - d.target.v) <= kPromisedPrecision * std::max(1.0, std::abs(d.target.v)) &&
         std::abs(e.a - d.target.a) <=
             kPromisedAccelerationPrecision * std::max(1.0, std::abs(d.target.a));
}

/// The last line of defence for one DOF's profile (kLastCheck, far outside the solvers' own
/// precision): ErrorNumerical, explained in error, when it misses the target.
Result misses_target(const DofProblem& d, int k, const Profile& profile, ErrorInfo& error) noexcept;

}  // namespace steady::otg::detail
