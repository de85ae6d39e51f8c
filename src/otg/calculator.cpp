#include "steady/otg/calculator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <new>

#include "dof_work.hpp"
#include "lower_order.hpp"
#include "plain_validity.hpp"
#include "position_limits.hpp"
#include "steps.hpp"
#include "synchronization.hpp"
#include "tolerances.hpp"

// The calculation as a pipeline over all DOFs (steps.hpp has each step for one DOF):
//
//   (problems, options) => Participation        who shares the duration, which sets count
//   step 1 for every DOF  => sets, minima        lazily: see "The lazy sets" below
//   synchronization       => the duration T      synchronized_duration (synchronization.hpp)
//   step 2 for every DOF  => profiles            or the DOF whose set does not hold T
//   the last check, phase synchronization
//
// The lazy sets. Synchronized, the duration must be at least every DOF's minimum and blocked
// for none, but only the longest minimum is needed. So a synchronized position DOF's step 1 is
// left out at first (SetKnowledge::Estimated: an estimate of its minimum alone): the one
// estimated longest gets step 1 for its minimum, and every other is tried at the duration with
// step 2 directly; a profile of it that reaches the target proves the DOF's minimum no longer.
// A DOF without one is blocked: learn_more() works out more of its set (its minimum, then its
// blocked intervals), and the synchronization runs again. Velocity DOFs' sets are cheap:
// complete from the start.

namespace steady::otg {

namespace {

using detail::DofWork;
using detail::SetKnowledge;
using detail::SetMode;

Result duration_too_long(double T, std::size_t limiting_dof, ErrorInfo& error) noexcept {
  set_error(error, Result::ErrorDurationTooLong, static_cast<int>(limiting_dof), T,
            "the motion would last %.17g s, more than the supported %.17g s", T, kMaxDuration);
  return Result::ErrorDurationTooLong;
}

// Who takes part in the synchronized duration, and how much of the DOFs' sets the calculation
// needs. Only the synchronized DOFs (synchronization.hpp) share the duration; every other DOF
// takes its own minimum, which the duration is no shorter than. So is a minimum duration
// asked. With a discrete duration and no synchronized DOF, the DOF of the longest minimum is
// synchronized alone (stretched, to the next multiple it can reach), once step 1 knows it.
struct Participation {
  std::span<const DofProblem> problems;
  const SynchronizationOptions& options;
  bool constrained{false};      // a minimum or a discrete duration is asked
  bool stretch_longest{false};  // the DOF of the longest minimum is synchronized alone
  std::size_t stretched{0};     // that DOF once known (problems.size() until then)
  // Every DOF takes its own minimum (nothing is synchronized, or one DOF alone): step 1 finds
  // minima only, and no synchronization runs.
  bool minima_only{false};

  // Bit k (k < 64): DOF k is enabled and synchronized by its options (what synchronized(k)
  // asks besides the stretched DOF), worked out once: it is asked for every DOF several times
  // per round.
  std::uint64_t by_options{0};

  std::size_t size() const noexcept { return problems.size(); }
  bool synchronized(std::size_t k) const noexcept {
    if (k < 64) return ((by_options >> k) & 1u) != 0 || (k == stretched && problems[k].enabled);
    return problems[k].enabled && (k == stretched || is_synchronized(options.of(k), problems[k]));
  }
  // Step 1 is left out at first (the lazy sets above).
  bool lazy(std::size_t k) const noexcept {
    return !minima_only && synchronized(k) && problems[k].interface == Interface::Position &&
           detail::jerk_limited(problems[k]);
  }
};

Participation participation(std::span<const DofProblem> problems,
                            const SynchronizationOptions& options, bool constrained) noexcept {
  const std::size_t n = problems.size();
  Participation p{problems, options, constrained};
  p.stretched = n;
  for (std::size_t k = 0; k < n && k < 64; ++k) {
    if (problems[k].enabled && is_synchronized(options.of(k), problems[k])) {
      p.by_options |= std::uint64_t{1} << k;
    }
  }
  std::size_t enabled = 0, synchronized_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    enabled += problems[k].enabled ? 1 : 0;
    synchronized_count += p.synchronized(k) ? 1 : 0;
  }
  const bool discrete = options.discretization == DurationDiscretization::Discrete;
  p.stretch_longest = synchronized_count == 0 && discrete && enabled > 0;
  p.minima_only = (synchronized_count == 0 && !p.stretch_longest) ||
                  (enabled <= 1 && synchronized_count == enabled && !constrained);
  return p;
}

// The DOFs' working states, held in the caller's CalculationScratch storage.
struct Sets {
  std::span<CalculationScratch> scratch;
  std::size_t size() const noexcept { return scratch.size(); }
  DofWork& operator[](std::size_t k) const noexcept { return detail::work(scratch[k]); }
};

// What the stages read and write: the caller's per-DOF storage, and the longest minimum known
// so far with its DOF.
struct Workspace {
  std::span<Profile> profiles;
  std::span<double> minimum_durations;  // NaN while a DOF's minimum is not known
  Sets sets;                            // each DOF's set, as far as known (SetKnowledge)
  ErrorInfo& error;
  double longest{0.0};
  std::size_t limiting_dof{0};
  bool any{false};  // some minimum is known
  // The lazy DOFs in the order step 2 tries them (step2_all): the longest estimated first,
  // ties by index, worked out once (the estimates do not change). Not kept beyond kOrdered
  // DOFs (ordered false): step2_all then selects them round by round.
  static constexpr std::size_t kOrdered = 64;
  std::uint8_t order[kOrdered]{};  // [0, ordered_count) are set
  std::size_t ordered_count{0};
  bool ordered{true};
  // The estimates' normalizations and solver cases (estimate(): for the lazy DOFs among the
  // first kPrepared whose estimate made them, bit k of prepared_mask), for step 2.
  static constexpr std::size_t kPrepared = 16;
  detail::PreparedDof* prepared{nullptr};  // kPrepared of them, set as the mask says
  std::uint32_t prepared_mask{0};
  const detail::PreparedDof* prepared_of(std::size_t k) const noexcept {
    return k < kPrepared && ((prepared_mask >> k) & 1u) != 0 ? &prepared[k] : nullptr;
  }
  // The DOFs (bit k, k < 64) whose profile of planned_at step 2 has made in this calculation
  // (step2_all).
  std::uint64_t planned{0};
  double planned_at{std::numeric_limits<double>::quiet_NaN()};

  // DOF k's minimum has just been found by step 1.
  void minimum_found(std::size_t k) noexcept {
    minimum_durations[k] = sets[k].minimum();
    if (!any || minimum_durations[k] > longest) {
      longest = minimum_durations[k];
      limiting_dof = k;
    }
    any = true;
  }
};

// ---- The lazy sets: one DOF's set, worked out only as far as needed ------------------------

// A lazy DOF before step 1: its set taken as [0, inf), its minimum estimated.
void estimate(const DofProblem& d, std::size_t k, Workspace& w) noexcept {
  DofWork& set = w.sets[k];
  set.clear();
  set.add(0.0, HUGE_VAL);
  set.pending.n = 0;
  set.checked = false;
  set.knowledge = SetKnowledge::Estimated;
  if (k < Workspace::kPrepared) {
    if (detail::estimated_minimum(d, set, set.estimate, w.prepared[k])) {
      w.prepared_mask |= std::uint32_t{1} << k;
    }
  } else {
    set.estimate = detail::estimated_minimum(d, set);
  }
  set.minimum_profile.valid = false;
  w.minimum_durations[k] = std::numeric_limits<double>::quiet_NaN();
}

// Step 1 of DOF k for its minimum alone: Estimated => MinimumOnly.
Result find_minimum(const Participation& p, std::size_t k, Workspace& w) noexcept {
  const Result r = detail::step1(p.problems[k], static_cast<int>(k), w.sets[k],
                                 SetMode::MinimumOnly, w.error, w.prepared_of(k));
  if (!is_error(r)) w.minimum_found(k);
  return r;
}

// DOF k has no profile of the duration T that reaches its target: more of its set. Its minimum
// first, when unknown (Estimated => MinimumOnly): a longer one than T is the usual reason, and
// then the synchronization runs again first. Otherwise T is blocked for it (or reached only
// within tolerance): its whole set (=> Deferred => Complete). The set needs no gap before the
// longest minimum (less the synchronization's tolerance): no synchronized duration is shorter.
Result learn_more(const Participation& p, std::size_t k, double lower, Workspace& w) noexcept {
  if (w.sets[k].knowledge == SetKnowledge::Estimated) {
    // Its minimum alone: a longer one than T runs the synchronization again; a shorter one
    // gets the trial at T (plan_dof may have refused T on the estimate alone).
    const Result r = find_minimum(p, k, w);
    return r;
  }
  const double from = std::max(w.longest, lower);
  const double t_from = from - detail::kResolveMargin * std::max(1.0, from);
  const int dof = static_cast<int>(k);
  Result r = detail::step1(p.problems[k], dof, w.sets[k], SetMode::Deferred, w.error);
  if (!is_error(r)) r = detail::resolve_step1(p.problems[k], dof, w.sets[k], t_from, w.error);
  return r;
}

// ---- Step 1 for every DOF --------------------------------------------------------------------

// (problems) => (sets, minimum_durations, the longest minimum). A lazy DOF gets its estimate
// alone, except the one estimated longest, which gets its minimum; every other DOF its minimum
// (not synchronized, or minima only) or its whole set (a synchronized velocity DOF).
Result step1_all(Participation& p, Workspace& w) noexcept {
  const std::size_t n = p.size();
  // The early-arrival allowance of each synchronized DOF (synchronization.hpp). The stretched
  // DOF is not known yet here, so it keeps HUGE_VAL (only the synchronization's own window then
  // bounds its early arrival): as the calculation always did; whether it should get its
  // allowance too is open (a DOF with Synchronization::None may have a target acceleration).
  for (std::size_t k = 0; k < n; ++k) {
    w.sets[k].early = p.synchronized(k) ? detail::early_allowance(p.problems[k]) : HUGE_VAL;
  }
  std::size_t first = n;  // the lazy DOF estimated longest
  for (std::size_t k = 0; k < n; ++k) {
    w.minimum_durations[k] = 0.0;
    w.sets[k].brake_note.known = false;  // the notes are this calculation's
    if (!p.problems[k].enabled) continue;
    if (p.lazy(k)) {
      estimate(p.problems[k], k, w);
      if (first == n || w.sets[k].estimate > w.sets[first].estimate) first = k;
      continue;
    }
    const SetMode mode = p.minima_only || !p.synchronized(k) ? SetMode::MinimumOnly : SetMode::Full;
    const Result r = detail::step1(p.problems[k], static_cast<int>(k), w.sets[k], mode, w.error);
    if (is_error(r)) return r;
    w.minimum_found(k);
  }
  // The order of the trials (Workspace::order). A NaN estimate is left out: the selection
  // round by round never picks one either.
  w.ordered = n <= Workspace::kOrdered;
  w.ordered_count = 0;
  for (std::size_t k = 0; k < n && w.ordered; ++k) {
    if (!p.problems[k].enabled || !p.lazy(k)) continue;
    const double e = w.sets[k].estimate;
    if (std::isnan(e)) continue;
    std::size_t i = w.ordered_count++;
    for (; i > 0 && w.sets[w.order[i - 1]].estimate < e; --i) w.order[i] = w.order[i - 1];
    w.order[i] = static_cast<std::uint8_t>(k);
  }
  if (first < n) {
    const Result r = find_minimum(p, first, w);
    if (is_error(r)) return r;
  }
  if (p.stretch_longest) p.stretched = w.limiting_dof;
  return Result::Working;
}

// What the synchronized duration is at least besides the synchronized DOFs' own minima: the
// minimum duration asked, and every other DOF's minimum.
double lower_bound(const Participation& p, const Workspace& w) noexcept {
  if (p.minima_only) return 0.0;
  double lower = p.options.minimum_duration;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.problems[k].enabled && !p.synchronized(k))
      lower = std::max(lower, w.minimum_durations[k]);
  }
  return lower;
}

// ---- Synchronization ---------------------------------------------------------------------------

// (sets, lower) => T: the smallest duration every synchronized DOF can reach (the longest
// minimum when only minima count), and raised: HUGE_VAL, or the duration to plan when T is an
// isolated duration some DOF has no profile of (synchronized_duration). No such duration, or
// one beyond kMaxDuration: an error naming the DOF whose set ends (a zero limit), or the
// limiting DOF.
Result synchronize(const Participation& p, double lower, const Workspace& w, double& T,
                   double& raised) noexcept {
  raised = HUGE_VAL;
  if (p.minima_only) {
    T = w.longest;
  } else {
    T = detail::synchronized_duration(
        w.sets, [&p](std::size_t k) { return p.synchronized(k); }, lower, p.options, raised);
  }
  if (!(raised <= kMaxDuration)) raised = HUGE_VAL;
  if (!(T < HUGE_VAL)) {
    for (std::size_t k = 0; k < p.size(); ++k) {
      if (p.synchronized(k) &&
          detail::bounded_set(p.problems[k], w.sets[k], static_cast<int>(k), w.error)) {
        return w.error.code;
      }
    }
  }
  if (!(T <= kMaxDuration)) return duration_too_long(T, w.limiting_dof, w.error);
  return Result::Working;
}

// ---- Step 2 for every DOF ------------------------------------------------------------------

// What plan_known is asked for one DOF.
struct PlanRequest {
  double duration{0.0};      // T [s], the calculation's
  double own_duration{0.0};  // t_k [s]: T, or the DOF's own minimum when it is not synchronized
  bool synchronized{false};
  // Step 1's profile of t_k (when t_k is its minimum), or none.
  const detail::MinimumProfile* minimum_profile{nullptr};
  // T is known to lie in the DOF's set (set.contains(T, 0.0) need not be asked).
  bool in_set{false};
};

// Step 2 of an enabled DOF whose set is known. T just past the end of one of the DOF's
// intervals (within the synchronization's tolerance): the DOF arrives at that end, a little
// early (arrive_early). Profiles of exactly T may exist there too, but only within the
// solver's tolerances, and re-planned every cycle their errors would add up; the early arrival
// keeps the DOF on its motion. Sets set.checked when the profile was checked against the
// target as tightly as a trial's (the last check can skip it).
Result plan_known(const DofProblem& d, int k, const PlanRequest& request, DofWork& set,
                  Profile& profile, ErrorInfo& error) noexcept {
  const double T = request.duration;
  const bool synchronized = request.synchronized;
  detail::Step2Request exact{.duration = request.own_duration,
                             .minimum_profile = request.minimum_profile,
                             .explain = synchronized ? nullptr : &error};  // explained if nothing
                                                                           // else works
  Result r = Result::ErrorNumerical;
  if (synchronized && !request.in_set && !set.contains(T, 0.0)) {
    r = detail::arrive_early(d, k, T, set, profile);
  }
  State end;
  bool with_end = false;  // end is the profile's final state
  if (is_error(r)) {
    const detail::Step2Result s = detail::step2(d, k, exact, set, profile);
    r = s.result;
    end = s.end;
    with_end = true;
  }
  if (is_error(r) && synchronized) {
    r = detail::arrive_early(d, k, T, set, profile);
    with_end = false;
    if (is_error(r)) {
      exact.explain = &error;
      const detail::Step2Result s = detail::step2(d, k, exact, set, profile);
      r = s.result;
      end = s.end;
      with_end = true;
    }
  }
  set.checked = !is_error(r) && with_end && detail::reaches_target(d, end);
  return r;
}

// Step 2 of DOF k at T: Result::Working, or the DOF blocked at T (see Step2All), or an error
// explained in w.error.
enum class Planned : unsigned char { Ok, Blocked, Error };

// Whether a lazy DOF's trial profile ends at its target position to the precision of the
// motion itself: kTrialRounding of the distance it has to cover or, where that is smaller,
// of the largest distance from the start its profile passes (a reversal that ends where it
// began), not floored at 1 m, plus the rounding of the positions its end is summed from
// (kTrialPositionRounding of |p0|, |pf|). Floored at 1 m, a DOF 1.9e-10 m from its target at
// rest, tried 2.6% short of its minimum, ended 1.4e-11 m off and passed.
bool trial_reaches_position(const DofProblem& d, const State& end,
                            const Profile& profile) noexcept {
  const double miss = std::abs(end.p - d.target.p);
  const double rounding =
      detail::kTrialPositionRounding * std::max(std::abs(d.current.p), std::abs(d.target.p));
  const double dp = std::abs(d.target.p - d.current.p);
  if (miss <= detail::kTrialRounding * dp + rounding) return true;
  const PositionExtrema e = profile.position_extrema();
  const double reach = std::max(std::abs(e.p_max - d.current.p), std::abs(e.p_min - d.current.p));
  return miss <= detail::kTrialRounding * reach + rounding;
}

// A synchronized DOF whose set is a guess (Estimated or MinimumOnly) is tried at T as it is:
// when it has no profile of T that reaches its target to the precision promised, T is not in
// its set: Blocked.
Planned plan_dof(const Participation& p, std::size_t k, double T, Workspace& w,
                 Result& r) noexcept {
  const DofProblem& d = p.problems[k];
  Profile& profile = w.profiles[k];
  DofWork& set = w.sets[k];
  if (!d.enabled) {
    profile.reset(d.current);
    profile.push(T, 0.0);
    return Planned::Ok;
  }
  const bool synced = p.synchronized(k);
  const double t_k = synced ? T : w.minimum_durations[k];
  const detail::MinimumProfile* found = t_k == set.minimum() ? &set.minimum_profile : nullptr;
  const bool guess =
      set.knowledge == SetKnowledge::Estimated || set.knowledge == SetKnowledge::MinimumOnly;
  if (!p.minima_only && synced && guess) {
    // A duration far below the DOF's estimate is not taken on a trial's word: a DOF within
    // 1e-8 of its target but not at it by the solvers' test (its minimum 34 s) passed the trial
    // at 4e-12 s. Its minimum is found first (learn_more), as for a blocked duration.
    if (set.knowledge == SetKnowledge::Estimated && T < 0.5 * set.estimate) return Planned::Blocked;
    // Without step 1 the trial solves T's own quotient alone, not its neighbours (Step2Request::
    // neighbours): they are deferred, never dropped. A trial that fails makes the DOF Blocked,
    // and learn_more finds its minimum M by step 1: with M above T the synchronization runs
    // again from M (no duration below M is any DOF's to take: M is a lower bound of every
    // synchronized duration); with M at or below T the DOF is tried at T again, MinimumOnly,
    // with the neighbours (or step 1's own profile when T is M). So the duration found and the
    // profile given are those of a trial with the neighbours, except where a neighbour would
    // have passed a DOF whose minimum lies above T (within a rounding of T): the duration is
    // then M. A failing trial (a DOF ranked too low by its estimate) solved three durations
    // where it now solves one.
    const bool estimated = set.knowledge == SetKnowledge::Estimated;
    const detail::Step2Result s = detail::step2(d, static_cast<int>(k),
                                                {.duration = t_k,
                                                 .minimum_profile = found,
                                                 .prepared = w.prepared_of(k),
                                                 .neighbours = !estimated},
                                                set, profile);
    if (is_error(s.result) || !detail::reaches_target(d, s.end)) return Planned::Blocked;
    // A trial that reaches the target only within the solvers' acceptance shows no minimum at
    // or below T: a ramp to a_max = af and a hold there 7.4e-7 s shorter than its exact one
    // (vf - v_ramp) / af ended 1.3e-9 m/s off vf = 9e-8 m/s and passed, 4.5e-3 below the DOF's
    // minimum (prop-21961242-21762); a DOF braked 2.5e-9 (relative) outside v_min, asked for
    // a twin's duration 5.9e-7 s below its minimum of 243.66 s (the twin, scaled by 1/32,
    // had its start taken for inside), ended 9e-10 m off its target with a cruise that much
    // shorter (prop-1700018-1615623). The position is judged against the motion
    // (trial_reaches_position), not against |p0| and |pf| beyond their rounding: a DOF 3e-10 m
    // from its target at -19728 m (not at it by step 1's test, its minimum 3.6e-4 s), tried at
    // another DOF's 1.9e-4 s, moved 4.9e-11 m and ended 2.6e-10 m off, 1.3e-14 of |p|
    // (prop-21961243-7695). Its minimum is found first. So for a DOF whose minimum alone is
    // known (MinimumOnly) asked for a longer T: such a trial does not show that T lies outside
    // its blocked intervals, and its whole set is worked out (learn_more). A DOF 1.4e-9 m from
    // its target with a minimum of 8.1e-4 s and a gap up to 1.7e-3 s, tried at another DOF's
    // 8.8e-4 s, ended 3.1e-10 m off (22% of its motion) and passed (prop-1700028-70814). (At
    // its minimum step 2 plans step 1's own profile of it, as exact as step 1 found it.)
    const bool judged = set.knowledge == SetKnowledge::Estimated ||
                        (set.knowledge == SetKnowledge::MinimumOnly && found == nullptr);
    // The acceleration too (the checks ask af to 1e-10 of max(1 m/s^2, |af|)): an exact copy
    // of the limiting DOF, held at a0 for 1235.5 s and ramped to af over 2.3e-13 s, below its
    // duration's ulp in the solver's units, was tried at that DOF's minimum and ended 2.7e-10
    // m/s^2 off af (prop-1700025-19469); its own minimum's profile is exact.
    if (judged &&
        (std::abs(s.end.v - d.target.v) >
             detail::kTrialRounding *
                 std::max({1.0, std::abs(d.current.v), std::abs(d.target.v)}) ||
         std::abs(s.end.a - d.target.a) >
             detail::kTrialRounding *
                 std::max({1.0, std::abs(d.current.a), std::abs(d.target.a)}) ||
         (d.interface == Interface::Position && !trial_reaches_position(d, s.end, profile)))) {
      return Planned::Blocked;
    }
    set.checked = true;
    return Planned::Ok;
  }
  const PlanRequest request{
      .duration = T, .own_duration = t_k, .synchronized = synced, .minimum_profile = found};
  r = plan_known(d, static_cast<int>(k), request, set, profile, w.error);
  return is_error(r) ? Planned::Error : Planned::Ok;
}

// (T, sets) => profiles, or the first DOF found blocked at T (it needs more of its set:
// learn_more), or an error explained in w.error (blocked is then n). The Estimated DOFs
// first, the longest estimated first (a DOF whose minimum turns out longer ends the round: the
// earlier the less work is lost), then the rest in order.
struct Step2All {
  Result result{Result::Working};
  std::size_t blocked{0};
};

Step2All step2_all(const Participation& p, double T, Workspace& w) noexcept {
  const std::size_t n = p.size();
  auto estimated = [&](std::size_t k) {
    return p.problems[k].enabled && w.sets[k].knowledge == SetKnowledge::Estimated;
  };
  auto failed = [&](std::size_t k, Planned planned, Result r) -> Step2All {
    if (planned == Planned::Blocked) return {Result::ErrorNumerical, k};
    return {r, n};
  };
  // A round that asks the duration of the last again (the blocked DOF's minimum turned out no
  // longer than it) keeps the profiles that round made: plan_dof reads only the DOF's problem,
  // its set and T, and learn_more changed the blocked DOF's set alone, which has no profile.
  if (!(T == w.planned_at)) {
    w.planned = 0;
    w.planned_at = T;
  }
  auto plan = [&](std::size_t k, Result& r) -> Planned {
    if (k < 64 && ((w.planned >> k) & 1u) != 0) return Planned::Ok;
    const Planned planned = plan_dof(p, k, T, w, r);
    if (planned == Planned::Ok && k < 64) w.planned |= std::uint64_t{1} << k;
    return planned;
  };
  // The Estimated DOFs, longest estimated first, ties by index: as ordered once, or selected
  // round by round (more than Workspace::kOrdered DOFs).
  for (std::size_t i = 0; w.ordered && i < w.ordered_count; ++i) {
    const std::size_t k = w.order[i];
    if (!estimated(k)) continue;
    Result r = Result::Working;
    const Planned planned = plan(k, r);
    if (planned != Planned::Ok) return failed(k, planned, r);
  }
  double last = HUGE_VAL;
  std::size_t last_k = n;
  for (; !w.ordered;) {
    std::size_t next = n;
    for (std::size_t k = 0; k < n; ++k) {
      if (!estimated(k)) continue;
      const double e = w.sets[k].estimate;
      const bool after = e < last || (e == last && (last_k == n || k > last_k));
      if (after && (next == n || e > w.sets[next].estimate)) next = k;
    }
    if (next == n) break;
    last = w.sets[next].estimate;
    last_k = next;
    Result r = Result::Working;
    const Planned planned = plan(next, r);
    if (planned != Planned::Ok) return failed(next, planned, r);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (estimated(k)) continue;
    Result r = Result::Working;
    const Planned planned = plan(k, r);
    if (planned != Planned::Ok) return failed(k, planned, r);
  }
  return {Result::Working, n};
}

// ---- The last stages -----------------------------------------------------------------------

// The last line of defence: a trajectory that misses its target is an error, never a silent
// result. Profiles checked more tightly already (set.checked) are not integrated again.
Result last_check(const Participation& p, const Workspace& w) noexcept {
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (!p.problems[k].enabled || w.sets[k].checked) continue;
    const Result r =
        detail::misses_target(p.problems[k], static_cast<int>(k), w.profiles[k], w.error);
    if (is_error(r)) return r;
  }
  return Result::Working;
}

// Phase synchronization, when every enabled DOF asks for it.
void phase(const Participation& p, Workspace& w, double& T) noexcept {
  if (!w.any || p.stretch_longest) return;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p.problems[k].enabled && p.options.of(k) != Synchronization::Phase) return;
  }
  detail::apply_phase_synchronization(p.problems, w.profiles.first(p.size()), w.limiting_dof, T,
                                      p.constrained, w.longest);
}

// calculate() for a single enabled DOF (validated) without a constraint: the pipeline without
// its bookkeeping for several DOFs. Its minimum is the duration, so step 2 plans that, with
// step 1's profile of it.
Result calculate_one(const DofProblem& d, Synchronization synchronization, Profile& profile,
                     double& minimum_duration, DofWork& set, CalculationSummary& summary,
                     ErrorInfo& error) noexcept {
  summary = {};
  minimum_duration = 0.0;
  set.brake_note.known = false;  // the notes are this calculation's
  Result r = detail::step1(d, 0, set, SetMode::MinimumOnly, error);
  if (is_error(r)) return r;
  double T = set.minimum();  // phase synchronization may adjust it
  minimum_duration = T;
  if (T > kMaxDuration) return duration_too_long(T, 0, error);
  const bool synchronized =
      synchronization != Synchronization::None && is_synchronized(synchronization, d);
  const PlanRequest request{.duration = T,
                            .own_duration = T,
                            .synchronized = synchronized,
                            .minimum_profile = &set.minimum_profile,
                            // T is the first interval's lower end: in it unless the interval is
                            // empty (contains() with no tolerance, its first interval's test).
                            .in_set = !set.empty() && T <= set[0].hi};
  r = plan_known(d, 0, request, set, profile, error);
  if (is_error(r)) return r;
  if (!set.checked) {
    r = detail::misses_target(d, 0, profile, error);
    if (is_error(r)) return r;
  }
  if (synchronization == Synchronization::Phase) {
    detail::apply_phase_synchronization(std::span<const DofProblem>(&d, 1),
                                        std::span<Profile>(&profile, 1), 0, T);
  }
  summary.duration = T;
  return Result::Working;
}

// The direct paths: DOFs enabled, without position limits, with the default options.
bool direct_dof(const DofProblem& d, const SynchronizationOptions& options) noexcept {
  return d.enabled && !detail::has_position_limits(d) && options.minimum_duration == 0.0 &&
         options.per_dof.empty() && options.discretization == DurationDiscretization::Continuous;
}

// A single direct DOF (direct_dof): what calculate() gives for it, bit for bit. Validation,
// then calculate_one without the rest of the pipeline's entry (the capacity check, the
// options, the position limits); a velocity DOF (the velocity backup's takeover, every cycle
// of a velocity-controlled DOF) first gets step 1 and step 2 in one pass
// (detail::velocity_direct): normalized once, no set, no second solve of the minimum's
// profile. Whatever that pass does not handle (an error among them) is calculate_one's, from
// the start.
// Inline in both callers (calculate_one_dof, the velocity backup's every cycle, and
// calculate()): one call less, with its saved registers.
[[gnu::always_inline]] inline Result calculate_direct_one(const DofProblem& d,
                                                          Synchronization synchronization,
                                                          Profile& profile,
                                                          double& minimum_duration, DofWork& set,
                                                          CalculationSummary& summary,
                                                          ErrorInfo& error) noexcept {
  // validate(), its common case inline (plain_validity.hpp).
  const Result r = detail::plainly_valid(d) ? Result::Working : validate(d, 0, error);
  if (is_error(r)) return r;
  double T = 0.0;
  if (d.interface != Interface::Velocity || !detail::velocity_direct(d, profile, T)) {
    return calculate_one(d, synchronization, profile, minimum_duration, set, summary, error);
  }
  minimum_duration = T;
  if (synchronization == Synchronization::Phase) {
    detail::apply_phase_synchronization(std::span<const DofProblem>(&d, 1),
                                        std::span<Profile>(&profile, 1), 0, T);
  }
  summary = {};
  summary.duration = T;
  return Result::Working;
}

// The direct path for several velocity DOFs: every one enabled, of the velocity interface,
// without position limits, with the default options and time synchronization (each arrives at
// the common duration) or none (each takes its own minimum); at most kDirectDofs of them (the
// per-DOF notes are on the stack).
constexpr std::size_t kDirectDofs = 16;

bool direct_velocities(std::span<const DofProblem> problems,
                       const SynchronizationOptions& options) noexcept {
  if (problems.size() > kDirectDofs || (options.synchronization != Synchronization::Time &&
                                        options.synchronization != Synchronization::None)) {
    return false;
  }
  // direct_velocity of every DOF, the options tested once rather than per DOF.
  if (options.minimum_duration != 0.0 || !options.per_dof.empty() ||
      options.discretization != DurationDiscretization::Continuous) {
    return false;
  }
  for (const DofProblem& d : problems) {
    if (d.interface != Interface::Velocity || !d.enabled || detail::has_position_limits(d)) {
      return false;
    }
  }
  return true;
}

// What calculate_unlimited gives for such DOFs, bit for bit, without its bookkeeping: each DOF
// normalized once, its set (time synchronization) or its minimum and profile (none) in one
// pass, the synchronization, then each profile. The first thing it does not handle (an error
// among them, a DOF asked to arrive early, no profile) hands the whole calculation to
// calculate_unlimited, from the start. Returns Result::Working, an error of validation, or
// Result::ErrorNumerical with handed_on set.
Result calculate_velocities(std::span<const DofProblem> problems,
                            const SynchronizationOptions& options, std::span<Profile> profiles,
                            std::span<double> minimum_durations,
                            std::span<CalculationScratch> scratch, CalculationSummary& summary,
                            ErrorInfo& error, bool& handed_on) noexcept {
  const std::size_t n = problems.size();
  handed_on = true;
  for (std::size_t k = 0; k < n; ++k) {
    const Result r = detail::plainly_valid(problems[k])
                         ? Result::Working
                         : validate(problems[k], static_cast<int>(k), error);
    if (is_error(r)) {
      handed_on = false;
      return r;
    }
  }
  double longest = 0.0;
  std::size_t limiting = 0;
  auto minimum_found = [&](std::size_t k, double t) {
    minimum_durations[k] = t;
    if (k == 0 || t > longest) {
      longest = t;
      limiting = k;
    }
  };
  double T = 0.0;
  if (options.synchronization == Synchronization::None) {
    for (std::size_t k = 0; k < n; ++k) {
      double t = 0.0;
      if (!detail::velocity_direct(problems[k], profiles[k], t)) return Result::ErrorNumerical;
      minimum_found(k, t);
    }
    T = longest;
  } else {
    // The DOFs' notes, not initialized: velocity_direct_set writes every field that is read
    // after it (the case, the units, the brake's count, end and used segments), and the
    // VelocityDirect's default initializers for all kDirectDofs of them were ~110 stores every
    // calculation. Bytes, in which the (implicit-lifetime) array begins its life.
    alignas(
        detail::VelocityDirect) unsigned char notes[sizeof(detail::VelocityDirect[kDirectDofs])];
    detail::VelocityDirect* v = std::launder(reinterpret_cast<detail::VelocityDirect*>(notes));
    const Sets sets{scratch.first(n)};
    bool unbounded = true;   // every set is one interval [minimum, inf)
    bool open[kDirectDofs];  // DOF k's set is [minimum, inf), not written into sets[k]
    for (std::size_t k = 0; k < n; ++k) {
      double minimum = 0.0;
      if (!detail::velocity_direct_set(problems[k], sets[k], v[k], minimum, open[k])) {
        return Result::ErrorNumerical;
      }
      minimum_found(k, minimum);
      unbounded = unbounded && (open[k] || (sets[k].size() == 1 && sets[k][0].hi == HUGE_VAL));
    }
    if (unbounded) {
      // What synchronized_duration gives then (continuous, no lower bound): the longest
      // minimum, taken as its first loop takes it; every set contains it, has begun there,
      // and none is an isolated duration.
      T = 0.0;
      for (std::size_t k = 0; k < n; ++k) T = std::max(T, minimum_durations[k]);
    } else {
      for (std::size_t k = 0; k < n; ++k) {
        if (open[k]) {
          sets[k].clear();
          sets[k].add(minimum_durations[k], HUGE_VAL);
        }
        sets[k].early = detail::early_allowance(problems[k]);
      }
      double raised = HUGE_VAL;
      T = detail::synchronized_duration(
          sets, [](std::size_t) { return true; }, 0.0, options, raised);
      // An isolated duration planned first, raised when a DOF has no profile of it: the
      // general path's.
      if (raised < HUGE_VAL) return Result::ErrorNumerical;
    }
    if (!(T <= kMaxDuration)) return Result::ErrorNumerical;
    for (std::size_t k = 0; k < n; ++k) {
      // T must lie in each set (an unbounded one holds it: T is no shorter than its minimum);
      // a DOF it does not (its early arrival) is the general path's.
      if ((!unbounded && !sets[k].contains(T, 0.0)) ||
          !detail::velocity_direct_profile(problems[k], v[k], T, profiles[k])) {
        return Result::ErrorNumerical;
      }
    }
  }
  summary = {};
  summary.duration = T;
  summary.limiting_dof = limiting;
  handed_on = false;
  return Result::Working;
}

}  // namespace

CalculationScratch::CalculationScratch() noexcept { ::new (static_cast<void*>(bytes_)) DofWork(); }

double minimum_duration(const DofProblem& problem) noexcept {
  ErrorInfo error;
  if (!problem.enabled) return 0.0;
  if (is_error(validate(problem, 0, error))) return std::numeric_limits<double>::quiet_NaN();
  DofWork set;
  if (is_error(detail::step1(problem, 0, set, SetMode::MinimumOnly, error))) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return set.minimum();
}

Result feasible_durations(const DofProblem& problem, FeasibleDurations& out,
                          ErrorInfo& error) noexcept {
  out.clear();
  const Result r = validate(problem, 0, error);
  if (is_error(r)) return r;
  DofWork set;
  const Result s = detail::step1(problem, 0, set, SetMode::Full, error);
  if (!is_error(s)) out = set;  // the set alone
  return s;
}

Result calculate(std::span<const DofProblem> problems, Synchronization synchronization,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept {
  SynchronizationOptions options;
  options.synchronization = synchronization;
  return calculate(problems, options, profiles, minimum_durations, scratch, summary, error);
}

Result detail::calculate_unlimited(std::span<const DofProblem> problems,
                                   const SynchronizationOptions& options,
                                   std::span<Profile> profiles, std::span<double> minimum_durations,
                                   std::span<CalculationScratch> scratch,
                                   CalculationSummary& summary, ErrorInfo& error) noexcept {
  const std::size_t n = problems.size();
  if (profiles.size() < n || minimum_durations.size() < n || scratch.size() < n) {
    set_error(error, Result::ErrorCapacity, -1, static_cast<double>(n), "%zu DOFs but room for %zu",
              n, profiles.size());
    return Result::ErrorCapacity;
  }
  for (std::size_t k = 0; k < n; ++k) {
    // Disabled DOFs are validated too: their targets must be reachable when enabled later.
    const Result r = validate(problems[k], static_cast<int>(k), error);
    if (is_error(r)) return r;
  }
  // The default options (the common case) need no check.
  const bool defaults = options.minimum_duration == 0.0 && options.per_dof.empty() &&
                        options.discretization == DurationDiscretization::Continuous;
  if (!defaults) {
    const Result r = validate(options, n, error);
    if (is_error(r)) return r;
  }
  const bool constrained = !defaults && options.constrained();
  if (n == 1 && problems[0].enabled && !constrained) {
    return calculate_one(problems[0], options.of(0), profiles[0], minimum_durations[0],
                         detail::work(scratch[0]), summary, error);
  }
  summary = {};
  Participation p = participation(problems, options, constrained);
  Workspace w{profiles, minimum_durations, Sets{scratch.first(n)}, error};
  // Bytes, in which the PreparedDofs begin their lives as the estimates write them (their
  // default initializers for all kPrepared would be stores for nothing).
  alignas(detail::PreparedDof) unsigned char
      prepared[sizeof(detail::PreparedDof[Workspace::kPrepared])];
  w.prepared = std::launder(reinterpret_cast<detail::PreparedDof*>(prepared));
  Result r = step1_all(p, w);
  if (is_error(r)) return r;
  const double lower = lower_bound(p, w);
  // Each round either plans every DOF, fails, or learns one more DOF's minimum or completes
  // one more DOF's set: at most 2 n + 1 rounds.
  double T = 0.0;
  for (;;) {
    double raised = HUGE_VAL;
    r = synchronize(p, lower, w, T, raised);
    if (is_error(r)) return r;
    Step2All planned = step2_all(p, T, w);
    if (is_error(planned.result) && raised < HUGE_VAL) {
      // Some DOF has no profile of the isolated duration T: the latest interval start within
      // the window, which every set holds from its start on. The error T left is not this
      // calculation's unless the raised duration fails too.
      const ErrorInfo before = w.error;
      T = raised;
      planned = step2_all(p, T, w);
      if (!is_error(planned.result)) w.error = before;
    }
    if (!is_error(planned.result)) break;
    if (planned.blocked == n) return planned.result;
    r = learn_more(p, planned.blocked, lower, w);
    if (is_error(r)) return r;
  }
  r = last_check(p, w);
  if (is_error(r)) return r;
  phase(p, w, T);
  summary.duration = T;
  summary.limiting_dof = w.limiting_dof;
  return Result::Working;
}

Result calculate(std::span<const DofProblem> problems, const SynchronizationOptions& options,
                 std::span<Profile> profiles, std::span<double> minimum_durations,
                 std::span<CalculationScratch> scratch, CalculationSummary& summary,
                 ErrorInfo& error) noexcept {
  if (problems.size() == 1 && !profiles.empty() && !minimum_durations.empty() && !scratch.empty() &&
      direct_dof(problems[0], options)) {
    return calculate_direct_one(problems[0], options.synchronization, profiles[0],
                                minimum_durations[0], detail::work(scratch[0]), summary, error);
  }
  const std::size_t n = problems.size();
  if (n > 1 && profiles.size() >= n && minimum_durations.size() >= n && scratch.size() >= n &&
      direct_velocities(problems, options)) {
    bool handed_on = false;
    const Result r = calculate_velocities(problems, options, profiles, minimum_durations, scratch,
                                          summary, error, handed_on);
    if (!handed_on) return r;
  }
  const Result r = detail::calculate_unlimited(problems, options, profiles, minimum_durations,
                                               scratch, summary, error);
  if (is_error(r)) return r;
  for (const DofProblem& d : problems) {
    if (detail::has_position_limits(d)) {
      return detail::enforce_position_limits(problems, options, profiles, minimum_durations,
                                             scratch, summary, error);
    }
  }
  return r;
}

Result calculate_one_dof(const DofProblem& problem, const SynchronizationOptions& options,
                         Profile& profile, double& minimum_duration, CalculationScratch& scratch,
                         CalculationSummary& summary, ErrorInfo& error) noexcept {
  if (direct_dof(problem, options)) {
    return calculate_direct_one(problem, options.synchronization, profile, minimum_duration,
                                detail::work(scratch), summary, error);
  }
  return calculate(std::span<const DofProblem>(&problem, 1), options,
                   std::span<Profile>(&profile, 1), std::span<double>(&minimum_duration, 1),
                   std::span<CalculationScratch>(&scratch, 1), summary, error);
}

Result detail::profile_of_duration(const DofProblem& d, int k, double T, Profile& profile,
                                   DofWork& scratch) noexcept {
  ErrorInfo error;
  scratch.brake_note.known = false;
  if (is_error(step1(d, k, scratch, SetMode::Full, error))) return Result::ErrorNumerical;
  bool member = scratch.contains(T, detail::kSetMembership);
  for (std::size_t i = 0; i < scratch.size() && !member; ++i) {
    member =
        scratch[i].hi < T && T - scratch[i].hi <= detail::kSynchronizationWindow * std::max(1.0, T);
  }
  if (!member) return Result::ErrorNumerical;
  const double t_k = std::max(T, scratch.minimum());
  const PlanRequest request{.duration = t_k, .own_duration = t_k, .synchronized = true};
  const Result r = plan_known(d, k, request, scratch, profile, error);
  if (is_error(r)) return r;
  if (!scratch.checked && is_error(detail::misses_target(d, k, profile, error))) {
    return Result::ErrorNumerical;
  }
  return Result::Working;
}

}  // namespace steady::otg
