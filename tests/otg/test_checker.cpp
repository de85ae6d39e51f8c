// The checker must catch what it claims to catch: hand-made motions, each with one defect.
// These tests do not use the solver.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "checker.hpp"

namespace steady::otg::testing {
namespace {

bool mentions(const Report& r, const std::string& what) {
  for (const std::string& v : r.violations) {
    if (v.find(what) != std::string::npos) return true;
  }
  return false;
}

DofProblem rest_to_rest(double pf) {
  DofProblem d;
  d.current = {0.0, 0.0, 0.0};
  d.target = {pf, 0.0, 0.0};
  d.limits = {2.0, -2.0, 1.0, -1.0, 1.0};
  return d;
}

// Rest to rest over 10 with v_max 2, a_max 1, j_max 1: jerk 1 s, plateau 1 s, jerk 1 s
// (v = 2 after 3 s, 3 covered), cruise 2 s (4 covered), and the mirror: 8 s in all.
Motion optimal_motion() {
  return {{{1, 1}, {1, 0}, {1, -1}, {2, 0}, {1, -1}, {1, 0}, {1, 1}}, 8.0};
}

TEST(Checker, AcceptsAValidMotion) {
  const std::vector<DofProblem> problems{rest_to_rest(10.0)};
  const std::vector<Motion> motions{optimal_motion()};
  const Report r = check_motion(problems, Synchronization::Time, 8.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  EXPECT_DOUBLE_EQ(r.segments_duration, 8.0);
  EXPECT_LT(r.worst_final_error, 1e-15);
}

TEST(Checker, FlagsJerkAboveTheLimit) {
  std::vector<DofProblem> problems{rest_to_rest(10.0)};
  problems[0].limits.j_max = 0.999;
  const Report r =
      check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(mentions(r, "|jerk|")) << r.str();
}

TEST(Checker, FlagsVelocityAndAccelerationAboveTheLimits) {
  std::vector<DofProblem> problems{rest_to_rest(10.0)};
  problems[0].limits.v_max = 1.99;
  Report r =
      check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(mentions(r, "velocity range")) << r.str();
  problems[0].limits.v_max = 2.0;
  problems[0].limits.a_min = -0.99;  // the deceleration plateau at -1 violates it
  r = check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(mentions(r, "acceleration")) << r.str();
  EXPECT_FALSE(mentions(r, "velocity range")) << r.str();
}

TEST(Checker, FlagsAVelocityPeakInsideASegment) {
  // One segment of jerk -1 from (v 0, a 1) over 2 s: v peaks at 0.5 after 1 s and ends at 0.
  DofProblem d;
  d.current = {0.0, 0.0, 1.0};
  d.limits = {0.4, -0.4, 1.0, -1.0, 1.0};
  d.interface = Interface::Velocity;  // velocity not checked
  d.target = {0.0, 0.0, -1.0};
  const std::vector<Motion> motions{{{{2.0, -1.0}}, std::nullopt}};
  Report r = check_motion(std::vector<DofProblem>{d}, Synchronization::Time, 2.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  // Position interface, v_max 0.6 so that the start is inside (0 + 1/2 <= 0.6), peak 0.5:
  d.interface = Interface::Position;
  d.limits.v_max = 0.6;
  d.target.p = 2.0 / 3.0;  // integral of t - t^2/2 over [0, 2] = 2 - 4/3
  r = check_motion(std::vector<DofProblem>{d}, Synchronization::Time, 2.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  d.limits.v_max = 0.45;  // the start has an unavoidable overshoot (0 + 1/2 > 0.45): no check
  r = check_motion(std::vector<DofProblem>{d}, Synchronization::Time, 2.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  // From (v 0, a 0): j +1 for 1 s (v 0.5), then j -1 for 2 s: the peak 1 at t = 2 is inside
  // the second segment, and the start is inside the limits.
  d.current = {0.0, 0.0, 0.0};
  d.limits.v_max = 0.9;
  const std::vector<Motion> peak{{{{1.0, 1.0}, {2.0, -1.0}}, std::nullopt}};
  d.target = {0.0, 0.5, -1.0};
  d.target.p = 1.0 / 6.0 + (0.5 * 2 + 1.0 * 2 - 8.0 / 6.0);
  r = check_motion(std::vector<DofProblem>{d}, Synchronization::Time, 3.0, peak);
  EXPECT_TRUE(mentions(r, "velocity range")) << r.str();
}

TEST(Checker, IgnoresLimitsUntilTheMotionIsInside) {
  // Brake-stop from v0 = 3 > v_max = 2: j -1 for 1 s, a = -1 for 2 s, j +1 for 1 s; 6 covered.
  DofProblem d = rest_to_rest(6.0);
  d.current.v = 3.0;
  const std::vector<Motion> motions{{{{1, -1}, {2, 0}, {1, 1}}, 4.0}};
  const Report r = check_motion(std::vector<DofProblem>{d}, Synchronization::Time, 4.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
}

TEST(Checker, FlagsAMissedTarget) {
  std::vector<DofProblem> problems{rest_to_rest(10.0 + 1e-6)};
  Report r =
      check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(mentions(r, "final state")) << r.str();
  // 1e-9 off in p is within the 1e-8 (relative to 10) tolerance.
  problems[0].target.p = 10.0 + 1e-9;
  r = check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(r.ok()) << r.str();
  // The acceleration tolerance is 1e-10: a target acceleration 1e-9 off is caught.
  problems[0].target = {10.0, 0.0, 1e-9};
  r = check_motion(problems, Synchronization::Time, 8.0, std::vector<Motion>{optimal_motion()});
  EXPECT_TRUE(mentions(r, "final state")) << r.str();
}

TEST(Checker, FlagsUnsynchronizedEnds) {
  // DOF 1 goes over 2 in 4 s (4-segment triangle, j 1): ends before DOF 0's 8 s.
  std::vector<DofProblem> problems{rest_to_rest(10.0), rest_to_rest(2.0)};
  const std::vector<Motion> motions{optimal_motion(), {{{1, 1}, {1, -1}, {1, -1}, {1, 1}}, 4.0}};
  Report r = check_motion(problems, Synchronization::Time, 8.0, motions);
  EXPECT_TRUE(mentions(r, "dof 1: time-synchronized")) << r.str();
  r = check_motion(problems, Synchronization::None, 8.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  // Without synchronization each DOF must last its own minimum.
  std::vector<Motion> late = motions;
  late[1].minimum_duration = 3.5;
  r = check_motion(problems, Synchronization::None, 8.0, late);
  EXPECT_TRUE(mentions(r, "without synchronization")) << r.str();
  // The reported duration must be the segments'.
  r = check_motion(problems, Synchronization::None, 8.5, motions);
  EXPECT_TRUE(mentions(r, "reported duration")) << r.str();
}

TEST(Checker, FlagsAMovingDisabledDof) {
  std::vector<DofProblem> problems{rest_to_rest(10.0), rest_to_rest(2.0)};
  problems[1].enabled = false;
  std::vector<Motion> motions{optimal_motion(), {{{8.0, 0.0}}, std::nullopt}};
  Report r = check_motion(problems, Synchronization::Time, 8.0, motions);
  EXPECT_TRUE(r.ok()) << r.str();
  motions[1].segments = {{1.0, 0.5}};
  r = check_motion(problems, Synchronization::Time, 8.0, motions);
  EXPECT_TRUE(mentions(r, "disabled")) << r.str();
}

TEST(Checker, ChecksProfilesSampling) {
  const std::vector<DofProblem> problems{rest_to_rest(10.0)};
  Profile profile(problems[0].current);
  for (const Segment& s : optimal_motion().segments) profile.push(s.duration, s.jerk);
  const Profile* profiles[] = {&profile};
  const double minimum[] = {8.0};
  Report r = check_profiles(problems, Synchronization::Time, 8.0, profiles, minimum);
  EXPECT_TRUE(r.ok()) << r.str();
  Profile moved(State{1e-3, 0.0, 0.0});
  for (const Segment& s : optimal_motion().segments) moved.push(s.duration, s.jerk);
  profiles[0] = &moved;
  r = check_profiles(problems, Synchronization::Time, 8.0, profiles, minimum);
  EXPECT_TRUE(mentions(r, "profile starts")) << r.str();
}

TEST(Checker, InsideLimits) {
  DofProblem d = rest_to_rest(0.0);
  const CheckOptions o;
  EXPECT_TRUE(inside_limits(d, 1.5, 1.0, o));   // 1.5 + 1/2 = 2
  EXPECT_FALSE(inside_limits(d, 1.6, 1.0, o));  // 2.1 > 2: unavoidable overshoot
  EXPECT_TRUE(inside_limits(d, 1.6, -1.0, o));  // decelerating: fine
  EXPECT_FALSE(inside_limits(d, 0.0, 1.1, o));  // |a| above a_max
  EXPECT_FALSE(inside_limits(d, -2.1, 0.0, o));
  d.interface = Interface::Velocity;
  EXPECT_TRUE(inside_limits(d, 10.0, 1.0, o));  // velocity unused
}

TEST(Checker, JsonRoundTrip) {
  std::vector<DofProblem> problems{rest_to_rest(10.0), rest_to_rest(-2.5)};
  problems[0].current = {0.1, 1.0 / 3.0, -0.25};
  problems[1].limits.v_min = -0.75;
  problems[1].enabled = false;
  problems[1].interface = Interface::Velocity;
  const std::string line = to_json_line("c1", problems, Synchronization::Phase);
  OracleCase c;
  std::string error;
  ASSERT_TRUE(parse_case(line, c, error)) << error << "\n" << line;
  EXPECT_EQ(c.id, "c1");
  EXPECT_EQ(c.synchronization, Synchronization::Phase);
  ASSERT_EQ(c.problems.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const DofProblem& a = problems[k];
    const DofProblem& b = c.problems[k];
    EXPECT_EQ(a.current.p, b.current.p);
    EXPECT_EQ(a.current.v, b.current.v);  // 17 digits round-trip exactly
    EXPECT_EQ(a.current.a, b.current.a);
    EXPECT_EQ(a.target.p, b.target.p);
    EXPECT_EQ(a.limits.v_max, b.limits.v_max);
    EXPECT_EQ(a.limits.v_min, b.limits.v_min);
    EXPECT_EQ(a.limits.a_min, b.limits.a_min);
    EXPECT_EQ(a.limits.j_max, b.limits.j_max);
    EXPECT_EQ(a.enabled, b.enabled);
    EXPECT_EQ(a.interface, b.interface);
  }
}

TEST(Checker, OracleDefaultsAndVerdicts) {
  const std::string case_line =
      R"({"id": "x", "current_position": [0], "target_position": [10], "max_velocity": [2],)"
      R"( "max_acceleration": [1], "max_jerk": [1], "expected_duration": 7.9})";
  OracleCase c;
  std::string error;
  ASSERT_TRUE(parse_case(case_line, c, error)) << error;
  EXPECT_EQ(c.problems[0].limits.v_min, -2.0);
  EXPECT_EQ(c.problems[0].limits.a_min, -1.0);
  EXPECT_TRUE(c.problems[0].enabled);
  const std::string result_line =
      R"({"id": "x", "result": "ok", "duration": 8, "dofs": [{"duration": 8, "segments":)"
      R"( [[1, 1], [1, 0], [1, -1], [2, 0], [1, -1], [1, 0], [1, 1]]}]})";
  OracleResult r;
  ASSERT_TRUE(parse_result(result_line, r, error)) << error;
  ASSERT_EQ(r.dofs.size(), 1u);
  ASSERT_EQ(r.dofs[0].segments.size(), 7u);
  OracleVerdict v = check_oracle_case(c, &r, 1e-8);
  EXPECT_TRUE(mentions(v.report, "longer than the reference")) << v.report.str();
  c.expected_duration = 8.0;
  v = check_oracle_case(c, &r, 1e-8);
  EXPECT_TRUE(v.report.ok()) << v.report.str();
  c.expect_error = true;
  v = check_oracle_case(c, &r, 1e-8);
  EXPECT_TRUE(mentions(v.report, "error was expected")) << v.report.str();
  v = check_oracle_case(c, nullptr, 1e-8);
  EXPECT_TRUE(mentions(v.report, "no result line")) << v.report.str();
  EXPECT_FALSE(parse_case("{not json", c, error));
}

// The contract's optional fields as steady_otg_check reads them (design.md, "Optional
// fields"): "inf" limits, stepped segments, position limits (the hold of a DOF that ends
// early included), "ok_or_error" and lower_bound_duration.
OracleVerdict verdict_of(const std::string& case_line, const std::string& result_line) {
  OracleCase c;
  OracleResult r;
  std::string error;
  EXPECT_TRUE(parse_case(case_line, c, error)) << error;
  EXPECT_TRUE(parse_result(result_line, r, error)) << error;
  return check_oracle_case(c, &r, 1e-8);
}

TEST(Checker, ReadsSteppedSegments) {
  // Acceleration-limited (jerk "inf"), a_max 1: rest at 0 to rest at 1 by a = +1 for 1 s
  // (v 1, p 1/2) and a = -1 for 1 s; the final a = -1 steps to the target's 0 for free.
  const std::string order2 =
      R"({"id": "s", "current_position": [0], "target_position": [1], "max_velocity": [10],)"
      R"( "max_acceleration": [1], "max_jerk": ["inf"]})";
  const std::string stepped =
      R"({"id": "s", "result": "ok", "duration": 2, "dofs": [{"duration": 2, "segments":)"
      R"( [[1, 0, 1], [1, 0, -1]]}]})";
  OracleVerdict v = verdict_of(order2, stepped);
  EXPECT_TRUE(v.report.ok()) << v.report.str();
  EXPECT_NEAR(v.report.segments_duration, 2.0, 1e-15);
  // The same steps with a bounded jerk are not allowed.
  std::string bounded = order2;
  bounded.replace(bounded.find("[\"inf\"]"), 7, "[5]");
  v = verdict_of(bounded, stepped);
  EXPECT_TRUE(mentions(v.report, "acceleration step 0 -> 1 with bounded jerk")) << v.report.str();
  // An acceleration one step sets wrong (1.1 for 1 s, then -1): the target is missed.
  v = verdict_of(order2, R"({"id": "s", "result": "ok", "duration": 2, "dofs": [{"duration": 2,)"
                         R"( "segments": [[1, 0, 1.1], [1, 0, -1]]}]})");
  EXPECT_TRUE(mentions(v.report, "final state")) << v.report.str();
  // A two-element segment goes on from where the last one ended: a = 1 for 1 s, then on.
  v = verdict_of(order2, R"({"id": "s", "result": "ok", "duration": 2, "dofs": [{"duration": 2,)"
                         R"( "segments": [[1, 0, 1], [1, 0]]}]})");
  EXPECT_TRUE(mentions(v.report, "final state")) << v.report.str();
  // Velocity-limited (jerk and acceleration "inf"), v_max 1: v steps to 1, 1 s, steps to 0.
  const std::string order1 =
      R"({"id": "f", "current_position": [0], "target_position": [1], "max_velocity": [1],)"
      R"( "max_acceleration": ["inf"], "min_acceleration": ["-inf"], "max_jerk": ["inf"]})";
  const std::string vstep =
      R"({"id": "f", "result": "ok", "duration": 1, "dofs": [{"duration": 1, "segments":)"
      R"( [[1, 0, 0, 1]]}]})";
  v = verdict_of(order1, vstep);
  EXPECT_TRUE(v.report.ok()) << v.report.str();
  std::string finite_a = order1;
  finite_a.replace(finite_a.find("[\"inf\"], \"min"), 7, "[3]");
  v = verdict_of(finite_a, vstep);
  EXPECT_TRUE(mentions(v.report, "velocity step 0 -> 1 with bounded acceleration"))
      << v.report.str();
  // Above v_max once inside the limits (v 1.5 from the start, which can keep them).
  v = verdict_of(order1, R"({"id": "f", "result": "ok", "duration": 1, "dofs": [{"duration": 1,)"
                         R"( "segments": [[0.5, 0, 0, 1.5], [0.25, 0, 0, 1]]}]})");
  EXPECT_TRUE(mentions(v.report, "velocity range")) << v.report.str();
  // A segment of five numbers is malformed.
  OracleResult r;
  std::string error;
  EXPECT_FALSE(parse_result(
      R"({"id": "f", "result": "ok", "dofs": [{"segments": [[1, 0, 0, 1, 2]]}]})", r, error));
}

TEST(Checker, ReadsPositionLimitsAndTheirVerdicts) {
  // DOF 0: the 8 s rest-to-rest motion over 10 (optimal_motion). DOF 1 (velocity interface,
  // no synchronization): from rest to v 1 in 2 s (jerk 1, then -1: p 1), then it holds v 1
  // until 8 s: p 7, above max_position 5 after its end.
  const std::string case_line =
      R"({"id": "p", "interface": ["position", "velocity"], "synchronization": ["time", "none"],)"
      R"( "current_position": [0, 0], "target_position": [10, 0], "target_velocity": [0, 1],)"
      R"( "max_velocity": [2, 2], "max_acceleration": [1, 1], "max_jerk": [1, 1],)"
      R"( "min_position": [-1, "-inf"], "max_position": [10, 5]})";
  const std::string result_line =
      R"({"id": "p", "result": "ok", "duration": 8, "dofs": [{"duration": 8, "segments":)"
      R"( [[1, 1], [1, 0], [1, -1], [2, 0], [1, -1], [1, 0], [1, 1]]},)"
      R"( {"duration": 2, "segments": [[1, 1], [1, -1]]}]})";
  OracleCase c;
  std::string error;
  ASSERT_TRUE(parse_case(case_line, c, error)) << error;
  EXPECT_EQ(c.problems[0].limits.p_min, -1.0);
  EXPECT_EQ(c.problems[1].limits.p_min, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(c.problems[1].limits.p_max, 5.0);
  OracleVerdict v = verdict_of(case_line, result_line);
  EXPECT_TRUE(mentions(v.report, "dof 1: position range [0, 7")) << v.report.str();
  EXPECT_FALSE(mentions(v.report, "dof 0:")) << v.report.str();
  // With max_position 7 for DOF 1 the hold keeps it.
  std::string wide = case_line;
  wide.replace(wide.find("[10, 5]"), 7, "[10, 7]");
  v = verdict_of(wide, result_line);
  EXPECT_TRUE(v.report.ok()) << v.report.str();
  // DOF 0 above max_position 9.5 within its segments.
  std::string low = wide;
  low.replace(low.find("[10, 7]"), 7, "[9.5, 7]");
  v = verdict_of(low, result_line);
  EXPECT_TRUE(mentions(v.report, "dof 0: position range [0, 10")) << v.report.str();
  // "ok_or_error": an error passes, a trajectory is checked; lower_bound_duration.
  std::string undecided = wide;
  undecided.insert(undecided.size() - 1, R"(, "expected_result": "ok_or_error", )"
                                         R"("lower_bound_duration": 8.5)");
  v = verdict_of(undecided, R"({"id": "p", "result": "error_position_limits", "message": "m"})");
  EXPECT_TRUE(v.report.ok()) << v.report.str();
  v = verdict_of(undecided, result_line);
  EXPECT_TRUE(mentions(v.report, "shorter than the lower bound 8.5")) << v.report.str();
  std::string error_expected = wide;
  error_expected.insert(error_expected.size() - 1, R"(, "expected_result": "error")");
  v = verdict_of(error_expected, R"({"id": "p", "result": "error_position_limits"})");
  EXPECT_TRUE(v.report.ok()) << v.report.str();
}

}  // namespace
}  // namespace steady::otg::testing
