#pragma once
// Force/torque control as an admittance: the force error drives the acceleration,
//   a_des = gain·(F_set - F) - damping·v,
// which a jerk-limited step integrates into the command (p, v, a). F_set is the DOF's
// set-point value [N]; F is Channel::Force. A DOF whose contact pushes back along +p should
// use a positive gain.

#include <array>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/submodule.hpp"

namespace steady::control {

class ForceControl final : public Submodule {
 public:
  struct Config {
    /// Admittance gain per DOF [(m/s²)/N]; 1/gain is the virtual mass.
    std::array<double, kMaxDofs> gain{};
    /// Velocity damping per DOF [1/s] (virtual damping over virtual mass).
    std::array<double, kMaxDofs> damping{};
  };

  explicit ForceControl(const Config& config, std::string_view name = "force_control") noexcept
      : Submodule(name), config_(config) {}

  const Config& config() const noexcept { return config_; }

 private:
  void on_configure(const SubmoduleSetup& setup) override;
  SubmoduleStatus on_update(const SubmoduleContext& context, DofSet owned,
                            std::span<otg::State> command) noexcept override;

  Config config_;
};

}  // namespace steady::control
