#pragma once
// Offline planning with exceptions: a convenience beside the non-throwing core (Generator,
// calculate()), for tools and scripts that plan a trajectory once and would rather not check
// a result code. Not for the control loop: it throws, and plan() constructs (for a run-time
// DOF count: allocates) its own generator and trajectory.
//
//   Trajectory<3> t = plan(input, 0.001);           // throws PlanningError on any error
//   calculate_or_throw(generator, input, t);        // the same with a generator kept around

#include <cstddef>
#include <stdexcept>
#include <string>

#include "steady/otg/generator.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg {

/// A failed calculation: the result code, the DOF it names (or -1) and the message of
/// ErrorInfo. An invalid_argument: every error is one of the input (a solver defect,
/// ErrorNumerical, names the input that shows it too).
class PlanningError : public std::invalid_argument {
 public:
  explicit PlanningError(const ErrorInfo& error)
      : std::invalid_argument(std::string(to_string(error.code)) + ": " + error.message),
        code_(error.code),
        dof_(error.dof) {}

  Result code() const noexcept { return code_; }
  int dof() const noexcept { return dof_; }

 private:
  Result code_;
  int dof_;
};

/// Generator::calculate, throwing PlanningError instead of returning an error code.
template <std::size_t N>
void calculate_or_throw(Generator<N>& generator, const InputParameters<N>& input,
                        Trajectory<N>& trajectory) {
  if (is_error(generator.calculate(input, trajectory))) throw PlanningError(generator.error());
}

/// The trajectory for an input, or PlanningError. cycle_time [s]: the generator's (the unit of
/// discrete durations).
template <std::size_t N>
Trajectory<N> plan(const InputParameters<N>& input, double cycle_time) {
  if constexpr (N == kDynamicDofs) {
    Generator<N> generator(input.dofs(), cycle_time);
    Trajectory<N> trajectory(input.dofs());
    calculate_or_throw(generator, input, trajectory);
    return trajectory;
  } else {
    Generator<N> generator(cycle_time);
    Trajectory<N> trajectory;
    calculate_or_throw(generator, input, trajectory);
    return trajectory;
  }
}

}  // namespace steady::otg
