#include "steady/control/reachable.hpp"

#include <algorithm>

namespace steady::control {

OneCycleReach reachable_in_one_cycle(const otg::State& s, double a1, double j_max,
                                     double dt) noexcept {
  const double J = j_max;
  const double T = dt;
  OneCycleReach r;
  r.a = {s.a - J * T, s.a + J * T};
  a1 = std::clamp(a1, r.a.lo, r.a.hi);
  // Switching instants of the two extreme motions, in [0, T] once a1 is clamped.
  const double t_u = std::clamp((a1 - s.a + J * T) / (2.0 * J), 0.0, T);
  const double t_l = std::clamp((s.a - a1 + J * T) / (2.0 * J), 0.0, T);
  const otg::State upper = otg::integrate(otg::integrate(s, J, t_u), -J, T - t_u);
  const otg::State lower = otg::integrate(otg::integrate(s, -J, t_l), J, T - t_l);
  r.v = {lower.v, upper.v};
  r.p = {lower.p, upper.p};
  r.reference = otg::integrate(s, (a1 - s.a) / T, T);
  return r;
}

}  // namespace steady::control
