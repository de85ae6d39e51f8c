#include "steady/otg/queries.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg {

namespace {

// Calls f(state at its start, jerk, start time, duration) for each piece of the motion over
// [0, horizon]: the profile's segments, then the zero-jerk hold up to the horizon. Stops early
// when f returns true.
template <class F>
void for_each_piece(const Profile& profile, double horizon, F f) noexcept {
  State s = profile.start();
  double t0 = 0.0;
  for (const Segment& seg : profile) {
    if (f(s, seg.jerk, t0, seg.duration)) return;
    s = integrate(s, seg.jerk, seg.duration);
    t0 += seg.duration;
  }
  if (horizon > t0) f(s, 0.0, t0, horizon - t0);
}

// The turning points (v = 0) of a piece strictly inside (0, d), ascending; returns how many.
int turning_points(const State& s, double j, double d, double out[2]) noexcept {
  double roots[2];
  int n = 0;
  if (j == 0.0) {
    if (s.a != 0.0) roots[n++] = -s.v / s.a;
  } else {
    // Stable form: q = -(a + sign(a) sqrt(a^2 - 2 j v)) / 2, roots 2q / j and v / q.
    const double disc = s.a * s.a - 2.0 * j * s.v;
    if (disc >= 0.0) {
      const double q = -0.5 * (s.a + std::copysign(std::sqrt(disc), s.a));
      if (q != 0.0) {
        roots[n++] = 2.0 * q / j;
        roots[n++] = s.v / q;
      } else {
        roots[n++] = 0.0;
      }
    }
  }
  int m = 0;
  for (int i = 0; i < n; ++i) {
    if (roots[i] > 0.0 && roots[i] < d) out[m++] = roots[i];
  }
  if (m == 2 && out[0] > out[1]) std::swap(out[0], out[1]);
  return m;
}

}  // namespace

std::size_t segment_index(const Profile& profile, double t) noexcept {
  double t0 = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (t - t0 <= profile[i].duration) return i;
    t0 += profile[i].duration;
  }
  return profile.size();
}

double jerk_at(const Profile& profile, double t) noexcept {
  const std::size_t i = segment_index(profile, t);
  return i < profile.size() ? profile[i].jerk : 0.0;
}

std::optional<double> first_time_at_position(const Profile& profile, double position,
                                             double horizon) noexcept {
  const double band = detail::kPositionReached * std::max(1.0, std::abs(position));
  std::optional<double> found;
  for_each_piece(profile, horizon, [&](const State& s, double j, double t0, double d) {
    double cuts[4] = {0.0, 0.0, 0.0, 0.0};
    const int n = turning_points(s, j, d, cuts + 1);
    cuts[n + 1] = d;
    auto f = [&](double tau) { return integrate(s, j, tau).p - position; };
    // Monotone pieces [cuts[i], cuts[i + 1]], in order.
    for (int i = 0; i <= n; ++i) {
      double lo = cuts[i], hi = cuts[i + 1];
      const double f_lo = f(lo), f_hi = f(hi);
      if (std::abs(f_lo) <= band) {
        found = t0 + lo;
        return true;
      }
      const bool crosses = f_hi == 0.0 || (f_lo < 0.0) != (f_hi < 0.0);
      if (!crosses) {
        if (!(std::abs(f_hi) <= band)) continue;
        // A touch: the closest approach of a monotone piece is its end (a turning point, or
        // where the next piece goes on and crosses within the band).
        found = t0 + hi;
        return true;
      }
      // f(lo) and f(hi) lie on either side of 0 (or f(hi) = 0): bisect to the last bit.
      const bool rising = f_hi > f_lo;
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        if (!(mid > lo && mid < hi)) break;
        ((f(mid) < 0.0) == rising ? lo : hi) = mid;
      }
      found = t0 + hi;
      return true;
    }
    return false;
  });
  return found;
}

PositionExtrema position_extrema(const Profile& profile, double horizon) noexcept {
  const State& start = profile.start();
  PositionExtrema e{start.p, 0.0, start.p, 0.0};
  auto consider = [&e](double p, double t) {
    if (p < e.p_min) e = {p, t, e.p_max, e.t_max};
    if (p > e.p_max) e = {e.p_min, e.t_min, p, t};
  };
  for_each_piece(profile, horizon, [&](const State& s, double j, double t0, double d) {
    double roots[2];
    const int n = turning_points(s, j, d, roots);
    for (int i = 0; i < n; ++i) consider(integrate(s, j, roots[i]).p, t0 + roots[i]);
    consider(integrate(s, j, d).p, t0 + d);
    return false;
  });
  return e;
}

}  // namespace steady::otg
