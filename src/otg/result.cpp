#include "steady/otg/result.hpp"

namespace steady::otg {

const char* to_string(Result result) noexcept {
  switch (result) {
    case Result::Working:
      return "working";
    case Result::Finished:
      return "finished";
    case Result::ErrorNonFinite:
      return "error_non_finite";
    case Result::ErrorNegativeLimit:
      return "error_negative_limit";
    case Result::ErrorZeroLimit:
      return "error_zero_limit";
    case Result::ErrorTargetOutsideLimits:
      return "error_target_outside_limits";
    case Result::ErrorTargetUnreachable:
      return "error_target_unreachable";
    case Result::ErrorSizeMismatch:
      return "error_size_mismatch";
    case Result::ErrorCapacity:
      return "error_capacity";
    case Result::ErrorInvalidCycleTime:
      return "error_invalid_cycle_time";
    case Result::ErrorDurationTooLong:
      return "error_duration_too_long";
    case Result::ErrorNumerical:
      return "error_numerical";
    case Result::ErrorOutOfRange:
      return "error_out_of_range";
    case Result::ErrorPositionLimits:
      return "error_position_limits";
  }
  return "error_unknown";
}

}  // namespace steady::otg
