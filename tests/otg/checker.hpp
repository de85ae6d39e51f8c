#pragma once
// An independent checker of computed trajectories: it integrates every exported segment
// itself (segment by segment from the start state, in double like verify_otg.py, or in long
// double with CheckOptions::exact) and checks the physics, not the solver's bookkeeping.
//
//   (problems, synchronization, segments per DOF, reported duration) => list of violations
//
// Checks, per enabled DOF:
//   * jerk: |j| <= j_max (1 + jerk_tol);
//   * limits, once the motion is inside them (acceleration within bounds and no unavoidable
//     velocity overshoot: v + a^2 / (2 j_max) <= v_max when a > 0, mirrored): acceleration,
//     and velocity for the position interface (extremes inside segments included), within
//     limit_tol relative to the bound (floored at limit_floor);
//   * final state: p and v within final_pv_tol, a within final_a_tol, relative to the largest
//     magnitude of that quantity the motion passes through (floored at 1);
//   * synchronization: with time or phase synchronization every enabled position-interface
//     DOF (and velocity-interface DOF when sync_velocity_dofs) ends at the reported duration;
//     with none, each DOF lasts its own minimum duration (when known); the reported duration
//     is the longest DOF's;
// and per disabled DOF: its state is the current state integrated with zero jerk.
// The Trajectory overload also samples Trajectory::at_time at every segment boundary, on
// both sides, and compares it with the checker's own integration (continuity), and checks
// the position extrema the profile reports.
//
// Also a reader of the oracle's JSON Lines (the batch contract of design.md) so that
// steady_otg_check can stand in for ../shared/tools/verify_otg.py.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "steady/otg/limits.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/state.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg::testing {

struct CheckOptions {
  double jerk_tol = 1e-9;      ///< relative to j_max
  double limit_tol = 1e-9;     ///< relative to the bound (floored at limit_floor)
  double limit_floor = 1.0;    ///< smallest scale of the limit tolerance (as verify_otg.py)
  double final_pv_tol = 1e-8;  ///< final p and v, relative to the largest magnitude passed
  double final_a_tol = 1e-10;  ///< final a, relative to the largest magnitude passed
  double sync_tol = 1e-9;      ///< end times, relative to max(1, duration)
  double sample_tol = 1e-9;    ///< at_time against own integration, relative (floored at 1)
  /// design.md: "with time or phase synchronization every enabled DOF's segments add up to
  /// the trajectory's duration" — also velocity-interface DOFs. verify_otg.py checks only
  /// position-interface DOFs, which is the default here.
  bool sync_velocity_dofs = false;
  /// Integrate in long double instead of the sequential double integration that
  /// verify_otg.py and Profile::at use. A trajectory that passes only in double relies on
  /// rounding (e.g. a cruise whose acceleration is zero only after double rounding).
  bool exact = false;
};

/// One DOF's exported motion: its segments from the current state, and (when known) the
/// DOF's own minimum duration.
struct Motion {
  Motion() = default;
  Motion(std::vector<Segment> s, std::optional<double> minimum = std::nullopt)
      : segments(std::move(s)), minimum_duration(minimum) {}
  std::vector<Segment> segments;
  std::optional<double> minimum_duration;
  /// The values a segment sets at its start (design.md, "Optional fields": a DOF of unbounded
  /// jerk has acceleration steps, of unbounded acceleration velocity steps): empty, or one
  /// entry per segment (NaN: not set, the value goes on from where the last segment ended).
  std::vector<double> set_acceleration, set_velocity;
};

/// What the checker found; empty when everything holds.
struct Report {
  std::vector<std::string> violations;
  /// Largest final-state error relative to its tolerance scale (for statistics).
  double worst_final_error = 0.0;
  /// Duration the segments add up to (longest enabled DOF).
  double segments_duration = 0.0;

  bool ok() const { return violations.empty(); }
  /// The violations, one per line, each prefixed by indent.
  std::string str(const char* indent = "  ") const;
  void add(int dof, const std::string& what);
};

/// Checks exported segments against the problems. motions has one entry per DOF.
Report check_motion(std::span<const DofProblem> problems, Synchronization synchronization,
                    double reported_duration, std::span<const Motion> motions,
                    const CheckOptions& options = {});

/// Checks profiles (brake included) and, beyond check_motion, the sampled state
/// (Profile::at), its continuity at every segment boundary and the position extrema.
Report check_profiles(std::span<const DofProblem> problems, Synchronization synchronization,
                      double reported_duration, std::span<const Profile* const> profiles,
                      std::span<const double> minimum_durations, const CheckOptions& options = {});

/// Checks a computed Trajectory.
template <std::size_t N>
Report check_trajectory(std::span<const DofProblem> problems, Synchronization synchronization,
                        const Trajectory<N>& trajectory, const CheckOptions& options = {}) {
  std::vector<const Profile*> profiles;
  std::vector<double> minimum;
  for (std::size_t k = 0; k < trajectory.dofs(); ++k) {
    profiles.push_back(&trajectory.profile(k));
    minimum.push_back(trajectory.minimum_duration(k));
  }
  return check_profiles(problems, synchronization, trajectory.duration(), profiles, minimum,
                        options);
}

/// True when (v, a) lies in the set from which the limits can be held for ever:
/// acceleration within bounds and (position interface) no unavoidable velocity overshoot.
bool inside_limits(const DofProblem& problem, double v, double a, const CheckOptions& options);

// ---------------------------------------------------------------------------------------
// The oracle's JSON Lines (design.md, "Contract: steady-otg batch").

struct OracleCase {
  std::string id;
  std::vector<DofProblem> problems;
  Synchronization synchronization = Synchronization::Time;
  /// "synchronization" as an array: one value per DOF (empty: synchronization for all).
  std::vector<Synchronization> per_dof_synchronization;
  double minimum_duration = 0.0;  ///< "minimum_duration" (0: none)
  bool discrete = false;          ///< "duration_discretization": "discrete"
  double cycle_time = 0.001;      ///< "cycle_time"
  bool expect_error = false;      ///< "expected_result" other than "ok" and "ok_or_error"
  bool error_allowed = false;     ///< "expected_result": "ok_or_error" (a trajectory is checked)
  std::optional<double> lower_bound_duration;  ///< "lower_bound_duration"
  std::optional<double> expected_duration;
  bool reference_failed = false;
};

struct OracleResult {
  std::string id;
  std::string result;  ///< "ok" or an error name
  std::string message;
  std::optional<double> duration;
  std::vector<Motion> dofs;
};

/// Parses one case line; on failure returns false and says why in error.
bool parse_case(const std::string& line, OracleCase& out, std::string& error);
/// Parses one result line; on failure returns false and says why in error.
bool parse_result(const std::string& line, OracleResult& out, std::string& error);

/// A problem as one batch-format line (17 significant digits), so that a failing random
/// case can be replayed with `steady-otg batch`. Mixed interfaces are written as the
/// contract's per-DOF "interface" array (parse_case still reads the "interfaces" array of
/// older regression lines).
std::string to_json_line(const std::string& id, std::span<const DofProblem> problems,
                         Synchronization synchronization);

/// Checks one oracle case against its result line (expected errors, duration against the
/// reference within duration_tol relative to max(1, reference), then check_motion).
struct OracleVerdict {
  Report report;
  bool solved = false;        ///< result "ok"
  std::optional<double> gap;  ///< (duration - reference) / max(1, reference)
};
OracleVerdict check_oracle_case(const OracleCase& c, const OracleResult* result,
                                double duration_tol, const CheckOptions& options = {});

}  // namespace steady::otg::testing
