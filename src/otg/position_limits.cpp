// Position limits: the plan without them, checked exactly, and where it leaves them the
// search among the motions that stay inside (docs/otg.md, "Position limits").
//
// What is searched, per DOF whose own motion leaves its limits (all of it in SI units, with
// the calculator's one-DOF planning as the building block):
//   * the unconstrained time-optimal motion (step 1's minimum) and step 2's profiles at the
//     start of each later feasible interval (the durations where the reachable set jumps);
//   * the touch family: a motion that meets the limit it left at rest in velocity, in the
//     state X = (limit, 0, a_x), is the time-optimal motion to X followed by the time-optimal
//     motion from X to the target; a_x (the acceleration with which it turns at the limit) is
//     searched over its whole range (a grid, then a golden-section refinement around the best);
//   * the stop family: the fastest stop to rest, a move at rest, the reversed fastest stop
//     into the target (the sufficient test of the oracle's README), each piece time-optimal.
// The shortest candidate that stays inside (exact extrema of every segment) is taken.
//
// Infeasibility: every motion from (p0, v0, a0) has its acceleration between
// max(a0 - j t, a_min) and min(a0 + j t, a_max), so its position lies between the two integrals
// p_lo(t) <= p(t) <= p_hi(t); once p_lo passes p_max (or p_hi passes p_min), at time g, every
// motion is outside, so one that reaches the target must do so before g, where the target
// must lie inside the same envelopes. The same runs backwards from the target. This proves a
// problem infeasible (the error says so, naming the limit). A problem it does not decide and
// for which no candidate stays inside goes to the decision (Search::decide: turns at the
// limits, and the distance 2|a|^3 / (3 j^2) a turn with acceleration a passes before the next
// one); what that does not decide either gets the same error, saying that no motion was found.
//
// A velocity-interface DOF goes on with zero jerk from its final state after its end: one
// whose motion leaves the limits before the trajectory's duration, or whose final state heads
// to a finite limit, stops at rest at that limit instead (effective_problem).

#include "position_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "tolerances.hpp"

namespace steady::otg::detail {

namespace {

constexpr double kInf = HUGE_VAL;

// Smallest and largest position over a segment of constant jerk j and length t from x.
void segment_extrema(const State& x, double j, double t, double& lo, double& hi) noexcept {
  const State y = integrate(x, j, t);
  lo = std::min(x.p, y.p);
  hi = std::max(x.p, y.p);
  auto at = [&](double s) {
    if (!(s > 0.0 && s < t)) return;
    const double p = integrate(x, j, s).p;
    lo = std::min(lo, p);
    hi = std::max(hi, p);
  };
  // Roots of v + a s + j s^2 / 2 = 0.
  if (j == 0.0) {
    if (x.a != 0.0) at(-x.v / x.a);
    return;
  }
  const double disc = x.a * x.a - 2.0 * j * x.v;
  if (disc < 0.0) return;
  const double r = std::sqrt(disc);
  // Stable roots: q = -(a + sign(a) r), s1 = q / j, s2 = 2 v / q.
  const double q = -(x.a + std::copysign(r, x.a));
  if (q != 0.0) {
    at(q / j);
    at(2.0 * x.v / q);
  } else {
    at(0.0);
  }
}

// s with its velocity reversed (the same state seen backwards in time).
State reversed(const State& s) noexcept { return {s.p, -s.v, s.a}; }

struct Range {
  double lo{kInf}, hi{-kInf};
};

// Position range of a profile, and of its zero-jerk continuation until horizon.
Range profile_range(const Profile& profile, double horizon) noexcept {
  Range r;
  State x = profile.start();
  r.lo = r.hi = x.p;
  double t = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Segment& sg = profile[i];
    x = profile.enter(i, x);  // a lower-order DOF's step (the position never steps)
    double lo, hi;
    segment_extrema(x, sg.jerk, sg.duration, lo, hi);
    r.lo = std::min(r.lo, lo);
    r.hi = std::max(r.hi, hi);
    x = integrate(x, sg.jerk, sg.duration);
    t += sg.duration;
  }
  if (horizon > t) {
    x = profile.enter(profile.size(), x);
    double lo, hi;
    segment_extrema(x, 0.0, horizon - t, lo, hi);
    r.lo = std::min(r.lo, lo);
    r.hi = std::max(r.hi, hi);
  }
  return r;
}

DofProblem unlimited(const DofProblem& d) noexcept {
  DofProblem u = d;
  u.limits.p_min = -kInf;
  u.limits.p_max = kInf;
  return u;
}

// One DOF planned on its own, position limits not looked at: false on an error (out then
// unspecified), else its profile in out and its duration in *T when asked for.
bool plan_alone(const DofProblem& p, Profile& out, double* T = nullptr) noexcept {
  // The searches ask for many problems that validation refuses (a target velocity outside a
  // one-sided bound, a turn state no velocity inside leads to): refused here with validate()'s
  // own tests, without the cost of its error message.
  const Limits& l = p.limits;
  const State& f = p.target;
  if (f.a > l.a_max || f.a < l.a_min) return false;
  if (p.interface == Interface::Position && l.j_max > 0.0) {
    if (f.v > l.v_max || f.v < l.v_min) return false;
    const double tol = kTargetArrivalRounding * std::max(1.0, std::abs(f.v));
    const double rise = f.a * f.a / (2.0 * l.j_max);
    if ((f.a < 0.0 && f.v + rise > l.v_max + tol) || (f.a > 0.0 && f.v - rise < l.v_min - tol)) {
      return false;
    }
  }
  CalculationScratch scratch;
  double minimum = 0.0;
  CalculationSummary summary;
  ErrorInfo error;
  if (is_error(calculate_unlimited(std::span<const DofProblem>(&p, 1), SynchronizationOptions{},
                                   std::span<Profile>(&out, 1), std::span<double>(&minimum, 1),
                                   std::span<CalculationScratch>(&scratch, 1), summary, error))) {
    return false;
  }
  if (T) *T = summary.duration;
  return true;
}

// d's problem of moving from one state to another (position interface, no position limits).
DofProblem between(const DofProblem& d, const State& from, const State& to) noexcept {
  DofProblem p = unlimited(d);
  p.current = from;
  p.target = to;
  p.interface = Interface::Position;
  p.enabled = true;
  return p;
}

// The time-optimal motion between two states of d (position limits not looked at).
bool fastest(const DofProblem& d, const State& from, const State& to, Profile& out,
             double& T) noexcept {
  return plan_alone(between(d, from, to), out, &T);
}

// A motion between two states of d of exactly duration T.
bool of_duration(const DofProblem& d, const State& from, const State& to, double T,
                 Profile& out) noexcept {
  const DofProblem p = between(d, from, to);
  DofWork scratch;
  return !is_error(profile_of_duration(p, 0, T, out, scratch));
}

// first followed by a hold at rest of duration hold and second (whose start is where first
// ends) in out; false when it does not fit. A segment that goes on with the jerk of the one
// before (no step between, not the brake's end) is merged into it, so that chains of several
// arcs fit the profile's capacity.
bool join(const Profile& first, const Profile& second, double hold, Profile& out) noexcept {
  struct Item {
    double duration{0.0}, jerk{0.0};
    const Step* steps[2]{nullptr, nullptr};  // at the item's start (composed in this order)
    bool brake_end{false};                   // the brake pre-profile ends after it
  };
  constexpr std::size_t kMax = 2 * Profile::kCapacity + 2;
  Item items[kMax];
  std::size_t n = 0;
  const Step* pending[2] = {nullptr, nullptr};
  auto step = [&](const Step* s) {
    if (!s) return;
    (pending[0] ? pending[1] : pending[0]) = s;
  };
  auto add = [&](double duration, double jerk, bool brake_end) {
    if (!(duration > 0.0)) return true;
    if (n > 0 && !pending[0] && items[n - 1].jerk == jerk && !items[n - 1].brake_end) {
      items[n - 1].duration += duration;
      items[n - 1].brake_end = brake_end;
      return true;
    }
    if (n >= kMax) return false;
    items[n] = {duration, jerk, {pending[0], pending[1]}, brake_end};
    ++n;
    pending[0] = pending[1] = nullptr;
    return true;
  };
  // The steps of a lower-order DOF go with their segments; first's step at its end (onto the
  // state second starts from) comes before second's own first step, which replaces what it
  // sets (push_step composes steps at one place).
  for (std::size_t i = 0; i < first.size(); ++i) {
    step(first.step_at(i));
    if (!add(first[i].duration, first[i].jerk, i + 1 == first.brake_size())) return false;
  }
  step(first.step_at(first.size()));
  if (hold > 0.0 && !add(hold, 0.0, false)) return false;
  for (std::size_t i = 0; i < second.size(); ++i) {
    step(second.step_at(i));
    if (!add(second[i].duration, second[i].jerk, false)) return false;
  }
  step(second.step_at(second.size()));
  out.reset(first.start());
  for (std::size_t i = 0; i < n; ++i) {
    for (const Step* s : items[i].steps) {
      if (s && !out.push_step(*s)) return false;
    }
    if (!out.push(items[i].duration, items[i].jerk)) return false;
    if (items[i].brake_end) out.mark_brake();
  }
  for (const Step* s : pending) {
    if (s && !out.push_step(*s)) return false;
  }
  return true;
}

// The states at which a motion may touch limit `upper ? p_max : p_min` at rest in velocity:
// (limit, 0, a) with a turning it back inside, within the acceleration limits and such that
// the velocity before and after stays within its limits (|a| <= sqrt(2 j v_bound)).
void touch_range(const DofProblem& d, bool upper, double& a_from, double& a_to) noexcept {
  const Limits& l = d.limits;
  const double j = l.j_max;
  if (upper) {
    a_from = std::max({l.a_min, -std::sqrt(2.0 * j * l.v_max), -std::sqrt(-2.0 * j * l.v_min)});
    a_to = 0.0;
  } else {
    a_from = 0.0;
    a_to = std::min({l.a_max, std::sqrt(2.0 * j * l.v_max), std::sqrt(-2.0 * j * l.v_min)});
  }
}

// The best candidate so far of one DOF.
struct Best {
  Profile profile;
  double T{kInf};
  bool found() const noexcept { return T < kInf; }
};

class Search {
 public:
  Search(const DofProblem& d) noexcept : d_(d) {}

  bool inside(const Profile& profile, double horizon = 0.0) const noexcept {
    return stays_inside(d_, profile, horizon);
  }

  // The profile ends at the target (to kLimitedArrival of the scales) and stays inside.
  bool accept(const Profile& profile) const noexcept {
    const State e = profile.final_state();
    const double sp = std::max({1.0, std::abs(d_.current.p), std::abs(d_.target.p)});
    const double sv = std::max({1.0, std::abs(d_.current.v), std::abs(d_.target.v)});
    const double sa = std::max(1.0, std::abs(d_.target.a));
    return std::abs(e.p - d_.target.p) <= kLimitedArrival * sp &&
           std::abs(e.v - d_.target.v) <= kLimitedArrival * sv &&
           std::abs(e.a - d_.target.a) <= kLimitedArrival * sa && inside(profile) &&
           (d_.interface != Interface::Position || velocity_inside(profile, true));
  }

  void offer(const Profile& profile, Best& best) const noexcept {
    const double T = profile.duration();
    if (T < best.T && accept(profile)) {
      best.profile = profile;
      best.T = T;
    }
  }

  // The time-optimal motion from -> to whose velocity keeps the sign dir (+1: v >= 0, -1:
  // v <= 0; a start of the other sign is braked into it first), inside the position limits.
  // A motion of one velocity sign between two positions inside stays between them.
  bool monotone(const State& from, const State& to, int dir, Profile& out,
                double& t) const noexcept {
    // Refused without the solver (whose one-signed velocity bounds make it slow: about
    // 130 k instructions a call on the forced-turn problems) where the crossing bound
    // (passes) puts the motion outside the positions it may run through: between from and to
    // (a start that can keep its velocity of sign dir is not braked: the motion is
    // monotone), or the limits (a start braked into sign dir first).
    const double j = d_.limits.j_max;
    const bool kept = dir * from.v >= 0.0 &&
                      (dir * from.a >= 0.0 || from.a * from.a < 2.0 * j * std::abs(from.v) * 0.5);
    const double lo = std::max(d_.limits.p_min, kept || dir < 0 ? std::min(from.p, to.p) : -kInf);
    const double hi = std::min(d_.limits.p_max, kept || dir > 0 ? std::max(from.p, to.p) : kInf);
    const double margin = kPassMargin * position_tolerance(d_);
    if (kept && dir * (to.p - from.p) < -margin) return false;  // the target lies behind
    if (!(from.p == to.p && from.v == to.v && from.a == to.a) &&
        (passes(from, to.v, lo, hi) || passes(reversed(to), -from.v, lo, hi))) {
      return false;
    }
    DofProblem m = d_;
    if (dir > 0) {
      if (!(m.limits.v_max > 0.0)) return false;
      m.limits.v_min = 0.0;
    } else {
      if (!(m.limits.v_min < 0.0)) return false;
      m.limits.v_max = 0.0;
    }
    return fastest(m, from, to, out, t) && inside(out) && ends_at(out, to);
  }

  // An arc of a chain: the time-optimal motion from -> to when it stays inside; while deciding
  // existence (cruise_), else one through a cruise into a turn state (cruise_arc). (The time-
  // optimal motion with the velocity bound of the other sign set to zero, tried here by the
  // earlier attempt, doubled the cost and, with a bound of zero, the solver mostly refused it;
  // in 600 property cases it decided nothing the others did not.)
  // Where the solver has no motion from -> to at all, there is none through a cruise either
  // (the solver is complete within the kinematic limits), so cruise_arc is not asked then.
  bool arc(const State& from, const State& to, Profile& out, double& t) const noexcept {
    // Every motion from -> to passes where from's velocity can first be to's, and (backwards
    // in time) where to's can first be from's: beyond a limit, no arc is inside.
    if (!(from.p == to.p && from.v == to.v && from.a == to.a) &&
        (passes(from, to.v, d_.limits.p_min, d_.limits.p_max) ||
         passes(reversed(to), -from.v, d_.limits.p_min, d_.limits.p_max))) {
      return false;
    }
    if (!fastest(d_, from, to, out, t)) return false;
    if (inside(out)) return true;
    return cruise_ && to.v == 0.0 && cruise_arc(from, to, out, t);
  }

  // Every motion from s whose velocity reaches vg (at its end, or before) runs through a
  // position at or beyond p, the position at time t_c of the motion with the most jerk away
  // from vg (the acceleration bound held, or s's acceleration beyond it), t_c the time it
  // first has velocity vg: until t_c each motion's velocity lies on the same side of vg,
  // beyond that motion's (v(t) >= v_lo(t) for a start above vg), so the motion still runs at
  // t_c and its position there is beyond p (x(t_c) >= p for a start above vg, <= p below).
  // passes: true when that position lies above hi (a start above vg) or below lo (below vg)
  // by more than kPassMargin position tolerances, so that no such motion keeps [lo, hi]
  // (stays_inside allows one tolerance): the solver need not be asked. (vg = 0 from a start
  // heading to a limit: it cannot turn before it; from a turn state with |a| = alpha: it
  // passes rho(alpha) = 2 alpha^3 / (3 j^2) beyond before it can turn again.)
  static constexpr double kPassMargin = 16.0;
  bool passes(const State& s, double vg, double lo, double hi) const noexcept {
    const Limits& l = d_.limits;
    const double j = l.j_max;
    if (!(j > 0.0 && j < kInf)) return false;
    const double u = s.v - vg;
    const double sg =
        u > 0.0 ? 1.0 : (u < 0.0 ? -1.0 : (s.a > 0.0 ? 1.0 : (s.a < 0.0 ? -1.0 : 0.0)));
    if (sg == 0.0) return false;
    // Mirrored so that the velocity above vg falls: w = sg (v - vg) >= 0, acceleration b,
    // bound cap < 0 (s's acceleration where it lies beyond the bound).
    const double w = sg * u, b = sg * s.a;
    const double cap = std::min(sg > 0.0 ? l.a_min : -l.a_max, b);
    if (!(cap < 0.0)) return false;
    double t = (b + std::sqrt(b * b + 2.0 * j * w)) / j;  // w + b t - j t^2 / 2 = 0
    const double t1 = (b - cap) / j;                      // the bound reached
    double P;
    if (t <= t1) {
      P = t * (w + t * (0.5 * b - t * j / 6.0));
    } else {
      const double w1 = w + t1 * (b - 0.5 * j * t1);
      const double tau = -w1 / cap;
      P = t1 * (w + t1 * (0.5 * b - t1 * j / 6.0)) + tau * (w1 + 0.5 * cap * tau);
      t = t1 + tau;
    }
    if (!std::isfinite(P) || !std::isfinite(t)) return false;
    const double p = s.p + sg * P + vg * t;
    const double margin = kPassMargin * position_tolerance(d_);
    return sg > 0.0 ? p > hi + margin : p < lo - margin;
  }

  // A motion from -> to (a turn state, v = 0) that approaches it with one sign of velocity
  // through a cruise: the time-optimal motion to (to.p - d, v_c, 0), a cruise at v_c, the
  // time-optimal change of velocity from (v_c, 0) to (0, to.a) (whose velocity stays
  // between v_c and 0, of displacement d). Cruise speeds v_c from the bound down: the time-
  // optimal motion straight to a turn state often overshoots it where a slower approach
  // does not (e.g. after a brake).
  bool cruise_arc(const State& from, const State& to, Profile& out, double& t) const noexcept {
    const double dir = to.p >= from.p ? 1.0 : -1.0;
    // Approaching a maximum (dir > 0) ends with a <= 0, a minimum with a >= 0.
    if (dir * to.a > 0.0) return false;
    const double bound = dir > 0 ? d_.limits.v_max : -d_.limits.v_min;
    if (!(bound > 0.0) || !std::isfinite(bound)) return false;
    for (double f : {1.0, 0.5, 0.25, 0.1, 0.03}) {
      const double vc = dir * bound * f;
      // A start faster than vc towards to passes where it can first be slowed to vc; that
      // point moves further as vc falls, so beyond a limit it rules out this speed and all
      // slower ones (passes).
      if ((dir * (from.v - vc) > 0.0 || (from.v == vc && dir * from.a > 0.0)) &&
          passes(from, vc, d_.limits.p_min, d_.limits.p_max)) {
        break;
      }
      Profile last;
      if (!cruise_stop(vc, to.a, last)) continue;
      const State e = last.final_state();
      const State m{to.p - e.p, vc, 0.0};
      if (dir * (m.p - from.p) < 0.0) continue;
      Profile first, tail, joined;
      double t1;
      if (!fastest(d_, from, m, first, t1) || !ends_at(first, m)) continue;
      // The change of velocity from where first really ends: last itself from there (it
      // depends on the velocity and acceleration only) where first ends at (vc, 0) exactly.
      const State m1 = first.final_state();
      bool tail_ok = true;
      if (m1.v == vc && m1.a == 0.0 && !last.has_steps()) {
        tail.reset(m1);
        for (const Segment& sg : last) tail_ok = tail_ok && tail.push(sg.duration, sg.jerk);
      } else {
        tail_ok = velocity_change(m1, 0.0, to.a, tail);
      }
      if (!tail_ok || !velocity_inside(tail) || !join(first, tail, 0.0, joined)) continue;
      if (ends_at(joined, to) && inside(joined)) {
        out = joined;
        t = joined.duration();
        return true;
      }
    }
    return false;
  }

  // The time-optimal change of velocity from (vc, 0) to (0, a) (a of the sign that turns the
  // motion back, or zero), from position 0: where 2 j |vc| >= a^2 (the velocity does not pass
  // zero on the way), in closed form: jerk against vc down to the peak acceleration a_p with
  // a_p^2 = (a^2 + 2 j |vc|) / 2 (or to the bound, held), then back to a; else the solver's.
  bool cruise_stop(double vc, double a, Profile& out) const noexcept {
    const Limits& l = d_.limits;
    const double j = l.j_max;
    const double sg = vc > 0.0 ? 1.0 : -1.0;
    const double v = sg * vc, at = sg * a;               // mirrored: v > 0, at <= 0
    const double bound = sg > 0.0 ? l.a_min : -l.a_max;  // the mirrored lower bound (< 0)
    if (!(j > 0.0 && j < kInf && v > 0.0 && at <= 0.0 && at >= bound && 2.0 * j * v >= at * at &&
          bound < 0.0 && std::isfinite(bound))) {
      return velocity_change({0.0, vc, 0.0}, 0.0, a, out);
    }
    double ap = -std::sqrt(0.5 * (at * at + 2.0 * j * v)), hold = 0.0;
    if (ap < bound) {
      ap = bound;
      hold = (v - (2.0 * ap * ap - at * at) / (2.0 * j)) / -ap;
      if (hold < 0.0) hold = 0.0;
    }
    out.reset({0.0, vc, 0.0});
    return out.push(-ap / j, -sg * j) && out.push(hold, 0.0) && out.push((at - ap) / j, sg * j);
  }

  // The velocity of profile stays within the DOF's velocity limits (to
  // kLimitedVelocityTolerance relative).
  // With after_brake, only from the first segment on whose start state can keep the limits
  // for ever (acceleration inside, no unavoidable velocity overshoot), as the checkers read a
  // brake pre-profile.
  bool velocity_inside(const Profile& profile, bool after_brake = false) const noexcept {
    const Limits& l = d_.limits;
    const double tol = kLimitedVelocityTolerance * std::max({1.0, l.v_max, -l.v_min});
    auto ok = [&](double v) { return v <= l.v_max + tol && v >= l.v_min - tol; };
    auto can_keep = [&](const State& x) {
      const double ta = kLimitedVelocityTolerance * std::max({1.0, l.a_max, -l.a_min});
      if (x.a > l.a_max + ta || x.a < l.a_min - ta) return false;
      const double j = l.j_max;
      const double over = !(j > 0.0)      ? (x.a != 0.0 ? kInf : 0.0)
                          : std::isinf(j) ? 0.0
                                          : x.a * x.a / (2.0 * j);
      const double peak = x.a > 0.0 ? x.v + over : x.v, low = x.a < 0.0 ? x.v - over : x.v;
      return ok(peak) && ok(low);
    };
    State x = profile.start();
    bool checking = !after_brake;
    for (std::size_t i = 0; i < profile.size(); ++i) {
      x = profile.enter(i, x);
      if (!checking) checking = can_keep(x);
      const double j = profile[i].jerk, t = profile[i].duration;
      if (checking) {
        if (!ok(x.v)) return false;
        if (j != 0.0) {
          const double s = -x.a / j;  // the velocity's extremum
          if (s > 0.0 && s < t && !ok(x.v + x.a * s + 0.5 * j * s * s)) return false;
        }
      }
      x = integrate(x, j, t);
      if (checking && !ok(x.v)) return false;
    }
    return true;
  }

  // The time-optimal change of velocity from s to (v, a) (the velocity interface).
  bool velocity_change(const State& s, double v, double a, Profile& out) const noexcept {
    DofProblem p = unlimited(d_);
    p.interface = Interface::Velocity;
    p.enabled = true;
    p.current = s;
    p.target = {0.0, v, a};
    return plan_alone(p, out);
  }

  // The profile ends in state to (to kLimitedArrival of the scales).
  bool ends_at(const Profile& profile, const State& to) const noexcept {
    const State e = profile.final_state();
    const double sp = std::max({1.0, std::abs(d_.current.p), std::abs(d_.target.p)});
    const double sv = std::max({1.0, std::abs(d_.current.v), std::abs(d_.target.v)});
    const double sa = std::max({1.0, std::abs(d_.target.a), std::abs(to.a)});
    return std::abs(e.p - to.p) <= kLimitedArrival * sp &&
           std::abs(e.v - to.v) <= kLimitedArrival * sv &&
           std::abs(e.a - to.a) <= kLimitedArrival * sa;
  }

  // A chain through turn states xs[0 .. k): an arc between consecutive ones (start and
  // target at the ends), each inside; its duration, or kInf.
  // head (when given) is the first piece, from the start to where the chain goes on; tail
  // (when given) the last, into the target.
  double chain(const State* xs, int k, Best& best, const Profile* head = nullptr,
               const Profile* tail = nullptr) const noexcept {
    Profile all(d_.current), piece, joined;
    State from = d_.current;
    double total = 0.0;
    bool started = false;
    auto append = [&](const Profile& p) {
      if (!started) {
        all = p;
        started = true;
      } else {
        if (!join(all, p, 0.0, joined)) return false;
        all = joined;
      }
      total += p.duration();
      from = all.final_state();  // the next piece starts where this one really ends
      return true;
    };
    if (head && !append(*head)) return kInf;
    for (int i = 0; i <= k; ++i) {
      const State& to = i < k ? xs[i] : (tail ? tail->start() : d_.target);
      double t;
      if (!arc(from, to, piece, t) || !append(piece)) return kInf;
    }
    if (tail && !append(*tail)) return kInf;
    offer(all, best);
    return total;
  }

  State touch_state(bool upper, double a) const noexcept {
    return {upper ? d_.limits.p_max : d_.limits.p_min, 0.0, a};
  }

  // Touch family at X = (limit, 0, a): fastest to X, then fastest to the target.
  double touch(bool upper, double a, Best& best) const noexcept {
    const State x = touch_state(upper, a);
    return chain(&x, 1, best);
  }

  // Golden-section minimum of f over [lo, hi] (f: the duration of a chain, kInf where none).
  template <class F>
  static double golden(double lo, double hi, F&& f, double& arg) noexcept {
    constexpr double kG = 0.6180339887498949;
    double x1 = hi - kG * (hi - lo), x2 = lo + kG * (hi - lo);
    double f1 = f(x1), f2 = f(x2);
    for (int it = 0; it < 36 && hi - lo > kGoldenResolution * std::max(1.0, std::abs(hi)); ++it) {
      if (f1 <= f2) {
        hi = x2;
        x2 = x1;
        f2 = f1;
        x1 = hi - kG * (hi - lo);
        f1 = f(x1);
      } else {
        lo = x1;
        x1 = x2;
        f1 = f2;
        x2 = lo + kG * (hi - lo);
        f2 = f(x2);
      }
    }
    arg = f1 <= f2 ? x1 : x2;
    return std::min(f1, f2);
  }

  // One piece of a chain: the time-optimal motion from -> to inside (its duration in t).
  bool piece_inside(const State& from, const State& to, double& t) const noexcept {
    Profile piece;
    return arc(from, to, piece, t);
  }

  // The accelerations in [lo, hi] where inside(a) holds, as up to kMaxIntervals intervals:
  // a grid, and the edges between grid points by bisection. Each piece of a chain stays
  // inside on a set of touch accelerations that is often narrow (the motion to a touch state
  // must not pass the limit before it, the motion from it must not pass the other one), so
  // the families are searched on these sets rather than on a grid alone.
  static constexpr int kMaxIntervals = 4;
  // The families' sets: 64 cells of the range (128 before: on the 405 searched problems of the
  // property families the same durations), edges to 2^-36 of a cell (about 2e-13 of the
  // range).
  static constexpr int kFamilyGrid = 64;
  static constexpr int kEdgeHalvings = 36;
  // The decision's sets (each point an arc through a cruise where the fastest one leaves):
  // 64 cells as well, edges to 2^-28 of a cell (about 6e-11 of the range).
  static constexpr int kDecisionGrid = 64;
  static constexpr int kDecisionHalvings = 28;
  template <class Inside>
  static int inside_intervals(double lo, double hi, Inside&& inside, double (*out)[2],
                              double seed = std::nan(""), int kGrid = kFamilyGrid,
                              int halvings = kEdgeHalvings) noexcept {
    int n = 0;
    auto at = [&](int i) { return lo + (hi - lo) * i / kGrid; };
    auto edge = [&](double l, double r, bool left_value) {
      // The edge between l (inside(l) == left_value) and r (the other).
      for (int it = 0; it < halvings; ++it) {
        const double m = 0.5 * (l + r);
        (inside(m) == left_value ? l : r) = m;
      }
      return left_value ? l : r;
    };
    bool prev = inside(lo);
    double open = lo;
    for (int i = 1; i <= kGrid; ++i) {
      const bool cur = inside(at(i));
      if (cur != prev) {
        const double e = edge(at(i - 1), at(i), prev);
        if (prev) {
          if (n < kMaxIntervals) out[n][0] = open, out[n][1] = e, ++n;
        } else {
          open = e;
        }
        prev = cur;
      }
    }
    if (prev && n < kMaxIntervals) out[n][0] = open, out[n][1] = hi, ++n;
    // The seed (a point known to be the likeliest inside, e.g. the envelope's turn): when it
    // is inside but between grid points that are not, its interval by bisection to both
    // sides (a set narrower than the grid's spacing is found so).
    if (seed >= lo && seed <= hi && n < kMaxIntervals) {
      for (int i = 0; i < n; ++i) {
        if (seed >= out[i][0] && seed <= out[i][1]) return n;
      }
      if (inside(seed)) {
        const double cell = (hi - lo) / kGrid;
        const double l = std::max(lo, seed - cell), r = std::min(hi, seed + cell);
        out[n][0] = inside(l) ? l : edge(seed, l, true);
        out[n][1] = inside(r) ? r : edge(seed, r, true);
        ++n;
      }
    }
    return n;
  }

  // The acceleration with which the motion turns (v = 0) at the envelope's extremum: the
  // fastest turn from s towards limit upper (forwards; for the arrival at s, backwards in
  // time: the state (p, -v, a)). NaN when s does not head that way.
  double envelope_turn(const State& s, bool upper) const noexcept {
    const double j = d_.limits.j_max;
    if (!(j > 0.0 && j < kInf)) return std::nan("");
    // Mirror the lower side onto the upper one.
    const double sg = upper ? 1.0 : -1.0;
    const double v = sg * s.v, a = sg * s.a;
    const double cap = std::min(upper ? d_.limits.a_min : -d_.limits.a_max, a);
    const double disc = a * a + 2.0 * j * v;
    if (disc < 0.0) return std::nan("");
    const double t = (a + std::sqrt(disc)) / j;  // v(t) = v + a t - j t^2 / 2 = 0
    if (!(t >= 0.0)) return std::nan("");
    const double t1 = (a - cap) / j;
    const double a_turn = t <= t1 ? a - j * t : cap;
    return sg * a_turn;
  }

  // The accelerations of the touch states at limit upper (touch_range) that the start reaches
  // by a time-optimal piece inside (start_set), or from which such a piece reaches the target
  // (target_set): computed once per search (the one- and two-touch families share them).
  struct PieceSet {
    bool known{false};
    int n{0};
    double set[kMaxIntervals][2];
  };
  const PieceSet& start_set(bool upper) const noexcept { return piece_set(upper, true); }
  const PieceSet& target_set(bool upper) const noexcept { return piece_set(upper, false); }
  const PieceSet& piece_set(bool upper, bool from_start) const noexcept {
    PieceSet& ps = (from_start ? start_sets_ : target_sets_)[upper ? 0 : 1];
    if (!ps.known) {
      double a_from, a_to;
      touch_range(d_, upper, a_from, a_to);
      ps.n = inside_intervals(
          a_from, a_to,
          [&](double a) {
            double t;
            return from_start ? piece_inside(d_.current, touch_state(upper, a), t)
                              : piece_inside(touch_state(upper, a), d_.target, t);
          },
          ps.set, envelope_turn(from_start ? d_.current : reversed(d_.target), upper));
      ps.known = true;
    }
    return ps;
  }

  // The touch family's best: on each interval where both pieces stay inside, its ends and
  // golden sections between them.
  void touch_family(bool upper, Best& best) const noexcept {
    const PieceSet& second_set = target_set(upper);
    if (second_set.n == 0) return;
    const PieceSet& first_set = start_set(upper);
    const int n1 = first_set.n, n2 = second_set.n;
    const auto& first = first_set.set;
    const auto& second = second_set.set;
    auto f = [&](double x) { return touch(upper, x, best); };
    for (int i = 0; i < n1; ++i) {
      for (int k = 0; k < n2; ++k) {
        const double lo = std::max(first[i][0], second[k][0]);
        const double hi = std::min(first[i][1], second[k][1]);
        if (!(lo <= hi)) continue;
        f(lo);
        f(hi);
        double a;
        if (hi > lo) golden(lo, hi, f, a);
      }
    }
  }

  // Two touches, first at one limit then at the other: the first piece's and the last
  // piece's inside sets as above, a grid on each pair of them, then alternating golden
  // sections around the best grid point.
  // The earliest time at which the velocity from s can be zero (jerk against it, the
  // acceleration bound held): 0 at rest in velocity, 0 where unknown.
  double earliest_stop(const State& s) const noexcept {
    const double j = d_.limits.j_max;
    if (s.v == 0.0 || !(j > 0.0) || !std::isfinite(j)) return 0.0;
    const double sg = s.v > 0.0 ? 1.0 : -1.0;
    Profile pre;
    State turn;
    return run_to_turn(s, -sg * j, 0.0, -sg * j, pre, turn) ? pre.duration() : 0.0;
  }

  // The earliest time at which the position from s can be q: the motion with the most jerk
  // towards q (the acceleration bound held, the velocity bound not looked at) bounds every
  // motion's position; its first time at q (bisection). 0 where unknown.
  double earliest_reach(const State& s, double q) const noexcept {
    const Limits& l = d_.limits;
    const double j = l.j_max;
    if (!(j > 0.0) || !std::isfinite(j) || q == s.p) return 0.0;
    const double sg = q > s.p ? 1.0 : -1.0;
    const State m{sg * s.p, sg * s.v, sg * s.a};  // mirrored: q above
    const double cap = std::max(sg > 0.0 ? l.a_max : -l.a_min, m.a);
    if (!std::isfinite(cap)) return 0.0;
    const double t1 = (cap - m.a) / j;
    const State x1 = integrate(m, j, t1);
    auto p_at = [&](double t) {
      return t <= t1 ? integrate(m, j, t).p : integrate(x1, 0.0, t - t1).p;
    };
    const double goal = sg * q;
    // Where the envelope's position rises: its velocity v + a t + j t^2 / 2 (then linear with
    // slope cap > 0) is negative between the roots r1 < r2 (r2 past the ramp: the linear
    // part's zero). The first time at q lies where it rises, and before it the position stays
    // below q: with v > 0 and a dip below zero, on the first rise if the position there
    // reaches q, else after the dip.
    double lo = 0.0, first_rise_end = kInf;
    const double disc = m.a * m.a - 2.0 * j * m.v;
    if (disc >= 0.0) {
      const double r = std::sqrt(disc);
      const double r1 = (-m.a - r) / j, r2 = (-m.a + r) / j;
      double t_up = r2;
      if (r2 > t1) {
        const State e = integrate(m, j, t1);
        t_up = e.v < 0.0 ? t1 - e.v / cap : t1;
      }
      if (m.v > 0.0 && r1 > 0.0 && r1 <= t1) {
        if (p_at(r1) >= goal) {
          first_rise_end = r1;
        } else {
          lo = t_up;
        }
      } else if (m.v <= 0.0 && t_up > 0.0) {
        lo = t_up;
      }
    }
    double hi = first_rise_end;
    if (!std::isfinite(hi)) {
      hi = std::max({1e-9, t1, 2.0 * lo});
      for (int i = 0; i < 200 && p_at(hi) < goal; ++i) hi *= 2.0;
      if (p_at(hi) < goal) return 0.0;
    }
    if (!(p_at(lo) < goal)) return lo;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (lo + hi);
      (p_at(mid) < goal ? lo : hi) = mid;
    }
    return lo;
  }

  // The shortest time in which a double integrator (|a| <= a, no jerk bound, no velocity
  // bound) moves by d from velocity v to rest: a lower bound of any jerk-limited motion's.
  static double rest_time_bound(double d, double v, double a) noexcept {
    if (!(a > 0.0) || !std::isfinite(a)) return 0.0;
    if (d < 0.0) d = -d, v = -v;  // towards positive d
    const double stop = v * v / (2.0 * a);
    if (v >= 0.0 && stop <= d) return (-v + 2.0 * std::sqrt(0.5 * v * v + a * d)) / a;
    if (v >= 0.0) return v / a + 2.0 * std::sqrt((stop - d) / a);  // overshoot, come back
    return -v / a + 2.0 * std::sqrt((d + stop) / a);               // stop first, then rest to rest
  }

  // The first piece (start to the touch at a0) and the last (the touch at a1 to the target)
  // depend on one coordinate each: planned once per grid line (and per golden-section line),
  // only the middle piece for each pair.
  void two_touch_family(bool upper_first, Best& best) const noexcept {
    // A lower bound of every chain of the family (below): a best found already within it
    // cannot be beaten, and the family is not searched.
    if (best.found()) {
      const Limits& l = d_.limits;
      const double W = l.p_max - l.p_min;
      const double v_bound = std::max(l.v_max, -l.v_min), a_bound = std::max(l.a_max, -l.a_min);
      // The first and last pieces: at least the double integrator's time (|a| <= a_bound, any
      // jerk) from the start to rest at the first limit, and from rest at the second limit
      // to the target (backwards: from the target's reversed velocity).
      const double l1 = upper_first ? l.p_max : l.p_min, l2 = upper_first ? l.p_min : l.p_max;
      // Between the touches (v = 0 at both, a free): |a| <= a_bound moves at most
      // a_bound T^2 / 4, |j| <= j at most j T^3 / 12 (a falling linearly from j T / 2 to
      // -j T / 2), |v| <= v_bound at most v_bound T.
      const double middle = std::max({W / v_bound, 2.0 * std::sqrt(W / a_bound),
                                      l.j_max > 0.0 ? std::cbrt(12.0 * W / l.j_max) : 0.0});
      // And each at least until its velocity can be zero (the start's fastest turn, forwards;
      // the target's, backwards).
      const double head = std::max({rest_time_bound(l1 - d_.current.p, d_.current.v, a_bound),
                                    earliest_stop(d_.current), earliest_reach(d_.current, l1)});
      const double tail =
          std::max({rest_time_bound(l2 - d_.target.p, -d_.target.v, a_bound),
                    earliest_stop(reversed(d_.target)), earliest_reach(reversed(d_.target), l2)});
      const double lower = head + middle + tail;
      if (best.T <= lower) return;
    }
    const PieceSet& first_set = start_set(upper_first);
    if (first_set.n == 0) return;
    const PieceSet& last_set = target_set(!upper_first);
    if (last_set.n == 0) return;
    const int n1 = first_set.n, n3 = last_set.n;
    const auto& first = first_set.set;
    const auto& last = last_set.set;
    auto head_of = [&](double a0, Profile& p) {
      double t;
      return arc(d_.current, touch_state(upper_first, a0), p, t);
    };
    auto tail_of = [&](double a1, Profile& p) {
      double t;
      return arc(touch_state(!upper_first, a1), d_.target, p, t);
    };
    auto eval = [&](const Profile& head, const Profile& tail) {
      return chain(nullptr, 0, best, &head, &tail);
    };
    auto eval_at = [&](double a0, double a1) {
      Profile head, tail;
      return head_of(a0, head) && tail_of(a1, tail) ? eval(head, tail) : kInf;
    };
    constexpr int kGrid = 6;
    Profile heads[kGrid + 1], tails[kGrid + 1];
    bool head_ok[kGrid + 1], tail_ok[kGrid + 1];
    for (int i = 0; i < n1; ++i) {
      for (int k = 0; k < n3; ++k) {
        const double lo[2] = {first[i][0], last[k][0]}, hi[2] = {first[i][1], last[k][1]};
        double t_best = kInf, arg[2] = {lo[0], lo[1]};
        for (int u = 0; u <= kGrid; ++u) {
          head_ok[u] = head_of(lo[0] + (hi[0] - lo[0]) * u / kGrid, heads[u]);
          tail_ok[u] = tail_of(lo[1] + (hi[1] - lo[1]) * u / kGrid, tails[u]);
        }
        for (int u = 0; u <= kGrid; ++u) {
          if (!head_ok[u]) continue;
          for (int w = 0; w <= kGrid; ++w) {
            if (!tail_ok[w]) continue;
            const double t = eval(heads[u], tails[w]);
            if (t < t_best) {
              t_best = t;
              arg[0] = lo[0] + (hi[0] - lo[0]) * u / kGrid;
              arg[1] = lo[1] + (hi[1] - lo[1]) * w / kGrid;
            }
          }
        }
        if (!(t_best < kInf)) continue;
        const double cell[2] = {(hi[0] - lo[0]) / kGrid, (hi[1] - lo[1]) / kGrid};
        for (int round = 0; round < 2; ++round) {
          double a;
          Profile fixed;
          if (tail_of(arg[1], fixed) &&
              golden(
                  std::max(lo[0], arg[0] - cell[0]), std::min(hi[0], arg[0] + cell[0]),
                  [&](double x) {
                    Profile head;
                    return head_of(x, head) ? eval(head, fixed) : kInf;
                  },
                  a) < t_best) {
            arg[0] = a;
            t_best = eval_at(arg[0], arg[1]);
          }
          if (head_of(arg[0], fixed) &&
              golden(
                  std::max(lo[1], arg[1] - cell[1]), std::min(hi[1], arg[1] + cell[1]),
                  [&](double x) {
                    Profile tail;
                    return tail_of(x, tail) ? eval(fixed, tail) : kInf;
                  },
                  a) < t_best) {
            arg[1] = a;
            t_best = eval_at(arg[0], arg[1]);
          }
        }
      }
    }
  }

  // Stop family: fastest to rest from the start, at rest to the target's reversed stop
  // point, the target's fastest arrival from rest there.
  void stop_family(Best& best) const noexcept {
    const State rest_start = stop_point(d_.current, false);
    const State rest_target = stop_point(d_.target, true);
    Profile a, b, c, ab, abc;
    double ta, tb, tc;
    if (!fastest(d_, d_.current, rest_start, a, ta) || !inside(a)) return;
    if (!fastest(d_, a.final_state(), rest_target, b, tb) || !inside(b)) return;
    if (!join(a, b, 0.0, ab)) return;
    if (!fastest(d_, ab.final_state(), d_.target, c, tc) || !inside(c)) return;
    if (!join(ab, c, 0.0, abc)) return;
    offer(abc, best);
  }

  // Where the fastest stop to rest from s ends (backwards: where the fastest arrival at s from
  // rest starts), clamped into the limits.
  State stop_point(const State& s, bool backwards) const noexcept {
    const double j = d_.limits.j_max;
    // Forwards: bring v to 0 with a ramp to the acceleration bound; in closed form via the
    // profile of the plan to "rest anywhere": the velocity interface to (0, 0).
    DofProblem p = unlimited(d_);
    p.interface = Interface::Velocity;
    p.current = backwards ? State{s.p, -s.v, s.a} : s;
    p.target = {0.0, 0.0, 0.0};
    if (backwards) {
      // Time reversed: the velocity bounds mirror; the acceleration bounds stay.
      p.limits.v_max = -d_.limits.v_min;
      p.limits.v_min = -d_.limits.v_max;
    }
    Profile out;
    (void)j;
    if (!plan_alone(p, out)) return {s.p, 0.0, 0.0};
    const State e = out.final_state();
    double p_end = backwards ? s.p - (e.p - s.p) : e.p;
    p_end = std::clamp(p_end, d_.limits.p_min, d_.limits.p_max);
    return {p_end, 0.0, 0.0};
  }

  // Step 2's profiles at the start of each feasible interval after the minimum.
  void interval_starts(Best& best) const noexcept {
    DofWork scratch;
    Profile probe;
    DofProblem p = unlimited(d_);
    // Only the set is wanted: profile_of_duration fills it before it refuses a negative T.
    (void)profile_of_duration(p, 0, -1.0, probe, scratch);
    FeasibleDurations set = scratch;
    for (std::size_t i = 1; i < set.size(); ++i) {
      Profile pr;
      DofWork s2;
      if (!is_error(profile_of_duration(p, 0, set[i].lo, pr, s2))) offer(pr, best);
    }
  }

  // The DOF's shortest motion inside found among the families.
  void minimum(Best& best, const Range& left) const noexcept {
    interval_starts(best);
    if (left.hi > d_.limits.p_max) touch_family(true, best);
    if (left.lo < d_.limits.p_min) touch_family(false, best);
    if (!best.found()) {
      // The motion may have to touch the other limit as well.
      if (left.hi <= d_.limits.p_max && d_.limits.p_max < kInf) touch_family(true, best);
      if (left.lo >= d_.limits.p_min && d_.limits.p_min > -kInf) touch_family(false, best);
    }
    if (std::isfinite(d_.limits.p_max) && std::isfinite(d_.limits.p_min)) {
      two_touch_family(true, best);
      two_touch_family(false, best);
    }
    stop_family(best);
  }

  // ---- The decision: does any motion inside exist? -----------------------------------
  //
  // Every motion is a chain of monotone arcs (velocity of one sign) between turn states
  // (q, 0, a) (a <= 0 at a maximum, a >= 0 at a minimum); a monotone arc stays between its
  // end positions, so only the turns must lie inside. For existence the turns may be moved
  // to the limits (a monotone arc can be made longer, by a cruise), so a motion exists iff
  //  (0) a monotone arc goes from the start to the target; or
  //  (1) one turn at a limit: x0 -> X(limit, a) -> target, for some a; or
  //  (2) the first turn s and the last turn e each allow an arc to the opposite limit:
  //      from a turn with |a| = alpha every motion passes rho(alpha) = 2 alpha^3 / (3 j^2)
  //      beyond it before it can turn again (the envelope a >= -alpha + j t from the turn),
  //      so with rho < W = p_max - p_min for both, the turns' |a| can shrink turn by turn
  //      to rest (the ladder below), rest moves anywhere inside, and the reversed ladder
  //      reaches e. With rho(s) > W for every first turn s (or for every last one), no arc
  //      after it can turn again inside, so only (0) and (1) remain.
  // The turn sets are found on the turn accelerations' range (a grid, the envelope's turn
  // as a seed, edges by bisection), each arc decided by the solver. Starts and targets whose
  // first turn is forced at once (v and a of opposite signs, a^2 > 2 j |v|: the turn cannot
  // be moved to the limit) are not covered by the proof.
  enum class Decision { Feasible, Infeasible, Undecided };

  static double rho(double alpha, double j) noexcept {
    return 2.0 * alpha * alpha * alpha / (3.0 * j * j);
  }

  bool forced_turn(const State& s) const noexcept {
    const double j = d_.limits.j_max;
    return s.v != 0.0 && s.a * s.v < 0.0 &&
           s.a * s.a > 2.0 * j * std::abs(s.v) * (1.0 - kForcedTurnMargin);
  }

  // The velocity from s must pass its bound (v_max, or v_min) whatever the jerk.
  bool must_brake(const State& s) const noexcept {
    const double j = d_.limits.j_max;
    const double peak = s.v + std::copysign(s.a * s.a / (2.0 * j), s.a);
    return (s.a > 0.0 && peak > d_.limits.v_max) || (s.a < 0.0 && peak < d_.limits.v_min);
  }

  // The smallest |a| of the turn states on side upper inside the intervals (NaN: none).
  static double smallest(const double (*set)[2], int n) noexcept {
    double best = kInf;
    for (int i = 0; i < n; ++i) {
      const double m = set[i][0] <= 0.0 && set[i][1] >= 0.0
                           ? 0.0
                           : std::min(std::abs(set[i][0]), std::abs(set[i][1]));
      best = std::min(best, m);
    }
    return best;
  }

  // A point of the intervals with the smallest |a|.
  static double smallest_point(const double (*set)[2], int n) noexcept {
    double best = kInf, arg = std::nan("");
    for (int i = 0; i < n; ++i) {
      for (double a : {set[i][0], set[i][1]}) {
        if (std::abs(a) < best) best = std::abs(a), arg = a;
      }
      if (set[i][0] <= 0.0 && set[i][1] >= 0.0) return 0.0;
    }
    return arg;
  }

  // Rest far on an unlimited side: where the fastest stop from s ends, pushed further.
  State far_rest(const State& s, bool upper, int k) const noexcept {
    const State stop = stop_point_free(s);
    const double scale = 1.0 + std::abs(stop.p - s.p) + std::abs(s.p);
    const double p = upper ? std::max(stop.p, s.p) : std::min(stop.p, s.p);
    return {p + (upper ? 1.0 : -1.0) * scale * (k == 0 ? 0.0 : std::ldexp(1.0, 2 * k - 2)), 0.0,
            0.0};
  }

  // The ladder from turn x (on side upper, or rest) to rest: turns on alternating sides
  // with shrinking |a| until an arc reaches rest; forwards (x first) or backwards (x last,
  // the arcs run into x). Appends the states after x (forwards) or before x (backwards,
  // nearest x last) to xs; false when it does not get there.
  bool ladder(State x, bool upper, bool forwards, State* xs, int& k, int capacity) const noexcept {
    State found[8];
    int m = 0;
    for (int step = 0; step < 8; ++step) {
      const bool other = !upper;  // the next arc heads to the other side
      const double limit = other ? d_.limits.p_max : d_.limits.p_min;
      Profile pr;
      double t;
      auto ok = [&](const State& y) { return forwards ? arc(x, y, pr, t) : arc(y, x, pr, t); };
      State rest;
      bool done = false;
      if (std::isfinite(limit)) {
        rest = {limit, 0.0, 0.0};
        done = ok(rest);
      } else {
        for (int i = 0; i < 4 && !done; ++i) {
          rest = far_rest(forwards ? x : reversed(x), forwards ? other : other, i);
          done = ok(rest);
        }
      }
      if (done) {
        found[m++] = rest;
        break;
      }
      if (!std::isfinite(limit)) return false;
      // The next turn on the other side with the smallest |a| that an arc reaches.
      double a_from, a_to;
      touch_range(d_, other, a_from, a_to);
      const double a_far = other ? a_from : a_to;  // the largest |a|
      constexpr int kGrid = 32;
      double prev = 0.0, hit = std::nan("");
      for (int i = 1; i <= kGrid; ++i) {
        const double a = a_far * i / kGrid;
        if (ok({limit, 0.0, a})) {
          double l = prev, r = a;  // ok(r), not ok(l)
          for (int it = 0; it < 40; ++it) {
            const double mid = 0.5 * (l + r);
            (ok({limit, 0.0, mid}) ? r : l) = mid;
          }
          hit = r;
          break;
        }
        prev = a;
      }
      if (std::isnan(hit)) return false;
      x = {limit, 0.0, hit};
      found[m++] = x;
      upper = other;
      if (m == 8) return false;
    }
    if (k + m > capacity) return false;
    if (forwards) {
      for (int i = 0; i < m; ++i) xs[k++] = found[i];
    } else {
      for (int i = m - 1; i >= 0; --i) xs[k++] = found[i];
    }
    return true;
  }

  // Where the fastest stop from s ends (position limits not looked at).
  State stop_point_free(const State& s) const noexcept {
    DofProblem p = unlimited(d_);
    p.interface = Interface::Velocity;
    p.current = s;
    p.target = {0.0, 0.0, 0.0};
    Profile out;
    if (!plan_alone(p, out)) return {s.p, 0.0, 0.0};
    return {out.final_state().p, 0.0, 0.0};
  }

  // The first s in (0, t] at which the velocity from x under jerk j is zero (NaN: none).
  static double first_stop(const State& x, double j, double t) noexcept {
    double best = std::nan("");
    auto take = [&](double s) {
      if (s > 0.0 && s <= t && !(s >= best)) best = s;
    };
    if (j == 0.0) {
      if (x.a != 0.0) take(-x.v / x.a);
      return best;
    }
    const double disc = x.a * x.a - 2.0 * j * x.v;
    if (disc < 0.0) return best;
    const double q = -(x.a + std::copysign(std::sqrt(disc), x.a));
    if (q != 0.0) {
      take(q / j);
      take(2.0 * x.v / q);
    }
    return best;
  }

  // The motion from s with jerk j1 for t1, then j2 (each held at zero once the acceleration
  // reaches its bound that way) until the velocity is zero: its segments in pre, the state
  // there in turn (v = 0). False when the velocity does not reach zero.
  bool run_to_turn(const State& s, double j1, double t1, double j2, Profile& pre,
                   State& turn) const noexcept {
    const double a_hi = std::max(d_.limits.a_max, s.a), a_lo = std::min(d_.limits.a_min, s.a);
    pre.reset(s);
    State x = s;
    const double jerks[2] = {j1, j2}, times[2] = {t1, kInf};
    for (int phase = 0; phase < 2; ++phase) {
      double rem = times[phase];
      for (int it = 0; it < 3 && rem > 0.0; ++it) {
        const double j = (jerks[phase] > 0.0 && x.a < a_hi) || (jerks[phase] < 0.0 && x.a > a_lo)
                             ? jerks[phase]
                             : 0.0;
        double seg = rem;
        if (j != 0.0) seg = std::min(rem, ((j > 0.0 ? a_hi : a_lo) - x.a) / j);
        const double stop = first_stop(x, j, seg);
        if (!std::isnan(stop)) {
          if (!pre.push(stop, j)) return false;
          turn = integrate(x, j, stop);
          turn.v = 0.0;
          return true;
        }
        if (!std::isfinite(seg) || !pre.push(seg, j)) return false;
        x = integrate(x, j, seg);
        rem -= seg;
      }
    }
    return false;
  }

  // The forced turns (v and a of opposite signs, a^2 > 2 j |v|: whatever the jerk, the
  // velocity reaches zero) from s, sampled on the two one-switch families between the fastest
  // turn (jerk against the velocity, the acceleration bound held) and the latest (jerk with
  // it), each switch at kForcedPoints + 1 points of its range; those inside the position
  // limits in pres (the motion up to the turn) and turns. Returns how many.
  static constexpr int kForcedPoints = 16;
  static constexpr int kForcedCapacity = 2 * (kForcedPoints + 1);
  // A sampled forced turn: its jerks and switch (run_to_turn replans the motion up to it, so
  // that only these few numbers are kept per sample) and the turn state.
  struct ForcedTurn {
    double j1, t1, j2;
    State turn;
  };
  int forced_turns(const State& s, int points, ForcedTurn* turns) const noexcept {
    const double sg = s.v > 0.0 ? 1.0 : -1.0;
    const double j = d_.limits.j_max;
    Profile pre;
    State turn;
    double t_relax = 0.0, t_brake = 0.0;
    if (run_to_turn(s, sg * j, 0.0, sg * j, pre, turn)) t_relax = pre.duration();
    if (run_to_turn(s, -sg * j, 0.0, -sg * j, pre, turn)) t_brake = pre.duration();
    int n = 0;
    for (int family = 0; family < 2; ++family) {
      for (int i = 0; i <= points; ++i) {
        const double f = static_cast<double>(i) / points;
        const ForcedTurn ft = family == 0 ? ForcedTurn{sg * j, f * t_relax, -sg * j, {}}
                                          : ForcedTurn{-sg * j, f * t_brake, sg * j, {}};
        if (!run_to_turn(s, ft.j1, ft.t1, ft.j2, pre, turn) || turn.p > d_.limits.p_max ||
            turn.p < d_.limits.p_min) {
          continue;
        }
        turns[n] = ft;
        turns[n].turn = turn;
        ++n;
      }
    }
    return n;
  }

  // The forced piece at the target forwards in time: pre (computed backwards from the
  // target's reversed state) reversed, its segments in reverse order with the jerk negated,
  // from the turn (v = 0: the same state both ways) on.
  static bool forwards_of(const Profile& pre, const State& turn, Profile& out) noexcept {
    out.reset(turn);
    for (std::size_t k = pre.size(); k-- > 0;) {
      if (!out.push(pre[k].duration, -pre[k].jerk)) return false;
    }
    return true;
  }

  // A forced first turn (at_start) or last turn (at_target, seen backwards in time) cannot be
  // moved to a limit; the motions through it that go on monotonically (to the target, from
  // the start, or between the two forced turns when both are) are tried on the sampled forced
  // turns. A motion found is offered; true when one is inside.
  bool forced_direct(bool at_start, bool at_target, Best& best) const noexcept {
    const int points = at_start && at_target ? kForcedPoints / 2 : kForcedPoints;
    ForcedTurn fs[kForcedCapacity], fe[kForcedCapacity];
    const State rt = reversed(d_.target);
    const int ns = at_start ? forced_turns(d_.current, points, fs) : 0;
    const int ne = at_target ? forced_turns(rt, points, fe) : 0;
    const int dir_s = d_.current.v > 0.0 ? -1 : 1;  // after the first turn
    const int dir_e = rt.v > 0.0 ? 1 : -1;          // before the last turn (forwards)
    Profile pre, arc_profile, first, last, joined, all;
    State turn;
    double t;
    // The motion up to a forced turn at the start, and from one at the target to it.
    auto head = [&](const ForcedTurn& f) {
      return run_to_turn(d_.current, f.j1, f.t1, f.j2, first, turn);
    };
    auto tail = [&](const ForcedTurn& f) {
      return run_to_turn(rt, f.j1, f.t1, f.j2, pre, turn) && forwards_of(pre, f.turn, last);
    };
    for (int i = 0; i < ns; ++i) {
      if (monotone(fs[i].turn, d_.target, dir_s, arc_profile, t) && head(fs[i]) &&
          join(first, arc_profile, 0.0, joined)) {
        offer(joined, best);
        if (best.found()) return true;
      }
    }
    for (int k = 0; k < ne; ++k) {
      if (monotone(d_.current, fe[k].turn, dir_e, arc_profile, t) && tail(fe[k]) &&
          join(arc_profile, last, 0.0, joined)) {
        offer(joined, best);
        if (best.found()) return true;
      }
    }
    if (at_start && at_target && dir_s == dir_e) {
      for (int k = 0; k < ne; ++k) {
        if (!tail(fe[k])) continue;
        for (int i = 0; i < ns; ++i) {
          if (monotone(fs[i].turn, fe[k].turn, dir_s, arc_profile, t) && head(fs[i]) &&
              join(first, arc_profile, 0.0, joined) && join(joined, last, 0.0, all)) {
            offer(all, best);
            if (best.found()) return true;
          }
        }
      }
    }
    return false;
  }

  Decision decide(Best& best, int& limit) const noexcept {
    struct Cruise {
      bool& flag;
      explicit Cruise(bool& f) noexcept : flag(f) { flag = true; }
      ~Cruise() { flag = false; }
    } cruise(cruise_);
    const Limits& l = d_.limits;
    const double j = l.j_max;
    if (!(j > 0.0 && j < kInf && l.a_max > 0.0 && l.a_max < kInf && l.a_min < 0.0 &&
          l.a_min > -kInf)) {
      return Decision::Undecided;
    }
    Profile pr;
    double t;
    // (0) one monotone arc.
    for (int dir : {1, -1}) {
      if (monotone(d_.current, d_.target, dir, pr, t)) {
        offer(pr, best);
        if (best.found()) return Decision::Feasible;
      }
    }
    // The sets on the whole acceleration range: a start or target whose velocity must pass
    // its bound (a brake) turns with an |a| beyond sqrt(2 j v_bound), which touch_range leaves
    // out. E first: S is needed only on a side with E (for (1)) or when E leads to rest (2).
    double S[2][kMaxIntervals][2], E[2][kMaxIntervals][2];
    int nS[2] = {0, 0}, nE[2] = {0, 0};
    // The touch accelerations at one limit (a_min..0 at the upper, 0..a_max at the lower)
    // that the start reaches by a piece inside (from_start), or from which one reaches the target.
    auto whole_range_set = [&](bool upper, bool from_start, double(*out)[2]) {
      return inside_intervals(
          upper ? l.a_min : 0.0, upper ? 0.0 : l.a_max,
          [&](double a) {
            double t1;
            return from_start ? piece_inside(d_.current, touch_state(upper, a), t1)
                              : piece_inside(touch_state(upper, a), d_.target, t1);
          },
          out, envelope_turn(from_start ? d_.current : reversed(d_.target), upper), kDecisionGrid,
          kDecisionHalvings);
    };
    for (int side = 0; side < 2; ++side) {
      const bool upper = side == 0;
      if (!std::isfinite(upper ? l.p_max : l.p_min)) continue;
      nE[side] = whole_range_set(upper, false, E[side]);
    }
    // (2) through rest: the first turn with the smallest |a| (a start heading to an
    // unlimited side comes to rest there), and the last one likewise.
    const double W = l.p_max - l.p_min;
    const bool start_rest = d_.current.v == 0.0 && d_.current.a == 0.0;
    const bool target_rest = d_.target.v == 0.0 && d_.target.a == 0.0;
    const int dep = d_.current.v != 0.0 ? (d_.current.v > 0 ? 1 : -1)
                                        : (d_.current.a > 0 ? 1 : (d_.current.a < 0 ? -1 : 0));
    const int arr = d_.target.v != 0.0 ? (d_.target.v > 0 ? 1 : -1)
                                       : (d_.target.a < 0 ? 1 : (d_.target.a > 0 ? -1 : 0));
    // A turn with |a| = alpha at a limit: the velocity after it (a first turn) or before it (a
    // last one) passes alpha^2 / (2 j) unless the target (the start) lies within alpha / j of
    // it, which (1) covers, so only a turn with alpha^2 <= 2 j |v bound| on that side leads on
    // to (comes from) another turn or rest. Those are preferred; among them the smallest |a|.
    auto fits = [&](double alpha, int side, bool after) {
      const double vb = (side == 0) == after ? -l.v_min : l.v_max;
      return alpha * alpha <= 2.0 * j * vb * (1.0 + kForcedTurnMargin);
    };
    double alpha_s = kInf, alpha_e = kInf;
    int side_s = -1, side_e = -1;
    bool fits_s = false, fits_e = false;
    for (int side = 0; side < 2; ++side) {
      if (nE[side] > 0) {
        const double m = smallest(E[side], nE[side]);
        const bool f = fits(m, side, false);
        if ((f && !fits_e) || (f == fits_e && m < alpha_e)) alpha_e = m, side_e = side, fits_e = f;
      }
    }
    const bool free_start =
        start_rest || (dep > 0 && !std::isfinite(l.p_max)) || (dep < 0 && !std::isfinite(l.p_min));
    const bool free_target =
        target_rest || (arr > 0 && !std::isfinite(l.p_min)) || (arr < 0 && !std::isfinite(l.p_max));
    const bool via_rest_e = free_target || (fits_e && rho(alpha_e, j) < W);
    for (int side = 0; side < 2; ++side) {
      const bool upper = side == 0;
      if (!std::isfinite(upper ? l.p_max : l.p_min) || (nE[side] == 0 && !via_rest_e)) continue;
      nS[side] = whole_range_set(upper, true, S[side]);
      // (1) one turn: where both sets overlap.
      for (int i = 0; i < nS[side]; ++i) {
        for (int k = 0; k < nE[side]; ++k) {
          const double lo = std::max(S[side][i][0], E[side][k][0]);
          const double hi = std::min(S[side][i][1], E[side][k][1]);
          if (!(lo <= hi)) continue;
          for (double a : {0.5 * (lo + hi), lo, hi}) {
            touch(upper, a, best);
            if (best.found()) return Decision::Feasible;
          }
        }
      }
      if (nS[side] > 0) {
        const double m = smallest(S[side], nS[side]);
        const bool f = fits(m, side, true);
        if ((f && !fits_s) || (f == fits_s && m < alpha_s)) alpha_s = m, side_s = side, fits_s = f;
      }
    }
    const bool via_rest_s = free_start || (fits_s && rho(alpha_s, j) < W);
    if (via_rest_s && via_rest_e) {
      constexpr int kCap = 20;
      State xs[kCap];
      int k = 0;
      bool ok = true;
      // From the start to rest.
      if (start_rest) {
        // x0 is at rest already.
      } else if (free_start && (side_s < 0 || !(fits_s && rho(alpha_s, j) < W))) {
        bool done = false;
        for (int i = 0; i < 4 && !done; ++i) {
          const State r = far_rest(d_.current, dep > 0, i);
          done = piece_inside(d_.current, r, t);
          if (done) xs[k++] = r;
        }
        ok = done;
      } else {
        const bool upper = side_s == 0;
        const State s = touch_state(upper, smallest_point(S[side_s], nS[side_s]));
        xs[k++] = s;
        if (s.a != 0.0) ok = ladder(s, upper, true, xs, k, kCap);
      }
      // From rest to the target (built backwards).
      State tail[kCap];
      int kt = 0;
      if (ok && !target_rest) {
        if (free_target && (side_e < 0 || !(fits_e && rho(alpha_e, j) < W))) {
          bool done = false;
          for (int i = 0; i < 4 && !done; ++i) {
            const State r = far_rest(reversed(d_.target), arr < 0, i);
            done = piece_inside(r, d_.target, t);
            if (done) tail[kt++] = r;
          }
          ok = done;
        } else {
          const bool upper = side_e == 0;
          const State e = touch_state(upper, smallest_point(E[side_e], nE[side_e]));
          if (e.a != 0.0) ok = ladder(e, upper, false, tail, kt, kCap - 1);
          if (ok) tail[kt++] = e;
        }
      }
      if (ok && k + kt <= kCap) {
        for (int i = 0; i < kt; ++i) {
          // Two equal rest states in a row (the same limit): one of them.
          if (k > 0 && tail[i].p == xs[k - 1].p && tail[i].v == 0.0 && tail[i].a == 0.0 &&
              xs[k - 1].a == 0.0) {
            continue;
          }
          xs[k++] = tail[i];
        }
        chain(xs, k, best);
        if (best.found()) return Decision::Feasible;
      }
      return Decision::Undecided;
    }
    // Neither (0), (1) nor (2): infeasible, unless the proof does not cover the problem.
    // A forced first (or last) turn cannot be moved to a limit; every other turn can, so the
    // argument holds once the motions through the forced turn straight on to the target (or
    // from the start, or between both forced turns) are excluded.
    const bool forced_start = forced_turn(d_.current);
    const bool forced_target = forced_turn(reversed(d_.target));
    if ((forced_start || forced_target) && forced_direct(forced_start, forced_target, best)) {
      return Decision::Feasible;
    }
    // Nor a start whose velocity must pass its bound (a brake): it may turn with an |a| that
    // only a velocity beyond the bound leads to, which the arcs (planned inside the velocity
    // limits after the brake) do not reach.
    if (must_brake(d_.current)) return Decision::Undecided;
    // The limit named: the one a first (or last) turn passes, or the one it cannot turn at.
    // (S is not searched where E does not lead on, so E names it first then.)
    if (!via_rest_e) {
      limit = side_e < 0 ? (arr <= 0 ? 1 : -1) : (side_e == 0 ? -1 : 1);
    } else {
      limit = side_s < 0 ? (dep >= 0 ? 1 : -1) : (side_s == 0 ? -1 : 1);
    }
    return Decision::Infeasible;
  }

  // The decision with a brake at the start: a start whose velocity must pass its bound (or
  // lies outside the velocity or acceleration limits) begins with the generator's brake
  // pre-profile, which depends on the start and the kinematic limits only. A brake that leaves
  // the position limits is an error (limit named); else the decision runs from where the brake
  // ends (a start inside the kinematic limits), and a motion found is the brake followed by it.
  // A far limit (more than kFarLimitFactor times the ends' scale away, such as 1e300 for
  // "none") is decided as none: a problem without a motion inside under the wider limits has
  // none under the given ones either, and every motion found is checked against the given
  // limits (offer).
  Decision decide_from_start(Best& best, int& limit) const noexcept {
    DofProblem wide = d_;
    const double ends = std::max({1.0, std::abs(d_.current.p), std::abs(d_.target.p)});
    if (wide.limits.p_max > kFarLimitFactor * ends) wide.limits.p_max = kInf;
    if (wide.limits.p_min < -kFarLimitFactor * ends) wide.limits.p_min = -kInf;
    if (wide.limits.p_max != d_.limits.p_max || wide.limits.p_min != d_.limits.p_min) {
      const Search w(wide);
      Best found;
      const Decision decision = w.decide_from_start(found, limit);
      if (found.found()) offer(found.profile, best);
      if (decision == Decision::Feasible && !best.found()) return Decision::Undecided;
      return decision;
    }
    Profile plain;
    double t;
    if (!fastest(d_, d_.current, d_.target, plain, t) || plain.brake_size() == 0) {
      return decide(best, limit);
    }
    Profile brake(d_.current);
    State x = d_.current;
    for (std::size_t i = 0; i < plain.brake_size(); ++i) {
      x = plain.enter(i, x);
      if (!brake.push(plain[i].duration, plain[i].jerk)) return Decision::Undecided;
      x = integrate(x, plain[i].jerk, plain[i].duration);
    }
    brake.mark_brake();
    const Range r = profile_range(brake, 0.0);
    const double tol = position_tolerance(d_);
    if (r.hi > d_.limits.p_max + tol || r.lo < d_.limits.p_min - tol) {
      limit = r.hi > d_.limits.p_max + tol ? 1 : -1;
      return Decision::Infeasible;
    }
    DofProblem after = d_;
    after.current = x;
    const Search from_brake(after);
    Best found;
    from_brake.minimum(found, Range{x.p, x.p});
    const Decision decision = found.found() ? Decision::Feasible : from_brake.decide(found, limit);
    if (found.found()) {
      Profile joined;
      if (join(brake, found.profile, 0.0, joined)) offer(joined, best);
      return best.found() ? Decision::Feasible : Decision::Undecided;
    }
    return decision;
  }

  // The states where profile turns (v = 0) at a limit, in order (at most cap).
  // With all_turns, every turn (v = 0 with the velocity changing sign, before the end), at
  // a limit or not.
  int turns_at_limits(const Profile& profile, State* xs, int cap,
                      bool all_turns = false) const noexcept {
    const double tol = kTurnAtLimitFactor * position_tolerance(d_);
    int n = 0;
    auto record = [&](const State& y) {
      if (all_turns) {
        if (y.a != 0.0 && n < cap) xs[n++] = {y.p, 0.0, y.a};
        return;
      }
      for (double limit : {d_.limits.p_min, d_.limits.p_max}) {
        if (!std::isfinite(limit) || std::abs(y.p - limit) > tol) continue;
        const State x{limit, 0.0, y.a};
        if (n > 0 && xs[n - 1].p == x.p && std::abs(xs[n - 1].a - x.a) <= kSameTurnAcceleration)
          return;
        if (n < cap) xs[n++] = x;
      }
    };
    State x = profile.start();
    for (std::size_t i = 0; i < profile.size(); ++i) {
      x = profile.enter(i, x);
      const double j = profile[i].jerk, t = profile[i].duration;
      // Roots of v + a s + j s^2 / 2 in (0, t].
      double roots[2];
      int m = 0;
      if (j == 0.0) {
        if (x.a != 0.0) roots[m++] = -x.v / x.a;
      } else {
        const double disc = x.a * x.a - 2.0 * j * x.v;
        if (disc >= 0.0) {
          const double r = std::sqrt(disc);
          const double q = -(x.a + std::copysign(r, x.a));
          if (q != 0.0) {
            roots[m++] = q / j;
            roots[m++] = 2.0 * x.v / q;
          }
        }
      }
      if (m == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
      const bool last = i + 1 == profile.size();
      for (int r = 0; r < m; ++r) {
        if (!(roots[r] > 0.0 && roots[r] <= t)) continue;
        if (all_turns && (roots[r] >= t || (last && roots[r] >= t * (1.0 - 1e-9)))) continue;
        record(integrate(x, j, roots[r]));
      }
      x = integrate(x, j, t);
    }
    return n;
  }

  // A motion of exactly T through the turns at the limits of shortest (of duration < T): the
  // pieces between them time-optimal, one of them of the duration left (step 2).
  // With all_turns, through every turn of shortest (a turn inside the limits as well).
  bool chain_of_duration(const Profile& shortest, double T, Profile& out,
                         bool all_turns = false) const noexcept {
    constexpr int kCap = 4;
    State xs[kCap + 2];
    const int k = turns_at_limits(shortest, xs + 1, kCap, all_turns);
    if (k == 0) return false;
    xs[0] = d_.current;
    xs[k + 1] = d_.target;
    Profile pieces[kCap + 1];
    double t[kCap + 1];
    double total = 0.0;
    for (int i = 0; i <= k; ++i) {
      if (!arc(xs[i], xs[i + 1], pieces[i], t[i])) return false;
      total += t[i];
    }
    for (int i = 0; i <= k; ++i) {
      const double rest = T - (total - t[i]);
      if (!(rest > t[i])) continue;
      Profile slow;
      if (!of_duration(d_, i == 0 ? d_.current : pieces[i - 1].final_state(), xs[i + 1], rest,
                       slow) ||
          !inside(slow)) {
        continue;
      }
      Profile all = i == 0 ? slow : pieces[0], joined;
      bool ok = true;
      for (int m = 1; m <= k && ok; ++m) {
        ok = join(all, m == i ? slow : pieces[m], 0.0, joined);
        all = joined;
      }
      if (ok && std::abs(all.duration() - T) <= kChainDuration * std::max(1.0, T) && accept(all)) {
        out = all;
        return true;
      }
    }
    return false;
  }

  // A motion of exactly duration T inside, given the DOF's shortest (min, of duration
  // min.T <= T) when known. hold_first: arriving early and holding at rest is tried before
  // step 2 (a velocity DOF's stop: step 2 to its own stop point, longer, must pass it and
  // come back).
  bool at_duration(double T, const Best* min, Profile& out, bool hold_first = false,
                   double* rest_duration = nullptr) const noexcept {
    if (rest_duration) *rest_duration = kInf;
    const double tol = kSameLimitedDuration * std::max(1.0, T);
    const bool at_rest = d_.target.v == 0.0 && d_.target.a == 0.0;
    auto hold = [&] {
      // Arrive early and hold at rest.
      if (!(min && min->found() && at_rest && min->T <= T)) return false;
      out = min->profile;
      return T - min->T > 0.0 && out.push(T - min->T, 0.0) && accept(out);
    };
    if (hold_first && hold()) return true;
    if (of_duration(d_, d_.current, d_.target, T, out) && inside(out)) return true;  // step 2
    if (min && min->found() && std::abs(min->T - T) <= tol) {
      out = min->profile;
      return true;
    }
    if (!hold_first && hold()) return true;
    // Touch at a limit: one piece time-optimal, the other of the remaining duration, or a
    // hold at rest at the limit between two time-optimal pieces.
    for (int side = 0; side < 2; ++side) {
      const bool upper = side == 0;
      const double limit = upper ? d_.limits.p_max : d_.limits.p_min;
      if (std::isinf(limit)) continue;
      double a_from, a_to;
      touch_range(d_, upper, a_from, a_to);
      constexpr int kGrid = 16;
      for (int i = 0; i <= kGrid; ++i) {
        const double a = a_to + (a_from - a_to) * i / kGrid;  // from a = 0 (rest) on
        const State x{limit, 0.0, a};
        Profile first, second;
        double t1, t2;
        const bool f1 = fastest(d_, d_.current, x, first, t1) && inside(first);
        // The second piece from where the first really ends (a hold at rest moves nothing).
        const bool f2 =
            fastest(d_, f1 ? first.final_state() : x, d_.target, second, t2) && inside(second);
        if (f1 && f2 && a == 0.0 && t1 + t2 <= T) {
          if (join(first, second, T - t1 - t2, out) && accept(out)) return true;
        }
        if (f1 && t1 < T) {
          Profile rest;
          if (of_duration(d_, first.final_state(), d_.target, T - t1, rest) &&
              join(first, rest, 0.0, out) && accept(out)) {
            return true;
          }
        }
        if (f2 && t2 < T) {
          Profile head, tail;
          if (of_duration(d_, d_.current, x, T - t2, head) &&
              of_duration(d_, head.final_state(), d_.target, T - head.duration(), tail) &&
              join(head, tail, 0.0, out) && accept(out)) {
            return true;
          }
        }
      }
    }
    // The shortest motion's own turns at the limits: its pieces between them (and the start
    // and target) time-optimal except one, which takes the remaining duration (step 2).
    if (min && min->found() && min->T < T &&
        (chain_of_duration(min->profile, T, out) ||
         chain_of_duration(min->profile, T, out, true))) {
      return true;
    }
    // Stop, hold at rest, reversed stop.
    const State rest_start = stop_point(d_.current, false);
    const State rest_target = stop_point(d_.target, true);
    Profile a, b, c, ab, ab_held;
    double ta, tb, tc;
    if (fastest(d_, d_.current, rest_start, a, ta) &&
        fastest(d_, a.final_state(), rest_target, b, tb) && join(a, b, 0.0, ab) &&
        fastest(d_, ab.final_state(), d_.target, c, tc) && ta + tb + tc <= T) {
      if (join(a, b, T - ta - tb - tc, ab_held) && join(ab_held, c, 0.0, out) && accept(out)) {
        return true;
      }
    }
    return rest_hold(T, out, rest_duration);
  }

  // A motion of exactly T through rest: the shortest way found to rest inside (an arc to rest
  // at q, q on a grid of the positions inside, or through one turn at a limit and that
  // turn's fastest stop), the move at rest to where the shortest way from rest to the target
  // starts (the mirror of the first), a hold at rest of the time left. Every T at or above
  // the three pieces' duration has one; that duration in *shortest (kInf: no way to rest).
  // With pull, the turns at a limit lie inside it by 8 arrival tolerances: a piece ends at its
  // turn to kLimitedArrival (2e-9 of the scales), which may put a turn at the limit itself
  // just beyond stays_inside's 1e-9, so that the composed motion fails its final check (seed
  // shift 5 of MinimumDurationKeepsTheLimits, index 641: 1.0e-9 above max_position). Asked
  // only when the exact turns give no motion.
  bool rest_hold(double T, Profile& out, double* shortest = nullptr,
                 bool pull = false) const noexcept {
    if (shortest) *shortest = kInf;
    struct Cruise {
      bool& flag;
      bool before;
      explicit Cruise(bool& f) noexcept : flag(f), before(f) { flag = true; }
      ~Cruise() { flag = before; }
    } cruise(cruise_);
    const Limits& l = d_.limits;
    const State s0 = stop_point_free(d_.current), s1 = stop_point_free(reversed(d_.target));
    const double s1p = d_.target.p - (s1.p - d_.target.p);
    double lo = std::min({d_.current.p, d_.target.p, s0.p, s1p});
    double hi = std::max({d_.current.p, d_.target.p, s0.p, s1p});
    const double width = std::max(hi - lo, 1e-9 * std::max(1.0, std::abs(hi)));
    lo = std::isfinite(l.p_min) ? l.p_min : lo - width;
    hi = std::isfinite(l.p_max) ? l.p_max : hi + width;
    if (!(lo <= hi)) return false;
    Profile head, tail, piece, piece2, joined;
    double t_head = kInf, t_tail = kInf, t;
    auto keep = [](const Profile& p, Profile& best, double& t_best) {
      if (p.duration() < t_best) best = p, t_best = p.duration();
    };
    constexpr int kPoints = 16;
    for (int i = 0; i <= kPoints; ++i) {
      const State rest{lo + (hi - lo) * i / kPoints, 0.0, 0.0};
      if (arc(d_.current, rest, piece, t)) keep(piece, head, t_head);
      if (arc(rest, d_.target, piece, t)) keep(piece, tail, t_tail);
    }
    // Through one turn at a limit: to the turn, then its fastest stop (forwards); from rest
    // where the turn's fastest arrival from rest starts, then on to the target (backwards).
    const double sp = std::max({1.0, std::abs(d_.current.p), std::abs(d_.target.p)});
    const double inward = pull ? 8.0 * kLimitedArrival * sp : 0.0;
    auto via_turn = [&](State x, bool forwards, bool backwards) {
      x.p += x.p >= l.p_max ? -inward : inward;
      if (forwards) {
        const State r = stop_point_free(x);
        if (r.p >= l.p_min && r.p <= l.p_max && arc(d_.current, x, piece, t) &&
            arc(piece.final_state(), r, piece2, t) && join(piece, piece2, 0.0, joined)) {
          keep(joined, head, t_head);
        }
      }
      if (backwards) {
        const State from_rest{stop_point(x, true).p, 0.0, 0.0};
        if (arc(from_rest, x, piece, t) && arc(piece.final_state(), d_.target, piece2, t) &&
            join(piece, piece2, 0.0, joined)) {
          keep(joined, tail, t_tail);
        }
      }
    };
    constexpr int kTouches = 8;
    for (int side = 0; side < 2; ++side) {
      const bool upper = side == 0;
      if (!std::isfinite(upper ? l.p_max : l.p_min)) continue;
      double a_from, a_to;
      touch_range(d_, upper, a_from, a_to);
      for (int i = 0; i <= kTouches; ++i) {
        via_turn(touch_state(upper, a_from + (a_to - a_from) * i / kTouches), true, true);
      }
    }
    // None on the grid: the turns where the piece from the start (into the target) stays
    // inside, often a narrow set (the families' sets: ends and middle of each interval).
    for (int side = 0; side < 2; ++side) {
      const bool upper = side == 0;
      if (!std::isfinite(upper ? l.p_max : l.p_min)) continue;
      for (int which = 0; which < 2; ++which) {
        const bool forwards = which == 0;
        if (forwards ? t_head < kInf : t_tail < kInf) continue;
        const PieceSet& ps = forwards ? start_set(upper) : target_set(upper);
        for (int i = 0; i < ps.n; ++i) {
          for (double a : {ps.set[i][0], 0.5 * (ps.set[i][0] + ps.set[i][1]), ps.set[i][1]}) {
            via_turn(touch_state(upper, a), forwards, !forwards);
          }
        }
      }
    }
    if (!(t_head < kInf && t_tail < kInf)) return false;
    Profile middle, first;
    double t_middle;
    if (!fastest(d_, head.final_state(), tail.start(), middle, t_middle)) return false;
    const double total = t_head + t_middle + t_tail;
    if (shortest) *shortest = total;
    if (total > T) return false;
    const bool ok = join(head, middle, T - total, first) && join(first, tail, 0.0, out) &&
                    std::abs(out.duration() - T) <= kChainDuration * std::max(1.0, T) &&
                    accept(out);
    if (!ok && !pull) return rest_hold(T, out, shortest, true);
    return ok;
  }

 private:
  const DofProblem& d_;
  // Arcs through a cruise as well (cruise_arc): only while deciding existence (decide); in the
  // families' minimisation they would change the sets searched, not the shortest motion.
  mutable bool cruise_{false};
  // The families' piece sets ([0] at p_max, [1] at p_min), computed when first asked for.
  mutable PieceSet start_sets_[2], target_sets_[2];
};

// The envelope test (see the top of this file) from s with velocity direction sign (+1
// forwards; -1 backwards in time, the state (p, -v, a) with the velocity bounds mirrored).
// True when it proves that no motion from s reaches goal while keeping [p_min, p_max];
// limit_out names the limit passed (+1 p_max, -1 p_min).
bool envelope_excludes(const State& s, const State& goal, const Limits& l,
                       int& limit_out) noexcept {
  const double j = l.j_max;
  // Jerk-limited DOFs with finite acceleration bounds only (a lower-order or zero-limit DOF
  // is left to the search).
  if (!(j > 0.0 && j < kInf && l.a_max > 0.0 && l.a_max < kInf && l.a_min < 0.0 &&
        l.a_min > -kInf)) {
    return false;
  }
  const double a_hi_cap = std::max(l.a_max, s.a), a_lo_cap = std::min(l.a_min, s.a);
  // Upper envelope: a = s.a + j t until a_hi_cap, then constant; lower: the mirror.
  auto envelope = [&](double t, double sign, double cap) {
    const double t1 = std::abs(cap - s.a) / j;
    const double tr = std::min(t, t1);
    State x = integrate(s, sign * j, tr);
    if (t > tr) x = integrate(x, 0.0, t - tr);
    return x;
  };
  // g: the first time p_lo > p_max or p_hi < p_min. p_lo peaks where v_lo = 0 (it rises
  // before, falls after); p_hi has its trough where v_hi = 0.
  auto first_crossing = [&](double sign, double cap, double limit, double& g) {
    // Finds the first t with sign * (p(t) - limit) < 0 reversed: for the lower envelope
    // (sign -1) p_lo > p_max; for the upper (sign +1) p_hi < p_min.
    auto beyond = [&](double t) {
      const double p = envelope(t, sign, cap).p;
      return sign < 0 ? p > limit : p < limit;
    };
    // The extremum: v(t) = 0 on the envelope after its ramp or during it.
    const double t1 = std::abs(cap - s.a) / j;
    double te;
    const State x1 = envelope(t1, sign, cap);
    if ((sign < 0 ? x1.v <= 0.0 : x1.v >= 0.0)) {
      // Root of v(t) = s.v + s.a t + sign j t^2 / 2 in [0, t1].
      const double A = sign * j / 2.0, B = s.a, C = s.v;
      const double disc = B * B - 4.0 * A * C;
      // The extremum is where v changes sign towards the envelope's drift: the larger root
      // (v is convex on the upper envelope, concave on the lower), or none (monotone: 0).
      te = 0.0;
      if (disc >= 0.0) {
        const double r = std::sqrt(disc);
        for (double c : {(-B - r) / (2.0 * A), (-B + r) / (2.0 * A)}) {
          if (c >= 0.0 && c <= t1 * (1.0 + kEnvelopeRampRounding) && c > te) te = c;
        }
      }
    } else {
      te = cap == 0.0 ? kInf : t1 + (-x1.v / cap);
      if (!(te >= t1)) te = t1;
    }
    if (!std::isfinite(te) || !beyond(te)) return false;
    // Bisection for the first crossing in [0, te] (monotone there).
    double lo = 0.0, hi = te;
    if (beyond(0.0)) {
      g = 0.0;
      return true;
    }
    for (int i = 0; i < 200 && hi - lo > kCrossingResolution * std::max(1.0, hi); ++i) {
      const double m = 0.5 * (lo + hi);
      (beyond(m) ? hi : lo) = m;
    }
    g = hi;
    return true;
  };
  double g = kInf;
  int which = 0;
  double g1;
  if (std::isfinite(l.p_max) && first_crossing(-1.0, a_lo_cap, l.p_max, g1) && g1 < g) {
    g = g1;
    which = 1;
  }
  if (std::isfinite(l.p_min) && first_crossing(1.0, a_hi_cap, l.p_min, g1) && g1 < g) {
    g = g1;
    which = -1;
  }
  if (which == 0) return false;
  // Is the goal within both envelopes at some t in [0, g]? Samples spaced dt: where the goal
  // lies outside at a sample by more than the envelope can move in dt / 2 (its rate bounds
  // times dt / 2), it lies outside for every t within dt / 2 of it. Any sample without such a
  // margin means "not proven" (the test only proves infeasibility; the search decides then).
  constexpr int kSamples = 4096;
  const double dt = g / kSamples;
  const double a_bound = std::max({l.a_max, -l.a_min, std::abs(s.a)});
  double v_bound = 0.0;
  for (int i = 0; i <= kSamples; ++i) {
    const double t = dt * i;
    v_bound = std::max(
        {v_bound, std::abs(envelope(t, 1.0, a_hi_cap).v), std::abs(envelope(t, -1.0, a_lo_cap).v)});
  }
  v_bound += a_bound * dt;
  const double m_p =
      (v_bound * dt) / 2.0 + kEnvelopeMargin * std::max({1.0, std::abs(goal.p), std::abs(s.p)});
  const double m_v = (a_bound * dt) / 2.0 + kEnvelopeMargin * std::max(1.0, std::abs(goal.v));
  const double m_a = (j * dt) / 2.0 + kEnvelopeMargin * std::max(1.0, std::abs(goal.a));
  for (int i = 0; i <= kSamples; ++i) {
    const double t = dt * i;
    const State hi = envelope(t, 1.0, a_hi_cap), lo = envelope(t, -1.0, a_lo_cap);
    const bool outside = goal.p > hi.p + m_p || goal.p < lo.p - m_p || goal.v > hi.v + m_v ||
                         goal.v < lo.v - m_v || goal.a > hi.a + m_a || goal.a < lo.a - m_a;
    if (!outside) return false;
  }
  limit_out = which;
  return true;
}

// True (with the limit named) when the envelope test proves d infeasible.
bool proven_infeasible(const DofProblem& d, int& limit) noexcept {
  if (envelope_excludes(d.current, d.target, d.limits, limit)) return true;
  Limits mirrored = d.limits;
  mirrored.v_max = -d.limits.v_min;
  mirrored.v_min = -d.limits.v_max;
  const State from{d.target.p, -d.target.v, d.target.a};
  const State to{d.current.p, -d.current.v, d.current.a};
  return envelope_excludes(from, to, mirrored, limit);
}

Result position_error(const DofProblem& d, int k, int limit, bool proven,
                      ErrorInfo& error) noexcept {
  const bool upper = limit > 0;
  const double value = upper ? d.limits.p_max : d.limits.p_min;
  if (proven) {
    set_error(error, Result::ErrorPositionLimits, k, value,
              "DOF %d: no motion from the current state reaches the target inside the position "
              "limits: it must pass %s_position %.17g",
              k, upper ? "max" : "min", value);
  } else {
    set_error(error, Result::ErrorPositionLimits, k, value,
              "DOF %d: no motion inside the position limits found (it leaves %s_position %.17g)", k,
              upper ? "max" : "min", value);
  }
  return Result::ErrorPositionLimits;
}

}  // namespace

double position_tolerance(const DofProblem& d) noexcept {
  // The scale of the positions the motion runs through: its ends, and a limit only where it
  // is of that order (a far limit, such as 1e300 for "none", does not widen the tolerance).
  const double ends = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
  double scale = ends;
  for (double limit : {d.limits.p_min, d.limits.p_max}) {
    if (std::abs(limit) <= kFarLimitFactor * ends) scale = std::max(scale, std::abs(limit));
  }
  return kPositionLimitTolerance * scale;
}

bool stays_inside(const DofProblem& d, const Profile& profile, double horizon) noexcept {
  const Range r = profile_range(profile, horizon);
  const double tol = position_tolerance(d);
  return r.hi <= d.limits.p_max + tol && r.lo >= d.limits.p_min - tol;
}

namespace {

// The direction a velocity DOF moves in after its end, where it goes on with zero jerk from
// its target state (its unconstrained motion ends there): +1, -1, or 0 at rest. Judged on the
// target itself, not on the integrated final state, whose rounding (a stop to rest ending at
// v = -1e-17) would send a DOF at rest to a limit.
int drift_after(const DofProblem& d) noexcept {
  const State& e = d.target;
  return e.a > 0.0 ? 1 : e.a < 0.0 ? -1 : (e.v > 0.0 ? 1 : e.v < 0.0 ? -1 : 0);
}

// The problem a DOF is planned as under its position limits: itself, or for a velocity DOF
// whose motion leaves them, a stop at rest at the limit it leaves (with the larger of its
// start and target speeds as velocity bound). A velocity DOF to rest (target v = a = 0) whose
// own motion stays inside but whose synchronized one does not (stretched to the others'
// duration, it drifts further) is planned as a position DOF to its own stop point, which it
// reaches in its own time and holds at rest until the others finish (own_stop: the hold is
// tried first). The velocity interface leaves the position free; the search, which holds a
// target position, must not meet the ignored target_position there.
DofProblem effective_problem(const DofProblem& d, double horizon, bool& changed,
                             bool* own_stop = nullptr) noexcept {
  changed = false;
  if (own_stop) *own_stop = false;
  if (d.interface != Interface::Velocity || !has_position_limits(d)) return d;
  DofProblem u = unlimited(d);
  Profile plain;
  if (!plan_alone(u, plain)) return d;
  // After its end the DOF goes on with zero jerk from its final state, so it passes p_max
  // some time when its final acceleration is positive (or zero with a positive velocity), and
  // p_min in the mirror case: it then stops at that limit instead.
  const State e = plain.final_state();
  const int drift = drift_after(d);
  const bool leaves_after =
      (drift > 0 && std::isfinite(d.limits.p_max)) || (drift < 0 && std::isfinite(d.limits.p_min));
  const bool inside_until = stays_inside(d, plain, horizon);
  if (inside_until && !leaves_after) {
    if (d.target.v != 0.0 || d.target.a != 0.0) return d;
    DofProblem p = d;
    p.interface = Interface::Position;
    p.target = {e.p, 0.0, 0.0};
    changed = true;
    if (own_stop) *own_stop = true;
    return p;
  }
  const Range r = profile_range(plain, horizon);
  DofProblem p = d;
  p.interface = Interface::Position;
  const bool upper = inside_until ? drift > 0 : r.hi > d.limits.p_max;
  p.target = {upper ? d.limits.p_max : d.limits.p_min, 0.0, 0.0};
  // The speed bound of the stop: the larger of the start and target speeds, or where the
  // target's acceleration drives the DOF (its speed then grows without bound), the speed that
  // acceleration gains over the distance left to the limit.
  const double left = std::abs(p.target.p - e.p);
  const double speed =
      std::max({std::abs(d.current.v), std::abs(d.target.v), std::sqrt(std::abs(e.a) * left),
                kStopSpeedFloor * std::max(d.limits.a_max, -d.limits.a_min)});
  p.limits.v_max = speed;
  p.limits.v_min = -speed;
  changed = true;
  return p;
}

// The DOF's motion leaves its limits before horizon, or (a velocity DOF, which goes on with
// zero jerk from its final state after its end) some time after it.
bool leaves(const DofProblem& d, const Profile& profile, double horizon) noexcept {
  if (!stays_inside(d, profile, horizon)) return true;
  if (d.interface != Interface::Velocity) return false;
  const int drift = drift_after(d);
  return (drift > 0 && std::isfinite(d.limits.p_max)) ||
         (drift < 0 && std::isfinite(d.limits.p_min));
}

// The next duration after T worth a try when d has no motion inside of exactly T: the start of
// its next feasible interval, else a little longer.
// The step grows with the round (0.1% of T more each time: 40 rounds reach about 1.8 T), so
// that a duration at which a longer motion fits inside is reached.
constexpr int kRestJumpRound = 4;

double next_duration(const DofProblem& d, double T, int round) noexcept {
  DofWork set;
  Profile probe;
  (void)profile_of_duration(unlimited(d), 0, -1.0, probe, set);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set[i].lo > T * (1.0 + kSameLimitedDuration)) return set[i].lo;
  }
  return T + kRetryStep * (1.0 + round) * std::max(T, kRetryStepFloor);
}

}  // namespace

Result enforce_position_limits(std::span<const DofProblem> problems,
                               const SynchronizationOptions& options, std::span<Profile> profiles,
                               std::span<double> minimum_durations,
                               std::span<CalculationScratch> scratch, CalculationSummary& summary,
                               ErrorInfo& error) noexcept {
  (void)scratch;
  const std::size_t n = problems.size();
  const double T0 = summary.duration;
  bool all_inside = true;
  for (std::size_t k = 0; k < n; ++k) {
    if (has_position_limits(problems[k]) && leaves(problems[k], profiles[k], T0)) {
      all_inside = false;
    }
  }
  if (all_inside) return Result::Working;
  auto synchronized_dof = [&](std::size_t k) {
    return problems[k].enabled && is_synchronized(options.of(k), problems[k]);
  };
  // The synchronized DOFs' common duration so far (they end together).
  double T = 0.0;
  bool any_synchronized = false;
  for (std::size_t k = 0; k < n; ++k) {
    if (!synchronized_dof(k)) continue;
    T = std::max(T, profiles[k].duration());
    any_synchronized = true;
  }
  // The envelope test of every DOF that leaves its limits first (it is cheap): a DOF it proves
  // infeasible ends the calculation before the others are searched. (For a velocity DOF
  // turned into a stop at the limit, it decides whether every motion passes the limit before
  // it can be at rest: its velocity bounds, set for the stop, are not used there.)
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem& given = problems[k];
    if (!has_position_limits(given) || !leaves(given, profiles[k], T0)) continue;
    bool changed;
    const DofProblem d = effective_problem(given, T0, changed);
    int limit = 0;
    if (proven_infeasible(d, limit)) {
      return position_error(d, static_cast<int>(k), limit, true, error);
    }
  }
  // Each DOF that leaves its limits: its shortest motion inside (in profiles[k], its duration in
  // minimum_durations[k]), or the error.
  std::size_t limiting = summary.limiting_dof;
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem& given = problems[k];
    if (!has_position_limits(given) || !leaves(given, profiles[k], T0)) continue;
    bool changed;
    const DofProblem d = effective_problem(given, T0, changed);
    const int dof = static_cast<int>(k);
    Best best;
    const Search search(d);
    if (changed) search.offer(profiles[k], best);  // its plan to rest when that is inside
    Profile plain;
    double t_plain;
    if (changed && fastest(d, d.current, d.target, plain, t_plain)) search.offer(plain, best);
    search.minimum(best, profile_range(profiles[k], T0));
    if (!best.found()) {
      int decided_limit = 0;
      const Search::Decision decision = search.decide_from_start(best, decided_limit);
      if (decision == Search::Decision::Infeasible) {
        return position_error(d, dof, decided_limit, true, error);
      }
    }
    if (!best.found()) {
      const Range r = profile_range(profiles[k], T0);
      return position_error(d, dof, r.hi > d.limits.p_max ? 1 : -1, false, error);
    }
    profiles[k] = best.profile;
    minimum_durations[k] = best.T;
    if (synchronized_dof(k) && best.T > T) {
      T = best.T;
      limiting = k;
    }
  }
  summary.limiting_dof = limiting;
  // Discrete durations: the next multiple of the cycle time.
  auto admissible = [&](double t) {
    if (options.discretization != DurationDiscretization::Discrete) return t;
    const double c = options.cycle_time;
    return std::ceil(t / c * (1.0 - kCycleQuotientRounding)) * c;
  };
  if (any_synchronized) {
    T = admissible(T);
    // Every synchronized DOF needs a motion inside of exactly T. A first pass finds the
    // shortest T (from the longest minimum on) at which all have one, the second plans them
    // (each DOF's shortest motion is in profiles[k] until then).
    // The failing DOF's shortest motion through a hold at rest (at_duration): every duration
    // from it on has one, so after kRestJumpRound small steps the duration moves there.
    double rest_hint = kInf;
    auto plan_all = [&](bool commit, std::size_t& failed) {
      for (std::size_t k = 0; k < n; ++k) {
        if (!synchronized_dof(k)) continue;
        const DofProblem& given = problems[k];
        const double tk = profiles[k].duration();
        if (std::abs(tk - T) <= kSameLimitedDuration * std::max(1.0, T) &&
            (!has_position_limits(given) || stays_inside(given, profiles[k], T))) {
          continue;  // already of duration T and inside
        }
        bool changed, own_stop;
        const DofProblem d = effective_problem(given, T0, changed, &own_stop);
        Best min;
        min.profile = profiles[k];
        min.T = tk <= T && stays_inside(d, profiles[k], tk) ? tk : kInf;
        Profile out;
        if (!Search(d).at_duration(T, &min, out, own_stop, &rest_hint)) {
          failed = k;
          return false;
        }
        if (commit) profiles[k] = out;
      }
      return true;
    };
    for (int round = 0;; ++round) {
      std::size_t failed = n;
      if (plan_all(false, failed)) break;
      if (round >= 40 || T > kMaxDuration) {
        const DofProblem& d = problems[failed];
        const Range r = profile_range(profiles[failed], T0);
        set_error(error, Result::ErrorPositionLimits, static_cast<int>(failed), T,
                  "DOF %d: no motion inside the position limits [%.17g, %.17g] found that is "
                  "synchronized with the others (tried up to %.17g s; range %.17g to %.17g)",
                  static_cast<int>(failed), d.limits.p_min, d.limits.p_max, T, r.lo, r.hi);
        return Result::ErrorPositionLimits;
      }
      double next = next_duration(problems[failed], T, round);
      if (round + 1 >= kRestJumpRound && rest_hint > T && rest_hint < kInf) {
        next = std::max(next, rest_hint);
      }
      T = admissible(next);
    }
    std::size_t unused = n;
    plan_all(true, unused);
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (problems[k].enabled) T = std::max(T, profiles[k].duration());
  }
  for (std::size_t k = 0; k < n; ++k) {
    if (problems[k].enabled) continue;
    profiles[k].reset(problems[k].current);
    profiles[k].push(T, 0.0);
  }
  summary.duration = T;
  return Result::Working;
}

}  // namespace steady::otg::detail
