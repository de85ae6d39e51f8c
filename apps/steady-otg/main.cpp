// steady-otg: plan one trajectory, solve a batch of problems, or time the generator.
//
//   steady-otg batch [--input F] [--output F]
//   steady-otg bench --input F [--repeat R]
//   steady-otg plan F.json [--cycle 0.001] [--csv out.csv] [--plot out.png]

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <string>

#include "commands.hpp"

namespace {

int batch(const std::string& input_path, const std::string& output_path) {
  std::ifstream input_file;
  std::ofstream output_file;
  if (!input_path.empty() && input_path != "-") {
    input_file.open(input_path);
    if (!input_file) {
      std::cerr << "steady-otg batch: cannot read " << input_path << '\n';
      return 2;
    }
  }
  if (!output_path.empty() && output_path != "-") {
    output_file.open(output_path);
    if (!output_file) {
      std::cerr << "steady-otg batch: cannot write " << output_path << '\n';
      return 2;
    }
  }
  std::istream& in = input_file.is_open() ? static_cast<std::istream&>(input_file) : std::cin;
  std::ostream& out = output_file.is_open() ? static_cast<std::ostream&>(output_file) : std::cout;
  return steady::otg_cli::run_batch(in, out);
}

}  // namespace

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  CLI::App app{"steady-otg: time-optimal jerk-limited trajectories (steady::otg)"};
  app.require_subcommand(1);

  std::string batch_input, batch_output;
  CLI::App* batch_cmd =
      app.add_subcommand("batch", "Solve JSON Lines problems: one result line per input line");
  batch_cmd->add_option("--input", batch_input,
                        "Problems, one JSON object a line (default: stdin)");
  batch_cmd->add_option("--output", batch_output, "Results (default: stdout)");

  std::string bench_input;
  int repeat = 1;
  CLI::App* bench_cmd =
      app.add_subcommand("bench", "Time the calculations of a batch file: median and p99 [ns]");
  bench_cmd->add_option("--input", bench_input, "Problems in the batch format")
      ->required()
      ->check(CLI::ExistingFile);
  bench_cmd->add_option("--repeat", repeat, "Calculations per problem")
      ->check(CLI::Range(1, 1000000000));

  steady::otg_cli::PlanOptions plan;
  CLI::App* plan_cmd =
      app.add_subcommand("plan", "Plan one problem, sample it every cycle, write CSV and a figure");
  plan_cmd->add_option("problem", plan.problem_path, "One problem in the batch format (JSON)")
      ->required()
      ->check(CLI::ExistingFile);
  plan_cmd->add_option("--cycle", plan.cycle_time, "Sampling period [s]")
      ->check(CLI::PositiveNumber);
  plan_cmd->add_option("--csv", plan.csv_path, "Samples: time, then p_k, v_k, a_k per DOF k");
  plan_cmd->add_option("--plot", plan.plot_path, "Figure of p, v, a over time (PNG, matplotlib)");

  CLI11_PARSE(app, argc, argv);

  if (*batch_cmd) return batch(batch_input, batch_output);
  if (*bench_cmd) return steady::otg_cli::run_bench(bench_input, repeat, std::cout);
  return steady::otg_cli::run_plan(plan, std::cout);
}
