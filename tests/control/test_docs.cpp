// The code of docs/control.md, compiled and run: one example per detector (each must
// configure) and the force-control example against the synthetic plant.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>

#include "plant.hpp"
#include "steady/control/control.hpp"

namespace steady::control {
namespace {

TEST(Docs, DetectorExamplesConfigure) {
  struct Gripper {
    bool closed() const { return false; }
  } gripper;
  SwitchingRateDetector rate({.source = Source::CommandedVelocity,
                              .dead_band = {0.002},
                              .window = 0.1,
                              .max_rate = {15.0}});
  AmplitudeDetector fast({.source = Source::CommandedVelocity, .max = {0.3}});
  FrequencyDetector chatter(
      {.source = Source::Force, .window = 320, .cutoff = 10.0, .threshold = {3.0}});
  SensorRangeDetector range({.channel = Channel::Force, .lo = {-5.0}, .hi = {200.0}});
  WorkspaceDetector box({.source = Source::CommandedPosition,
                         .lo = {-0.3, -0.3, 0.0},
                         .hi = {0.3, 0.3, 0.5},
                         .margin = 0.005,
                         .predictive = true});
  SaturationDetector saturated({.effort_max = {50.0}, .fraction = 0.99, .cycles = 20});
  MalfunctionDetector force_sensor(
      {.channel = Channel::Force, .stale_after = 0.010, .stuck_after = 0.020, .max_jump = {50.0}},
      "force_sensor");
  PredicateDetector pinched(
      [&gripper](const CycleView& v, std::size_t k) {
        const double f = v.read(Source::Force, k);
        return PredicateResult{gripper.closed() && f > 40.0, f, 40.0};
      },
      "pinched");
  AmplitudeDetector effort_high({.source = Source::Effort, .max = {45.0}}, "effort_high");
  Persistent effort_long(effort_high, 10);
  Hysteresis settled(chatter, 3, 50);
  AnyOf danger({&pinched, &effort_long, &settled});

  std::array<MotionLimits, kMaxDofs> limits{};
  limits.fill({0.25, 5.0, 200.0});
  const DetectorSetup one{1, 0.001, {limits.data(), 1}};
  const DetectorSetup three{3, 0.001, {limits.data(), 3}};
  for (Detector* d :
       std::initializer_list<Detector*>{&rate, &fast, &range, &saturated, &force_sensor, &danger}) {
    EXPECT_NO_THROW(d->configure(one)) << d->name();
  }
  EXPECT_NO_THROW(box.configure(three));
}

// The plant side of the example.
testing::Plant* g_plant = nullptr;
Signals g_plant_signals;
double read_force_sensor() {
  g_plant->read(g_plant_signals);
  return g_plant_signals.value(Channel::Force, 0);
}
void send_to_robot(const otg::State& s) { g_plant->step({&s, 1}); }

// ---- docs/control.md, "A force-controlled DOF with a frequency detector ..." ----------------
struct Example {
  Supervisor supervisor;
  SubmoduleId pressing{};
  std::string driving;  // test only: who drives the DOF at the end

  void press(int cycles) {
    ForceControl force({.gain = {2e-3}, .damping = {12.0}});  // admittance
    FrequencyDetector oscillation(
        {.source = Source::Force, .window = 160, .cutoff = 20.0, .threshold = {3.0}});
    pressing = supervisor.add_submodule(force);
    supervisor.add_detector(oscillation);
    SupervisorConfig config;
    config.dofs = 1;
    config.limits[0] = {0.25, 5.0, 200.0};  // v_max, a_max, j_max
    config.backup = Backup::Velocity;       // stop with the velocity OTG
    supervisor.configure(config);           // throws on a bad configuration

    Signals signals;
    signals.dofs = 1;
    const otg::State start{};
    supervisor.activate({&start, 1}, signals);
    supervisor.push_primitive(Primitive{}.assign(0, pressing, {10.0}));  // 10 N
    for (int cycle = 0; cycle < cycles; ++cycle) {                       // 1 kHz
      signals.time = cycle * 0.001;
      signals.sample(Channel::Force, 0, read_force_sensor());
      supervisor.update(signals, 0.001);       // detectors → switching → submodules
      send_to_robot(supervisor.command()[0]);  // continuous (p, v, a), also at a takeover
    }
    driving = supervisor.active_submodule_name(0);  // test only (force dies with this scope)
  }
};

TEST(Example, ForceControlWithFrequencyDetector) {
  testing::PlantConfig pc;
  pc.wall_position[0] = 0.001;
  testing::Plant plant(pc);
  g_plant = &plant;
  auto example = std::make_unique<Example>();
  example->press(5000);
  EXPECT_NEAR(plant.contact_force(0), 10.0, 0.5);  // pressing with 10 N, no takeover
  EXPECT_EQ(example->driving, "force_control");
  g_plant = nullptr;
}

}  // namespace
}  // namespace steady::control
