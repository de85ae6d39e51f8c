#pragma once
// Result codes of the trajectory generator and the error record that names the culprit.

#include <cstddef>

namespace steady::otg {

/// What a calculation or a per-cycle update returns. Errors are negative.
enum class Result : int {
  Working = 0,                      ///< the trajectory is being followed
  Finished = 1,                     ///< the target state is reached
  ErrorNonFinite = -100,            ///< NaN or Inf in the input
  ErrorNegativeLimit = -101,        ///< a limit below zero (or a min limit above zero)
  ErrorZeroLimit = -102,            ///< a zero limit where the motion needs it
  ErrorTargetOutsideLimits = -103,  ///< target velocity or acceleration outside the limits
  ErrorTargetUnreachable = -104,    ///< no motion within the limits arrives in the target state
  ErrorSizeMismatch = -105,         ///< input arrays of different lengths
  ErrorCapacity = -106,             ///< more DOFs than the generator was built for
  ErrorInvalidCycleTime = -107,     ///< cycle time not positive and finite
  ErrorDurationTooLong = -108,      ///< the motion would last longer than the supported range
  ErrorNumerical = -109,            ///< no valid profile found (a solver defect; please report)
  ErrorOutOfRange = -110,           ///< a limit or state beyond the supported magnitudes
  ErrorPositionLimits = -111,       ///< no motion inside the position limits reaches the target
};

/// Stable lower-case name, used by the CLI and the JSON contract ("ok" is not a Result).
const char* to_string(Result result) noexcept;

/// True for every error code.
constexpr bool is_error(Result result) noexcept { return static_cast<int>(result) < 0; }

/// Details of the last error: which DOF (or -1), which value, and a readable message.
/// Fixed-size storage so that reporting an error never allocates.
struct ErrorInfo {
  Result code{Result::Working};
  int dof{-1};
  double value{0.0};
  char message[192]{};
};

}  // namespace steady::otg
