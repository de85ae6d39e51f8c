#include "batch.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "steady/otg/state.hpp"

namespace steady::otg_cli {
namespace {

using nlohmann::json;

TEST(GeneratorPool, OneWorkspacePerDofCount) {
  GeneratorPool pool;
  GeneratorPool::Workspace& three = pool.get(3);
  EXPECT_EQ(three.generator.dofs(), 3u);
  EXPECT_EQ(three.trajectory.dofs(), 3u);
  EXPECT_EQ(&pool.get(1), &pool.get(1));
  EXPECT_EQ(&pool.get(3), &three);  // still valid after another count was added
}

TEST(SolveLine, MalformedLinesGetAnInvalidInputLine) {
  GeneratorPool pool;
  for (const char* line : {"", "not json", "{\"id\": \"x\"}", "[]"}) {
    const json j = json::parse(solve_line(pool, line));
    EXPECT_EQ(j["result"], std::string(kInvalidInput)) << line;
    EXPECT_FALSE(j["message"].get<std::string>().empty()) << line;
  }
  EXPECT_EQ(json::parse(solve_line(pool, "{\"id\": \"x\"}"))["id"], "x");
}

TEST(SolveLine, TheGeneratorReportsSizeMismatches) {
  GeneratorPool pool;
  const json j =
      json::parse(solve_line(pool, R"({"id": "m", "current_position": [0, 0], "max_velocity": [1],
                "max_acceleration": [1, 1], "max_jerk": [1, 1]})"));
  EXPECT_EQ(j["result"], otg::to_string(otg::Result::ErrorSizeMismatch));
}

TEST(SolveLine, BadLimitsAreTheGeneratorsErrors) {
  GeneratorPool pool;
  const json j =
      json::parse(solve_line(pool, R"({"id": "n", "current_position": [0], "target_position": [1],
                "max_velocity": [1], "max_acceleration": [1], "max_jerk": [-1]})"));
  EXPECT_NE(j["result"], "ok");
  EXPECT_NE(j["result"], std::string(kInvalidInput));
  EXPECT_FALSE(j["message"].get<std::string>().empty());
}

// Rest to rest over 1 with v_max = a_max = j_max = 1: neither the acceleration nor the velocity
// limit is reached (a peak a_p gives v_peak = a_p^2 / j and a distance 2 a_p^3 / j^2 = 1, so
// a_p = 0.5^(1/3) ~ 0.794 < a_max and v_peak ~ 0.63 < v_max); four jerk phases of a_p / j each:
// T = 4 * 0.5^(1/3) s.
TEST(SolveLine, RestToRestMatchesTheClosedForm) {
  GeneratorPool pool;
  const json j =
      json::parse(solve_line(pool, R"({"id": "r", "current_position": [0], "target_position": [1],
                "max_velocity": [1], "max_acceleration": [1], "max_jerk": [1]})"));
  ASSERT_EQ(j["result"], "ok") << j.dump();
  const double expected = 4.0 * std::cbrt(0.5);
  EXPECT_NEAR(j["duration"].get<double>(), expected, 1e-9);
  ASSERT_EQ(j["dofs"].size(), 1u);
  otg::State s{};
  double t = 0.0;
  for (const json& segment : j["dofs"][0]["segments"]) {
    const double dt = segment[0].get<double>();
    const double jerk = segment[1].get<double>();
    EXPECT_LE(std::abs(jerk), 1.0 + 1e-12);
    s = otg::integrate(s, jerk, dt);
    t += dt;
  }
  EXPECT_NEAR(t, expected, 1e-9);
  EXPECT_NEAR(s.p, 1.0, 1e-8);
  EXPECT_NEAR(s.v, 0.0, 1e-8);
  EXPECT_NEAR(s.a, 0.0, 1e-10);
}

}  // namespace
}  // namespace steady::otg_cli
