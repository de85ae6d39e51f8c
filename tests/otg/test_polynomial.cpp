// real_roots (src/otg/polynomial.cpp) against hand cases, against polynomials built from known
// roots, and against a slow reference: the recursive algorithm real_roots had before its
// fixed-degree rewrite (generic Poly evaluation, critical points by recursion, plain
// bracketed Newton, sort), copied here unchanged in what it returns.
//
// Random cases: seeded; STEADY_POLY_COUNT=N sets the number per random test (default 20000).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include "polynomial.hpp"

namespace steady::otg::detail {
namespace {

// --- The reference: the previous real_roots -----------------------------------------------

double reference_bracketed_root(const Poly& p, const Poly& dp, double a, double b, double fa,
                                double fb) {
  const double scale = std::max(std::abs(a), std::abs(b));
  double x = a - fa * (b - a) / (fb - fa);
  if (!(x > a && x < b)) x = 0.5 * (a + b);
  for (int it = 0; it < 80; ++it) {
    const double fx = p(x);
    if (fx == 0.0) return x;
    if ((fx < 0.0) == (fa < 0.0)) {
      a = x;
      fa = fx;
    } else {
      b = x;
    }
    const double d = dp(x);
    double next = d != 0.0 ? x - fx / d : 0.5 * (a + b);
    if (!(next > a && next < b)) next = 0.5 * (a + b);
    if (std::abs(next - x) <= 1e-15 * scale || b - a <= 1e-15 * scale) return next;
    x = next;
  }
  return x;
}

int reference_real_roots(const Poly& p, double lo, double hi, double* roots) {
  if (!(lo <= hi)) return 0;
  const int n = p.degree();
  if (n == 0) return 0;
  if (n == 1) {
    const double x = -p[0] / p[1];
    if (x >= lo && x <= hi) {
      roots[0] = x;
      return 1;
    }
    return 0;
  }
  if (n == 2) {
    const double a = p[2], b = p[1], c = p[0];
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0) {
      const double x = -b / (2.0 * a);
      if (-disc <= 1e-12 * b * b && x >= lo && x <= hi) {
        roots[0] = x;
        return 1;
      }
      return 0;
    }
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    double x1 = q / a, x2 = q != 0.0 ? c / q : x1;
    if (x1 > x2) std::swap(x1, x2);
    int count = 0;
    if (x1 >= lo && x1 <= hi) roots[count++] = x1;
    if (x2 >= lo && x2 <= hi && x2 != x1) roots[count++] = x2;
    return count;
  }
  const Poly dp = p.derivative();
  double crit[Poly::kMaxDegree + 2];
  const int nc = reference_real_roots(dp, lo, hi, crit + 1);
  crit[0] = lo;
  crit[nc + 1] = hi;
  int count = 0;
  double found[2 * Poly::kMaxDegree + 2];
  double xa = crit[0];
  double fa = p(xa);
  for (int i = 0; i <= nc; ++i) {
    const double xb = crit[i + 1];
    const double fb = p(xb);
    if (fa == 0.0) {
      found[count++] = xa;
    } else if ((fa < 0.0) != (fb < 0.0) && fb != 0.0) {
      found[count++] = reference_bracketed_root(p, dp, xa, xb, fa, fb);
    }
    xa = xb;
    fa = fb;
  }
  if (fa == 0.0) found[count++] = xa;
  for (int i = 1; i <= nc; ++i) {
    const double x = crit[i];
    if (std::abs(p(x)) <= 1e-12 * p.magnitude(x)) found[count++] = x;
  }
  std::sort(found, found + count);
  int out = 0;
  for (int i = 0; i < count && out < Poly::kMaxDegree; ++i) {
    if (out > 0 &&
        std::abs(found[i] - roots[out - 1]) <= 1e-14 * std::max(1.0, std::abs(found[i]))) {
      continue;
    }
    roots[out++] = found[i];
  }
  return out;
}

// --- Helpers --------------------------------------------------------------------------------

std::vector<double> roots_of(const Poly& p, double lo, double hi) {
  double r[Poly::kMaxDegree];
  const int n = real_roots(p, lo, hi, r);
  return {r, r + n};
}

std::vector<double> reference_roots_of(const Poly& p, double lo, double hi) {
  double r[Poly::kMaxDegree];
  const int n = reference_real_roots(p, lo, hi, r);
  return {r, r + n};
}

// lead * prod (x - r_i) * prod (x^2 + b_j x + c_j), multiplied out in long double and rounded.
Poly from_factors(double lead, const std::vector<double>& real_roots_,
                  const std::vector<std::pair<double, double>>& quadratics = {}) {
  long double c[Poly::kMaxDegree + 1] = {lead};
  int n = 0;
  auto times = [&](long double f0, long double f1, long double f2, int degree) {
    long double r[Poly::kMaxDegree + 1] = {};
    for (int i = 0; i <= n; ++i) {
      r[i] += c[i] * f0;
      r[i + 1] += c[i] * f1;
      if (degree == 2) r[i + 2] += c[i] * f2;
    }
    n += degree;
    std::copy(r, r + n + 1, c);
  };
  for (double x : real_roots_) times(-static_cast<long double>(x), 1.0L, 0.0L, 1);
  for (auto [b, cc] : quadratics) times(cc, b, 1.0L, 2);
  switch (n) {
    case 0:
      return Poly(static_cast<double>(c[0]));
    case 1:
      return Poly::from({double(c[0]), double(c[1])});
    case 2:
      return Poly::from({double(c[0]), double(c[1]), double(c[2])});
    case 3:
      return Poly::from({double(c[0]), double(c[1]), double(c[2]), double(c[3])});
    case 4:
      return Poly::from({double(c[0]), double(c[1]), double(c[2]), double(c[3]), double(c[4])});
    default: {
      Poly p(static_cast<double>(c[0]), static_cast<double>(c[1]));
      Poly xk(0.0, 1.0);
      Poly power = xk;
      for (int i = 2; i <= n; ++i) {
        power = power * xk;
        p = p + static_cast<double>(c[i]) * power;
      }
      return p;
    }
  }
}

long double value_ld(const Poly& p, long double x) {
  long double r = p[p.degree()];
  for (int i = p.degree() - 1; i >= 0; --i) r = r * x + p[i];
  return r;
}

long double magnitude_ld(const Poly& p, long double x) {
  long double r = std::abs(static_cast<long double>(p[p.degree()]));
  for (int i = p.degree() - 1; i >= 0; --i) r = r * std::abs(x) + std::abs(p[i]);
  return r;
}

long double slope_ld(const Poly& p, long double x) {
  long double d = 0.0L, f = p[p.degree()];
  for (int i = p.degree() - 1; i >= 0; --i) {
    d = d * x + f;
    f = f * x + p[i];
  }
  return d;
}

// How far rounding the coefficients to double can move a simple root x: eps magnitude / |p'|.
double condition(const Poly& p, double x) {
  return static_cast<double>(2.2e-16L * magnitude_ld(p, x) / std::abs(slope_ld(p, x)));
}

std::string describe(const Poly& p, double lo, double hi) {
  char buf[64];
  std::string s = "p = {";
  for (int i = 0; i <= p.degree(); ++i) {
    std::snprintf(buf, sizeof buf, "%s%.17g", i ? ", " : "", p[i]);
    s += buf;
  }
  std::snprintf(buf, sizeof buf, "} on [%.17g, %.17g]", lo, hi);
  return s + buf;
}

std::size_t count_per_test() {
  if (const char* s = std::getenv("STEADY_POLY_COUNT")) return std::strtoull(s, nullptr, 10);
  return 20000;
}

double log_uniform(std::mt19937_64& rng, double lo_exp, double hi_exp) {
  return std::pow(10.0, std::uniform_real_distribution<double>(lo_exp, hi_exp)(rng));
}

double sign(std::mt19937_64& rng) { return (rng() & 1) ? 1.0 : -1.0; }

// --- Hand cases -----------------------------------------------------------------------------

TEST(RealRoots, HandCases) {
  // x^2 - 1: roots -1, 1.
  EXPECT_EQ(roots_of(Poly::from({-1, 0, 1}), -2, 2), (std::vector<double>{-1, 1}));
  // Only the roots inside the interval, the ends included.
  EXPECT_EQ(roots_of(Poly::from({-1, 0, 1}), -1, 0.5), (std::vector<double>{-1}));
  EXPECT_EQ(roots_of(Poly::from({-1, 0, 1}), 1, 1), (std::vector<double>{1}));
  EXPECT_TRUE(roots_of(Poly::from({-1, 0, 1}), 2, 1).empty());  // lo > hi
  EXPECT_TRUE(roots_of(Poly(3.0), -10, 10).empty());            // constant
  EXPECT_EQ(roots_of(Poly(-3.0, 2.0), 0, 2), (std::vector<double>{1.5}));
  // (x - 1)^2: the double root counts once.
  EXPECT_EQ(roots_of(Poly::from({1, -2, 1}), 0, 2), (std::vector<double>{1}));
  // x^4 - 1 on [0, 1]: the root at the end; x^4 + 1: none.
  EXPECT_EQ(roots_of(Poly::from({-1, 0, 0, 0, 1}), 0, 1), (std::vector<double>{1}));
  EXPECT_TRUE(roots_of(Poly::from({1, 0, 0, 0, 1}), -5, 5).empty());
  // Convex or concave over the interval (decided without Descartes' count): x^4 + x^2 - 3 on
  // [-1, 1] is negative at both ends and convex, so no root; x^4 + x^2 - 0.5, positive at
  // both ends, has two; 1 - x^4 on [0.5, 2] is concave with a sign change: one.
  EXPECT_TRUE(roots_of(Poly::from({-3, 0, 1, 0, 1}), -1, 1).empty());
  const auto r2 = roots_of(Poly::from({-0.5, 0, 1, 0, 1}), -1, 1);
  const double x2 = std::sqrt(0.5 * (std::sqrt(3.0) - 1.0));
  ASSERT_EQ(r2.size(), 2u);
  EXPECT_NEAR(r2[0], -x2, 1e-15);
  EXPECT_NEAR(r2[1], x2, 1e-15);
  EXPECT_EQ(roots_of(Poly::from({1, 0, 0, 0, -1}), 0.5, 2), (std::vector<double>{1}));
  // x^4 - 6 x^2 on [-2, 2]: convex at the ends but not between (p'' < 0 on (-1, 1)), and
  // negative at both ends; the double root 0 inside.
  const auto r0 = roots_of(Poly::from({0, 0, -6, 0, 1}), -2, 2);
  ASSERT_EQ(r0.size(), 1u);
  EXPECT_NEAR(r0[0], 0.0, 1e-7);
  // Zero leading coefficients are trimmed: x^2 - 4 written as a quartic.
  EXPECT_EQ(roots_of(Poly::from({-4, 0, 1, 0, 0}), -3, 3), (std::vector<double>{-2, 2}));
  // (x - 1)^2 (x + 2)(x - 3) = x^4 - 3x^3 - 3x^2 + 11x - 6: -2, 1 (double), 3.
  const auto r = roots_of(Poly::from({-6, 11, -3, -3, 1}), -5, 5);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_NEAR(r[0], -2.0, 1e-14);
  EXPECT_NEAR(r[1], 1.0, 1e-7);  // a double root is only defined to sqrt(eps)
  EXPECT_NEAR(r[2], 3.0, 1e-14);
  // x^3 - x = x (x - 1)(x + 1); x^3: the triple root 0.
  EXPECT_EQ(roots_of(Poly::from({0, -1, 0, 1}), -2, 2), (std::vector<double>{-1, 0, 1}));
  EXPECT_EQ(roots_of(Poly::from({0, 0, 0, 1}), -2, 2), (std::vector<double>{0}));
  // (x - 1)...(x - 8), degree 8: all eight.
  const Poly w = from_factors(1.0, {1, 2, 3, 4, 5, 6, 7, 8});
  ASSERT_EQ(w.degree(), 8);
  const auto r8 = roots_of(w, 0, 9);
  ASSERT_EQ(r8.size(), 8u);
  for (int k = 0; k < 8; ++k) EXPECT_NEAR(r8[k], k + 1.0, 1e-9) << k;
}

// --- Random: known roots --------------------------------------------------------------------

// Well-separated simple roots (at least 1e-3 of the root scale apart), some outside the
// interval, possibly a complex pair; leading coefficients 1e-8 .. 1e8, root scales 1e-4 .. 1e4.
// Every root inside the interval (not within 1e-9 of an end) is found, to 1e-12 of the scale,
// and nothing else.
TEST(RealRoots, RandomKnownRootsAreFound) {
  std::mt19937_64 rng(20240611);
  const std::size_t n = count_per_test();
  std::size_t found_total = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int degree = 2 + static_cast<int>(rng() % 3);
    const double scale = log_uniform(rng, -4, 4);
    const double lead = sign(rng) * log_uniform(rng, -8, 8);
    const bool pair = degree >= 3 && rng() % 3 == 0;  // leaves degree - 2 real roots
    std::vector<double> rs;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while (static_cast<int>(rs.size()) < degree - (pair ? 2 : 0)) {
      const double x = scale * u(rng);
      bool apart = true;
      for (double y : rs) apart = apart && std::abs(x - y) >= 1e-3 * scale;
      if (apart) rs.push_back(x);
    }
    std::vector<std::pair<double, double>> quads;
    if (pair) {  // (x - m)^2 + w^2 with w >= 1e-2 scale
      const double m = scale * u(rng), w = scale * (0.01 + std::abs(u(rng)));
      quads.push_back({-2.0 * m, m * m + w * w});
    }
    const Poly p = from_factors(lead / std::pow(scale, degree), rs, quads);
    ASSERT_EQ(p.degree(), degree);
    double lo = scale * u(rng), hi = scale * u(rng);
    if (lo > hi) std::swap(lo, hi);
    if (rng() % 4 == 0) lo = -scale, hi = scale;  // all of them
    std::vector<double> expected;
    bool near_end = false;
    for (double x : rs) {
      near_end = near_end || std::abs(x - lo) <= 1e-9 * scale || std::abs(x - hi) <= 1e-9 * scale;
      if (x >= lo && x <= hi) expected.push_back(x);
    }
    if (near_end) continue;
    std::sort(expected.begin(), expected.end());
    const auto got = roots_of(p, lo, hi);
    ASSERT_EQ(got.size(), expected.size()) << describe(p, lo, hi);
    for (std::size_t i = 0; i < got.size(); ++i) {
      // The rounded coefficients move a root by up to ~eps magnitude / |p'| (its condition).
      EXPECT_NEAR(got[i], expected[i], 1e-14 * scale + 32 * condition(p, expected[i]))
          << describe(p, lo, hi);
    }
    found_total += got.size();
  }
  EXPECT_GT(found_total, n / 2);  // the test looked at roots, not only at empty intervals
}

// Degrees 5 .. 8 keep working: known simple roots 0.05 apart in [-1, 1].
TEST(RealRoots, RandomHighDegreeKnownRootsAreFound) {
  std::mt19937_64 rng(77);
  const std::size_t n = count_per_test() / 10;
  for (std::size_t k = 0; k < n; ++k) {
    const int degree = 5 + static_cast<int>(rng() % 4);
    std::vector<double> rs;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while (static_cast<int>(rs.size()) < degree) {
      const double x = u(rng);
      bool apart = true;
      for (double y : rs) apart = apart && std::abs(x - y) >= 0.05;
      if (apart) rs.push_back(x);
    }
    std::sort(rs.begin(), rs.end());
    const Poly p = from_factors(sign(rng) * log_uniform(rng, -3, 3), rs);
    const auto got = roots_of(p, -1.0, 1.0);
    ASSERT_EQ(got.size(), rs.size()) << describe(p, -1, 1);
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_NEAR(got[i], rs[i], 1e-9);
  }
}

// Exact double roots: a (x - r)^2 q(x) with q's roots apart from r, every number a power of
// two times a small integer so that the coefficients and p(r) are exact in double. r is found
// once (to the sqrt(eps) a double root is defined to: the critical point) and so is each of
// q's roots.
TEST(RealRoots, RandomDoubleRootsCountOnce) {
  std::mt19937_64 rng(4242);
  const std::size_t n = count_per_test();
  auto dyadic = [&](double scale) {  // k / 256 scale, |k| < 256
    return scale * std::ldexp(static_cast<double>(static_cast<int>(rng() % 511) - 255), -8);
  };
  std::size_t double_roots = 0, noise_splits = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const int degree = 2 + static_cast<int>(rng() % 3);
    const double scale = std::ldexp(1.0, static_cast<int>(rng() % 21) - 10);
    const double r = dyadic(scale);
    std::vector<double> rs = {r, r};
    while (static_cast<int>(rs.size()) < degree) {
      const double x = dyadic(scale);
      if (std::abs(x - r) >= 0.05 * scale &&
          (rs.size() < 3 || std::abs(x - rs[2]) >= 0.05 * scale)) {
        rs.push_back(x);
      }
    }
    const double lead = sign(rng) * std::ldexp(1.0, static_cast<int>(rng() % 41) - 20);
    const Poly p = from_factors(lead, rs);
    ASSERT_EQ(p(r), 0.0) << describe(p, -scale, scale);  // exact
    const double lo = -1.5 * scale, hi = 1.5 * scale;
    std::vector<double> expected(rs.begin() + 1, rs.end());
    std::sort(expected.begin(), expected.end());
    auto got = roots_of(p, lo, hi);
    // p at the computed critical point is rounding noise (+-1e-16 of the magnitude): when
    // its sign is opposite to p's around it, the pieces either side find up to two more
    // roots beside it (as the reference does too). Those lie within ~sqrt(eps) of r.
    const auto near_r = [&](double x) { return std::abs(x - r) <= 1e-6 * scale; };
    const auto at_r = std::count_if(got.begin(), got.end(), near_r);
    ASSERT_TRUE(at_r >= 1 && at_r <= 3) << describe(p, lo, hi);
    noise_splits += at_r > 1;
    if (at_r > 1) {
      const auto first = std::find_if(got.begin(), got.end(), near_r);
      got.erase(first, first + (at_r - 1));
    }
    ASSERT_EQ(got.size(), expected.size()) << describe(p, lo, hi);
    for (std::size_t i = 0; i < got.size(); ++i) {
      const double tol =
          expected[i] == r ? 1e-6 * scale : 1e-14 * scale + 32 * condition(p, expected[i]);
      EXPECT_NEAR(got[i], expected[i], tol) << describe(p, lo, hi);
      double_roots += expected[i] == r;
    }
  }
  EXPECT_EQ(double_roots, n);
  EXPECT_LT(noise_splits, n / 10);
}

// --- Random: against the reference ----------------------------------------------------------

// One random polynomial of degree 2 .. 4 of a random kind, and an interval for it.
struct Case {
  Poly p;
  double lo, hi;
};

Case random_case(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int degree = 2 + static_cast<int>(rng() % 3);
  const double scale = log_uniform(rng, -4, 4);
  const double lead = sign(rng) * log_uniform(rng, -8, 8) / std::pow(scale, degree);
  std::vector<double> rs;
  std::vector<std::pair<double, double>> quads;
  Poly p;
  switch (rng() % 6) {
    case 0: {  // coefficients of random signs and magnitudes 1e-8 .. 1e8
      double c[5] = {};
      for (int i = 0; i <= degree; ++i) {
        c[i] = rng() % 8 == 0 ? 0.0 : sign(rng) * log_uniform(rng, -8, 8);
      }
      if (c[degree] == 0.0) c[degree] = 1.0;
      p = Poly::from({c[0], c[1], c[2], c[3], c[4]});
      break;
    }
    case 1:  // simple roots anywhere
      for (int i = 0; i < degree; ++i) rs.push_back(scale * u(rng));
      break;
    case 2: {  // a cluster 1e-6 or 1e-9 (relative) apart, the rest anywhere
      const double x = scale * u(rng);
      const double gap = (rng() & 1 ? 1e-6 : 1e-9) * std::max(std::abs(x), scale * 1e-3);
      rs = {x, x + gap};
      if (degree >= 3 && rng() % 2) rs.push_back(x - gap);
      while (static_cast<int>(rs.size()) < degree) rs.push_back(scale * u(rng));
      break;
    }
    case 3: {  // an exact double (or triple) root
      const double x = scale * std::ldexp(std::round(std::ldexp(u(rng), 10)), -10);
      rs = {x, x};
      if (degree >= 3 && rng() % 3 == 0) rs.push_back(x);
      while (static_cast<int>(rs.size()) < degree) rs.push_back(scale * u(rng));
      break;
    }
    case 4: {  // a complex pair, maybe nearly a double root
      const double m = scale * u(rng), w = scale * log_uniform(rng, -9, 0);
      quads.push_back({-2.0 * m, m * m + w * w});
      while (static_cast<int>(rs.size()) + 2 < degree) rs.push_back(scale * u(rng));
      break;
    }
    default: {  // a degenerate leading coefficient: tiny against the rest
      double c[5] = {};
      for (int i = 0; i < degree; ++i) c[i] = sign(rng) * log_uniform(rng, -2, 2);
      c[degree] = sign(rng) * log_uniform(rng, -16, -9);
      p = Poly::from({c[0], c[1], c[2], c[3], c[4]});
      break;
    }
  }
  if (p.degree() == 0) p = from_factors(lead, rs, quads);
  const double span = p.degree() > 0 && !rs.empty() ? scale : std::max(scale, 1.0);
  double lo = span * 1.2 * u(rng), hi = span * 1.2 * u(rng);
  if (lo > hi) std::swap(lo, hi);
  if (!rs.empty() && rng() % 4 == 0) lo = rs[rng() % rs.size()];  // a root at an end
  if (!rs.empty() && rng() % 4 == 0) hi = rs[rng() % rs.size()];
  if (rng() % 8 == 0) lo = 0.0;
  return {p, lo, hi};
}

// Removes the ill-conditioned roots: those that rounding the coefficients could move by more
// than 1e-10 (relative), as near a double root. There the sign of p is rounding noise, and
// how many roots the pieces beside the critical point find depends on its last bits.
int drop_ill_conditioned(const Poly& p, std::vector<double>& roots) {
  const auto before = roots.size();
  std::erase_if(
      roots, [&](double y) { return !(condition(p, y) <= 1e-10 * std::max(std::abs(y), 1e-300)); });
  return static_cast<int>(before - roots.size());
}

// Each root of one list near one of the other: within the merging distance (1e-14, absolute
// below 1) and ten times the reference's absolute step tolerance (1e-15 of the interval's scale).
// The two lists then differ only in how a tight cluster near 0 was resolved and merged: the
// reference can keep two roots of such a cluster apart by its inaccuracy there.
bool same_up_to_merging(const std::vector<double>& a, const std::vector<double>& b, double lo,
                        double hi) {
  const double slack = 1e-14 * std::max(std::abs(lo), std::abs(hi));
  auto covered = [&](const std::vector<double>& x, const std::vector<double>& y) {
    return std::all_of(x.begin(), x.end(), [&](double u) {
      return std::any_of(y.begin(), y.end(), [&](double v) {
        return std::abs(u - v) <= 2e-14 * std::max(1.0, std::abs(u)) + slack;
      });
    });
  };
  return covered(a, b) && covered(b, a);
}

// Same roots as the reference, each at least as accurate: its residual, in long double on the
// same coefficients, is at most twice the reference's plus a floor: 8e-16 of the magnitude
// (the rounding of evaluating p in double) and the residual of moving the root by 1e-15 of
// itself (the bracketed iteration's step tolerance). The counts are equal, or else they differ in
// ill-conditioned roots only (near a double root) and both find at least one root.
TEST(RealRoots, RandomMatchesReference) {
  std::mt19937_64 rng(31337);
  const std::size_t n = count_per_test() * 5;
  std::size_t roots_total = 0, noisy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const Case c = random_case(rng);
    auto got = roots_of(c.p, c.lo, c.hi);
    auto ref = reference_roots_of(c.p, c.lo, c.hi);
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_GE(got[i], c.lo);
      EXPECT_LE(got[i], c.hi);
      if (i > 0) {
        EXPECT_LT(got[i - 1], got[i]);
      }
    }
    if (got.size() != ref.size()) {
      ++noisy;
      if (same_up_to_merging(got, ref, c.lo, c.hi)) continue;
      const int dropped = drop_ill_conditioned(c.p, got) + drop_ill_conditioned(c.p, ref);
      ASSERT_GT(dropped, 0) << "case " << k << ": " << describe(c.p, c.lo, c.hi);
    }
    ASSERT_EQ(got.size(), ref.size()) << "case " << k << ": " << describe(c.p, c.lo, c.hi);
    for (std::size_t i = 0; i < got.size(); ++i) {
      const long double r_got = std::abs(value_ld(c.p, got[i]));
      const long double r_ref = std::abs(value_ld(c.p, ref[i]));
      const long double floor =
          8e-16L * magnitude_ld(c.p, got[i]) + 1e-15L * std::abs(got[i] * slope_ld(c.p, got[i]));
      EXPECT_LE(r_got, 2.0L * r_ref + floor)
          << "case " << k << ", root " << i << ": " << got[i] << " vs " << ref[i] << "; "
          << describe(c.p, c.lo, c.hi);
    }
    roots_total += got.size();
  }
  EXPECT_GT(roots_total, n / 2);
  EXPECT_LT(noisy, n / 100);  // the noise zones are rare
}

// Deflation by x (the none family's pole at m = 0, position_step1.cpp): the coefficients shift
// exactly, and the deflated polynomial keeps the other roots.
TEST(Poly, DeflatedShiftsTheCoefficients) {
  // x (x - 1) (x - 2) (x + 3) = x^4 - 7 x^2 + 6 x.
  const Poly p = Poly::from({0.0, 6.0, -7.0, 0.0, 1.0});
  const Poly d = p.deflated();
  ASSERT_EQ(d.degree(), 3);
  EXPECT_EQ(d[0], 6.0);
  EXPECT_EQ(d[1], -7.0);
  EXPECT_EQ(d[2], 0.0);
  EXPECT_EQ(d[3], 1.0);
  double roots[Poly::kMaxDegree];
  ASSERT_EQ(real_roots(d, -10.0, 10.0, roots), 3);
  EXPECT_NEAR(roots[0], -3.0, 1e-14);
  EXPECT_NEAR(roots[1], 1.0, 1e-14);
  EXPECT_NEAR(roots[2], 2.0, 1e-14);
  for (int k = 0; k < 20; ++k) {
    const double x = -2.0 + 0.25 * k;
    EXPECT_NEAR(d(x) * x, p(x), 1e-12 * std::max(1.0, std::abs(p(x))));
  }
}

}  // namespace
}  // namespace steady::otg::detail
