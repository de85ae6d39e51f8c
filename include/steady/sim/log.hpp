#pragma once
// What one 1 kHz cycle leaves behind, and the files a run writes:
//   log.csv       one row per cycle: time; per DOF d in x, y, z, rx, ry, rz: sigma_d,
//                 cmd_p_d, cmd_v_d, cmd_a_d, meas_p_d, meas_v_d; q_1..q_6; tau_1..tau_6;
//                 then the sensor channels as the controller saw them (ft_fx .. jt_6).
//   events.jsonl  one JSON object a line (see SimEvent).
// Numbers are written in their shortest exact form, so equal runs give equal files.

#include <array>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "steady/control/ids.hpp"
#include "steady/sim/arm_description.hpp"
#include "steady/sim/sensor_channels.hpp"

namespace steady::sim {

struct CycleRecord {
  /// Time of the cycle [s]: the sensors were read then; the command is for time + dt.
  double time{0.0};
  std::array<control::SubmoduleId, kCartesianDofs> sigma{};
  std::array<double, kCartesianDofs> cmd_p{}, cmd_v{}, cmd_a{};
  std::array<double, kCartesianDofs> meas_p{}, meas_v{};
  JointVector q{JointVector::Zero()};
  /// Applied joint torques (after the limits), at the last 10 kHz step of the cycle.
  JointVector tau{JointVector::Zero()};
  /// Largest |demanded torque| / τ_max over the cycle's 10 kHz steps, per joint.
  JointVector torque_ratio{JointVector::Zero()};
  SensorReadings sensors{};
};

/// An event of the run: the supervisor's (detection, takeover, switch, ...) and the
/// simulation's own (fault_start, fault_end, ik, takeover_limits).
struct SimEvent {
  double time{0.0};
  std::uint64_t cycle{0};
  std::string kind;
  std::string detector;  ///< detector, primitive or other source
  std::vector<std::string> dofs;
  double value{0.0};
  double threshold{0.0};
  std::string reason;
  std::string from, to;
};

/// The header line of log.csv (no newline).
std::string csv_header();
/// Writes the header and every record; names[id] is the name of submodule id.
void write_csv(std::ostream& out, const std::vector<CycleRecord>& records,
               const std::vector<std::string>& names);
/// One JSON object, no newline.
std::string to_json_line(const SimEvent& event);
void write_events(std::ostream& out, const std::vector<SimEvent>& events);

/// Shortest decimal that reads back to the same double ("nan", "inf", "-inf" otherwise).
std::string format_number(double value);

}  // namespace steady::sim
