#pragma once
// Manipulation primitives: what the task layer asks of the supervisor. Per DOF: which
// submodule drives it and with which set-point; for the whole primitive: a stop condition
// (a time, a predicate on the signals, the submodules' "finished", any of them).

#include <array>
#include <cstddef>
#include <limits>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/cycle_view.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/fixed_name.hpp"
#include "steady/control/ids.hpp"
#include "steady/control/inplace_function.hpp"
#include "steady/control/submodule.hpp"

namespace steady::control {

/// A predicate on one cycle's view (stop conditions). Must not throw, allocate or block.
using SignalPredicate = InplaceFunction<bool(const CycleView&), 48>;

/// The primitive ends at the first cycle where one of the enabled conditions holds.
struct StopCondition {
  /// Time since the primitive started [s]; infinity: no time limit.
  double max_duration{std::numeric_limits<double>::infinity()};
  /// Stop when every DOF of the primitive is reported finished by its submodule.
  bool when_finished{false};
  /// Stop when this returns true (empty: unused).
  SignalPredicate predicate{};
};

struct DofTask {
  SubmoduleId submodule{kNoSubmodule};
  Setpoint setpoint{};
};

struct Primitive {
  FixedName name{};
  DofSet dofs{};
  std::array<DofTask, kMaxDofs> tasks{};
  StopCondition stop{};

  /// Adds DOF k to the primitive: driven by `submodule` towards `setpoint`.
  Primitive& assign(std::size_t dof, SubmoduleId submodule, const Setpoint& setpoint = {}) {
    dofs.insert(dof);
    tasks[dof] = {submodule, setpoint};
    return *this;
  }
};

}  // namespace steady::control
