#pragma once
// Events of the switched system: every detection and every switch. The supervisor pushes
// them into a fixed-capacity SPSC ring during update(); a non-real-time thread drains them
// and may export them as JSON Lines, one object a line:
//   {"cycle": 812, "time": 0.812, "kind": "detection", "dofs": [0, 2],
//    "detector": "frequency", "reason": "", "value": 0.31, "threshold": 0.2,
//    "from": "force_control", "to": "velocity_otg"}

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>

#include "steady/control/capacity.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/fixed_name.hpp"
#include "steady/control/ids.hpp"
#include "steady/control/spsc_ring.hpp"

namespace steady::control {

enum class EventKind : std::uint8_t {
  Detection,          ///< a detector fired for DOFs that were quiet (rising edge)
  Takeover,           ///< DOFs switched to a backup because of a detection
  Escalation,         ///< DOFs switched from the velocity to the position backup
  Switch,             ///< DOFs switched by the task layer (a primitive)
  Release,            ///< DOFs returned from a backup to the task's submodule
  Reset,              ///< the latch was cleared
  PrimitiveStarted,   ///< a manipulation primitive was applied
  PrimitiveDone,      ///< its stop condition held
  PrimitiveRejected,  ///< it named a latched DOF or an unknown submodule; not applied
  Guard,              ///< a submodule's command was not finite or jumped; DOFs taken over
  LimitsRejected,     ///< the takeover-limits callback gave invalid limits; configured used
  SubmoduleError,     ///< a submodule reported an error (it commanded a safe stop)
};

/// Stable lower-case name ("detection", "takeover", ...).
const char* to_string(EventKind kind) noexcept;

struct Event {
  EventKind kind{EventKind::Detection};
  std::uint64_t cycle{0};
  /// Supervisor time of the cycle [s].
  double time{0.0};
  DofSet dofs{};
  /// Detector (Detection, Takeover), primitive name, or submodule (SubmoduleError).
  FixedName detector{};
  /// Detector-specific reason ("nan", "stale", ...) or "".
  const char* reason{""};
  /// The value that crossed and its threshold (first DOF of dofs), else 0.
  double value{0.0};
  double threshold{0.0};
  /// Submodule before and after a switch (empty when no switch).
  FixedName from{};
  FixedName to{};
};

using EventQueue = SpscRing<Event, kEventCapacity>;

/// One JSON object, no newline (non-real-time: allocates).
std::string to_json_line(const Event& event);
/// Pops every waiting event and writes it as a JSON line; returns how many (non-real-time).
std::size_t drain_json_lines(EventQueue& queue, std::ostream& out);

}  // namespace steady::control
