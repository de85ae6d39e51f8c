#pragma once
// The synthetic test plant: K independent DOFs, each a mass m driven by a PD inner loop
// that runs `substeps` times per outer (supervisor) cycle,
//   u = clip(m·a_cmd + kp·(p_cmd - x) + kd·(v_cmd - ẋ), ±u_max),    m·ẍ = u - F_contact + F_ext,
// which is Lyapunov-stable for kp, kd > 0 (V = ½m·ė² + ½kp·e², V̇ = -kd·ė² without
// saturation and contact). Simulated sensors per DOF:
//   force     F_contact = k_wall·(x - x_wall) + d_wall·ẋ when x > x_wall (a spring contact)
//   distance  x_surface - x (distance to a surface ahead along +x)
//   feature   x - x_feature (an image feature error that a visual servo drives to zero)
//   measured  x, ẋ;  effort  u (after the actuator's clip)
// each with noise from a seeded generator, so that a live sensor never repeats a value. Faults are
// injected per channel and DOF.

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <span>

#include "steady/control/capacity.hpp"
#include "steady/control/signals.hpp"
#include "steady/otg/state.hpp"

namespace steady::control::testing {

struct PlantConfig {
  std::size_t dofs{1};
  double cycle_time{0.001};
  std::size_t substeps{10};
  std::array<double, kMaxDofs> mass = filled(1.0);
  /// Inner-loop natural frequency [rad/s] and damping ratio: kp = m·ω², kd = 2·ζ·m·ω.
  double omega{2.0 * 3.14159265358979 * 25.0};
  double zeta{1.0};
  std::array<double, kMaxDofs> u_max = filled(1e4);
  std::array<double, kMaxDofs> wall_position = filled(1e9);  // no contact by default
  double wall_stiffness{2e4};
  double wall_damping{5.0};
  std::array<double, kMaxDofs> surface_position = filled(1.0);
  std::array<double, kMaxDofs> feature_target = filled(0.0);
  double force_noise{1e-3};
  double distance_noise{1e-6};
  double feature_noise{1e-6};
  double position_noise{1e-7};
  double velocity_noise{1e-6};
  std::uint64_t seed{1};

  static constexpr std::array<double, kMaxDofs> filled(double x) {
    std::array<double, kMaxDofs> a{};
    a.fill(x);
    return a;
  }
};

enum class SensorFault : std::uint8_t {
  None,
  Freeze,  ///< the value stops changing, samples keep coming (stuck)
  Stale,   ///< no new samples at all
  NaN,     ///< the value is NaN
  Jump,    ///< a constant offset appears (an implausible jump)
};

class Plant {
 public:
  explicit Plant(const PlantConfig& config);

  /// Puts every DOF at rest or in motion at `state` (p, v; a is ignored by a mass).
  void reset(std::span<const otg::State> state);
  /// One outer cycle: the inner loop tracks `command` for `substeps` steps.
  void step(std::span<const otg::State> command);
  /// Samples every sensor into `signals` (time, values, stamps, sequence counters).
  void read(Signals& signals);

  void inject(Channel channel, std::size_t dof, SensorFault fault, double jump = 0.0);
  void clear_faults();
  /// An external force on DOF k [N] (a disturbance that can saturate the actuator).
  void set_external_force(std::size_t dof, double force) { external_[dof] = force; }

  double time() const { return time_; }
  double position(std::size_t k) const { return x_[k]; }
  double velocity(std::size_t k) const { return xd_[k]; }
  double effort(std::size_t k) const { return u_[k]; }
  double contact_force(std::size_t k) const;
  const PlantConfig& config() const { return config_; }
  /// The inner loop's Lyapunov function of DOF k for a constant command (p, 0, 0).
  double lyapunov(std::size_t k, double p_cmd) const;

 private:
  PlantConfig config_;
  /// Noise of unit variance: uniform on ±√3 from a seeded 64-bit generator (cheaper than
  /// a Gaussian; the sensors only need never to repeat a value).
  double noise();

  std::mt19937_64 rng_;
  double time_{0.0};
  std::array<double, kMaxDofs> x_{}, xd_{}, u_{}, external_{};
  std::array<std::array<SensorFault, kMaxDofs>, kChannelCount> faults_{};
  std::array<std::array<double, kMaxDofs>, kChannelCount> jump_{};
  std::array<std::array<Reading, kMaxDofs>, kChannelCount> last_{};
  std::uint64_t sequence_{0};
};

}  // namespace steady::control::testing
