#include "plant.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace steady::control::testing {

Plant::Plant(const PlantConfig& config) : config_(config), rng_(config.seed) {}

void Plant::reset(std::span<const otg::State> state) {
  for (std::size_t k = 0; k < config_.dofs; ++k) {
    x_[k] = state[k].p;
    xd_[k] = state[k].v;
    u_[k] = 0.0;
  }
  time_ = 0.0;
}

double Plant::contact_force(std::size_t k) const {
  const double penetration = x_[k] - config_.wall_position[k];
  if (penetration <= 0.0) return 0.0;
  // The wall only pushes: damping may not pull the mass into it.
  return std::max(0.0, config_.wall_stiffness * penetration + config_.wall_damping * xd_[k]);
}

void Plant::step(std::span<const otg::State> command) {
  const double h = config_.cycle_time / static_cast<double>(config_.substeps);
  for (std::size_t k = 0; k < config_.dofs; ++k) {
    const double m = config_.mass[k];
    const double kp = m * config_.omega * config_.omega;
    const double kd = 2.0 * config_.zeta * m * config_.omega;
    for (std::size_t i = 0; i < config_.substeps; ++i) {
      // The command (p, v, a) of this cycle, advanced with its own acceleration between
      // inner steps (the inner loop interpolates the set-point).
      const double t = h * static_cast<double>(i);
      const otg::State& c = command[k];
      const double p_cmd = c.p - c.v * (config_.cycle_time - t);
      const double u = m * c.a + kp * (p_cmd - x_[k]) + kd * (c.v - xd_[k]);
      u_[k] = std::clamp(u, -config_.u_max[k], config_.u_max[k]);
      const double force = u_[k] - contact_force(k) + external_[k];
      // Semi-implicit Euler: stable for the stiff contact at this step size.
      xd_[k] += h * force / m;
      x_[k] += h * xd_[k];
    }
  }
  time_ += config_.cycle_time;
}

void Plant::read(Signals& signals) {
  signals.time = time_;
  signals.dofs = config_.dofs;
  signals.features = config_.dofs;
  ++sequence_;
  for (std::size_t k = 0; k < config_.dofs; ++k) {
    const double clean[kChannelCount] = {
        contact_force(k) + config_.force_noise * noise(),
        config_.surface_position[k] - x_[k] + config_.distance_noise * noise(),
        x_[k] - config_.feature_target[k] + config_.feature_noise * noise(),
        x_[k] + config_.position_noise * noise(),
        xd_[k] + config_.velocity_noise * noise(),
        u_[k]};
    for (std::size_t c = 0; c < kChannelCount; ++c) {
      Reading& last = last_[c][k];
      switch (faults_[c][k]) {
        case SensorFault::None:
          last = {clean[c], time_, sequence_};
          break;
        case SensorFault::Freeze:
          last.sequence = sequence_;
          last.stamp = time_;
          break;
        case SensorFault::Stale:
          break;
        case SensorFault::NaN:
          last = {std::numeric_limits<double>::quiet_NaN(), time_, sequence_};
          break;
        case SensorFault::Jump:
          last = {clean[c] + jump_[c][k], time_, sequence_};
          break;
      }
      signals.readings[c][k] = last;
    }
  }
}

void Plant::inject(Channel channel, std::size_t dof, SensorFault fault, double jump) {
  faults_[static_cast<std::size_t>(channel)][dof] = fault;
  jump_[static_cast<std::size_t>(channel)][dof] = jump;
}

void Plant::clear_faults() {
  for (auto& row : faults_) row.fill(SensorFault::None);
}

double Plant::noise() {
  // 53 random bits as a double in [0, 1), mapped to [-√3, √3).
  const double u = static_cast<double>(rng_() >> 11) * 0x1.0p-53;
  return (2.0 * u - 1.0) * 1.7320508075688772;
}

double Plant::lyapunov(std::size_t k, double p_cmd) const {
  const double m = config_.mass[k];
  const double kp = m * config_.omega * config_.omega;
  const double e = x_[k] - p_cmd;
  return 0.5 * m * xd_[k] * xd_[k] + 0.5 * kp * e * e;
}

}  // namespace steady::control::testing
