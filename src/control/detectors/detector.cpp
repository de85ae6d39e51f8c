#include "steady/control/detectors/detector.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace steady::control {

void throw_invalid(std::string_view owner, const char* what, std::size_t dof, double value) {
  char number[40];
  std::snprintf(number, sizeof number, "%.17g", value);
  throw std::invalid_argument(std::string(owner) + ": " + what + " of DOF " + std::to_string(dof) +
                              " is " + number);
}

void throw_invalid_value(std::string_view owner, const char* what, double value) {
  char number[40];
  std::snprintf(number, sizeof number, "%.17g", value);
  throw std::invalid_argument(std::string(owner) + ": " + what + " is " + number);
}

void Detector::configure(const DetectorSetup& setup) {
  if (setup.dofs == 0 || setup.dofs > kMaxDofs) {
    throw std::invalid_argument(std::string(name()) + ": DOF count " + std::to_string(setup.dofs) +
                                " is not in 1.." + std::to_string(kMaxDofs));
  }
  if (!(setup.cycle_time > 0.0) || !std::isfinite(setup.cycle_time)) {
    throw_invalid_value(name(), "cycle time", setup.cycle_time);
  }
  const DofSet all = DofSet::first(setup.dofs);
  if (!(requested_ - all).empty()) {
    throw std::invalid_argument(std::string(name()) + ": watches DOF " +
                                std::to_string((requested_ - all).front()) + " of a " +
                                std::to_string(setup.dofs) + "-DOF system");
  }
  dofs_ = requested_.empty() ? all : requested_;
  on_configure(setup);
  configured_ = true;
  on_reset();
}

}  // namespace steady::control
