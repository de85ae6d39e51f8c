#pragma once
// Distance control: hold a set distance to a surface from a distance reading,
//   v_des = gain·direction·(d - d_set),
// tracked by a jerk-limited step. d_set is the DOF's set-point value [m]; d is
// Channel::Distance. direction = +1 when moving along +p brings the surface closer.

#include <array>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/submodule.hpp"

namespace steady::control {

class DistanceControl final : public Submodule {
 public:
  struct Config {
    /// Proportional gain per DOF [1/s].
    std::array<double, kMaxDofs> gain{};
    /// +1 or -1 per DOF (see above); 0 is rejected at configure.
    std::array<double, kMaxDofs> direction{};
  };

  explicit DistanceControl(const Config& config,
                           std::string_view name = "distance_control") noexcept
      : Submodule(name), config_(config) {}

  const Config& config() const noexcept { return config_; }

 private:
  void on_configure(const SubmoduleSetup& setup) override;
  SubmoduleStatus on_update(const SubmoduleContext& context, DofSet owned,
                            std::span<otg::State> command) noexcept override;

  Config config_;
};

}  // namespace steady::control
