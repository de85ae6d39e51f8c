// The supervisor: configuration, lifecycle, primitives, same-cycle takeover, options
// (scope, latch, escalation, takeover limits), the guard, events.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "harness.hpp"
#include "steady/control/controllers/force_control.hpp"
#include "steady/control/controllers/otg_submodule.hpp"
#include "steady/control/detectors/combinators.hpp"
#include "steady/control/supervisor.hpp"
#include "steady/control/tracking.hpp"
#include "steady/otg/generator.hpp"
#include "view.hpp"

namespace steady::control {
namespace {

using testing::Loop;
using testing::Plant;
using testing::PlantConfig;

// A user submodule: each DOF cruises towards its set-point velocity.
class Cruise final : public Submodule {
 public:
  Cruise() : Submodule("cruise") {}

 private:
  SubmoduleStatus on_update(const SubmoduleContext& c, DofSet owned,
                            std::span<otg::State> command) noexcept override {
    for (std::size_t k : owned) {
      command[k] = step_toward_velocity(command[k], setpoint(k).velocity, limits(k), c.dt);
    }
    return SubmoduleStatus::Working;
  }
};

// A submodule that misbehaves on request: NaN or an acceleration jump.
class Faulty final : public Submodule {
 public:
  Faulty() : Submodule("faulty") {}
  bool nan{false};
  bool jump{false};

 private:
  SubmoduleStatus on_update(const SubmoduleContext& c, DofSet owned,
                            std::span<otg::State> command) noexcept override {
    for (std::size_t k : owned) {
      command[k] = step_toward_velocity(command[k], 0.3, limits(k), c.dt);
      if (nan) command[k].v = std::nan("");
      if (jump) command[k].a += 5.0;
    }
    return SubmoduleStatus::Working;
  }
};

// A detector the test fires by hand.
class Manual final : public Detector {
 public:
  explicit Manual(std::string_view name = "manual") : Detector(name) {}
  DofSet on{};

 private:
  void on_evaluate(const CycleView&, DetectorOutput& out) noexcept override {
    for (std::size_t k : on& dofs()) out.fire(k, 2.0, 1.0);
  }
};

// A submodule that records its lifecycle calls (cycle, kind, DOFs) and checks, from its own
// bookkeeping, that it is only deactivated for DOFs it owns and only updated for those.
class Recorder final : public Submodule {
 public:
  explicit Recorder(std::string_view name) : Submodule(name) {}
  struct Call {
    char kind;  // 'a' activate, 'd' deactivate
    std::uint64_t cycle;
    DofSet dofs;
  };
  std::vector<Call> calls;
  std::vector<std::string> errors;
  DofSet owned{};
  std::uint64_t cycle{0};  // set by the test before each update
  bool jump{false};

 private:
  void on_activate(DofSet dofs, std::span<const otg::State>, const Signals&) noexcept override {
    calls.push_back({'a', cycle, dofs});
    owned |= dofs;
  }
  void on_deactivate(DofSet dofs) noexcept override {
    calls.push_back({'d', cycle, dofs});
    if ((dofs & owned) != dofs) errors.push_back("deactivated for DOFs it does not own");
    if (dofs.empty()) errors.push_back("deactivated for no DOF");
    owned -= dofs;
  }
  SubmoduleStatus on_update(const SubmoduleContext& c, DofSet dofs,
                            std::span<otg::State> command) noexcept override {
    if (dofs != owned) errors.push_back("updated for DOFs other than those it owns");
    for (std::size_t k : dofs) {
      command[k] = step_toward_velocity(command[k], setpoint(k).velocity, limits(k), c.dt);
      if (jump) command[k].p += 0.01;
    }
    return SubmoduleStatus::Working;
  }
};

SupervisorConfig base_config(std::size_t dofs) {
  SupervisorConfig c;
  c.dofs = dofs;
  c.cycle_time = 0.001;
  c.limits.fill({1.0, 10.0, 200.0});
  return c;
}

// Everything a test needs, on the heap (the supervisor holds its event ring inline).
struct System {
  std::unique_ptr<Supervisor> supervisor = std::make_unique<Supervisor>();
  Cruise cruise;
  Faulty faulty;
  Manual manual;
  Manual second{"second"};
  SubmoduleId cruise_id{};
  SubmoduleId faulty_id{};
  std::unique_ptr<Plant> plant;
  std::unique_ptr<Loop> loop;

  explicit System(SupervisorConfig config, bool second_detector = false,
                  DetectorOptions second_options = {}) {
    cruise_id = supervisor->add_submodule(cruise);
    faulty_id = supervisor->add_submodule(faulty);
    supervisor->add_detector(manual);
    if (second_detector) supervisor->add_detector(second, second_options);
    supervisor->configure(config);
    PlantConfig pc;
    pc.dofs = config.dofs;
    plant = std::make_unique<Plant>(pc);
    loop = std::make_unique<Loop>(*supervisor, *plant);
    std::array<otg::State, kMaxDofs> start{};
    EXPECT_TRUE(loop->start({start.data(), config.dofs}));
  }
  Supervisor& s() { return *supervisor; }

  // All DOFs cruise at v.
  void cruise_all(double v, double duration = std::numeric_limits<double>::infinity()) {
    Primitive p;
    p.name.assign("cruise_all");
    for (std::size_t k = 0; k < s().dofs(); ++k) p.assign(k, cruise_id, {0.0, v, 0.0});
    p.stop.max_duration = duration;
    EXPECT_TRUE(s().push_primitive(p));
  }
};

TEST(Supervisor, ConfigureNamesTheBadDofAndValue) {
  Supervisor s;
  SupervisorConfig c = base_config(3);
  c.limits[1].j_max = 0.0;
  try {
    s.configure(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "supervisor: j_max (supported range [1e-12, 1e12]) of DOF 1 is 0");
  }
  c = base_config(3);
  c.stop_velocity[2] = 5.0;
  EXPECT_THROW(s.configure(c), std::invalid_argument);
  // The lower and position bounds too (issue 14 item 8), by name, DOF and value.
  const auto message = [&s](const SupervisorConfig& config) {
    try {
      s.configure(config);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  c = base_config(3);
  c.limits[2].v_min = 0.5;
  EXPECT_EQ(message(c), "supervisor: v_min (supported range [-1e12, -1e-12]) of DOF 2 is 0.5");
  c = base_config(3);
  c.limits[1].a_min = -2e12;
  EXPECT_EQ(message(c),
            "supervisor: a_min (supported range [-1e12, -1e-12]) of DOF 1 is -2000000000000");
  c = base_config(3);
  c.limits[0].p_min = 0.25;
  c.limits[0].p_max = 0.125;
  EXPECT_EQ(message(c), "supervisor: p_max (below p_min) of DOF 0 is 0.125");
  c = base_config(3);
  c.limits[1].p_min = 0.125;  // the safe pose 0 outside
  EXPECT_EQ(message(c), "supervisor: safe_position (outside [p_min, p_max]) of DOF 1 is 0");
  c = base_config(3);
  c.limits[1].v_min = -0.25;
  c.stop_velocity[1] = -0.5;
  EXPECT_EQ(message(c), "supervisor: stop_velocity (outside [v_min, v_max]) of DOF 1 is -0.5");
  c.stop_velocity[1] = -0.25;
  EXPECT_EQ(message(c), "no error");
  c = base_config(3);
  c.backup = Backup::Default;
  EXPECT_THROW(s.configure(c), std::invalid_argument);
  c = base_config(0);
  EXPECT_THROW(s.configure(c), std::invalid_argument);
}

TEST(Supervisor, ConfigurePropagatesSubmoduleErrors) {
  Supervisor s;
  ForceControl::Config fc;
  fc.gain[0] = -1.0;
  ForceControl force(fc);
  s.add_submodule(force);
  EXPECT_THROW(s.configure(base_config(1)), std::invalid_argument);
}

TEST(Supervisor, RegistrationLimits) {
  auto s = std::make_unique<Supervisor>();
  std::array<std::unique_ptr<Cruise>, kMaxSubmodules> subs;
  for (std::size_t i = 0; i + 2 < kMaxSubmodules; ++i) {
    subs[i] = std::make_unique<Cruise>();
    s->add_submodule(*subs[i]);
  }
  Cruise extra;
  EXPECT_THROW(s->add_submodule(extra), std::invalid_argument);
  EXPECT_THROW(s->add_submodule(*subs[0]), std::invalid_argument);
  s->configure(base_config(1));
  Manual late;
  EXPECT_THROW(s->add_detector(late), std::invalid_argument);
}

TEST(Supervisor, LifecycleErrors) {
  auto s = std::make_unique<Supervisor>();
  Signals sig;
  sig.dofs = 2;
  EXPECT_EQ(s->update(sig, 0.001), Status::ErrorNotActive);
  std::array<otg::State, 2> start{};
  EXPECT_FALSE(s->activate(start, sig));  // not configured
  s->configure(base_config(2));
  EXPECT_FALSE(s->activate({start.data(), 1}, sig));  // wrong size
  ASSERT_TRUE(s->activate(start, sig));
  EXPECT_EQ(s->update(sig, 0.0), Status::ErrorCycleTime);
  EXPECT_EQ(s->update(sig, std::nan("")), Status::ErrorCycleTime);
  sig.dofs = 3;
  EXPECT_EQ(s->update(sig, 0.001), Status::ErrorSignals);
  sig.dofs = 2;
  EXPECT_EQ(s->update(sig, 0.001), Status::Ok);
  EXPECT_EQ(s->cycle(), 1u);
  EXPECT_STREQ(to_string(Status::TookOver), "took_over");
}

TEST(Supervisor, ActivationHoldsEveryDofOnTheVelocityOtg) {
  System sys(base_config(3));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(sys.s().sigma(k), kVelocityOtg);
    EXPECT_EQ(sys.s().active_submodule_name(k), "velocity_otg");
  }
  EXPECT_EQ(sys.s().submodule(kPositionOtg).name(), "position_otg");
  sys.loop->run(10);
  EXPECT_TRUE(sys.loop->at_rest(DofSet::first(3)));
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, PrimitivesSwitchAndStop) {
  System sys(base_config(2));
  sys.cruise_all(0.2, 0.5);
  Primitive second;
  second.name.assign("back");
  second.assign(0, sys.cruise_id, {0.0, -0.1, 0.0});
  second.stop.predicate = [](const CycleView& v) { return v.command[0].v < -0.099; };
  ASSERT_TRUE(sys.s().push_primitive(second));
  sys.loop->cycle();
  EXPECT_TRUE(sys.s().primitive_running());
  EXPECT_EQ(sys.s().active_submodule_name(0), "cruise");
  EXPECT_EQ(sys.s().last_switched(), (DofSet{0, 1}));
  const Event* sw = sys.loop->find(EventKind::Switch);
  ASSERT_NE(sw, nullptr);
  EXPECT_EQ(sw->from.view(), "velocity_otg");
  EXPECT_EQ(sw->to.view(), "cruise");
  EXPECT_EQ(sw->cycle, 0u);
  sys.loop->run(498);
  EXPECT_EQ(sys.loop->count(EventKind::PrimitiveDone), 0u);
  sys.loop->run(2);  // 0.5 s after the start: the first stops, the second starts
  ASSERT_EQ(sys.loop->count(EventKind::PrimitiveDone), 1u);
  EXPECT_EQ(sys.loop->count(EventKind::PrimitiveStarted), 2u);
  // One cycle of the second primitive changes v by at most a_max... here j·dt² = 2e-4.
  EXPECT_NEAR(sys.s().command()[0].v, 0.2, 2e-4);
  sys.loop->run(1000);
  EXPECT_EQ(sys.loop->count(EventKind::PrimitiveDone), 2u);  // the predicate held
  EXPECT_FALSE(sys.s().primitive_running());
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, PrimitiveNamingAnUnknownSubmoduleIsRejected) {
  System sys(base_config(1));
  Primitive p;
  p.assign(0, 7);
  ASSERT_TRUE(sys.s().push_primitive(p));
  sys.loop->cycle();
  EXPECT_EQ(sys.loop->count(EventKind::PrimitiveRejected), 1u);
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);
}

// The central property: the cycle in which a detector fires is the cycle whose command
// comes from the backup, started from the last command.
TEST(Supervisor, TakeoverInTheSameCycleFromTheLastCommand) {
  System sys(base_config(2));
  sys.cruise_all(0.5);
  sys.loop->run(300);
  ASSERT_EQ(sys.s().sigma(0), sys.cruise_id);
  const otg::State last = sys.s().command()[0];
  // What the velocity OTG makes of that state in one cycle, computed independently.
  testing::ViewFixture f(2);
  f.limits = base_config(2).limits;
  VelocityOtg reference;
  reference.configure(f.submodule_setup());
  std::array<otg::State, kMaxDofs> expected{};
  expected[0] = last;
  reference.update(f.context(), DofSet{0}, {expected.data(), 2});

  sys.manual.on = DofSet{0};
  EXPECT_EQ(sys.loop->cycle(), Status::TookOver);
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);
  EXPECT_EQ(sys.s().sigma(1), sys.cruise_id);  // scope: affected DOFs only
  EXPECT_EQ(sys.s().last_takeover(), (DofSet{0}));
  EXPECT_DOUBLE_EQ(sys.s().command()[0].p, expected[0].p);
  EXPECT_DOUBLE_EQ(sys.s().command()[0].v, expected[0].v);
  EXPECT_DOUBLE_EQ(sys.s().command()[0].a, expected[0].a);
  const Event* detection = sys.loop->find(EventKind::Detection, "manual");
  const Event* takeover = sys.loop->find(EventKind::Takeover, "manual");
  ASSERT_NE(detection, nullptr);
  ASSERT_NE(takeover, nullptr);
  EXPECT_EQ(detection->cycle, takeover->cycle);
  EXPECT_EQ(takeover->cycle, sys.s().cycle() - 1);
  EXPECT_EQ(takeover->from.view(), "cruise");
  EXPECT_EQ(takeover->to.view(), "velocity_otg");
  EXPECT_EQ(takeover->value, 2.0);
  EXPECT_EQ(takeover->threshold, 1.0);
  sys.loop->run(1000);
  EXPECT_TRUE(sys.loop->at_rest(DofSet{0}));
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, ScopeAllTakesEveryDof) {
  SupervisorConfig c = base_config(3);
  c.scope = TakeoverScope::All;
  System sys(c);
  sys.cruise_all(0.4);
  sys.loop->run(200);
  sys.manual.on = DofSet{1};
  EXPECT_EQ(sys.loop->cycle(), Status::TookOver);
  EXPECT_EQ(sys.s().last_takeover(), DofSet::first(3));
  for (std::size_t k = 0; k < 3; ++k) EXPECT_EQ(sys.s().active_submodule_name(k), "velocity_otg");
  sys.loop->run(1000);
  EXPECT_TRUE(sys.loop->at_rest(DofSet::first(3)));
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, LatchHoldsUntilReset) {
  System sys(base_config(1));
  sys.cruise_all(0.4, 0.5);
  sys.loop->run(100);
  sys.manual.on = DofSet{0};
  sys.loop->cycle();
  sys.manual.on = {};
  sys.loop->run(1000);
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);  // still latched
  EXPECT_EQ(sys.s().taken_over(), (DofSet{0}));
  sys.cruise_all(0.1);  // a new primitive does not move a latched DOF
  sys.loop->run(10);
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);
  sys.s().reset();
  sys.loop->cycle();
  EXPECT_EQ(sys.s().active_submodule_name(0), "cruise");
  EXPECT_EQ(sys.loop->count(EventKind::Release), 1u);
  EXPECT_EQ(sys.loop->count(EventKind::Reset), 1u);
  sys.loop->run(1000);
  EXPECT_NEAR(sys.s().command()[0].v, 0.1, 1e-6);
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, WithoutLatchDofsReturnOnceQuietAndStopped) {
  SupervisorConfig c = base_config(1);
  c.latch = false;
  System sys(c);
  sys.cruise_all(0.4);
  sys.loop->run(100);
  sys.manual.on = DofSet{0};
  sys.loop->run(5);
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);
  sys.manual.on = {};
  sys.loop->run(1000);
  EXPECT_EQ(sys.s().active_submodule_name(0), "cruise");
  EXPECT_EQ(sys.loop->count(EventKind::Release), 1u);
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, EscalationStopsThenGoesToTheSafePose) {
  SupervisorConfig c = base_config(2);
  c.backup = Backup::VelocityThenPosition;
  c.safe_position = {0.05, -0.05};
  System sys(c);
  sys.cruise_all(0.5);
  sys.loop->run(200);
  sys.manual.on = DofSet{0, 1};
  sys.loop->cycle();
  EXPECT_EQ(sys.s().sigma(0), kVelocityOtg);
  sys.loop->run(3000);
  EXPECT_EQ(sys.s().sigma(0), kPositionOtg);
  EXPECT_EQ(sys.s().sigma(1), kPositionOtg);
  const Event* e = sys.loop->find(EventKind::Escalation);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->from.view(), "velocity_otg");
  EXPECT_EQ(e->to.view(), "position_otg");
  EXPECT_EQ(e->detector.view(), "manual");
  EXPECT_NEAR(sys.s().command()[0].p, 0.05, 1e-8);
  EXPECT_NEAR(sys.s().command()[1].p, -0.05, 1e-8);
  EXPECT_TRUE(sys.loop->at_rest(DofSet{0, 1}));
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, PerDetectorBackupAndMonitoringOnly) {
  DetectorOptions to_position;
  to_position.backup = Backup::Position;
  {
    System sys(base_config(1), true, to_position);
    sys.cruise_all(0.3);
    sys.loop->run(50);
    sys.second.on = DofSet{0};
    sys.loop->cycle();
    EXPECT_EQ(sys.s().active_submodule_name(0), "position_otg");
  }
  DetectorOptions monitor;
  monitor.takes_over = false;
  {
    System sys(base_config(1), true, monitor);
    sys.loop->set_same_cycle_check(false);
    sys.cruise_all(0.3);
    sys.loop->run(50);
    sys.second.on = DofSet{0};
    EXPECT_EQ(sys.loop->cycle(), Status::Ok);
    EXPECT_EQ(sys.s().active_submodule_name(0), "cruise");
    EXPECT_NE(sys.loop->find(EventKind::Detection, "second"), nullptr);
    EXPECT_EQ(sys.loop->count(EventKind::Takeover), 0u);
  }
}

TEST(Supervisor, TakeoverLimitsFromTheCallback) {
  SupervisorConfig c = base_config(2);
  int calls = 0;
  DofSet seen{};
  c.takeover_limits = [&calls, &seen](const TakeoverRequest& r, std::span<MotionLimits> l) {
    ++calls;
    seen = r.dofs;
    for (std::size_t k : r.dofs) l[k].a_max = 2.5;  // e.g. from forward dynamics
  };
  System sys(c);
  sys.cruise_all(0.8);
  sys.loop->run(300);
  sys.manual.on = DofSet{1};
  sys.loop->cycle();
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(seen, (DofSet{1}));
  EXPECT_EQ(sys.s().velocity_otg().limits(1).a_max, 2.5);
  EXPECT_EQ(sys.s().velocity_otg().limits(0).a_max, 10.0);
  sys.loop->run(1000);
  EXPECT_TRUE(sys.loop->at_rest(DofSet{1}));
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

TEST(Supervisor, InvalidCallbackLimitsAreRejected) {
  SupervisorConfig c = base_config(1);
  c.takeover_limits = [](const TakeoverRequest& r, std::span<MotionLimits> l) {
    for (std::size_t k : r.dofs) l[k].a_max = std::nan("");
  };
  System sys(c);
  sys.cruise_all(0.3);
  sys.loop->run(100);
  sys.manual.on = DofSet{0};
  sys.loop->cycle();
  EXPECT_EQ(sys.loop->count(EventKind::LimitsRejected), 1u);
  EXPECT_EQ(sys.s().velocity_otg().limits(0).a_max, 10.0);
  sys.loop->run(500);
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

// Issue 20.7: limits outside the generator's range [1e-12, 1e12] are refused at configure
// (1e-300 was accepted; every cycle then ended in a submodule error and no takeover).
TEST(Supervisor, ConfigureRefusesLimitsOutsideTheGeneratorRange) {
  struct Case {
    std::size_t dof;
    double MotionLimits::*field;
    double value;
    const char* message;
  };
  const Case cases[] = {
      {1, &MotionLimits::a_max, 1e-300,
       "supervisor: a_max (supported range [1e-12, 1e12]) of DOF 1 is 1e-300"},
      {0, &MotionLimits::j_max, 1e13,
       "j_max (supported range [1e-12, 1e12]) of DOF 0 is 10000000000000"},
      {2, &MotionLimits::v_max, 9e-13, "v_max (supported range [1e-12, 1e12]) of DOF 2 is 9e-13"},
  };
  for (const Case& c : cases) {
    Supervisor s;
    SupervisorConfig config = base_config(3);
    config.limits[c.dof].*c.field = c.value;
    try {
      s.configure(config);
      ADD_FAILURE() << "accepted " << c.value;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  // The ends of the range are accepted.
  Supervisor s;
  SupervisorConfig config = base_config(2);
  config.limits[0] = {1e-12, 1e-12, 1e-12};
  config.limits[1] = {1e12, 1e12, 1e12};
  EXPECT_NO_THROW(s.configure(config));
}

TEST(Supervisor, GuardCatchesNonFiniteAndJumpingCommands) {
  for (int mode = 0; mode < 2; ++mode) {
    System sys(base_config(1));
    Primitive p;
    p.assign(0, sys.faulty_id);
    sys.s().push_primitive(p);
    sys.loop->run(100);
    EXPECT_EQ(sys.s().active_submodule_name(0), "faulty");
    if (mode == 0) sys.faulty.nan = true;
    if (mode == 1) sys.faulty.jump = true;
    EXPECT_EQ(sys.loop->cycle(), Status::TookOver);
    EXPECT_EQ(sys.s().active_submodule_name(0), "velocity_otg");
    const Event* g = sys.loop->find(EventKind::Guard);
    ASSERT_NE(g, nullptr);
    EXPECT_EQ(g->from.view(), "faulty");
    sys.loop->run(1000);
    EXPECT_TRUE(sys.loop->at_rest(DofSet{0}));
    EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
  }
}

// ros2_control's lifecycle: a submodule hears of the DOFs that leave it. deactivate comes
// with exactly the DOFs that leave, in the cycle they leave, before the new owner's
// activate: on a primitive's switch, on a detector's takeover, on a guard takeover and on a
// re-activation of the supervisor; never for DOFs it does not own.
TEST(Supervisor, DeactivateTellsASubmoduleWhichDofsLeaveIt) {
  auto supervisor = std::make_unique<Supervisor>();
  Recorder a("a");
  Recorder b("b");
  Manual manual;
  const SubmoduleId a_id = supervisor->add_submodule(a);
  const SubmoduleId b_id = supervisor->add_submodule(b);
  supervisor->add_detector(manual);
  supervisor->configure(base_config(4));
  PlantConfig pc;
  pc.dofs = 4;
  Plant plant(pc);
  Loop loop(*supervisor, plant);
  std::array<otg::State, kMaxDofs> start{};
  ASSERT_TRUE(loop.start({start.data(), 4}));
  const auto cycle = [&] {
    a.cycle = b.cycle = supervisor->cycle();
    return loop.cycle();
  };
  const auto last = [](const Recorder& r) { return r.calls.back(); };

  // A primitive gives DOFs 0, 1, 3 to a and 2 to b: activations, no deactivation.
  Primitive p1;
  for (std::size_t k : {0u, 1u, 3u}) p1.assign(k, a_id, {0.0, 0.2, 0.0});
  p1.assign(2, b_id, {0.0, 0.2, 0.0});
  p1.stop.max_duration = 0.05;
  ASSERT_TRUE(supervisor->push_primitive(p1));
  cycle();
  ASSERT_EQ(a.calls.size(), 1u);
  EXPECT_EQ(a.calls[0].kind, 'a');
  EXPECT_EQ(a.calls[0].dofs, (DofSet{0, 1, 3}));
  ASSERT_EQ(b.calls.size(), 1u);
  EXPECT_EQ(b.calls[0].dofs, (DofSet{2}));
  for (int i = 0; i < 20; ++i) cycle();

  // The next primitive moves DOF 1 from a to b: a loses {1} before b gains it.
  Primitive p2 = p1;
  p2.assign(1, b_id, {0.0, 0.2, 0.0});
  p2.stop.max_duration = std::numeric_limits<double>::infinity();
  ASSERT_TRUE(supervisor->push_primitive(p2));
  for (int i = 0; i < 100 && supervisor->sigma(1) != b_id; ++i) cycle();
  ASSERT_EQ(supervisor->sigma(1), b_id);
  const std::uint64_t switched = supervisor->cycle() - 1;
  ASSERT_EQ(a.calls.size(), 2u);
  EXPECT_EQ(last(a).kind, 'd');
  EXPECT_EQ(last(a).dofs, (DofSet{1}));
  EXPECT_EQ(last(a).cycle, switched);
  EXPECT_EQ(last(b).kind, 'a');
  EXPECT_EQ(last(b).dofs, (DofSet{1}));
  EXPECT_EQ(last(b).cycle, switched);
  for (int i = 0; i < 20; ++i) cycle();

  // A detection on DOFs 0 (a) and 2 (b): each loses its own DOF in the takeover cycle.
  manual.on = DofSet{0, 2};
  EXPECT_EQ(cycle(), Status::TookOver);
  const std::uint64_t took = supervisor->cycle() - 1;
  EXPECT_EQ(last(a).kind, 'd');
  EXPECT_EQ(last(a).dofs, (DofSet{0}));
  EXPECT_EQ(last(a).cycle, took);
  EXPECT_EQ(last(b).kind, 'd');
  EXPECT_EQ(last(b).dofs, (DofSet{2}));
  EXPECT_EQ(last(b).cycle, took);
  manual.on = {};
  cycle();

  // b's command jumps 1 cm in p: the guard takes DOF 1, b hears of it in that cycle.
  b.jump = true;
  EXPECT_EQ(cycle(), Status::TookOver);
  EXPECT_EQ(supervisor->sigma(1), kVelocityOtg);
  EXPECT_EQ(last(b).kind, 'd');
  EXPECT_EQ(last(b).dofs, (DofSet{1}));
  EXPECT_EQ(last(b).cycle, supervisor->cycle() - 1);
  EXPECT_TRUE(b.owned.empty());
  const std::size_t b_calls = b.calls.size();

  // Re-activation: DOF 3, still on a, returns to the velocity OTG; b owns nothing.
  a.cycle = b.cycle = supervisor->cycle();
  ASSERT_TRUE(loop.start({start.data(), 4}));
  EXPECT_EQ(last(a).kind, 'd');
  EXPECT_EQ(last(a).dofs, (DofSet{3}));
  EXPECT_TRUE(a.owned.empty());
  EXPECT_EQ(b.calls.size(), b_calls);
  for (int i = 0; i < 10; ++i) cycle();
  EXPECT_EQ(a.calls.size(), 4u);  // activate, 3 deactivations (switch, takeover, activate)

  EXPECT_TRUE(a.errors.empty()) << a.errors.front();
  EXPECT_TRUE(b.errors.empty()) << b.errors.front();
}

// Issue 18 part 4: both backups get the workspace (MotionLimits p_min, p_max) and stop
// inside it. Seeded random systems: DOF 0 cruises fast towards p_max, the others slowly with
// small a_max, so that the synchronized backup (Time) stretches DOF 0's stop to theirs and,
// without the bound, carries it far beyond its own stopping distance. p_max is placed
// between that own stopping distance (which every stop needs) and where the stretched stop
// goes: the run without it crosses p_max, the run with it stays inside, at rest (velocity
// backup) or at the safe pose 0 (position backup), with no submodule error.
struct WorkspaceRun {
  double at_takeover{0.0};  ///< DOF 0's commanded p in the cycle before the takeover
  double own_stop{0.0};     ///< its own stopping distance from there
  double highest{-HUGE_VAL};
  std::vector<otg::State> end;
  std::size_t errors{0};
  std::vector<std::string> failures;
};

WorkspaceRun run_workspace_stop(const SupervisorConfig& config, const std::vector<double>& v,
                                int takeover_cycle, int cycles) {
  System sys(config);
  Primitive p;
  p.name.assign("cruise");
  for (std::size_t k = 0; k < config.dofs; ++k) p.assign(k, sys.cruise_id, {0.0, v[k], 0.0});
  EXPECT_TRUE(sys.s().push_primitive(p));
  WorkspaceRun run;
  for (int i = 0; i < cycles; ++i) {
    if (i == takeover_cycle) {
      const otg::State s = sys.s().command()[0];
      run.at_takeover = s.p;
      run.own_stop = stopping_distance(s.v, s.a, config.limits[0]);
      sys.manual.on = DofSet{0};
    }
    sys.loop->cycle();
    run.highest = std::max(run.highest, sys.s().command()[0].p);
  }
  for (std::size_t k = 0; k < config.dofs; ++k) run.end.push_back(sys.s().command()[k]);
  run.errors = sys.loop->count(EventKind::SubmoduleError);
  run.failures = sys.loop->failures();
  return run;
}

TEST(Supervisor, BothBackupsStopInsideTheWorkspace) {
  std::mt19937_64 rng(18004);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  int checked[2] = {0, 0};
  for (int trial = 0; trial < 24; ++trial) {
    const bool position = trial % 2 == 1;
    const std::size_t n = 2 + static_cast<std::size_t>(rng() % 3);
    SupervisorConfig c = base_config(n);
    c.scope = TakeoverScope::All;
    c.backup = position ? Backup::Position : Backup::Velocity;
    c.velocity_synchronization = otg::Synchronization::Time;
    c.position_synchronization = otg::Synchronization::Time;
    std::vector<double> v(n);
    c.limits[0] = {1.0, uniform(5.0, 20.0), uniform(100.0, 400.0)};
    v[0] = uniform(0.3, 0.9);
    for (std::size_t k = 1; k < n; ++k) {
      c.limits[k] = {1.0, uniform(0.4, 1.0), uniform(100.0, 400.0)};
      v[k] = uniform(0.2, 0.5) * (rng() % 2 == 0 ? 1.0 : -1.0);
    }
    const int takeover = 1500;
    const int cycles = 6000;
    const WorkspaceRun free_run = run_workspace_stop(c, v, takeover, cycles);
    ASSERT_TRUE(free_run.failures.empty()) << testing::joined(free_run.failures);
    const double own = free_run.at_takeover + free_run.own_stop;
    const double room = free_run.highest - own;
    if (room < 1e-3) continue;  // the stretched stop hardly goes further: nothing to show
    SupervisorConfig bounded = c;
    bounded.limits[0].p_max = own + uniform(0.25, 0.75) * room;
    const WorkspaceRun run = run_workspace_stop(bounded, v, takeover, cycles);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << (position ? " position" : " velocity")
                                      << " backup, p_max " << bounded.limits[0].p_max);
    EXPECT_TRUE(run.failures.empty()) << testing::joined(run.failures);
    EXPECT_DOUBLE_EQ(run.at_takeover, free_run.at_takeover);
    EXPECT_GT(free_run.highest, bounded.limits[0].p_max);  // without it: across
    EXPECT_LE(run.highest, bounded.limits[0].p_max);       // with it: inside
    EXPECT_EQ(run.errors, 0u);
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(run.end[k].v, 0.0, 1e-9) << "DOF " << k;
      EXPECT_NEAR(run.end[k].a, 0.0, 1e-9) << "DOF " << k;
      if (position) {
        EXPECT_NEAR(run.end[k].p, 0.0, 1e-9) << "DOF " << k;
      }
    }
    ++checked[position ? 1 : 0];
  }
  // Most draws leave room (the stretched stops go tens of centimetres further).
  EXPECT_GE(checked[0], 8);
  EXPECT_GE(checked[1], 8);
}

// Both backups from random states (seeded): 1-4 DOFs with random limits (half of them with
// asymmetric lower bounds), velocities and accelerations cruise for one cycle and are taken over in
// the next, time-synchronized. Each DOF's workspace lies around its own stop from the takeover
// state (the position extrema of its time-optimal stop, from the OTG's velocity interface) and the
// safe pose 0, with a random margin from 1e-6 to 0.2. No command ever leaves its workspace, the OTG
// never fails (a motion inside exists: the own stop, then a rest-to-rest move inside), and the
// stops end at rest, the position backup's at the safe pose.
TEST(Supervisor, FromRandomStatesNeitherBackupLeavesTheWorkspace) {
  std::mt19937_64 rng(18040);
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  otg::Generator<1> stop_generator{0.001};
  otg::InputParameters<1> stop;
  stop.interface[0] = otg::Interface::Velocity;
  otg::Trajectory<1> own;
  constexpr double dt = 0.001;
  for (int trial = 0; trial < 120; ++trial) {
    const bool position = trial % 2 == 1;
    const std::size_t n = 1 + static_cast<std::size_t>(rng() % 4);
    SupervisorConfig c = base_config(n);
    c.scope = TakeoverScope::All;
    c.backup = position ? Backup::Position : Backup::Velocity;
    c.velocity_synchronization = otg::Synchronization::Time;
    c.position_synchronization = otg::Synchronization::Time;
    std::array<otg::State, kMaxDofs> start{};
    Primitive cruise;
    for (std::size_t k = 0; k < n; ++k) {
      MotionLimits& l = c.limits[k];
      l = {uniform(0.2, 1.5), uniform(0.5, 20.0), uniform(20.0, 500.0)};
      if (rng() % 2 == 0) {  // asymmetric lower bounds
        l.v_min = -uniform(0.2, 1.5);
        l.a_min = -uniform(0.5, 20.0);
      }
      start[k] = {0.0, uniform(l.v_lower(), l.v_max), 0.5 * uniform(l.a_lower(), l.a_max)};
      // The cruise's one cycle (Cruise::on_update): the state the backup starts from.
      const otg::State at = step_toward_velocity(start[k], start[k].v, l, dt);
      stop.current_position[0] = at.p;
      stop.current_velocity[0] = at.v;
      stop.current_acceleration[0] = at.a;
      stop.max_velocity[0] = l.v_max;
      stop.min_velocity = std::array<double, 1>{l.v_lower()};
      stop.max_acceleration[0] = l.a_max;
      stop.min_acceleration = std::array<double, 1>{l.a_lower()};
      stop.max_jerk[0] = l.j_max;
      ASSERT_FALSE(otg::is_error(stop_generator.calculate(stop, own)));
      const otg::PositionExtrema e = own.profile(0).position_extrema();
      const double margin = std::pow(10.0, uniform(-6.0, std::log10(0.2)));
      l.p_min = std::min(e.p_min, 0.0) - margin;
      l.p_max = std::max(e.p_max, 0.0) + margin;
    }
    System sys(c);
    ASSERT_TRUE(sys.loop->start({start.data(), n}));
    for (std::size_t k = 0; k < n; ++k) cruise.assign(k, sys.cruise_id, {0.0, start[k].v, 0.0});
    ASSERT_TRUE(sys.s().push_primitive(cruise));
    sys.loop->cycle();
    ASSERT_EQ(sys.s().active_submodule_name(0), "cruise");
    sys.manual.on = DofSet{0};
    SCOPED_TRACE(::testing::Message() << "trial " << trial << (position ? " position" : " velocity")
                                      << " backup, " << n << " DOFs");
    int outside = 0;
    for (int i = 0; i < 30000; ++i) {
      sys.loop->cycle();
      for (std::size_t k = 0; k < n; ++k) {
        const double p = sys.s().command()[k].p;
        const MotionLimits& l = c.limits[k];
        const double tol = 1e-9 * std::max(1.0, std::abs(p));
        if (p > l.p_max + tol || p < l.p_min - tol) ++outside;
      }
      if (i > 10 && sys.s().submodule(sys.s().sigma(0)).finished().contains(0) &&
          sys.loop->at_rest(DofSet::first(n), 1e-12)) {
        break;
      }
    }
    ASSERT_EQ(sys.s().active_submodule_name(0), position ? "position_otg" : "velocity_otg");
    EXPECT_EQ(outside, 0);
    EXPECT_EQ(sys.loop->count(EventKind::SubmoduleError), 0u);
    EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
    for (std::size_t k = 0; k < n; ++k) {
      EXPECT_NEAR(sys.s().command()[k].v, 0.0, 1e-9) << "DOF " << k;
      if (position) {  // the generator's promised precision (kPromisedPrecision)
        EXPECT_NEAR(sys.s().command()[k].p, 0.0, 1e-8) << "DOF " << k;
      }
    }
  }
}

TEST(Supervisor, DetectionEventsOnRisingEdgeOnly) {
  System sys(base_config(2));
  sys.manual.on = DofSet{0};
  sys.loop->run(5);
  sys.manual.on = DofSet{0, 1};
  sys.loop->run(5);
  EXPECT_EQ(sys.loop->count(EventKind::Detection), 2u);
  EXPECT_EQ(sys.s().taken_over(), (DofSet{0, 1}));  // latched though already on a backup
  // Each latching is a takeover (issue 20.6), reported once: DOF 0 in the first cycle,
  // DOF 1 five cycles later.
  EXPECT_EQ(sys.loop->count(EventKind::Takeover), 2u);
}

// Issue 20.6: a detection in the very first update, while every DOF is still on the velocity
// OTG from activate, is a takeover: status TookOver and a Takeover event. The primitive
// pushed before it starts, but its DOFs stay latched on the backup until reset().
TEST(Supervisor, DetectionInTheFirstUpdateIsATakeover) {
  System sys(base_config(2));
  sys.cruise_all(0.3);
  sys.manual.on = DofSet{0, 1};
  EXPECT_EQ(sys.loop->cycle(), Status::TookOver);
  EXPECT_EQ(sys.s().last_takeover(), (DofSet{0, 1}));
  const Event* e = sys.loop->find(EventKind::Takeover);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->dofs, (DofSet{0, 1}));
  EXPECT_EQ(e->detector.view(), "manual");
  EXPECT_EQ(e->to.view(), "velocity_otg");
  const Event* started = sys.loop->find(EventKind::PrimitiveStarted);
  ASSERT_NE(started, nullptr);
  EXPECT_TRUE(started->dofs.empty());  // it drives no DOF while they are latched
  sys.loop->run(50);
  EXPECT_EQ(sys.s().active_submodule_name(0), "velocity_otg");
  // Once the detector is quiet and the latch cleared, the primitive gets its DOFs.
  sys.manual.on = {};
  sys.s().reset();
  sys.loop->cycle();
  EXPECT_EQ(sys.s().active_submodule_name(0), "cruise");
  EXPECT_EQ(sys.s().active_submodule_name(1), "cruise");
  sys.loop->run(500);
  EXPECT_TRUE(sys.loop->failures().empty()) << testing::joined(sys.loop->failures());
}

// Issue 20.5: a detector evaluated twice a cycle is refused at configure, with its name.
TEST(Supervisor, RefusesADetectorEvaluatedTwice) {
  const auto message = [](auto build) {
    Supervisor s;
    build(s);
    try {
      s.configure(base_config(1));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  Manual child("child");
  Manual other("other");
  Persistent beside(child, 10, "persistent");
  AnyOf first({&child, &other}, "first");
  Persistent second(child, 3, "second");
  // Registered beside its combinator.
  std::string m = message([&](Supervisor& s) {
    s.add_detector(beside);
    s.add_detector(child);
  });
  EXPECT_NE(m.find("detector child would be evaluated twice"), std::string::npos) << m;
  EXPECT_NE(m.find("a child of persistent"), std::string::npos) << m;
  EXPECT_NE(m.find("registered with the supervisor"), std::string::npos) << m;
  // Shared by two combinators.
  m = message([&](Supervisor& s) {
    s.add_detector(first);
    s.add_detector(second);
  });
  EXPECT_NE(m.find("a child of first and a child of second"), std::string::npos) << m;
  // A tree where every detector appears once is accepted.
  m = message([&](Supervisor& s) { s.add_detector(first); });
  EXPECT_EQ(m, "accepted");
}

TEST(Supervisor, EventsExportAsJsonLines) {
  System sys(base_config(1));
  sys.cruise_all(0.3);
  sys.loop->run(10);
  sys.manual.on = DofSet{0};
  sys.loop->cycle();
  const Event* e = sys.loop->find(EventKind::Takeover);
  ASSERT_NE(e, nullptr);
  const std::string line = to_json_line(*e);
  EXPECT_NE(line.find("\"kind\": \"takeover\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"detector\": \"manual\""), std::string::npos) << line;
  EXPECT_NE(line.find("\"cycle\": 10"), std::string::npos) << line;
  EXPECT_NE(line.find("\"value\": 2, \"threshold\": 1"), std::string::npos) << line;
}

}  // namespace
}  // namespace steady::control
