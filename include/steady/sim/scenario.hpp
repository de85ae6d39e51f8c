#pragma once
// A scenario file (YAML) describes one simulated experiment: the robot and its start pose,
// the Cartesian limits, the sensors, the submodules, a sequence of tasks (per DOF: which
// submodule, its set-point, and a stop condition), the detectors and their thresholds, the
// backup strategy with its targets and limits, the faults, the duration and the outputs.
// docs/sim.md documents every field; scenarios/ holds examples.
//
// load_scenario() checks everything it can without building the simulation and throws
// ScenarioError "<file>:<line>: <field>: <what>" for the first problem.

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "steady/control/cycle_view.hpp"
#include "steady/control/detectors/amplitude.hpp"
#include "steady/control/detectors/frequency.hpp"
#include "steady/control/detectors/malfunction.hpp"
#include "steady/control/detectors/saturation.hpp"
#include "steady/control/detectors/sensor_range.hpp"
#include "steady/control/detectors/switching_rate.hpp"
#include "steady/control/detectors/workspace.hpp"
#include "steady/control/supervisor.hpp"
#include "steady/otg/limits.hpp"
#include "steady/sim/arm_description.hpp"
#include "steady/sim/faults.hpp"
#include "steady/sim/sensors.hpp"

namespace steady::sim {

class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(const std::string& file, int line, const std::string& field,
                const std::string& what);
  const std::string& file() const noexcept { return file_; }
  /// 1-based; 0 when unknown.
  int line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }

 private:
  std::string file_;
  int line_;
  std::string field_;
};

using DofValues = std::array<double, kCartesianDofs>;

/// Six equal values.
constexpr DofValues filled(double x) noexcept { return {x, x, x, x, x, x}; }
using DofFlags = std::array<bool, kCartesianDofs>;

enum class SubmoduleType { Force, Distance, VisualServo, Trajectory, Velocity };

struct SubmoduleSpec {
  std::string name;
  SubmoduleType type{SubmoduleType::Trajectory};
  DofValues gain{};                                      ///< force: [(m/s²)/N]; distance: [1/s]
  DofValues damping{};                                   ///< force: [1/s]
  DofValues direction{};                                 ///< distance: ±1
  double servo_gain{1.0};                                ///< visual servo λ [1/s]
  std::array<double, 2> desired_features{320.0, 240.0};  ///< visual servo (u*, v*) [px]
  int line{0};
};

/// One DOF's part of a task.
struct DofTaskSpec {
  std::string submodule;
  double value{0.0};         ///< force [N], distance [m], or target position
  double velocity{0.0};      ///< target or set-point velocity
  double acceleration{0.0};  ///< target acceleration
  bool relative{false};      ///< value is an offset from the start pose
};

/// A stop condition on one signal of one DOF.
struct SignalCondition {
  control::Source source{control::Source::Force};
  std::size_t dof{0};
  bool above{true};  ///< true: fires when > threshold; false: when < threshold
  double threshold{0.0};
};

struct TaskSpec {
  std::string name;
  std::array<std::optional<DofTaskSpec>, kCartesianDofs> dofs{};
  double max_duration{std::numeric_limits<double>::infinity()};
  bool when_finished{false};
  std::optional<SignalCondition> condition;
  int line{0};
};

/// A detector's configuration: the control layer's own Config of its type, as the file
/// gives it (fields not given keep the scenario defaults, docs/sim.md). The detector's
/// configure is its only validator: load_scenario configures each one and reports its error.
using DetectorConfig =
    std::variant<control::AmplitudeDetector::Config, control::FrequencyDetector::Config,
                 control::SwitchingRateDetector::Config, control::SensorRangeDetector::Config,
                 control::WorkspaceDetector::Config, control::SaturationDetector::Config,
                 control::MalfunctionDetector::Config>;

struct DetectorSpec {
  std::string name;
  DetectorConfig config{control::AmplitudeDetector::Config{}};
  DofFlags dofs{};            ///< watched DOFs (all when none listed)
  std::size_t persistent{0};  ///< wrap in Persistent(N) when > 0
  std::optional<control::Backup> backup;
  bool takes_over{true};
  int line{0};
};

/// The detector a spec describes, watching its DOFs, not yet configured (non-real-time).
std::unique_ptr<control::Detector> make_detector(const DetectorSpec& spec);

struct BackupSpec {
  control::Backup strategy{control::Backup::Velocity};
  control::TakeoverScope scope{control::TakeoverScope::All};
  bool latch{true};
  DofValues stop_velocity{};
  /// Synchronization of the backup OTGs (velocity and position); unset: the control layer's
  /// defaults (velocity: none, every DOF stops in its own minimum time; position: time).
  std::optional<otg::Synchronization> synchronization;
  DofValues safe_pose{};       ///< absolute, or offsets when safe_pose_relative
  DofFlags safe_pose_given{};  ///< DOFs not given stay at the start pose
  bool safe_pose_relative{false};
  bool acceleration_from_dynamics{true};  ///< eqn (11) at takeover
  double torque_margin{0.7};
};

struct Scenario {
  std::string file;  ///< the file it was read from
  std::string name;
  std::string description;
  double duration{1.0};  ///< simulated time [s]
  std::uint64_t seed{1};
  double cycle_time{0.001};

  std::string model_path;                         ///< resolved against the scenario file's folder
  JointVector start_joints{JointVector::Zero()};  ///< [rad]
  double joint_bandwidth_hz{20.0};

  DofValues max_velocity{}, max_acceleration{}, max_jerk{};
  /// The workspace of the commanded Cartesian positions (infinite: none): both backups, and
  /// the OTG-based task submodules, plan inside it (control::MotionLimits p_min, p_max).
  DofValues min_position{filled(-std::numeric_limits<double>::infinity())};
  DofValues max_position{filled(std::numeric_limits<double>::infinity())};

  SensorSuiteConfig sensors{};
  std::vector<SubmoduleSpec> submodules;
  std::vector<TaskSpec> tasks;
  std::vector<DetectorSpec> detectors;
  BackupSpec backup{};
  std::vector<Fault> faults;

  bool figures{true};
};

/// Reads and checks a scenario file. Throws ScenarioError.
Scenario load_scenario(const std::string& path);
/// Parses scenario text (for tests); `file` names it in errors, `folder` resolves the model.
Scenario parse_scenario(const std::string& text, const std::string& file,
                        const std::string& folder);

}  // namespace steady::sim
