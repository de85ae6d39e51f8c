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
// problem infeasible (the error says so, naming the limit); a problem it does not decide and
// for which no candidate stays inside gets the same error, saying that no motion was found.

#include "position_limits.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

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

// The time-optimal motion between two states of d (position limits not looked at).
bool fastest(const DofProblem& d, const State& from, const State& to, Profile& out,
             double& T) noexcept {
  DofProblem p = unlimited(d);
  p.current = from;
  p.target = to;
  p.interface = Interface::Position;
  p.enabled = true;
  CalculationScratch scratch;
  double minimum = 0.0;
  CalculationSummary summary;
  ErrorInfo error;
  if (is_error(calculate_unlimited(std::span<const DofProblem>(&p, 1), SynchronizationOptions{},
                                   std::span<Profile>(&out, 1), std::span<double>(&minimum, 1),
                                   std::span<CalculationScratch>(&scratch, 1), summary, error))) {
    return false;
  }
  T = summary.duration;
  return true;
}

// A motion between two states of d of exactly duration T.
bool of_duration(const DofProblem& d, const State& from, const State& to, double T,
                 Profile& out) noexcept {
  DofProblem p = unlimited(d);
  p.current = from;
  p.target = to;
  p.interface = Interface::Position;
  p.enabled = true;
  DofWork scratch;
  return !is_error(profile_of_duration(p, 0, T, out, scratch));
}

// first followed by a hold at rest of duration hold and second (whose start is where first
// ends) in out; false when it does not fit.
bool join(const Profile& first, const Profile& second, double hold, Profile& out) noexcept {
  out.reset(first.start());
  // The steps of a lower-order DOF go with their segments; first's step at its end (onto the
  // state second starts from) before second's segments, where second's own first step may
  // replace it.
  for (std::size_t i = 0; i <= first.size(); ++i) {
    if (const Step* s = first.step_at(i); s && !out.push_step(*s)) return false;
    if (i == first.size()) break;
    if (!out.push(first[i].duration, first[i].jerk)) return false;
    if (i + 1 == first.brake_size()) out.mark_brake();
  }
  if (hold > 0.0 && !out.push(hold, 0.0)) return false;
  for (std::size_t i = 0; i <= second.size(); ++i) {
    if (const Step* s = second.step_at(i); s && !out.push_step(*s)) return false;
    if (i == second.size()) break;
    if (!out.push(second[i].duration, second[i].jerk)) return false;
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

  // The profile ends at the target (to 1e-9 of the scales: the pieces' own precision, well
  // within what the checker allows) and stays inside.
  bool accept(const Profile& profile) const noexcept {
    const State e = profile.final_state();
    const double sp = std::max({1.0, std::abs(d_.current.p), std::abs(d_.target.p)});
    const double sv = std::max({1.0, std::abs(d_.current.v), std::abs(d_.target.v)});
    const double sa = std::max(1.0, std::abs(d_.target.a));
    return std::abs(e.p - d_.target.p) <= 2e-9 * sp && std::abs(e.v - d_.target.v) <= 2e-9 * sv &&
           std::abs(e.a - d_.target.a) <= 2e-9 * sa && inside(profile);
  }

  void offer(const Profile& profile, Best& best) const noexcept {
    const double T = profile.duration();
    if (T < best.T && accept(profile)) {
      best.profile = profile;
      best.T = T;
    }
  }

  // A chain through touch states xs[0 .. k): the time-optimal motion between consecutive
  // ones (start and target at the ends), each inside; its duration, or kInf.
  double chain(const State* xs, int k, Best& best) const noexcept {
    Profile all(d_.current), piece, joined;
    State from = d_.current;
    double total = 0.0;
    for (int i = 0; i <= k; ++i) {
      const State& to = i < k ? xs[i] : d_.target;
      double t;
      if (!fastest(d_, from, to, piece, t) || !inside(piece)) return kInf;
      if (i == 0) {
        all = piece;
      } else {
        if (!join(all, piece, 0.0, joined)) return kInf;
        all = joined;
      }
      total += t;
      from = all.final_state();  // the next piece starts where this one really ends
    }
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
    for (int it = 0; it < 36 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++it) {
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
    return fastest(d_, from, to, piece, t) && inside(piece);
  }

  // The accelerations in [lo, hi] where inside(a) holds, as up to kMaxIntervals intervals:
  // a grid, and the edges between grid points by bisection. Each piece of a chain stays
  // inside on a set of touch accelerations that is often narrow (the motion to a touch state
  // must not pass the limit before it, the motion from it must not pass the other one), so
  // the families are searched on these sets rather than on a grid alone.
  static constexpr int kMaxIntervals = 3;
  template <class Inside>
  static int inside_intervals(double lo, double hi, Inside&& inside, double (*out)[2]) noexcept {
    constexpr int kGrid = 128;
    int n = 0;
    auto at = [&](int i) { return lo + (hi - lo) * i / kGrid; };
    bool prev = inside(lo);
    double open = lo;
    for (int i = 1; i <= kGrid; ++i) {
      const bool cur = inside(at(i));
      if (cur != prev) {
        double l = at(i - 1), r = at(i);
        for (int it = 0; it < 40; ++it) {
          const double m = 0.5 * (l + r);
          (inside(m) == prev ? l : r) = m;
        }
        if (prev) {
          if (n < kMaxIntervals) out[n][0] = open, out[n][1] = l, ++n;
        } else {
          open = r;
        }
        prev = cur;
      }
    }
    if (prev && n < kMaxIntervals) out[n][0] = open, out[n][1] = hi, ++n;
    return n;
  }

  // The touch family's best: on each interval where both pieces stay inside, its ends and
  // golden sections between them.
  void touch_family(bool upper, Best& best) const noexcept {
    double a_from, a_to;
    touch_range(d_, upper, a_from, a_to);
    double first[kMaxIntervals][2], second[kMaxIntervals][2];
    const int n1 = inside_intervals(
        a_from, a_to,
        [&](double a) {
          double t;
          return piece_inside(d_.current, touch_state(upper, a), t);
        },
        first);
    const int n2 = inside_intervals(
        a_from, a_to,
        [&](double a) {
          double t;
          return piece_inside(touch_state(upper, a), d_.target, t);
        },
        second);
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
  void two_touch_family(bool upper_first, Best& best) const noexcept {
    double r0[2], r1[2];
    touch_range(d_, upper_first, r0[0], r0[1]);
    touch_range(d_, !upper_first, r1[0], r1[1]);
    double first[kMaxIntervals][2], last[kMaxIntervals][2];
    const int n1 = inside_intervals(
        r0[0], r0[1],
        [&](double a) {
          double t;
          return piece_inside(d_.current, touch_state(upper_first, a), t);
        },
        first);
    if (n1 == 0) return;
    const int n3 = inside_intervals(
        r1[0], r1[1],
        [&](double a) {
          double t;
          return piece_inside(touch_state(!upper_first, a), d_.target, t);
        },
        last);
    auto eval = [&](double a0, double a1) {
      const State xs[2] = {touch_state(upper_first, a0), touch_state(!upper_first, a1)};
      return chain(xs, 2, best);
    };
    constexpr int kGrid = 6;
    for (int i = 0; i < n1; ++i) {
      for (int k = 0; k < n3; ++k) {
        const double lo[2] = {first[i][0], last[k][0]}, hi[2] = {first[i][1], last[k][1]};
        double t_best = kInf, arg[2] = {lo[0], lo[1]};
        for (int u = 0; u <= kGrid; ++u) {
          for (int w = 0; w <= kGrid; ++w) {
            const double a0 = lo[0] + (hi[0] - lo[0]) * u / kGrid;
            const double a1 = lo[1] + (hi[1] - lo[1]) * w / kGrid;
            const double t = eval(a0, a1);
            if (t < t_best) t_best = t, arg[0] = a0, arg[1] = a1;
          }
        }
        if (!(t_best < kInf)) continue;
        const double cell[2] = {(hi[0] - lo[0]) / kGrid, (hi[1] - lo[1]) / kGrid};
        for (int round = 0; round < 2; ++round) {
          double a;
          if (golden(
                  std::max(lo[0], arg[0] - cell[0]), std::min(hi[0], arg[0] + cell[0]),
                  [&](double x) { return eval(x, arg[1]); }, a) < t_best) {
            arg[0] = a;
            t_best = eval(arg[0], arg[1]);
          }
          if (golden(
                  std::max(lo[1], arg[1] - cell[1]), std::min(hi[1], arg[1] + cell[1]),
                  [&](double x) { return eval(arg[0], x); }, a) < t_best) {
            arg[1] = a;
            t_best = eval(arg[0], arg[1]);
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
    CalculationScratch scratch;
    double minimum = 0.0;
    CalculationSummary summary;
    ErrorInfo error;
    (void)j;
    if (is_error(calculate_unlimited(std::span<const DofProblem>(&p, 1), SynchronizationOptions{},
                                     std::span<Profile>(&out, 1), std::span<double>(&minimum, 1),
                                     std::span<CalculationScratch>(&scratch, 1), summary, error))) {
      return {s.p, 0.0, 0.0};
    }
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

  // A motion of exactly duration T inside, given the DOF's shortest (min, of duration
  // min.T <= T) when known. hold_first: arriving early and holding at rest is tried before
  // step 2 (a velocity DOF's stop: step 2 to its own stop point, longer, must pass it and
  // come back).
  bool at_duration(double T, const Best* min, Profile& out,
                   bool hold_first = false) const noexcept {
    const double tol = 1e-12 * std::max(1.0, T);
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
    return false;
  }

 private:
  const DofProblem& d_;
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
          if (c >= 0.0 && c <= t1 * (1.0 + 1e-12) && c > te) te = c;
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
    for (int i = 0; i < 200 && hi - lo > 1e-15 * std::max(1.0, hi); ++i) {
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
  const double m_p = (v_bound * dt) / 2.0 + 1e-9 * std::max({1.0, std::abs(goal.p), std::abs(s.p)});
  const double m_v = (a_bound * dt) / 2.0 + 1e-9 * std::max(1.0, std::abs(goal.v));
  const double m_a = (j * dt) / 2.0 + 1e-9 * std::max(1.0, std::abs(goal.a));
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
  double scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
  if (std::isfinite(d.limits.p_min)) scale = std::max(scale, std::abs(d.limits.p_min));
  if (std::isfinite(d.limits.p_max)) scale = std::max(scale, std::abs(d.limits.p_max));
  return 1e-9 * scale;
}

bool stays_inside(const DofProblem& d, const Profile& profile, double horizon) noexcept {
  const Range r = profile_range(profile, horizon);
  const double tol = position_tolerance(d);
  return r.hi <= d.limits.p_max + tol && r.lo >= d.limits.p_min - tol;
}

namespace {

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
  CalculationScratch scratch;
  double minimum = 0.0;
  CalculationSummary summary;
  ErrorInfo error;
  if (is_error(calculate_unlimited(std::span<const DofProblem>(&u, 1), SynchronizationOptions{},
                                   std::span<Profile>(&plain, 1), std::span<double>(&minimum, 1),
                                   std::span<CalculationScratch>(&scratch, 1), summary, error))) {
    return d;
  }
  if (stays_inside(d, plain, horizon)) {
    if (d.target.v != 0.0 || d.target.a != 0.0) return d;
    DofProblem p = d;
    p.interface = Interface::Position;
    p.target = {plain.final_state().p, 0.0, 0.0};
    changed = true;
    if (own_stop) *own_stop = true;
    return p;
  }
  const Range r = profile_range(plain, horizon);
  DofProblem p = d;
  p.interface = Interface::Position;
  const bool upper = r.hi > d.limits.p_max;
  p.target = {upper ? d.limits.p_max : d.limits.p_min, 0.0, 0.0};
  const double speed = std::max({std::abs(d.current.v), std::abs(d.target.v),
                                 1e-6 * std::max(d.limits.a_max, -d.limits.a_min)});
  p.limits.v_max = speed;
  p.limits.v_min = -speed;
  changed = true;
  return p;
}

// The next duration after T worth a try when d has no motion inside of exactly T: the start of
// its next feasible interval, else a little longer.
double next_duration(const DofProblem& d, double T) noexcept {
  DofWork set;
  Profile probe;
  (void)profile_of_duration(unlimited(d), 0, -1.0, probe, set);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set[i].lo > T * (1.0 + 1e-12)) return set[i].lo;
  }
  return T + 1e-3 * std::max(T, 1e-3);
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
    if (has_position_limits(problems[k]) && !stays_inside(problems[k], profiles[k], T0)) {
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
  // Each DOF that leaves its limits: its shortest motion inside (in profiles[k], its duration in
  // minimum_durations[k]), or the error.
  std::size_t limiting = summary.limiting_dof;
  for (std::size_t k = 0; k < n; ++k) {
    const DofProblem& given = problems[k];
    if (!has_position_limits(given) || stays_inside(given, profiles[k], T0)) continue;
    bool changed;
    const DofProblem d = effective_problem(given, T0, changed);
    const int dof = static_cast<int>(k);
    int limit = 0;
    if (!changed && proven_infeasible(d, limit)) return position_error(d, dof, limit, true, error);
    Best best;
    const Search search(d);
    if (changed) search.offer(profiles[k], best);  // its plan to rest when that is inside
    Profile plain;
    double t_plain;
    if (changed && fastest(d, d.current, d.target, plain, t_plain)) search.offer(plain, best);
    search.minimum(best, profile_range(profiles[k], T0));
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
    return std::ceil(t / c * (1.0 - 1e-12)) * c;
  };
  if (any_synchronized) {
    T = admissible(T);
    // Every synchronized DOF needs a motion inside of exactly T. A first pass finds the
    // shortest T (from the longest minimum on) at which all have one, the second plans them
    // (each DOF's shortest motion is in profiles[k] until then).
    auto plan_all = [&](bool commit, std::size_t& failed) {
      for (std::size_t k = 0; k < n; ++k) {
        if (!synchronized_dof(k)) continue;
        const DofProblem& given = problems[k];
        const double tk = profiles[k].duration();
        if (std::abs(tk - T) <= 1e-12 * std::max(1.0, T) &&
            (!has_position_limits(given) || stays_inside(given, profiles[k], T))) {
          continue;  // already of duration T and inside
        }
        bool changed, own_stop;
        const DofProblem d = effective_problem(given, T0, changed, &own_stop);
        Best min;
        min.profile = profiles[k];
        min.T = tk <= T && stays_inside(d, profiles[k], tk) ? tk : kInf;
        Profile out;
        if (!Search(d).at_duration(T, &min, out, own_stop)) {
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
      T = admissible(next_duration(problems[failed], T));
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
