#pragma once
// The closed loop of the system tests: plant → signals → Supervisor::update → command →
// plant, with the physical checks applied to every cycle's command:
//   - continuity at every cycle (continuity.hpp), switch cycles included;
//   - after a DOF's takeover, the backup's limits (a DOF taken over outside them may only
//     come back towards them);
//   - the command always finite;
//   - same-cycle takeover: a DOF that a detector fired for while a non-backup submodule
//     drove it is on a backup after that very update (off for monitoring-only detectors);
// and the events drained into a vector after every cycle (the test is the consumer).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "continuity.hpp"
#include "plant.hpp"
#include "steady/control/events.hpp"
#include "steady/control/supervisor.hpp"

namespace steady::control::testing {

class Loop {
 public:
  Loop(Supervisor& supervisor, Plant& plant) : supervisor_(supervisor), plant_(plant) {}

  /// Puts plant and command at `state` and activates the supervisor.
  bool start(std::span<const otg::State> state) { return start(state, state); }
  /// Commands `command` with the plant at `plant` (e.g. in equilibrium against a contact).
  bool start(std::span<const otg::State> state, std::span<const otg::State> plant) {
    plant_.reset(plant);
    plant_.read(signals_);
    std::fill(takeover_cycle_.begin(), takeover_cycle_.end(), -1);
    return supervisor_.activate(state, signals_);
  }

  /// One cycle. Returns the supervisor's status.
  Status cycle() {
    const std::size_t n = supervisor_.dofs();
    plant_.read(signals_);
    std::array<otg::State, kMaxDofs> prev{};
    std::array<SubmoduleId, kMaxDofs> prev_sigma{};
    for (std::size_t k = 0; k < n; ++k) {
      prev[k] = supervisor_.command()[k];
      prev_sigma[k] = supervisor_.sigma(k);
    }
    const Status status = supervisor_.update(signals_, supervisor_.config().cycle_time);
    const std::int64_t c = static_cast<std::int64_t>(supervisor_.cycle()) - 1;
    const double dt = supervisor_.config().cycle_time;
    for (std::size_t k = 0; k < n; ++k) {
      const otg::State& s = supervisor_.command()[k];
      const MotionLimits& configured = supervisor_.config().limits[k];
      const Submodule& active = supervisor_.submodule(supervisor_.sigma(k));
      const double j = std::max(configured.j_max, active.limits(k).j_max);
      const std::string step = check_step(prev[k], s, j, dt);
      if (!step.empty()) fail(c, k, "continuity: " + step);
      if (supervisor_.last_takeover().contains(k)) {
        takeover_cycle_[k] = c;
        at_takeover_[k] = prev[k];
      }
      if (takeover_cycle_[k] >= 0 && is_backup(supervisor_.sigma(k))) {
        // Within the backup's limits (upper and lower), or, from a takeover state outside
        // them, no further out than unavoidable: a no further, and v no further than
        // v + a·|a|/(2·j_max), where the velocity ends when a is brought to zero at full jerk.
        const MotionLimits& l = active.limits(k);
        const otg::State& t = at_takeover_[k];
        const double v_unavoidable = t.v + t.a * std::abs(t.a) / (2.0 * l.j_max);
        MotionLimits allowed = l;
        allowed.v_max = std::max({l.v_max, t.v, v_unavoidable});
        allowed.v_min = std::min({l.v_lower(), t.v, v_unavoidable});
        allowed.a_max = std::max(l.a_max, t.a);
        allowed.a_min = std::min(l.a_lower(), t.a);
        const std::string lim = check_limits(s, allowed);
        if (!lim.empty()) fail(c, k, "limits after takeover: " + lim);
      }
    }
    if (same_cycle_check_ && (status == Status::Ok || status == Status::TookOver)) {
      for (std::size_t i = 0; i < supervisor_.detector_count(); ++i) {
        for (std::size_t k : supervisor_.detector_output(static_cast<DetectorId>(i)).fired) {
          if (!is_backup(prev_sigma[k]) && !is_backup(supervisor_.sigma(k))) {
            fail(c, k, "detected but not taken over in the same cycle");
          }
        }
      }
    }
    Event e;
    while (supervisor_.events().pop(e)) {
      const std::string_view reason = e.reason;
      if (forbid_jump_guards_ && e.kind == EventKind::Guard &&
          (reason == "a" || reason == "v" || reason == "p")) {
        fail(c, e.dofs.front(), "guard false alarm on a built-in submodule: " + to_json_line(e));
      }
      events_.push_back(e);
    }
    plant_.step(supervisor_.command());
    ++cycles_;
    return status;
  }

  /// Runs `n` cycles; returns the number of cycles that returned TookOver.
  int run(int n) {
    int took = 0;
    for (int i = 0; i < n; ++i) took += cycle() == Status::TookOver ? 1 : 0;
    return took;
  }

  /// True when every DOF in dofs is commanded at rest (|v|, |a| below tol).
  bool at_rest(DofSet dofs, double tol = 1e-8) const {
    for (std::size_t k : dofs) {
      const otg::State& s = supervisor_.command()[k];
      if (std::abs(s.v) > tol || std::abs(s.a) > tol) return false;
    }
    return true;
  }

  /// First event of a kind (and, when given, of a detector); nullptr when none.
  const Event* find(EventKind kind, std::string_view detector = {}) const {
    for (const Event& e : events_) {
      if (e.kind == kind && (detector.empty() || e.detector.view() == detector)) return &e;
    }
    return nullptr;
  }
  std::size_t count(EventKind kind) const {
    return static_cast<std::size_t>(std::count_if(
        events_.begin(), events_.end(), [kind](const Event& e) { return e.kind == kind; }));
  }

  const std::vector<Event>& events() const { return events_; }
  const std::vector<std::string>& failures() const { return failures_; }
  std::int64_t takeover_cycle(std::size_t k) const { return takeover_cycle_[k]; }
  Signals& signals() { return signals_; }
  /// For systems with monitoring-only detectors.
  void set_same_cycle_check(bool on) { same_cycle_check_ = on; }
  /// For systems of built-in submodules only: a Guard event for a jump in p, v or a (not
  /// a failed DOF or a non-finite command) is a failure, a false alarm of the guard.
  void forbid_jump_guards(bool on = true) { forbid_jump_guards_ = on; }
  int cycles() const { return cycles_; }

 private:
  void fail(std::int64_t cycle, std::size_t dof, const std::string& what) {
    if (failures_.size() < 20) {
      failures_.push_back("cycle " + std::to_string(cycle) + " DOF " + std::to_string(dof) + " (" +
                          std::string(supervisor_.active_submodule_name(dof)) + "): " + what);
    } else {
      ++failures_hidden_;
    }
  }

  bool forbid_jump_guards_{false};
  Supervisor& supervisor_;
  Plant& plant_;
  Signals signals_{};
  std::vector<Event> events_;
  std::vector<std::string> failures_;
  std::size_t failures_hidden_{0};
  std::array<std::int64_t, kMaxDofs> takeover_cycle_{};
  std::array<otg::State, kMaxDofs> at_takeover_{};
  int cycles_{0};
  bool same_cycle_check_{true};
};

/// Joins failures into one message for an assertion.
inline std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

}  // namespace steady::control::testing
