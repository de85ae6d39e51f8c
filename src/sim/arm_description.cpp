#include "steady/sim/arm_description.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Published RX60 data: joint ranges and nominal speeds.
JointLimits rx60_published_limits() {
  JointLimits l;
  l.q_max << 160.0, 127.5, 134.5, 270.0, 120.5, 270.0;
  l.q_min << -160.0, -127.5, -134.5, -270.0, -109.5, -270.0;
  l.qd_max << 287.0, 287.0, 319.0, 410.0, 320.0, 700.0;
  l.q_max *= kDeg;
  l.q_min *= kDeg;
  l.qd_max *= kDeg;
  // Estimates (not published), the same as the ctrlrange of models/rx60.xml.
  l.tau_max << 150.0, 200.0, 100.0, 30.0, 30.0, 15.0;
  return l;
}

// Two rigid bodies as one, both given in the same frame.
LinkInertia combine(const LinkInertia& a, const LinkInertia& b) {
  LinkInertia c;
  c.mass = a.mass + b.mass;
  c.com = (a.mass * a.com + b.mass * b.com) / c.mass;
  // Parallel-axis theorem on the principal axes (both bodies' principal axes are the link
  // axes here, and the offsets are along z, so the result stays diagonal in practice; the
  // off-diagonal terms of offsets in x or y are dropped, a small error the controller lives
  // with).
  for (const LinkInertia* part : {&a, &b}) {
    const Eigen::Vector3d d = part->com - c.com;
    c.inertia.x() += part->inertia.x() + part->mass * (d.y() * d.y() + d.z() * d.z());
    c.inertia.y() += part->inertia.y() + part->mass * (d.x() * d.x() + d.z() * d.z());
    c.inertia.z() += part->inertia.z() + part->mass * (d.x() * d.x() + d.y() * d.y());
  }
  return c;
}

int require_id(const mjModel* m, int type, const char* name, const char* what) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::invalid_argument(std::string("arm model: no ") + what + " named '" + name + "'");
  }
  return id;
}

}  // namespace

ArmDescription rx60_controller_description() {
  ArmDescription d;
  // Geometry (published): base->J2 0.341, J2->J3 0.290 with the 0.049 lateral offset,
  // J3->wrist centre 0.310 (split 0.17 + 0.14 at J4), wrist centre->flange 0.065 (J6 sits
  // 0.045 above the wrist centre, the flange 0.020 further).
  d.joint_position = {Eigen::Vector3d(0, 0, 0),        Eigen::Vector3d(0, 0, 0.341),
                      Eigen::Vector3d(0, 0.049, 0.29), Eigen::Vector3d(0, 0, 0.17),
                      Eigen::Vector3d(0, 0, 0.14),     Eigen::Vector3d(0, 0, 0.045)};
  d.joint_axis = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                  Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ()};
  d.p_6F = Eigen::Vector3d(0, 0, 0.02);
  d.p_6T = Eigen::Vector3d(0, 0, 0.15);  // probe tip 0.13 beyond the flange

  // Estimates, a few percent off the simulator's (models/rx60.xml) on purpose.
  d.links[0] = {11.0, {0, 0, 0.25}, {0.10, 0.10, 0.05}};
  d.links[1] = {9.4, {0, 0, 0.15}, {0.09, 0.09, 0.012}};
  d.links[2] = {6.7, {0, 0, 0.065}, {0.028, 0.028, 0.008}};
  d.links[3] = {3.1, {0, 0, 0.07}, {0.008, 0.008, 0.002}};
  d.links[4] = {1.45, {0, 0, 0.02}, {0.0015, 0.0015, 0.001}};
  const LinkInertia flange{0.5, {0, 0, 0.01}, {0.0003, 0.0003, 0.0004}};
  // The tool as the controller knows it: 2.4 kg (the plant's weighs 2.5 kg).
  d.tool = {2.4, {0, 0, 0.05}, {0.004, 0.004, 0.003}};
  LinkInertia tool_in_link6 = d.tool;
  tool_in_link6.com += d.p_6F;
  d.links[5] = combine(flange, tool_in_link6);

  d.armature << 0.28, 0.28, 0.14, 0.04, 0.04, 0.01;
  d.damping << 1.8, 1.8, 0.9, 0.25, 0.25, 0.08;
  d.limits = rx60_published_limits();
  return d;
}

ArmDescription describe_mujoco_arm(const mjModel* m) {
  if (m == nullptr) throw std::invalid_argument("arm model: null mjModel");
  static const char* const kBodies[kJoints] = {"link1", "link2", "link3",
                                               "link4", "link5", "link6"};
  static const char* const kJointNames[kJoints] = {"j1", "j2", "j3", "j4", "j5", "j6"};
  static const char* const kMotors[kJoints] = {"m1", "m2", "m3", "m4", "m5", "m6"};
  ArmDescription d;
  d.limits = rx60_published_limits();
  for (std::size_t k = 0; k < kJoints; ++k) {
    const int b = require_id(m, mjOBJ_BODY, kBodies[k], "body");
    const int j = require_id(m, mjOBJ_JOINT, kJointNames[k], "joint");
    const int a = require_id(m, mjOBJ_ACTUATOR, kMotors[k], "actuator");
    const mjtNum* pos = m->body_pos + 3 * b;
    const mjtNum* jpos = m->jnt_pos + 3 * j;
    d.joint_position[k] = Eigen::Vector3d(pos[0] + jpos[0], pos[1] + jpos[1], pos[2] + jpos[2]);
    const mjtNum* axis = m->jnt_axis + 3 * j;
    d.joint_axis[k] = Eigen::Vector3d(axis[0], axis[1], axis[2]);
    // jnt_pos is the joint's place inside its body; the link frame origin is the body origin.
    const mjtNum* ipos = m->body_ipos + 3 * b;
    const mjtNum* inertia = m->body_inertia + 3 * b;
    d.links[k] = {m->body_mass[b], Eigen::Vector3d(ipos[0], ipos[1], ipos[2]),
                  Eigen::Vector3d(inertia[0], inertia[1], inertia[2])};
    const int dof = m->jnt_dofadr[j];
    d.armature[k] = m->dof_armature[dof];
    d.damping[k] = m->dof_damping[dof];
    d.limits.q_min[k] = m->jnt_range[2 * j];
    d.limits.q_max[k] = m->jnt_range[2 * j + 1];
    d.limits.tau_max[k] = m->actuator_ctrlrange[2 * a + 1];
  }
  const int tool = require_id(m, mjOBJ_BODY, "tool", "body");
  const int tcp = require_id(m, mjOBJ_SITE, "tcp", "site");
  const mjtNum* tool_pos = m->body_pos + 3 * tool;
  d.p_6F = Eigen::Vector3d(tool_pos[0], tool_pos[1], tool_pos[2]);
  const mjtNum* tcp_pos = m->site_pos + 3 * tcp;
  d.p_6T = d.p_6F + Eigen::Vector3d(tcp_pos[0], tcp_pos[1], tcp_pos[2]);
  const mjtNum* ipos = m->body_ipos + 3 * tool;
  const mjtNum* inertia = m->body_inertia + 3 * tool;
  d.tool = {m->body_mass[tool], Eigen::Vector3d(ipos[0], ipos[1], ipos[2]),
            Eigen::Vector3d(inertia[0], inertia[1], inertia[2])};
  LinkInertia tool_in_link6 = d.tool;
  tool_in_link6.com += d.p_6F;
  d.links[5] = combine(d.links[5], tool_in_link6);
  return d;
}

}  // namespace steady::sim
