// steady_otg_check CASES RESULTS [--duration-tol X] [--final-tol X] [--limit-tol X] [--show N]
//
// The C++ stand-in for ../shared/tools/verify_otg.py (used when ../shared is absent): reads
// the cases and the results `steady-otg batch` wrote for them (JSON Lines, matched by id;
// .gz files are read through gzip -dc), checks every result with the independent checker
// and prints a summary. Exit status 0 when every case passes, 1 otherwise, 2 on unusable
// input.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "checker.hpp"

namespace {

using steady::otg::testing::CheckOptions;
using steady::otg::testing::OracleCase;
using steady::otg::testing::OracleResult;

/// Reads the non-empty lines of a file (gzip-compressed when the name ends in .gz).
bool read_lines(const std::string& path, std::vector<std::string>& lines) {
  const bool gz = path.size() > 3 && path.compare(path.size() - 3, 3, ".gz") == 0;
  FILE* f = nullptr;
  if (gz) {
    const std::string command = "gzip -dc '" + path + "'";
    f = popen(command.c_str(), "r");
  } else {
    f = std::fopen(path.c_str(), "r");
  }
  if (f == nullptr) return false;
  std::string line;
  char buffer[65536];
  while (std::fgets(buffer, sizeof buffer, f) != nullptr) {
    line += buffer;
    if (!line.empty() && line.back() == '\n') {
      line.pop_back();
      if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
      line.clear();
    }
  }
  if (line.find_first_not_of(" \t\r\n") != std::string::npos) lines.push_back(line);
  const int status = gz ? pclose(f) : std::fclose(f);
  return status == 0;
}

int usage() {
  std::fprintf(stderr,
               "usage: steady_otg_check CASES RESULTS [--duration-tol X] [--final-tol X] "
               "[--limit-tol X] [--show N] [--sync-velocity-dofs]\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  CheckOptions options;
  double duration_tol = 1e-8;
  int show = 10;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](double& out) {
      if (i + 1 >= argc) return false;
      out = std::strtod(argv[++i], nullptr);
      return true;
    };
    double x = 0.0;
    if (arg == "--duration-tol") {
      if (!value(duration_tol)) return usage();
    } else if (arg == "--final-tol") {
      if (!value(x)) return usage();
      options.final_pv_tol = options.final_a_tol = x;
    } else if (arg == "--limit-tol") {
      if (!value(options.limit_tol)) return usage();
    } else if (arg == "--show") {
      if (!value(x)) return usage();
      show = static_cast<int>(x);
    } else if (arg == "--sync-velocity-dofs") {
      options.sync_velocity_dofs = true;
    } else if (arg.rfind("--", 0) == 0) {
      return usage();
    } else {
      files.push_back(arg);
    }
  }
  if (files.size() != 2) return usage();

  std::vector<std::string> case_lines, result_lines;
  if (!read_lines(files[0], case_lines)) {
    std::fprintf(stderr, "%s: cannot read\n", files[0].c_str());
    return 2;
  }
  if (!read_lines(files[1], result_lines)) {
    std::fprintf(stderr, "%s: cannot read\n", files[1].c_str());
    return 2;
  }
  std::map<std::string, OracleResult> results;
  for (std::size_t n = 0; n < result_lines.size(); ++n) {
    OracleResult r;
    std::string error;
    if (!steady::otg::testing::parse_result(result_lines[n], r, error)) {
      std::fprintf(stderr, "%s:%zu: %s\n", files[1].c_str(), n + 1, error.c_str());
      return 2;
    }
    std::string id = r.id;
    results.emplace(std::move(id), std::move(r));
  }

  std::size_t ok = 0, failed = 0, missing = 0, expected_errors = 0, slower = 0, faster = 0;
  std::size_t undecided = 0;  // errors where "expected_result" is "ok_or_error"
  std::size_t bad = 0;
  double worst_gap = 0.0, worst_final = 0.0;
  for (std::size_t n = 0; n < case_lines.size(); ++n) {
    OracleCase c;
    std::string error;
    if (!steady::otg::testing::parse_case(case_lines[n], c, error)) {
      std::fprintf(stderr, "%s:%zu: %s\n", files[0].c_str(), n + 1, error.c_str());
      return 2;
    }
    const auto it = results.find(c.id);
    const OracleResult* r = it == results.end() ? nullptr : &it->second;
    if (r == nullptr)
      ++missing;
    else if (c.expect_error)
      ++expected_errors;
    else if (r->result == "ok")
      ++ok;
    else if (c.error_allowed)
      ++undecided;
    else
      ++failed;
    const auto verdict = steady::otg::testing::check_oracle_case(c, r, duration_tol, options);
    worst_final = std::max(worst_final, verdict.report.worst_final_error);
    if (verdict.gap) {
      worst_gap = std::max(worst_gap, *verdict.gap);
      if (*verdict.gap > duration_tol) ++slower;
      if (*verdict.gap < -duration_tol) ++faster;
    }
    if (!verdict.report.ok()) {
      ++bad;
      if (static_cast<int>(bad) <= show) {
        std::printf("case %s:\n%s", c.id.c_str(), verdict.report.str().c_str());
      }
    }
  }
  std::printf(
      "cases %zu: ok %zu, failed %zu, missing %zu, expected errors %zu, slower than "
      "reference %zu, faster than reference %zu, worst relative duration gap %.3g, "
      "worst final error %.3g, errors where feasibility is undecided %zu\n",
      case_lines.size(), ok, failed, missing, expected_errors, slower, faster, worst_gap,
      worst_final, undecided);
  std::printf("%zu passed, %zu failed\n", case_lines.size() - bad, bad);
  return bad == 0 ? 0 : 1;
}
