#include "velocity_solver.hpp"

#include <algorithm>
#include <cmath>

#include "one_dof.hpp"

namespace steady::otg::detail {

namespace {

// The mirror image: negate velocities and accelerations, swap the acceleration bounds.
VelocityCase mirrored(const VelocityCase& c) noexcept {
  return {-c.v0, -c.a0, -c.vf, -c.af, -c.a_lo, -c.a_hi, c.j, c.v_floor};
}

double tol_for(const VelocityCase& c, double T) noexcept {
  return 1e-12 * std::max({c.v_floor, std::abs(c.v0), std::abs(c.vf), T});
}

// +j to a_p, plateau at a_p, -j to af, lasting T.
bool upper_extremal(const VelocityCase& c, double T, Segments& out) noexcept {
  out.n = 0;
  const double tol_t = 1e-12 * std::max(1.0, T);
  double ap = 0.5 * (c.j * T + c.a0 + c.af);
  double plateau = 0.0;
  if (ap > c.a_hi) {
    ap = c.a_hi;
    plateau = T - (2.0 * c.a_hi - c.a0 - c.af) / c.j;
  }
  const double t1 = (ap - c.a0) / c.j;
  const double t3 = (ap - c.af) / c.j;
  if (t1 < -tol_t || t3 < -tol_t || plateau < -tol_t) return false;
  out.add(std::max(t1, 0.0), c.j);
  out.add(std::max(plateau, 0.0), 0.0);
  out.add(std::max(t3, 0.0), -c.j);
  return true;
}

double final_velocity(const VelocityCase& c, const Segments& s) noexcept {
  State x{0.0, c.v0, c.a0};
  for (int i = 0; i < s.n; ++i) x = integrate(x, s.s[i].jerk, s.s[i].duration);
  return x.v;
}

// Durations where the upper extremal ends at vf.
int upper_roots(const VelocityCase& c, double* roots) noexcept {
  int n = 0;
  const double tol_a = 1e-12;
  // Without plateau: 2 a_p^2 = a0^2 + af^2 + 2 j (vf - v0).
  const double x = 0.5 * (c.a0 * c.a0 + c.af * c.af) + c.j * (c.vf - c.v0);
  // A touching start (the velocity reaches vf exactly as the acceleration reaches zero)
  // gives x = 0 up to the rounding of its terms.
  const double x_tol =
      1e-13 * (c.a0 * c.a0 + c.af * c.af + c.j * (std::abs(c.vf) + std::abs(c.v0)));
  if (x >= -x_tol) {
    const double r = std::sqrt(std::max(x, 0.0));
    for (double ap : {r, -r}) {
      if (ap >= std::max(c.a0, c.af) - tol_a && ap <= c.a_hi + tol_a) {
        // Never shorter than the plain ramp from a0 to af (rounding in ap can make it so).
        roots[n++] = std::max(std::abs(c.af - c.a0) / c.j, (2.0 * ap - c.a0 - c.af) / c.j);
      }
    }
  }
  // With a plateau at a_hi.
  if (c.a_hi > 0.0) {
    const double dv_ramps =
        (2.0 * c.a_hi * c.a_hi - c.a0 * c.a0 - c.af * c.af) / (2.0 * c.j);
    const double plateau = (c.vf - c.v0 - dv_ramps) / c.a_hi;
    if (plateau >= 0.0) roots[n++] = (2.0 * c.a_hi - c.a0 - c.af) / c.j + plateau;
  }
  return n;
}

}  // namespace

bool velocity_extremal(const VelocityCase& c, double T, bool upper, Segments& out) noexcept {
  if (upper) return upper_extremal(c, T, out);
  if (!upper_extremal(mirrored(c), T, out)) return false;
  for (int i = 0; i < out.n; ++i) out.s[i].jerk = -out.s[i].jerk;
  return true;
}

bool velocity_feasible(const VelocityCase& c, FeasibleDurations& out) noexcept {
  double cand[8];
  int n = upper_roots(c, cand);
  n += upper_roots(mirrored(c), cand + n);
  if (std::abs(c.v0 - c.vf) <= tol_for(c, 0.0) && std::abs(c.a0 - c.af) <= 1e-12) {
    cand[n++] = 0.0;
  }
  auto feasible_at = [&c](double T) {
    const double tol = tol_for(c, T);
    Segments u, l;
    if (!velocity_extremal(c, T, true, u) || !velocity_extremal(c, T, false, l)) return false;
    const double vu = final_velocity(c, u), vl = final_velocity(c, l);
    return vl - tol <= c.vf && c.vf <= vu + tol;
  };
  return build_feasible_set(cand, n, feasible_at, out);
}

int velocity_profile(const VelocityCase& c, double T, Segment* out) noexcept {
  if (T <= 0.0) return 0;  // already at the target (0 is in the feasible set)
  Segments u, l;
  if (!velocity_extremal(c, T, true, u) || !velocity_extremal(c, T, false, l)) return -1;
  const double lambda = blend_weight(final_velocity(c, l), final_velocity(c, u), c.vf);
  return blend(u, l, lambda, out);
}

}  // namespace steady::otg::detail

namespace steady::otg::detail {

bool velocity_fastest(const VelocityCase& c, Segments& out) noexcept {
  out.n = 0;
  if (c.v0 == c.vf && c.a0 == c.af) return true;
  double up[4], down[4];
  const int nu = upper_roots(c, up);
  const int nd = upper_roots(mirrored(c), down);
  double best = HUGE_VAL;
  bool best_upper = true;
  for (int i = 0; i < nu; ++i) {
    if (up[i] < best) best = up[i], best_upper = true;
  }
  for (int i = 0; i < nd; ++i) {
    if (down[i] < best) best = down[i], best_upper = false;
  }
  if (best == HUGE_VAL) return false;
  return velocity_extremal(c, best, best_upper, out);
}

}  // namespace steady::otg::detail
