#pragma once
// The computed motion of all DOFs: a profile per DOF and the common duration.

#include <algorithm>
#include <cstddef>
#include <optional>
#include <span>

#include "steady/otg/calculator.hpp"
#include "steady/otg/dof_array.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/profile.hpp"
#include "steady/otg/queries.hpp"

namespace steady::otg {

template <std::size_t N>
class Trajectory {
 public:
  Trajectory() requires(N != kDynamicDofs) = default;
  explicit Trajectory(std::size_t dofs) requires(N == kDynamicDofs)
      : profiles_(dofs), problems_(dofs), minimum_durations_(dofs, 0.0) {}

  // The doubles' size: a shift, where the profiles' (480 bytes each) is a multiplication.
  std::size_t dofs() const noexcept { return minimum_durations_.size(); }
  /// Time until every DOF has arrived.
  double duration() const noexcept { return duration_; }
  /// Each DOF's motion (brake pre-profile included).
  const Profile& profile(std::size_t dof) const noexcept { return profiles_[dof]; }
  /// The shortest duration this DOF alone could reach (before synchronization). A
  /// synchronized DOF other than the limiting one has a profile of the trajectory's duration,
  /// which shows its minimum is no longer, and the calculation leaves the minimum itself
  /// unknown (working every one out would cost half as much again as the calculation: +50% on
  /// the 6-DOF position benchmark): then each call works it out from the stored problem (one
  /// DOF's step 1: microseconds, no allocation). A pure function of the trajectory, which it
  /// never writes: safe from several threads.
  double minimum_duration(std::size_t dof) const noexcept {
    const double m = minimum_durations_[dof];
    return m == m ? m : otg::minimum_duration(problems_[dof]);  // NaN: not known
  }

  /// State of one DOF at time t since the start.
  State at_time(std::size_t dof, double t) const noexcept { return profiles_[dof].at(t); }
  /// The same, sampled forward in time with a cursor per DOF (Profile::at).
  State at_time(std::size_t dof, double t, Profile::Cursor& cursor) const noexcept {
    return profiles_[dof].at(t, cursor);
  }
  /// States of all DOFs at time t.
  template <class Vector>
  void at_time(double t, Vector& p, Vector& v, Vector& a) const noexcept {
    for (std::size_t k = 0; k < profiles_.size(); ++k) {
      const State s = profiles_[k].at(t);
      p[k] = s.p;
      v[k] = s.v;
      a[k] = s.a;
    }
  }

  /// Queries of one DOF's motion over [0, duration()] (queries.hpp): the first time it is at a
  /// position (brake pre-profile included; nothing if never), its position extrema with their
  /// times, its jerk and the index of its segment at time t (profile(dof).size() once it holds
  /// after its end).
  std::optional<double> first_time_at_position(std::size_t dof, double position) const noexcept {
    return otg::first_time_at_position(profiles_[dof], position, duration_);
  }
  PositionExtrema position_extrema(std::size_t dof) const noexcept {
    return otg::position_extrema(profiles_[dof], duration_);
  }
  double jerk_at(std::size_t dof, double t) const noexcept {
    return otg::jerk_at(profiles_[dof], t);
  }
  std::size_t segment_index(std::size_t dof, double t) const noexcept {
    return otg::segment_index(profiles_[dof], t);
  }

  // Written by the calculator.
  std::span<Profile> mutable_profiles() noexcept { return profiles_; }
  std::span<double> mutable_minimum_durations() noexcept { return minimum_durations_; }
  /// The problems it was planned for (minimum_duration works out an unknown one from them).
  std::span<DofProblem> mutable_problems() noexcept { return problems_; }
  void set_duration(double duration) noexcept { duration_ = duration; }

 private:
  DofArray<Profile, N> profiles_{};
  DofArray<DofProblem, N> problems_{};
  DofArray<double, N> minimum_durations_{};  // NaN where the calculation did not need one
  double duration_{0.0};
};

}  // namespace steady::otg
