#include "steady/sim/chain_kinematics.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace steady::sim {

Eigen::Matrix3d axis_rotation(const Eigen::Vector3d& z, double theta) noexcept {
  const double c = std::cos(theta), s = std::sin(theta), t = 1.0 - c;
  Eigen::Matrix3d R;
  R << t * z.x() * z.x() + c, t * z.x() * z.y() - s * z.z(), t * z.x() * z.z() + s * z.y(),
      t * z.x() * z.y() + s * z.z(), t * z.y() * z.y() + c, t * z.y() * z.z() - s * z.x(),
      t * z.x() * z.z() - s * z.y(), t * z.y() * z.z() + s * z.x(), t * z.z() * z.z() + c;
  return R;
}

ChainKinematics::ChainKinematics(const ArmDescription& d) : p_6T_(d.p_6T) {
  for (std::size_t i = 0; i < kJoints; ++i) {
    p_[i] = d.joint_position[i];
    z_[i] = d.joint_axis[i].normalized();
  }
}

void ChainKinematics::tcp_pose(const JointVector& q, Eigen::Vector3d& p_WT,
                               Eigen::Matrix3d& R_WT) const noexcept {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kJoints; ++i) {
    o += R * p_[i];
    R = R * axis_rotation(z_[i], q[static_cast<Eigen::Index>(i)]);
  }
  p_WT = o + R * p_6T_;
  R_WT = R;
}

Matrix6 ChainKinematics::jacobian(const JointVector& q) const noexcept {
  Eigen::Vector3d p_WT;
  Eigen::Matrix3d R_WT;
  return jacobian(q, p_WT, R_WT);
}

Matrix6 ChainKinematics::jacobian(const JointVector& q, Eigen::Vector3d& p_WT,
                                  Eigen::Matrix3d& R_WT) const noexcept {
  std::array<Eigen::Vector3d, kJoints> z_W, o_W;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < kJoints; ++i) {
    o += R * p_[i];
    R = R * axis_rotation(z_[i], q[static_cast<Eigen::Index>(i)]);
    o_W[i] = o;
    z_W[i] = R * z_[i];
  }
  p_WT = o + R * p_6T_;
  R_WT = R;
  Matrix6 J;
  for (std::size_t i = 0; i < kJoints; ++i) {
    const auto c = static_cast<Eigen::Index>(i);
    J.block<3, 1>(0, c) = z_W[i].cross(p_WT - o_W[i]);
    J.block<3, 1>(3, c) = z_W[i];
  }
  return J;
}

Vector6 ChainKinematics::jacobian_dot_qdot(const JointVector& q,
                                           const JointVector& qd) const noexcept {
  std::array<Eigen::Vector3d, kJoints> z_W, o_W, zd_W, od_W;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d o = Eigen::Vector3d::Zero();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();   // angular velocity of the current link
  Eigen::Vector3d od = Eigen::Vector3d::Zero();  // velocity of its origin
  for (std::size_t i = 0; i < kJoints; ++i) {
    const Eigen::Vector3d step = R * p_[i];
    od += w.cross(step);
    o += step;
    R = R * axis_rotation(z_[i], q[static_cast<Eigen::Index>(i)]);
    o_W[i] = o;
    od_W[i] = od;
    z_W[i] = R * z_[i];
    zd_W[i] = w.cross(z_W[i]);
    w += z_W[i] * qd[static_cast<Eigen::Index>(i)];
  }
  const Eigen::Vector3d r_6T = R * p_6T_;
  const Eigen::Vector3d p_WT = o + r_6T;
  const Eigen::Vector3d pd_WT = od + w.cross(r_6T);
  Vector6 out = Vector6::Zero();
  for (std::size_t i = 0; i < kJoints; ++i) {
    const double rate = qd[static_cast<Eigen::Index>(i)];
    out.head<3>() += rate * (zd_W[i].cross(p_WT - o_W[i]) + z_W[i].cross(pd_WT - od_W[i]));
    out.tail<3>() += rate * zd_W[i];
  }
  return out;
}

}  // namespace steady::sim
