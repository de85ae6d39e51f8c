// Validation of the input (problem.cpp): every kind of bad input gets its own Result code
// and a message that names the DOF and the value; the generator keeps its last valid output
// after an error.

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "steady/otg/generator.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

const double kNan = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

/// A valid 3-DOF problem: 0 -> 10 (T = 8) on every DOF.
std::vector<DofProblem> valid() {
  return std::vector<DofProblem>(3, make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

/// True when m contains "dof" then optional blanks or '#', then the number k, not followed
/// by another digit ("DOF 2", "dof #2", "dof2").
bool mentions_dof(const std::string& m, int k) {
  const std::string number = std::to_string(k);
  for (std::size_t at = m.find("dof"); at != std::string::npos; at = m.find("dof", at + 1)) {
    std::size_t i = at + 3;
    while (i < m.size() && (m[i] == ' ' || m[i] == '#')) ++i;
    if (m.compare(i, number.size(), number) == 0 &&
        (i + number.size() == m.size() ||
         !std::isdigit(static_cast<unsigned char>(m[i + number.size()])))) {
      return true;
    }
  }
  return false;
}

/// The message names DOF k ("DOF 2", "dof #2", ...) and shows the value.
::testing::AssertionResult names(const ErrorInfo& e, int k, double value) {
  const std::string m = lower(e.message);
  if (!mentions_dof(m, k)) {
    return ::testing::AssertionFailure() << "message does not name DOF " << k << ": " << m;
  }
  if (e.dof != k) return ::testing::AssertionFailure() << "error.dof " << e.dof << " != " << k;
  std::string text;
  if (std::isnan(value)) {
    text = "nan";
    if (!std::isnan(e.value)) return ::testing::AssertionFailure() << "value " << e.value;
  } else if (std::isinf(value)) {
    text = "inf";
    if (!std::isinf(e.value)) return ::testing::AssertionFailure() << "value " << e.value;
  } else {
    char g[64];
    std::snprintf(g, sizeof g, "%g", std::abs(value));
    text = g;
    if (std::abs(e.value) != std::abs(value)) {
      return ::testing::AssertionFailure() << "error.value " << e.value << " != " << value;
    }
  }
  if (m.find(text) == std::string::npos) {
    return ::testing::AssertionFailure() << "message does not show " << text << ": " << m;
  }
  return ::testing::AssertionSuccess();
}

using Mutation = std::function<void(DofProblem&, double)>;

struct Field {
  const char* name;
  Mutation set;
};

const Field kFields[] = {
    {"current p", [](DofProblem& d, double x) { d.current.p = x; }},
    {"current v", [](DofProblem& d, double x) { d.current.v = x; }},
    {"current a", [](DofProblem& d, double x) { d.current.a = x; }},
    {"target p", [](DofProblem& d, double x) { d.target.p = x; }},
    {"target v", [](DofProblem& d, double x) { d.target.v = x; }},
    {"target a", [](DofProblem& d, double x) { d.target.a = x; }},
    {"v_max", [](DofProblem& d, double x) { d.limits.v_max = x; }},
    {"v_min", [](DofProblem& d, double x) { d.limits.v_min = x; }},
    {"a_max", [](DofProblem& d, double x) { d.limits.a_max = x; }},
    {"a_min", [](DofProblem& d, double x) { d.limits.a_min = x; }},
    {"j_max", [](DofProblem& d, double x) { d.limits.j_max = x; }},
};

TEST(Problem, ValidInputPasses) {
  ErrorInfo e;
  for (const DofProblem& d : valid()) EXPECT_EQ(validate(d, 0, e), Result::Working) << e.message;
}

TEST(Problem, NonFiniteValues) {
  for (const Field& f : kFields) {
    for (double bad : {kNan, kInf, -kInf}) {
      auto dofs = valid();
      f.set(dofs[2], bad);
      const Plan p = plan(dofs);
      if (std::string(f.name) == "j_max" && bad == kInf) {
        // An unbounded jerk is an allowed value: acceleration-limited motion.
        EXPECT_EQ(p.result, Result::Working) << p.error.message;
        continue;
      }
      EXPECT_EQ(p.result, Result::ErrorNonFinite) << f.name << " = " << bad;
      EXPECT_TRUE(names(p.error, 2, bad)) << f.name << " = " << bad;
    }
  }
}

TEST(Problem, NegativeLimits) {
  // A max limit below zero, or a min limit above zero.
  const struct {
    const char* name;
    Mutation set;
    double value;
  } cases[] = {
      {"v_max", [](DofProblem& d, double x) { d.limits.v_max = x; }, -1.25},
      {"a_max", [](DofProblem& d, double x) { d.limits.a_max = x; }, -1.25},
      {"j_max", [](DofProblem& d, double x) { d.limits.j_max = x; }, -1.25},
      {"v_min", [](DofProblem& d, double x) { d.limits.v_min = x; }, 1.25},
      {"a_min", [](DofProblem& d, double x) { d.limits.a_min = x; }, 1.25},
  };
  for (const auto& c : cases) {
    auto dofs = valid();
    c.set(dofs[1], c.value);
    const Plan p = plan(dofs);
    EXPECT_EQ(p.result, Result::ErrorNegativeLimit) << c.name;
    EXPECT_TRUE(names(p.error, 1, c.value)) << c.name;
  }
}

TEST(Problem, ZeroLimitWhereTheMotionNeedsIt) {
  const Mutation zero[] = {
      [](DofProblem& d, double) { d.limits.j_max = 0; },
      [](DofProblem& d, double) { d.limits.a_max = 0; },
      [](DofProblem& d, double) { d.limits.a_min = 0; },
      [](DofProblem& d, double) { d.limits.v_max = d.limits.v_min = 0; },
  };
  // Each leaves the DOF at rest (0 -> 10 from rest: zero jerk or acceleration hold a = 0,
  // v = 0; zero velocity bounds hold v = 0), so the position stays 0 and the error shows
  // the target position 10 it cannot reach.
  for (std::size_t i = 0; i < std::size(zero); ++i) {
    auto dofs = valid();
    zero[i](dofs[0], 0);
    const Plan p = plan(dofs);
    EXPECT_EQ(p.result, Result::ErrorZeroLimit) << "case " << i;
    EXPECT_TRUE(names(p.error, 0, 10.0)) << "case " << i;
  }
}

TEST(Problem, ZeroLimitWithNothingToDo) {
  // At rest on the target: no limit is needed, so zero limits are accepted (T = 0).
  DofProblem d = make_dof({3, 0, 0}, {3, 0, 0}, 0, 0, 0);
  const Plan p = plan(d);
  EXPECT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_EQ(p.duration(), 0.0);
}

TEST(Problem, VelocityInterfaceIgnoresTheVelocityLimit) {
  // v_max is unused by the velocity interface: zero, or below the target, is fine.
  DofProblem d = make_velocity_dof(0, 0, 3, 0, 1, 1);
  d.limits.v_max = d.limits.v_min = 0;
  Plan p = plan(d);
  EXPECT_EQ(p.result, Result::Working) << p.error.message;
  EXPECT_TRUE(near_rel(p.duration(), 4.0, 1e-10));  // dv/a + a/j = 3 + 1
}

TEST(Problem, TargetOutsideTheLimits) {
  const struct {
    const char* name;
    Mutation set;
    double value;
  } cases[] = {
      {"vf > v_max", [](DofProblem& d, double x) { d.target.v = x; }, 2.5},
      {"vf < v_min", [](DofProblem& d, double x) { d.target.v = x; }, -2.5},
      {"af > a_max", [](DofProblem& d, double x) { d.target.a = x; }, 1.5},
      {"af < a_min", [](DofProblem& d, double x) { d.target.a = x; }, -1.5},
  };
  for (const auto& c : cases) {
    auto dofs = valid();
    c.set(dofs[2], c.value);
    const Plan p = plan(dofs);
    EXPECT_EQ(p.result, Result::ErrorTargetOutsideLimits) << c.name;
    EXPECT_TRUE(names(p.error, 2, c.value)) << c.name << ": " << p.error.message;
  }
  // Velocity interface: a target acceleration outside is an error too.
  DofProblem v = make_velocity_dof(0, 0, 1, 1.5, 1, 1);
  EXPECT_EQ(plan(v).result, Result::ErrorTargetOutsideLimits);
}

TEST(Problem, TargetThatNoMotionInsideTheLimitsReaches) {
  // vf 1.9 with af -1, j 1, v_max 2: just before, v was vf + af^2/(2j) = 2.4 > 2.
  auto dofs = valid();
  dofs[1].target = {10, 1.9, -1.0};
  Plan p = plan(dofs);
  EXPECT_EQ(p.result, Result::ErrorTargetUnreachable) << p.error.message;
  EXPECT_EQ(p.error.dof, 1) << p.error.message;
  // Mirror: vf -1.9 with af +1.
  dofs[1].target = {10, -1.9, 1.0};
  p = plan(dofs);
  EXPECT_EQ(p.result, Result::ErrorTargetUnreachable) << p.error.message;
  // On the boundary it is valid: vf 1.5 with af -1 needs exactly 1.5 + 1/2 = 2.
  dofs[1].target = {10, 1.5, -1.0};
  p = plan(dofs);
  EXPECT_EQ(p.result, Result::Working) << p.error.message;
  const Report r = check_plan(dofs, Synchronization::Time, p);
  EXPECT_TRUE(r.ok()) << r.str();
  // A target on the velocity limit is valid.
  dofs[1].target = {10, 2.0, 0.0};
  p = plan(dofs);
  EXPECT_EQ(p.result, Result::Working) << p.error.message;
}

TEST(Problem, ErrorsNeverCrashOnExtremeValues) {
  // Huge and tiny finite numbers in every field: an answer (a trajectory or an error code),
  // never a crash; a trajectory must pass the checker.
  for (const Field& f : kFields) {
    for (double x : {1e300, -1e300, 1e-300, -1e-300, 5e-324, std::numeric_limits<double>::max()}) {
      auto dofs = valid();
      f.set(dofs[0], x);
      const Plan p = plan(dofs);
      if (!is_error(p.result)) {
        const Report r = check_plan(dofs, Synchronization::Time, p);
        EXPECT_TRUE(r.ok()) << f.name << " = " << x << "\n"
                            << r.str() << to_json_line("x", dofs, Synchronization::Time);
      }
    }
  }
}

// The rules of validate(), restated plainly: the verdict the seeded test below expects.
bool valid_by_the_rules(const DofProblem& d) {
  const bool position = d.interface == Interface::Position;
  const Limits& l = d.limits;
  auto finite = [](double x) { return std::isfinite(x); };
  for (double x : {d.current.p, d.current.v, d.current.a}) {
    if (!finite(x) || std::abs(x) > 1e15) return false;
  }
  if (!finite(d.target.v) || !finite(d.target.a) || (position && !finite(d.target.p))) return false;
  // Unbounded: +inf for a_max and j_max, -inf for a_min; an unbounded acceleration needs an
  // unbounded jerk.
  const bool inf_j = l.j_max == kInf, inf_a = l.a_max == kInf, inf_a_min = l.a_min == -kInf;
  if ((inf_a || inf_a_min) && !inf_j) return false;
  std::vector<double> limits;
  if (!inf_a) limits.push_back(l.a_max);
  if (!inf_a_min) limits.push_back(l.a_min);
  if (!inf_j) limits.push_back(l.j_max);
  if (position) limits.insert(limits.end(), {l.v_max, l.v_min});
  for (double x : limits) {
    if (!finite(x) || (x != 0.0 && (std::abs(x) < 1e-12 || std::abs(x) > 1e12))) return false;
  }
  if (l.a_max < 0.0 || l.a_min > 0.0 || l.j_max < 0.0) return false;
  if (position && (l.v_max < 0.0 || l.v_min > 0.0)) return false;
  const bool zero = l.a_max == 0.0 || l.a_min == 0.0 || l.j_max == 0.0 ||
                    (position && l.v_max == 0.0 && l.v_min == 0.0);
  if (zero) {
    // The one motion a zero limit leaves: a held at a0 (at 0 with unbounded jerk).
    auto close = [](double x, double y) {
      return std::abs(x - y) <= 1e-12 * std::max({1.0, std::abs(x), std::abs(y)});
    };
    const double a = inf_j ? 0.0 : d.current.a, v0 = d.current.v, vf = d.target.v;
    if (a > l.a_max || a < l.a_min) return false;
    if (!inf_j && !close(d.target.a, a)) return false;
    const bool one_sided = l.j_max != 0.0 && (l.a_max == 0.0) != (l.a_min == 0.0);
    if (one_sided && !(a == 0.0 && close(v0, vf))) return false;
    if (position && (v0 > l.v_max || v0 < l.v_min)) return false;
    double t = 0.0;
    if (a != 0.0) {
      t = (vf - v0) / a;
      if (t < 0.0 && !close(vf, v0)) return false;
      t = std::max(t, 0.0);
    } else if (!close(v0, vf)) {
      return false;
    } else if (position && v0 == 0.0) {
      if (!close(d.current.p, d.target.p)) return false;
    } else if (position) {
      t = (d.target.p - d.current.p) / v0;
      if (t < 0.0) return false;
    }
    const double p = d.current.p + t * (v0 + 0.5 * a * t);
    const double scale = std::max({1.0, std::abs(d.current.p), std::abs(d.target.p)});
    if (position && !(a == 0.0 && v0 == 0.0) && !(std::abs(p - d.target.p) <= 1e-10 * scale)) {
      return false;
    }
  }
  if (position && (d.target.v > l.v_max || d.target.v < l.v_min)) return false;
  if (d.target.a > l.a_max || d.target.a < l.a_min) return false;
  if (position && !zero) {
    const double shift = d.target.a * d.target.a / (2.0 * l.j_max);
    const double tol = 1e-12 * std::max(1.0, std::abs(d.target.v));
    if (d.target.a < 0.0 && d.target.v + shift > l.v_max + tol) return false;
    if (d.target.a > 0.0 && d.target.v - shift < l.v_min - tol) return false;
  }
  return true;
}

TEST(Problem, VerdictFollowsTheRulesOnRandomEdgeValues) {
  // Every field drawn from ordinary values and the edges of each rule (zero, the range
  // limits and just beyond, NaN, Inf, huge states), several fields at a time: validate()
  // accepts exactly what the rules accept, and an error names the DOF.
  const double edges[] = {0.0,     1.0,    -1.0, 0.5,   -0.5,   2.0,     -2.0, 1e-12, -1e-12,
                          9e-13,   -9e-13, 1e12, -1e12, 1.1e12, -1.1e12, 1e15, -1e15, 1.1e15,
                          -1.1e15, kNan,   kInf, -kInf, 3.0,    -3.0,    1e-3, -1e-3};
  std::mt19937_64 rng(20261212);
  std::uniform_int_distribution<int> field(0, std::size(kFields) - 1),
      edge(0, std::size(edges) - 1);
  std::uniform_int_distribution<int> how_many(1, 3);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < 20000; ++i) {
    DofProblem d = make_dof({0.5, 0.2, -0.1}, {3, 0.3, 0.1}, 2, 1, 1);
    d.interface = i % 4 == 3 ? Interface::Velocity : Interface::Position;
    for (int m = how_many(rng); m > 0; --m) kFields[field(rng)].set(d, edges[edge(rng)]);
    ErrorInfo e;
    const Result r = validate(d, 4, e);
    const bool expected = valid_by_the_rules(d);
    ASSERT_EQ(!is_error(r), expected)
        << to_string(r) << ": " << e.message << "\n"
        << to_json_line("x", std::span<const DofProblem>(&d, 1), Synchronization::Time);
    if (is_error(r)) {
      EXPECT_TRUE(mentions_dof(lower(e.message), 4)) << e.message;
      ++rejected;
    } else {
      ++accepted;
    }
  }
  // Both verdicts are common, so both paths were exercised.
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejected, 1000);
}

TEST(Problem, GeneratorKeepsItsLastValidOutputAfterAnError) {
  Generator<3> g{0.001};
  InputParameters<3> in;
  for (std::size_t k = 0; k < 3; ++k) {
    in.target_position[k] = 10.0;
    in.max_velocity[k] = 2.0;
    in.max_acceleration[k] = 1.0;
    in.max_jerk[k] = 1.0;
  }
  OutputParameters<3> out;
  for (int i = 0; i < 100; ++i) {
    ASSERT_EQ(g.update(in, out), Result::Working);
    out.pass_to_input(in);  // the usual loop: the output is the next current state
  }
  const OutputParameters<3> before = out;
  const double t_before = out.time;

  InputParameters<3> bad = in;
  bad.max_jerk[1] = kNan;  // DOF 1's limit becomes NaN
  EXPECT_EQ(g.update(bad, out), Result::ErrorNonFinite);
  EXPECT_EQ(g.error().code, Result::ErrorNonFinite);
  EXPECT_EQ(g.error().dof, 1);
  EXPECT_EQ(out.new_position, before.new_position);
  EXPECT_EQ(out.new_velocity, before.new_velocity);
  EXPECT_EQ(out.new_acceleration, before.new_acceleration);
  EXPECT_EQ(out.time, before.time);
  EXPECT_EQ(out.duration(), before.duration());
  bad = in;
  bad.target_velocity[2] = 5.0;  // outside v_max
  EXPECT_EQ(g.update(bad, out), Result::ErrorTargetOutsideLimits);
  EXPECT_EQ(out.new_position, before.new_position);
  g.set_cycle_time(0.0);
  EXPECT_EQ(g.update(in, out), Result::ErrorInvalidCycleTime);
  EXPECT_EQ(out.new_position, before.new_position);
  g.set_cycle_time(0.001);

  // The valid input again: the stored trajectory goes on one cycle later, no recalculation.
  EXPECT_EQ(g.update(in, out), Result::Working);
  EXPECT_FALSE(out.new_calculation);
  EXPECT_NEAR(out.time, t_before + g.cycle_time(), 1e-12);
}

}  // namespace
}  // namespace steady::otg::testing
