#include "exactness.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

// std::ldexp(1.0, std::ilogb(t) - 20) for t >= 1 (a normal double), bit for bit: the exponent
// bits of t alone are 2^ilogb(t), and the product with 2^-20 is exact. Without the two libm
// calls (about 70 instructions), on every hold or cruise that a correction is tried for.
double millionth_power_of_two(double t) noexcept {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(t) & 0x7ff0000000000000ULL) * 0x1p-20;
}

// std::ilogb(x) for a positive normal x from its exponent bits, else std::ilogb itself.
int exponent_of(double x) noexcept {
  const int biased = static_cast<int>((std::bit_cast<std::uint64_t>(x) >> 52) & 0x7ff);
  return x > 0.0 && biased != 0 && biased != 0x7ff ? biased - 1023 : std::ilogb(x);
}

// std::ldexp(1.0, e) for e in the normal range from its bits, else std::ldexp itself.
double power_of_two(int e) noexcept {
  return e >= -1022 && e <= 1023 ? std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52)
                                 : std::ldexp(1.0, e);
}

// The longest zero-jerk segment (profile.size(): none); at_rest: only one entered at a = 0
// exactly (a cruise, not an acceleration plateau).
std::size_t longest_hold(const Profile& profile, bool at_rest) noexcept {
  std::size_t hold = profile.size();
  State x = profile.start();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (profile[i].jerk == 0.0 && (!at_rest || x.a == 0.0) &&
        (hold == profile.size() || profile[i].duration > profile[hold].duration)) {
      hold = i;
    }
    if (at_rest) x = integrate(x, profile[i].jerk, profile[i].duration);
  }
  return hold;
}

// The largest |v| the segments [0, n) from start pass through: at their ends, and where a
// passes zero inside one.
double velocity_passed(const State& start, const Segment* segments, std::size_t n) noexcept {
  State x = start;
  double v = std::abs(x.v);
  for (std::size_t i = 0; i < n; ++i) {
    const Segment& s = segments[i];
    if (s.jerk != 0.0) {
      const double t = -x.a / s.jerk;
      if (t > 0.0 && t < s.duration) v = std::max(v, std::abs(x.v - x.a * x.a / (2.0 * s.jerk)));
    }
    x = integrate(x, s.jerk, s.duration);
    v = std::max(v, std::abs(x.v));
  }
  return v;
}

// A zero-jerk segment meant to hold a = 0 (a cruise) must hold exactly a = 0 when the
// segments are integrated one after the other in floating point, as every consumer does:
// a residue r of 1e-16 m/s^2 over a cruise of hours moves the end by micrometres. The
// cruise's first 2^k seconds get the jerk -r / 2^k: dividing and multiplying by a power of
// two is exact, so that sub-segment ends at a = r - r = 0 exactly.
// Returns the final state, integrated as Profile::final_state does. From the same pass, for
// finish (the position interface; neither changes the result): p_ends, the largest |p| at a
// segment's end of the profile it leaves, and came, the segments as they came, kept before
// a split changes them (came.n: their count, 0 when nothing was split).
struct AsCame {
  Segment s[Profile::kCapacity];
  std::size_t n{0};
};

State make_cruises_exact(Profile& profile, double a_scale, double j_max, double& p_ends,
                         AsCame& came) noexcept {
  State x = profile.start();
  p_ends = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Segment s = profile[i];
    if (s.jerk == 0.0 && x.a != 0.0 && std::abs(x.a) <= detail::kCruiseResidue * a_scale) {
      // The head changes the velocity by r head / 2, which the rest of the cruise (T) turns
      // into r head T / 2 of position: the head is kept short enough for 1e-12 m of that
      // (the precision is relative to magnitudes floored at 1 m) and to a millionth of the
      // cruise, but long enough for a jerk below 1e-9 j_max (a power of two either way).
      // (ldexp(d, -20) is the correctly rounded d 2^-20, as the product is; the powers of two
      // from their bits: no libm calls, about 80 instructions each time.)
      const double r = std::abs(x.a);
      const double bound =
          std::min(s.duration * 0x1p-20, detail::kCruiseHeadShift / (r * s.duration));
      const double shortest = r / (detail::kCorrectionJerk * j_max);
      const double head = power_of_two(std::max(exponent_of(bound), exponent_of(shortest) + 1));
      const Segment fix{head, -x.a / head};
      if (head < s.duration) {
        if (came.n == 0) {  // before the first split
          came.n = profile.size();
          std::copy(profile.begin(), profile.end(), came.s);
        }
        if (profile.split(i, fix, {s.duration - head, 0.0})) {
          x = integrate(x, fix.jerk, fix.duration);
          p_ends = std::max(p_ends, std::abs(x.p));
          continue;  // the zero-jerk remainder is next
        }
      }
    }
    x = integrate(x, s.jerk, s.duration);
    p_ends = std::max(p_ends, std::abs(x.p));
  }
  return x;
}

// A blend interleaves its extremals' switching instants, and two that coincide to rounding
// leave a sliver of a few ulps of the time (1.25e-17 s at 0.2 s). Such a sliver is merged
// into the ramp after it (the same change of acceleration over their joint duration: a
// rounding of a and, far below an ulp, of v). False: none.
bool merge_slivers(Profile& profile) noexcept {
  const std::size_t n = profile.size(), brake = profile.brake_size();
  if (profile.has_steps()) return false;
  Profile merged(profile.start());
  double t = 0.0;
  bool changed = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Segment s = profile[i];
    t += s.duration;
    if (s.jerk != 0.0 && s.duration <= 4.0 * detail::kUlp * t && i + 1 < n && i + 1 != brake &&
        profile[i + 1].jerk != 0.0) {
      const Segment& next = profile[i + 1];
      const double d = s.duration + next.duration;
      merged.push(d, (s.jerk * s.duration + next.jerk * next.duration) / d);
      t += next.duration;
      ++i;
      changed = true;
    } else {
      merged.push(s.duration, s.jerk);
    }
    if (i + 1 == brake) merged.mark_brake();
  }
  if (changed) profile = merged;
  return changed;
}

// The velocity interface's long acceleration hold: its level comes out of the ramp before
// it with the rounding of that ramp's larger accelerations (a - a0 = j t in SI), and a hold
// of hours turns 1e-13 m/s^2 into 1e-8 m/s of final velocity. The level is corrected by the
// final velocity's error over the hold's duration, with a short head segment of the
// correcting jerk (a power of two long: a millionth of the hold), when that is a rounding-
// level correction and makes the end closer. Returns the final state.
//
// Position: whether the final state's position is integrated too (make_hold_exact's own
// decisions need only the velocity; without it the position is left 0). The velocity and the
// acceleration are integrated as integrate() does, the same bits either way.
// Stepped: whether the profile may have steps (false: the caller knows it has none, and the
// tests for them are left out).
// make_hold_exact's integration: otg::integrate, or (Position false) only the velocity and
// the acceleration, the same bits, with the position left 0.
template <bool Position>
State hold_integrate(const State& s, double j, double t) noexcept {
  if constexpr (Position) {
    return otg::integrate(s, j, t);
  } else {
    return State{0.0, s.v + t * (s.a + t * j / 2.0), s.a + t * j};
  }
}

// make_hold_exact after its pass over the profile: hold, the longest zero-jerk segment (its
// first; < size()), end, the final state, before_hold, the state at the hold's start (used
// only without steps).
template <bool Position, bool Stepped>
State correct_hold(Profile& profile, std::size_t hold, const State& end, const State& before_hold,
                   double vf, double a_scale, double j_max) noexcept {
  const std::size_t n = profile.size();
  const bool steps = Stepped && profile.has_steps();
  const double T_h = profile[hold].duration;
  const double error = end.v - vf;
  const double da = -error / T_h;
  if (error == 0.0 || !(std::abs(da) <= detail::kCorrectionSize * a_scale) || T_h < 1.0) return end;
  const double head = millionth_power_of_two(T_h);
  const Segment fix{head, da / head};
  if (!(std::abs(fix.jerk) <= detail::kCorrectionJerk * j_max)) return end;
  if (n >= Profile::kCapacity) return end;  // no room to split
  const Segment rest{T_h - head, 0.0};
  // The corrected profile's end, integrated as its final_state() would, without a copy of the
  // profile: the split is made only when it brings the end closer.
  State corrected_end;
  if (steps) {
    Profile corrected = profile;
    corrected.split(hold, fix, rest);
    corrected_end = corrected.final_state();
  } else {
    corrected_end = hold_integrate<Position>(
        hold_integrate<Position>(before_hold, fix.jerk, fix.duration), rest.jerk, rest.duration);
    for (std::size_t i = hold + 1; i < n; ++i) {
      corrected_end = hold_integrate<Position>(corrected_end, profile[i].jerk, profile[i].duration);
    }
  }
  if (!(std::abs(corrected_end.v - vf) < std::abs(error))) return end;
  profile.split(hold, fix, rest);
  return corrected_end;
}

template <bool Position, bool Stepped = true>
State make_hold_exact(Profile& profile, double vf, double a_scale, double j_max) noexcept {
  const std::size_t n = profile.size();
  // The longest zero-jerk segment (as longest_hold(profile, false)), the final state (as
  // Profile::final_state()) and the state the hold starts from, in one pass: the corrected
  // profile's end is integrated on from there (the segments before the hold are the same).
  std::size_t hold = n;
  State end = profile.start(), before_hold;
  const bool steps = Stepped && profile.has_steps();
  for (std::size_t i = 0; i < n; ++i) {
    if (steps) end = profile.enter(i, end);
    const Segment& s = profile[i];
    if (s.jerk == 0.0 && (hold == n || s.duration > profile[hold].duration)) {
      hold = i;
      before_hold = end;
    }
    end = hold_integrate<Position>(end, s.jerk, s.duration);
  }
  if (steps) end = profile.enter(n, end);
  if (hold == n) return end;
  return correct_hold<Position, Stepped>(profile, hold, end, before_hold, vf, a_scale, j_max);
}

// The position interface's long cruise: the segments in SI carry the rounding of the
// velocities their ramps pass through (1e-16 of them), and a cruise multiplies the error of
// its velocity into the final position: 1e-14 m/s over 1e6 s is 1e-8 m. When the profile,
// integrated as every consumer does, misses p_target, the velocity of the longest cruise is
// corrected by the miss over the time from there to the end, with a pulse at the cruise's
// start: jerk +jc then -jc, each for a power of two tau (a millionth of the cruise), so that
// the second segment undoes the first's acceleration exactly. A cruise is a zero-jerk
// segment entered at a = 0 exactly (make_cruises_exact), not an acceleration plateau. Only a
// rounding-level correction is made (below 1e-12 of v_scale, the acceleration it passes
// through below 1e-12 of a_scale, |jc| below 1e-9 j_max), and only when it brings the end
// closer, and never past a velocity bound by more than the limits' tolerance (the velocity
// scale includes the velocities a brake passes, and a cruise at v_max corrected by 1e-8 m/s
// overshot it). Takes and returns the final state.
//
// Only for an end that misses p_target by more than a rounding (misses_position: far inside
// the precision promised, 1e-8, there is nothing to correct). changed: the profile was
// replaced.
bool misses_position(const State& end, double p_target) noexcept {
  return std::abs(end.p - p_target) >
         detail::kCorrectionSize * std::max({1.0, std::abs(p_target), std::abs(end.p)});
}

State make_position_exact(Profile& profile, const State& end, double p_target, double v_scale,
                          double a_scale, double j_max, double v_hi, double v_lo,
                          bool& changed) noexcept {
  const double error = end.p - p_target;
  const std::size_t hold = longest_hold(profile, true);
  if (hold == profile.size() || profile[hold].duration < 1.0) return end;
  const double T_h = profile[hold].duration;
  const double tau = millionth_power_of_two(T_h);
  double rest = 0.0;  // from the pulse's middle to the end
  for (std::size_t i = hold; i < profile.size(); ++i) rest += profile[i].duration;
  rest -= tau;
  const double dv = -error / rest;
  const double jc = dv / (tau * tau);
  State at_hold = profile.start();
  for (std::size_t i = 0; i < hold; ++i) {
    at_hold = integrate(at_hold, profile[i].jerk, profile[i].duration);
  }
  const double v_c = at_hold.v + dv;
  if (v_c > v_hi + detail::kLimitTolerance * std::max(1.0, std::abs(v_hi)) ||
      v_c < v_lo - detail::kLimitTolerance * std::max(1.0, std::abs(v_lo))) {
    return end;
  }
  if (!(std::abs(dv) <= detail::kCorrectionSize * v_scale) ||
      !(std::abs(jc * tau) <= detail::kCorrectionSize * a_scale) ||
      !(std::abs(jc) <= detail::kCorrectionJerk * j_max)) {
    return end;
  }
  Profile corrected = profile;
  if (!corrected.split(hold, {tau, jc}, {T_h - tau, 0.0}) ||
      !corrected.split(hold + 1, {tau, -jc}, {T_h - 2.0 * tau, 0.0})) {
    return end;
  }
  const State corrected_end = corrected.final_state();
  if (!(std::abs(corrected_end.p - p_target) < std::abs(error))) return end;
  profile = corrected;
  changed = true;
  return corrected_end;
}

// A velocity DOF's arc through a = 0 passes a velocity v* far beyond those at its ends (a
// ramp from -6300 to +6300 m/s^2 at 0.0077 m/s^3 turns at -2.6e9 m/s and ends at 0): its
// final velocity carries the rounding of v*, 1e-6 m/s, which judged by the ends' velocities
// (the last check and verify_otg.py scale by the segment ends) is a miss. Such an arc is
// split where a = 0, the same motion, whose ends then show the velocity it passes through.
// Only where that rounding (16 ulps of v*) could exceed the precision promised at the ends.
//
// An arc entered at a passes v* = v - a^2 / 2j, so |v*| <= |v| + a^2 / 2|j|, and 16 ulps of
// that exceed 1e-8 of ends >= max(1, |v|) only when a^2 / 2|j| > (1e-8 - 16 ulps) / 16 ulps,
// 2.8e6 m/s: a profile whose every arc is entered with a^2 / |j| below kNoFarTurn (a quarter
// of that) has nothing to split, decided without the turns' divisions.
void split_at_velocity_turns(Profile& profile) noexcept {
  if (profile.has_steps()) return;
  bool far = false;
  double a = profile.start().a;
  for (std::size_t i = 0; i < profile.size() && !far; ++i) {
    const Segment& s = profile[i];
    far = a * a > detail::kNoFarTurn * std::abs(s.jerk) && s.jerk != 0.0;
    a += s.duration * s.jerk;
  }
  if (!far) return;
  State x = profile.start();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Segment s = profile[i];
    const double t = s.jerk != 0.0 ? -x.a / s.jerk : -1.0;
    if (t > 0.0 && t < s.duration) {
      const double v_turn = x.v - x.a * x.a / (2.0 * s.jerk);
      const double ends =
          std::max({1.0, std::abs(x.v), std::abs(integrate(x, s.jerk, s.duration).v)});
      if (16.0 * detail::kUlp * std::abs(v_turn) > detail::kPromisedPrecision * ends &&
          profile.split(i, {t, s.jerk}, {s.duration - t, s.jerk})) {
        x = integrate(x, s.jerk, t);
        continue;  // the rest of the arc is next
      }
    }
    x = integrate(x, s.jerk, s.duration);
  }
}

// The same for a position DOF's turns (v = 0 inside a segment): a reversal from -8607 to
// +8607 m/s over 36,510 s turns 7.9e7 m out within its hold and comes back to -24.6 m, where
// the solver's precision, relative to the positions passed (6.6e-13 of them here), leaves
// the end 5e-5 m off: a miss judged by the ends. So when the end misses p_target by more
// than the precision promised relative to the ends, each turn beyond them is split off (the
// same motion). After the corrections (which look for the longest hold), so the end is
// integrated again. Returns the final state. p_ends: the largest |p| at a segment's end when
// known (make_cruises_exact), else nullptr.
State split_at_position_turns(Profile& profile, const State& end, double p_target,
                              const double* p_ends) noexcept {
  if (profile.has_steps()) return end;
  State x = profile.start();
  double scale = std::max({1.0, std::abs(x.p), std::abs(p_target)});
  if (p_ends) {
    scale = std::max(scale, *p_ends);
  } else {
    for (std::size_t i = 0; i < profile.size(); ++i) {
      x = integrate(x, profile[i].jerk, profile[i].duration);
      scale = std::max(scale, std::abs(x.p));
    }
  }
  if (std::abs(end.p - p_target) <= detail::kPromisedPrecision * scale) return end;
  bool split = false;
  x = profile.start();
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Segment s = profile[i];
    // The first root in (0, duration) of v + a t + j t^2 / 2.
    double t = -1.0;
    if (s.jerk == 0.0) {
      if (x.a != 0.0) t = -x.v / x.a;
    } else {
      const double disc = x.a * x.a - 2.0 * s.jerk * x.v;
      if (disc >= 0.0) {
        const double q = -(x.a + std::copysign(std::sqrt(disc), x.a));
        const double r1 = q / s.jerk, r2 = q != 0.0 ? 2.0 * x.v / q : -1.0;
        for (const double r : {std::min(r1, r2), std::max(r1, r2)}) {
          if (r > 0.0 && r < s.duration) {
            t = r;
            break;
          }
        }
      }
    }
    if (t > 0.0 && t < s.duration) {
      const State turn = integrate(x, s.jerk, t);
      // Only where the two pieces end at the same acceleration as the segment: the later
      // segments were made exact for it (a cruise entered at 5e-13 m/s^2 instead of 0 drifted
      // 0.02 m over 3e5 s).
      const double a_split = turn.a + (s.duration - t) * s.jerk;
      if (std::abs(turn.p) > scale && a_split == x.a + s.duration * s.jerk &&
          profile.split(i, {t, s.jerk}, {s.duration - t, s.jerk})) {
        scale = std::abs(turn.p);
        x = turn;
        split = true;
        continue;  // the rest of the segment is next
      }
    }
    x = integrate(x, s.jerk, s.duration);
  }
  return split ? profile.final_state() : end;
}

}  // namespace

// The cruises or the hold made exact (above), as the interface asks. Returns the final
// state, integrated as Profile::final_state does.
State finish(Profile& profile, const DofProblem& d, double a_scale, double j_max) noexcept {
  // The velocity interface's hold level is intended, however small; only the position
  // interface cruises at a = 0.
  if (d.interface == Interface::Position) {
    const Limits& l = d.limits;
    // A cruise's residue is the rounding of the accelerations the ramps before it pass
    // through: the bounds', and a brake's start far beyond them (a ramp from -1420 m/s^2 to
    // the bound 0.33 leaves 2e-13 m/s^2, over a cruise of 9e6 s 2e-6 m/s and 9 m). The
    // cruise correction's pulse is rounding-level against the same scale (after a brake from
    // 321 m/s^2, 1000 times the bound, a pulse of 1e-12 m/s^2 was refused as above 1e-12 of
    // the bound, and the end stayed 7e-6 m off 344 m after 3.6e6 s).
    const double a_passed = std::max(a_scale, std::abs(d.current.a));
    // The cruises made exact, then the longest's velocity corrected (make_position_exact);
    // p_ends: the positions at the segment ends (split_at_position_turns' scale), valid
    // unless the correction split the profile (changed).
    auto correct = [&](Profile& q, double& p_ends, bool& changed) {
      // One pass for the cruises, the positions at the segment ends and, when a split
      // changes the profile, its segments as they came.
      AsCame came;
      State end = make_cruises_exact(q, a_passed, j_max, p_ends, came);
      changed = false;
      if (misses_position(end, d.target.p)) {
        // A cruise's velocity carries the rounding of the velocities its ramps pass through:
        // the bounds', and a brake's far beyond them (a brake from 84,289 m/s^2 passes 3,500
        // m/s and leaves the cruise at 3.1e-4 m/s 5e-12 m/s off, 2e-5 m over 4e6 s: 1.5e-8 of
        // the positions passed), so the correction's size is measured against them too.
        // Those of the profile as it came (no split: the profile is that one still).
        const double v_passed = came.n > 0 ? velocity_passed(q.start(), came.s, came.n)
                                           : velocity_passed(q.start(), q.begin(), q.size());
        const double v_scale = std::max(
            {1.0, std::abs(d.current.v), std::abs(d.target.v), l.v_max, -l.v_min, v_passed});
        end = make_position_exact(q, end, d.target.p, v_scale, a_passed, j_max, l.v_max, l.v_min,
                                  changed);
      }
      return end;
    };
    double p_ends = 0.0;
    bool changed = false;
    if (profile.size() + 3 <= Profile::kCapacity) {
      const State end = correct(profile, p_ends, changed);
      return split_at_position_turns(profile, end, d.target.p, changed ? nullptr : &p_ends);
    }
    // A profile too full for a cruise's head and its pulse (three more segments) has its
    // slivers merged, when the corrections left it off the target without them: a far-outside
    // start's brake and blend filled all 16 segments, and the end stayed 4.2e-7 m off after a
    // cruise of 7.5e6 s (prop-8000008-1166830).
    Profile before = profile;
    State end = correct(profile, p_ends, changed);
    if (misses_position(end, d.target.p) && merge_slivers(before)) {
      double p_again = 0.0;
      bool changed_again = false;
      const State again = correct(before, p_again, changed_again);
      if (std::abs(again.p - d.target.p) < std::abs(end.p - d.target.p)) {
        profile = before;
        end = again;
        p_ends = p_again;
        changed = changed_again;
      }
    }
    return split_at_position_turns(profile, end, d.target.p, changed ? nullptr : &p_ends);
  }
  split_at_velocity_turns(profile);
  return make_hold_exact<true>(profile, d.target.v, a_scale, j_max);
}

State correct_velocity_hold(Profile& profile, std::size_t hold, const State& end,
                            const State& before_hold, double vf, double a_scale,
                            double j_max) noexcept {
  return correct_hold<false, false>(profile, hold, end, before_hold, vf, a_scale, j_max);
}

State finish_velocity(Profile& profile, double vf, double a_scale, double j_max,
                      bool turns) noexcept {
  if (turns) split_at_velocity_turns(profile);
  if (profile.has_steps()) return make_hold_exact<false>(profile, vf, a_scale, j_max);
  return make_hold_exact<false, false>(profile, vf, a_scale, j_max);
}

}  // namespace steady::otg::detail
