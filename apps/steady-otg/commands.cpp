#include "commands.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "batch.hpp"
#include "json_io.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/state.hpp"

extern char** environ;

namespace steady::otg_cli {
namespace {

namespace fs = std::filesystem;

// A sampled plan longer than this many rows is refused (a larger --cycle is the remedy).
constexpr double kMaxPlanSamples = 1e7;

bool read_file(const std::string& path, std::string& text) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return false;
  std::ostringstream buffer;
  buffer << file.rdbuf();
  text = buffer.str();
  return true;
}

// Nearest-rank percentile of sorted values, q in (0, 1].
double percentile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

// Shortest text that reads back as the same double (CSV is for people and plots).
void append_shortest(std::string& out, double value) {
  char buffer[32];
  out.append(buffer, std::to_chars(buffer, buffer + sizeof(buffer), value).ptr);
}

void write_csv(const DynamicTrajectory& trajectory, double cycle_time, std::ostream& csv) {
  csv << "time";
  for (std::size_t k = 0; k < trajectory.dofs(); ++k) csv << ",p_" << k << ",v_" << k << ",a_" << k;
  csv << '\n';
  std::string row;
  const double duration = trajectory.duration();
  const auto cycles = static_cast<std::int64_t>(std::floor(duration / cycle_time));
  auto write_row = [&](double t) {
    row.clear();
    append_shortest(row, t);
    for (std::size_t k = 0; k < trajectory.dofs(); ++k) {
      const otg::State s = trajectory.at_time(k, t);
      for (double x : {s.p, s.v, s.a}) {
        row += ',';
        append_shortest(row, x);
      }
    }
    csv << row << '\n';
  };
  for (std::int64_t i = 0; i <= cycles; ++i) write_row(static_cast<double>(i) * cycle_time);
  // The final state, when the duration is not a whole number of cycles.
  if (duration - static_cast<double>(cycles) * cycle_time > 1e-9 * cycle_time) write_row(duration);
}

// The plot script: $STEADY_PLOT_SCRIPT, else the installed copy beside the executable, else the
// source tree's.
fs::path plot_script() {
  if (const char* env = std::getenv("STEADY_PLOT_SCRIPT")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / STEADY_PLOT_SCRIPT_INSTALLED;
    if (fs::exists(installed, ec)) return installed;
  }
  return STEADY_PLOT_SCRIPT_SOURCE;
}

// Runs /usr/bin/python3 plot_plan.py CSV PNG --title TITLE with the Agg backend of matplotlib.
int plot(const std::string& csv_path, const std::string& png_path, const std::string& title) {
  const std::string python = "/usr/bin/python3";
  const std::string script = plot_script().string();
  const std::string title_flag = "--title";
  std::vector<char*> argv;
  for (const std::string* s : {&python, &script, &csv_path, &png_path, &title_flag, &title}) {
    argv.push_back(const_cast<char*>(s->c_str()));
  }
  argv.push_back(nullptr);

  std::vector<std::string> env_storage{"MPLBACKEND=Agg"};
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string_view(*e).substr(0, 11) != "MPLBACKEND=") env_storage.emplace_back(*e);
  }
  std::vector<char*> envp;
  for (std::string& s : env_storage) envp.push_back(s.data());
  envp.push_back(nullptr);

  pid_t pid = 0;
  if (posix_spawn(&pid, python.c_str(), nullptr, nullptr, argv.data(), envp.data()) != 0) {
    std::cerr << "steady-otg plan: cannot run " << python << '\n';
    return 1;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "steady-otg plan: " << script << " failed\n";
    return 1;
  }
  return 0;
}

}  // namespace

int run_batch(std::istream& in, std::ostream& out) {
  GeneratorPool pool;
  std::string line;
  while (std::getline(in, line)) out << solve_line(pool, line) << '\n';
  out.flush();
  return out ? 0 : 1;
}

int run_bench(const std::string& input_path, int repeat, std::ostream& out) {
  std::ifstream file(input_path);
  if (!file) {
    std::cerr << "steady-otg bench: cannot read " << input_path << '\n';
    return 2;
  }
  // Untimed, and independent of `repeat`: parse everything, build the generators.
  struct Job {
    GeneratorPool::Workspace* workspace;
    DynamicInput input;
    double cycle_time;
  };
  GeneratorPool pool;
  std::vector<Job> jobs;
  std::size_t malformed = 0;
  std::string line;
  while (std::getline(file, line)) {
    ParsedProblem problem = parse_problem(line);
    if (!problem.input) {
      ++malformed;
      continue;
    }
    GeneratorPool::Workspace* workspace = &pool.get(problem.input->dofs());
    jobs.push_back({workspace, std::move(*problem.input), problem.cycle_time});
  }
  if (jobs.empty()) {
    std::cerr << "steady-otg bench: no problems in " << input_path << '\n';
    return 2;
  }

  // Timed: `repeat` calculations per problem, in up to five blocks of at least ten (one
  // block below twenty), a clock reading before and after each block. A problem's time is
  // the mean over all its calculations, and also the median of its blocks' means: a block
  // that the machine interrupted (a VM's steal time, a timer) then does not count, which
  // leaves the tail that the input makes.
  const int blocks = std::clamp(repeat / 10, 1, 5);
  std::vector<double> ns_per_calculation(jobs.size()), ns_block_median(jobs.size());
  std::size_t errors = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    Job& job = jobs[i];
    otg::Result result = otg::Result::Working;
    double block_ns[5];
    double total = 0.0;
    job.workspace->generator.set_cycle_time(job.cycle_time);
    for (int b = 0; b < blocks; ++b) {
      const int count = repeat / blocks + (b < repeat % blocks ? 1 : 0);
      const auto start = std::chrono::steady_clock::now();
      for (int r = 0; r < count; ++r) {
        result = job.workspace->generator.calculate(job.input, job.workspace->trajectory);
      }
      const auto stop = std::chrono::steady_clock::now();
      const double ns = std::chrono::duration<double, std::nano>(stop - start).count();
      total += ns;
      block_ns[b] = ns / count;
    }
    ns_per_calculation[i] = total / repeat;
    // Insertion sort (std::sort on five draws GCC 12's array-bounds warning).
    for (int b = 1; b < blocks; ++b) {
      for (int k = b; k > 0 && block_ns[k] < block_ns[k - 1]; --k) {
        std::swap(block_ns[k], block_ns[k - 1]);
      }
    }
    ns_block_median[i] = blocks % 2 == 1 ? block_ns[blocks / 2]
                                         : 0.5 * (block_ns[blocks / 2 - 1] + block_ns[blocks / 2]);
    if (otg::is_error(result)) ++errors;
  }

  std::sort(ns_per_calculation.begin(), ns_per_calculation.end());
  std::sort(ns_block_median.begin(), ns_block_median.end());
  out << "problems " << jobs.size() << " (malformed " << malformed << ", errors " << errors
      << "), repeat " << repeat << '\n';
  out << "median " << percentile(ns_per_calculation, 0.5) << " ns, p99 "
      << percentile(ns_per_calculation, 0.99) << " ns, worst " << ns_per_calculation.back()
      << " ns per calculation\n";
  out << "median of " << blocks << " blocks per problem: median "
      << percentile(ns_block_median, 0.5) << " ns, p99 " << percentile(ns_block_median, 0.99)
      << " ns, worst " << ns_block_median.back() << " ns per calculation\n";
  return 0;
}

int run_plan(const PlanOptions& options, std::ostream& out) {
  std::string text;
  if (!read_file(options.problem_path, text)) {
    std::cerr << "steady-otg plan: cannot read " << options.problem_path << '\n';
    return 2;
  }
  const ParsedProblem problem = parse_problem(text);
  if (!problem.input) {
    std::cerr << "steady-otg plan: " << options.problem_path << ": " << problem.error << '\n';
    return 2;
  }
  GeneratorPool pool;
  GeneratorPool::Workspace& w = pool.get(problem.input->dofs());
  w.generator.set_cycle_time(problem.cycle_time);
  const otg::Result result = w.generator.calculate(*problem.input, w.trajectory);
  if (otg::is_error(result)) {
    out << result_name(result) << ": " << w.generator.error().message << '\n';
    return 1;
  }
  const DynamicTrajectory& trajectory = w.trajectory;
  out << "ok: duration " << trajectory.duration() << " s\n";
  for (std::size_t k = 0; k < trajectory.dofs(); ++k) {
    out << "  dof " << k << ": minimum duration " << trajectory.minimum_duration(k) << " s, "
        << trajectory.profile(k).size() << " segments\n";
  }
  out.flush();  // before any message on stderr

  if (options.csv_path.empty() && options.plot_path.empty()) return 0;
  if (trajectory.duration() / options.cycle_time > kMaxPlanSamples) {
    std::cerr << "steady-otg plan: more than " << kMaxPlanSamples
              << " samples; choose a larger --cycle\n";
    return 2;
  }
  // A plot without --csv samples into a temporary file.
  const bool temporary_csv = options.csv_path.empty();
  const std::string csv_path =
      temporary_csv
          ? (fs::temp_directory_path() / ("steady-plan-" + std::to_string(getpid()) + ".csv"))
                .string()
          : options.csv_path;
  {
    std::ofstream csv(csv_path);
    write_csv(trajectory, options.cycle_time, csv);
    if (!csv) {
      std::cerr << "steady-otg plan: cannot write " << csv_path << '\n';
      return 1;
    }
  }
  int status = 0;
  if (!options.plot_path.empty()) {
    const std::string title = problem.id.is_string()
                                  ? problem.id.get<std::string>()
                                  : fs::path(options.problem_path).stem().string();
    status = plot(csv_path, options.plot_path, title);
  }
  if (temporary_csv) fs::remove(csv_path);
  return status;
}

}  // namespace steady::otg_cli
