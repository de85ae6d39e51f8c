#pragma once
// Stepping a computed trajectory cycle by cycle without Generator::update(): for a trajectory
// planned offline (Generator::calculate, plan()), played back at a fixed cycle time. The
// states are those update() would give for the same trajectory, bit for bit (the same cursor
// sampling). Allocates only in the run-time-count constructor.
//
//   TrajectorySampler<6> sampler(trajectory, 0.001);
//   while (sampler.step(p, v, a) == Result::Working) { ... }   // the last step is Finished

#include <algorithm>
#include <cstddef>

#include "steady/otg/dof_array.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg {

template <std::size_t N>
class TrajectorySampler {
 public:
  /// trajectory must outlive the sampler; cycle_time > 0.
  TrajectorySampler(const Trajectory<N>& trajectory, double cycle_time) noexcept
      requires(N != kDynamicDofs)
      : trajectory_(&trajectory), cycle_time_(cycle_time) {}
  TrajectorySampler(const Trajectory<N>& trajectory, double cycle_time) requires(N == kDynamicDofs)
      : trajectory_(&trajectory), cycle_time_(cycle_time), cursors_(trajectory.dofs()) {}

  /// The next cycle: time advances by the cycle time and p, v, a (indexable, one entry per
  /// DOF) receive every DOF's state then. Finished once the time reaches the duration (the
  /// states stay at the end's motion after it), Working before.
  template <class Vector>
  Result step(Vector& p, Vector& v, Vector& a) noexcept {
    time_ += cycle_time_;
    for (std::size_t k = 0; k < trajectory_->dofs(); ++k) {
      const State s = trajectory_->at_time(k, time_, cursors_[k]);
      p[k] = s.p;
      v[k] = s.v;
      a[k] = s.a;
    }
    return time_ >= trajectory_->duration() ? Result::Finished : Result::Working;
  }

  /// Time of the last step [s] (0 before the first).
  double time() const noexcept { return time_; }
  /// Back to the trajectory's start.
  void restart() noexcept {
    time_ = 0.0;
    std::fill(cursors_.begin(), cursors_.end(), Profile::Cursor{});
  }

 private:
  const Trajectory<N>* trajectory_;
  double cycle_time_;
  double time_{0.0};
  DofArray<Profile::Cursor, N> cursors_{};
};

}  // namespace steady::otg
