#include "steady/sim/mujoco_arm.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace steady::sim {
namespace {

int require(const mjModel* m, int type, const char* name, const char* what,
            const std::string& path) {
  const int id = mj_name2id(m, type, name);
  if (id < 0) {
    throw std::runtime_error(path + ": the arm model has no " + what + " named '" + name + "'");
  }
  return id;
}

Eigen::Matrix3d matrix_at(const mjtNum* xmat) {
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = xmat[3 * r + c];
  }
  return R;
}

Eigen::Vector3d vector_at(const mjtNum* v) { return {v[0], v[1], v[2]}; }

}  // namespace

MujocoArmModel::MujocoArmModel(const std::string& path) : path_(path) {
  char error[1000] = "";
  model_ = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (model_ == nullptr) {
    throw std::runtime_error(path + ": MuJoCo could not load the model: " + error);
  }
  try {
    static const char* const kJointNames[kJoints] = {"j1", "j2", "j3", "j4", "j5", "j6"};
    static const char* const kMotors[kJoints] = {"m1", "m2", "m3", "m4", "m5", "m6"};
    for (std::size_t k = 0; k < kJoints; ++k) {
      const int j = require(model_, mjOBJ_JOINT, kJointNames[k], "joint", path);
      ids_.qpos[k] = model_->jnt_qposadr[j];
      ids_.dof[k] = model_->jnt_dofadr[j];
      ids_.actuator[k] = require(model_, mjOBJ_ACTUATOR, kMotors[k], "actuator", path);
    }
    ids_.force_sensor =
        model_->sensor_adr[require(model_, mjOBJ_SENSOR, "ft_force", "sensor", path)];
    ids_.torque_sensor =
        model_->sensor_adr[require(model_, mjOBJ_SENSOR, "ft_torque", "sensor", path)];
    ids_.range_sensor = model_->sensor_adr[require(model_, mjOBJ_SENSOR, "range", "sensor", path)];
    ids_.ft_site = require(model_, mjOBJ_SITE, "ft_site", "site", path);
    ids_.tcp_site = require(model_, mjOBJ_SITE, "tcp", "site", path);
    ids_.camera_site = require(model_, mjOBJ_SITE, "camera_site", "site", path);
    static const char* const kMarkers[4] = {"target_m1", "target_m2", "target_m3", "target_m4"};
    for (std::size_t i = 0; i < 4; ++i) {
      ids_.target_markers[i] = require(model_, mjOBJ_SITE, kMarkers[i], "site", path);
    }
    ids_.tool_body = require(model_, mjOBJ_BODY, "tool", "body", path);
  } catch (...) {
    mj_deleteModel(model_);
    throw;
  }
}

MujocoArmModel::~MujocoArmModel() { mj_deleteModel(model_); }

double MujocoArmModel::timestep() const noexcept { return model_->opt.timestep; }

MujocoArm::MujocoArm(const MujocoArmModel& model)
    : model_(&model),
      stepped_(mj_copyModel(nullptr, model.get())),
      data_(mj_makeData(model.get())),
      screen_(model.get()),
      disable_flags_(model.get()->opt.disableflags) {
  if (stepped_ == nullptr || data_ == nullptr) {
    mj_deleteData(data_);
    mj_deleteModel(stepped_);
    throw std::runtime_error("MuJoCo could not allocate mjData");
  }
  screen_.prepare(stepped_);
}

MujocoArm::~MujocoArm() {
  mj_deleteData(data_);
  mj_deleteModel(stepped_);
}

void MujocoArm::reset(const JointVector& q) {
  // The reference model: every geom, every sensor.
  const mjModel* m = model_->get();
  mj_resetData(m, data_);
  screened_ = false;
  for (std::size_t k = 0; k < kJoints; ++k) data_->qpos[model_->ids().qpos[k]] = q[k];
  mj_forward(m, data_);
  // Held at rest: the actuators balance gravity, so that the first sensor readout sees a
  // still arm (not one that starts to fall).
  for (std::size_t k = 0; k < kJoints; ++k) {
    data_->ctrl[model_->ids().actuator[k]] = data_->qfrc_bias[model_->ids().dof[k]];
  }
  mj_forward(m, data_);
}

void MujocoArm::step(const JointVector& tau, bool sense) {
  for (std::size_t k = 0; k < kJoints; ++k) data_->ctrl[model_->ids().actuator[k]] = tau[k];
  // (qvel) => the travel bound: this step collides at qpos, h·qvel past the last poses.
  const mjModel* m = stepped_;
  double rate = 0.0;
  for (std::size_t k = 0; k < kJoints; ++k) rate += std::abs(data_->qvel[model_->ids().dof[k]]);
  const double step_travel = m->opt.timestep * screen_.travel_reach() * rate;
  travel_ += step_travel;
  // (geom poses of the last step) => the geoms within reach => stepped_'s contype/conaffinity
  if (!screened_ || travel_ > ContactScreen::kSafety) {
    kept_ = screen_.screen(data_, stepped_);
    travel_ = step_travel;
    screened_ = true;
  }
  stepped_->opt.disableflags =
      disable_flags_ | (sense ? 0 : mjDSBL_SENSOR) | (kept_ == 0 ? mjDSBL_CONTACT : 0);
  // At most one pair in reach, a predefined one: collide it alone, without the broad phase
  // (its principal axes were most of the collision stage's cost while the tip touches).
  stepped_->opt.collision = screen_.pair_mode() ? mjCOL_PAIR : model_->get()->opt.collision;
  // (qpos, qvel, ctrl) => (qpos, qvel of the next step; sensordata, site poses of this one)
  mj_step(stepped_, data_);
}

double MujocoArm::time() const noexcept { return data_->time; }

JointVector MujocoArm::q() const noexcept {
  JointVector q;
  for (std::size_t k = 0; k < kJoints; ++k) q[k] = data_->qpos[model_->ids().qpos[k]];
  return q;
}

JointVector MujocoArm::qd() const noexcept {
  JointVector qd;
  for (std::size_t k = 0; k < kJoints; ++k) qd[k] = data_->qvel[model_->ids().dof[k]];
  return qd;
}

PlantReadout MujocoArm::readout() const noexcept {
  // mj_step leaves sensordata, site poses and actuator forces of the state before the
  // integration; they are consistent with each other, which is what a sensor sees.
  const MujocoArmModel::Ids& ids = model_->ids();
  PlantReadout r;
  r.force_S = vector_at(data_->sensordata + ids.force_sensor);
  r.torque_S = vector_at(data_->sensordata + ids.torque_sensor);
  r.R_WS = matrix_at(data_->site_xmat + 9 * ids.ft_site);
  r.p_WS = vector_at(data_->site_xpos + 3 * ids.ft_site);
  r.range = data_->sensordata[ids.range_sensor];
  r.R_WC = matrix_at(data_->site_xmat + 9 * ids.camera_site);
  r.p_WC = vector_at(data_->site_xpos + 3 * ids.camera_site);
  for (std::size_t i = 0; i < 4; ++i) {
    r.p_W_markers[i] = vector_at(data_->site_xpos + 3 * ids.target_markers[i]);
  }
  for (std::size_t k = 0; k < kJoints; ++k) r.tau[k] = data_->actuator_force[ids.actuator[k]];
  r.p_WT = vector_at(data_->site_xpos + 3 * ids.tcp_site);
  r.contacts = data_->ncon;
  return r;
}

}  // namespace steady::sim
