#include "steady/sim/cartesian.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace steady::sim {

Eigen::Matrix3d rotation_from_angles(const Eigen::Vector3d& r) {
  return (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d angles_from_rotation(const Eigen::Matrix3d& R) {
  // R = Rz Ry Rx: R(2,0) = -sin ry, R(2,1) = cos ry sin rx, R(2,2) = cos ry cos rx,
  // R(1,0) = sin rz cos ry, R(0,0) = cos rz cos ry.
  const double ry = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  const double rx = std::atan2(R(2, 1), R(2, 2));
  const double rz = std::atan2(R(1, 0), R(0, 0));
  return {rx, ry, rz};
}

Eigen::Matrix3d angular_velocity_map(const Eigen::Vector3d& r) {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Matrix3d E;
  E.col(0) = Rz * Ry * Eigen::Vector3d::UnitX();
  E.col(1) = Rz * Eigen::Vector3d::UnitY();
  E.col(2) = Eigen::Vector3d::UnitZ();
  return E;
}

Eigen::Vector3d angular_velocity_map_dot_times(const Eigen::Vector3d& r,
                                               const Eigen::Vector3d& rd) {
  const Eigen::Matrix3d E = angular_velocity_map(r);
  // d/dt (Rz Ry e_x) = (ṙz e_z + ṙy Rz e_y) × (Rz Ry e_x);  d/dt (Rz e_y) = ṙz e_z × (Rz e_y).
  const Eigen::Vector3d w0 = rd.z() * Eigen::Vector3d::UnitZ() + rd.y() * E.col(1);
  const Eigen::Vector3d dcol0 = w0.cross(E.col(0));
  const Eigen::Vector3d dcol1 = (rd.z() * Eigen::Vector3d::UnitZ()).cross(E.col(1));
  return rd.x() * dcol0 + rd.y() * dcol1;
}

Vector6 dofs_from_pose(const Pose& X_WT, const Eigen::Matrix3d& R_WR) {
  Vector6 x;
  x.head<3>() = X_WT.p_WT;
  x.tail<3>() = angles_from_rotation(X_WT.R_WT * R_WR.transpose());
  return x;
}

Pose pose_from_dofs(const Vector6& x, const Eigen::Matrix3d& R_WR) {
  Pose X;
  X.p_WT = x.head<3>();
  X.R_WT = rotation_from_angles(x.tail<3>()) * R_WR;
  return X;
}

Vector6 twist_from_dof_rates(const Vector6& x, const Vector6& xd) {
  Vector6 t;
  t.head<3>() = xd.head<3>();
  t.tail<3>() = angular_velocity_map(x.tail<3>()) * xd.tail<3>();
  return t;
}

Vector6 dof_rates_from_twist(const Vector6& x, const Vector6& twist) {
  Vector6 xd;
  xd.head<3>() = twist.head<3>();
  // E is invertible for |ry| < 90°, which the working range keeps.
  xd.tail<3>() = angular_velocity_map(x.tail<3>()).partialPivLu().solve(twist.tail<3>());
  return xd;
}

Vector6 spatial_acceleration_from_dofs(const Vector6& x, const Vector6& xd, const Vector6& xdd) {
  Vector6 a;
  a.head<3>() = xdd.head<3>();
  a.tail<3>() = angular_velocity_map(x.tail<3>()) * xdd.tail<3>() +
                angular_velocity_map_dot_times(x.tail<3>(), xd.tail<3>());
  return a;
}

Eigen::Vector3d rotation_vector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace steady::sim
