#include "steady/control/controllers/visual_servo.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "steady/control/detectors/detector.hpp"
#include "steady/control/tracking.hpp"

namespace steady::control {
namespace {

// Inverts the n × n matrix m (row-major, stride kMaxDofs) in place by Gauss-Jordan
// elimination with partial pivoting. False when it is singular (relative to its norm).
bool invert(std::array<double, kMaxDofs * kMaxDofs>& m, std::size_t n) {
  std::array<double, kMaxDofs * kMaxDofs> inv{};
  double norm = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    inv[i * kMaxDofs + i] = 1.0;
    for (std::size_t j = 0; j < n; ++j) norm = std::max(norm, std::abs(m[i * kMaxDofs + j]));
  }
  for (std::size_t c = 0; c < n; ++c) {
    std::size_t pivot = c;
    for (std::size_t r = c + 1; r < n; ++r) {
      if (std::abs(m[r * kMaxDofs + c]) > std::abs(m[pivot * kMaxDofs + c])) pivot = r;
    }
    if (!(std::abs(m[pivot * kMaxDofs + c]) > 1e-12 * norm)) return false;
    for (std::size_t j = 0; j < n; ++j) {
      std::swap(m[c * kMaxDofs + j], m[pivot * kMaxDofs + j]);
      std::swap(inv[c * kMaxDofs + j], inv[pivot * kMaxDofs + j]);
    }
    const double d = m[c * kMaxDofs + c];
    for (std::size_t j = 0; j < n; ++j) {
      m[c * kMaxDofs + j] /= d;
      inv[c * kMaxDofs + j] /= d;
    }
    for (std::size_t r = 0; r < n; ++r) {
      if (r == c) continue;
      const double f = m[r * kMaxDofs + c];
      for (std::size_t j = 0; j < n; ++j) {
        m[r * kMaxDofs + j] -= f * m[c * kMaxDofs + j];
        inv[r * kMaxDofs + j] -= f * inv[c * kMaxDofs + j];
      }
    }
  }
  m = inv;
  return true;
}

}  // namespace

void VisualServo::on_configure(const SubmoduleSetup& setup) {
  const std::size_t n = setup.dofs;
  bool zero = true;
  for (double x : config_.interaction) zero = zero && x == 0.0;
  const std::size_t m = zero ? n : config_.features;
  if (m < n || m > kMaxDofs) {
    throw std::invalid_argument(
        std::string(name()) + ": " + std::to_string(m) + " features for " + std::to_string(n) +
        " DOFs (need dofs <= features <= " + std::to_string(kMaxDofs) + ")");
  }
  if (!(config_.gain > 0.0) || !std::isfinite(config_.gain)) {
    throw_invalid_value(name(), "gain", config_.gain);
  }
  // L, m × n, row-major with row length n.
  std::array<double, kMaxDofs * kMaxDofs> l{};
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < n; ++j) {
      const double x = zero ? (i == j ? 1.0 : 0.0) : config_.interaction[i * n + j];
      if (!std::isfinite(x)) throw_invalid(name(), "interaction matrix entry in column", j, x);
      l[i * kMaxDofs + j] = x;
    }
  }
  // L⁺ = (LᵀL)⁻¹ Lᵀ.
  std::array<double, kMaxDofs * kMaxDofs> ltl{};
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      double sum = 0.0;
      for (std::size_t i = 0; i < m; ++i) sum += l[i * kMaxDofs + a] * l[i * kMaxDofs + b];
      ltl[a * kMaxDofs + b] = sum;
    }
  }
  if (!invert(ltl, n)) {
    throw std::invalid_argument(std::string(name()) +
                                ": the interaction matrix is rank-deficient (LᵀL is singular)");
  }
  pinv_.fill(0.0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t i = 0; i < m; ++i) {
      double sum = 0.0;
      for (std::size_t b = 0; b < n; ++b) sum += ltl[a * kMaxDofs + b] * l[i * kMaxDofs + b];
      pinv_[a * kMaxDofs + i] = sum;
    }
  }
  features_ = m;
}

// (feature errors, last command) => v = -λ L⁺ e => jerk-limited step => (command)
SubmoduleStatus VisualServo::on_update(const SubmoduleContext& context, DofSet owned,
                                       std::span<otg::State> command) noexcept {
  SubmoduleStatus status = SubmoduleStatus::Working;
  for (std::size_t k : owned) {
    double v_des = 0.0;
    for (std::size_t i = 0; i < features_; ++i) {
      v_des -= pinv_[k * kMaxDofs + i] * context.signals.value(Channel::Feature, i);
    }
    if (!std::isfinite(v_des)) {
      // A non-finite feature reaches every DOF it has a weight for.
      command[k] = step_toward_velocity(command[k], 0.0, limits(k), context.dt);
      mark_failed(k);
      status = SubmoduleStatus::Error;
      continue;
    }
    command[k] = step_toward_velocity(command[k], config_.gain * v_des, limits(k), context.dt);
  }
  return status;
}

}  // namespace steady::control
