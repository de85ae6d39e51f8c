#pragma once
// Instability detectors. Each watches a set of DOFs, keeps constant-size state, and
// evaluates in constant time per cycle:
//   configure(setup)     validate (std::invalid_argument naming DOF and value), size state
//   reset()              forget the history (called at supervisor activation)
//   evaluate(view, out)  real-time: which DOFs fire, the value that crossed, its threshold
//
// Detectors compose (combinators.hpp): a combinator configures, resets and evaluates its
// children, so a child is registered with its combinator only, not with the supervisor,
// and belongs to one combinator only: Supervisor::configure refuses a detector reached
// twice (registered beside its combinator, or shared by two), which would be evaluated
// twice a cycle and count its cycles twice.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/cycle_view.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/fixed_name.hpp"
#include "steady/control/limits.hpp"

namespace steady::control {

struct DetectorSetup {
  std::size_t dofs{0};
  /// Nominal cycle time [s]: windows given in seconds become cycle counts with it.
  double cycle_time{0.001};
  /// The system's limits per DOF (used by predictive detectors).
  std::span<const MotionLimits> limits;
};

/// The result of one evaluation. For every fired DOF: the value that crossed, the threshold
/// it crossed, and a detector-specific reason code (Detector::reason_name).
struct DetectorOutput {
  DofSet fired;
  std::array<double, kMaxDofs> value{};
  std::array<double, kMaxDofs> threshold{};
  std::array<std::uint8_t, kMaxDofs> reason{};

  void clear() noexcept { fired.clear(); }
  void fire(std::size_t dof, double v, double t, std::uint8_t why = 0) noexcept {
    fired.insert(dof);
    value[dof] = v;
    threshold[dof] = t;
    reason[dof] = why;
  }
};

class Detector {
 public:
  explicit Detector(std::string_view name) noexcept : name_(name) {}
  virtual ~Detector() = default;
  Detector(const Detector&) = delete;
  Detector& operator=(const Detector&) = delete;

  std::string_view name() const noexcept { return name_.view(); }
  const char* c_name() const noexcept { return name_.c_str(); }

  /// Restricts the detector to these DOFs (before configure). Empty means every DOF.
  void watch(DofSet dofs) noexcept { requested_ = dofs; }
  /// The watched DOFs (after configure).
  DofSet dofs() const noexcept { return dofs_; }

  void configure(const DetectorSetup& setup);
  bool configured() const noexcept { return configured_; }
  void reset() noexcept { on_reset(); }
  /// Clears out and fills it for this cycle.
  void evaluate(const CycleView& view, DetectorOutput& out) noexcept {
    out.clear();
    on_evaluate(view, out);
  }

  /// What a reason code means ("nan", "stale", ...); "" for detectors without codes.
  virtual const char* reason_name(std::uint8_t /*reason*/) const noexcept { return ""; }
  /// The detectors this one configures, resets and evaluates (combinators); none by default.
  /// The supervisor walks them at configure to refuse a detector evaluated twice a cycle.
  virtual std::span<Detector* const> children() const noexcept { return {}; }

 protected:
  virtual void on_configure(const DetectorSetup& /*setup*/) {}
  virtual void on_reset() noexcept {}
  virtual void on_evaluate(const CycleView& view, DetectorOutput& out) noexcept = 0;

 private:
  FixedName name_;
  DofSet requested_{};
  DofSet dofs_{};
  bool configured_{false};
};

/// Throws std::invalid_argument "<detector>: <what> of DOF <k> is <value>" (configure only).
[[noreturn]] void throw_invalid(std::string_view owner, const char* what, std::size_t dof,
                                double value);
/// Throws std::invalid_argument "<owner>: <what> is <value>" for a value of no single DOF.
[[noreturn]] void throw_invalid_value(std::string_view owner, const char* what, double value);

}  // namespace steady::control
