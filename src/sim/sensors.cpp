#include "steady/sim/sensors.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace steady::sim {
namespace {

constexpr double kGravity = 9.81;

void check(const SensorSpec& s, const char* name, double cycle_time) {
  const std::string who = std::string("sensor ") + name + ": ";
  if (!(s.rate > 0.0) || s.rate * cycle_time > 1.0 + 1e-12) {
    throw std::invalid_argument(who + "rate " + std::to_string(s.rate) +
                                " Hz must be positive and at most the control rate");
  }
  if (s.latency >= kMaxLatency) {
    throw std::invalid_argument(who + "latency " + std::to_string(s.latency) +
                                " cycles must be below " + std::to_string(kMaxLatency));
  }
  if (!(s.noise >= 0.0) || !std::isfinite(s.noise)) {
    throw std::invalid_argument(who + "noise " + std::to_string(s.noise) +
                                " must be finite and not negative");
  }
  if (!(s.lo < s.hi)) {
    throw std::invalid_argument(who + "range [" + std::to_string(s.lo) + ", " +
                                std::to_string(s.hi) + "] is empty");
  }
}

}  // namespace

SensorSuite::SensorSuite(const SensorSuiteConfig& config, const LinkInertia& tool,
                         const Eigen::Vector3d& p_FT, double cycle_time)
    : config_(config), tool_(tool), p_FT_(p_FT), cycle_time_(cycle_time) {
  check(config.ft_force, "ft (force)", cycle_time);
  check(config.ft_torque, "ft (torque)", cycle_time);
  if (config.ft_force.rate != config.ft_torque.rate ||
      config.ft_force.latency != config.ft_torque.latency) {
    throw std::invalid_argument("sensor ft: force and torque must share rate and latency");
  }
  check(config.range, "range", cycle_time);
  check(config.camera, "camera", cycle_time);
  check(config.joint_torque, "joint_torque", cycle_time);
}

const SensorSpec& SensorSuite::spec(SensorChannel channel) const noexcept {
  switch (sensor_of(channel)) {
    case Sensor::ForceTorque:
      return static_cast<std::size_t>(channel) <= static_cast<std::size_t>(SensorChannel::ForceZ)
                 ? config_.ft_force
                 : config_.ft_torque;
    case Sensor::Range:
      return config_.range;
    case Sensor::Camera:
      return config_.camera;
    case Sensor::JointTorque:
      return config_.joint_torque;
  }
  return config_.joint_torque;
}

Eigen::Vector3d SensorSuite::project(const PlantReadout& r, const Eigen::Vector3d& p_W) const {
  const Eigen::Vector3d p_C = r.R_WC.transpose() * (p_W - r.p_WC);
  const CameraIntrinsics& k = config_.intrinsics;
  if (!(p_C.z() > 1e-6)) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, p_C.z()};
  }
  return {k.cx + k.focal * p_C.x() / p_C.z(), k.cy + k.focal * p_C.y() / p_C.z(), p_C.z()};
}

std::array<double, kSensorChannels> SensorSuite::physical(const PlantReadout& r,
                                                          const Eigen::Vector3d& a_WT) const {
  std::array<double, kSensorChannels> out{};
  auto set = [&out](SensorChannel c, double v) { out[static_cast<std::size_t>(c)] = v; };

  // Force/torque: the sensor reads the wrench of the flange on the tool (frame S):
  // f_flange + f_contact + m g = m a, so the force the tool applies to the environment is
  // -f_contact = f_flange + m (g - a), with m the controller's tool estimate.
  const Eigen::Vector3d g_W(0.0, 0.0, -kGravity);
  const Eigen::Vector3d c_W = r.R_WS * tool_.com;
  const Eigen::Vector3d f_env = r.R_WS * r.force_S + tool_.mass * (g_W - a_WT);
  const Eigen::Vector3d tau_env_S = r.R_WS * r.torque_S + c_W.cross(tool_.mass * g_W);
  const Eigen::Vector3d r_ST = r.R_WS * p_FT_;
  const Eigen::Vector3d tau_env_T = tau_env_S - r_ST.cross(f_env);
  set(SensorChannel::ForceX, f_env.x());
  set(SensorChannel::ForceY, f_env.y());
  set(SensorChannel::ForceZ, f_env.z());
  set(SensorChannel::TorqueX, tau_env_T.x());
  set(SensorChannel::TorqueY, tau_env_T.y());
  set(SensorChannel::TorqueZ, tau_env_T.z());

  set(SensorChannel::Range, r.range < 0.0 ? config_.range.hi : r.range);

  // Camera: the target is lost (NaN) when a marker is behind the camera or off the image.
  const CameraIntrinsics& k = config_.intrinsics;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector2d, 4> uv{};
  bool visible = true;
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector3d p = project(r, r.p_W_markers[i]);
    uv[i] = p.head<2>();
    visible = visible && std::isfinite(p.x()) && p.x() >= 0.0 && p.x() <= k.width && p.y() >= 0.0 &&
              p.y() <= k.height;
    centroid += uv[i] / 4.0;
  }
  double side = 0.0;
  for (std::size_t i = 0; i < 4; ++i) side += (uv[(i + 1) % 4] - uv[i]).norm() / 4.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  set(SensorChannel::ImageU, visible ? centroid.x() : nan);
  set(SensorChannel::ImageV, visible ? centroid.y() : nan);
  set(SensorChannel::ImageSize, visible ? side : nan);

  for (std::size_t j = 0; j < kJoints; ++j) {
    out[static_cast<std::size_t>(SensorChannel::Tau1) + j] = r.tau[static_cast<Eigen::Index>(j)];
  }
  return out;
}

void SensorSuite::read(const PlantReadout& readout, const Eigen::Vector3d& a_WT,
                       std::uint64_t cycle, std::mt19937_64& rng, SensorReadings& out) {
  head_ = (head_ + 1) % kMaxLatency;
  history_[head_] = physical(readout, a_WT);
  filled_ = std::min(filled_ + 1, kMaxLatency);

  std::normal_distribution<double> normal(0.0, 1.0);
  for (std::size_t i = 0; i < kSensorChannels; ++i) {
    const auto channel = static_cast<SensorChannel>(i);
    const SensorSpec& s = spec(channel);
    // One draw per channel and cycle, used or not: the random stream is the same whatever
    // the rates.
    const double n = normal(rng);
    const auto period = static_cast<std::uint64_t>(std::llround(1.0 / (s.rate * cycle_time_)));
    const bool sample_now = period <= 1 || cycle % period == 0;
    const std::size_t delay = std::min(s.latency, filled_ - 1);
    const double v = history_[(head_ + kMaxLatency - delay) % kMaxLatency][i];
    if (!sample_now || !std::isfinite(v)) {
      // No sample (between camera frames, or the target is lost): hold the last one.
      out.value[i] = held_.value[i];
      out.fresh[i] = false;
      continue;
    }
    out.value[i] = std::clamp(v + s.noise * n, s.lo, s.hi);
    out.fresh[i] = true;
    held_.value[i] = out.value[i];
  }
}

}  // namespace steady::sim
