#pragma once
// The supervisor of the hybrid switched system: K DOFs, n submodules (two built-in OTG
// backups plus the user's), a switching signal σ_k per DOF, detectors, events.
//
// Lifecycle:
//   add_submodule / add_detector  register (references; they must outlive the supervisor)
//   configure(config)             validate and size everything; may throw
//   activate(state, signals)      seed the command; every DOF held by the velocity OTG
//   push_primitive(p)             the task layer (same thread, between updates)
//   update(signals, dt)           one real-time cycle
//
// One cycle, update(signals, dt), stage by stage:
//   (signals, last command, σ)        => evaluate_detectors     => (fired DOFs, events)
//   (fired, primitives, latch, σ)     => decide_switches        => (σ', activations, events)
//   (σ', signals, last command)       => update_task_submodules => (command, failed DOFs)
//   (command, last command, failed)   => guard_commands         => (command; bad DOFs to
//                                                                  the velocity OTG, events)
//   (σ', last command)                => update_backups         => (command of backup DOFs)
//   (command, last command)           => guard_backup_commands  => (command; a stop step for
//                                                                  a backup's jump, events)
//   (command)                         => output                 => (last command, cycle, time)
// The guard is two stages because a task DOF it refuses is handed to the velocity OTG,
// which must compute that DOF's command in the same cycle: task commands are checked
// before the backups run, the backups' own commands after.
// A detection for DOF k switches σ_k to the configured backup in the same cycle; the backup
// starts from the last commanded state and produces this cycle's command.
//
// The guard checks the whole state (p, v, a) of every task submodule's command against the
// states one cycle of jerk in [-J, J] reaches from the last command (reachable.hpp: a1 in
// [a - J·dt, a + J·dt]; given a1, v1 and p1 each in the exact interval the two extreme
// bang-bang jerk motions bound), J = guard_factor · max(the submodule's j_max, the
// configured j_max), each bound widened by kGuardTolerance·max(1, |x|). A command outside,
// not finite, or of a DOF its submodule reported failed is replaced in the same cycle by the
// velocity OTG from the last command, with one Guard event per DOF naming the variable
// ("a", "v", "p", "p not finite", ..., "failed"), the jump from the constant-jerk middle
// path (value) and how far one cycle lets it go on that side (threshold). A backup's own
// command outside the set is replaced by a jerk-limited stop step (a Guard event, no switch).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "steady/control/capacity.hpp"
#include "steady/control/controllers/otg_submodule.hpp"
#include "steady/control/cycle_view.hpp"
#include "steady/control/detectors/detector.hpp"
#include "steady/control/dof_set.hpp"
#include "steady/control/events.hpp"
#include "steady/control/ids.hpp"
#include "steady/control/inplace_function.hpp"
#include "steady/control/limits.hpp"
#include "steady/control/primitive.hpp"
#include "steady/control/signals.hpp"
#include "steady/control/submodule.hpp"
#include "steady/otg/limits.hpp"
#include "steady/otg/state.hpp"

namespace steady::control {

/// Which backup a detection hands the DOFs to.
enum class Backup : std::uint8_t {
  Velocity,              ///< velocity OTG to the stop velocity (default 0)
  Position,              ///< position OTG to the safe pose
  VelocityThenPosition,  ///< stop first; once every escalating DOF is at rest, the safe pose
  Default,               ///< the supervisor's configured backup (per-detector option only)
};

/// Which DOFs a detection takes over.
enum class TakeoverScope : std::uint8_t {
  Affected,  ///< only the DOFs the detector fired for
  All,       ///< every DOF (the paper's experiments switch all six)
};

/// What the takeover-limits callback is told.
struct TakeoverRequest {
  /// The DOFs taken over in this cycle.
  DofSet dofs;
  /// The backup they go to (kVelocityOtg or kPositionOtg).
  SubmoduleId backup;
  /// The last commanded state of every DOF (the backup starts from it).
  std::span<const otg::State> command;
  const Signals& signals;
  double time;
};

/// Computes the limits at the takeover instant (e.g. a_max from forward dynamics and the
/// maximum torques). `limits` arrives filled with the configured limits; change the entries
/// of request.dofs. Invalid limits (not finite and positive) are replaced by the configured
/// ones and reported as a LimitsRejected event. Must not throw, allocate or block.
using TakeoverLimits = InplaceFunction<void(const TakeoverRequest&, std::span<MotionLimits>), 64>;

struct SupervisorConfig {
  std::size_t dofs{0};
  /// Nominal cycle time [s] (detector windows; each update passes its own dt).
  double cycle_time{0.001};
  /// Limits per DOF: the closed-loop submodules keep to them, the backups use them.
  std::array<MotionLimits, kMaxDofs> limits{};

  Backup backup{Backup::Velocity};
  TakeoverScope scope{TakeoverScope::Affected};
  /// Keep taken-over DOFs on the backup until reset(); else they return to the task's
  /// submodule once no detector fires for them and the backup has finished.
  bool latch{true};
  /// Target velocity of the velocity OTG per DOF (default 0: stop).
  std::array<double, kMaxDofs> stop_velocity{};
  /// Target of the position OTG per DOF: the safe pose, with v and a (default 0).
  std::array<double, kMaxDofs> safe_position{};
  std::array<double, kMaxDofs> safe_velocity{};
  std::array<double, kMaxDofs> safe_acceleration{};
  /// Synchronization of the two backups. The velocity OTG defaults to None: every DOF
  /// stops as fast as it can, so that a predicted stopping distance (workspace detector)
  /// holds; Time would stretch the faster DOFs' stops and lengthen them.
  otg::Synchronization velocity_synchronization{otg::Synchronization::None};
  otg::Synchronization position_synchronization{otg::Synchronization::Time};
  /// Optional limits at takeover.
  TakeoverLimits takeover_limits{};
  /// Guard: the jerk bound of the reachable set is guard_factor·j_max (>= 1; a command
  /// outside it, or not finite, is replaced by a velocity-OTG takeover from the last
  /// command; see the header).
  double guard_factor{1.0 + 1e-9};
};

/// Per-detector options at registration.
struct DetectorOptions {
  Backup backup{Backup::Default};
  /// False: the detector only reports events and never takes over (monitoring).
  bool takes_over{true};
};

/// What update() returns.
enum class Status : std::uint8_t {
  Ok,              ///< command computed; no takeover this cycle
  TookOver,        ///< command computed; some DOFs were taken over this cycle
  ErrorNotActive,  ///< configure and activate first; nothing changed
  ErrorCycleTime,  ///< dt not positive and finite; nothing changed
  ErrorSignals,    ///< signals.dofs differs from the DOF count; nothing changed
};

const char* to_string(Status status) noexcept;

class Supervisor {
 public:
  Supervisor();
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // ---- setup (not real-time) -------------------------------------------------------------

  /// Registers a user submodule; returns its id (the value of σ). Before configure.
  /// Throws std::invalid_argument when kMaxSubmodules is exceeded or after configure.
  SubmoduleId add_submodule(Submodule& submodule);
  /// Registers a top-level detector. Before configure. Throws like add_submodule.
  DetectorId add_detector(Detector& detector, const DetectorOptions& options = {});

  /// Validates the configuration and configures every submodule and detector.
  /// Throws std::invalid_argument naming the DOF and the value.
  void configure(const SupervisorConfig& config);
  const SupervisorConfig& config() const noexcept { return config_; }

  /// Seeds the command with `state` (one per DOF) and resets every detector. Every DOF is
  /// held by the velocity OTG until a primitive assigns it. Clears latch, queue, history.
  /// False (nothing changed) when not configured or state has the wrong size.
  bool activate(std::span<const otg::State> state, const Signals& signals) noexcept;
  bool active() const noexcept { return active_; }

  // ---- task layer (same thread as update, between cycles; real-time safe) ---------------

  /// Queues a primitive; it starts at the next update (or when the running one stops).
  /// False when the queue is full.
  bool push_primitive(const Primitive& primitive) noexcept;
  /// Drops the queued primitives (the running one keeps running).
  void clear_primitives() noexcept;
  /// True while a primitive runs; false once its stop condition held and the queue is empty.
  bool primitive_running() const noexcept { return running_; }
  /// Clears the latch: taken-over DOFs return to the task's submodule once no detector
  /// fires for them. Call it from the thread that calls update (it pushes an event).
  void reset() noexcept;
  /// Sets the safe pose used by the position OTG from now on.
  void set_safe_pose(std::size_t dof, const Setpoint& pose) noexcept;

  // ---- the cycle (real-time) -------------------------------------------------------------

  Status update(const Signals& signals, double dt) noexcept;

  // ---- results ---------------------------------------------------------------------------

  std::size_t dofs() const noexcept { return config_.dofs; }
  /// This cycle's command (p, v, a) per DOF.
  std::span<const otg::State> command() const noexcept { return {command_.data(), config_.dofs}; }
  /// The switching signal σ_k.
  SubmoduleId sigma(std::size_t dof) const noexcept { return sigma_[dof]; }
  std::span<const SubmoduleId> sigma() const noexcept { return {sigma_.data(), config_.dofs}; }
  /// Name of the submodule driving DOF k ("velocity_otg", "position_otg", user names).
  std::string_view active_submodule_name(std::size_t dof) const noexcept;
  Submodule& submodule(SubmoduleId id) noexcept { return *submodules_[id]; }
  const Submodule& submodule(SubmoduleId id) const noexcept { return *submodules_[id]; }
  std::size_t submodule_count() const noexcept { return submodule_count_; }
  VelocityOtg& velocity_otg() noexcept { return velocity_otg_; }
  PositionOtg& position_otg() noexcept { return position_otg_; }

  /// DOFs on a backup because of a detection (latched until reset when latch is set).
  DofSet taken_over() const noexcept { return taken_over_; }
  /// DOFs taken over in the last update.
  DofSet last_takeover() const noexcept { return last_takeover_; }
  /// DOFs whose σ changed in the last update.
  DofSet last_switched() const noexcept { return switched_; }
  /// What each top-level detector reported in the last update.
  const DetectorOutput& detector_output(DetectorId id) const noexcept { return outputs_[id]; }
  std::size_t detector_count() const noexcept { return detector_count_; }

  std::uint64_t cycle() const noexcept { return cycle_; }
  /// Supervisor time [s]: the time of the command (sum of the dt of every update).
  double time() const noexcept { return time_; }

  /// The event ring: update() pushes, one other thread drains.
  EventQueue& events() noexcept { return events_; }

 private:
  /// What the detectors ask for in one cycle.
  struct Requests {
    DofSet velocity;  // DOFs a detection sends to the velocity OTG
    DofSet position;  // ... to the position OTG
    DofSet escalate;  // of the velocity ones, those to go on to the position OTG at rest
  };

  void check_detector_tree() const;

  // The stages of update(), in order.
  Requests evaluate_detectors(const CycleView& view) noexcept;
  void decide_switches(const CycleView& view, const Requests& requests) noexcept;
  void update_task_submodules(const CycleView& view) noexcept;
  void guard_commands(const CycleView& view) noexcept;
  void update_backups(const CycleView& view) noexcept;
  void guard_backup_commands(const CycleView& view) noexcept;

  // Parts of decide_switches.
  void apply_takeovers(const CycleView& view, const Requests& requests) noexcept;
  void escalate(const CycleView& view) noexcept;
  void run_task_layer(const CycleView& view) noexcept;
  void release(const CycleView& view) noexcept;

  // Helpers.
  void start_primitive(const CycleView& view) noexcept;
  bool stop_condition_holds(const CycleView& view) const noexcept;
  void take_over(const CycleView& view, DofSet dofs, SubmoduleId backup, EventKind kind) noexcept;
  void apply_takeover_limits(const CycleView& view, DofSet dofs, SubmoduleId backup) noexcept;
  void set_backup_setpoints(DofSet dofs, SubmoduleId backup) noexcept;
  void switch_dofs(DofSet dofs, SubmoduleId to, const Signals& signals) noexcept;
  /// Pushes `event` (built with designated initializers) stamped with this cycle and time.
  void emit(Event event) noexcept;
  /// The same for a switch to `to`: one event per submodule the DOFs of event.dofs leave,
  /// with its from and to names.
  void emit_switch(Event event, SubmoduleId to) noexcept;
  /// A submodule's name for an event ("" for kNoSubmodule).
  FixedName name_of(SubmoduleId id) const noexcept;
  DofSet owned_by(SubmoduleId id) const noexcept;
  /// Why the guard refuses a command: the variable ("p", "v", "a", "p not finite", ...,
  /// "failed"), the jump from the middle path and its bound; reason nullptr when it passes.
  struct GuardVerdict {
    const char* reason{nullptr};
    double value{0.0};
    double threshold{0.0};
  };
  GuardVerdict check_command(std::size_t dof, double dt) const noexcept;
  void hand_over(const CycleView& view, DofSet dofs, SubmoduleId backup) noexcept;
  /// Relative rounding tolerance of the guard's bounds (of max(1, |x|) for variable x).
  static constexpr double kGuardTolerance = 1e-12;
  Backup backup_of(DetectorId id) const noexcept;
  DofSet all_dofs() const noexcept { return DofSet::first(config_.dofs); }

  SupervisorConfig config_{};
  VelocityOtg velocity_otg_;
  PositionOtg position_otg_;

  std::array<Submodule*, kMaxSubmodules> submodules_{};
  std::size_t submodule_count_{0};
  std::array<Detector*, kMaxDetectors> detectors_{};
  std::array<DetectorOptions, kMaxDetectors> detector_options_{};
  std::array<DetectorOutput, kMaxDetectors> outputs_{};
  std::array<DofSet, kMaxDetectors> was_fired_{};
  std::size_t detector_count_{0};

  // Per-cycle state.
  std::array<otg::State, kMaxDofs> command_{};       // this cycle's command
  std::array<otg::State, kMaxDofs> last_command_{};  // the previous cycle's command
  std::array<SubmoduleId, kMaxDofs> sigma_{};        // σ_k
  std::array<SubmoduleId, kMaxDofs> task_sigma_{};   // σ_k the task layer asked for
  std::array<Setpoint, kMaxDofs> task_setpoint_{};   // with this set-point
  std::array<SubmoduleId, kMaxDofs> view_sigma_{};   // σ_k before this cycle's switches
  std::array<DetectorId, kMaxDofs> cause_{};         // detector behind a DOF's takeover
  DofSet taken_over_{};                              // on a backup because of a detection
  DofSet escalating_{};  // on the velocity OTG, to go to the position OTG at rest
  DofSet fired_now_{};   // DOFs any take-over detector fired for this cycle
  DofSet switched_{};    // σ changed in the last update
  DofSet last_takeover_{};
  DofSet task_dofs_{};  // DOFs the closed-loop and task submodules drove this cycle
  DofSet failed_{};     // of those, the ones their submodule reported failed
  std::uint64_t cycle_{0};
  double time_{0.0};
  bool configured_{false};
  bool active_{false};

  // Task layer: the running primitive and the queue (a ring of fixed capacity).
  Primitive current_{};
  bool running_{false};
  double primitive_started_{0.0};
  std::uint64_t primitive_cycles_{0};
  std::array<Primitive, kMaxQueuedPrimitives> queue_{};
  std::size_t queue_head_{0};
  std::size_t queue_size_{0};

  EventQueue events_{};
};

}  // namespace steady::control
