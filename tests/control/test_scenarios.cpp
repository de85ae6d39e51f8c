// Scenarios that really go unstable or fail, on the synthetic plant, with every detector
// enabled. Each must be detected, taken over in the same cycle with continuous commands,
// and brought to rest within the limits. The harness (harness.hpp) checks continuity at
// every cycle and the backup's limits after each takeover; the tests check the rest.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "rig.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

using testing::Rig;
using testing::RigConfig;
using testing::SensorFault;

// The detection by `detector` and the takeover it caused happen in one cycle, and the
// update of that cycle returned TookOver (the loop records the takeover cycle per DOF).
void expect_same_cycle_takeover(const Rig& rig, std::string_view detector, std::size_t dof) {
  const Event* detection = rig.loop.find(EventKind::Detection, detector);
  const Event* takeover = rig.loop.find(EventKind::Takeover, detector);
  ASSERT_NE(detection, nullptr) << "no detection by " << detector;
  ASSERT_NE(takeover, nullptr) << "no takeover by " << detector;
  EXPECT_EQ(detection->cycle, takeover->cycle);
  EXPECT_TRUE(takeover->dofs.contains(dof));
  EXPECT_EQ(rig.loop.takeover_cycle(dof), static_cast<std::int64_t>(takeover->cycle));
  EXPECT_TRUE(takeover->to.view() == "velocity_otg" || takeover->to.view() == "position_otg");
}

void expect_clean(const Rig& rig) {
  EXPECT_TRUE(rig.loop.failures().empty()) << testing::joined(rig.loop.failures());
}

// The first detection of any kind, for reporting.
std::string first_detector(const Rig& rig) {
  const Event* e = rig.loop.find(EventKind::Detection);
  return e == nullptr ? std::string("none") : std::string(e->detector.view());
}

Primitive force_primitive(const Rig& rig, DofSet dofs, double force) {
  Primitive p;
  p.name.assign("press");
  for (std::size_t k : dofs) p.assign(k, rig.force_id, {force, 0.0, 0.0});
  return p;
}

// Healthy operation on the same rig must trigger nothing: the detectors' thresholds are
// meaningful only if they stay quiet here.
TEST(Scenario, HealthyOperationTriggersNothing) {
  RigConfig c(6);
  c.plant.wall_position[0] = 0.001;
  c.plant.surface_position = testing::PlantConfig::filled(0.2);
  c.plant.feature_target = {0, 0, 0, 0.1, -0.1, 0.05};
  auto rig = std::make_unique<Rig>(c);
  ASSERT_TRUE(rig->start_at_rest());
  Primitive p = force_primitive(*rig, DofSet{0}, 10.0);
  p.assign(1, rig->distance_id, {0.1, 0.0, 0.0});
  p.assign(2, rig->follower_id, {-0.2, 0.0, 0.0});
  for (std::size_t k : DofSet{3, 4, 5}) p.assign(k, rig->servo_id);
  rig->supervisor.push_primitive(p);
  rig->loop.run(4000);
  EXPECT_EQ(rig->loop.count(EventKind::Detection), 0u) << first_detector(*rig);
  EXPECT_NEAR(rig->plant.contact_force(0), 10.0, 0.5);
  EXPECT_NEAR(rig->plant.position(1), 0.1, 1e-3);
  EXPECT_NEAR(rig->plant.position(2), -0.2, 1e-3);
  EXPECT_NEAR(rig->plant.position(4), -0.1, 1e-3);
  expect_clean(*rig);
}

// Force control with too high a gain against a stiff contact oscillates. Started in
// contact at the force set-point (no impact), the loop alone goes unstable from sensor
// noise; with the supervisor the frequency or the switching-rate detector catches the
// oscillation and, as in the paper, all six DOFs switch to the velocity OTG.
RigConfig unstable_force_rig() {
  RigConfig c(6);
  c.supervisor.scope = TakeoverScope::All;
  c.plant.wall_position[0] = 0.001;
  c.plant.feature_target = {0, 0, 0, 0.02, -0.02, 0.01};
  // ω = sqrt(gain·k_wall) = sqrt(30·2e4) = 775 rad/s: ω·dt = 0.77 with a cycle of delay and
  // the jerk limit makes the loop unstable in the small; it grows from the sensor noise.
  c.force.gain[0] = 30.0;
  c.force.damping[0] = 5.0;
  return c;
}

// In equilibrium at 10 N: the mass 0.5 mm into the wall at 1 mm (10 N / 2e4 N/m), the
// command 10 N / kp further in (kp = m·ω² of the inner loop).
constexpr double kInContact = 0.0015;
double command_in_contact(const testing::PlantConfig& pc) {
  return kInContact + 10.0 / (pc.mass[0] * pc.omega * pc.omega);
}

TEST(Scenario, TooHighForceGainIsUnstableWithoutSupervision) {
  const RigConfig c = unstable_force_rig();
  testing::Plant plant(c.plant);
  testing::ViewFixture f(1);
  f.limits[0] = c.supervisor.limits[0];
  ForceControl force(c.force);
  force.configure(f.submodule_setup());
  force.set_setpoint(0, {10.0, 0.0, 0.0});
  std::array<otg::State, kMaxDofs> cmd{};
  cmd[0].p = kInContact;
  plant.reset({cmd.data(), 1});
  cmd[0].p = command_in_contact(c.plant);
  double f_min = 1e9, f_max = -1e9;
  for (int i = 0; i < 3000; ++i) {
    plant.read(f.signals);
    force.update(f.context(), DofSet{0}, {cmd.data(), 1});
    plant.step({cmd.data(), 1});
    f.advance();
    if (i >= 2000) {
      f_min = std::min(f_min, plant.contact_force(0));
      f_max = std::max(f_max, plant.contact_force(0));
    }
  }
  // A stable loop would hold 10 N within the noise; this one swings by tens of newtons.
  EXPECT_GT(f_max - f_min, 20.0);
}

// Both the switching-rate detector (sign changes of the commanded velocity) and the
// frequency detector (contact force above 10 Hz) catch it within about 0.1 s, whichever
// first; without the frequency detector the switching rate alone does.
TEST(Scenario, TooHighForceGainOscillatesAndIsStopped) {
  for (const bool frequency : {true, false}) {
    RigConfig c = unstable_force_rig();
    c.frequency_detector = frequency;
    auto rig = std::make_unique<Rig>(c);
    std::array<otg::State, kMaxDofs> plant{};
    plant[0].p = kInContact;
    std::array<otg::State, kMaxDofs> start = plant;
    start[0].p = command_in_contact(c.plant);
    ASSERT_TRUE(rig->loop.start({start.data(), 6}, {plant.data(), 6}));
    Primitive p = force_primitive(*rig, DofSet{0}, 10.0);
    for (std::size_t k : DofSet{1, 2, 3, 4, 5}) p.assign(k, rig->servo_id);
    rig->supervisor.push_primitive(p);
    int cycles = 0;
    while (rig->supervisor.taken_over().empty() && cycles < 5000) {
      rig->loop.cycle();
      ++cycles;
    }
    ASSERT_FALSE(rig->supervisor.taken_over().empty()) << "not detected; frequency " << frequency;
    EXPECT_GT(cycles, 50);  // an oscillation builds up from noise; no impact at the start
    const std::string detector = first_detector(*rig);
    if (frequency) {
      EXPECT_TRUE(detector == "frequency" || detector == "switching_rate") << detector;
    } else {
      EXPECT_EQ(detector, "switching_rate");
    }
    expect_same_cycle_takeover(*rig, detector, 0);
    EXPECT_EQ(rig->supervisor.last_takeover(), DofSet::first(6));  // scope All
    EXPECT_GT(rig->run_until_rest(DofSet::first(6), 3000), 0);
    for (std::size_t k = 0; k < 6; ++k) {
      EXPECT_EQ(rig->supervisor.active_submodule_name(k), "velocity_otg");
    }
    expect_clean(*rig);
  }
}

// A distance sensor freezes (samples keep coming with one value): "stuck". The DOF stops,
// then goes to the safe pose (escalation); the other DOFs keep their distance control.
TEST(Scenario, FreezingSensorEscalatesToTheSafePose) {
  RigConfig c(3);
  c.supervisor.backup = Backup::VelocityThenPosition;
  c.supervisor.safe_position = {0.0, -0.05, 0.0};
  c.plant.surface_position = testing::PlantConfig::filled(0.25);
  auto rig = std::make_unique<Rig>(c);
  ASSERT_TRUE(rig->start_at_rest());
  Primitive p;
  for (std::size_t k = 0; k < 3; ++k) p.assign(k, rig->distance_id, {0.15, 0.0, 0.0});
  rig->supervisor.push_primitive(p);
  rig->loop.run(60);  // moving towards the surface (0.1 m to go)
  rig->plant.inject(Channel::Distance, 1, SensorFault::Freeze);
  rig->loop.run(40);
  const Event* e = rig->loop.find(EventKind::Detection, "distance_sensor");
  ASSERT_NE(e, nullptr);
  EXPECT_STREQ(e->reason, "stuck");
  expect_same_cycle_takeover(*rig, "distance_sensor", 1);
  EXPECT_EQ(rig->supervisor.taken_over(), (DofSet{1}));
  rig->loop.run(3000);
  EXPECT_NE(rig->loop.find(EventKind::Escalation), nullptr);
  EXPECT_EQ(rig->supervisor.active_submodule_name(1), "position_otg");
  EXPECT_NEAR(rig->supervisor.command()[1].p, -0.05, 1e-8);
  EXPECT_TRUE(rig->loop.at_rest(DofSet{1}));
  EXPECT_EQ(rig->supervisor.active_submodule_name(0), "distance_control");
  EXPECT_NEAR(rig->plant.position(0), 0.1, 1e-3);
  expect_clean(*rig);
}

// A force sensor returns NaN in contact: the malfunction detector takes over in that cycle.
// Without the sensor detectors (malfunction, range) the force controller reports the DOF
// failed and the supervisor's guard takes over in the same cycle: the NaN never reaches
// the command either way.
TEST(Scenario, NaNSensorNeverReachesTheCommand) {
  for (const bool with_detector : {true, false}) {
    RigConfig c(1);
    c.plant.wall_position[0] = 0.001;
    c.malfunction_detectors = with_detector;
    c.range_detector = with_detector;
    auto rig = std::make_unique<Rig>(c);
    ASSERT_TRUE(rig->start_at_rest());
    rig->supervisor.push_primitive(force_primitive(*rig, DofSet{0}, 10.0));
    rig->loop.run(2500);
    ASSERT_GT(rig->plant.contact_force(0), 5.0);
    rig->plant.inject(Channel::Force, 0, SensorFault::NaN);
    EXPECT_EQ(rig->loop.cycle(), Status::TookOver) << with_detector;
    if (with_detector) {
      expect_same_cycle_takeover(*rig, "force_sensor", 0);
      EXPECT_STREQ(rig->loop.find(EventKind::Detection, "force_sensor")->reason, "nan");
    } else {
      const Event* g = rig->loop.find(EventKind::Guard);
      ASSERT_NE(g, nullptr);
      EXPECT_EQ(g->from.view(), "force_control");
    }
    EXPECT_GT(rig->run_until_rest(DofSet{0}, 2000), 0);
    expect_clean(*rig);
  }
}

// A visual servo chases a feature outside the workspace. The predictive workspace detector
// fires when the stop from the current command would just reach the bound: the DOF stops
// inside it.
TEST(Scenario, DriftTowardsTheWorkspaceBoundStopsInside) {
  RigConfig c(2);
  c.plant.feature_target = {0.6, -0.1};  // DOF 0's target lies beyond hi = 0.3
  auto rig = std::make_unique<Rig>(c);
  ASSERT_TRUE(rig->start_at_rest());
  Primitive p;
  p.assign(0, rig->servo_id);
  p.assign(1, rig->servo_id);
  rig->supervisor.push_primitive(p);
  double p_max = -1.0;
  for (int i = 0; i < 4000; ++i) {
    rig->loop.cycle();
    p_max = std::max(p_max, rig->supervisor.command()[0].p);
  }
  expect_same_cycle_takeover(*rig, "workspace", 0);
  EXPECT_LE(p_max, 0.3 + 1e-9);
  EXPECT_GT(p_max, 0.29);
  EXPECT_TRUE(rig->loop.at_rest(DofSet{0}));
  EXPECT_EQ(rig->supervisor.active_submodule_name(1), "visual_servo");
  EXPECT_NEAR(rig->plant.position(1), -0.1, 1e-3);
  expect_clean(*rig);
}

// A weak actuator saturates on a fast move. The saturation detector fires after 20 cycles;
// the takeover callback limits the stop's deceleration to what the actuator can give
// (a_max = 0.8·u_max/m, the role of eqn (11) in the paper) so that the plant can follow.
TEST(Scenario, SaturatingActuatorStopsWithTheAccelerationItCanGive) {
  RigConfig c(1);
  c.plant.u_max[0] = 2.0;
  c.saturation.effort_max[0] = 2.0;
  const double mass = c.plant.mass[0];
  int calls = 0;
  c.supervisor.takeover_limits = [&calls, mass](const TakeoverRequest& r,
                                                std::span<MotionLimits> limits) {
    ++calls;
    for (std::size_t k : r.dofs) limits[k].a_max = 0.8 * 2.0 / mass;
  };
  auto rig = std::make_unique<Rig>(c);
  ASSERT_TRUE(rig->start_at_rest());
  Primitive p;
  p.assign(0, rig->follower_id, {0.25, 0.0, 0.0});
  rig->supervisor.push_primitive(p);
  rig->loop.run(300);
  expect_same_cycle_takeover(*rig, "saturation", 0);
  EXPECT_EQ(calls, 1);
  EXPECT_DOUBLE_EQ(rig->supervisor.velocity_otg().limits(0).a_max, 1.6);
  EXPECT_GT(rig->run_until_rest(DofSet{0}, 3000), 0);
  rig->loop.run(1000);
  EXPECT_NEAR(rig->plant.velocity(0), 0.0, 1e-3);
  EXPECT_LT(std::abs(rig->plant.effort(0)), 2.0);
  expect_clean(*rig);
}

}  // namespace
}  // namespace steady::control
