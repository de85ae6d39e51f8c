// Randomized fault injection: seeded scenarios with random DOF counts, limits, options,
// start states, task switches at random instants, and one fault of a random kind at a
// random instant. Every cycle of every scenario is checked by the harness: continuity
// (|Δa| <= j_max·dt, p and v consistent with a), the backup's limits after a takeover, the
// same-cycle takeover of every detected DOF, a finite command. Each scenario then checks
// that the DOFs its takeover stopped are at rest.
//
//   STEADY_FAULT_COUNT=N   number of scenarios (default 10000; a campaign runs more)
//   STEADY_FAULT_SEED=S    first seed (default 1); scenario i uses seed S + i
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <random>
#include <string>

#include "rig.hpp"

namespace steady::control {
namespace {

using testing::Rig;
using testing::RigConfig;
using testing::SensorFault;

std::uint64_t env_or(const char* name, std::uint64_t fallback) {
  const char* s = std::getenv(name);
  return s != nullptr && *s != '\0' ? std::strtoull(s, nullptr, 10) : fallback;
}

enum class Fault { NaN, Stale, Freeze, Jump, WorkspaceDrift, Saturation, Predicate, kCount };

const char* to_string(Fault f) {
  static const char* const names[] = {"nan",       "stale",      "freeze",   "jump",
                                      "workspace", "saturation", "predicate"};
  return names[static_cast<int>(f)];
}

struct Outcome {
  bool took_over{false};
  bool at_rest{true};
  std::vector<std::string> failures;
};

// One scenario, fully determined by its seed.
Outcome run_scenario(std::uint64_t seed, Fault* fault_out) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<std::uint64_t>(n)); };

  const std::size_t dofs = 1 + static_cast<std::size_t>(pick(6));
  RigConfig c(dofs);
  c.plant.seed = seed;
  c.frequency.window = 160;  // 20 Hz cutoff = 3.2 bins
  c.frequency.cutoff = 20.0;
  for (std::size_t k = 0; k < dofs; ++k) {
    c.supervisor.limits[k] = {uniform(0.05, 0.4), uniform(1.0, 10.0), uniform(50.0, 1000.0)};
    c.supervisor.safe_position[k] = uniform(-0.2, 0.2);
    c.plant.surface_position[k] = uniform(0.1, 0.25);
    c.plant.feature_target[k] = uniform(-0.2, 0.2);
    c.plant.wall_position[k] = pick(3) == 0 ? uniform(0.0, 0.05) : 1e9;
  }
  const Backup backups[] = {Backup::Velocity, Backup::Position, Backup::VelocityThenPosition};
  c.supervisor.backup = backups[pick(3)];
  c.supervisor.scope = pick(2) == 0 ? TakeoverScope::Affected : TakeoverScope::All;
  c.supervisor.latch = pick(4) != 0;
  const double a_scale = uniform(0.3, 1.0);
  if (pick(2) == 0) {
    c.supervisor.takeover_limits = [a_scale](const TakeoverRequest& r,
                                             std::span<MotionLimits> limits) {
      for (std::size_t k : r.dofs) limits[k].a_max *= a_scale;
    };
  }
  const Fault fault = static_cast<Fault>(pick(static_cast<int>(Fault::kCount)));
  *fault_out = fault;
  const std::size_t victim = static_cast<std::size_t>(pick(static_cast<int>(dofs)));
  const double fault_time = uniform(0.02, 0.2);
  if (fault == Fault::Predicate) {
    c.trigger_dof = victim;
    c.trigger_time = fault_time;
  }
  auto rig = std::make_unique<Rig>(c);

  // A start in motion, within the limits.
  std::array<otg::State, kMaxDofs> start{};
  for (std::size_t k = 0; k < dofs; ++k) {
    const MotionLimits& l = c.supervisor.limits[k];
    start[k] = {uniform(-0.1, 0.1), uniform(-0.5, 0.5) * l.v_max, uniform(-0.5, 0.5) * l.a_max};
  }
  rig->start({start.data(), dofs});

  // Task switches at random instants: a random submodule per DOF.
  const auto random_primitive = [&](double duration) {
    Primitive p;
    for (std::size_t k = 0; k < dofs; ++k) {
      switch (pick(5)) {
        case 0:
          p.assign(k, rig->force_id, {uniform(1.0, 10.0), 0.0, 0.0});
          break;
        case 1:
          p.assign(k, rig->distance_id, {uniform(0.05, 0.1), 0.0, 0.0});
          break;
        case 2:
          p.assign(k, rig->servo_id);
          break;
        case 3:
          p.assign(k, rig->follower_id, {uniform(-0.2, 0.2), 0.0, 0.0});
          break;
        default:
          p.assign(k, kVelocityOtg, {0.0, uniform(-0.3, 0.3) * c.supervisor.limits[k].v_max, 0.0});
          break;
      }
    }
    p.stop.max_duration = duration;
    rig->supervisor.push_primitive(p);
  };
  const int primitives = 1 + pick(3);
  for (int i = 0; i < primitives; ++i) random_primitive(uniform(0.01, 0.15));

  // Run to the fault, inject it, run on long enough for any stop to end.
  const int fault_cycle = static_cast<int>(fault_time / c.supervisor.cycle_time);
  rig->loop.run(fault_cycle);
  const Channel channels[] = {Channel::Force, Channel::Distance, Channel::Feature};
  const Channel channel = channels[pick(3)];
  switch (fault) {
    case Fault::NaN:
      rig->plant.inject(channel, victim, SensorFault::NaN);
      break;
    case Fault::Stale:
      rig->plant.inject(channel, victim, SensorFault::Stale);
      break;
    case Fault::Freeze:
      rig->plant.inject(channel, victim, SensorFault::Freeze);
      break;
    case Fault::Jump:
      rig->plant.inject(channel, victim, SensorFault::Jump,
                        channel == Channel::Force ? 500.0 : 0.5);
      break;
    case Fault::WorkspaceDrift: {
      rig->plant.clear_faults();
      Primitive p;
      p.assign(victim, rig->servo_id);
      rig->supervisor.clear_primitives();
      rig->supervisor.push_primitive(p);
      rig->plant.set_external_force(victim, 0.0);
      // The servo chases a feature far outside the workspace (hi = 0.3).
      const_cast<testing::PlantConfig&>(rig->plant.config()).feature_target[victim] = 0.9;
      break;
    }
    case Fault::Saturation:
      rig->plant.set_external_force(victim, 3.0 * c.plant.u_max[victim]);
      break;
    case Fault::Predicate:
    case Fault::kCount:
      break;
  }
  // Slowest stop: v_max/a_min_used + a/j terms, plus detection delays (stuck 20 ms,
  // saturation 20 cycles, drift up to 2 s at the lowest v_max); bounded generously.
  const int after = fault == Fault::WorkspaceDrift ? 4000 : 1200;
  rig->loop.run(after);

  Outcome out;
  out.took_over = !rig->supervisor.taken_over().empty() ||
                  rig->loop.count(EventKind::Takeover) > 0 || rig->loop.count(EventKind::Guard) > 0;
  out.failures = rig->loop.failures();
  // DOFs stopped by the velocity backup are at rest at the end, once their stop had time:
  // from |v| <= v_max the stop lasts at most v_max/a_max + 2·a_max/j_max (a ramp in, a
  // constant part, a ramp out) with the backup's limits; doubled, plus 50 ms.
  const std::int64_t now = static_cast<std::int64_t>(rig->supervisor.cycle());
  for (std::size_t k : rig->supervisor.taken_over()) {
    const MotionLimits& l = rig->supervisor.velocity_otg().limits(k);
    const double bound = 2.0 * (l.v_max / l.a_max + 2.0 * l.a_max / l.j_max) + 0.05;
    const std::int64_t since = now - rig->loop.takeover_cycle(k);
    if (rig->loop.takeover_cycle(k) < 0 || static_cast<double>(since) * 1e-3 < bound) continue;
    if (rig->supervisor.sigma(k) == kVelocityOtg && !rig->loop.at_rest(DofSet{k}, 1e-7)) {
      out.at_rest = false;
      const otg::State& st = rig->supervisor.command()[k];
      out.failures.push_back("DOF " + std::to_string(k) +
                             " not at rest after its velocity stop: v=" + std::to_string(st.v) +
                             " a=" + std::to_string(st.a) + " target " +
                             std::to_string(rig->supervisor.velocity_otg().setpoint(k).velocity) +
                             " result " +
                             otg::to_string(rig->supervisor.velocity_otg().last_result()));
      if (std::getenv("STEADY_FAULT_DEBUG")) {
        for (const Event& e : rig->loop.events()) std::printf("%s\n", to_json_line(e).c_str());
      }
    }
  }
  return out;
}

TEST(FaultInjection, RandomScenarios) {
  const std::uint64_t count = env_or("STEADY_FAULT_COUNT", 10000);
  const std::uint64_t first = env_or("STEADY_FAULT_SEED", 1);
  std::array<std::uint64_t, static_cast<int>(Fault::kCount)> runs{}, takeovers{};
  std::uint64_t failed = 0;
  for (std::uint64_t i = 0; i < count; ++i) {
    Fault fault{};
    const Outcome o = run_scenario(first + i, &fault);
    ++runs[static_cast<int>(fault)];
    takeovers[static_cast<int>(fault)] += o.took_over ? 1 : 0;
    if (!o.failures.empty()) {
      ++failed;
      if (failed <= 5) {
        ADD_FAILURE() << "seed " << first + i << " (" << to_string(fault) << "):\n"
                      << testing::joined(o.failures);
      }
    }
  }
  EXPECT_EQ(failed, 0u) << "of " << count << " scenarios";
  // Every fault kind is meant to be caught; report how often it was (a scenario can end
  // before a slow detector fires, e.g. a stale channel the task does not read still is).
  for (int f = 0; f < static_cast<int>(Fault::kCount); ++f) {
    std::printf("  %-10s %6llu scenarios, %6llu taken over\n", to_string(static_cast<Fault>(f)),
                static_cast<unsigned long long>(runs[f]),
                static_cast<unsigned long long>(takeovers[f]));
    if (runs[f] > 20) {
      EXPECT_GE(static_cast<double>(takeovers[f]), 0.95 * static_cast<double>(runs[f]))
          << to_string(static_cast<Fault>(f));
    }
  }
}

}  // namespace
}  // namespace steady::control
