#pragma once
// Eigen vectors in and out of the generator, without allocation: an optional header that needs
// Eigen (Debian libeigen3-dev; add Eigen3::Eigen to the target that includes it) only where it
// is included. steady::otg itself does not depend on Eigen.
//
// as_eigen() views a DOF array (InputParameters' and OutputParameters' vectors) as an Eigen
// vector in place, Eigen::Matrix<double, N, 1> for a compile-time DOF count and a dynamic
// vector (Eigen::VectorXd) for a run-time count: reading and writing through it copies nothing.
//
//   as_eigen(input.current_position) = q;                    // q: Eigen::Vector3d or VectorXd
//   as_eigen(input.max_velocity).setConstant(1.0);
//   Eigen::Vector3d p = as_eigen(output.new_position);
//   set_current_state(input, q, dq, ddq);                     // sizes checked, false on mismatch
//   new_state(output, q, dq, ddq);                            // the commanded state, for drives

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "steady/otg/dof_array.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/output.hpp"

namespace steady::otg {

/// The Eigen vector type of N DOFs: fixed size for a compile-time count, dynamic otherwise.
template <std::size_t N>
using EigenVector =
    Eigen::Matrix<double, N == kDynamicDofs ? Eigen::Dynamic : static_cast<int>(N), 1>;

/// A DOF array seen as an Eigen vector (a view: no copy, no allocation). Compile-time count:
template <std::size_t M>
Eigen::Map<Eigen::Matrix<double, static_cast<int>(M), 1>> as_eigen(
    std::array<double, M>& values) noexcept {
  return Eigen::Map<Eigen::Matrix<double, static_cast<int>(M), 1>>(values.data());
}
template <std::size_t M>
Eigen::Map<const Eigen::Matrix<double, static_cast<int>(M), 1>> as_eigen(
    const std::array<double, M>& values) noexcept {
  return Eigen::Map<const Eigen::Matrix<double, static_cast<int>(M), 1>>(values.data());
}
/// Run-time count.
inline Eigen::Map<Eigen::VectorXd> as_eigen(std::vector<double>& values) noexcept {
  return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}
inline Eigen::Map<const Eigen::VectorXd> as_eigen(const std::vector<double>& values) noexcept {
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}

/// Copies an Eigen vector expression into a DOF array of the same size; false (nothing
/// written) when the sizes differ. Allocates nothing (a fixed-size or mapped source, or any
/// expression Eigen evaluates without a temporary).
template <std::size_t N, class Derived>
bool assign(DofArray<double, N>& to, const Eigen::MatrixBase<Derived>& from) noexcept {
  static_assert(Derived::ColsAtCompileTime == 1, "a column vector");
  if (static_cast<std::size_t>(from.size()) != to.size()) return false;
  as_eigen(to).noalias() = from;
  return true;
}

/// Copies a DOF array into an Eigen vector of the same size; false when the sizes differ (a
/// dynamic vector is not resized: that would allocate).
template <std::size_t N, class Derived>
bool assign(Eigen::MatrixBase<Derived>& to, const DofArray<double, N>& from) noexcept {
  static_assert(Derived::ColsAtCompileTime == 1, "a column vector");
  if (static_cast<std::size_t>(to.size()) != from.size()) return false;
  to = as_eigen(from);
  return true;
}

/// The current state of every DOF; false (input unchanged) when a size differs.
template <std::size_t N, class P, class V, class A>
bool set_current_state(InputParameters<N>& input, const Eigen::MatrixBase<P>& p,
                       const Eigen::MatrixBase<V>& v, const Eigen::MatrixBase<A>& a) noexcept {
  const auto n = static_cast<Eigen::Index>(input.dofs());
  if (p.size() != n || v.size() != n || a.size() != n) return false;
  return assign<N>(input.current_position, p) && assign<N>(input.current_velocity, v) &&
         assign<N>(input.current_acceleration, a);
}

/// The target state of every DOF; false (input unchanged) when a size differs.
template <std::size_t N, class P, class V, class A>
bool set_target_state(InputParameters<N>& input, const Eigen::MatrixBase<P>& p,
                      const Eigen::MatrixBase<V>& v, const Eigen::MatrixBase<A>& a) noexcept {
  const auto n = static_cast<Eigen::Index>(input.dofs());
  if (p.size() != n || v.size() != n || a.size() != n) return false;
  return assign<N>(input.target_position, p) && assign<N>(input.target_velocity, v) &&
         assign<N>(input.target_acceleration, a);
}

/// The (symmetric) limits of every DOF; false (input unchanged) when a size differs.
template <std::size_t N, class V, class A, class J>
bool set_limits(InputParameters<N>& input, const Eigen::MatrixBase<V>& v_max,
                const Eigen::MatrixBase<A>& a_max, const Eigen::MatrixBase<J>& j_max) noexcept {
  const auto n = static_cast<Eigen::Index>(input.dofs());
  if (v_max.size() != n || a_max.size() != n || j_max.size() != n) return false;
  return assign<N>(input.max_velocity, v_max) && assign<N>(input.max_acceleration, a_max) &&
         assign<N>(input.max_jerk, j_max);
}

/// The commanded state of this cycle (output.new_*) into Eigen vectors of the DOF count; false
/// (nothing written) when a size differs.
template <std::size_t N, class P, class V, class A>
bool new_state(const OutputParameters<N>& output, Eigen::MatrixBase<P>& p, Eigen::MatrixBase<V>& v,
               Eigen::MatrixBase<A>& a) noexcept {
  const auto n = static_cast<Eigen::Index>(output.new_position.size());
  if (p.size() != n || v.size() != n || a.size() != n) return false;
  return assign<N>(p, output.new_position) && assign<N>(v, output.new_velocity) &&
         assign<N>(a, output.new_acceleration);
}

}  // namespace steady::otg
