#include "steady/control/signals.hpp"

#include "steady/control/cycle_view.hpp"

namespace steady::control {

const char* to_string(Channel channel) noexcept {
  switch (channel) {
    case Channel::Force:
      return "force";
    case Channel::Distance:
      return "distance";
    case Channel::Feature:
      return "feature";
    case Channel::MeasuredPosition:
      return "measured_position";
    case Channel::MeasuredVelocity:
      return "measured_velocity";
    case Channel::Effort:
      return "effort";
  }
  return "unknown";
}

const char* to_string(Source source) noexcept {
  switch (source) {
    case Source::CommandedPosition:
      return "commanded_position";
    case Source::CommandedVelocity:
      return "commanded_velocity";
    case Source::CommandedAcceleration:
      return "commanded_acceleration";
    default:
      return to_string(static_cast<Channel>(source));
  }
}

}  // namespace steady::control
