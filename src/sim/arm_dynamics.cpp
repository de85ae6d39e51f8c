#include "steady/sim/arm_dynamics.hpp"

#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntarrayvel.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>

namespace steady::sim {
namespace {

KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

// Link frames as kdl_parser builds them: segment k's joint turns about joint_axis[k] through
// joint_position[k] (in link k-1), and its tip frame is link k's frame, so that the inertia
// is given in the link frame. The armature is KDL's joint inertia. A last fixed segment
// reaches the TCP.
KDL::Chain build_chain(const ArmDescription& d) {
  KDL::Chain chain;
  for (std::size_t k = 0; k < kJoints; ++k) {
    const KDL::Vector origin = to_kdl(d.joint_position[k]);
    const KDL::Joint joint(origin, to_kdl(d.joint_axis[k]), KDL::Joint::RotAxis, 1.0, 0.0,
                           d.armature[k]);
    const LinkInertia& l = d.links[k];
    const KDL::RigidBodyInertia inertia(
        l.mass, to_kdl(l.com),
        KDL::RotationalInertia(l.inertia.x(), l.inertia.y(), l.inertia.z(), 0.0, 0.0, 0.0));
    chain.addSegment(KDL::Segment(joint, KDL::Frame(origin), inertia));
  }
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::Fixed), KDL::Frame(to_kdl(d.p_6T))));
  return chain;
}

Pose to_pose(const KDL::Frame& f) {
  Pose p;
  p.p_WT = Eigen::Vector3d(f.p.x(), f.p.y(), f.p.z());
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) p.R_WT(r, c) = f.M(r, c);
  }
  return p;
}

}  // namespace

struct ArmDynamics::Solvers {
  explicit Solvers(const ArmDescription& d)
      : chain(build_chain(d)),
        fk(chain),
        jac_solver(chain),
        jac_dot_solver(chain),
        id_solver(chain, KDL::Vector(0.0, 0.0, -9.81)),
        dyn_param(chain, KDL::Vector(0.0, 0.0, -9.81)),
        q(kJoints),
        qd(kJoints),
        qdd(kJoints),
        tau(kJoints),
        q_vel(kJoints),
        jacobian(kJoints),
        mass(kJoints),
        wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {}

  void load(const JointVector& in, KDL::JntArray& out) const {
    for (std::size_t k = 0; k < kJoints; ++k) out(static_cast<unsigned>(k)) = in[k];
  }

  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac_solver;
  KDL::ChainJntToJacDotSolver jac_dot_solver;
  KDL::ChainIdSolver_RNE id_solver;
  KDL::ChainDynParam dyn_param;
  // Scratch, sized once for the six joints.
  KDL::JntArray q, qd, qdd, tau;
  KDL::JntArrayVel q_vel;
  KDL::Jacobian jacobian;
  KDL::JntSpaceInertiaMatrix mass;
  KDL::Wrenches wrenches;
};

ArmDynamics::ArmDynamics(const ArmDescription& description)
    : description_(description),
      kinematics_(description),
      newton_euler_(description),
      solvers_(std::make_unique<Solvers>(description)) {}

ArmDynamics::~ArmDynamics() = default;

Pose ArmDynamics::tcp_pose(const JointVector& q) {
  Pose p;
  kinematics_.tcp_pose(q, p.p_WT, p.R_WT);
  return p;
}

Matrix6 ArmDynamics::jacobian(const JointVector& q) { return kinematics_.jacobian(q); }

Matrix6 ArmDynamics::jacobian(const JointVector& q, Pose& X_WT) {
  return kinematics_.jacobian(q, X_WT.p_WT, X_WT.R_WT);
}

Pose ArmDynamics::tcp_pose_kdl(const JointVector& q) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  KDL::Frame f;
  s.fk.JntToCart(s.q, f);
  return to_pose(f);
}

Pose ArmDynamics::flange_pose(const JointVector& q) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  KDL::Frame f;
  s.fk.JntToCart(s.q, f, static_cast<int>(kJoints));
  return to_pose(f * KDL::Frame(to_kdl(description_.p_6F)));
}

Matrix6 ArmDynamics::jacobian_kdl(const JointVector& q) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  s.jac_solver.JntToJac(s.q, s.jacobian);
  return s.jacobian.data;
}

Vector6 ArmDynamics::jacobian_dot_qdot(const JointVector& q, const JointVector& qd) {
  return kinematics_.jacobian_dot_qdot(q, qd);
}

Vector6 ArmDynamics::jacobian_dot_qdot_kdl(const JointVector& q, const JointVector& qd) {
  Solvers& s = *solvers_;
  s.load(q, s.q_vel.q);
  s.load(qd, s.q_vel.qdot);
  KDL::Twist t;
  s.jac_dot_solver.JntToJacDot(s.q_vel, t);
  Vector6 out;
  out << t.vel.x(), t.vel.y(), t.vel.z(), t.rot.x(), t.rot.y(), t.rot.z();
  return out;
}

JointVector ArmDynamics::inverse_dynamics(const JointVector& q, const JointVector& qd,
                                          const JointVector& qdd) {
  return newton_euler_.torques(q, qd, qdd);
}

JointVector ArmDynamics::inverse_dynamics_kdl(const JointVector& q, const JointVector& qd,
                                              const JointVector& qdd) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  s.load(qd, s.qd);
  s.load(qdd, s.qdd);
  s.id_solver.CartToJnt(s.q, s.qd, s.qdd, s.wrenches, s.tau);
  JointVector tau = s.tau.data;
  tau += description_.damping.cwiseProduct(qd);
  return tau;
}

Matrix6 ArmDynamics::mass_matrix(const JointVector& q) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  s.dyn_param.JntToMass(s.q, s.mass);
  Matrix6 m = s.mass.data;
  return m;
}

JointVector ArmDynamics::gravity(const JointVector& q) {
  Solvers& s = *solvers_;
  s.load(q, s.q);
  s.dyn_param.JntToGravity(s.q, s.tau);
  return s.tau.data;
}

}  // namespace steady::sim
