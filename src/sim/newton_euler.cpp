#include "steady/sim/newton_euler.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "steady/sim/chain_kinematics.hpp"

namespace steady::sim {
namespace {

constexpr double kGravity = 9.81;  // [m/s²], along −z of the world, as in the KDL chain

}  // namespace

NewtonEuler::NewtonEuler(const ArmDescription& d) {
  for (std::size_t i = 0; i < kJoints; ++i) {
    Link& l = links_[i];
    l.p = d.joint_position[i];
    l.z = d.joint_axis[i].normalized();
    l.mass = d.links[i].mass;
    l.com = d.links[i].com;
    l.I = d.links[i].inertia.asDiagonal();
    l.armature = d.armature[static_cast<Eigen::Index>(i)];
    l.damping = d.damping[static_cast<Eigen::Index>(i)];
  }
}

JointVector NewtonEuler::torques(const JointVector& q, const JointVector& qd,
                                 const JointVector& qdd) const noexcept {
  std::array<Eigen::Matrix3d, kJoints> R;
  std::array<Eigen::Vector3d, kJoints> F, N;
  // (q, q̇, q̈) => per link R_i, F_i, N_i: the forward pass from the base.
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
  Eigen::Vector3d a(0.0, 0.0, kGravity);
  for (std::size_t i = 0; i < kJoints; ++i) {
    const Link& l = links_[i];
    const auto k = static_cast<Eigen::Index>(i);
    R[i] = axis_rotation(l.z, q[k]);
    const Eigen::Vector3d a_origin = a + alpha.cross(l.p) + w.cross(w.cross(l.p));
    const Eigen::Vector3d wz = l.z * qd[k];
    w = R[i].transpose() * w + wz;
    alpha = R[i].transpose() * alpha + l.z * qdd[k] + w.cross(wz);
    a = R[i].transpose() * a_origin;
    const Eigen::Vector3d a_com = a + alpha.cross(l.com) + w.cross(w.cross(l.com));
    F[i] = l.mass * a_com;
    N[i] = l.I * alpha + w.cross(l.I * w);
  }
  // (F_i, N_i) => τ: the backward pass from the tool.
  JointVector tau;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  for (std::size_t i = kJoints; i-- > 0;) {
    const Link& l = links_[i];
    const auto k = static_cast<Eigen::Index>(i);
    Eigen::Vector3d f_child = Eigen::Vector3d::Zero(), n_child = Eigen::Vector3d::Zero();
    if (i + 1 < kJoints) {
      f_child = R[i + 1] * f;
      n_child = R[i + 1] * n + links_[i + 1].p.cross(f_child);
    }
    f = F[i] + f_child;
    n = N[i] + l.com.cross(F[i]) + n_child;
    tau[k] = l.z.dot(n) + l.armature * qdd[k] + l.damping * qd[k];
  }
  return tau;
}

}  // namespace steady::sim
