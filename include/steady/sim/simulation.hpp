#pragma once
// One run of a scenario: the MuJoCo arm, its sensors and faults, the controller-side model,
// the 10 kHz joint controllers and the 1 kHz Cartesian switched controller (the control
// layer's Supervisor) on the six DOFs x, y, z, rx, ry, rz.
//
// One 1 kHz cycle, Simulation::step():
//   (mjData)                  => sensors, noise, faults     => (SensorReadings)
//   (q, q̇)                    => controller-side FK, J       => (measured x, ẋ)
//   (readings, x, ẋ)          => control::Signals
//   (signals)                 => Supervisor::update          => (command p, v, a; σ; events)
//   (command)                 => IK, damped least squares    => (q_cmd, q̇_cmd, q̈_cmd)
//   10 × { (q_cmd…, q, q̇)     => computed torque, limits     => (τ) => mj_step }
//   => CycleRecord
// Nothing depends on the wall clock: a scenario and a seed give the same records, bit for bit.

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "steady/sim/log.hpp"
#include "steady/sim/mujoco_arm.hpp"
#include "steady/sim/scenario.hpp"

namespace steady::sim {

struct RunOptions {
  /// false: the detectors only report (monitoring); nothing takes over.
  bool supervisor{true};
  /// Overrides the scenario's seed.
  std::optional<std::uint64_t> seed;
};

/// What a person wants to know after a run.
struct RunSummary {
  std::string scenario;
  std::uint64_t seed{0};
  bool supervisor{true};
  double simulated{0.0};     ///< [s]
  double cycle_time{0.001};  ///< [s]
  double wall_seconds{0.0};  ///< filled by the caller that timed run()

  std::optional<double> detection_time;  ///< first detection [s]
  std::string detector;                  ///< its detector
  std::vector<std::string> detection_dofs;
  double detection_value{0.0};
  double detection_threshold{0.0};
  std::optional<double> takeover_time;  ///< first takeover [s]
  std::string backup;                   ///< the submodule taken over to
  double takeover_scale{1.0};           ///< eqn (11) scale s at the takeover
  std::size_t takeover_limiting_joint{0};
  std::array<double, kCartesianDofs> takeover_a_max{};

  /// Velocity backup: first time from which every commanded |v| < 1e-6 for good.
  std::optional<double> rest_time;
  /// Per DOF, first time from which its commanded |v| < 1e-6 for good (the takeover time for
  /// a DOF at rest already), and the spread of these times over the DOFs that had to stop [s].
  std::array<std::optional<double>, kCartesianDofs> rest_time_dof{};
  double rest_spread{0.0};
  /// Position backup: per DOF, first time from which the command stays at the safe pose
  /// (the takeover time for a DOF that was there already).
  std::array<std::optional<double>, kCartesianDofs> arrival_time{};
  /// When the last DOF arrived, and the spread of the arrivals of the DOFs that had to move
  /// [s] (0 when at most one moved).
  std::optional<double> arrival;
  double arrival_spread{0.0};
  /// Largest distance of the final command from the safe pose.
  double safe_pose_error{0.0};

  /// Peaks of the command over the run, per DOF, and the limits.
  std::array<double, kCartesianDofs> peak_v{}, peak_a{}, peak_jerk{};
  std::array<double, kCartesianDofs> v_max{}, a_max{}, j_max{};
  /// Peak |v| of the measured state in the last 0.2 s of the run, per DOF.
  std::array<double, kCartesianDofs> final_measured_speed{};
  /// Largest |τ demanded| / τ_max per joint after the takeover (whole run when none).
  JointVector peak_torque_ratio{JointVector::Zero()};
  /// Cycles in which some joint torque demand exceeded its limit after the takeover.
  std::size_t saturated_cycles_after_takeover{0};
  std::size_t ik_events{0};
  std::size_t events{0};
};

class Simulation {
 public:
  /// Loads the model and builds every part. Throws std::invalid_argument or
  /// std::runtime_error naming what is wrong (a configuration the control layer rejects).
  Simulation(const Scenario& scenario, const RunOptions& options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Runs one 1 kHz cycle; false once the scenario's duration is reached.
  bool step();
  /// Runs to the end.
  void run();

  const std::vector<CycleRecord>& records() const noexcept;
  const std::vector<SimEvent>& events() const noexcept;
  /// Name of each submodule id (index = σ value).
  const std::vector<std::string>& submodule_names() const noexcept;
  /// Computed from the records and events (call after run()).
  RunSummary summary() const;
  const Scenario& scenario() const noexcept;
  /// The safe pose the position backup goes to (absolute DOF values).
  const DofValues& safe_pose() const noexcept;
  /// The start pose of the six DOFs.
  const DofValues& start_pose() const noexcept;
  /// The plant, for a view of it between cycles (the renderer reads its mjData).
  MujocoArm& plant() noexcept;
  /// Simulated time of the plant's state [s] (cycles run × cycle time).
  double time() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A one-screen text summary.
std::string format_summary(const RunSummary& summary);

}  // namespace steady::sim
