#include "steady/control/supervisor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "steady/control/reachable.hpp"
#include "steady/control/tracking.hpp"

namespace steady::control {

const char* to_string(Status status) noexcept {
  switch (status) {
    case Status::Ok:
      return "ok";
    case Status::TookOver:
      return "took_over";
    case Status::ErrorNotActive:
      return "error_not_active";
    case Status::ErrorCycleTime:
      return "error_cycle_time";
    case Status::ErrorSignals:
      return "error_signals";
  }
  return "unknown";
}

Supervisor::Supervisor() {
  submodules_[kVelocityOtg] = &velocity_otg_;
  submodules_[kPositionOtg] = &position_otg_;
  submodule_count_ = 2;
}

// ---- setup ---------------------------------------------------------------------------------

SubmoduleId Supervisor::add_submodule(Submodule& submodule) {
  if (configured_) throw std::invalid_argument("supervisor: add_submodule after configure");
  if (submodule_count_ == kMaxSubmodules) {
    throw std::invalid_argument("supervisor: more than " + std::to_string(kMaxSubmodules) +
                                " submodules (adding " + std::string(submodule.name()) + ")");
  }
  for (std::size_t i = 0; i < submodule_count_; ++i) {
    if (submodules_[i] == &submodule) {
      throw std::invalid_argument("supervisor: submodule " + std::string(submodule.name()) +
                                  " added twice");
    }
  }
  submodules_[submodule_count_] = &submodule;
  return static_cast<SubmoduleId>(submodule_count_++);
}

DetectorId Supervisor::add_detector(Detector& detector, const DetectorOptions& options) {
  if (configured_) throw std::invalid_argument("supervisor: add_detector after configure");
  if (detector_count_ == kMaxDetectors) {
    throw std::invalid_argument("supervisor: more than " + std::to_string(kMaxDetectors) +
                                " detectors (adding " + std::string(detector.name()) + ")");
  }
  for (std::size_t i = 0; i < detector_count_; ++i) {
    if (detectors_[i] == &detector) {
      throw std::invalid_argument("supervisor: detector " + std::string(detector.name()) +
                                  " added twice");
    }
  }
  detectors_[detector_count_] = &detector;
  detector_options_[detector_count_] = options;
  return static_cast<DetectorId>(detector_count_++);
}

void Supervisor::configure(const SupervisorConfig& config) {
  const std::size_t n = config.dofs;
  if (n == 0 || n > kMaxDofs) {
    throw std::invalid_argument("supervisor: DOF count " + std::to_string(n) + " is not in 1.." +
                                std::to_string(kMaxDofs));
  }
  if (!(config.cycle_time > 0.0) || !std::isfinite(config.cycle_time)) {
    throw_invalid_value("supervisor", "cycle_time", config.cycle_time);
  }
  if (config.backup == Backup::Default) {
    throw std::invalid_argument(
        "supervisor: backup must be Velocity, Position or "
        "VelocityThenPosition (Default is a per-detector option)");
  }
  if (!(config.guard_factor >= 1.0) || !std::isfinite(config.guard_factor)) {
    throw_invalid_value("supervisor", "guard_factor", config.guard_factor);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const MotionLimits& l = config.limits[k];
    // The backups plan with the generator: limits outside its range would fail every cycle.
    if (!MotionLimits::in_range(l.v_max))
      throw_invalid("supervisor", "v_max (supported range [1e-12, 1e12])", k, l.v_max);
    if (!MotionLimits::in_range(l.a_max))
      throw_invalid("supervisor", "a_max (supported range [1e-12, 1e12])", k, l.a_max);
    if (!MotionLimits::in_range(l.j_max))
      throw_invalid("supervisor", "j_max (supported range [1e-12, 1e12])", k, l.j_max);
    if (!MotionLimits::in_range(-l.v_lower()))
      throw_invalid("supervisor", "v_min (supported range [-1e12, -1e-12])", k, l.v_lower());
    if (!MotionLimits::in_range(-l.a_lower()))
      throw_invalid("supervisor", "a_min (supported range [-1e12, -1e-12])", k, l.a_lower());
    if (std::isnan(l.p_min) || l.p_min == HUGE_VAL)
      throw_invalid("supervisor", "p_min", k, l.p_min);
    if (std::isnan(l.p_max) || l.p_max == -HUGE_VAL)
      throw_invalid("supervisor", "p_max", k, l.p_max);
    if (!(l.p_min <= l.p_max)) throw_invalid("supervisor", "p_max (below p_min)", k, l.p_max);
    const double v = config.stop_velocity[k];
    if (!(v >= l.v_lower() && v <= l.v_max)) {
      throw_invalid("supervisor", "stop_velocity (outside [v_min, v_max])", k, v);
    }
    const double p = config.safe_position[k];
    if (!std::isfinite(p)) throw_invalid("supervisor", "safe_position", k, p);
    if (!(p >= l.p_min && p <= l.p_max)) {
      throw_invalid("supervisor", "safe_position (outside [p_min, p_max])", k, p);
    }
    if (!(config.safe_velocity[k] >= l.v_lower() && config.safe_velocity[k] <= l.v_max)) {
      throw_invalid("supervisor", "safe_velocity (outside [v_min, v_max])", k,
                    config.safe_velocity[k]);
    }
    const double a = config.safe_acceleration[k];
    if (!(a >= l.a_lower() && a <= l.a_max)) {
      throw_invalid("supervisor", "safe_acceleration (outside [a_min, a_max])", k, a);
    }
  }
  check_detector_tree();
  configured_ = false;
  active_ = false;
  config_ = config;
  velocity_otg_.set_synchronization(config.velocity_synchronization);
  position_otg_.set_synchronization(config.position_synchronization);
  const std::span<const MotionLimits> limits(config_.limits.data(), n);
  const SubmoduleSetup submodule_setup{n, config.cycle_time, limits};
  for (std::size_t i = 0; i < submodule_count_; ++i) submodules_[i]->configure(submodule_setup);
  const DetectorSetup detector_setup{n, config.cycle_time, limits};
  for (std::size_t i = 0; i < detector_count_; ++i) detectors_[i]->configure(detector_setup);
  configured_ = true;
}

// Every detector, top-level or a combinator's child, is evaluated once a cycle: one reached
// twice (a child registered beside its combinator, or shared by two combinators) would count
// its cycles twice, so it is refused.
void Supervisor::check_detector_tree() const {
  std::vector<const Detector*> seen;
  std::vector<const Detector*> parent;
  const auto visit = [&](const auto& self, const Detector* d, const Detector* from) -> void {
    for (std::size_t i = 0; i < seen.size(); ++i) {
      if (seen[i] != d) continue;
      const auto where = [](const Detector* p) {
        return p == nullptr ? std::string("registered with the supervisor")
                            : "a child of " + std::string(p->name());
      };
      throw std::invalid_argument("supervisor: detector " + std::string(d->name()) +
                                  " would be evaluated twice a cycle: it is " + where(parent[i]) +
                                  " and " + where(from) +
                                  " (a child belongs to one combinator only)");
    }
    seen.push_back(d);
    parent.push_back(from);
    for (const Detector* child : d->children()) self(self, child, d);
  };
  for (std::size_t i = 0; i < detector_count_; ++i) visit(visit, detectors_[i], nullptr);
}

bool Supervisor::activate(std::span<const otg::State> state, const Signals& signals) noexcept {
  const std::size_t n = config_.dofs;
  if (!configured_ || state.size() != n) return false;
  if (active_) {
    // A re-activation: the DOFs leave the submodules that drive them for the velocity OTG.
    for (std::size_t id = kPositionOtg; id < submodule_count_; ++id) {
      const DofSet owned = owned_by(static_cast<SubmoduleId>(id));
      if (!owned.empty()) submodules_[id]->deactivate(owned);
    }
  }
  for (std::size_t k = 0; k < n; ++k) {
    command_[k] = state[k];
    last_command_[k] = state[k];
    sigma_[k] = kVelocityOtg;
    task_sigma_[k] = kVelocityOtg;
    task_setpoint_[k] = {0.0, config_.stop_velocity[k], 0.0};
    cause_[k] = kNoDetector;
  }
  for (std::size_t i = 0; i < submodule_count_; ++i) submodules_[i]->restore_limits(all_dofs());
  set_backup_setpoints(all_dofs(), kVelocityOtg);
  set_backup_setpoints(all_dofs(), kPositionOtg);
  for (std::size_t i = 0; i < detector_count_; ++i) {
    detectors_[i]->reset();
    outputs_[i].clear();
    was_fired_[i].clear();
  }
  taken_over_.clear();
  escalating_.clear();
  fired_now_.clear();
  switched_.clear();
  last_takeover_.clear();
  cycle_ = 0;
  time_ = 0.0;
  running_ = false;
  queue_head_ = 0;
  queue_size_ = 0;
  velocity_otg_.activate(all_dofs(), {last_command_.data(), n}, signals);
  active_ = true;
  return true;
}

// ---- task layer ----------------------------------------------------------------------------

bool Supervisor::push_primitive(const Primitive& primitive) noexcept {
  if (queue_size_ == kMaxQueuedPrimitives) return false;
  queue_[(queue_head_ + queue_size_) % kMaxQueuedPrimitives] = primitive;
  ++queue_size_;
  return true;
}

void Supervisor::clear_primitives() noexcept {
  queue_head_ = 0;
  queue_size_ = 0;
}

void Supervisor::reset() noexcept {
  if (taken_over_.empty()) return;
  emit({.kind = EventKind::Reset, .dofs = taken_over_, .detector = FixedName("reset")});
  taken_over_.clear();
}

void Supervisor::set_safe_pose(std::size_t dof, const Setpoint& pose) noexcept {
  if (dof >= config_.dofs) return;
  config_.safe_position[dof] = pose.value;
  config_.safe_velocity[dof] = pose.velocity;
  config_.safe_acceleration[dof] = pose.acceleration;
  if (sigma_[dof] == kPositionOtg && taken_over_.contains(dof)) {
    position_otg_.set_setpoint(dof, pose);
  }
}

std::string_view Supervisor::active_submodule_name(std::size_t dof) const noexcept {
  return submodules_[sigma_[dof]]->name();
}

// ---- the cycle -----------------------------------------------------------------------------

Status Supervisor::update(const Signals& signals, double dt) noexcept {
  if (!active_) return Status::ErrorNotActive;
  if (!(dt > 0.0) || !std::isfinite(dt)) return Status::ErrorCycleTime;
  if (signals.dofs != config_.dofs) return Status::ErrorSignals;
  const std::size_t n = config_.dofs;

  last_command_ = command_;
  view_sigma_ = sigma_;
  const CycleView view{
      signals, {last_command_.data(), n}, {view_sigma_.data(), n}, switched_, cycle_, time_, dt, n};
  switched_.clear();
  last_takeover_.clear();

  // (signals, last command, σ) => detectors => (requests, detection events)
  const Requests requests = evaluate_detectors(view);
  // (requests, escalation, primitives, latch, σ) => switching => (σ', activations, events)
  decide_switches(view, requests);
  // (σ', signals, last command) => closed-loop and task submodules => (command, failed)
  update_task_submodules(view);
  // (command, last command, failed) => guard => (command; takeover of the bad DOFs)
  guard_commands(view);
  // (σ', last command) => backups => (command of the backup DOFs)
  update_backups(view);
  // (command, last command) => guard => (command; a jerk-limited stop for a backup's jump)
  guard_backup_commands(view);

  ++cycle_;
  ++primitive_cycles_;
  time_ += dt;
  return last_takeover_.empty() ? Status::Ok : Status::TookOver;
}

Supervisor::Requests Supervisor::evaluate_detectors(const CycleView& view) noexcept {
  Requests requests{};
  DofSet caused{};
  fired_now_.clear();
  for (std::size_t i = 0; i < detector_count_; ++i) {
    DetectorOutput& out = outputs_[i];
    detectors_[i]->evaluate(view, out);
    const DofSet fired = out.fired & all_dofs();
    const DofSet rising = fired - was_fired_[i];
    was_fired_[i] = fired;
    if (!rising.empty()) {
      const std::size_t k = rising.front();
      emit({.kind = EventKind::Detection,
            .dofs = rising,
            .detector = FixedName(detectors_[i]->name()),
            .reason = detectors_[i]->reason_name(out.reason[k]),
            .value = out.value[k],
            .threshold = out.threshold[k]});
    }
    if (fired.empty() || !detector_options_[i].takes_over) continue;
    fired_now_ |= fired;
    for (std::size_t k : fired - caused) cause_[k] = static_cast<DetectorId>(i);
    caused |= fired;
    switch (backup_of(static_cast<DetectorId>(i))) {
      case Backup::Position:
        requests.position |= fired;
        break;
      case Backup::VelocityThenPosition:
        requests.escalate |= fired;
        requests.velocity |= fired;
        break;
      default:
        requests.velocity |= fired;
        break;
    }
  }
  // A DOF asked for by both goes to the velocity OTG: stopping first is the cautious choice.
  requests.position -= requests.velocity;
  return requests;
}

void Supervisor::decide_switches(const CycleView& view, const Requests& requests) noexcept {
  // Detections move DOFs onto a backup, from the last commanded state.
  apply_takeovers(view, requests);
  // A finished velocity stop goes on to the safe pose.
  escalate(view);
  // Stop conditions; the next primitive moves the DOFs that are not latched.
  run_task_layer(view);
  // Unlatched DOFs on a backup go back to the task's submodule.
  release(view);
}

void Supervisor::update_task_submodules(const CycleView& view) noexcept {
  const SubmoduleContext context{view.signals, time_, view.dt, cycle_};
  const std::span<otg::State> command(command_.data(), config_.dofs);
  // (σ', signals, last command) => closed-loop and task submodules => (command, failed)
  task_dofs_.clear();
  failed_.clear();
  for (std::size_t id = kFirstUserSubmodule; id < submodule_count_; ++id) {
    const DofSet owned = owned_by(static_cast<SubmoduleId>(id));
    if (owned.empty()) continue;
    task_dofs_ |= owned;
    if (submodules_[id]->update(context, owned, command) == SubmoduleStatus::Error) {
      emit({.kind = EventKind::SubmoduleError,
            .dofs = owned,
            .detector = FixedName(submodules_[id]->name()),
            .from = name_of(static_cast<SubmoduleId>(id))});
    }
    failed_ |= submodules_[id]->failed() & owned;
  }
}

// (command, last command, failed) => guard => a DOF whose command one cycle of bounded jerk
// cannot reach, or whose submodule failed, is taken over from its last command.
void Supervisor::guard_commands(const CycleView& view) noexcept {
  DofSet bad{};
  for (std::size_t k : task_dofs_) {
    GuardVerdict verdict = check_command(k, view.dt);
    if (verdict.reason == nullptr && failed_.contains(k)) verdict = {"failed", 0.0, 0.0};
    if (verdict.reason == nullptr) continue;
    bad.insert(k);
    command_[k] = last_command_[k];
    cause_[k] = kNoDetector;
    // One event per DOF: the variable that jumped, by how much, and the bound.
    emit_switch({.kind = EventKind::Guard,
                 .dofs = DofSet{k},
                 .detector = FixedName("guard"),
                 .reason = verdict.reason,
                 .value = verdict.value,
                 .threshold = verdict.threshold},
                kVelocityOtg);
  }
  if (bad.empty()) return;
  taken_over_ |= bad;
  hand_over(view, bad, kVelocityOtg);
}

void Supervisor::update_backups(const CycleView& view) noexcept {
  const SubmoduleContext context{view.signals, time_, view.dt, cycle_};
  const std::span<otg::State> command(command_.data(), config_.dofs);
  // (σ', last command) => backup OTGs => (command)
  for (SubmoduleId id : {kVelocityOtg, kPositionOtg}) {
    const DofSet owned = owned_by(id);
    if (owned.empty()) continue;
    if (submodules_[id]->update(context, owned, command) == SubmoduleStatus::Error) {
      emit({.kind = EventKind::SubmoduleError,
            .dofs = owned,
            .detector = FixedName(submodules_[id]->name()),
            .from = name_of(id)});
    }
  }
}

// (command, last command) => guard => a backup's command that one cycle cannot reach is
// replaced by a jerk-limited stop step from the last command (no switch: the backup is the
// last resort).
void Supervisor::guard_backup_commands(const CycleView& view) noexcept {
  for (std::size_t k : owned_by(kVelocityOtg) | owned_by(kPositionOtg)) {
    const GuardVerdict verdict = check_command(k, view.dt);
    if (verdict.reason == nullptr) continue;
    command_[k] = step_toward_velocity(last_command_[k], 0.0, config_.limits[k], view.dt);
    emit({.kind = EventKind::Guard,
          .dofs = DofSet{k},
          .detector = FixedName("guard"),
          .reason = verdict.reason,
          .value = verdict.value,
          .threshold = verdict.threshold,
          .from = name_of(sigma_[k]),
          .to = name_of(sigma_[k])});
  }
}

// ---- switching -----------------------------------------------------------------------------

void Supervisor::apply_takeovers(const CycleView& view, const Requests& requests) noexcept {
  DofSet velocity = requests.velocity;
  DofSet position = requests.position;
  DofSet escalate = requests.escalate;
  if (config_.scope == TakeoverScope::All && !(velocity | position).empty()) {
    // Every DOF follows the first DOF that fired, with its detector named as the cause.
    const std::size_t first = (velocity | position).front();
    const DetectorId cause = cause_[first];
    const bool to_velocity = velocity.contains(first);
    const bool escalating = escalate.contains(first);
    for (std::size_t k : all_dofs() - (velocity | position)) cause_[k] = cause;
    velocity = to_velocity ? all_dofs() : DofSet{};
    position = to_velocity ? DofSet{} : all_dofs();
    escalate = escalating ? all_dofs() : DofSet{};
  }
  // Latch every DOF a detection asked for, also those a backup already drives. A backup
  // that a task drove towards its own target (a velocity, a pose) is retargeted to the
  // stop velocity or the safe pose: that is its takeover.
  const DofSet newly = (velocity | position) - taken_over_;
  taken_over_ |= velocity | position;
  // A DOF newly latched while a backup already drives it (the velocity OTG from activate,
  // or a task's) is taken over all the same: its backup is set to the stop velocity or the
  // safe pose and restarted from the last command, and a Takeover event reports it.
  DofSet on_backup{};
  for (std::size_t k : all_dofs()) on_backup.set(k, is_backup(sigma_[k]));
  const DofSet retarget = newly & on_backup;
  velocity -= on_backup;
  position -= on_backup;
  escalating_ |= escalate & (velocity | (retarget & owned_by(kVelocityOtg)));
  if (!velocity.empty()) take_over(view, velocity, kVelocityOtg, EventKind::Takeover);
  if (!position.empty()) take_over(view, position, kPositionOtg, EventKind::Takeover);
  for (SubmoduleId id : {kVelocityOtg, kPositionOtg}) {
    const DofSet group = retarget & owned_by(id);
    if (!group.empty()) take_over(view, group, id, EventKind::Takeover);
  }
}

void Supervisor::escalate(const CycleView& view) noexcept {
  escalating_ &= owned_by(kVelocityOtg);
  if (escalating_.empty() || (velocity_otg_.finished() & escalating_) != escalating_) return;
  const DofSet dofs = escalating_;
  escalating_.clear();
  take_over(view, dofs, kPositionOtg, EventKind::Escalation);
}

void Supervisor::run_task_layer(const CycleView& view) noexcept {
  if (running_ && stop_condition_holds(view)) {
    emit({.kind = EventKind::PrimitiveDone,
          .dofs = current_.dofs,
          .detector = current_.name,
          .value = time_ - primitive_started_,
          .threshold = current_.stop.max_duration});
    running_ = false;
  }
  // A rejected primitive is skipped and the next one tried, still in this cycle.
  while (!running_ && queue_size_ > 0) {
    current_ = queue_[queue_head_];
    queue_head_ = (queue_head_ + 1) % kMaxQueuedPrimitives;
    --queue_size_;
    start_primitive(view);
  }
}

void Supervisor::start_primitive(const CycleView& view) noexcept {
  for (std::size_t k : current_.dofs) {
    const SubmoduleId id = current_.tasks[k].submodule;
    if (k >= config_.dofs || id >= submodule_count_) {
      emit({.kind = EventKind::PrimitiveRejected,
            .dofs = current_.dofs,
            .detector = current_.name,
            .reason = k >= config_.dofs ? "unknown dof" : "unknown submodule",
            .value = static_cast<double>(k),
            .to = name_of(id)});
      return;
    }
  }
  running_ = true;
  primitive_started_ = time_;
  primitive_cycles_ = 0;
  const DofSet free = current_.dofs - taken_over_;
  for (std::size_t k : current_.dofs) {
    task_sigma_[k] = current_.tasks[k].submodule;
    task_setpoint_[k] = current_.tasks[k].setpoint;
  }
  for (std::size_t k : free) submodules_[task_sigma_[k]]->set_setpoint(k, task_setpoint_[k]);
  emit({.kind = EventKind::PrimitiveStarted, .dofs = free, .detector = current_.name});
  // One switch per target submodule.
  DofSet left{};
  for (std::size_t k : free) left.set(k, sigma_[k] != task_sigma_[k]);
  while (!left.empty()) {
    const SubmoduleId to = task_sigma_[left.front()];
    DofSet group{};
    for (std::size_t k : left) group.set(k, task_sigma_[k] == to);
    emit_switch({.kind = EventKind::Switch, .dofs = group, .detector = current_.name}, to);
    switch_dofs(group, to, view.signals);
    left -= group;
  }
}

bool Supervisor::stop_condition_holds(const CycleView& view) const noexcept {
  const StopCondition& stop = current_.stop;
  if (time_ - primitive_started_ >= stop.max_duration) return true;
  if (stop.when_finished && primitive_cycles_ > 0) {
    bool all = true;
    for (std::size_t k : current_.dofs) {
      all = all && submodules_[sigma_[k]]->finished().contains(k);
    }
    if (all) return true;
  }
  return stop.predicate && stop.predicate(view);
}

void Supervisor::release(const CycleView& view) noexcept {
  DofSet left{};
  for (std::size_t k : all_dofs()) {
    if (!is_backup(sigma_[k]) || fired_now_.contains(k) || escalating_.contains(k)) continue;
    if (taken_over_.contains(k)) {
      if (config_.latch || !submodules_[sigma_[k]]->finished().contains(k)) continue;
      taken_over_.erase(k);
    }
    if (task_sigma_[k] != sigma_[k]) left.insert(k);
  }
  while (!left.empty()) {
    const SubmoduleId to = task_sigma_[left.front()];
    DofSet group{};
    for (std::size_t k : left) group.set(k, task_sigma_[k] == to);
    for (std::size_t k : group) submodules_[to]->set_setpoint(k, task_setpoint_[k]);
    emit_switch({.kind = EventKind::Release, .dofs = group, .detector = FixedName("release")}, to);
    switch_dofs(group, to, view.signals);
    left -= group;
  }
}

void Supervisor::take_over(const CycleView& view, DofSet dofs, SubmoduleId backup,
                           EventKind kind) noexcept {
  apply_takeover_limits(view, dofs, backup);
  set_backup_setpoints(dofs, backup);
  // One event per causing detector (and per submodule left, in emit_switch).
  DofSet left = dofs;
  while (!left.empty()) {
    const DetectorId cause = cause_[left.front()];
    DofSet group{};
    for (std::size_t k : left) group.set(k, cause_[k] == cause);
    if (cause == kNoDetector) {
      emit_switch({.kind = kind, .dofs = group, .detector = FixedName("guard")}, backup);
    } else {
      // The value that crossed: of a DOF of the group if the detector fired for one, else
      // of the DOF that brought the whole group along (scope All).
      const DetectorOutput& out = outputs_[cause];
      const DofSet fired_in_group = group & out.fired;
      const std::size_t k = !fired_in_group.empty() ? fired_in_group.front() : out.fired.front();
      const bool fired = out.fired.contains(k);
      emit_switch({.kind = kind,
                   .dofs = group,
                   .detector = FixedName(detectors_[cause]->name()),
                   .reason = fired ? detectors_[cause]->reason_name(out.reason[k]) : "",
                   .value = fired ? out.value[k] : 0.0,
                   .threshold = fired ? out.threshold[k] : 0.0},
                  backup);
    }
    left -= group;
  }
  switch_dofs(dofs, backup, view.signals);
  last_takeover_ |= dofs;
}

void Supervisor::hand_over(const CycleView& view, DofSet dofs, SubmoduleId backup) noexcept {
  apply_takeover_limits(view, dofs, backup);
  set_backup_setpoints(dofs, backup);
  switch_dofs(dofs, backup, view.signals);
  last_takeover_ |= dofs;
}

void Supervisor::apply_takeover_limits(const CycleView& view, DofSet dofs,
                                       SubmoduleId backup) noexcept {
  Submodule& target = *submodules_[backup];
  target.restore_limits(dofs);
  if (!config_.takeover_limits) return;
  std::array<MotionLimits, kMaxDofs> limits = config_.limits;
  const TakeoverRequest request{dofs, backup, view.command, view.signals, time_};
  config_.takeover_limits(request, std::span<MotionLimits>(limits.data(), config_.dofs));
  DofSet rejected{};
  for (std::size_t k : dofs) {
    if (limits[k].valid()) {
      target.set_limits(k, limits[k]);
    } else {
      rejected.insert(k);
    }
  }
  if (!rejected.empty()) {
    const std::size_t k = rejected.front();
    emit({.kind = EventKind::LimitsRejected,
          .dofs = rejected,
          .detector = FixedName("takeover_limits"),
          .value = limits[k].a_max,
          .threshold = config_.limits[k].a_max,
          .to = name_of(backup)});
  }
}

void Supervisor::set_backup_setpoints(DofSet dofs, SubmoduleId backup) noexcept {
  for (std::size_t k : dofs) {
    if (backup == kVelocityOtg) {
      velocity_otg_.set_setpoint(k, {0.0, config_.stop_velocity[k], 0.0});
    } else {
      position_otg_.set_setpoint(
          k, {config_.safe_position[k], config_.safe_velocity[k], config_.safe_acceleration[k]});
    }
  }
}

// The DOFs leave their submodules (deactivate, one call per submodule with exactly the DOFs
// it loses), then `to` activates them from the last command. A DOF already on `to` is not
// deactivated: it is re-activated (a backup retargeted by a takeover).
void Supervisor::switch_dofs(DofSet dofs, SubmoduleId to, const Signals& signals) noexcept {
  std::array<DofSet, kMaxSubmodules> leaving{};
  for (std::size_t k : dofs) {
    const SubmoduleId from = sigma_[k];
    if (from == to) continue;
    if (is_backup(from)) submodules_[from]->restore_limits(DofSet{k});
    leaving[from].insert(k);
    sigma_[k] = to;
    switched_.insert(k);
  }
  for (std::size_t id = 0; id < submodule_count_; ++id) {
    if (!leaving[id].empty()) submodules_[id]->deactivate(leaving[id]);
  }
  submodules_[to]->activate(dofs, {last_command_.data(), config_.dofs}, signals);
}

// ---- helpers -------------------------------------------------------------------------------

// One event per submodule the DOFs leave (`event.dofs` split by their σ).
void Supervisor::emit_switch(Event event, SubmoduleId to) noexcept {
  DofSet left = event.dofs;
  event.to = name_of(to);
  while (!left.empty()) {
    const SubmoduleId from = sigma_[left.front()];
    DofSet group{};
    for (std::size_t k : left) group.set(k, sigma_[k] == from);
    event.dofs = group;
    event.from = name_of(from);
    emit(event);
    left -= group;
  }
}

void Supervisor::emit(Event event) noexcept {
  event.cycle = cycle_;
  event.time = time_;
  if (event.reason == nullptr) event.reason = "";
  events_.push(event);
}

FixedName Supervisor::name_of(SubmoduleId id) const noexcept {
  return id < submodule_count_ ? FixedName(submodules_[id]->name()) : FixedName();
}

DofSet Supervisor::owned_by(SubmoduleId id) const noexcept {
  DofSet owned{};
  for (std::size_t k = 0; k < config_.dofs; ++k) owned.set(k, sigma_[k] == id);
  return owned;
}

// A command is bad when it is not finite or lies outside the states one cycle of jerk in
// [-J, J] reaches from the last command (reachable.hpp), J the larger of the submodule's and
// the configured j_max times guard_factor, each bound widened by a rounding tolerance.
Supervisor::GuardVerdict Supervisor::check_command(std::size_t k, double dt) const noexcept {
  const otg::State& s = command_[k];
  const otg::State& prev = last_command_[k];
  if (!std::isfinite(s.p)) return {"p not finite", s.p, 0.0};
  if (!std::isfinite(s.v)) return {"v not finite", s.v, 0.0};
  if (!std::isfinite(s.a)) return {"a not finite", s.a, 0.0};
  const double j = config_.guard_factor *
                   std::max(submodules_[sigma_[k]]->limits(k).j_max, config_.limits[k].j_max);
  const OneCycleReach reach = reachable_in_one_cycle(prev, s.a, j, dt);
  const auto outside = [](double x, const Interval& range, double reference, double tol) {
    if (x >= range.lo - tol && x <= range.hi + tol) return GuardVerdict{};
    // The jump from the middle path, and how far the bound lets it go on that side.
    const double bound = x > reference ? range.hi - reference : reference - range.lo;
    return GuardVerdict{"", x - reference, bound};
  };
  GuardVerdict v = outside(s.a, reach.a, prev.a, kGuardTolerance * std::max(1.0, std::abs(prev.a)));
  if (v.reason != nullptr) return {"a", v.value, v.threshold};
  v = outside(s.v, reach.v, reach.reference.v,
              kGuardTolerance * std::max({1.0, std::abs(prev.v), std::abs(s.v)}));
  if (v.reason != nullptr) return {"v", v.value, v.threshold};
  v = outside(s.p, reach.p, reach.reference.p,
              kGuardTolerance * std::max({1.0, std::abs(prev.p), std::abs(s.p)}));
  if (v.reason != nullptr) return {"p", v.value, v.threshold};
  return {};
}

Backup Supervisor::backup_of(DetectorId id) const noexcept {
  const Backup b = detector_options_[id].backup;
  return b == Backup::Default ? config_.backup : b;
}

}  // namespace steady::control
