#pragma once
// A complete system for the scenario and fault-injection tests: the supervisor with every
// submodule (force, distance, visual servo, trajectory) and every detector, on the
// synthetic plant. Tests change RigConfig before building.

#include <array>
#include <cstddef>
#include <limits>
#include <memory>

#include "harness.hpp"
#include "plant.hpp"
#include "steady/control/control.hpp"

namespace steady::control::testing {

struct RigConfig {
  SupervisorConfig supervisor{};
  PlantConfig plant{};
  ForceControl::Config force{};
  DistanceControl::Config distance{};
  VisualServo::Config servo{};
  FrequencyDetector::Config frequency{};
  SwitchingRateDetector::Config rate{};
  MalfunctionDetector::Config force_sensor{}, distance_sensor{}, feature_sensor{};
  WorkspaceDetector::Config workspace{};
  SaturationDetector::Config saturation{};
  SensorRangeDetector::Config force_range{};
  AmplitudeDetector::Config amplitude{};
  /// The user predicate "trigger": fires for trigger_dof from trigger_time on.
  std::size_t trigger_dof{0};
  double trigger_time{std::numeric_limits<double>::infinity()};
  bool malfunction_detectors{true};
  bool range_detector{true};
  bool frequency_detector{true};

  explicit RigConfig(std::size_t dofs) {
    supervisor.dofs = dofs;
    supervisor.cycle_time = 0.001;
    supervisor.limits.fill({0.25, 5.0, 200.0});
    plant.dofs = dofs;
    plant.cycle_time = 0.001;
    plant.u_max = PlantConfig::filled(50.0);
    // Force control, stable: ω² = gain·k_wall = 2e-3·2e4 = 40, damping ≈ 2ω.
    force.gain = PlantConfig::filled(2e-3);
    force.damping = PlantConfig::filled(12.0);
    distance.gain = PlantConfig::filled(5.0);
    distance.direction = PlantConfig::filled(1.0);
    servo.gain = 4.0;
    // Contact-force content above 10 Hz (bins of 7.8 Hz: 15.6 Hz and up) beyond 3 N.
    frequency.source = Source::Force;
    frequency.window = 320;  // 3.125 Hz bins: a 10 Hz cutoff is 3.2 bins
    frequency.cutoff = 10.0;
    frequency.threshold = PlantConfig::filled(3.0);
    // More than one sign change of the commanded velocity (beyond ±2 mm/s) in 0.1 s.
    rate.source = Source::CommandedVelocity;
    rate.dead_band = PlantConfig::filled(0.002);
    rate.window = 0.1;
    rate.max_rate = PlantConfig::filled(15.0);
    for (auto* m : {&force_sensor, &distance_sensor, &feature_sensor}) {
      m->stale_after = 0.010;
      m->stuck_after = 0.020;
    }
    force_sensor.channel = Channel::Force;
    force_sensor.max_jump = PlantConfig::filled(50.0);
    distance_sensor.channel = Channel::Distance;
    distance_sensor.max_jump = PlantConfig::filled(0.05);
    feature_sensor.channel = Channel::Feature;
    feature_sensor.max_jump = PlantConfig::filled(0.05);
    workspace.lo = PlantConfig::filled(-0.3);
    workspace.hi = PlantConfig::filled(0.3);
    workspace.predictive = true;
    saturation.effort_max = plant.u_max;
    saturation.fraction = 0.99;
    saturation.cycles = 20;
    force_range.channel = Channel::Force;
    force_range.lo = PlantConfig::filled(-5.0);
    force_range.hi = PlantConfig::filled(200.0);
    amplitude.source = Source::CommandedVelocity;
    amplitude.max = PlantConfig::filled(0.3);
  }
};

struct Rig {
  explicit Rig(const RigConfig& c)
      : config(c),
        force(c.force),
        distance(c.distance),
        servo(c.servo),
        frequency(c.frequency),
        rate(c.rate),
        force_sensor(c.force_sensor, "force_sensor"),
        distance_sensor(c.distance_sensor, "distance_sensor"),
        feature_sensor(c.feature_sensor, "feature_sensor"),
        workspace(c.workspace),
        saturation(c.saturation),
        force_range(c.force_range, "force_range"),
        amplitude(c.amplitude),
        trigger(
            [this](const CycleView& v, std::size_t k) {
              const bool on = k == config.trigger_dof && v.time >= config.trigger_time;
              return PredicateResult{on, v.time, config.trigger_time};
            },
            "trigger"),
        plant(c.plant),
        loop(supervisor, plant) {
    force_id = supervisor.add_submodule(force);
    distance_id = supervisor.add_submodule(distance);
    servo_id = supervisor.add_submodule(servo);
    follower_id = supervisor.add_submodule(follower);
    if (c.frequency_detector) supervisor.add_detector(frequency);
    supervisor.add_detector(rate);
    if (c.malfunction_detectors) {
      supervisor.add_detector(force_sensor);
      supervisor.add_detector(distance_sensor);
      supervisor.add_detector(feature_sensor);
    }
    supervisor.add_detector(workspace);
    supervisor.add_detector(saturation);
    if (c.range_detector) supervisor.add_detector(force_range);
    supervisor.add_detector(amplitude);
    supervisor.add_detector(trigger);
    supervisor.configure(c.supervisor);
    loop.forbid_jump_guards();  // built-in submodules only: their commands are jerk-bounded
  }

  bool start(std::span<const otg::State> state) { return loop.start(state); }
  bool start_at_rest() {
    std::array<otg::State, kMaxDofs> s{};
    return start({s.data(), config.supervisor.dofs});
  }
  /// Runs until every DOF of dofs is commanded at rest, at most max_cycles; returns the
  /// cycles run or -1.
  int run_until_rest(DofSet dofs, int max_cycles) {
    for (int i = 0; i < max_cycles; ++i) {
      loop.cycle();
      if (loop.at_rest(dofs)) return i + 1;
    }
    return -1;
  }

  RigConfig config;
  Supervisor supervisor;
  ForceControl force;
  DistanceControl distance;
  VisualServo servo;
  TrajectoryFollower follower;
  FrequencyDetector frequency;
  SwitchingRateDetector rate;
  MalfunctionDetector force_sensor, distance_sensor, feature_sensor;
  WorkspaceDetector workspace;
  SaturationDetector saturation;
  SensorRangeDetector force_range;
  AmplitudeDetector amplitude;
  PredicateDetector trigger;
  Plant plant;
  Loop loop;
  SubmoduleId force_id{}, distance_id{}, servo_id{}, follower_id{};
};

}  // namespace steady::control::testing
