#pragma once
// Internal: the velocity-based OTG for one DOF (the paper's Types III-V). Reaches (vf, af)
// from (v0, a0) with a in [a_lo, a_hi] and |jerk| <= j = kJ; the position is free.
//
// Extremal profiles at a fixed duration T (final acceleration af):
//   upper: +j, plateau, -j   (PosTri / PosTrap): the largest final velocity;
//   lower: -j, plateau, +j   (NegTri / NegTrap): the smallest.
// An acceleration outside the bounds is first ramped back (PosLin / NegLin, brake.hpp).

#include <cmath>

#include "dof_work.hpp"
#include "one_dof.hpp"
#include "segments.hpp"

namespace steady::otg::detail {

struct VelocityCase {
  double v0, a0, vf, af;
  double a_hi, a_lo;      // the jerk bound is kJ (one_dof.hpp)
  double v_floor{1e-12};  // one SI unit of velocity in these units
  double a_floor{1e-12};  // and of acceleration
};

/// Extremal profile of duration T; false when T < |af - a0| / j.
bool velocity_extremal(const VelocityCase& c, double T, bool upper, Segments& out) noexcept;

/// Feasible durations: the minimum and the blocked intervals, as much of them as mode asks
/// (one_dof.hpp; Deferred is Full here: the membership tests are cheap). Unless a0 and af are
/// both non-zero on the same side, the set is [minimum, inf) whatever mode asks. MinimumOnly
/// keeps the minimum's profile (velocity_minimum_main; for_duration false: it is the profile
/// of the set's minimum, whichever solver duration step 2 derives from that in seconds).
bool velocity_feasible(const VelocityCase& c, DofWork& out, SetMode mode = SetMode::Full) noexcept;

/// A profile of exactly duration T (T feasible). out has room for 16 segments.
int velocity_profile(const VelocityCase& c, double T, Segment* out) noexcept;

}  // namespace steady::otg::detail

namespace steady::otg::detail {

/// The time-optimal change (v0, a0) -> (vf, af) (its minimum duration); false if none.
bool velocity_fastest(const VelocityCase& c, Segments& out) noexcept;

/// Its duration alone (HUGE_VAL if none); upper: whether it is the upper extremal.
double velocity_fastest_duration(const VelocityCase& c, bool* upper = nullptr) noexcept;

/// When no duration after the minimum can be blocked (a0 and af not both non-zero on the same
/// side), the minimum of velocity_feasible (T; HUGE_VAL: no set) and the profile of it
/// (empty for T = 0), without building the set; false otherwise.
bool velocity_fastest_unblocked(const VelocityCase& c, double& T, Segments& out) noexcept;

/// The minimum of velocity_feasible's set (its smallest boundary candidate, bit for bit) and,
/// where it is in closed form, the fastest profile: a ramp at jerk `jerk` (kJ or -kJ) for t1, a
/// hold of `hold`, the ramp back at -jerk for t3. closed: found so (the target is clear of the
/// plain ramp from a0 to af by kClearOfRamp, and one family alone can give the minimum; or the
/// start is at the target, T = 0). Otherwise every candidate is computed and the minimum's
/// profile is velocity_profile(c, T). own_arc: the start's own arc or hold (steps.cpp, own_arc)
/// may reach the target in about that time; false where it cannot (a target clear of the ramp
/// whose minimum is no plateau entered or left within kHoldNearBound of the bound).
struct VelocityMinimum {
  double T{HUGE_VAL};  // HUGE_VAL: no set
  double t1{0.0}, hold{0.0}, t3{0.0}, jerk{0.0};
  bool closed{false};
  bool own_arc{true};
};

VelocityMinimum velocity_minimum(const VelocityCase& c) noexcept;

/// The start's own arc or hold (steps.cpp, own_arc) cannot reach the target in about the
/// minimum: the target is clear of the end of the plain ramp from a0 to af (kClearOfRamp, as
/// velocity_minimum decides it), and a0 and af are further than kHoldNearBound from the bounds.
bool no_own_arc(const VelocityCase& c) noexcept;

/// Every boundary candidate of velocity_feasible's set (unsorted, at most 8 into cand; none:
/// no set), as velocity_minimum computes them where it is not in closed form: their smallest is
/// its T (tests/otg/test_velocity_solver.cpp holds it to that bit for bit).
int velocity_boundaries(const VelocityCase& c, double* cand) noexcept;

/// The minimum's profile (m.closed; out has room for 3 segments): its count.
int velocity_minimum_profile(const VelocityMinimum& m, Segment* out) noexcept;

/// The profile of the minimum m of c (m.T finite), as every step 2 of a velocity DOF makes it
/// when asked for exactly its minimum [s] (step 1 keeps it): the closed form when m has it, else
/// velocity_profile of m.T (out: room for 16 segments). Its count, or -1.
int velocity_minimum_main(const VelocityCase& c, const VelocityMinimum& m, Segment* out) noexcept;

}  // namespace steady::otg::detail
