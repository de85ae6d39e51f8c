#pragma once
// Independent checks for profiles with steps (unbounded jerk or acceleration), shared by
// test_second_order.cpp and test_first_order.cpp:
//   * check_stepped integrates a profile segment by segment on its own (the step at each
//     segment's start applied, then constant jerk), and checks that steps occur only where the
//     derivative is unbounded, the jerk, acceleration and (position interface, after the brake)
//     velocity bounds at every segment's ends and interior velocity extremum, the duration and
//     the final state (the acceleration not compared for unbounded jerk, the velocity not for
//     unbounded acceleration: those steps at the end are free);
//   * reachable_by_envelopes decides whether a second-order DOF (start inside its velocity
//     band) can reach its target in exactly T, by integrating the two envelope velocity
//     signals min/max of three lines numerically from their breakpoints (no closed form of
//     second_order.cpp is used).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"

namespace steady::otg::testing {

struct SteppedReport {
  bool ok{true};
  std::string why;
  void fail(const std::string& w) {
    if (ok) why = w;
    ok = false;
  }
};

inline bool close_rel(double x, double y, double tol) {
  return std::abs(x - y) <= tol * std::max({1.0, std::abs(x), std::abs(y)});
}

inline SteppedReport check_stepped(const DofProblem& d, const Profile& pr, double T,
                                   double tol = 1e-9) {
  SteppedReport r;
  const Limits& l = d.limits;
  const bool position = d.interface == Interface::Position;
  const double v_tol = tol * std::max({1.0, l.v_max, -l.v_min, std::abs(d.current.v)});
  const double a_tol = tol * std::max({1.0, std::isinf(l.a_max) ? 1.0 : l.a_max,
                                       std::isinf(l.a_min) ? 1.0 : -l.a_min});
  State x = d.current;
  double t = 0.0;
  // The final position's tolerance is relative to the largest position met (as verify_otg.py
  // has it): a motion that passes 1e4 m away carries that rounding into its end.
  double p_scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
  for (std::size_t i = 0; i <= pr.size(); ++i) {
    if (const Step* s = pr.step_at(i)) {
      if (std::abs(s->a - x.a) > a_tol && !std::isinf(l.j_max)) r.fail("acceleration step");
      if (s->sets_v && std::abs(s->v - x.v) > v_tol &&
          !(s->v > x.v ? std::isinf(l.a_max) : std::isinf(l.a_min))) {
        r.fail("velocity step");
      }
      x.a = s->a;
      if (s->sets_v) x.v = s->v;
    }
    if (i == pr.size()) break;
    const Segment& sg = pr[i];
    if (!(sg.duration >= 0.0)) r.fail("negative duration");
    if (std::abs(sg.jerk) > l.j_max * (1.0 + 1e-12)) r.fail("jerk");
    const State y{x.p + sg.duration * (x.v + sg.duration * (x.a / 2 + sg.duration * sg.jerk / 6)),
                  x.v + sg.duration * (x.a + sg.duration * sg.jerk / 2),
                  x.a + sg.duration * sg.jerk};
    for (double a : {x.a, y.a}) {
      if (a > l.a_max + a_tol || a < l.a_min - a_tol) r.fail("acceleration " + std::to_string(a));
    }
    if (position && i >= pr.brake_size()) {
      double lo = std::min(x.v, y.v), hi = std::max(x.v, y.v);
      const double tc = sg.jerk != 0.0 ? -x.a / sg.jerk : -1.0;
      if (tc > 0.0 && tc < sg.duration) {
        const double vc = x.v + tc * (x.a + tc * sg.jerk / 2);
        lo = std::min(lo, vc);
        hi = std::max(hi, vc);
      }
      if (hi > l.v_max + v_tol || lo < l.v_min - v_tol) r.fail("velocity " + std::to_string(hi));
    }
    x = y;
    t += sg.duration;
    p_scale = std::max(p_scale, std::abs(x.p));
  }
  if (!close_rel(t, T, 1e-12)) r.fail("duration " + std::to_string(t));
  if (position && std::abs(x.p - d.target.p) > 1e-8 * p_scale) {
    r.fail("final position " + std::to_string(x.p));
  }
  if (!close_rel(x.v, d.target.v, 1e-8)) r.fail("final velocity " + std::to_string(x.v));
  if (!close_rel(x.a, d.target.a, 1e-9)) r.fail("final acceleration " + std::to_string(x.a));
  return r;
}

/// Integral over [0, T] of the lower (sign = +1: min) or upper (sign = -1: max) envelope
/// of lines c_i + m_i t, exactly: the envelope is linear between the lines' crossings.
inline double envelope_area(const std::vector<std::pair<double, double>>& lines, double T,
                            double sign) {
  auto value = [&](double t) {
    double best = sign * HUGE_VAL;
    for (const auto& [c, m] : lines) {
      const double y = c + m * t;
      best = sign > 0 ? std::min(best, y) : std::max(best, y);
    }
    return best;
  };
  std::vector<double> ts = {0.0, T};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    for (std::size_t j = i + 1; j < lines.size(); ++j) {
      const double dm = lines[i].second - lines[j].second;
      if (dm == 0.0) continue;
      const double t = (lines[j].first - lines[i].first) / dm;
      if (t > 0.0 && t < T) ts.push_back(t);
    }
  }
  std::sort(ts.begin(), ts.end());
  double area = 0.0;
  for (std::size_t i = 0; i + 1 < ts.size(); ++i) {
    area += 0.5 * (value(ts[i]) + value(ts[i + 1])) * (ts[i + 1] - ts[i]);
  }
  return area;
}

/// Second order, position interface, v0 and vf inside the band: can the target be reached
/// in exactly T? (T shorter than the velocity change: no; else D_lo <= dp <= D_hi, header.)
/// slack: a relative margin on the distances (negative: strict, for "certainly not").
inline bool reachable_by_envelopes(const DofProblem& d, double T, double slack) {
  const Limits& l = d.limits;
  const double v0 = d.current.v, vf = d.target.v, dp = d.target.p - d.current.p;
  const double A = l.a_max, B = -l.a_min;
  const double t_v = vf >= v0 ? (vf - v0) / A : (v0 - vf) / B;
  if (T < t_v) return false;
  const double hi = envelope_area({{v0, A}, {vf + B * T, -B}, {l.v_max, 0.0}}, T, +1.0);
  const double lo = envelope_area({{v0, -B}, {vf - A * T, A}, {l.v_min, 0.0}}, T, -1.0);
  // The margin is relative to the areas this T can make: the velocities met (at most |v0|,
  // |vf| and what the larger bound reaches in T, below the band's) times T (a floor of 1 m
  // would hide a tiny motion's optimum).
  const double reach = std::min(std::max(A, B) * T, std::max(l.v_max, -l.v_min));
  const double area = (std::abs(v0) + std::abs(vf) + reach) * T;
  const double m = slack * std::max({std::abs(hi), std::abs(lo), std::abs(dp), area, 1e-300});
  return lo <= dp + m && dp <= hi + m;
}

}  // namespace steady::otg::testing
