#pragma once
// Helpers shared by the OTG tests: building problems, one calculation through the public
// calculate() API, and the feasibility probe.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <span>
#include <vector>

#include "checker.hpp"
#include "steady/otg/calculator.hpp"
#include "steady/otg/feasible_durations.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"

namespace steady::otg::testing {

/// A position-interface DOF with symmetric limits.
inline DofProblem make_dof(State current, State target, double v_max, double a_max, double j_max) {
  DofProblem d;
  d.current = current;
  d.target = target;
  d.limits = {v_max, -v_max, a_max, -a_max, j_max};
  return d;
}

/// A velocity-interface DOF with symmetric limits (v_max unused: set large).
inline DofProblem make_velocity_dof(double v0, double a0, double vf, double af, double a_max,
                                    double j_max) {
  DofProblem d = make_dof({0.0, v0, a0}, {0.0, vf, af}, 1e9, a_max, j_max);
  d.interface = Interface::Velocity;
  return d;
}

/// One calculation and everything it wrote.
struct Plan {
  Result result{Result::ErrorNumerical};
  CalculationSummary summary;
  std::vector<Profile> profiles;
  std::vector<double> minimum;
  std::vector<CalculationScratch> feasible;
  ErrorInfo error;

  double duration() const { return summary.duration; }
  State at(std::size_t k, double t) const { return profiles[k].at(t); }
};

inline Plan plan(std::span<const DofProblem> problems,
                 Synchronization sync = Synchronization::Time) {
  Plan p;
  p.profiles.resize(problems.size());
  p.minimum.assign(problems.size(), 0.0);
  p.feasible.resize(problems.size());
  p.result = calculate(problems, sync, p.profiles, p.minimum, p.feasible, p.summary, p.error);
  // The minima the synchronization did not need are left NaN (calculator.hpp).
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (std::isnan(p.minimum[k])) p.minimum[k] = minimum_duration(problems[k]);
  }
  return p;
}

/// Writes DOF k of an input from a problem (the input must have min_velocity and
/// min_acceleration set).
template <std::size_t N>
void set_dof(InputParameters<N>& in, std::size_t k, const DofProblem& d) {
  in.current_position[k] = d.current.p;
  in.current_velocity[k] = d.current.v;
  in.current_acceleration[k] = d.current.a;
  in.target_position[k] = d.target.p;
  in.target_velocity[k] = d.target.v;
  in.target_acceleration[k] = d.target.a;
  in.max_velocity[k] = d.limits.v_max;
  (*in.min_velocity)[k] = d.limits.v_min;
  in.max_acceleration[k] = d.limits.a_max;
  (*in.min_acceleration)[k] = d.limits.a_min;
  in.max_jerk[k] = d.limits.j_max;
  in.enabled[k] = d.enabled;
  in.interface[k] = d.interface;
}

inline Plan plan(const DofProblem& d, Synchronization sync = Synchronization::Time) {
  return plan(std::span<const DofProblem>(&d, 1), sync);
}

/// Runs the independent checker over a plan.
inline Report check_plan(std::span<const DofProblem> problems, Synchronization sync, const Plan& p,
                         const CheckOptions& options = {}) {
  std::vector<const Profile*> profiles;
  for (const Profile& q : p.profiles) profiles.push_back(&q);
  return check_profiles(problems, sync, p.duration(), profiles, p.minimum, options);
}

inline Report check_plan(const DofProblem& d, const Plan& p, const CheckOptions& options = {}) {
  return check_plan(std::span<const DofProblem>(&d, 1), Synchronization::Time, p, options);
}

/// A rest-to-rest DOF whose minimum duration is exactly T and that can reach every longer
/// duration: the four-segment profile +J, -J, -J, +J of tau = T / 4 each covers 2 J tau^3
/// (each half: J tau^3 / 6 + 5 J tau^3 / 6), with peak a = J tau and peak v = J tau^2 below
/// the limits. J = 1 for tau >= 1, else 1 / tau^3, so that the distance stays >= 2 (a
/// motion far above the final-state tolerance, which is absolute below 1).
inline DofProblem dof_with_minimum(double T) {
  const double tau = T / 4.0;
  const double J = tau >= 1.0 ? 1.0 : 1.0 / (tau * tau * tau);
  return make_dof({0.0, 0.0, 0.0}, {2.0 * J * tau * tau * tau, 0.0, 0.0}, 2.0 * J * tau * tau,
                  2.0 * J * tau, J);
}

/// The feasibility probe: the time-synchronized duration of d together with a DOF whose
/// minimum is T. It equals T exactly when d can reach T (and is larger otherwise).
inline double probe(const DofProblem& d, double T, Report* report = nullptr) {
  const DofProblem pair[] = {d, dof_with_minimum(T)};
  const Plan p = plan(pair, Synchronization::Time);
  if (is_error(p.result)) return NAN;
  if (report != nullptr) *report = check_plan(pair, Synchronization::Time, p);
  return p.duration();
}

}  // namespace steady::otg::testing

namespace steady::otg::testing {

/// Relative closeness, floored at 1: |a - b| <= tol * max(1, |b|).
inline ::testing::AssertionResult near_rel(double got, double want, double tol) {
  if (std::abs(got - want) <= tol * std::max(1.0, std::abs(want))) {
    return ::testing::AssertionSuccess();
  }
  // 17 significant digits: a failure by rounding must show where the two values differ.
  return ::testing::AssertionFailure()
         << std::setprecision(17) << "got " << got << ", want " << want << " (difference "
         << got - want << ", tolerance " << tol * std::max(1.0, std::abs(want)) << ")";
}

/// The state of DOF k of a plan at time t against (p, v, a).
inline ::testing::AssertionResult state_is(const Plan& plan, std::size_t k, double t, double p,
                                           double v, double a, double tol = 1e-9) {
  const State s = plan.at(k, t);
  if (near_rel(s.p, p, tol) && near_rel(s.v, v, tol) && near_rel(s.a, a, tol)) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << std::setprecision(17) << "at t = " << t << ": (" << s.p << ", " << s.v << ", " << s.a
         << "), want (" << p << ", " << v << ", " << a << ")";
}

}  // namespace steady::otg::testing
