#pragma once
// Per-DOF storage: std::array for a compile-time DOF count, a vector sized once at
// construction for a run-time count (N == 0). Nothing resizes after construction.

#include <array>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace steady::otg {

/// The DOF count meaning "chosen at run time".
inline constexpr std::size_t kDynamicDofs = 0;

template <class T, std::size_t N>
using DofArray = std::conditional_t<N == kDynamicDofs, std::vector<T>, std::array<T, N>>;

/// Creates per-DOF storage of the given size filled with value.
template <class T, std::size_t N>
DofArray<T, N> make_dof_array(std::size_t dofs, const T& value) {
  if constexpr (N == kDynamicDofs) {
    return std::vector<T>(dofs, value);
  } else {
    DofArray<T, N> out{};
    out.fill(value);
    return out;
  }
}

}  // namespace steady::otg
