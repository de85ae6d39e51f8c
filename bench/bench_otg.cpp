// Speed of steady::otg (issues 2 and 15, "Speed" in docs/otg.md): median and p99 wall-clock
// time of
//   * one calculation from scratch for 1, 3, 6 and 7 DOFs, on seeded random full target states
//     (non-zero v and a, current and target inside the limits), a different problem each call;
//     the same for the velocity interface (1 and 6 DOFs: to a target velocity and acceleration);
//   * one per-cycle call that only samples (6 DOFs, output fed back as the next input);
//   * the backup generator's calculation at a takeover (takeover_problems): from states in
//     and beyond the limits, to rest at a pose or to zero velocity;
//   * the problems of a batch file (JSON Lines, the format of `steady-otg batch`), when
//     STEADY_BENCH_FILE names one, e.g. an oracle file unpacked:
//       zcat ../shared/oracle/velocity-1dof.jsonl.gz > /tmp/v1.jsonl
//       STEADY_BENCH_FILE=/tmp/v1.jsonl build/bench/bench_otg --benchmark_filter=file
//
//   (seed) => problems => time single calls => counters median_ns, p99_ns (over all calls),
//                                                p99_problem_ns and worst_problem_ns (over the
//                                                problems' medians: the slowest problem)
//
// The clock (steady_clock, ~30 ns per reading on a VM) costs as much as a sampling call: a
// calculation is timed alone, less the median cost of reading the clock (counter clock_ns); the
// sampling call is timed in blocks of kSampleBlock calls, and a sample is a block's mean.
// Run: build/bench/bench_otg --benchmark_counters_tabular=true   (or `make bench`)

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "steady/otg/otg.hpp"
#ifdef STEADY_BENCH_WITH_JSON
#include "json_io.hpp"
#endif

namespace {

using steady::otg::Generator;
using steady::otg::InputParameters;
using steady::otg::OutputParameters;
using steady::otg::Result;
using steady::otg::Trajectory;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kProblems = 1024;       // distinct problems, cycled through
constexpr std::size_t kMaxSamples = 1 << 22;  // per run: enough for stable percentiles
constexpr int kSampleBlock = 16;              // sampling calls per clock reading

double nanoseconds(Clock::duration d) {
  return std::chrono::duration<double, std::nano>(d).count();
}

// Median cost of two back-to-back clock readings [ns].
double clock_overhead_ns() {
  std::vector<double> ns(10001);
  for (double& x : ns) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    x = nanoseconds(t1 - t0);
  }
  std::nth_element(ns.begin(), ns.begin() + ns.size() / 2, ns.end());
  return ns[ns.size() / 2];
}

// The q-quantile of sorted values (nearest rank).
double percentile(const std::vector<double>& sorted, double q) {
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

// Per-call times of one run; reported as counters.
class Samples {
 public:
  explicit Samples(benchmark::IterationCount iterations) {
    ns_.reserve(std::min<std::size_t>(static_cast<std::size_t>(iterations), kMaxSamples));
  }
  void add(double ns) {
    if (ns_.size() < kMaxSamples) ns_.push_back(ns);
  }
  // median_ns, p99_ns: over all calls. With problems > 0 (sample i timed problem
  // i % problems), also p99_problem_ns and worst_problem_ns: the 99th percentile and the
  // maximum over the problems of each one's median time, the tail that the input makes,
  // without the machine's interruptions.
  void report(benchmark::State& state, std::size_t problems = 0) {
    if (ns_.empty()) return;
    if (problems > 0 && ns_.size() >= 8 * problems) {
      std::vector<double> medians(problems);
      std::vector<double> own;
      for (std::size_t k = 0; k < problems; ++k) {
        own.clear();
        for (std::size_t i = k; i < ns_.size(); i += problems) own.push_back(ns_[i]);
        std::nth_element(own.begin(), own.begin() + own.size() / 2, own.end());
        medians[k] = own[own.size() / 2];
      }
      std::sort(medians.begin(), medians.end());
      state.counters["p99_problem_ns"] = percentile(medians, 0.99);
      state.counters["worst_problem_ns"] = medians.back();
    }
    std::sort(ns_.begin(), ns_.end());
    state.counters["median_ns"] = percentile(ns_, 0.5);
    state.counters["p99_ns"] = percentile(ns_, 0.99);
  }

 private:
  std::vector<double> ns_;
};

// One DOF's random problem: limits, then a current and a target state (p, v, a all non-zero)
// from which the limits can be held: |a| <= a_max and no unavoidable velocity overshoot
// (v + a|a| / (2 j_max) within [-v_max, v_max]); the same holds for the target, looked at
// backwards in time.
struct DofDraw {
  double p0, v0, a0, pf, vf, af, v_max, a_max, j_max;
};

DofDraw draw_dof(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> limit(0.5, 8.0);
  std::normal_distribution<double> position(0.0, 2.0);
  DofDraw d{};
  d.v_max = limit(rng);
  d.a_max = limit(rng);
  d.j_max = 5.0 * limit(rng);
  auto holdable = [&d](double v, double a) {
    return std::abs(a) <= d.a_max && std::abs(v + a * std::abs(a) / (2.0 * d.j_max)) <= d.v_max;
  };
  do {
    d.v0 = 0.9 * d.v_max * u(rng);
    d.a0 = 0.9 * d.a_max * u(rng);
  } while (!holdable(d.v0, d.a0));
  do {
    d.vf = 0.6 * d.v_max * u(rng);
    d.af = 0.6 * d.a_max * u(rng);
  } while (!holdable(d.vf, -d.af));
  d.p0 = position(rng);
  d.pf = position(rng);
  return d;
}

template <std::size_t N>
std::vector<InputParameters<N>> random_problems(std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::vector<InputParameters<N>> out(count);
  for (InputParameters<N>& in : out) {
    for (std::size_t k = 0; k < N; ++k) {
      const DofDraw d = draw_dof(rng);
      in.current_position[k] = d.p0;
      in.current_velocity[k] = d.v0;
      in.current_acceleration[k] = d.a0;
      in.target_position[k] = d.pf;
      in.target_velocity[k] = d.vf;
      in.target_acceleration[k] = d.af;
      in.max_velocity[k] = d.v_max;
      in.max_acceleration[k] = d.a_max;
      in.max_jerk[k] = d.j_max;
    }
  }
  return out;
}

// The backup generator's problems at a takeover (design.md, control): the state a sensor
// controller left, anywhere within 1.5 times the limits, so that about half the DOFs start
// outside them or with an unavoidable velocity overshoot (the brake), taken to rest at a safe
// pose (position interface) or to zero velocity (velocity interface).
template <std::size_t N>
std::vector<InputParameters<N>> takeover_problems(std::size_t count, unsigned seed,
                                                  steady::otg::Interface interface) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  std::vector<InputParameters<N>> out = random_problems<N>(count, seed);
  for (InputParameters<N>& in : out) {
    for (std::size_t k = 0; k < N; ++k) {
      in.current_velocity[k] = in.max_velocity[k] * u(rng);
      in.current_acceleration[k] = in.max_acceleration[k] * u(rng);
      in.target_velocity[k] = 0.0;
      in.target_acceleration[k] = 0.0;
      in.interface[k] = interface;
    }
  }
  return out;
}

// The same draws for the velocity interface: to the target's velocity and acceleration.
template <std::size_t N>
std::vector<InputParameters<N>> random_velocity_problems(std::size_t count, unsigned seed) {
  std::vector<InputParameters<N>> out = random_problems<N>(count, seed);
  for (InputParameters<N>& in : out) {
    for (std::size_t k = 0; k < N; ++k) in.interface[k] = steady::otg::Interface::Velocity;
  }
  return out;
}

// One timed calculate() (the clock's own cost taken off), recorded as the iteration's time and
// a sample; 1 when it ended in an error.
template <class G, class I, class T>
std::size_t timed_calculation(benchmark::State& state, Samples& samples, double clock_ns,
                              G& generator, const I& input, T& trajectory) {
  const auto t0 = Clock::now();
  const Result result = generator.calculate(input, trajectory);
  const auto t1 = Clock::now();
  benchmark::DoNotOptimize(result);
  const double ns = std::max(0.0, nanoseconds(t1 - t0) - clock_ns);
  state.SetIterationTime(ns * 1e-9);
  samples.add(ns);
  return steady::otg::is_error(result) ? 1 : 0;
}

template <std::size_t N>
void time_calculations(benchmark::State& state, const std::vector<InputParameters<N>>& problems) {
  Generator<N> otg{0.001};
  Trajectory<N> trajectory;
  const double clock_ns = clock_overhead_ns();
  Samples samples(state.max_iterations);
  std::size_t i = 0;
  std::size_t errors = 0;
  for (auto _ : state) {
    const InputParameters<N>& input = problems[i++ % problems.size()];
    errors += timed_calculation(state, samples, clock_ns, otg, input, trajectory);
  }
  samples.report(state, problems.size());
  state.counters["clock_ns"] = clock_ns;
  state.counters["errors"] = static_cast<double>(errors);
}

template <std::size_t N>
void calculate(benchmark::State& state) {
  time_calculations<N>(state, random_problems<N>(kProblems, 1000 + N));
}

template <std::size_t N>
void calculate_velocity(benchmark::State& state) {
  time_calculations<N>(state, random_velocity_problems<N>(kProblems, 2000 + N));
}

template <std::size_t N, steady::otg::Interface I>
void takeover(benchmark::State& state) {
  time_calculations<N>(state, takeover_problems<N>(kProblems, 3000 + N, I));
}

// A 6-DOF motion far longer than any run (~1e5 s or more), followed cycle by cycle.
void sample(benchmark::State& state) {
  InputParameters<6> input = random_problems<6>(1, 7).front();
  for (std::size_t k = 0; k < 6; ++k) input.target_position[k] = 1e6 * (k % 2 == 0 ? 1 : -1);
  Generator<6> otg{0.001};
  OutputParameters<6> output;
  if (steady::otg::is_error(otg.update(input, output))) {
    state.SkipWithError(otg.error().message);
    return;
  }
  Samples samples(state.max_iterations);
  std::size_t recalculations = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int b = 0; b < kSampleBlock; ++b) {
      output.pass_to_input(input);
      benchmark::DoNotOptimize(otg.update(input, output));
      recalculations += output.new_calculation ? 1 : 0;
    }
    const auto t1 = Clock::now();
    const double ns = nanoseconds(t1 - t0) / kSampleBlock;
    state.SetIterationTime(ns * 1e-9);
    samples.add(ns);
  }
  state.SetItemsProcessed(state.iterations() * kSampleBlock);
  samples.report(state);
  // Must stay 0: feeding the output back is not a change of input.
  state.counters["recalculations"] = static_cast<double>(recalculations);
}

// What a control loop pays per cycle when its input changes every cycle (a target that a
// sensor moves, re-planning from the last output): update() with a new problem each call,
// which recomputes, reads the clock twice for output.calculation_duration_us, and samples.
// Timed in blocks of 16 calls, so the benchmark's own clock reads count for little.
template <std::size_t N>
void update_changed(benchmark::State& state) {
  const std::vector<InputParameters<N>> problems = random_problems<N>(kProblems, 1000 + N);
  Generator<N> otg{0.001};
  OutputParameters<N> output;
  Samples samples(state.max_iterations);
  std::size_t i = 0;
  std::size_t recalculations = 0, calls = 0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int b = 0; b < kSampleBlock; ++b) {
      benchmark::DoNotOptimize(otg.update(problems[i++ % kProblems], output));
      recalculations += output.new_calculation ? 1 : 0;
    }
    const auto t1 = Clock::now();
    calls += kSampleBlock;
    const double ns = nanoseconds(t1 - t0) / kSampleBlock;
    state.SetIterationTime(ns * 1e-9);
    samples.add(ns);
  }
  state.SetItemsProcessed(state.iterations() * kSampleBlock);
  samples.report(state);
  // Must equal the calls: every input differs from the one before.
  state.counters["recalculated"] = calls > 0 ? static_cast<double>(recalculations) / calls : 0.0;
}

BENCHMARK(calculate<1>)->Name("calculate/1dof")->UseManualTime();
BENCHMARK(calculate<3>)->Name("calculate/3dof")->UseManualTime();
BENCHMARK(calculate<6>)->Name("calculate/6dof")->UseManualTime();
BENCHMARK(calculate<7>)->Name("calculate/7dof")->UseManualTime();
BENCHMARK(calculate_velocity<1>)->Name("calculate velocity/1dof")->UseManualTime();
BENCHMARK(calculate_velocity<6>)->Name("calculate velocity/6dof")->UseManualTime();
BENCHMARK(takeover<1, steady::otg::Interface::Position>)
    ->Name("takeover/1dof to rest at a pose")
    ->UseManualTime();
BENCHMARK(takeover<6, steady::otg::Interface::Position>)
    ->Name("takeover/6dof to rest at a pose")
    ->UseManualTime();
BENCHMARK(takeover<1, steady::otg::Interface::Velocity>)
    ->Name("takeover/1dof to zero velocity")
    ->UseManualTime();
BENCHMARK(takeover<6, steady::otg::Interface::Velocity>)
    ->Name("takeover/6dof to zero velocity")
    ->UseManualTime();
BENCHMARK(sample)->Name("sample/6dof (per call, blocks of 16)")->UseManualTime();
BENCHMARK(update_changed<1>)
    ->Name("update/1dof new input (per call, blocks of 16)")
    ->UseManualTime();
BENCHMARK(update_changed<6>)
    ->Name("update/6dof new input (per call, blocks of 16)")
    ->UseManualTime();

#ifdef STEADY_BENCH_WITH_JSON
// The problems of a batch file (one a line; malformed lines are skipped), each with a generator
// of its size. Every call times the next problem, so a problem's median is over its
// iterations / problems calls.
struct FileProblems {
  std::vector<steady::otg_cli::DynamicInput> inputs;
  std::vector<double> cycle_times;  // the generator's, per problem ("cycle_time")
  std::size_t malformed{0};
};

FileProblems read_batch_file(const std::string& path) {
  FileProblems out;
  std::ifstream file(path);
  std::string line;
  while (std::getline(file, line)) {
    steady::otg_cli::ParsedProblem problem = steady::otg_cli::parse_problem(line);
    if (problem.input) {
      out.inputs.push_back(std::move(*problem.input));
      out.cycle_times.push_back(problem.cycle_time);
    } else {
      ++out.malformed;
    }
  }
  return out;
}

void time_file(benchmark::State& state, const FileProblems& file) {
  // One generator per DOF count, built before timing.
  std::deque<Generator<0>> generators;
  std::deque<Trajectory<0>> trajectories;
  std::vector<std::size_t> which(file.inputs.size());
  std::vector<std::size_t> sizes;
  for (std::size_t i = 0; i < file.inputs.size(); ++i) {
    const std::size_t n = file.inputs[i].current_position.size();
    const auto found = std::find(sizes.begin(), sizes.end(), n);
    which[i] = static_cast<std::size_t>(found - sizes.begin());
    if (found == sizes.end()) {
      sizes.push_back(n);
      generators.emplace_back(n, 0.001);
      trajectories.emplace_back(n);
    }
  }
  const double clock_ns = clock_overhead_ns();
  Samples samples(state.max_iterations);
  std::size_t i = 0, errors = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % file.inputs.size();
    generators[which[k]].set_cycle_time(file.cycle_times[k]);  // untimed
    errors += timed_calculation(state, samples, clock_ns, generators[which[k]], file.inputs[k],
                                trajectories[which[k]]);
  }
  samples.report(state, file.inputs.size());
  state.counters["clock_ns"] = clock_ns;
  state.counters["errors"] = static_cast<double>(errors);
  state.counters["malformed"] = static_cast<double>(file.malformed);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
#ifdef STEADY_BENCH_WITH_JSON
  static FileProblems file;  // outlives the run
  if (const char* path = std::getenv("STEADY_BENCH_FILE")) {
    file = read_batch_file(path);
    if (file.inputs.empty()) {
      std::cerr << "bench_otg: no problems in STEADY_BENCH_FILE=" << path << '\n';
      return 2;
    }
    // Every problem timed often enough for its median (and so the worst problem's).
    const auto iterations = static_cast<benchmark::IterationCount>(
        std::min<std::size_t>(kMaxSamples, 21 * file.inputs.size()));
    benchmark::RegisterBenchmark((std::string("file/") + path).c_str(),
                                 [](benchmark::State& state) { time_file(state, file); })
        ->Iterations(iterations)
        ->UseManualTime();
  }
#endif
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
