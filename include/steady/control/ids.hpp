#pragma once
// Indices the supervisor hands out for its submodules and detectors.

#include <cstdint>

namespace steady::control {

/// Index of a submodule in a supervisor: the value of the switching signal σ_k.
using SubmoduleId = std::uint8_t;
/// The built-in velocity-based OTG backup ("velocity_otg").
inline constexpr SubmoduleId kVelocityOtg = 0;
/// The built-in position-based OTG backup ("position_otg").
inline constexpr SubmoduleId kPositionOtg = 1;
/// The first id given to a user submodule.
inline constexpr SubmoduleId kFirstUserSubmodule = 2;
/// No submodule.
inline constexpr SubmoduleId kNoSubmodule = 0xFF;

/// Index of a top-level detector in a supervisor.
using DetectorId = std::uint8_t;
inline constexpr DetectorId kNoDetector = 0xFF;

/// True for the two built-in backups.
constexpr bool is_backup(SubmoduleId id) noexcept {
  return id == kVelocityOtg || id == kPositionOtg;
}

}  // namespace steady::control
