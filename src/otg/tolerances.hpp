#pragma once
// Internal: every tolerance of the generator, named for its role, once. Each is relative to the
// magnitudes it is compared with, floored at one SI unit unless its comment says otherwise (in
// the solvers' normalized units that floor is PositionCase::p_floor and its siblings). A value
// written twice under two names has two roles that happen to agree today; changing one must
// not change the other.

namespace steady::otg::detail {

// ---- What the generator promises, and the checks of it ------------------------------------

/// The final position and velocity reach the target to this (relative, floored at 1 SI unit):
/// the precision the README promises; reaches_target checks every profile against it.
inline constexpr double kPromisedPrecision = 1e-8;
/// The final acceleration reaches the target's to this: tighter than position and velocity,
/// since an error in a is integrated into both after the plan ends.
inline constexpr double kPromisedAccelerationPrecision = 1e-9;
/// The last line of defence (misses_target): far outside the solvers' own precision, so only a
/// solver defect trips it, and it then fails loudly instead of returning a wrong motion.
inline constexpr double kLastCheck = 1e-6;
/// How far an early arrival (a DOF that ends its interval before the synchronized duration and
/// holds the target's acceleration) may drift the final state: a tenth of the promise.
inline constexpr double kEarlyArrivalPrecision = 1e-9;
/// A lazy DOF's trial at another DOF's duration (calculator.cpp, plan_dof) shows its minimum
/// no longer (or, its minimum known, that the duration is not blocked for it) only when its
/// final velocity (acceleration) is within this of max(1 m/s, |v0|, |vf|) (max(1 m/s^2, |a0|,
/// |af|)) and its final position within this
/// of the motion, not floored: the larger of |pf - p0| and the farthest the profile goes from
/// p0. Far above the rounding of an exact profile, below the solvers' acceptance of 1e-9 of
/// 1 SI unit, by which durations short of the minimum, or inside a blocked interval, pass ...
inline constexpr double kTrialRounding = 1e-10;
/// ... the position plus this of max(|p0|, |pf|): the rounding of the positions its end is
/// summed from, a few ulps (4, as at_target takes dp = pf - p0 to be known; 16 let a trial
/// inside a blocked interval 9.3e-10 m off at 373,260 m pass: prop-1700040-141228).
inline constexpr double kTrialPositionRounding = 4.0 * 2.220446049250313e-16;

// ---- Synchronization ------------------------------------------------------------------------

/// Whether a duration lies in a DOF's feasible set, as the synchronization judges it (relative,
/// floored at 1 s): a set can shrink to a single duration (a target exactly on the current
/// constant-jerk arc, as at the end of every plan re-planned), found only to the precision of a
/// double root, and DOFs that arrive together must still be recognised as such.
inline constexpr double kSynchronizationTolerance = 1e-7;
/// How far past the end of a DOF's feasible interval the DOF may be asked to arrive (relative,
/// floored at 1 s): synchronized_duration raises a duration by up to twice its membership
/// tolerance (to the latest interval start within it), so a DOF must accept that much.
inline constexpr double kSynchronizationWindow = 2.0 * kSynchronizationTolerance;
static_assert(kSynchronizationWindow == 2e-7);
/// Discrete durations: a multiple of the cycle time counts from this below an interval's start
/// (relative, floored at 1 s): the multiple's own rounding, far below the solvers' precision.
inline constexpr double kMultipleStartTolerance = 1e-11;
/// A quotient t / cycle within this above an integer counts as that integer: t carries the
/// solvers' rounding (far below it), and a cycle longer for it would be no better.
inline constexpr double kCycleQuotientRounding = 1e-12;
/// Whether a duration lies in a DOF's feasible set, asked from outside the calculation
/// (profile_of_duration): the intervals' boundaries are roots found to about this.
inline constexpr double kSetMembership = 1e-9;
/// A feasible set's gaps before the longest minimum less this (relative, floored at 1 s) need
/// no test: no synchronized duration is shorter (it is far above the membership tolerance).
inline constexpr double kResolveMargin = 1e-6;

// ---- Input validation (problem.cpp) ---------------------------------------------------------

/// The supported magnitudes of a non-zero limit [SI]: the range users of the reference ask for.
inline constexpr double kSmallestLimit = 1e-12;
inline constexpr double kLargestLimit = 1e12;
/// The supported magnitude of a state's components [SI].
inline constexpr double kLargestState = 1e15;
/// A target is reachable with a velocity this far beyond the band (relative to vf): the
/// rounding of vf +- af^2 / 2j, which a target sampled off a plan carries.
inline constexpr double kTargetArrivalRounding = 1e-12;
/// A position fed back from a trajectory that touches a position limit may be this far beyond
/// it (relative, floored at 1 m): that trajectory's own rounding.
inline constexpr double kPositionLimitRounding = 1e-9;

// ---- The brake and the solvers' box (brake.cpp, steps.cpp) --------------------------------

/// The brake hands on a state inside the limits up to this of their scales (normalized units,
/// where the acceleration bounds are of order 1; the velocity band's edges, plus the rounding
/// below); the solvers' box is widened by as much.
inline constexpr double kBrakeInside = 1e-12;
/// ... plus this of the terms v + a |a| / 2j is summed from (|v| and a^2 / 2j, and those of the
/// states the brake integrated it from): their rounding, a few ulps (16).
inline constexpr double kBrakeRounding = 16.0 * 2.220446049250313e-16;
/// The solvers' box is widened by this of vf for the velocity a target is arrived at from:
/// ten times the validation's kTargetArrivalRounding, which that velocity's rounding adds to.
inline constexpr double kTargetArrivalWidening = 1e-11;
/// The brake's root of "inside the limits" is looked at these few roundings later, in turn,
/// when it is not inside at the root itself (the root carries its terms' rounding).
inline constexpr double kBrakeRootNudges[3] = {1e-15, 1e-14, 1e-13};
/// Margins of the brake-skipping test (steps.cpp, near_enough and brake_may_be_skipped):
/// far above the limits' tolerance and the rounding of v + a |a| / 2j.
inline constexpr double kBrakeSkipMargin = 1e-6;

// ---- Judging a profile of the position interface (extremal_profiles.hpp) ------------------

/// A velocity bound is kept to this of itself (and an acceleration bound, in normalized units,
/// absolutely); a start outside the band adds this of how far outside.
inline constexpr double kLimitTolerance = 1e-11;
/// The rounding of the terms a velocity is summed from (bounds, a t, j t^2 / 2): a few ulps.
inline constexpr double kSumRounding = 1e-14;
/// How far an extremal profile's segments, after clamping, may last beyond the duration asked
/// for (relative, floored at 1 us): the rounding of its closed-form durations.
inline constexpr double kExtremalDurationRounding = 1e-14;
/// A profile's durations are accepted this far below zero (relative to the duration, floored
/// at 1 us): a double root is found to about the square root of the rounding.
inline constexpr double kDurationTolerance = 1e-8;
/// The final velocity of an extremal profile matches vf to this (of the velocities passed).
inline constexpr double kFinalVelocityTolerance = 1e-9;
/// The final acceleration of an extremal profile matches af to this multiple of the
/// acceleration tolerance: the end of a constant-jerk arc carries its duration's rounding.
inline constexpr double kFinalAccelerationFactor = 1e2;
/// The plateau families' root (acc0, acc1: a plateau, then the arcs to af) is known to this
/// many ulps of its discriminant's terms; an arc that root leaves a rounding below zero is
/// zero, and the plateau's ramp meets its end exactly.
inline constexpr double kPlateauRootUlps = 8.0;
/// The precision step 2 reaches dp to (of the positions passed): a candidate within it is exact.
inline constexpr double kStepPrecision = 1e-10;
/// A family's root is accepted within this multiple of kStepPrecision: a target on a single
/// arc of the motion is a double root, found only to about the square root of the rounding.
inline constexpr double kRootFactor = 10.0;
/// The cruise family's root is accepted up to this of the scales when the cruise multiplies
/// its velocity's rounding beyond kStepPrecision: ten times inside the promised precision.
inline constexpr double kCruiseRootCap = 1e-9;
/// The rounding of a velocity the ramps end at, in ulps of the largest velocity they pass.
inline constexpr double kCruiseRoundingUlps = 64.0;
/// One ulp of 1 (DBL_EPSILON).
inline constexpr double kUlp = 2.220446049250313e-16;
/// A unique velocity change reaches p and v within this: inside the promised precision, so a
/// start a rounding off its arc is kept as it is, not amplified.
inline constexpr double kUniqueChangeTolerance = 5e-9;
/// A unique velocity change, integrated plainly, is looked at further only if it ends within
/// this: twice what kUniqueChangeTolerance accepts, room for the rounding of both.
inline constexpr double kUniqueChangeScreen = 1e-8;

// ---- Step 1's root search (position_step1.cpp) ---------------------------------------------

/// A family's parameter range and the velocity bound it is cut at are widened by this (and a
/// cruise is ruled out only this far below its bound), so that a root on an edge, where two
/// families meet (common with round-number inputs), falls in both rather than in neither.
inline constexpr double kRangeWidening = 1e-9;
/// The margins by which step 1 narrows its search (velocity and plateau cuts, durations outside
/// [t_from, t_to], a profile's durations below zero, which direction holds the minimum): far
/// more than any rounding, the rest is left to the exact evaluation.
inline constexpr double kSearchMargin = 1e-6;
/// A root is polished until the position is this fraction of kStepPrecision off: far below
/// the acceptance, so that a polished root stops there.
inline constexpr double kPolishTarget = 1e-3;
/// The root polish's secant (position_step1.cpp, polish_root) takes its first step this far
/// from T (relative, floored at 1 us): well above T's rounding (1e-16), so that the first
/// difference quotient is not rounding noise.
inline constexpr double kSecantStep = 1e-12;
/// The last-resort bisection starts this far (relative, floored at 1 us) above t_from and stops
/// at a bracket of a few ulps.
inline constexpr double kBisectionStart = 1e-9;
inline constexpr double kBisectionEnd = 4e-16;
/// A lower bound of the cruise family's duration lowers its radicands by this (relative): it
/// must never exceed the exact bound.
inline constexpr double kPeakBoundRounding = 1e-15;
/// Candidate boundary durations closer than this (relative, floored at 1) are one.
inline constexpr double kSameCandidate = 1e-13;

// ---- Step 2 (position_step2.cpp) -------------------------------------------------------------

/// The cruise velocity's bracket is widened from at least this of one SI unit of velocity.
inline constexpr double kCruiseBracketFloor = 1e-6;
/// The cruise velocity's regula falsi stops at a bracket this narrow (relative): a few ulps.
inline constexpr double kCruiseVelocityResolution = 1e-15;
/// ... or at a cruise velocity whose end is within this many ulps of the roundings of its own
/// evaluation (cruise_profile): no velocity ends closer by more than that.
inline constexpr double kCruiseSettledUlps = 2.0;
/// Extremals further apart than this (of |dp|, floored at 1 m) are not blended: a blend keeps
/// only about 1e-16 of their spread; a cruise at the right velocity is solved for instead.
inline constexpr double kBlendSpread = 1e4;

/// A blend that holds an acceleration level below kZeroAcceleration (which the solvers and the
/// output hold as a cruise at a = 0) and misses dp by more than this (of the scales) when held
/// so is replaced by the cruise profile: a tenth of the promised precision.
inline constexpr double kSubResidueLevelMiss = 1e-9;

// ---- The lower-order and zero-limit plans (second_order.cpp, first_order.cpp, zero_limits.cpp)

/// Second order: a distance equal to dp, to a few ulps of the largest area term.
inline constexpr double kAreaRounding = 1e-13;
/// Second order: two duration sets that meet to this (relative, floored at 1) overlap.
inline constexpr double kDurationsMeet = 1e-12;
/// Lower orders: a duration this much (relative) short of the minimum is still planned, the
/// velocity clamped (the synchronization's membership tolerance is far larger); and a
/// velocity reached to this.
inline constexpr double kLowerOrderShort = 1e-9;
/// Zero limits: two velocities (or accelerations) that are the same.
inline constexpr double kZeroLimitsSame = 1e-12;
/// Zero limits: the position the held motion passes against the target's (far inside the
/// promised precision).
inline constexpr double kZeroLimitsPosition = 1e-10;

// ---- The velocity interface's solver (velocity_solver.cpp, normalized units: j = 1) ------

/// A velocity within this of the scale (v0, vf and T, floored at one SI unit) is the target's
/// (at_target, a hold that keeps the start at its target: "already there, within rounding"),
/// and vf lies between the extremals' final velocities to this (feasible_at).
inline constexpr double kVelocityReached = 1e-12;
/// ... and an acceleration within this of its magnitude (floored at one SI unit): a start
/// further off takes its own arc to af.
inline constexpr double kVelocityAccelerationReached = 1e-11;
/// A duration this far below zero (relative, floored at 1) is rounding: an extremal's segment,
/// T short of the plain ramp from a0 to af, a hold time (the level's slope) of zero.
inline constexpr double kVelocityDurationRounding = 1e-12;
/// A peak acceleration this far (absolute) outside [max(a0, af), a_top] is kept: the rounding
/// of the square root it comes from.
inline constexpr double kPeakRounding = 1e-12;
/// A peak at max(a0, af) found by a rounded square root, which the target's gap to the plain
/// ramp's end puts below it, is a root only where that ramp ends at vf to this of the terms
/// its velocity is summed from (|v0|, |vf|, the ramp's change): their rounding, a few ulps.
inline constexpr double kRampRounding = 16.0 * 2.220446049250313e-16;
/// A touching start (the velocity reaches vf as the acceleration reaches zero) gives
/// x = a0^2 / 2 + af^2 / 2 + j dv = 0 up to this of its terms: their rounding.
inline constexpr double kTouchRounding = 1e-13;
/// A target velocity this far (relative to 1 + one SI unit + |v0| + |vf|) from the end of the
/// plain ramp from a0 to af is clear of it: only one family can give the minimum, and the
/// start's own arc cannot reach the target (velocity_minimum). Far above the roundings of the
/// candidates' durations (1e-16 of them), which next to the ramp tie between the families to
/// second order in this gap (a gap of 1e-9 left them 5e-19 apart).
inline constexpr double kClearOfRamp = 1e-6;
/// x = a0^2 / 2 + af^2 / 2 + j dv this far below a_top^2 has no plateau at a_top: there
/// |dv| < 2 (|a0|, |af| <= 1 + 1e-12), and x and the plateau's numerator dv - (2 a_top^2 - a0^2
/// - af^2) / 2 are each a few ulps of 2 off (1e-15); with |dv| larger, x and the numerator are
/// about dv and far from zero (velocity_minimum).
inline constexpr double kPlateauOutOfReach = 1e-13;
/// A minimum with a plateau whose first or last ramp is shorter than this (normalized) may be
/// the start's own hold (steps.cpp, own_arc: a hold of a0 then the ramp to af, or the ramp then
/// a hold of af), found more precisely in SI: the hold at a level delta off the bound is slower
/// by about delta^2 / 2 a_top T, which stays within the solver's rounding (16 ulps) only for
/// delta below 2e-7 (ramps of at most 2 each, so T <= 4 where the plateau is short, and
/// delta T_h / a_top where it is long).
inline constexpr double kHoldNearBound = 1e-5;

// ---- Position limits (position_limits.cpp) ----------------------------------------------------

/// The exact range check (stays_inside, position_tolerance) lets a profile pass a position
/// limit by this of the positions it runs through: ten times inside what the checker allows
/// (final_pv_tol, 1e-8 of the largest magnitude), as the LP check (poslim_lp_check.py) reads it.
inline constexpr double kPositionLimitTolerance = 1e-9;
/// A limit more than this many times the ends' magnitude does not widen that tolerance: a far
/// limit (1e300 for "none") once made every motion inside.
inline constexpr double kFarLimitFactor = 1e3;
/// A candidate of the search, and each piece of a chain (planned from where the one before
/// really ends), is accepted only when it ends at its goal to this of the scales: the pieces'
/// own precision; it took the oracle's worst final error from 1.2e-8 to 1.5e-9.
inline constexpr double kLimitedArrival = 2e-9;
/// A candidate keeps the velocity (and a brake's start the acceleration) bounds to this of
/// themselves, floored at 1 SI unit: the checker's limit tolerance (limit_tol).
inline constexpr double kLimitedVelocityTolerance = 1e-9;
/// A chain rebuilt to a duration T must last T to this (relative, floored at 1 s): the
/// checker's tolerance of the DOFs' end times (sync_tol).
inline constexpr double kChainDuration = 1e-9;
/// Durations within this of each other (relative, floored at 1 s) are one: a DOF already of
/// the common duration is left as it is, and only an interval start beyond it is a next
/// duration; the rounding of a sum of segment durations is far below.
inline constexpr double kSameLimitedDuration = 1e-12;
/// The golden-section search over a turn's acceleration stops at a bracket this narrow
/// (relative, floored at 1 SI unit), when its 36 steps have not ended it first.
inline constexpr double kGoldenResolution = 1e-12;
/// A start whose first turn is forced (a^2 > 2 j |v|, v and a of opposite signs) is counted
/// so already this (relative) short of it: the decision's proof does not cover such starts,
/// so a doubt goes against claiming a proof.
inline constexpr double kForcedTurnMargin = 1e-9;
/// A turn of the shortest motion this many position tolerances from a limit is a turn at it:
/// the motion of another duration is rebuilt through the limit itself (chain_of_duration).
inline constexpr double kTurnAtLimitFactor = 1e3;
/// Two consecutive turns at the same limit whose accelerations differ by less than this
/// (absolute, SI) are recorded once: a chain through both is a chain through one.
inline constexpr double kSameTurnAcceleration = 1e-9;
/// A velocity DOF turned into a stop at a limit gets at least this of its acceleration bound
/// (per second) as velocity bound: with a bound of zero the solver refuses the stop.
inline constexpr double kStopSpeedFloor = 1e-6;
/// A duration with no motion inside is followed by one this much longer per round (relative,
/// of T floored at kRetryStepFloor s): 0.1% of T more each time, 40 rounds reach about 1.8 T.
inline constexpr double kRetryStep = 1e-3;
inline constexpr double kRetryStepFloor = 1e-3;
/// The envelope's extremum may lie this far (relative) beyond the end of its ramp: the root's
/// rounding.
inline constexpr double kEnvelopeRampRounding = 1e-12;
/// The envelope's first crossing of a limit is bisected to a bracket this narrow (relative,
/// floored at 1 s): a few ulps.
inline constexpr double kCrossingResolution = 1e-15;
/// The infeasibility proof counts the goal outside the envelopes only this far (of the
/// magnitudes, floored at 1 SI unit) beyond their sampling margin: the envelopes' rounding; the
/// proof errs towards "not proven", which leaves the decision to the search.
inline constexpr double kEnvelopeMargin = 1e-9;

// ---- Polynomial roots (polynomial.cpp) -----------------------------------------------------

/// A bracketed root's iteration stops when its error estimate is below this of |x|: below one
/// ulp, so only the step or bracket tests below end it in practice.
inline constexpr double kRootResidual = 1e-17;
/// ... or when its step, or its bracket, is below this of |x|: a few ulps.
inline constexpr double kRootStep = 1e-15;
/// Roots this close (relative, floored at 1) are one.
inline constexpr double kSameRoot = 1e-14;
/// Descartes' rule is trusted only where each shifted coefficient exceeds this of its terms.
inline constexpr double kDescartesMargin = 1e-13;
/// The curvature's sign is trusted only beyond this of its terms.
inline constexpr double kCurvatureMargin = 1e-10;
/// A value within this of the polynomial's magnitude counts as touching zero: a double root
/// (also a quadratic's discriminant pushed below zero by rounding).
inline constexpr double kTouchesZero = 1e-12;

// ---- Queries (queries.cpp) --------------------------------------------------------------------

/// A position is reached when within this of it (relative, floored at 1 m): its rounding.
inline constexpr double kPositionReached = 1e-12;

// ---- Segments (segments.hpp) -------------------------------------------------------------------

/// A zero-jerk segment entered with |a| below this (normalized units) holds a = 0 exactly.
inline constexpr double kZeroAcceleration = 1e-13;

// ---- The exactness corrections of a finished profile (exactness.cpp) -------------------------

/// A zero-jerk segment entered with |a| below this of the acceleration scale is a cruise whose
/// residue is removed (make_cruises_exact).
inline constexpr double kCruiseResidue = 1e-13;
/// The head segment that removes a cruise's residue moves the end by at most this [m].
inline constexpr double kCruiseHeadShift = 2e-12;
/// A correction is a rounding-level one: its size below this of its scale
/// (make_position_exact, make_hold_exact; also their threshold for a miss worth correcting).
inline constexpr double kCorrectionSize = 1e-12;
/// A correcting jerk stays below this of the jerk bound.
inline constexpr double kCorrectionJerk = 1e-9;
/// No arc entered with a^2 / |j| below this [m/s] turns far enough beyond its ends to be split
/// (split_at_velocity_turns): a quarter of where it could, 2 (1e-8 - 16 ulps) / 16 ulps.
inline constexpr double kNoFarTurn = 1.4e6;

// ---- Phase synchronization (synchronization.cpp) --------------------------------------------

/// The rounding of one double operation, as the collinearity test counts it.
inline constexpr double kCollinearUlp = 2.2e-16;
/// A component known to this of itself (an exact input) counts as known best.
inline constexpr double kExactInput = 1e-16;
/// Two DOFs' components are collinear to this of their largest.
inline constexpr double kCollinear = 1e-12;
/// A scaled profile reaches the target's acceleration to this (relative, floored at 1 m/s^2):
/// a tenth of kPromisedAccelerationPrecision, as the checker's final_a_tol asks.
inline constexpr double kScaledFinalAcceleration = 1e-10;
/// A scaled profile keeps the acceleration and velocity bounds to this of themselves, the jerk
/// bound to kCollinear, plus the rounding kSumRounding of the velocity's terms.
inline constexpr double kScaledLimits = 1e-10;

/// Units: one microsecond in seconds (the floor of durations), one second in microseconds.
inline constexpr double kOneMicrosecond = 1e-6;
inline constexpr double kMicrosecondsPerSecond = 1e6;

/// The end of an unbounded parameter range, finite so that a root search can bracket it.
inline constexpr double kUnbounded = 1e300;

/// Guards a division (or a scale) against zero: far below every magnitude in use.
inline constexpr double kTiny = 1e-300;

}  // namespace steady::otg::detail
