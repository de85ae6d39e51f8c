#pragma once
// Internal: the synchronization, the part of the calculation that sees every DOF's feasible
// durations at once (calculator.cpp runs it between step 1 and step 2):
//   * synchronized_duration: the smallest duration every synchronized DOF can reach;
//   * arrive_early: a DOF asked for a duration just past the end of one of its intervals
//     arrives at that end and holds the target's acceleration;
//   * apply_phase_synchronization: collinear DOFs moved along one straight line.
// The options (which DOFs, a minimum, discrete durations) are steady/otg/synchronization.hpp.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "dof_work.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/synchronization.hpp"
#include "tolerances.hpp"

namespace steady::otg::detail {

/// The smallest multiple of cycle at or above t, counting a quotient within
/// kCycleQuotientRounding above an integer as that integer (synchronization.cpp).
double multiple_at_or_above(double t, double cycle) noexcept;

/// Whether t lies in one of set's intervals: from kMultipleStartTolerance (relative) below an
/// interval's start to kSynchronizationTolerance past its end, but no further than set.early
/// (discrete durations, synchronization.cpp).
bool contains_from_start(const DofWork& set, double t) noexcept;

/// Whether t lies in one of set's intervals within kSynchronizationTolerance, past an
/// interval's end no further than set.early (continuous durations, synchronization.cpp).
bool contains_continuous(const DofWork& set, double t) noexcept;

template <class Sets, class Synchronized>
double synchronized_duration_from(const Sets& sets, Synchronized synchronized, double lower,
                                  const SynchronizationOptions& options, double& next_lower,
                                  double& raised) noexcept;

/// The smallest duration at or above lower that every synchronized DOF's feasible set contains
/// (synchronized(k): DOF k takes part; sets[k], a const DofWork&, is what is known of its set
/// so far: SetKnowledge), or with DurationDiscretization::Discrete the smallest such multiple
/// of the cycle time; HUGE_VAL if there is none. Why the candidates suffice and how membership
/// is judged: synchronization.cpp. raised is HUGE_VAL, or, when the duration returned is a
/// DOF's isolated one (a unique change, a root found to rounding) that every set holds, the
/// duration to plan instead when some DOF has no profile of it: the latest start of a proper
/// interval within the window (below).
template <class Sets, class Synchronized>
double synchronized_duration(const Sets& sets, Synchronized synchronized, double lower,
                             const SynchronizationOptions& options, double& raised) noexcept {
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (synchronized(k)) lower = std::max(lower, sets[k].minimum());
  }
  // A window in which no duration has begun everywhere (below) is passed: the search goes on
  // from its end. A few times at most (each window holds interval starts of its own).
  for (int pass = 0;; ++pass) {
    double next_lower = HUGE_VAL;
    raised = HUGE_VAL;
    const double t =
        synchronized_duration_from(sets, synchronized, lower, options, next_lower, raised);
    if (!(next_lower < HUGE_VAL) || pass == 3) return t;
    lower = next_lower;
  }
}

/// synchronized_duration from lower on (the minima already in lower); next_lower is set when
/// the continuous duration found has no duration within its window at which every DOF's
/// interval has begun: the search is to go on from the window's end.
template <class Sets, class Synchronized>
double synchronized_duration_from(const Sets& sets, Synchronized synchronized, double lower,
                                  const SynchronizationOptions& options, double& next_lower,
                                  double& raised_instead) noexcept {
  const bool discrete = options.discretization == DurationDiscretization::Discrete;
  auto feasible_everywhere = [&](double t) {
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (!synchronized(k)) continue;
      if (discrete ? !contains_from_start(sets[k], t) : !contains_continuous(sets[k], t)) {
        return false;
      }
    }
    return true;
  };
  auto rounded = [&](double t) {
    return discrete ? multiple_at_or_above(t, options.cycle_time) : t;
  };
  double best = rounded(lower);
  if (!feasible_everywhere(best)) {
    // Candidates: every interval start above the lower bound (rounded up to a multiple).
    best = HUGE_VAL;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (!synchronized(k)) continue;
      for (std::size_t i = 0; i < sets[k].size(); ++i) {
        if (!(sets[k][i].lo > lower)) continue;
        const double t = rounded(sets[k][i].lo);
        if (t < best && feasible_everywhere(t)) best = t;
      }
    }
  }
  if (!(best < HUGE_VAL) || discrete) return best;
  // Continuous: raised to the latest interval start within the window (floored at one
  // second, as membership is) at which every DOF's interval has begun (and has not ended
  // longer ago than the DOF may arrive early), so that no DOF is asked to arrive before its
  // own set begins. Relative alone, a DOF's start 3.8e-8 s above a best of 0.11 s, accepted
  // by membership, was not raised to, and that DOF had no profile of best. Raised to any
  // start within the window, DOFs at their targets (0 feasible) with unique changes of 1e-12
  // s were asked for another DOF's change, shorter than their own, and one with a target
  // acceleration of 1.4e4 m/s^2 for a longer one than it may arrive early at.
  const double t_max = best + kSynchronizationWindow * std::max(1.0, best);
  auto begun_everywhere = [&](double t) {
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if (!synchronized(k)) continue;
      const DofWork& set = sets[k];
      const double late = std::min(kSynchronizationTolerance * std::max(1.0, t), set.early);
      bool begun = false;
      for (std::size_t i = 0; i < set.size() && !begun; ++i) {
        begun = t >= set[i].lo && t <= set[i].hi + late;
      }
      if (!begun) return false;
    }
    return true;
  };
  // A positive isolated duration (a unique change, a root found to rounding) that every set
  // holds is planned first, and a start of a proper interval within the window only when
  // some DOF has no profile of it (raised_instead, the calculator's): a DOF had no profile of
  // its unique change at 3305.2530823220959 s, and has one from 3305.2530823237485 s on;
  // raised always, a DOF whose minimum is the end of its own arc at 5.9100737986625537e-4 s,
  // which every DOF reaches, got the next root 2.8e-12 s later (prop-1700018-512334).
  // Duration 0 (at the target) is exact: kept.
  bool isolated = false;
  for (std::size_t k = 0; k < sets.size() && best > 0.0; ++k) {
    if (!synchronized(k)) continue;
    for (std::size_t i = 0; i < sets[k].size(); ++i) {
      isolated = isolated || (sets[k][i].lo == best && sets[k][i].hi == best);
    }
  }
  const bool held = begun_everywhere(best);
  if (held && !isolated) return best;
  double raised = held ? best : HUGE_VAL;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    if (!synchronized(k)) continue;
    for (std::size_t i = 0; i < sets[k].size(); ++i) {
      const double t = sets[k][i].lo;
      if (t > best && t <= t_max && (!(raised < HUGE_VAL) || t > raised) && begun_everywhere(t)) {
        raised = t;
      }
    }
  }
  if (held) {
    if (raised > best) raised_instead = raised;
    return best;
  }
  // None: a DOF's set ends (less than it may arrive early) before another's begins at every
  // duration of the window (a DOF at its target, 0 feasible, whose next duration is its unique
  // change of 7.4e-10 s, accepted by membership at another DOF's isolated 4.7e-10 s, had no
  // profile of it).
  if (!(raised < HUGE_VAL)) next_lower = std::nextafter(t_max, HUGE_VAL);
  return raised < HUGE_VAL ? raised : best;
}

/// How far past the end of one of its intervals a synchronized DOF may be asked to arrive [s]
/// (DofWork::early): as far as keeps its final state within
/// kEarlyArrivalPrecision while it holds the target's acceleration (synchronization.cpp).
inline double early_allowance(const DofProblem& d) noexcept {
  const double af = std::abs(d.target.a), vf = std::abs(d.target.v);
  const double prec_v = kEarlyArrivalPrecision * std::max(1.0, vf);
  double dt = af > 0.0 ? prec_v / af : HUGE_VAL;
  if (d.interface == Interface::Position) {
    const double prec_p =
        kEarlyArrivalPrecision * std::max({1.0, std::abs(d.target.p), std::abs(d.current.p)});
    if (vf > 0.0) dt = std::min(dt, prec_p / vf);
    if (af > 0.0) dt = std::min(dt, std::sqrt(2.0 * prec_p / af));
  }
  return dt;
}

/// A synchronized DOF's profile of T when T lies just past the end of one of set's intervals
/// (within kSynchronizationWindow and set.early): the profile of that end, then the target's
/// acceleration held for the rest. ErrorNumerical (not explained) when there is none.
Result arrive_early(const DofProblem& d, int k, double T, DofWork& set, Profile& profile) noexcept;

/// Phase synchronization of the time-synchronized profiles (one per problem, ref the limiting
/// DOF): when every enabled DOF's start and target are collinear with ref's, the profiles are
/// replaced by one profile scaled to every DOF, so that all move along a straight line; kept
/// otherwise (states not collinear, a scaled profile that breaks a DOF's limits). duration
/// may shorten (the line's own minimum), unless keep_duration (a minimum or discrete duration
/// was asked), but not below shortest (the longest minimum of a DOF alone, less
/// kSetMembership): a line shorter than a DOF's own minimum holds that DOF only within the
/// collinearity's tolerance, and the time-synchronized profiles are kept.
void apply_phase_synchronization(std::span<const DofProblem> problems, std::span<Profile> profiles,
                                 std::size_t ref, double& duration, bool keep_duration = false,
                                 double shortest = 0.0) noexcept;

}  // namespace steady::otg::detail
