// No heap allocation in the cycle: this test program links tests/support/allocation_counter,
// whose global operator new/delete count calls while an AllocationCounter lives around
// Supervisor::update (and the other real-time calls: push_primitive, reset). A full system
// runs through steady state, task switches, every kind of takeover, escalation, release, the
// guard, the takeover-limits callback and a full event ring; the count must stay zero.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <memory>

#include "allocation_counter.hpp"
#include "rig.hpp"

namespace steady::control {
namespace {

using test_support::AllocationCounter;
using testing::Rig;
using testing::RigConfig;
using testing::SensorFault;

TEST(Allocation, CountingWorks) {
  long n = 0;
  {
    AllocationCounter c;
    auto p = std::make_unique<int>(3);
    EXPECT_EQ(*p, 3);
    n = c.count();
  }
  EXPECT_EQ(n, 1);
}

TEST(Allocation, NoneInTheCycle) {
  RigConfig c(6);
  c.supervisor.backup = Backup::VelocityThenPosition;
  c.supervisor.latch = false;  // releases, so that DOFs switch back and forth
  c.supervisor.takeover_limits = [](const TakeoverRequest& r, std::span<MotionLimits> l) {
    for (std::size_t k : r.dofs) l[k].a_max *= 0.5;
  };
  c.plant.wall_position[0] = 0.001;
  c.plant.feature_target = {0, 0, 0, 0.1, 0.6, 0.05};  // DOF 4 drifts out of the workspace
  auto rig = std::make_unique<Rig>(c);
  ASSERT_TRUE(rig->start_at_rest());
  Supervisor& s = rig->supervisor;
  testing::Plant& plant = rig->plant;
  Signals& signals = rig->loop.signals();

  Primitive task;
  task.assign(0, rig->force_id, {10.0, 0.0, 0.0});
  task.assign(1, rig->distance_id, {0.1, 0.0, 0.0});
  task.assign(2, rig->follower_id, {-0.2, 0.0, 0.0});
  for (std::size_t k : DofSet{3, 4, 5}) task.assign(k, rig->servo_id);
  task.stop.predicate = [](const CycleView& v) { return v.time > 1.5; };
  Primitive second = task;
  second.assign(2, rig->follower_id, {0.1, 0.0, 0.0});
  second.stop.max_duration = 0.5;
  Primitive flip;
  flip.assign(2, rig->follower_id, {0.0, 0.0, 0.0});
  flip.stop.max_duration = 0.0;
  Primitive flop = flip;
  flop.assign(2, rig->distance_id, {0.1, 0.0, 0.0});

  long allocations = 0;  // over every counted section
  int took_over = 0;
  for (int i = 0; i < 6000; ++i) {
    if (i == 1000) plant.inject(Channel::Distance, 1, SensorFault::Freeze);
    if (i == 1500) plant.clear_faults();
    if (i == 2000) plant.inject(Channel::Force, 0, SensorFault::NaN);
    if (i == 2100) plant.clear_faults();
    if (i == 3000) plant.set_external_force(5, 500.0);  // saturation
    if (i == 3300) plant.set_external_force(5, 0.0);
    plant.read(signals);
    {
      AllocationCounter counting;
      if (i == 0) s.push_primitive(task);
      if (i == 10) s.push_primitive(second);
      if (i == 4000) s.reset();
      // Task switches every cycle: three events a cycle fill the ring, which then drops.
      if (i >= 4500 && s.primitive_running() == false) s.push_primitive(i % 2 ? flip : flop);
      if (s.update(signals, c.supervisor.cycle_time) == Status::TookOver) ++took_over;
      allocations += counting.count();
    }
    plant.step(s.command());
  }
  EXPECT_EQ(allocations, 0) << "heap allocations inside the real-time calls";
  EXPECT_GE(took_over, 3);
  EXPECT_EQ(s.events().size(), EventQueue::capacity());
  EXPECT_GT(s.events().dropped(), 0u);
}

// The backups with the workspace (issue 18 part 4): a time-synchronized stop whose stretched
// motion would leave p_max runs the generator's position-limits search inside update (DOF 0:
// v 0.5, a 5; DOF 1: v 1, a 0.5), for the velocity backup (from activate) and the position
// backup (a takeover in the first cycle, the safe pose 0 behind DOF 0); no allocation.
TEST(Allocation, NoneWithTheWorkspace) {
  for (const Backup backup : {Backup::Velocity, Backup::Position}) {
    auto s = std::make_unique<Supervisor>();
    PredicateDetector now([](const CycleView&, std::size_t k) {
      return PredicateResult{.fired = k == 0, .value = 1.0, .threshold = 0.0};
    });
    if (backup == Backup::Position) s->add_detector(now);
    SupervisorConfig c;
    c.dofs = 2;
    c.backup = backup;
    c.scope = TakeoverScope::All;
    c.velocity_synchronization = otg::Synchronization::Time;
    c.position_synchronization = otg::Synchronization::Time;
    c.limits[0] = {0.5, 5.0, 200.0};
    c.limits[0].p_max = 0.05;
    c.limits[1] = {1.0, 0.5, 200.0};
    s->configure(c);
    Signals signals;
    signals.dofs = 2;
    const std::array<otg::State, 2> start{otg::State{0.0, 0.5, 0.0}, otg::State{0.0, 1.0, 0.0}};
    ASSERT_TRUE(s->activate(start, signals));
    long allocations = 0;
    double highest = 0.0;
    for (int i = 0; i < 3000; ++i) {
      {
        AllocationCounter counting;
        ASSERT_NE(s->update(signals, c.cycle_time), Status::ErrorNotActive);
        allocations += counting.count();
      }
      highest = std::max(highest, s->command()[0].p);
      Event e;
      while (s->events().pop(e)) EXPECT_NE(e.kind, EventKind::SubmoduleError);
    }
    EXPECT_EQ(allocations, 0) << (backup == Backup::Position ? "position" : "velocity");
    EXPECT_LE(highest, 0.05);
    EXPECT_NEAR(highest, 0.03125, 1e-6);  // DOF 0's own stop, not the stretched one
    EXPECT_NEAR(s->command()[0].v, 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace steady::control
