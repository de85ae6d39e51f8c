#pragma once
// What the controller believes about the arm: geometry, joint limits, link inertias. This is
// the controller-side model, separate from the simulator's MJCF file, so that model mismatch
// is real. rx60_controller_description() gives the numbers the controller uses;
// describe_mujoco_arm() reads the simulator's numbers (tests use it to check that both models
// share the geometry).

#include <Eigen/Core>
#include <array>
#include <cstddef>

struct mjModel_;

namespace steady::sim {

inline constexpr std::size_t kJoints = 6;
inline constexpr std::size_t kCartesianDofs = 6;

using JointVector = Eigen::Matrix<double, 6, 1>;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

/// Joint-space bounds.
struct JointLimits {
  JointVector q_min;    ///< [rad]
  JointVector q_max;    ///< [rad]
  JointVector qd_max;   ///< nominal joint speeds [rad/s]
  JointVector tau_max;  ///< actuator torque limits [N m]
};

/// One rigid link in its own frame (origin on its joint axis).
struct LinkInertia {
  double mass{0.0};                                  ///< [kg]
  Eigen::Vector3d com{Eigen::Vector3d::Zero()};      ///< centre of mass in the link frame
  Eigen::Vector3d inertia{Eigen::Vector3d::Zero()};  ///< principal moments at the com [kg m^2]
};

/// A serial arm of six revolute joints. Joint k sits at joint_position[k] in the frame of
/// link k-1 (link 0 is the world), turns about joint_axis[k]; at q = 0 all link frames are
/// parallel to the world.
struct ArmDescription {
  std::array<Eigen::Vector3d, kJoints> joint_position;
  std::array<Eigen::Vector3d, kJoints> joint_axis;
  /// The TCP in the frame of link 6 (the tool is rigid on the flange).
  Eigen::Vector3d p_6T{Eigen::Vector3d::Zero()};
  /// The flange (force/torque sensor) in the frame of link 6.
  Eigen::Vector3d p_6F{Eigen::Vector3d::Zero()};
  /// Links 1..6; link 6 includes the tool.
  std::array<LinkInertia, kJoints> links;
  /// The tool alone (for gravity compensation of the force/torque sensor), in the flange frame.
  LinkInertia tool;
  JointVector armature{JointVector::Zero()};  ///< reflected rotor inertia [kg m^2]
  JointVector damping{JointVector::Zero()};   ///< viscous joint friction [N m s/rad]
  JointLimits limits;
};

/// The RX60's published geometry, ranges and speeds, with the controller's *estimates* of
/// masses, inertias, friction and torque limits. The inertial numbers differ from those in
/// models/rx60.xml by a few percent on purpose (the controller never knows the plant exactly).
ArmDescription rx60_controller_description();

/// The simulator's own numbers, read from a loaded MJCF model (bodies link1..link6, tool,
/// joints j1..j6, actuators m1..m6, sites tcp and ft_site). Throws std::invalid_argument
/// naming what is missing.
ArmDescription describe_mujoco_arm(const mjModel_* model);

}  // namespace steady::sim
