// One supervisor cycle for 6 DOFs with every detector enabled, in steady state and in the
// takeover cycle. Each iteration times exactly one Supervisor::update (manual timing); the
// per-cycle times are collected and reported as median and p99 counters [ns].
//
//   bench_control --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "steady/control/control.hpp"

namespace {

using namespace steady::control;
using steady::otg::State;

constexpr std::size_t kDofs = 6;
constexpr double kDt = 0.001;

std::array<double, kMaxDofs> filled(double x) {
  std::array<double, kMaxDofs> a{};
  a.fill(x);
  return a;
}

// The system of the paper's experiments in miniature: force control on two DOFs, distance
// control on one, visual servoing on three; every kind of detector watching all six.
struct System {
  Supervisor supervisor;
  ForceControl force{{filled(2e-3), filled(12.0)}};
  DistanceControl distance{{filled(5.0), filled(1.0)}};
  VisualServo servo{{}};
  SwitchingRateDetector rate{{Source::CommandedVelocity, filled(0.002), 0.1, filled(15.0)}};
  AmplitudeDetector amplitude{{Source::CommandedVelocity, filled(0.3)}};
  FrequencyDetector frequency{{Source::Force, 64, 50.0, filled(3.0)}};  // 3.2 bins
  SensorRangeDetector range{{Channel::Force, filled(-5.0), filled(200.0)}};
  WorkspaceDetector workspace{{Source::CommandedPosition, filled(-0.3), filled(0.3), 0.0, true}};
  SaturationDetector saturation{{filled(50.0), 0.99, 20}};
  MalfunctionDetector force_sensor{{Channel::Force, 0.01, false, 0.02, filled(50.0)},
                                   "force_sensor"};
  MalfunctionDetector distance_sensor{{Channel::Distance, 0.01, false, 0.02, filled(0.05)},
                                      "distance_sensor"};
  MalfunctionDetector feature_sensor{{Channel::Feature, 0.01, false, 0.02, filled(0.05)},
                                     "feature_sensor"};
  bool fire{false};
  PredicateDetector trigger{[this](const CycleView&, std::size_t) {
                              return PredicateResult{fire, 1.0, 0.5};
                            },
                            "trigger"};
  AmplitudeDetector effort_high{{Source::Effort, filled(45.0)}, "effort_high"};
  Persistent effort_persistent{effort_high, 10};
  AmplitudeDetector force_high{{Source::Force, filled(150.0)}, "force_high"};
  AnyOf combined{{&effort_persistent, &force_high}, "combined"};
  Signals signals{};
  SubmoduleId force_id{}, distance_id{}, servo_id{};
  std::uint64_t n{0};

  System() {
    force_id = supervisor.add_submodule(force);
    distance_id = supervisor.add_submodule(distance);
    servo_id = supervisor.add_submodule(servo);
    for (Detector* d : std::initializer_list<Detector*>{
             &rate, &amplitude, &frequency, &range, &workspace, &saturation, &force_sensor,
             &distance_sensor, &feature_sensor, &trigger, &combined}) {
      supervisor.add_detector(*d);
    }
    SupervisorConfig c;
    c.dofs = kDofs;
    c.cycle_time = kDt;
    c.limits.fill({0.25, 5.0, 200.0});
    c.scope = TakeoverScope::All;
    c.takeover_limits = [](const TakeoverRequest& r, std::span<MotionLimits> l) {
      for (std::size_t k : r.dofs) l[k].a_max *= 0.8;
    };
    supervisor.configure(c);
    signals.dofs = kDofs;
    signals.features = kDofs;
  }

  // Sensor readings of an ideal plant that follows the command: on the force-controlled
  // DOFs a spring contact at p = 0 (2e4 N/m, 10 N of preload), elsewhere no contact; a
  // surface at 0.2 m; an image feature at p = 0.01; plus a small wiggle so that no sensor
  // looks stuck.
  void read() {
    ++n;
    signals.time = static_cast<double>(n) * kDt;
    const double wiggle = 1e-3 * std::sin(0.37 * static_cast<double>(n));
    for (std::size_t k = 0; k < kDofs; ++k) {
      const State& s = supervisor.command()[k];
      signals.sample(Channel::Force, k, (k < 2 ? 10.0 + 2e4 * s.p : 0.0) + wiggle);
      signals.sample(Channel::Distance, k, 0.2 - s.p + 1e-3 * wiggle);
      signals.sample(Channel::Feature, k, s.p - 0.01 + 1e-3 * wiggle);
      signals.sample(Channel::MeasuredPosition, k, s.p + 1e-6 * wiggle);
      signals.sample(Channel::MeasuredVelocity, k, s.v + 1e-6 * wiggle);
      signals.sample(Channel::Effort, k, 5.0 + wiggle);
    }
  }

  void start() {
    std::array<State, kDofs> state{};
    fire = false;
    read();
    supervisor.activate(state, signals);
    Primitive p;
    p.assign(0, force_id, {10.0, 0.0, 0.0});
    p.assign(1, force_id, {10.0, 0.0, 0.0});
    p.assign(2, distance_id, {0.1, 0.0, 0.0});
    for (std::size_t k = 3; k < kDofs; ++k) p.assign(k, servo_id);
    supervisor.push_primitive(p);
  }

  void drain() {
    Event e;
    while (supervisor.events().pop(e)) {
    }
  }
};

double timed_update(System& s) {
  const auto t0 = std::chrono::steady_clock::now();
  const Status status = s.supervisor.update(s.signals, kDt);
  const auto t1 = std::chrono::steady_clock::now();
  benchmark::DoNotOptimize(status);
  return std::chrono::duration<double>(t1 - t0).count();
}

void report(benchmark::State& state, std::vector<double>& samples) {
  if (samples.empty()) return;
  std::sort(samples.begin(), samples.end());
  const auto at = [&](double q) {
    return samples[std::min(samples.size() - 1,
                            static_cast<std::size_t>(q * static_cast<double>(samples.size())))];
  };
  state.counters["median_ns"] = at(0.5) * 1e9;
  state.counters["p99_ns"] = at(0.99) * 1e9;
}

// Closed-loop submodules drive all six DOFs; every detector evaluates; nothing fires.
void BM_SupervisorCycle_SteadyState(benchmark::State& state) {
  auto s = std::make_unique<System>();
  s->start();
  for (int i = 0; i < 200; ++i) {
    s->read();
    s->supervisor.update(s->signals, kDt);
  }
  std::vector<double> samples;
  samples.reserve(1 << 20);
  for (auto _ : state) {
    s->read();
    const double t = timed_update(*s);
    state.SetIterationTime(t);
    if (samples.size() < samples.capacity()) samples.push_back(t);
    if (s->n % 512 == 0) s->drain();
  }
  if (!s->supervisor.taken_over().empty()) {
    Event e;
    s->supervisor.events().pop(e);
    state.SkipWithError("a detector fired in steady state");
  }
  report(state, samples);
}
BENCHMARK(BM_SupervisorCycle_SteadyState)->UseManualTime()->Iterations(200000);

// The cycle in which a detector fires: all six DOFs switch to the velocity OTG (scope All),
// the takeover-limits callback runs, the OTG plans six stops from the last command.
void BM_SupervisorCycle_Takeover(benchmark::State& state) {
  auto s = std::make_unique<System>();
  std::vector<double> samples;
  samples.reserve(1 << 16);
  for (auto _ : state) {
    s->start();
    for (int i = 0; i < 30; ++i) {  // into motion under the closed-loop submodules
      s->read();
      s->supervisor.update(s->signals, kDt);
    }
    s->fire = true;
    s->read();
    const double t = timed_update(*s);
    state.SetIterationTime(t);
    if (s->supervisor.last_takeover().count() != kDofs) state.SkipWithError("no takeover");
    if (samples.size() < samples.capacity()) samples.push_back(t);
    s->drain();
  }
  report(state, samples);
}
BENCHMARK(BM_SupervisorCycle_Takeover)->UseManualTime()->Iterations(20000);

}  // namespace

BENCHMARK_MAIN();
