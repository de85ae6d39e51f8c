// The paper's two experiments end to end on the simulated arm, supervisor on and off; a
// sensor fault; determinism.
//
// Expected numbers come from the scenarios' stories (see the comments in the files):
// - paper-velocity-stop: the fast force controller starts once the approach (about 0.35 s)
//   and the 2.78 s slide are over, near t = 3.12 s; the bouncing needs a few sign changes of
//   the z velocity, so the detector fires between 3.15 and 3.5 s (the paper: 3.293 s).
// - paper-pose-stop: the fast visual servo starts at 0.5 s with a 2 px step of its target,
//   while the slow servo is still centring; the oscillation (about 8 Hz) grows from the step
//   response, so the 4 m/s² amplitude is crossed within about three periods, between 0.5 and
//   0.9 s (the paper: 0.662 s).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "sim_paths.hpp"
#include "steady/otg/limits.hpp"
#include "steady/sim/cartesian.hpp"
#include "steady/sim/log.hpp"
#include "steady/sim/scenario.hpp"
#include "steady/sim/simulation.hpp"

namespace steady::sim {
namespace {

constexpr const char* kVelocityStop = "scenarios/paper-velocity-stop.yaml";
constexpr const char* kVelocityStopSync = "scenarios/paper-velocity-stop-sync.yaml";
constexpr const char* kPoseStop = "scenarios/paper-pose-stop.yaml";

struct SimRun {
  std::unique_ptr<Simulation> sim;
  RunSummary summary;
};

// Each scenario runs once per supervisor setting for all tests of this program.
const SimRun& run_of(const std::string& file, bool supervisor) {
  static std::map<std::pair<std::string, bool>, SimRun> cache;
  const auto key = std::make_pair(file, supervisor);
  auto it = cache.find(key);
  if (it == cache.end()) {
    SimRun r;
    RunOptions o;
    o.supervisor = supervisor;
    r.sim = std::make_unique<Simulation>(load_scenario(test::source_path(file)), o);
    r.sim->run();
    r.summary = r.sim->summary();
    it = cache.emplace(key, std::move(r)).first;
  }
  return it->second;
}

std::size_t index_at(const Simulation& sim, double t) {
  const auto& rec = sim.records();
  for (std::size_t i = 0; i < rec.size(); ++i) {
    if (rec[i].time >= t - 1e-12) return i;
  }
  return rec.size();
}

// Continuity of the command in every cycle: |Δa| <= j_max·dt, and p, v consistent with
// integrating a jerk within ±j_max over the cycle:
//   |Δv − (a0 + a1)/2·dt| <= j_max·dt²/4,   |Δp − v0·dt − a0·dt²/2| <= j_max·dt³/6.
void expect_continuous(const Simulation& sim) {
  const auto& rec = sim.records();
  const Scenario& s = sim.scenario();
  const double dt = s.cycle_time;
  int bad = 0;
  for (std::size_t i = 1; i < rec.size(); ++i) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      const double J = s.max_jerk[k];
      const double p0 = rec[i - 1].cmd_p[k], v0 = rec[i - 1].cmd_v[k], a0 = rec[i - 1].cmd_a[k];
      const double p1 = rec[i].cmd_p[k], v1 = rec[i].cmd_v[k], a1 = rec[i].cmd_a[k];
      const double tol = 1e-12 * std::max({1.0, std::abs(p1), std::abs(v1), std::abs(a1)});
      const bool ok_a = std::abs(a1 - a0) <= J * dt * (1 + 1e-9) + tol;
      const bool ok_v =
          std::abs(v1 - v0 - 0.5 * (a0 + a1) * dt) <= J * dt * dt / 4 * (1 + 1e-6) + tol;
      const bool ok_p = std::abs(p1 - p0 - v0 * dt - 0.5 * a0 * dt * dt) <=
                        J * dt * dt * dt / 6 * (1 + 1e-6) + tol;
      if (!(ok_a && ok_v && ok_p) && bad++ < 5) {
        ADD_FAILURE() << "discontinuity at t = " << rec[i].time << " DOF " << kCartesianDofNames[k]
                      << ": da " << a1 - a0 << " (max " << J * dt << "), v " << v0 << " -> " << v1
                      << ", a " << a0 << " -> " << a1;
      }
    }
  }
  EXPECT_EQ(bad, 0);
}

// The configured limits over the whole run; after the takeover the a_max of eqn (11) (or the
// acceleration at the takeover, when it was higher: the OTG brakes into the new bound).
void expect_limits_held(const Simulation& sim, const RunSummary& sum) {
  const auto& rec = sim.records();
  const Scenario& s = sim.scenario();
  const std::size_t i0 = sum.takeover_time ? index_at(sim, *sum.takeover_time) : rec.size();
  for (std::size_t i = 0; i < rec.size(); ++i) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      ASSERT_LE(std::abs(rec[i].cmd_v[k]), s.max_velocity[k] * (1 + 1e-9))
          << "t = " << rec[i].time << " DOF " << kCartesianDofNames[k];
      ASSERT_LE(std::abs(rec[i].cmd_a[k]), s.max_acceleration[k] * (1 + 1e-9))
          << "t = " << rec[i].time << " DOF " << kCartesianDofNames[k];
      if (i >= i0 && i0 > 0) {
        const double bound =
            std::max(sum.takeover_a_max[k], std::abs(rec[i0 - 1].cmd_a[k])) * (1 + 1e-9) + 1e-12;
        ASSERT_LE(std::abs(rec[i].cmd_a[k]), bound)
            << "after the takeover, t = " << rec[i].time << " DOF " << kCartesianDofNames[k];
      }
    }
    ASSERT_TRUE(rec[i].q.allFinite());
  }
  // Joint torques: the demand never exceeds the limits after the takeover.
  EXPECT_EQ(sum.saturated_cycles_after_takeover, 0u);
  EXPECT_LE(sum.peak_torque_ratio.maxCoeff(), 1.0);
}

// First cycle of the trailing run where `holds` is true for DOF k, for the DOFs that were
// moving at the takeover; returns the spread (cycles) between the first and last DOF.
template <class Holds>
long arrival_spread(const Simulation& sim, double takeover, Holds holds) {
  const auto& rec = sim.records();
  const std::size_t i0 = index_at(sim, takeover);
  long first = -1, last = -1;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    std::size_t i = rec.size();
    while (i > i0 && holds(rec[i - 1], k)) --i;
    if (i == i0) continue;  // never left (not moving at the takeover)
    const long c = static_cast<long>(i);
    first = first < 0 ? c : std::min(first, c);
    last = std::max(last, c);
  }
  return first < 0 ? 0 : last - first;
}

TEST(PaperVelocityStop, DetectsTheInstabilityAndTakesOverInTheSameCycle) {
  const SimRun& r = run_of(kVelocityStop, true);
  ASSERT_TRUE(r.summary.detection_time);
  EXPECT_EQ(r.summary.detector, "velocity_sign_changes");
  EXPECT_GT(*r.summary.detection_time, 3.15);
  EXPECT_LT(*r.summary.detection_time, 3.5);
  ASSERT_TRUE(r.summary.takeover_time);
  EXPECT_EQ(*r.summary.takeover_time, *r.summary.detection_time);  // the same cycle
  EXPECT_EQ(r.summary.backup, "velocity_otg");
  // All six DOFs on the velocity OTG from then on.
  const auto& rec = r.sim->records();
  for (std::size_t i = index_at(*r.sim, *r.summary.takeover_time); i < rec.size(); ++i) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) ASSERT_EQ(rec[i].sigma[k], 0) << i;
  }
  // eqn (11) reduced a_max at this state (the torque limits bind below 15 m/s²).
  EXPECT_LT(r.summary.takeover_scale, 1.0);
  EXPECT_GT(r.summary.takeover_scale, 0.2);
}

TEST(PaperVelocityStop, CommandIsContinuous) {
  expect_continuous(*run_of(kVelocityStop, true).sim);
}

TEST(PaperVelocityStop, LimitsHeld) {
  const SimRun& r = run_of(kVelocityStop, true);
  expect_limits_held(*r.sim, r.summary);
  EXPECT_EQ(r.summary.ik_events, 0u);
}

TEST(PaperVelocityStop, ComesToRest) {
  const SimRun& r = run_of(kVelocityStop, true);
  ASSERT_TRUE(r.summary.rest_time);
  // |v| < 1e-6 from the rest time to the end, for every DOF.
  const auto& rec = r.sim->records();
  for (std::size_t i = index_at(*r.sim, *r.summary.rest_time); i < rec.size(); ++i) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) ASSERT_LT(std::abs(rec[i].cmd_v[k]), 1e-6);
  }
  EXPECT_LT(*r.summary.rest_time - *r.summary.takeover_time, 0.5);
  // Each DOF by its own algorithm, as in the paper (no synchronization): every DOF that was
  // moving at the takeover rests by the rest time, and they do not all arrive together (the
  // rotations' stops are tens of cycles shorter than z's).
  ASSERT_EQ(r.sim->scenario().backup.synchronization, otg::Synchronization::None);
  const long spread = arrival_spread(
      *r.sim, *r.summary.takeover_time,
      [](const CycleRecord& c, std::size_t k) { return std::abs(c.cmd_v[k]) < 1e-6; });
  EXPECT_GT(spread, 10);
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    ASSERT_TRUE(r.summary.rest_time_dof[k]) << kCartesianDofNames[k];
    EXPECT_LE(*r.summary.rest_time_dof[k], *r.summary.rest_time) << kCartesianDofNames[k];
  }
  // And the arm itself settles (measured, last 0.2 s).
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    EXPECT_LT(r.summary.final_measured_speed[k], 2e-3) << kCartesianDofNames[k];
  }
}

// paper-velocity-stop-sync.yaml with the paper's unsynchronized stop (the twin that differs
// in backup.synchronization only; the file's limits differ from paper-velocity-stop.yaml's).
const SimRun& unsynchronized_twin() {
  static const SimRun twin = [] {
    Scenario s = load_scenario(test::source_path(kVelocityStopSync));
    s.backup.synchronization = otg::Synchronization::None;
    SimRun r;
    r.sim = std::make_unique<Simulation>(s, RunOptions{});
    r.sim->run();
    r.summary = r.sim->summary();
    return r;
  }();
  return twin;
}

TEST(PaperVelocityStopSync, AllDofsComeToRestTogether) {
  const SimRun& r = run_of(kVelocityStopSync, true);
  const SimRun& paper = unsynchronized_twin();
  ASSERT_TRUE(r.summary.rest_time);
  ASSERT_TRUE(r.summary.takeover_time);
  ASSERT_TRUE(paper.summary.rest_time);
  // The same run up to the takeover (only the backup's synchronization differs).
  EXPECT_EQ(*r.summary.takeover_time, *paper.summary.takeover_time);
  expect_continuous(*r.sim);
  expect_limits_held(*r.sim, r.summary);
  // Time-synchronized: every DOF that was moving reaches |v| < 1e-6 within one cycle of the
  // others (the slowest stop, rz's, sets the duration; the others are stretched to it), and the
  // stop takes as long as the unsynchronized one's slowest DOF.
  ASSERT_EQ(r.sim->scenario().backup.synchronization, otg::Synchronization::Time);
  const long spread = arrival_spread(
      *r.sim, *r.summary.takeover_time,
      [](const CycleRecord& c, std::size_t k) { return std::abs(c.cmd_v[k]) < 1e-6; });
  EXPECT_LE(spread, 1);
  EXPECT_LE(r.summary.rest_spread, r.summary.cycle_time * 1.5);
  EXPECT_NEAR(*r.summary.rest_time, *paper.summary.rest_time, 1.5 * r.summary.cycle_time);
}

TEST(PaperVelocityStop, WithoutTheSupervisorItKeepsBouncing) {
  const SimRun& r = run_of(kVelocityStop, false);
  EXPECT_TRUE(r.summary.detection_time);  // the detector still reports
  EXPECT_FALSE(r.summary.takeover_time);
  EXPECT_FALSE(r.summary.rest_time);
  // In the last 0.5 s the z command still swings (the probe bounces on the table).
  const auto& rec = r.sim->records();
  double vmax = 0.0;
  for (std::size_t i = index_at(*r.sim, r.summary.simulated - 0.5); i < rec.size(); ++i) {
    vmax = std::max(vmax, std::abs(rec[i].cmd_v[2]));
  }
  EXPECT_GT(vmax, 0.05);
}

TEST(PaperPoseStop, DetectsTheAccelerationAndTakesOver) {
  const SimRun& r = run_of(kPoseStop, true);
  ASSERT_TRUE(r.summary.detection_time);
  EXPECT_EQ(r.summary.detector, "acceleration_amplitude");
  EXPECT_GT(*r.summary.detection_time, 0.5);
  EXPECT_LT(*r.summary.detection_time, 0.9);
  EXPECT_GT(r.summary.detection_value, r.summary.detection_threshold);
  ASSERT_TRUE(r.summary.takeover_time);
  EXPECT_EQ(*r.summary.takeover_time, *r.summary.detection_time);
  EXPECT_EQ(r.summary.backup, "position_otg");
  const auto& rec = r.sim->records();
  for (std::size_t i = index_at(*r.sim, *r.summary.takeover_time); i < rec.size(); ++i) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) ASSERT_EQ(rec[i].sigma[k], 1) << i;
  }
}

TEST(PaperPoseStop, CommandIsContinuous) { expect_continuous(*run_of(kPoseStop, true).sim); }

TEST(PaperPoseStop, LimitsHeld) {
  const SimRun& r = run_of(kPoseStop, true);
  expect_limits_held(*r.sim, r.summary);
  EXPECT_EQ(r.summary.ik_events, 0u);
}

TEST(PaperPoseStop, ReachesTheSafePoseWithAllDofsTogether) {
  const SimRun& r = run_of(kPoseStop, true);
  ASSERT_TRUE(r.summary.arrival);
  EXPECT_LT(r.summary.safe_pose_error, 1e-9);
  const DofValues& safe = r.sim->safe_pose();
  const DofValues& start = r.sim->start_pose();
  // The safe pose is 0.1 m above the start, turned by (-0.1, 0.1, 0.3) rad.
  EXPECT_NEAR(safe[2] - start[2], 0.1, 1e-12);
  EXPECT_NEAR(safe[5] - start[5], 0.3, 1e-12);
  const long spread = arrival_spread(
      *r.sim, *r.summary.takeover_time, [&safe](const CycleRecord& c, std::size_t k) {
        return std::abs(c.cmd_p[k] - safe[k]) < 1e-9 && std::abs(c.cmd_v[k]) < 1e-9;
      });
  EXPECT_LE(spread, 1);
  EXPECT_LE(r.summary.arrival_spread, r.summary.cycle_time * 1.5);
  // The measured pose follows: within 1 mm and 5 mrad at the end.
  const CycleRecord& last = r.sim->records().back();
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    EXPECT_NEAR(last.meas_p[k], safe[k], k < 3 ? 1e-3 : 5e-3) << kCartesianDofNames[k];
  }
}

TEST(PaperPoseStop, WithoutTheSupervisorTheOscillationGrows) {
  const SimRun& r = run_of(kPoseStop, false);
  EXPECT_TRUE(r.summary.detection_time);
  EXPECT_FALSE(r.summary.takeover_time);
  const auto& rec = r.sim->records();
  double vmax = 0.0;
  for (std::size_t i = index_at(*r.sim, r.summary.simulated - 0.5); i < rec.size(); ++i) {
    vmax = std::max({vmax, std::abs(rec[i].cmd_v[0]), std::abs(rec[i].cmd_v[1])});
  }
  EXPECT_GT(vmax, 0.1);
}

TEST(SensorFault, NanForceReadingIsCaughtAndNeverReachesTheCommand) {
  Scenario s = load_scenario(test::source_path(kVelocityStop));
  s.duration = 1.2;
  Fault f;
  f.kind = FaultKind::NaN;
  f.channels = channels_of(Sensor::ForceTorque);
  f.start = 0.7;  // while pressing and sliding with the stable controller
  s.faults.push_back(f);
  Simulation sim(s, RunOptions{});
  sim.run();
  const RunSummary sum = sim.summary();
  ASSERT_TRUE(sum.detection_time);
  EXPECT_EQ(sum.detector, "ft_malfunction");
  EXPECT_NEAR(*sum.detection_time, 0.7, 1e-9);
  ASSERT_TRUE(sum.takeover_time);
  EXPECT_EQ(*sum.takeover_time, *sum.detection_time);
  for (const CycleRecord& r : sim.records()) {
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      ASSERT_TRUE(std::isfinite(r.cmd_p[k]) && std::isfinite(r.cmd_v[k]) &&
                  std::isfinite(r.cmd_a[k]));
    }
  }
  expect_continuous(sim);
  bool reason_nan = false;
  for (const SimEvent& e : sim.events()) {
    if (e.kind == "detection" && e.detector == "ft_malfunction") reason_nan = e.reason == "nan";
  }
  EXPECT_TRUE(reason_nan);
}

// Issue 18.1: the guard checks p, v and a of every command against one cycle of bounded
// jerk; the built-in submodules of the scenario files never trip it (a guard event for a
// jump would be a false alarm), supervisor on and off.
TEST(Guard, NoFalseAlarmOnTheBuiltInSubmodules) {
  for (const char* file : {kVelocityStop, kPoseStop, "scenarios/ft-freeze-stop.yaml"}) {
    for (const bool supervisor : {true, false}) {
      for (const SimEvent& e : run_of(file, supervisor).sim->events()) {
        EXPECT_FALSE(e.kind == "guard" && (e.reason == "a" || e.reason == "v" || e.reason == "p"))
            << file << " supervisor " << supervisor << ": guard at t = " << e.time << " ("
            << e.reason << " jumped by " << e.value << ", bound " << e.threshold << ")";
      }
    }
  }
}

// Issue 18 part 4: scenarios/workspace-stop.yaml, a time-synchronized stop from a sweep
// towards limits.max_position x. Runs `bounded` and the same without the workspace: without
// it the stretched stop of x crosses the edge, with it x stops inside (in its own time); the
// runs are the same bit for bit until the takeover, and so are the other DOFs' commands
// throughout. Returns the highest x of both runs.
std::pair<double, double> expect_inside_only_with_the_workspace(const Scenario& bounded) {
  const double edge = bounded.max_position[0];
  EXPECT_TRUE(std::isfinite(edge));
  Scenario free = bounded;
  free.max_position.fill(std::numeric_limits<double>::infinity());
  Simulation with(bounded, RunOptions{});
  Simulation without(free, RunOptions{});
  with.run();
  without.run();
  const RunSummary summary = with.summary();
  EXPECT_TRUE(summary.takeover_time.has_value());
  const double takeover = summary.takeover_time.value_or(0.0);
  const auto& a = with.records();
  const auto& b = without.records();
  EXPECT_EQ(a.size(), b.size());
  double highest_with = -HUGE_VAL, highest_without = -HUGE_VAL;
  int differences = 0;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    highest_with = std::max(highest_with, a[i].cmd_p[0]);
    highest_without = std::max(highest_without, b[i].cmd_p[0]);
    if (a[i].time < takeover && a[i].cmd_p[0] != b[i].cmd_p[0]) ++differences;
    for (std::size_t k = 1; k < kCartesianDofs; ++k) {
      if (a[i].cmd_p[k] != b[i].cmd_p[k]) ++differences;
    }
  }
  EXPECT_EQ(differences, 0);
  EXPECT_GT(highest_without, edge);  // the synchronized stop crosses the edge
  EXPECT_LE(highest_with, edge);     // ... and stays inside when given it
  // Both end at rest, with no submodule error (the OTG found the motion inside).
  for (const Simulation* sim : {&with, &without}) {
    const CycleRecord& last = sim->records().back();
    for (std::size_t k = 0; k < kCartesianDofs; ++k) EXPECT_NEAR(last.cmd_v[k], 0.0, 1e-9);
    for (const SimEvent& e : sim->events()) EXPECT_NE(e.kind, "submodule_error") << e.time;
  }
  expect_continuous(with);
  return {highest_with, highest_without};
}

TEST(Workspace, TheVelocityStopStaysInsideTheWorkspaceItIsGiven) {
  const Scenario s = load_scenario(test::source_path("scenarios/workspace-stop.yaml"));
  ASSERT_EQ(s.backup.strategy, control::Backup::Velocity);
  const auto [with, without] = expect_inside_only_with_the_workspace(s);
  EXPECT_GT(without, s.max_position[0] + 0.05);  // 10 cm across
  EXPECT_LT(with, s.max_position[0] - 0.02);     // x stops in its own time, 3 cm inside
}

// The position backup (to the start pose, time-synchronized) on the same sweep: stretched to
// rz's return, x's turn passes its own stop point by 1.1 cm; with the edge 6.5 mm beyond that
// point it would cross, with the workspace it turns at the stop point and both runs reach the
// safe pose.
TEST(Workspace, ThePositionBackupStaysInsideTheWorkspaceItIsGiven) {
  Scenario s = load_scenario(test::source_path("scenarios/workspace-stop.yaml"));
  s.backup.strategy = control::Backup::Position;
  s.backup.safe_pose_relative = true;
  s.backup.safe_pose_given.fill(false);
  s.backup.safe_pose_given[0] = true;  // x back to the start; the others stay at the start
  s.backup.safe_pose[0] = 0.0;
  s.max_position[0] = 0.545;
  s.duration = 4.0;
  const auto [with, without] = expect_inside_only_with_the_workspace(s);
  EXPECT_GT(without, 0.549);
  EXPECT_LT(with, 0.539);
}

// A workspace that excludes the start pose (or the safe pose) is a scenario error naming the
// bound, before the supervisor would refuse its safe position.
TEST(Workspace, TheStartPoseMustLieInside) {
  Scenario s = load_scenario(test::source_path("scenarios/workspace-stop.yaml"));
  s.max_position[0] = 0.40;  // the start x is 0.413
  try {
    Simulation sim(s, RunOptions{});
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "limits.max_position");
    EXPECT_NE(std::string(e.what()).find("DOF x: the start pose 0.41"), std::string::npos)
        << e.what();
  }
  s = load_scenario(test::source_path("scenarios/workspace-stop.yaml"));
  s.backup.strategy = control::Backup::Position;
  s.backup.safe_pose_relative = true;
  s.backup.safe_pose_given[1] = true;
  s.backup.safe_pose[1] = -0.2;  // y 0.049 - 0.2
  s.min_position[1] = -0.1;
  try {
    Simulation sim(s, RunOptions{});
    ADD_FAILURE() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.field(), "limits.min_position");
    EXPECT_NE(std::string(e.what()).find("DOF y: the safe pose -0.15"), std::string::npos)
        << e.what();
  }
}

std::string csv_of(const Scenario& s, std::uint64_t seed) {
  RunOptions o;
  o.seed = seed;
  Simulation sim(s, o);
  sim.run();
  std::ostringstream out;
  write_csv(out, sim.records(), sim.submodule_names());
  write_events(out, sim.events());
  return out.str();
}

TEST(Determinism, SameScenarioAndSeedGiveTheSameLogBitForBit) {
  Scenario s = load_scenario(test::source_path(kVelocityStop));
  s.duration = 1.25;  // past the takeover
  const std::string a = csv_of(s, 3);
  const std::string b = csv_of(s, 3);
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("velocity_otg"), std::string::npos);
  // Another seed: other noise, another log.
  EXPECT_NE(a, csv_of(s, 4));
}

}  // namespace
}  // namespace steady::sim
