#pragma once
// A user-defined detector: any callable evaluated per watched DOF,
//   PredicateResult (const CycleView& view, std::size_t dof)
// stored in fixed inline storage (no allocation). A plain function pointer with a context
// pointer fits: PredicateDetector::Function([ctx](const CycleView& v, std::size_t k) {
// return my_check(ctx, v, k); }).

#include <cstddef>
#include <string_view>

#include "steady/control/detectors/detector.hpp"
#include "steady/control/inplace_function.hpp"

namespace steady::control {

struct PredicateResult {
  bool fired{false};
  double value{0.0};
  double threshold{0.0};
};

class PredicateDetector final : public Detector {
 public:
  using Function = InplaceFunction<PredicateResult(const CycleView&, std::size_t), 64>;

  /// The callable must not throw, allocate or block.
  explicit PredicateDetector(Function function, std::string_view name = "predicate") noexcept
      : Detector(name), function_(function) {}

 private:
  void on_configure(const DetectorSetup& setup) override;
  void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept override;

  Function function_;
};

}  // namespace steady::control
