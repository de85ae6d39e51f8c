#pragma once
// Working storage of calculate(), one per DOF. A caller of calculate() provides it (Generator<N>
// holds its own, so that a calculation allocates nothing); what it holds is the calculator's
// own working state (src/otg/dof_work.hpp) and may change between versions. The public result
// of step 1 is FeasibleDurations (feasible_durations()).

#include <cstddef>

namespace steady::otg {

class CalculationScratch;

namespace detail {
struct DofWork;
DofWork& work(CalculationScratch& scratch) noexcept;
const DofWork& work(const CalculationScratch& scratch) noexcept;
}  // namespace detail

/// One DOF's working storage of calculate(): opaque, fixed size, copyable.
class CalculationScratch {
 public:
  /// Room for the calculator's working state (checked where that is defined).
  static constexpr std::size_t kBytes = 720;
  static constexpr std::size_t kAlignment = 8;

  /// Constructs the calculator's working state (a few stores; no allocation).
  CalculationScratch() noexcept;

 private:
  friend detail::DofWork& detail::work(CalculationScratch& scratch) noexcept;
  friend const detail::DofWork& detail::work(const CalculationScratch& scratch) noexcept;
  alignas(kAlignment) unsigned char bytes_[kBytes];
};

}  // namespace steady::otg
