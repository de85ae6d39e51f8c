#pragma once
// Image-based visual servoing: the feature error e (Channel::Feature, m features) drives
// the DOF velocity through the pseudo-inverse of the interaction matrix L (m × dofs),
//   v_des = -gain · L⁺ · e,
// tracked per DOF by a jerk-limited step. With a measured pose instead of image features,
// pass the pose error as the features and L = identity (the default when L is left zero).
// L⁺ = (LᵀL)⁻¹Lᵀ is computed once at configure; a rank-deficient L is rejected there.

#include <array>
#include <cstddef>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/submodule.hpp"

namespace steady::control {

class VisualServo final : public Submodule {
 public:
  struct Config {
    /// Number of image features m (<= kMaxDofs, >= the DOF count).
    std::size_t features{0};
    /// L, row-major m × dofs; all zero means identity (features = dofs).
    std::array<double, kMaxDofs * kMaxDofs> interaction{};
    /// Convergence gain λ [1/s].
    double gain{1.0};
  };

  explicit VisualServo(const Config& config, std::string_view name = "visual_servo") noexcept
      : Submodule(name), config_(config) {}

  const Config& config() const noexcept { return config_; }
  /// L⁺ (dofs × m, row-major) after configure.
  double pseudo_inverse(std::size_t dof, std::size_t feature) const noexcept {
    return pinv_[dof * kMaxDofs + feature];
  }

 private:
  void on_configure(const SubmoduleSetup& setup) override;
  SubmoduleStatus on_update(const SubmoduleContext& context, DofSet owned,
                            std::span<otg::State> command) noexcept override;

  Config config_;
  std::size_t features_{0};
  std::array<double, kMaxDofs * kMaxDofs> pinv_{};  // dofs × kMaxDofs, row-major
};

}  // namespace steady::control
