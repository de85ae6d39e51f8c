#pragma once
// The recursive Newton–Euler inverse dynamics of the six-joint chain of an ArmDescription,
// written out for revolute joints in link frames: the joint controllers call it at 10 kHz,
// where KDL's general solver (frames, twists, virtual joint types) was a fifth of a run.
// ArmDynamics::inverse_dynamics_kdl is the reference it is tested against.
//
// Link i's frame sits on joint i at p_i (in link i−1) and is turned by R_i = Rot(z_i, q_i);
// z_i, the axis, is the same in both frames. In link coordinates:
//   forward:  ω_i = R_iᵀ ω_{i−1} + z_i q̇_i
//             α_i = R_iᵀ α_{i−1} + z_i q̈_i + ω_i × z_i q̇_i
//             a_i = R_iᵀ (a_{i−1} + α_{i−1} × p_i + ω_{i−1} × (ω_{i−1} × p_i))   (a_0 = −g)
//             F_i = m_i (a_i + α_i × c_i + ω_i × (ω_i × c_i))
//             N_i = I_i α_i + ω_i × I_i ω_i                  (I_i about the centre of mass c_i)
//   backward: f_i = F_i + R_{i+1} f_{i+1}
//             n_i = N_i + c_i × F_i + R_{i+1} n_{i+1} + p_{i+1} × R_{i+1} f_{i+1}
//             τ_i = z_i · n_i + armature_i q̈_i + damping_i q̇_i

#include <Eigen/Core>
#include <array>

#include "steady/sim/arm_description.hpp"

namespace steady::sim {

class NewtonEuler {
 public:
  explicit NewtonEuler(const ArmDescription& description);

  /// (q, q̇, q̈) => τ = M(q) q̈ + c(q, q̇) + g(q) + friction(q̇), armature included.
  /// No allocation.
  JointVector torques(const JointVector& q, const JointVector& qd,
                      const JointVector& qdd) const noexcept;

 private:
  struct Link {
    Eigen::Vector3d p;  ///< joint position in the parent link
    Eigen::Vector3d z;  ///< unit joint axis
    double mass;
    Eigen::Vector3d com;  ///< in the link frame
    Eigen::Matrix3d I;    ///< about the centre of mass, link frame
    double armature;
    double damping;
  };
  std::array<Link, kJoints> links_;
};

}  // namespace steady::sim
