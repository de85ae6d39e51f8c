// The calculator's direct paths (calculator.cpp: calculate() for velocity DOFs without the
// general pipeline's bookkeeping) against the general path (detail::calculate_unlimited, which
// never takes them): the same result, error, durations and profiles, bit for bit, on seeded
// random problems of every kind the direct paths accept or hand back (brakes from outside the
// limits, DOFs at their targets, asymmetric and extreme limits, every synchronization, invalid
// input).

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "position_limits.hpp"
#include "steady/otg/calculator.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/synchronization.hpp"

namespace steady::otg {
namespace {

struct Outcome {
  Result result{Result::Working};
  CalculationSummary summary;
  std::vector<Profile> profiles;
  std::vector<double> minimum;
  ErrorInfo error;
};

Outcome run(std::span<const DofProblem> problems, const SynchronizationOptions& options,
            bool general) {
  Outcome o;
  o.profiles.resize(problems.size());
  o.minimum.assign(problems.size(), -1.0);
  std::vector<CalculationScratch> scratch(problems.size());
  o.result = general
                 ? detail::calculate_unlimited(problems, options, o.profiles, o.minimum, scratch,
                                               o.summary, o.error)
                 : calculate(problems, options, o.profiles, o.minimum, scratch, o.summary, o.error);
  return o;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Empty when a and b are the same bit for bit (profiles only when both succeeded).
std::string difference(const Outcome& a, const Outcome& b) {
  if (a.result != b.result) return "result";
  if (is_error(a.result)) {
    if (a.error.dof != b.error.dof || bits(a.error.value) != bits(b.error.value) ||
        std::strcmp(a.error.message, b.error.message) != 0) {
      return std::string("error: ") + a.error.message + " | " + b.error.message;
    }
    return "";
  }
  if (bits(a.summary.duration) != bits(b.summary.duration)) return "duration";
  if (a.summary.limiting_dof != b.summary.limiting_dof) return "limiting DOF";
  for (std::size_t k = 0; k < a.profiles.size(); ++k) {
    if (bits(a.minimum[k]) != bits(b.minimum[k])) return "minimum of DOF " + std::to_string(k);
    const Profile& p = a.profiles[k];
    const Profile& q = b.profiles[k];
    if (p.size() != q.size() || p.brake_size() != q.brake_size() ||
        p.has_steps() != q.has_steps() || bits(p.start().p) != bits(q.start().p) ||
        bits(p.start().v) != bits(q.start().v) || bits(p.start().a) != bits(q.start().a)) {
      return "profile of DOF " + std::to_string(k);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (bits(p[i].duration) != bits(q[i].duration) || bits(p[i].jerk) != bits(q[i].jerk)) {
        return "segment " + std::to_string(i) + " of DOF " + std::to_string(k);
      }
    }
  }
  return "";
}

// A random velocity DOF: mostly inside its limits, sometimes outside (a brake), at its
// target, with asymmetric, tiny, huge or zero limits, or invalid.
DofProblem random_velocity_dof(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.05, 3.0), unit(0.0, 1.0);
  DofProblem d;
  d.interface = Interface::Velocity;
  const double a_max = pos(rng) * (unit(rng) < 0.05 ? 1e-4 : unit(rng) < 0.05 ? 1e4 : 1.0);
  const double a_min = unit(rng) < 0.3 ? -pos(rng) * a_max : -a_max;
  const double j_max = pos(rng) * (unit(rng) < 0.05 ? 1e-3 : unit(rng) < 0.05 ? 1e5 : 1.0);
  d.limits = {pos(rng), -pos(rng), a_max, a_min, j_max};
  d.current = {3.0 * u(rng), 2.0 * u(rng), 1.5 * (u(rng) > 0.0 ? a_max : -a_min) * u(rng)};
  d.target = {0.0, 2.0 * u(rng), 0.0};
  const double kind = unit(rng);
  if (kind < 0.3) {
    d.target.a = (u(rng) > 0.0 ? a_max : a_min) * unit(rng);
  } else if (kind < 0.35) {
    d.target.v = d.current.v;  // at the target, or a rounding off it
    d.target.a = d.current.a = 0.5 * a_max * u(rng);
    if (unit(rng) < 0.5) d.target.v += 1e-13 * u(rng);
  } else if (kind < 0.37) {
    d.limits.j_max = HUGE_VAL;  // no jerk limit: lower_order.hpp
  } else if (kind < 0.39) {
    d.limits.a_max = 0.0;  // a zero limit
  } else if (kind < 0.41) {
    d.current.v = std::nan("");  // invalid
  } else if (kind < 0.43) {
    d.target.a = 3.0 * a_max;  // the target outside the limits
  } else if (kind < 0.45) {
    d.limits.j_max = 1e-9;  // a motion beyond kMaxDuration
    d.target.v = 1e6;
  } else if (kind < 0.5) {
    // A start at an acceleration bound (a saturated takeover), the target there too or not:
    // the minimum may be the start's own hold (own_arc), which the general path takes in SI.
    d.current.a = u(rng) > 0.0 ? a_max : a_min;
    if (unit(rng) < 0.5) d.target.a = d.current.a;
  }
  return d;
}

Synchronization random_synchronization(std::mt19937_64& rng) {
  const Synchronization all[] = {Synchronization::Time, Synchronization::Time,
                                 Synchronization::Phase, Synchronization::TimeIfNecessary,
                                 Synchronization::None};
  return all[std::uniform_int_distribution<int>(0, 4)(rng)];
}

TEST(DirectPaths, OneVelocityDofIsTheGeneralPathBitForBit) {
  std::mt19937_64 rng(1507);
  int direct_ok = 0;
  for (int i = 0; i < 20000; ++i) {
    const DofProblem d = random_velocity_dof(rng);
    SynchronizationOptions options;
    options.synchronization = random_synchronization(rng);
    const std::span<const DofProblem> one(&d, 1);
    const Outcome direct = run(one, options, false);
    const Outcome general = run(one, options, true);
    const std::string diff = difference(direct, general);
    ASSERT_EQ(diff, "") << "problem " << i;
    direct_ok += direct.result == Result::Working ? 1 : 0;
  }
  // Most of them are planned (the comparison above is not only of errors).
  EXPECT_GT(direct_ok, 15000);
}

TEST(DirectPaths, OnePositionDofIsTheGeneralPathBitForBit) {
  std::mt19937_64 rng(1509);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int direct_ok = 0;
  for (int i = 0; i < 5000; ++i) {
    DofProblem d = random_velocity_dof(rng);
    d.interface = Interface::Position;
    d.target.p = 3.0 * u(rng);
    d.target.v = d.limits.v_max * 0.8 * std::max(u(rng), 0.0);
    SynchronizationOptions options;
    options.synchronization = random_synchronization(rng);
    const std::span<const DofProblem> one(&d, 1);
    const Outcome direct = run(one, options, false);
    const Outcome general = run(one, options, true);
    ASSERT_EQ(difference(direct, general), "") << "problem " << i;
    direct_ok += direct.result == Result::Working ? 1 : 0;
  }
  EXPECT_GT(direct_ok, 3000);
}

TEST(DirectPaths, SeveralVelocityDofsAreTheGeneralPathBitForBit) {
  std::mt19937_64 rng(1715);
  int direct_ok = 0;
  for (int i = 0; i < 6000; ++i) {
    const int n = std::uniform_int_distribution<int>(2, 7)(rng);
    std::vector<DofProblem> dofs;
    // Mostly valid DOFs (one invalid DOF makes the whole problem an error).
    for (int k = 0; k < n; ++k) {
      DofProblem d = random_velocity_dof(rng);
      for (int tries = 0; tries < 3 && is_error([&] {
                            ErrorInfo e;
                            return validate(d, 0, e);
                          }());
           ++tries) {
        d = random_velocity_dof(rng);
      }
      if (std::uniform_real_distribution<double>(0.0, 1.0)(rng) < 0.02) d.enabled = false;
      dofs.push_back(d);
    }
    SynchronizationOptions options;
    options.synchronization = random_synchronization(rng);
    const Outcome direct = run(dofs, options, false);
    const Outcome general = run(dofs, options, true);
    const std::string diff = difference(direct, general);
    ASSERT_EQ(diff, "") << "problem " << i;
    direct_ok += direct.result == Result::Working ? 1 : 0;
  }
  EXPECT_GT(direct_ok, 3000);
}

// A DOF asked to arrive a little after the end of one of its feasible intervals (arrive_early,
// calculator.cpp) is the general path's: DOF 1 has a blocked interval (a0 and af on the same
// side), DOF 0 a minimum just past the end of DOF 1's first interval, within the
// synchronization's tolerance.
TEST(DirectPaths, ADofArrivingEarlyIsTheGeneralPathBitForBit) {
  std::mt19937_64 rng(1733);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  int early = 0;
  for (int i = 0; i < 4000 && early < 40; ++i) {
    DofProblem blocked;
    blocked.interface = Interface::Velocity;
    blocked.limits = {1.0, -1.0, 1.0, -1.0, 1.0};
    blocked.current = {0.0, u(rng) - 0.5, u(rng)};
    blocked.target = {0.0, u(rng) - 0.5, u(rng)};
    FeasibleDurations set;
    ErrorInfo error;
    if (is_error(feasible_durations(blocked, set, error)) || set.size() < 2) continue;
    // DOF 0 from rest to dv: T = 2 sqrt(dv) with unit limits (a triangle below a_max = 2).
    const double end = set[0].hi;
    const double T0 = end * (1.0 + 1e-9 * u(rng));
    DofProblem other;
    other.interface = Interface::Velocity;
    other.limits = {1.0, -1.0, 2.0, -2.0, 1.0};
    other.current = {0.0, 0.0, 0.0};
    other.target = {0.0, 0.25 * T0 * T0, 0.0};
    const std::vector<DofProblem> dofs{other, blocked};
    SynchronizationOptions options;
    const Outcome direct = run(dofs, options, false);
    const Outcome general = run(dofs, options, true);
    ASSERT_EQ(difference(direct, general), "") << "case " << i;
    if (!is_error(general.result) && general.summary.duration > end &&
        !set.contains(general.summary.duration, 0.0)) {
      ++early;
    }
  }
  EXPECT_GE(early, 10);  // the case above was met
}

}  // namespace
}  // namespace steady::otg
