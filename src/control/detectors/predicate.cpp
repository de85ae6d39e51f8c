#include "steady/control/detectors/predicate.hpp"

#include <stdexcept>
#include <string>

namespace steady::control {

void PredicateDetector::on_configure(const DetectorSetup& /*setup*/) {
  if (!function_) throw std::invalid_argument(std::string(name()) + ": no predicate given");
}

// (view) => user predicate per DOF => (fired)
void PredicateDetector::on_evaluate(const CycleView& view, DetectorOutput& out) noexcept {
  for (std::size_t k : dofs()) {
    const PredicateResult r = function_(view, k);
    if (r.fired) out.fire(k, r.value, r.threshold);
  }
}

}  // namespace steady::control
