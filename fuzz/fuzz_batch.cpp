// libFuzzer target on the batch input path: bytes => lines => json_io parse => calculate =>
// result line. Every line must give exactly one result line that is valid JSON with a result;
// a trajectory must have one entry per DOF and finite segments of non-negative duration within
// the DOF's jerk limit. Crashes, sanitizer reports and these checks failing are findings.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "batch.hpp"
#include "json_io.hpp"

namespace {

void check(bool condition, const char* what, const std::string& line) {
  if (condition) return;
  std::fprintf(stderr, "fuzz_batch: %s\nresult line: %s\n", what, line.c_str());
  std::abort();
}

void check_result_line(std::string_view line, const std::string& out) {
  check(out.find('\n') == std::string::npos, "result spans lines", out);
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, /*allow_exceptions=*/false);
  check(j.is_object() && j.contains("result") && j["result"].is_string(), "not a result", out);
  if (j["result"] != "ok") {
    check(j.contains("message") && j["message"].is_string(), "error without message", out);
    return;
  }
  check(j.contains("duration") && j["dofs"].is_array(), "ok without trajectory", out);
  const steady::otg_cli::ParsedProblem problem = steady::otg_cli::parse_problem(line);
  check(problem.input.has_value(), "ok for a line that does not parse", out);
  check(j["dofs"].size() == problem.input->dofs(), "not one entry per DOF", out);
  for (std::size_t k = 0; k < problem.input->dofs(); ++k) {
    const double j_max = problem.input->max_jerk[k];
    for (const auto& segment : j["dofs"][k]["segments"]) {
      check(segment.size() == 2 && segment[0].is_number() && segment[1].is_number(),
            "segment is not a pair of finite numbers", out);
      check(segment[0].get<double>() >= 0.0, "negative segment duration", out);
      check(std::abs(segment[1].get<double>()) <= j_max * (1.0 + 1e-9), "jerk above j_max", out);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A fresh pool per input: memory does not grow with the DOF counts seen across inputs.
  steady::otg_cli::GeneratorPool pool;
  std::string_view text(reinterpret_cast<const char*>(data), size);
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    const std::string_view line = text.substr(0, end);
    check_result_line(line, steady::otg_cli::solve_line(pool, line));
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return 0;
}
