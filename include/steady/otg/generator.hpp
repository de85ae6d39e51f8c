#pragma once
// The on-line trajectory generator: called once per control cycle. An unchanged input only
// samples the stored trajectory; a changed input recomputes it from the given current state.
//
//   (input) => validate => [changed?] step 1, synchronization, step 2 => sample(t + dt)
//           => (output.new_*, result)

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>

#include "steady/otg/calculator.hpp"
#include "steady/otg/dof_array.hpp"
#include "steady/otg/input.hpp"
#include "steady/otg/output.hpp"
#include "steady/otg/problem.hpp"
#include "steady/otg/result.hpp"
#include "steady/otg/trajectory.hpp"

namespace steady::otg {

template <std::size_t N>
class Generator {
 public:
  /// Compile-time DOF count. cycle_time [s]: the period of update() (the time each call advances
  /// the trajectory by) and the unit of discrete durations; required, so that a loop of another
  /// period cannot silently run on a default one (checked by update(): ErrorInvalidCycleTime).
  explicit Generator(double cycle_time) requires(N != kDynamicDofs) : cycle_time_(cycle_time) {}
  /// Run-time DOF count: every buffer is sized here, once.
  Generator(std::size_t dofs, double cycle_time) requires(N == kDynamicDofs)
      : dofs_(dofs),
        active_(dofs),
        scratch_(dofs),
        cursors_(dofs),
        trajectory_(dofs),
        candidate_(dofs),
        per_dof_(dofs),
        active_per_dof_(dofs),
        cycle_time_(cycle_time) {}

  std::size_t dofs() const noexcept {
    // Not a vector's size: that divides by the element's size on every call.
    if constexpr (N == kDynamicDofs) {
      return dofs_;
    } else {
      return N;
    }
  }

  /// The period of update() [s].
  double cycle_time() const noexcept { return cycle_time_; }
  /// A period that changes while the generator runs (a loop that measures its own). The next
  /// update() advances by it; with discrete durations a new value recalculates. Allocates
  /// nothing.
  void set_cycle_time(double cycle_time) noexcept { cycle_time_ = cycle_time; }

  /// One control cycle. On error the output keeps its last valid values.
  Result update(const InputParameters<N>& input, OutputParameters<N>& output) noexcept {
    output.new_calculation = false;
    output.calculation_duration_us = 0.0;
    Result r = check_sizes(input);
    if (is_error(r)) return r;
    if (!(cycle_time_ > 0.0) || !(cycle_time_ < 1e300)) {
      set_error(error_, Result::ErrorInvalidCycleTime, -1, cycle_time_,
                "cycle time %.17g s must be positive and finite", cycle_time_);
      return Result::ErrorInvalidCycleTime;
    }
    // The input is compared where it is; it is copied only when it changed.
    const bool changed = !has_trajectory_ || !same_options(input) || !same_input(input);
    if (changed) {
      copy_input(input, candidate_.mutable_problems());
      const auto start = std::chrono::steady_clock::now();
      r = compute(candidate_);
      const auto stop = std::chrono::steady_clock::now();
      output.calculation_duration_us =
          std::chrono::duration<double, std::micro>(stop - start).count();
      if (is_error(r)) return r;
      const std::span<const DofProblem> problems = candidate_.mutable_problems();
      for (std::size_t k = 0; k < dofs(); ++k) active_[k] = problems[k];
      std::swap(trajectory_, candidate_);
      active_options_ = options_;
      for (std::size_t k = 0; k < dofs(); ++k) active_per_dof_[k] = per_dof_[k];
      has_trajectory_ = true;
      time_ = 0.0;
      std::fill(cursors_.begin(), cursors_.end(), Profile::Cursor{});
      output.trajectory = trajectory_;
      output.new_calculation = true;
    }
    time_ += cycle_time_;
    for (std::size_t k = 0; k < dofs(); ++k) {
      const State s = trajectory_.at_time(k, time_, cursors_[k]);
      output.new_position[k] = s.p;
      output.new_velocity[k] = s.v;
      output.new_acceleration[k] = s.a;
      // Feeding the output back as the next input must not count as a change.
      active_[k].current = s;
    }
    output.time = time_;
    return time_ >= trajectory_.duration() ? Result::Finished : Result::Working;
  }

  /// One calculation without the cycle bookkeeping (batch tools, planning).
  Result calculate(const InputParameters<N>& input, Trajectory<N>& trajectory) noexcept {
    const Result r = check_sizes(input);
    if (is_error(r)) return r;
    if (trajectory.dofs() != dofs()) {
      set_error(error_, Result::ErrorCapacity, -1, static_cast<double>(trajectory.dofs()),
                "a trajectory of %zu DOFs given, the generator has %zu", trajectory.dofs(), dofs());
      return Result::ErrorCapacity;
    }
    copy_input(input, trajectory.mutable_problems());
    return compute(trajectory);
  }

  /// Forgets the stored trajectory: the next update() calculates from its input even when the
  /// input is unchanged, and its time starts at 0 again (e.g. after the robot was moved by
  /// other means). Allocates nothing.
  void reset() noexcept {
    has_trajectory_ = false;
    time_ = 0.0;
  }

  /// Details of the last error.
  const ErrorInfo& error() const noexcept { return error_; }

 private:
  Result check_sizes(const InputParameters<N>& in) noexcept {
    // Every size the generator's (the common case) in one test, without a branch per array.
    const std::size_t dofs_n = dofs();
    auto off = [dofs_n](const auto& array) noexcept { return array.size() ^ dofs_n; };
    auto off_if = [dofs_n](const auto& optional) noexcept {
      return optional ? optional->size() ^ dofs_n : 0;
    };
    if ((off(in.current_position) | off(in.current_velocity) | off(in.current_acceleration) |
         off(in.target_position) | off(in.target_velocity) | off(in.target_acceleration) |
         off(in.max_velocity) | off(in.max_acceleration) | off(in.max_jerk) | off(in.enabled) |
         off(in.interface) | off_if(in.min_velocity) | off_if(in.min_acceleration) |
         off_if(in.per_dof_synchronization) | off_if(in.min_position) | off_if(in.max_position)) ==
        0) {
      return Result::Working;
    }
    return size_error(in);
  }

  // Which size is wrong, explained (out of line: the common case above keeps nothing for it).
  [[gnu::noinline, gnu::cold]] Result size_error(const InputParameters<N>& in) noexcept {
    const std::size_t n = in.current_position.size();
    if (n > dofs()) {
      set_error(error_, Result::ErrorCapacity, -1, static_cast<double>(n),
                "%zu DOFs given, the generator was built for %zu", n, dofs());
      return Result::ErrorCapacity;
    }
    const std::size_t sizes[] = {
        in.current_velocity.size(),
        in.current_acceleration.size(),
        in.target_position.size(),
        in.target_velocity.size(),
        in.target_acceleration.size(),
        in.max_velocity.size(),
        in.max_acceleration.size(),
        in.max_jerk.size(),
        in.enabled.size(),
        in.interface.size(),
        in.min_velocity ? in.min_velocity->size() : n,
        in.min_acceleration ? in.min_acceleration->size() : n,
        in.per_dof_synchronization ? in.per_dof_synchronization->size() : n,
        in.min_position ? in.min_position->size() : n,
        in.max_position ? in.max_position->size() : n};
    for (std::size_t s : sizes) {
      if (s != n || n != dofs()) {
        set_error(error_, Result::ErrorSizeMismatch, -1, static_cast<double>(s),
                  "input arrays have different lengths (%zu and %zu; generator has %zu DOFs)", n, s,
                  dofs());
        return Result::ErrorSizeMismatch;
      }
    }
    return Result::Working;
  }

  // The input resolved into problems (sizes checked; problems has dofs() entries): the
  // trajectory's own, which the calculation reads, so that they are not copied again.
  void copy_input(const InputParameters<N>& in, std::span<DofProblem> problems) noexcept {
    // Pointers taken once: g++ 12 warns (falsely, bug 80635) on optional access in the loop.
    const auto* min_v = in.min_velocity ? &*in.min_velocity : nullptr;
    const auto* min_a = in.min_acceleration ? &*in.min_acceleration : nullptr;
    const auto* min_p = in.min_position ? &*in.min_position : nullptr;
    const auto* max_p = in.max_position ? &*in.max_position : nullptr;
    constexpr double inf = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < dofs(); ++k) {
      DofProblem& d = problems[k];
      d.current = {in.current_position[k], in.current_velocity[k], in.current_acceleration[k]};
      d.target = {in.target_position[k], in.target_velocity[k], in.target_acceleration[k]};
      d.limits.v_max = in.max_velocity[k];
      d.limits.a_max = in.max_acceleration[k];
      d.limits.j_max = in.max_jerk[k];
      d.limits.v_min = min_v ? (*min_v)[k] : -in.max_velocity[k];
      d.limits.a_min = min_a ? (*min_a)[k] : -in.max_acceleration[k];
      d.limits.p_min = min_p ? (*min_p)[k] : -inf;
      d.limits.p_max = max_p ? (*max_p)[k] : inf;
      d.enabled = in.enabled[k];
      d.interface = in.interface[k];
    }
    options_.synchronization = in.synchronization;
    options_.minimum_duration = in.minimum_duration ? *in.minimum_duration : 0.0;
    options_.discretization = in.duration_discretization;
    options_.cycle_time = cycle_time_;
    options_.per_dof = {};
    if (const auto* per_dof = in.per_dof_synchronization ? &*in.per_dof_synchronization : nullptr) {
      for (std::size_t k = 0; k < dofs(); ++k) per_dof_[k] = (*per_dof)[k];
      options_.per_dof = std::span<const Synchronization>(per_dof_.data(), dofs());
    }
  }

  // The options are those of the stored trajectory (the cycle time only matters for discrete
  // durations).
  bool same_options(const InputParameters<N>& in) const noexcept {
    const SynchronizationOptions& o = active_options_;
    if (in.synchronization != o.synchronization || in.duration_discretization != o.discretization ||
        (in.duration_discretization == DurationDiscretization::Discrete &&
         cycle_time_ != o.cycle_time) ||
        (in.minimum_duration ? *in.minimum_duration : 0.0) != o.minimum_duration ||
        in.per_dof_synchronization.has_value() == o.per_dof.empty()) {
      return false;
    }
    if (const auto* per_dof = in.per_dof_synchronization ? &*in.per_dof_synchronization : nullptr) {
      for (std::size_t k = 0; k < dofs(); ++k) {
        if ((*per_dof)[k] != active_per_dof_[k]) return false;
      }
    }
    return true;
  }

  // The input (sizes checked) is the stored trajectory's, advanced to now. Bit for bit: a NaN
  // never matches the (validated) stored input, and a zero of the other sign only recomputes
  // the same trajectory. Without a branch per field: an unchanged input, the per-cycle case,
  // has every field compared anyway.
  bool same_input(const InputParameters<N>& in) const noexcept {
    const auto* min_v = in.min_velocity ? &*in.min_velocity : nullptr;
    const auto* min_a = in.min_acceleration ? &*in.min_acceleration : nullptr;
    const auto* min_p = in.min_position ? &*in.min_position : nullptr;
    const auto* max_p = in.max_position ? &*in.max_position : nullptr;
    constexpr double inf = std::numeric_limits<double>::infinity();
    std::uint64_t diff = 0;
    auto differ = [](double x, double y) noexcept {
      return std::bit_cast<std::uint64_t>(x) ^ std::bit_cast<std::uint64_t>(y);
    };
    for (std::size_t k = 0; k < dofs(); ++k) {
      const DofProblem& b = active_[k];
      const double v_min = min_v ? (*min_v)[k] : -in.max_velocity[k];
      const double a_min = min_a ? (*min_a)[k] : -in.max_acceleration[k];
      const double p_min = min_p ? (*min_p)[k] : -inf;
      const double p_max = max_p ? (*max_p)[k] : inf;
      diff |= differ(p_min, b.limits.p_min) | differ(p_max, b.limits.p_max) |
              differ(in.current_position[k], b.current.p) |
              differ(in.current_velocity[k], b.current.v) |
              differ(in.current_acceleration[k], b.current.a) |
              differ(in.target_position[k], b.target.p) |
              differ(in.target_velocity[k], b.target.v) |
              differ(in.target_acceleration[k], b.target.a) |
              differ(in.max_velocity[k], b.limits.v_max) | differ(v_min, b.limits.v_min) |
              differ(in.max_acceleration[k], b.limits.a_max) | differ(a_min, b.limits.a_min) |
              differ(in.max_jerk[k], b.limits.j_max) |
              static_cast<std::uint64_t>(static_cast<bool>(in.enabled[k]) != b.enabled) |
              static_cast<std::uint64_t>(in.interface[k] != b.interface);
    }
    return diff == 0;
  }

  // The calculation of out's problems (copy_input).
  Result compute(Trajectory<N>& out) noexcept {
    CalculationSummary summary;
    const Result r = otg::calculate(std::span<const DofProblem>(out.mutable_problems()), options_,
                                    out.mutable_profiles(), out.mutable_minimum_durations(),
                                    std::span<CalculationScratch>(scratch_.data(), scratch_.size()),
                                    summary, error_);
    if (is_error(r)) return r;
    out.set_duration(summary.duration);
    return Result::Working;
  }

  std::size_t dofs_{N};               // the run-time DOF count (N when fixed)
  DofArray<DofProblem, N> active_{};  // the input of the stored trajectory, advanced
  DofArray<CalculationScratch, N> scratch_{};
  DofArray<Profile::Cursor, N> cursors_{};  // where trajectory_ was last sampled
  Trajectory<N> trajectory_{};
  Trajectory<N> candidate_{};
  DofArray<Synchronization, N> per_dof_{};         // this cycle's per-DOF synchronization
  DofArray<Synchronization, N> active_per_dof_{};  // the stored trajectory's
  SynchronizationOptions options_{};               // this cycle's (per_dof: into per_dof_)
  SynchronizationOptions active_options_{};        // the stored trajectory's (per_dof: a flag)
  ErrorInfo error_{};
  double cycle_time_;
  double time_{0.0};
  bool has_trajectory_{false};
};

}  // namespace steady::otg
