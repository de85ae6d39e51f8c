#include "steady/otg/profile.hpp"

#include <algorithm>
#include <cmath>

namespace steady::otg {

bool Profile::split(std::size_t i, const Segment& first, const Segment& second) noexcept {
  if (count_ >= kCapacity || i >= count_) return false;
  for (std::size_t k = count_; k > i + 1; --k) segments_[k] = segments_[k - 1];
  segments_[i] = first;
  segments_[i + 1] = second;
  if (i < brake_count_) ++brake_count_;
  for (std::size_t s = 0; s < step_count_; ++s) {
    if (steps_[s].segment > i) ++steps_[s].segment;  // a step at i stays at the first part
  }
  ++count_;
  return true;
}

double Profile::duration() const noexcept {
  double t = 0.0;
  for (const Segment& s : *this) t += s.duration;
  return t;
}

State Profile::at(double t) const noexcept {
  Cursor from_start;  // invalid: the walk starts at the first segment
  return at(t, from_start);
}

State Profile::at(double t, Cursor& cursor) const noexcept {
  if (step_count_ > 0) return at_stepped(t, cursor);
  std::size_t i = 0;
  State s = start_;
  double t0 = 0.0;
  // Every segment before the cursor's ended before the last t (t_last - t0_k > d_k, the
  // test below), so also before a later t: the subtraction is monotone.
  if (cursor.valid && cursor.index <= count_ && t >= cursor.t_last) {
    i = cursor.index;
    s = cursor.start;
    t0 = cursor.t_start;
  }
  for (; i < count_; ++i) {
    const Segment& seg = segments_[i];
    const double local = t - t0;
    if (local <= seg.duration) {
      cursor = {i, t0, t, s, true};
      return integrate(s, seg.jerk, std::max(local, 0.0));
    }
    s = integrate(s, seg.jerk, seg.duration);
    t0 += seg.duration;
  }
  cursor = {count_, t0, t, s, true};
  return integrate(s, 0.0, t - t0);
}

// The cursor keeps the state at its segment's start before that segment's step.
State Profile::at_stepped(double t, Cursor& cursor) const noexcept {
  std::size_t i = 0;
  State s = start_;
  double t0 = 0.0;
  if (cursor.valid && cursor.index <= count_ && t >= cursor.t_last) {
    i = cursor.index;
    s = cursor.start;
    t0 = cursor.t_start;
  }
  for (; i < count_; ++i) {
    const Segment& seg = segments_[i];
    const double local = t - t0;
    if (local <= seg.duration) {
      cursor = {i, t0, t, s, true};
      return integrate(enter(i, s), seg.jerk, std::max(local, 0.0));
    }
    s = integrate(enter(i, s), seg.jerk, seg.duration);
    t0 += seg.duration;
  }
  cursor = {count_, t0, t, s, true};
  return integrate(enter(count_, s), 0.0, std::max(t - t0, 0.0));
}

State Profile::final_state() const noexcept {
  State s = start_;
  if (step_count_ == 0) {
    for (const Segment& seg : *this) s = integrate(s, seg.jerk, seg.duration);
    return s;
  }
  for (std::size_t i = 0; i < count_; ++i) {
    s = integrate(enter(i, s), segments_[i].jerk, segments_[i].duration);
  }
  return enter(count_, s);
}

PositionExtrema Profile::position_extrema() const noexcept {
  PositionExtrema e{start_.p, 0.0, start_.p, 0.0};
  auto consider = [&e](double p, double t) {
    if (p < e.p_min) e = {p, t, e.p_max, e.t_max};
    if (p > e.p_max) e = {e.p_min, e.t_min, p, t};
  };
  State s = start_;
  double t0 = 0.0;
  for (std::size_t k = 0; k < count_; ++k) {
    const Segment& seg = segments_[k];
    s = enter(k, s);
    // Velocity roots inside the segment: v + a t + j t^2 / 2 = 0.
    const double j = seg.jerk;
    double roots[2];
    int n = 0;
    if (j == 0.0) {
      if (s.a != 0.0) roots[n++] = -s.v / s.a;
    } else {
      // Stable form: q = -(a + sign(a) sqrt(a^2 - 2 j v)) / 2, roots q / (j/2) and v / q;
      // a jerk near zero (a blend's plateau) must not cancel.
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
    for (int i = 0; i < n; ++i) {
      if (roots[i] > 0.0 && roots[i] < seg.duration) {
        consider(integrate(s, j, roots[i]).p, t0 + roots[i]);
      }
    }
    s = integrate(s, j, seg.duration);
    t0 += seg.duration;
    consider(s.p, t0);
  }
  return e;
}

}  // namespace steady::otg
