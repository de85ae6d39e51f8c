#pragma once
// A hand-made cycle for detector and submodule tests: signals, last command and σ that the
// test sets directly, and the CycleView over them.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "steady/control/capacity.hpp"
#include "steady/control/cycle_view.hpp"
#include "steady/control/detectors/detector.hpp"
#include "steady/control/limits.hpp"
#include "steady/control/signals.hpp"
#include "steady/control/submodule.hpp"

namespace steady::control::testing {

inline std::array<MotionLimits, kMaxDofs> uniform_limits(double v_max, double a_max, double j_max) {
  std::array<MotionLimits, kMaxDofs> l{};
  l.fill({v_max, a_max, j_max});
  return l;
}

struct ViewFixture {
  Signals signals{};
  std::array<otg::State, kMaxDofs> command{};
  std::array<SubmoduleId, kMaxDofs> sigma{};
  std::array<MotionLimits, kMaxDofs> limits = uniform_limits(1.0, 10.0, 100.0);
  DofSet switched{};
  std::uint64_t cycle{0};
  double dt{0.001};
  std::size_t dofs{1};

  explicit ViewFixture(std::size_t n, double cycle_time = 0.001) : dt(cycle_time), dofs(n) {
    signals.dofs = n;
    signals.features = n;
  }
  CycleView view() const {
    return {signals,
            {command.data(), dofs},
            {sigma.data(), dofs},
            switched,
            cycle,
            static_cast<double>(cycle) * dt,
            dt,
            dofs};
  }
  DetectorSetup detector_setup() const { return {dofs, dt, {limits.data(), dofs}}; }
  SubmoduleSetup submodule_setup() const { return {dofs, dt, {limits.data(), dofs}}; }
  SubmoduleContext context() const { return {signals, static_cast<double>(cycle) * dt, dt, cycle}; }
  /// Next cycle: the clock advances.
  void advance() {
    ++cycle;
    signals.time += dt;
  }
  /// A new sample on every DOF of a channel.
  void sample(Channel c, double value) {
    for (std::size_t k = 0; k < dofs; ++k) signals.sample(c, k, value);
  }
};

}  // namespace steady::control::testing
