#pragma once
// Internal: position limits (Limits::p_min, p_max). The calculator plans every DOF without
// them first; enforce_position_limits() then checks the motion exactly and, where it leaves
// the limits, searches the motions that stay inside (docs/otg.md, "Position limits").

#include <cmath>
#include <cstddef>
#include <span>

#include "dof_work.hpp"
#include "steady/otg/calculation_scratch.hpp"
#include "steady/otg/calculator.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/synchronization.hpp"

namespace steady::otg::detail {

/// True when an enabled DOF has a finite position limit.
inline bool has_position_limits(const DofProblem& d) noexcept {
  return d.enabled && (d.limits.p_min > -HUGE_VAL || d.limits.p_max < HUGE_VAL);
}

/// calculate() without position limits (the limits are not looked at): calculator.cpp.
Result calculate_unlimited(std::span<const DofProblem> problems,
                           const SynchronizationOptions& options, std::span<Profile> profiles,
                           std::span<double> minimum_durations,
                           std::span<CalculationScratch> scratch, CalculationSummary& summary,
                           ErrorInfo& error) noexcept;

/// One DOF's profile of exactly duration T (position limits not looked at), or an error when T
/// is not among its feasible durations; scratch receives its feasible set. calculator.cpp.
Result profile_of_duration(const DofProblem& d, int k, double T, Profile& profile,
                           DofWork& scratch) noexcept;

/// The position tolerance of a DOF: what a position may lie beyond a limit (rounding).
double position_tolerance(const DofProblem& d) noexcept;

/// True when the motion of profile, followed by zero jerk from its final state until
/// horizon (when longer than the profile), stays inside d's position limits (exact extrema
/// of every segment, within position_tolerance).
bool stays_inside(const DofProblem& d, const Profile& profile, double horizon) noexcept;

/// The plan of calculate_unlimited (summary, profiles) made to keep the position limits of
/// every DOF, or ErrorPositionLimits naming the DOF and the limit that no motion can keep.
Result enforce_position_limits(std::span<const DofProblem> problems,
                               const SynchronizationOptions& options, std::span<Profile> profiles,
                               std::span<double> minimum_durations,
                               std::span<CalculationScratch> scratch, CalculationSummary& summary,
                               ErrorInfo& error) noexcept;

}  // namespace steady::otg::detail
