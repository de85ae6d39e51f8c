#pragma once
// The subcommands of steady-otg. Each returns the process exit code.

#include <iosfwd>
#include <string>

namespace steady::otg_cli {

/// `batch`: one result line per problem line, in order (design.md, "Contract: steady-otg batch").
int run_batch(std::istream& in, std::ostream& out);

/// `bench`: reads every problem once, then times `repeat` calculations of each; prints the
/// median and p99 time per calculation [ns] (design.md, "Contract: steady-otg bench").
int run_bench(const std::string& input_path, int repeat, std::ostream& out);

/// What `plan` writes besides its summary.
struct PlanOptions {
  std::string problem_path;
  double cycle_time{0.001};
  std::string csv_path;   ///< empty: no CSV (unless a plot needs one)
  std::string plot_path;  ///< empty: no figure
};

/// `plan`: one problem, sampled every cycle: a summary on `out`, the samples as CSV
/// (time, then p_k, v_k, a_k per DOF k) and a figure of p, v, a over time.
int run_plan(const PlanOptions& options, std::ostream& out);

}  // namespace steady::otg_cli
