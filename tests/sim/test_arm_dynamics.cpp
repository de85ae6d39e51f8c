// The KDL chain built in code against MuJoCo: with the simulator's own numbers the two must
// agree to rounding (forward kinematics, Jacobian, J̇q̇, inverse dynamics, mass matrix).

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <random>

#include "sim_paths.hpp"
#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/mujoco_arm.hpp"

namespace steady::sim {
namespace {

class ArmDynamicsTest : public ::testing::Test {
 protected:
  ArmDynamicsTest()
      : model_(test::model_path()), arm_(model_), dyn_(describe_mujoco_arm(model_.get())) {}

  // A random state within the joint ranges (seeded).
  void random_state(std::mt19937_64& rng, JointVector& q, JointVector& qd, JointVector& qdd) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const JointLimits& l = dyn_.description().limits;
    for (int j = 0; j < 6; ++j) {
      q[j] = 0.5 * (l.q_min[j] + l.q_max[j]) + 0.45 * (l.q_max[j] - l.q_min[j]) * u(rng);
      qd[j] = 2.0 * u(rng);
      qdd[j] = 5.0 * u(rng);
    }
  }

  MujocoArmModel model_;
  MujocoArm arm_;
  ArmDynamics dyn_;
};

TEST_F(ArmDynamicsTest, MatchesMujocoOnRandomStates) {
  std::mt19937_64 rng(42);
  // A copy of the model without contacts and joint limits: random poses hit the table, and
  // inverse dynamics would then include the contact forces.
  char error[500] = "";
  mjModel* m = mj_loadXML(test::model_path().c_str(), nullptr, error, sizeof(error));
  ASSERT_NE(m, nullptr) << error;
  m->opt.disableflags |= mjDSBL_CONTACT | mjDSBL_LIMIT;
  mjData* d = mj_makeData(m);
  const int tcp = model_.ids().tcp_site;
  const int ft = model_.ids().ft_site;
  for (int trial = 0; trial < 50; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      d->qpos[j] = q[j];
      d->qvel[j] = qd[j];
      d->qacc[j] = qdd[j];
    }
    mj_inverse(m, d);  // also computes positions, M (qM) and the site poses
    const Pose X = dyn_.tcp_pose(q);
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(X.p_WT[i], d->site_xpos[3 * tcp + i], 1e-12);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(X.R_WT(i, c), d->site_xmat[9 * tcp + 3 * i + c], 1e-12);
    }
    const Pose F = dyn_.flange_pose(q);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(F.p_WT[i], d->site_xpos[3 * ft + i], 1e-12);

    double jp[18], jr[18];
    mj_jacSite(m, d, jp, jr, tcp);
    const Matrix6 J = dyn_.jacobian(q);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 6; ++c) {
        EXPECT_NEAR(J(r, c), jp[6 * r + c], 1e-12);
        EXPECT_NEAR(J(r + 3, c), jr[6 * r + c], 1e-12);
      }
    }
    const JointVector tau = dyn_.inverse_dynamics(q, qd, qdd);
    for (int j = 0; j < 6; ++j) EXPECT_NEAR(tau[j], d->qfrc_inverse[j], 1e-9) << "joint " << j;

    double M[36];
    mj_fullM(m, M, d->qM);
    const Matrix6 Mk = dyn_.mass_matrix(q);
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < 6; ++c) EXPECT_NEAR(Mk(r, c), M[6 * r + c], 1e-12);
    }
  }
  mj_deleteData(d);
  mj_deleteModel(m);
}

TEST_F(ArmDynamicsTest, JacobianDotTimesVelocityIsTheDerivativeOfJ) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    // Central difference of J along q̇: (J(q + h q̇) − J(q − h q̇)) / 2h · q̇, error O(h²).
    const double h = 1e-6;
    const Vector6 numeric =
        (dyn_.jacobian(q + h * qd) - dyn_.jacobian(q - h * qd)) / (2.0 * h) * qd;
    EXPECT_LT((numeric - dyn_.jacobian_dot_qdot(q, qd)).norm(), 1e-6);
  }
}

// The Newton–Euler recursion of the joint controllers against KDL's general solver on the
// same chain: both compute M q̈ + c + g + friction exactly, so they agree to rounding (torques
// of up to a few hundred N m; 1e-11 N m is a few hundred ulps).
TEST_F(ArmDynamicsTest, NewtonEulerMatchesKdl) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    const JointVector ne = dyn_.inverse_dynamics(q, qd, qdd);
    const JointVector kdl = dyn_.inverse_dynamics_kdl(q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(ne[j], kdl[j], 1e-11 * (1.0 + std::abs(kdl[j])))
          << "trial " << trial << " joint " << j;
    }
  }
}

// The same on a chain whose axes are not all coordinate axes (NewtonEuler turns vectors
// about coordinate axes by plane rotations, any other axis by the Rodrigues matrix): joint 2
// tilted, joint 4 reversed, joint 6 along x; the RX60's own axes are all +z or +y.
TEST_F(ArmDynamicsTest, NewtonEulerMatchesKdlOnGeneralAxes) {
  ArmDescription d = describe_mujoco_arm(model_.get());
  d.joint_axis[1] = Eigen::Vector3d(0.0, 0.6, 0.8);
  d.joint_axis[3] = Eigen::Vector3d(0.0, 0.0, -1.0);
  d.joint_axis[5] = Eigen::Vector3d(1.0, 0.0, 0.0);
  ArmDynamics general(d);
  std::mt19937_64 rng(23);
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    const JointVector ne = general.inverse_dynamics(q, qd, qdd);
    const JointVector kdl = general.inverse_dynamics_kdl(q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(ne[j], kdl[j], 1e-11 * (1.0 + std::abs(kdl[j])))
          << "trial " << trial << " joint " << j;
    }
  }
}

// The written-out kinematics against KDL's solvers on the same chain (lengths below 1.2 m:
// 1e-13 is a few hundred ulps).
TEST_F(ArmDynamicsTest, ChainKinematicsMatchesKdl) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    const Pose X = dyn_.tcp_pose(q), Xk = dyn_.tcp_pose_kdl(q);
    EXPECT_LT((X.p_WT - Xk.p_WT).norm(), 1e-13) << "trial " << trial;
    EXPECT_LT((X.R_WT - Xk.R_WT).norm(), 1e-13) << "trial " << trial;
    EXPECT_LT((dyn_.jacobian(q) - dyn_.jacobian_kdl(q)).norm(), 1e-13) << "trial " << trial;
  }
}

// J with X_WT from the same pass: exactly (bit for bit) tcp_pose and the plain jacobian, so
// that the IK can take both from one call without changing a digit of the logs.
TEST_F(ArmDynamicsTest, JacobianWithPoseIsBitIdentical) {
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    Pose X;
    const Matrix6 J = dyn_.jacobian(q, X);
    const Pose X_ref = dyn_.tcp_pose(q);
    EXPECT_TRUE(J == dyn_.jacobian(q)) << "trial " << trial;
    EXPECT_TRUE(X.p_WT == X_ref.p_WT) << "trial " << trial;
    EXPECT_TRUE(X.R_WT == X_ref.R_WT) << "trial " << trial;
  }
}

// The written-out J̇q̇ against KDL's JntToJacDot (joint rates of up to a few rad/s: J̇q̇ of
// up to some tens of m/s²; 1e-12 is a few hundred ulps of that).
TEST_F(ArmDynamicsTest, JacobianDotMatchesKdl) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 1000; ++trial) {
    JointVector q, qd, qdd;
    random_state(rng, q, qd, qdd);
    const Vector6 ours = dyn_.jacobian_dot_qdot(q, qd);
    const Vector6 kdl = dyn_.jacobian_dot_qdot_kdl(q, qd);
    EXPECT_LT((ours - kdl).norm(), 1e-12 * (1.0 + kdl.norm())) << "trial " << trial;
  }
}

TEST_F(ArmDynamicsTest, GravityIsInverseDynamicsAtRestWithoutFriction) {
  std::mt19937_64 rng(3);
  JointVector q, qd, qdd;
  random_state(rng, q, qd, qdd);
  const JointVector g = dyn_.gravity(q);
  const JointVector id = dyn_.inverse_dynamics(q, JointVector::Zero(), JointVector::Zero());
  EXPECT_LT((g - id).norm(), 1e-9);
  // At the zero pose the arm stands upright: J2 and J3 carry no gravity torque.
  const JointVector g0 = dyn_.gravity(JointVector::Zero());
  EXPECT_NEAR(g0[1], 0.0, 1e-9);
  EXPECT_NEAR(g0[2], 0.0, 1e-9);
}

}  // namespace
}  // namespace steady::sim
