#pragma once
// The simulated plant: the MJCF arm in MuJoCo 2.2. MujocoArmModel is the immutable model
// (mjModel and the ids the simulation needs); MujocoArm is one run's state (mjData), stepped
// at the model's time step (10 kHz) with joint torques.
//
//   (τ) => MujocoArm::step => (qpos, qvel, sensordata, contacts)

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "steady/sim/arm_description.hpp"
#include "steady/sim/contact_screen.hpp"

struct mjModel_;
struct mjData_;

namespace steady::sim {

class MujocoArmModel {
 public:
  /// Loads an MJCF file. Throws std::runtime_error with MuJoCo's message, or naming the
  /// missing joint, actuator, site or sensor.
  explicit MujocoArmModel(const std::string& path);
  ~MujocoArmModel();
  MujocoArmModel(const MujocoArmModel&) = delete;
  MujocoArmModel& operator=(const MujocoArmModel&) = delete;

  const mjModel_* get() const noexcept { return model_; }
  /// The physics time step [s].
  double timestep() const noexcept;
  const std::string& path() const noexcept { return path_; }

  /// Addresses into mjData, resolved once.
  struct Ids {
    std::array<int, kJoints> qpos{};
    std::array<int, kJoints> dof{};
    std::array<int, kJoints> actuator{};
    int force_sensor{0};   ///< sensordata address of ft_force
    int torque_sensor{0};  ///< sensordata address of ft_torque
    int range_sensor{0};   ///< sensordata address of range
    int ft_site{0};
    int tcp_site{0};
    int camera_site{0};
    std::array<int, 4> target_markers{};
    int tool_body{0};
  };
  const Ids& ids() const noexcept { return ids_; }

 private:
  mjModel_* model_{nullptr};
  std::string path_;
  Ids ids_{};
};

/// Raw quantities from the simulator, before any sensor model.
struct PlantReadout {
  Eigen::Vector3d force_S{Eigen::Vector3d::Zero()};   ///< parent on tool, in the sensor frame
  Eigen::Vector3d torque_S{Eigen::Vector3d::Zero()};  ///< about the sensor origin
  Eigen::Matrix3d R_WS{Eigen::Matrix3d::Identity()};  ///< sensor (flange) frame
  Eigen::Vector3d p_WS{Eigen::Vector3d::Zero()};
  double range{-1.0};                                 ///< -1: nothing hit
  Eigen::Vector3d p_WC{Eigen::Vector3d::Zero()};      ///< camera
  Eigen::Matrix3d R_WC{Eigen::Matrix3d::Identity()};  ///< camera: z is the optical axis
  std::array<Eigen::Vector3d, 4> p_W_markers{};       ///< target marker points
  JointVector tau{JointVector::Zero()};               ///< applied actuator torques
  Eigen::Vector3d p_WT{Eigen::Vector3d::Zero()};      ///< true TCP (for checks only)
  int contacts{0};
};

class MujocoArm {
 public:
  explicit MujocoArm(const MujocoArmModel& model);
  ~MujocoArm();
  MujocoArm(const MujocoArm&) = delete;
  MujocoArm& operator=(const MujocoArm&) = delete;

  /// Time zero, at rest at q, held by torques that balance gravity; positions and sensors
  /// computed.
  void reset(const JointVector& q);
  /// One physics step with these joint torques (clamped again to the ctrlrange by MuJoCo).
  /// `sense` false skips MuJoCo's sensor stage (nothing else depends on it): sensordata then
  /// keeps the values of the last sensed step, so readout() is meant for after a sensed one.
  /// Geoms that cannot touch anything in the step are left out of collision detection
  /// (ContactScreen); the step's result is the same as with all of them.
  void step(const JointVector& tau, bool sense = true);

  double time() const noexcept;
  JointVector q() const noexcept;
  JointVector qd() const noexcept;
  PlantReadout readout() const noexcept;

  const MujocoArmModel& model() const noexcept { return *model_; }
  mjData_* data() noexcept { return data_; }

 private:
  const MujocoArmModel* model_;
  /// This run's copy of the model: the screen and the sensor switch write its contype,
  /// conaffinity and disable flags each step (the shared model stays untouched).
  mjModel_* stepped_{nullptr};
  mjData_* data_{nullptr};
  ContactScreen screen_;
  double travel_{0.0};    ///< bound on any geom's travel since the screen's poses [m]
  bool screened_{false};  ///< stepped_'s contype/conaffinity come from a screen
  std::size_t kept_{0};   ///< geoms the screen kept
  int disable_flags_{0};  ///< the model's own
};

}  // namespace steady::sim
