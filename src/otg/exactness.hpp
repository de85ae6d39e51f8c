#pragma once
// Internal: the exactness corrections of a finished profile. A profile is planned in the
// solvers' normalized units and handed on in SI units, where every consumer integrates its
// segments one after the other in floating point; over a long cruise or hold the rounding of
// that integration (1e-16 of the velocities and accelerations passed) grows into more than the
// precision promised. These corrections change a profile by a rounding-level amount so that,
// integrated that way, it ends where it should. Each is tested in tests/otg/test_exactness.cpp
// by a case that fails without it.
//
// The generator's other exactness measure, for the range it supports (durations to 1e7 s,
// limits 1e-12..1e12), lives where its maths is: step 2's cruise at the right velocity instead
// of a blend of extremals too far apart (position_step2.cpp, kBlendSpread; tested by
// Exactness.LongSynchronizedMotionCruisesInsteadOfBlendingFarExtremals; its case of a DOF at its
// target with a residue acceleration by the property regressions prop-1700017-16542, -48675
// and -166742). (The brake's end state was once integrated in double-double; no case needed
// it: the consumers integrate the brake plainly anyway, and without it the oracle files change
// by roundings only.)

#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/state.hpp"

namespace steady::otg::detail {

/// The corrections d's interface asks for, applied to a profile planned for d (a_scale: the
/// larger acceleration bound):
///   * every cruise (a zero-jerk segment entered with a rounding-level acceleration) made to
///     hold a = 0 exactly (make_cruises_exact), then for the position interface the velocity
///     of the longest cruise corrected so that the final position is closer to the target
///     (make_position_exact);
///   * the velocity interface: the level of the longest acceleration hold corrected so that
///     the final velocity is closer to the target's (make_hold_exact).
/// Each only when it is a rounding-level correction that brings the end closer (exactness.cpp).
/// And a segment that turns far beyond its ends is split at the turn (the same motion, whose
/// segment ends then show what it passes through, as the last check and verify_otg.py scale
/// the final state by them): a velocity DOF's a = 0 at a velocity whose 16 ulps exceed 1e-8
/// of the ends; a position DOF's v = 0 beyond the ends when its end misses the target by
/// more than 1e-8 of them.
/// Returns the final state, integrated as Profile::final_state does.
State finish(Profile& profile, const DofProblem& d, double a_scale, double j_max) noexcept;

/// finish() for a velocity-interface DOF whose caller needs only the final velocity and
/// acceleration (vf: the target velocity): the same profile, bit for bit, and the same final
/// velocity and acceleration; the returned position is 0, not integrated. turns: false when
/// the caller knows that no arc is entered with a^2 / |j| above kNoFarTurn (no turn to split).
State finish_velocity(Profile& profile, double vf, double a_scale, double j_max,
                      bool turns = true) noexcept;

/// finish_velocity's hold correction for a profile without steps and without a turn to split
/// (see turns), after the caller's own pass over it (as make_hold_exact's, the same bits):
/// hold, the first of the longest zero-jerk segments (< size()), end, the final state, and
/// before_hold, the state at the hold's start, each integrated without the position (0).
/// The same profile and returned state as finish_velocity(profile, vf, a_scale, j_max, false).
State correct_velocity_hold(Profile& profile, std::size_t hold, const State& end,
                            const State& before_hold, double vf, double a_scale,
                            double j_max) noexcept;

}  // namespace steady::otg::detail
