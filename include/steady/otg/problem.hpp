#pragma once
// The per-DOF problem the solvers see, and its validation.

#include <cstddef>
#include <span>

#include "steady/otg/limits.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/state.hpp"

namespace steady::otg {

/// One DOF's planning problem with its limits resolved (v_min, a_min filled in).
struct DofProblem {
  State current;
  State target;
  Limits limits;
  bool enabled{true};
  Interface interface { Interface::Position };
};

/// Checks one DOF: finite numbers, sign of the limits, zero limits where motion is needed,
/// target inside the limits. On failure fills error (naming dof and the value).
Result validate(const DofProblem& problem, int dof, ErrorInfo& error) noexcept;

/// Writes a formatted message into error (never allocates; truncates).
void set_error(ErrorInfo& error, Result code, int dof, double value, const char* format,
               ...) noexcept;

}  // namespace steady::otg
