#pragma once
// The JSON Lines contract of `steady-otg batch` (design.md, "Contract: steady-otg batch") in
// one place, both directions: a problem line => generator input, a calculation => a result
// line. Shared by the CLI, its tests and the fuzz target.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

#include "steady/otg/dof_array.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg_cli {

using DynamicInput = otg::InputParameters<otg::kDynamicDofs>;
using DynamicTrajectory = otg::Trajectory<otg::kDynamicDofs>;

/// Result name of a line that is not a problem (not JSON, missing or mistyped fields).
inline constexpr std::string_view kInvalidInput = "invalid_input";

/// One problem, read.
struct ParsedProblem {
  nlohmann::json id;                  ///< echoed into the result; null when absent or unreadable
  std::optional<DynamicInput> input;  ///< empty when the problem is malformed
  double cycle_time{0.001};           ///< "cycle_time" [s]: the generator's (discrete durations)
  std::string error;                  ///< why input is empty
};

/// Reads one problem from its text (a JSON object in the batch format). Absent fields take the
/// contract's defaults; arrays keep the lengths given, so that the generator reports a size
/// mismatch itself. Never throws.
ParsedProblem parse_problem(std::string_view text);
/// Same, from an already parsed JSON value.
ParsedProblem read_problem(const nlohmann::json& value);

/// The contract's result name: "ok" for a trajectory, else the error's name.
std::string_view result_name(otg::Result result);

/// The result line (no newline) of a calculation: the trajectory when result is not an error,
/// else the error's name and message.
std::string format_result(const nlohmann::json& id, otg::Result result, const otg::ErrorInfo& error,
                          const DynamicTrajectory& trajectory);
/// The result line (no newline) of a problem that could not be read.
std::string format_invalid(const nlohmann::json& id, std::string_view message);

/// Appends a double with 17 significant digits (full precision), or null when not finite.
void append_number(std::string& out, double value);

}  // namespace steady::otg_cli
