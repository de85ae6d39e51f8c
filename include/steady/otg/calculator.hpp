#pragma once
// Step 1 (per-DOF feasible durations), synchronization and step 2 (per-DOF profile of the
// chosen duration) over spans: the non-template core behind Generator<N>.

#include <cstddef>
#include <span>

#include "steady/otg/calculation_scratch.hpp"
#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/limits.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/synchronization.hpp"

namespace steady::otg {

/// Longest motion the generator plans [s]; beyond it the result is ErrorDurationTooLong.
inline constexpr double kMaxDuration = 1e7;

/// Output of one calculation besides the profiles.
struct CalculationSummary {
  double duration{0.0};
  std::size_t limiting_dof{0};
};

/// Plans all DOFs. problems, profiles, minimum_durations and scratch have one entry per DOF.
/// Validates first; on error fills error and leaves profiles unspecified (the generator
/// keeps its own last valid trajectory). Allocates nothing, throws nothing. scratch is the
/// working storage (calculation_scratch.hpp): what step 1 found of each DOF's feasible
/// durations, only as much as the synchronization needed. minimum_durations[k] is DOF k's minimum
/// duration, or NaN where the synchronized duration did not need it (the DOF has a profile of it,
/// so its minimum is no longer): minimum_duration() works it out.
Result calculate(std::span<const DofProblem> problems, Synchronization synchronization,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept;

/// The same with the durations' options (synchronization.hpp): per-DOF synchronization, a
/// minimum duration, discrete durations. Validates the options too.
Result calculate(std::span<const DofProblem> problems, const SynchronizationOptions& options,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept;

/// calculate() of a single DOF (spans of one entry), bit for bit the same, without the spans'
/// checks: the generator's entry when it has one DOF.
Result calculate_one_dof(const DofProblem& problem, const SynchronizationOptions& options,
                         Profile& profile, double& minimum_duration, CalculationScratch& scratch,
                         CalculationSummary& summary, ErrorInfo& error) noexcept;

/// One DOF's minimum duration [s] (0 when disabled, NaN when the problem is invalid): what
/// calculate() finds for it alone. Allocates nothing, throws nothing.
double minimum_duration(const DofProblem& problem) noexcept;

/// One DOF's feasible durations [s from now]: its minimum duration and the blocked
/// intervals after it (durations it cannot reach exactly), as time synchronization sees
/// them. Validates first. Allocates nothing, throws nothing.
Result feasible_durations(const DofProblem& problem, FeasibleDurations& out,
                          ErrorInfo& error) noexcept;

}  // namespace steady::otg
