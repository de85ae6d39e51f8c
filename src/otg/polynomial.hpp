#pragma once
// Small dense polynomials with fixed capacity and all real roots on an interval.
// Used by the position solver: every profile family with no cruise reduces to one
// polynomial equation in one parameter (see position_step1.cpp).

#include <array>
#include <cstddef>
#include <initializer_list>

namespace steady::otg::detail {

class Poly {
 public:
  static constexpr int kMaxDegree = 8;

  Poly() = default;
  /// The constant c.
  explicit Poly(double c) noexcept { c_[0] = c; }
  /// c0 + c1 x.
  Poly(double c0, double c1) noexcept : degree_(1) {
    c_[0] = c0;
    c_[1] = c1;
  }

  /// From coefficients in ascending powers.
  static Poly from(std::initializer_list<double> coefficients) noexcept {
    Poly p;
    int i = 0;
    for (double c : coefficients) p.c_[i++] = c;
    p.degree_ = i - 1;
    p.trim();
    return p;
  }

  int degree() const noexcept { return degree_; }
  double operator[](int i) const noexcept { return c_[i]; }
  /// The coefficients c0 .. c_degree in ascending powers.
  const double* coefficients() const noexcept { return c_.data(); }

  double operator()(double x) const noexcept;
  Poly derivative() const noexcept;
  /// p(x) / x for p(0) == 0 (exact: the coefficients shift down by one).
  Poly deflated() const noexcept {
    Poly d;
    d.degree_ = degree_ > 0 ? degree_ - 1 : 0;
    for (int i = 0; i < degree_; ++i) d.c_[i] = c_[i + 1];
    return d;
  }
  /// Sum of |c_i x^i|: the scale against which a value near zero is judged.
  double magnitude(double x) const noexcept;

  friend Poly operator+(const Poly& a, const Poly& b) noexcept;
  friend Poly operator-(const Poly& a, const Poly& b) noexcept;
  friend Poly operator*(const Poly& a, const Poly& b) noexcept;
  friend Poly operator*(double s, const Poly& a) noexcept;

 private:
  void trim() noexcept {
    while (degree_ > 0 && c_[degree_] == 0.0) --degree_;
  }
  std::array<double, kMaxDegree + 1> c_{};
  int degree_{0};
};

/// All real roots of p in [lo, hi], ascending, at most Poly::kMaxDegree of them, written to
/// roots. Double roots (a local extremum that touches zero within rounding: |p(x)| <= 1e-12
/// p.magnitude(x) at a critical point) count once; roots within 1e-14 (relative) count once.
int real_roots(const Poly& p, double lo, double hi, double* roots) noexcept;

}  // namespace steady::otg::detail
