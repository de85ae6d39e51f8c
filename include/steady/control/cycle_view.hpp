#pragma once
// What detectors, predicates and stop conditions see in one cycle: the signals just read,
// the last commanded state (cycle n-1), the switching signal, and the clock.

#include <cstddef>
#include <cstdint>
#include <span>

#include "steady/control/dof_set.hpp"
#include "steady/control/ids.hpp"
#include "steady/control/signals.hpp"
#include "steady/otg/state.hpp"

namespace steady::control {

/// A scalar per DOF that a detector can watch: a sensor channel or a commanded variable.
enum class Source : std::uint8_t {
  Force,
  Distance,
  Feature,
  MeasuredPosition,
  MeasuredVelocity,
  Effort,
  CommandedPosition,
  CommandedVelocity,
  CommandedAcceleration,
};

/// Name of a source ("force", ..., "commanded_acceleration").
const char* to_string(Source source) noexcept;

struct CycleView {
  const Signals& signals;
  /// The last commanded state per DOF (the command of the previous cycle).
  std::span<const otg::State> command;
  /// The switching signal σ_k per DOF before this cycle's switches.
  std::span<const SubmoduleId> sigma;
  /// DOFs whose σ changed in the previous cycle.
  DofSet switched;
  /// Index of this cycle since activation (0 for the first update).
  std::uint64_t cycle{0};
  /// Supervisor time of this cycle [s] (time of the command being computed minus dt).
  double time{0.0};
  /// Cycle time of this update [s].
  double dt{0.0};
  std::size_t dofs{0};

  /// The value of a source for DOF (or feature) k.
  double read(Source source, std::size_t k) const noexcept {
    switch (source) {
      case Source::CommandedPosition:
        return command[k].p;
      case Source::CommandedVelocity:
        return command[k].v;
      case Source::CommandedAcceleration:
        return command[k].a;
      default:
        return signals.readings[static_cast<std::size_t>(source)][k].value;
    }
  }
};

}  // namespace steady::control
