#pragma once
// Sensor models on top of the simulator's raw quantities, once per 1 kHz cycle:
//
//   (PlantReadout) => physical value => latency (ring of past values) => sample-and-hold at
//   the sensor's rate => + Gaussian noise => metering range (the sensor saturates)
//   => (SensorReadings), then the FaultInjector.
//
// - force/torque at the flange: the wrench the tool applies to the environment, in the
//   world frame, torques about the TCP. The tool's weight is compensated with the
//   controller's estimate of the tool (so a mass error shows as a small offset), and so is
//   its inertia, m·a, with the TCP acceleration the controller commanded last (the sensor
//   would otherwise read several newtons whenever the arm accelerates).
// - rangefinder: MuJoCo's ray distance (nothing hit reads as the top of the range).
// - camera: pinhole projection of the target's four marker points; features are their
//   centroid (u, v) and mean side length, in pixels. No rendering.
// - joint torques: the applied actuator torques.

#include <array>
#include <cstddef>
#include <random>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/mujoco_arm.hpp"
#include "steady/sim/sensor_channels.hpp"

namespace steady::sim {

/// One physical sensor's model.
struct SensorSpec {
  double rate{1000.0};     ///< samples per second (<= the control rate)
  std::size_t latency{0};  ///< delay in control cycles (< kMaxLatency)
  double noise{0.0};       ///< standard deviation (units of the channel)
  double lo{-1e9};         ///< metering range: readings clip to [lo, hi]
  double hi{1e9};
};

struct CameraIntrinsics {
  double focal{600.0};   ///< [px]
  double cx{320.0};      ///< [px]
  double cy{240.0};      ///< [px]
  double width{640.0};   ///< [px]
  double height{480.0};  ///< [px]
};

struct SensorSuiteConfig {
  /// The force/torque sensor's force and torque channels (one sensor: same rate, latency).
  SensorSpec ft_force{1000.0, 0, 0.2, -400.0, 400.0};
  SensorSpec ft_torque{1000.0, 0, 0.01, -40.0, 40.0};
  SensorSpec range{1000.0, 0, 0.0003, 0.02, 0.5};
  /// Image features; the range clips u, v and the size alike.
  SensorSpec camera{100.0, 2, 0.2, 0.0, 640.0};
  SensorSpec joint_torque{1000.0, 0, 0.05, -1e9, 1e9};
  CameraIntrinsics intrinsics{};
};

/// Longest sensor latency in cycles.
inline constexpr std::size_t kMaxLatency = 64;

class SensorSuite {
 public:
  /// tool: the controller's estimate of the tool (gravity compensation of the F/T sensor);
  /// p_FT: the TCP in the flange frame. Throws std::invalid_argument for a bad spec.
  SensorSuite(const SensorSuiteConfig& config, const LinkInertia& tool, const Eigen::Vector3d& p_FT,
              double cycle_time);

  /// The physical (noise-free, undelayed) channel values of this readout; a_WT is the TCP
  /// acceleration used for the tool's inertia.
  std::array<double, kSensorChannels> physical(
      const PlantReadout& readout, const Eigen::Vector3d& a_WT = Eigen::Vector3d::Zero()) const;
  /// One cycle: latency, sample-and-hold, noise, range. cycle is the control cycle index.
  void read(const PlantReadout& readout, const Eigen::Vector3d& a_WT, std::uint64_t cycle,
            std::mt19937_64& rng, SensorReadings& out);

  /// Projects a world point with the camera pose of the readout: (u, v) [px], and depth [m].
  Eigen::Vector3d project(const PlantReadout& readout, const Eigen::Vector3d& p_W) const;

  const SensorSuiteConfig& config() const noexcept { return config_; }

 private:
  const SensorSpec& spec(SensorChannel channel) const noexcept;

  SensorSuiteConfig config_;
  LinkInertia tool_;
  Eigen::Vector3d p_FT_;
  double cycle_time_;
  std::array<std::array<double, kSensorChannels>, kMaxLatency> history_{};
  std::size_t head_{0};
  std::size_t filled_{0};
  SensorReadings held_{};
};

}  // namespace steady::sim
