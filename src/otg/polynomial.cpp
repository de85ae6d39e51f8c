#include "polynomial.hpp"

#include <algorithm>
#include <cmath>

#include "tolerances.hpp"

namespace steady::otg::detail {

double Poly::operator()(double x) const noexcept {
  double r = c_[degree_];
  for (int i = degree_ - 1; i >= 0; --i) r = r * x + c_[i];
  return r;
}

double Poly::magnitude(double x) const noexcept {
  const double ax = std::abs(x);
  double r = std::abs(c_[degree_]);
  for (int i = degree_ - 1; i >= 0; --i) r = r * ax + std::abs(c_[i]);
  return r;
}

Poly Poly::derivative() const noexcept {
  Poly d;
  if (degree_ == 0) return d;
  d.degree_ = degree_ - 1;
  for (int i = 1; i <= degree_; ++i) d.c_[i - 1] = c_[i] * i;
  d.trim();
  return d;
}

Poly operator+(const Poly& a, const Poly& b) noexcept {
  Poly r;
  r.degree_ = std::max(a.degree_, b.degree_);
  for (int i = 0; i <= r.degree_; ++i) r.c_[i] = a.c_[i] + b.c_[i];
  r.trim();
  return r;
}

Poly operator-(const Poly& a, const Poly& b) noexcept {
  Poly r;
  r.degree_ = std::max(a.degree_, b.degree_);
  for (int i = 0; i <= r.degree_; ++i) r.c_[i] = a.c_[i] - b.c_[i];
  r.trim();
  return r;
}

Poly operator*(const Poly& a, const Poly& b) noexcept {
  Poly r;
  // Callers keep the degrees within kMaxDegree (profile families are of degree <= 6).
  r.degree_ = std::min(a.degree_ + b.degree_, Poly::kMaxDegree);
  for (int i = 0; i <= a.degree_; ++i) {
    for (int j = 0; j <= b.degree_ && i + j <= Poly::kMaxDegree; ++j) {
      r.c_[i + j] += a.c_[i] * b.c_[j];
    }
  }
  r.trim();
  return r;
}

Poly operator*(double s, const Poly& a) noexcept {
  Poly r = a;
  for (int i = 0; i <= r.degree_; ++i) r.c_[i] *= s;
  r.trim();
  return r;
}

namespace {

// Fixed-degree kernels: the degree N is a template argument so that every Horner loop unrolls
// and no Poly is copied. c points to the N + 1 coefficients in ascending powers, c[N] != 0.

template <int N>
double value(const double* c, double x) noexcept {
  double r = c[N];
  for (int i = N - 1; i >= 0; --i) r = r * x + c[i];
  return r;
}

template <int N>
double magnitude(const double* c, double x) noexcept {
  const double ax = std::abs(x);
  double r = std::abs(c[N]);
  for (int i = N - 1; i >= 0; --i) r = r * ax + std::abs(c[i]);
  return r;
}

// The root in [a, b] where f(a) = fa and f(b) = fb differ in sign and f has no other root:
// steps kept inside the bracket, bisection when a step leaves it. Far from the root,
// Laguerre's step: where f is flat over most of the bracket (a quartic dominated by x^4
// with its root near the end at 0), Newton's step overshoots or creeps. Near it, Newton's
// step with the curvature correction (third order). Stops, relative to the root (a root
// near 0 in a wide bracket keeps its digits), when the Taylor expansion at x bounds the
// error of the corrected step below 1e-17 of the root (a tenth of its rounding), when a
// step is below 1e-15 of it, or when the bracket is that narrow.
//
// The iterations are serial, each a polynomial evaluation and a division long, and they lie
// on a calculation's critical path. Certain: f is known to stay away from zero everywhere but
// at its one simple root (certain_variations), so its signs can be trusted anywhere in the
// bracket; then the work goes into needing fewer iterations:
//  * the start: f at the bracket's quartiles, evaluated together (independent chains, at
//    about the latency of one), narrows the bracket to a quarter, and the false-position
//    point of that quarter starts within a few percent of the root (that of the whole
//    bracket of a quartic dominated by x^4 starts near the bracket's end, 90% off);
//  * the step near the root: with the third-order term of the series reversion as well
//    (fourth order), which from a few percent off reaches full precision in two evaluations.
// Otherwise (a bracket between critical points, maybe next to a double root whose
// neighbourhood is rounding noise) the false-position start and the third-order step, whose
// results there the polynomial tests hold to the reference.
template <int N, bool Certain = false>
double bracketed_root(const double* c, double a, double b, double fa, double fb) noexcept {
  if constexpr (Certain) {
    const double h = 0.25 * (b - a);
    const double x1 = a + h, x2 = a + 2.0 * h, x3 = b - h;
    const double f1 = value<N>(c, x1), f2 = value<N>(c, x2), f3 = value<N>(c, x3);
    const bool below = fa < 0.0;
    // A quartile at exactly zero is the root; else one of the quarters has the sign change.
    if (f1 == 0.0) return x1;
    if (f2 == 0.0) return x2;
    if (f3 == 0.0) return x3;
    if ((f1 < 0.0) != below) {
      b = x1, fb = f1;
    } else if ((f2 < 0.0) != below) {
      a = x1, fa = f1, b = x2, fb = f2;
    } else if ((f3 < 0.0) != below) {
      a = x2, fa = f2, b = x3, fb = f3;
    } else {
      a = x3, fa = f3;
    }
  }
  double x = a - fa * (b - a) / (fb - fa);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  for (int it = 0; it < 80; ++it) {
    // Taylor coefficients at x: f(x + s) = t[0] + t[1] s + ... + t[N] s^N. The loops are
    // unrolled by request: left as loops, GCC 12 kept t in memory, a chain of stores and
    // loads in every iteration (a fifth of a 1-DOF calculation's time went there).
    double t[N + 1];
    if constexpr (Certain && N == 4) {
      // The quartic's Taylor coefficients in pairs (Estrin's scheme): half the dependent
      // multiply-adds of the nested Horner loops below, on the iteration's critical path.
      const double x2 = x * x;
      t[0] = (c[0] + c[1] * x) + x2 * ((c[2] + c[3] * x) + c[4] * x2);
      t[1] = (c[1] + 2.0 * c[2] * x) + x2 * (3.0 * c[3] + 4.0 * c[4] * x);
      t[2] = (c[2] + 3.0 * c[3] * x) + 6.0 * c[4] * x2;
      t[3] = c[3] + 4.0 * c[4] * x;
      t[4] = c[4];
    } else {
      t[0] = c[N];
#pragma GCC unroll 8
      for (int k = 1; k <= N; ++k) t[k] = 0.0;
#pragma GCC unroll 8
      for (int i = N - 1; i >= 0; --i) {
#pragma GCC unroll 8
        for (int k = N - i; k >= 1; --k) t[k] = t[k] * x + t[k - 1];
        t[0] = t[0] * x + c[i];
      }
    }
    const double fx = t[0];
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (fa < 0.0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
    }
    // A division for the step (near a root at 0, x - (c1 x) / c1 is exactly 0), the reciprocal
    // for the rest (in parallel with it). When t[1] = 0, s is infinite and the step below
    // fails the bracket test.
    const double s = -fx / t[1];  // Newton
    const double inv = 1.0 / t[1];
    const double r2 = t[2] * inv;
    double r3 = 0.0;
    if constexpr (N >= 3) r3 = t[3] * inv;
    double next, error = HUGE_VAL;
    const double as = std::abs(s);
    // The third-order term's coefficient: with it the step is s - r2 s^2 + beta s^3.
    const double beta = 2.0 * r2 * r2 - r3;
    if (!(std::abs(r2 * s) <= 0.5 && as <= 0.0625 * std::abs(x))) {
      // Laguerre's step; a negative discriminant (complex roots near) leaves Newton's.
      const double disc = (N - 1) * ((N - 1) * t[1] * t[1] - 2.0 * N * fx * t[2]);
      next = disc >= 0.0 ? x - N * fx / (t[1] + std::copysign(std::sqrt(disc), t[1])) : x + s;
    } else if (!Certain || !(std::abs(beta * s * s) <= 0.25)) {
      // f(x + sc) = (t3 - 2 t2 r2) s^3 + t2 r2^2 s^4 + t4 sc^4 + ... with sc = s - r2 s^2.
      const double sc = s - r2 * s * s;
      const double asc = std::abs(sc);
      double residual =
          std::abs(2.0 * t[2] * r2) * as * as * as + std::abs(t[2] * r2 * r2) * as * as * as * as;
      double power = asc * asc;
      for (int k = 3; k <= N; ++k) {
        power *= asc;
        residual += std::abs(t[k]) * power;
      }
      next = x + sc;
      // 2: room for f' varying over the step. Only a step small against x stops (as here):
      // then x, next and the root are alike, and neither the rounding of s nor that of f(x)
      // is larger than at the root.
      error = 2.0 * residual * std::abs(inv);
    } else {
      // sg = s - r2 s^2 + beta s^3 cancels f's terms up to s^3 (t0 = -t1 s, t2 = t1 r2,
      // t3 = t1 r3): f(x + sg) = t2 ((r2^2 + 2 beta) s^4 - 2 r2 beta s^5 + beta^2 s^6)
      //   + t3 (sg^3 - s^3) + t4 sg^4 + ..., and sg^3 - s^3 = d (sg^2 + sg s + s^2) with
      // d = sg - s = (beta s - r2) s^2.
      const double d = (beta * s - r2) * s * s;
      const double sg = s + d;
      const double asg = std::abs(sg);
      const double s4 = as * as * as * as;
      double residual =
          std::abs(t[2]) * (std::abs(r2 * r2 + 2.0 * beta) * s4 +
                            std::abs(2.0 * r2 * beta) * s4 * as + beta * beta * s4 * as * as);
      if constexpr (N >= 3) residual += std::abs(t[3] * d) * (asg * asg + asg * as + as * as);
      double power = asg * asg * asg;
#pragma GCC unroll 8
      for (int k = 4; k <= N; ++k) {
        power *= asg;
        residual += std::abs(t[k]) * power;
      }
      next = x + sg;
      error = 2.0 * residual * std::abs(inv);  // as for the third-order step
    }
    if (!(next > a && next < b)) {
      if (next == x) return x;  // a step below the rounding of x
      next = 0.5 * (a + b);
      error = HUGE_VAL;
    }
    const double size = std::abs(next);
    if (error <= kRootResidual * size || std::abs(next - x) <= kRootStep * size ||
        b - a <= kRootStep * std::max(std::abs(a), std::abs(b))) {
      return next;
    }
    x = next;
  }
  return x;
}

// Appends x to the ascending roots[0 .. count) unless it repeats the last one (relative
// 1e-14) or the capacity Poly::kMaxDegree is reached.
inline void append_root(double x, double* roots, int& count) noexcept {
  if (count > 0 && std::abs(x - roots[count - 1]) <= kSameRoot * std::max(1.0, std::abs(x))) return;
  if (count < Poly::kMaxDegree) roots[count++] = x;
}

// How many roots p +- eps has in (lo, hi) by Descartes' rule of signs, when that count is
// certain and the same for both: the sign variations of the coefficients of
// (1 + y)^N p(lo + (hi - lo) / (1 + y)), whose positive roots y are the roots in (lo, hi).
// -1 when a coefficient lies within its rounding of zero, the two counts differ, or they
// exceed 1 (Descartes bounds the count only from above).
//
// 0: |p| > eps on the whole interval. 1: p has one simple root there, with p(lo) and p(hi)
// beyond eps on either side, and nowhere else comes within eps of zero (it would add roots
// to p + eps or p - eps).
template <int N>
int certain_variations(const double* c, double lo, double hi, double eps) noexcept {
  // a: p(lo + w t) in powers of t, m: the same on |c| and |lo| (bounds the rounding).
  // Unrolled for the reason bracketed_root's loops are.
  double a[N + 1], m[N + 1];
#pragma GCC unroll 8
  for (int i = 0; i <= N; ++i) a[i] = c[i], m[i] = std::abs(c[i]);
  const double alo = std::abs(lo);
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) {
#pragma GCC unroll 8
    for (int i = N - 1; i >= k; --i) a[i] += lo * a[i + 1], m[i] += alo * m[i + 1];
  }
  const double w = hi - lo;
  double power = 1.0;
#pragma GCC unroll 8
  for (int i = 0; i <= N; ++i, power *= w) a[i] *= power, m[i] *= power;
  // q(y) = sum a_i (1 + y)^(N - i): the reversed coefficients shifted by 1.
  double q[N + 1], qm[N + 1];
#pragma GCC unroll 8
  for (int i = 0; i <= N; ++i) q[i] = a[N - i], qm[i] = m[N - i];
#pragma GCC unroll 8
  for (int k = 0; k < N; ++k) {
#pragma GCC unroll 8
    for (int i = N - 1; i >= k; --i) q[i] += q[i + 1], qm[i] += qm[i + 1];
  }
  // p + s eps adds s eps (1 + y)^N: s eps C(N, k) to q_k.
  int counts[2] = {0, 0};
#pragma GCC unroll 8
  for (int side = 0; side < 2; ++side) {
    const double shift = side == 0 ? eps : -eps;
    double binomial = 1.0, previous = 0.0;
#pragma GCC unroll 8
    for (int k = 0; k <= N; ++k) {
      const double x = q[k] + shift * binomial;
      if (!(std::abs(x) > kDescartesMargin * (qm[k] + eps * binomial))) return -1;
      if (k > 0 && (x < 0.0) != (previous < 0.0)) ++counts[side];
      previous = x;
      binomial = binomial * (N - k) / (k + 1);
    }
  }
  return counts[0] == counts[1] && counts[0] <= 1 ? counts[0] : -1;
}

// The sign p'' (a quadratic for N <= 4) keeps on [lo, hi], by a margin far above the
// rounding of its terms: +1, -1, or 0 when it may change or vanish. Tested at the ends, and
// at the vertex when it lies inside and p'' opens away from the sign at the ends (upward
// there and positive at both ends, it may still dip below zero between them).
template <int N>
int curvature_sign(const double* c, double lo, double hi) noexcept {
  static_assert(N == 3 || N == 4);
  double q2 = 0.0;  // p''(x) = q2 x^2 + q1 x + q0
  if constexpr (N == 4) q2 = 12.0 * c[4];
  const double q1 = 6.0 * c[3], q0 = 2.0 * c[2];
  auto sign_at = [&](double x) {
    const double v = (q2 * x + q1) * x + q0;
    const double margin =
        kCurvatureMargin *
        ((std::abs(q2) * std::abs(x) + std::abs(q1)) * std::abs(x) + std::abs(q0));
    return v > margin ? 1 : v < -margin ? -1 : 0;
  };
  const int s = sign_at(lo);
  if (s == 0 || sign_at(hi) != s) return 0;
  if (q2 != 0.0 && (q2 > 0.0) == (s > 0)) {
    const double vertex = -q1 / (2.0 * q2);
    if (vertex > lo && vertex < hi && sign_at(vertex) != s) return 0;
  }
  return s;
}

// real_roots for degree N.
template <int N>
int roots_of(const double* c, double lo, double hi, double* roots) noexcept {
  if constexpr (N == 1) {
    const double x = -c[0] / c[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  } else if constexpr (N == 2) {  // closed form, stable against cancellation
    const double a = c[2], b = c[1], c0 = c[0];
    const double disc = b * b - 4.0 * a * c0;
    if (disc < 0.0) {
      // A double root pushed below zero by rounding still counts.
      const double x = -b / (2.0 * a);
      if (-disc <= kTouchesZero * b * b && x >= lo && x <= hi) {
        roots[0] = x;
        return 1;
      }
      return 0;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double x1 = q / a, x2 = q != 0.0 ? c0 / q : x1;
    if (x1 > x2) std::swap(x1, x2);
    int count = 0;
    if (x1 >= lo && x1 <= hi) roots[count++] = x1;
    if (x2 >= lo && x2 <= hi && x2 != x1) roots[count++] = x2;
    return count;
  } else {
    // Most intervals hold no root or one: Descartes' rule tells them apart cheaply. The
    // shift is what counts as touching zero below (double roots).
    if (lo < hi) {
      const double eps = kTouchesZero * magnitude<N>(c, std::max(std::abs(lo), std::abs(hi)));
      const double f_lo = value<N>(c, lo), f_hi = value<N>(c, hi);
      if constexpr (N <= 4) {
        // Cheaper still, when p is convex or concave on [lo, hi] and beyond eps at both ends:
        // with a sign change it has one simple root there and comes within eps of zero
        // nowhere else (what Descartes' count 1 guarantees); without one, on the side its
        // curvature bends away from (convex and negative at both ends, concave and positive),
        // it stays beyond eps throughout: no root.
        const int s_lo = f_lo > eps ? 1 : f_lo < -eps ? -1 : 0;
        const int s_hi = f_hi > eps ? 1 : f_hi < -eps ? -1 : 0;
        if (s_lo != 0 && s_hi != 0) {
          const int curvature = curvature_sign<N>(c, lo, hi);
          if (curvature != 0 && s_lo != s_hi) {
            roots[0] = bracketed_root<N, true>(c, lo, hi, f_lo, f_hi);
            return 1;
          }
          if (curvature != 0 && s_lo == -curvature) return 0;
        }
      }
      const int v = certain_variations<N>(c, lo, hi, eps);
      if (v == 0) return 0;
      if (v == 1) {
        roots[0] = bracketed_root<N, true>(c, lo, hi, f_lo, f_hi);
        return 1;
      }
    }
    // Critical points split [lo, hi] into monotone pieces: crit = lo, the roots of p' in
    // [lo, hi] (at most Poly::kMaxDegree), hi.
    double dc[N];
    for (int i = 1; i <= N; ++i) dc[i - 1] = c[i] * i;
    double crit[Poly::kMaxDegree + 2];
    const int nc = roots_of<N - 1>(dc, lo, hi, crit + 1);
    crit[0] = lo;
    crit[nc + 1] = hi;
    // Walked in ascending order, so the roots come out sorted: a piece's root lies inside it,
    // a critical point that touches zero (a double root) between its two pieces.
    int count = 0;
    double xa = lo;
    double fa = value<N>(c, xa);
    for (int i = 0; i <= nc; ++i) {
      const double xb = crit[i + 1];
      const double fb = value<N>(c, xb);
      if (fa == 0.0) {
        append_root(xa, roots, count);
      } else if ((fa < 0.0) != (fb < 0.0) && fb != 0.0) {
        append_root(bracketed_root<N>(c, xa, xb, fa, fb), roots, count);
      }
      // A critical point that touches zero within rounding is a double root.
      if (i < nc && std::abs(fb) <= kTouchesZero * magnitude<N>(c, xb))
        append_root(xb, roots, count);
      xa = xb;
      fa = fb;
    }
    if (fa == 0.0) append_root(xa, roots, count);
    return count;
  }
}

}  // namespace

int real_roots(const Poly& p, double lo, double hi, double* roots) noexcept {
  if (!(lo <= hi)) return 0;
  const double* c = p.coefficients();
  switch (p.degree()) {
    case 1:
      return roots_of<1>(c, lo, hi, roots);
    case 2:
      return roots_of<2>(c, lo, hi, roots);
    case 3:
      return roots_of<3>(c, lo, hi, roots);
    case 4:
      return roots_of<4>(c, lo, hi, roots);
    case 5:
      return roots_of<5>(c, lo, hi, roots);
    case 6:
      return roots_of<6>(c, lo, hi, roots);
    case 7:
      return roots_of<7>(c, lo, hi, roots);
    case 8:
      return roots_of<8>(c, lo, hi, roots);
    default:  // constants
      return 0;
  }
}

}  // namespace steady::otg::detail
