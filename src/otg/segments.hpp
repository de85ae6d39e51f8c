#pragma once
// Internal: a short list of constant-jerk segments (an extremal profile of one family) and
// its exact integration with limit checks. All in one DOF's normalized units.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "steady/otg/profile.hpp"
#include "steady/otg/state.hpp"
#include "tolerances.hpp"

namespace steady::otg::detail {

/// Up to 8 segments: the 7 of a full profile plus room for a degenerate split.
struct Segments {
  std::array<Segment, 8> s;  // s[0 .. n) are set; the rest is not read
  int n{0};

  Segments() noexcept = default;
  // The whole array is copied as bytes (a fixed size, so a few vector moves rather than a
  // call for a variable length; the unused entries' bytes are never read as values).
  Segments(const Segments& o) noexcept : n(o.n) { std::memcpy(s.data(), o.s.data(), sizeof s); }
  Segments& operator=(const Segments& o) noexcept {
    n = o.n;
    std::memcpy(s.data(), o.s.data(), sizeof s);
    return *this;
  }

  void add(double duration, double jerk) noexcept { s[n++] = {duration, jerk}; }
  double duration() const noexcept {
    double t = 0.0;
    for (int i = 0; i < n; ++i) t += s[i].duration;
    return t;
  }
};

/// Integrates one segment. A zero-jerk segment entered with |a| at rounding level is a
/// cruise: it is integrated with a = 0 exactly, as the calculator makes it exact in the
/// output (exactness.cpp, make_cruises_exact). Normalized units: |a| bounds are 1.
inline State advance(State x, const Segment& sg) noexcept {
  if (sg.jerk == 0.0 && std::abs(x.a) <= kZeroAcceleration) x.a = 0.0;
  return integrate(x, sg.jerk, sg.duration);
}

/// The range [lo, hi] of the velocity over a segment from x that ends at y.
inline void velocity_range_of(const State& x, const State& y, const Segment& sg, double& lo,
                              double& hi) noexcept {
  lo = std::min(x.v, y.v), hi = std::max(x.v, y.v);
  if (sg.jerk != 0.0) {
    const double tc = -x.a / sg.jerk;
    if (tc > 0.0 && tc < sg.duration) {
      const double vc = x.v - x.a * x.a / (2.0 * sg.jerk);
      lo = std::min(lo, vc);
      hi = std::max(hi, vc);
    }
  }
}

/// The largest |position| inside a segment from x, where the velocity passes through zero
/// (lo < 0 < hi: the velocity's range over the segment; 0 when it does not).
inline double turning_p(const State& x, const Segment& sg, double lo, double hi) noexcept {
  if (!(lo < 0.0 && hi > 0.0)) return 0.0;
  const double v = x.v, a = x.a, j = sg.jerk, T = sg.duration;
  double out = 0.0;
  auto at = [&](double t) {
    if (t > 0.0 && t < T)
      out = std::max(out, std::abs(x.p + t * (v + t * (0.5 * a + t * j / 6.0))));
  };
  if (j == 0.0) {
    if (a != 0.0) at(-v / a);
    return out;
  }
  const double disc = a * a - 2.0 * j * v;  // v + a t + j t^2 / 2 = 0
  if (!(disc >= 0.0)) return out;
  const double q = -(a + std::copysign(std::sqrt(disc), a));
  at(q / j);
  if (q != 0.0) at(2.0 * v / q);
  return out;
}

/// Bounds a profile must respect, with their tolerances (each velocity bound its own: a
/// tolerance of the larger one would let the smaller one be broken by more than its
/// precision when they differ by orders of magnitude).
struct Box {
  double v_lo, v_hi, a_lo, a_hi;
  bool check_velocity;
  double tol_v_lo, tol_v_hi, tol_a, tol_t;
};

/// Integrates segs from start; false if a duration is negative beyond tol_t or a limit is
/// broken beyond its tolerance (velocity extremes inside segments included). Durations
/// within tolerance below zero are clamped to zero in place.
inline bool integrate_checked(Segments& segs, const State& start, const Box& box, State& end,
                              double* p_scale = nullptr) noexcept {
  State x = start;
  double p_max = std::abs(x.p);
  // A start outside the velocity band (after a brake) heads into it; the band holds from
  // the end of the segment that enters it.
  bool entered =
      !box.check_velocity || (x.v <= box.v_hi + box.tol_v_hi && x.v >= box.v_lo - box.tol_v_lo);
  for (int i = 0; i < segs.n; ++i) {
    Segment& sg = segs.s[i];
    if (!(sg.duration >= -box.tol_t)) return false;
    if (sg.duration < 0.0) sg.duration = 0.0;
    const State y = advance(x, sg);
    if (y.a > box.a_hi + box.tol_a || y.a < box.a_lo - box.tol_a) return false;
    double lo, hi;
    velocity_range_of(x, y, sg, lo, hi);
    if (!entered) {
      // Entering from below (or above) must end inside and not cross to the far side.
      if (x.v < box.v_lo && hi >= box.v_lo - box.tol_v_lo) {
        if (hi > box.v_hi + box.tol_v_hi || y.v < box.v_lo - box.tol_v_lo) return false;
        entered = true;
      } else if (x.v > box.v_hi && lo <= box.v_hi + box.tol_v_hi) {
        if (lo < box.v_lo - box.tol_v_lo || y.v > box.v_hi + box.tol_v_hi) return false;
        entered = true;
      }
    } else if (box.check_velocity) {
      if (hi > box.v_hi + box.tol_v_hi || lo < box.v_lo - box.tol_v_lo) return false;
    }
    x = y;
    p_max = std::max(p_max, std::abs(x.p));
  }
  end = x;
  if (p_scale) *p_scale = p_max;
  return true;
}

}  // namespace steady::otg::detail
