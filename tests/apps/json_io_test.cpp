#include "json_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "steady/otg/limits.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/state.hpp"

namespace steady::otg_cli {
namespace {

using nlohmann::json;

constexpr const char* kMinimalPosition =
    R"({"id": "c1", "current_position": [1, 2], "max_velocity": [3, 4],
        "max_acceleration": [5, 6], "max_jerk": [7, 8]})";

TEST(ParseProblem, AbsentFieldsTakeTheContractDefaults) {
  const ParsedProblem parsed = parse_problem(kMinimalPosition);
  ASSERT_TRUE(parsed.input) << parsed.error;
  const DynamicInput& in = *parsed.input;
  EXPECT_EQ(parsed.id, "c1");
  ASSERT_EQ(in.dofs(), 2u);
  EXPECT_EQ(in.current_position[1], 2.0);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(in.current_velocity[k], 0.0);
    EXPECT_EQ(in.current_acceleration[k], 0.0);
    EXPECT_EQ(in.target_position[k], 0.0);
    EXPECT_EQ(in.target_velocity[k], 0.0);
    EXPECT_EQ(in.target_acceleration[k], 0.0);
    EXPECT_TRUE(in.enabled[k]);
    EXPECT_EQ(in.interface[k], otg::Interface::Position);
  }
  EXPECT_EQ(in.max_velocity[1], 4.0);
  EXPECT_EQ(in.max_acceleration[1], 6.0);
  EXPECT_EQ(in.max_jerk[1], 8.0);
  // Absent lower bounds: the generator takes minus the maximum.
  EXPECT_FALSE(in.min_velocity);
  EXPECT_FALSE(in.min_acceleration);
  EXPECT_EQ(in.synchronization, otg::Synchronization::Time);
}

TEST(ParseProblem, ReadsEveryField) {
  const ParsedProblem parsed = parse_problem(
      R"({"id": 17, "interface": "position", "synchronization": "phase",
          "current_position": [1], "current_velocity": [0.5], "current_acceleration": [-0.25],
          "target_position": [2], "target_velocity": [0.125], "target_acceleration": [0.0625],
          "max_velocity": [3], "max_acceleration": [4], "max_jerk": [5],
          "min_velocity": [-1.5], "min_acceleration": [-2.5], "enabled": [false],
          "expected_duration": 1.0, "reference_failed": -110, "unknown": {"x": [1]}})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  const DynamicInput& in = *parsed.input;
  EXPECT_EQ(parsed.id, 17);
  EXPECT_EQ(in.current_velocity[0], 0.5);
  EXPECT_EQ(in.current_acceleration[0], -0.25);
  EXPECT_EQ(in.target_position[0], 2.0);
  EXPECT_EQ(in.target_velocity[0], 0.125);
  EXPECT_EQ(in.target_acceleration[0], 0.0625);
  ASSERT_TRUE(in.min_velocity);
  ASSERT_TRUE(in.min_acceleration);
  EXPECT_EQ((*in.min_velocity)[0], -1.5);
  EXPECT_EQ((*in.min_acceleration)[0], -2.5);
  EXPECT_FALSE(in.enabled[0]);
  EXPECT_EQ(in.synchronization, otg::Synchronization::Phase);
}

TEST(ParseProblem, VelocityInterfaceNeedsNoVelocityLimit) {
  const ParsedProblem parsed = parse_problem(
      R"({"interface": "velocity", "synchronization": "none", "current_position": [0],
          "target_velocity": [1], "max_acceleration": [2], "max_jerk": [3]})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  EXPECT_TRUE(parsed.id.is_null());
  EXPECT_EQ(parsed.input->interface[0], otg::Interface::Velocity);
  EXPECT_EQ(parsed.input->max_velocity[0], std::numeric_limits<double>::infinity());
  EXPECT_EQ(parsed.input->synchronization, otg::Synchronization::None);
}

TEST(ParseProblem, PositionInterfaceNeedsAVelocityLimit) {
  const ParsedProblem parsed =
      parse_problem(R"({"id": "a", "current_position": [0], "max_acceleration": [2],
                        "max_jerk": [3]})");
  EXPECT_FALSE(parsed.input);
  EXPECT_EQ(parsed.id, "a");  // still echoed
  EXPECT_NE(parsed.error.find("max_velocity"), std::string::npos) << parsed.error;
}

TEST(ParseProblem, KeepsArrayLengthsForTheGeneratorToCheck) {
  const ParsedProblem parsed = parse_problem(
      R"({"current_position": [0, 1], "target_position": [1], "max_velocity": [1, 1],
          "max_acceleration": [1, 1], "max_jerk": [1, 1, 1]})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  EXPECT_EQ(parsed.input->target_position.size(), 1u);
  EXPECT_EQ(parsed.input->max_jerk.size(), 3u);
}

TEST(ParseProblem, ReadsTheOptionalDurationFields) {
  const ParsedProblem parsed = parse_problem(
      R"({"interface": ["position", "velocity"], "current_position": [0, 1],
          "synchronization": ["time_if_necessary", "none"], "max_velocity": [1, 1],
          "max_acceleration": [1, 1], "max_jerk": [1, 1], "minimum_duration": 2.5,
          "duration_discretization": "discrete", "cycle_time": 0.004})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  const DynamicInput& in = *parsed.input;
  EXPECT_EQ(in.interface[0], otg::Interface::Position);
  EXPECT_EQ(in.interface[1], otg::Interface::Velocity);
  ASSERT_TRUE(in.per_dof_synchronization);
  EXPECT_EQ((*in.per_dof_synchronization)[0], otg::Synchronization::TimeIfNecessary);
  EXPECT_EQ((*in.per_dof_synchronization)[1], otg::Synchronization::None);
  ASSERT_TRUE(in.minimum_duration);
  EXPECT_EQ(*in.minimum_duration, 2.5);
  EXPECT_EQ(in.duration_discretization, otg::DurationDiscretization::Discrete);
  EXPECT_EQ(parsed.cycle_time, 0.004);
}

TEST(ParseProblem, OneSynchronizationForAllAndTheDurationDefaults) {
  const ParsedProblem parsed = parse_problem(
      R"({"synchronization": "time_if_necessary", "current_position": [0, 1],
          "max_velocity": [1, 1], "max_acceleration": [1, 1], "max_jerk": [1, 1]})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  const DynamicInput& in = *parsed.input;
  EXPECT_EQ(in.synchronization, otg::Synchronization::TimeIfNecessary);
  EXPECT_FALSE(in.per_dof_synchronization);
  EXPECT_FALSE(in.minimum_duration);
  EXPECT_EQ(in.duration_discretization, otg::DurationDiscretization::Continuous);
  EXPECT_EQ(parsed.cycle_time, 0.001);
}

TEST(ParseProblem, VelocityInterfacePerDofNeedsNoVelocityLimit) {
  const ParsedProblem parsed =
      parse_problem(R"({"interface": ["velocity", "velocity"], "current_position": [0, 0],
                        "max_acceleration": [2, 2], "max_jerk": [3, 3]})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  EXPECT_TRUE(std::isinf(parsed.input->max_velocity[1]));
}

struct MalformedCase {
  const char* text;
  const char* error_mentions;
};

class ParseMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ParseMalformed, SaysWhy) {
  const ParsedProblem parsed = parse_problem(GetParam().text);
  EXPECT_FALSE(parsed.input);
  EXPECT_NE(parsed.error.find(GetParam().error_mentions), std::string::npos) << parsed.error;
}

INSTANTIATE_TEST_SUITE_P(
    Lines, ParseMalformed,
    ::testing::Values(
        MalformedCase{"", "not JSON"}, MalformedCase{"{\"id\": ", "not JSON"},
        MalformedCase{"[1, 2]", "JSON object"}, MalformedCase{"42", "JSON object"},
        MalformedCase{R"({"max_jerk": [1]})", "current_position is required"},
        MalformedCase{R"({"current_position": []})", "no DOFs"},
        MalformedCase{R"({"current_position": 1})", "current_position must be an array"},
        MalformedCase{R"({"current_position": [1, "x"]})", "current_position[1]"},
        MalformedCase{R"({"current_position": [1], "interface": "torque"})", "torque"},
        MalformedCase{R"({"current_position": [1], "interface": 3})", "interface must be"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "synchronization": "late"})",
                      "synchronization"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "enabled": [1]})",
                      "enabled[0]"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "synchronization": ["time", "soon"]})",
                      "synchronization[1]"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "minimum_duration": "2"})",
                      "minimum_duration must be a number"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "duration_discretization": "cycles"})",
                      "duration_discretization"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [1], "interface": ["position", 2]})",
                      "interface[1] must be a string"},
        MalformedCase{R"({"current_position": [1], "max_velocity": [1], "max_acceleration": [1],
                         "max_jerk": [null]})",
                      "max_jerk[0]"}));

TEST(ParseProblem, UnboundedLimitsAsStrings) {
  // "inf" in the max arrays, "-inf" in the min arrays: infinite doubles, for the library's
  // validation to judge (other strings stay malformed).
  const ParsedProblem parsed = parse_problem(
      R"({"current_position": [0, 0], "max_velocity": [1, 1], "max_acceleration": [2, "inf"],
          "min_acceleration": [-2, "-inf"], "max_jerk": ["inf", "inf"]})");
  ASSERT_TRUE(parsed.input) << parsed.error;
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(parsed.input->max_jerk[0], inf);
  EXPECT_EQ(parsed.input->max_acceleration[0], 2.0);
  EXPECT_EQ(parsed.input->max_acceleration[1], inf);
  EXPECT_EQ((*parsed.input->min_acceleration)[1], -inf);
  const ParsedProblem bad = parse_problem(
      R"({"current_position": [0], "max_velocity": [1], "max_acceleration": ["infinite"],
          "max_jerk": [1]})");
  EXPECT_FALSE(bad.input);
  EXPECT_NE(bad.error.find("max_acceleration[0]"), std::string::npos) << bad.error;
}

TEST(ResultName, OkForTrajectoriesElseTheErrorName) {
  EXPECT_EQ(result_name(otg::Result::Working), "ok");
  EXPECT_EQ(result_name(otg::Result::Finished), "ok");
  EXPECT_EQ(result_name(otg::Result::ErrorZeroLimit), otg::to_string(otg::Result::ErrorZeroLimit));
}

TEST(AppendNumber, SeventeenSignificantDigits) {
  std::string out;
  append_number(out, 0.1);
  // 0.1 is 0.1000000000000000055511151231257827... in binary: 17 digits show the 1 at the end.
  EXPECT_EQ(out, "0.10000000000000001");
  out.clear();
  append_number(out, 2.0);
  EXPECT_EQ(out, "2");
  out.clear();
  append_number(out, -1.0 / 3.0);
  EXPECT_EQ(out, "-0.33333333333333331");
  EXPECT_EQ(std::stod(out), -1.0 / 3.0);
  out.clear();
  append_number(out, 6.02214076e123);
  EXPECT_EQ(std::stod(out), 6.02214076e123);
}

TEST(AppendNumber, NonFiniteIsNull) {
  std::string out;
  append_number(out, std::numeric_limits<double>::infinity());
  out += ",";
  append_number(out, std::nan(""));
  EXPECT_EQ(out, "null,null");
}

TEST(FormatResult, TrajectoryWithSegmentsPerDof) {
  DynamicTrajectory trajectory(2);
  trajectory.mutable_profiles()[0].reset(otg::State{1.0, 0.0, 0.0});
  trajectory.mutable_profiles()[0].push(0.1, 3.0);
  trajectory.mutable_profiles()[0].push(0.2, -3.0);
  trajectory.mutable_profiles()[1].reset(otg::State{});
  trajectory.mutable_profiles()[1].push(0.30000000000000004, 0.0);
  trajectory.set_duration(0.30000000000000004);

  const std::string line = format_result("c1", otg::Result::Working, otg::ErrorInfo{}, trajectory);
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const json j = json::parse(line);
  EXPECT_EQ(j["id"], "c1");
  EXPECT_EQ(j["result"], "ok");
  EXPECT_FALSE(j.contains("message"));
  EXPECT_EQ(j["duration"].get<double>(), 0.30000000000000004);
  ASSERT_EQ(j["dofs"].size(), 2u);
  EXPECT_EQ(j["dofs"][0]["segments"], json::parse("[[0.1, 3.0], [0.2, -3.0]]"));
  EXPECT_EQ(j["dofs"][0]["duration"].get<double>(), 0.1 + 0.2);
  EXPECT_EQ(j["dofs"][1]["segments"].size(), 1u);
  // The text itself carries 17 digits.
  EXPECT_NE(line.find("[0.10000000000000001,3]"), std::string::npos) << line;
}

TEST(FormatResult, StepsAsThreeAndFourElementSegments) {
  // An acceleration step (a = 2 from the first segment's start), a velocity step (a = 0,
  // v = 1.5 from the second's), a plain segment, and the free step at the end (not written).
  DynamicTrajectory trajectory(1);
  otg::Profile& p = trajectory.mutable_profiles()[0];
  p.reset(otg::State{});
  p.push_step({2.0, 0.0, false});
  p.push(0.5, 0.0);
  p.push_step({0.0, 1.5, true});
  p.push(1.0, 0.0);
  p.push(0.25, 0.0);
  p.push_step({0.0, 0.0, true});
  trajectory.set_duration(1.75);
  const json j =
      json::parse(format_result("s", otg::Result::Working, otg::ErrorInfo{}, trajectory));
  EXPECT_EQ(j["dofs"][0]["segments"], json::parse("[[0.5, 0, 2], [1, 0, 0, 1.5], [0.25, 0]]"));
}

TEST(FormatResult, ErrorHasNameAndMessageOnly) {
  otg::ErrorInfo error;
  error.code = otg::Result::ErrorNegativeLimit;
  std::snprintf(error.message, sizeof(error.message), "dof 1: j_max -2 is negative");
  const std::string line =
      format_result(json(3), otg::Result::ErrorNegativeLimit, error, DynamicTrajectory(1));
  const json j = json::parse(line);
  EXPECT_EQ(j["id"], 3);
  EXPECT_EQ(j["result"], otg::to_string(otg::Result::ErrorNegativeLimit));
  EXPECT_EQ(j["message"], "dof 1: j_max -2 is negative");
  EXPECT_FALSE(j.contains("dofs"));
}

TEST(FormatInvalid, EscapesAnyMessage) {
  const std::string line = format_invalid(json(), "bad \"quote\"\n and \xff byte");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const json j = json::parse(line);
  EXPECT_TRUE(j["id"].is_null());
  EXPECT_EQ(j["result"], std::string(kInvalidInput));
  EXPECT_NE(j["message"].get<std::string>().find("\"quote\""), std::string::npos);
}

}  // namespace
}  // namespace steady::otg_cli
