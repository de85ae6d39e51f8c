// Scenario files: the paper's two load; bad files get an error naming the line and field.

#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

#include "sim_paths.hpp"
#include "steady/control/detectors/frequency.hpp"
#include "steady/otg/limits.hpp"
#include "steady/sim/scenario.hpp"

namespace steady::sim {
namespace {

// A small valid scenario; the bad cases below each change one thing.
std::string base() {
  return "name: t\n"        // 1
         "duration: 1.0\n"  // 2
         "robot:\n"         // 3
         "  model: " +
         test::model_path() +
         "\n"                                                                 // 4
         "  start_joints_deg: [0, 30, 90, 0, 60, 0]\n"                        // 5
         "limits:\n"                                                          // 6
         "  max_velocity: [0.5, 0.5, 0.5, 1, 1, 1]\n"                         // 7
         "  max_acceleration: 5\n"                                            // 8
         "  max_jerk: {x: 100, y: 100, z: 100, rx: 200, ry: 200, rz: 200}\n"  // 9
         "submodules:\n"                                                      // 10
         "  - {name: hold, type: trajectory}\n"                               // 11
         "  - {name: press, type: force, gain: {z: 0.01}}\n"                  // 12
         "tasks:\n"                                                           // 13
         "  - name: one\n"                                                    // 14
         "    dofs:\n"                                                        // 15
         "      z: {submodule: press, force: -5}\n"                           // 16
         "      others: {submodule: hold}\n"                                  // 17
         "    stop: {time: 0.5}\n"                                            // 18
         "detectors:\n"                                                       // 19
         "  - {name: amp, type: amplitude, max: 3}\n"                         // 20
         "backup:\n"                                                          // 21
         "  strategy: velocity\n";                                            // 22
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto i = s.find(from);
  EXPECT_NE(i, std::string::npos) << from;
  if (i != std::string::npos) s.replace(i, from.size(), to);
  return s;
}

ScenarioError parse_error(const std::string& text) {
  try {
    parse_scenario(text, "bad.yaml", ".");
  } catch (const ScenarioError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ScenarioError("", 0, "", "");
}

TEST(Scenario, BaseIsValid) {
  const Scenario s = parse_scenario(base(), "base.yaml", ".");
  EXPECT_EQ(s.name, "t");
  EXPECT_EQ(s.tasks.size(), 1u);
  ASSERT_TRUE(s.tasks[0].dofs[2]);
  EXPECT_EQ(s.tasks[0].dofs[2]->submodule, "press");
  EXPECT_EQ(s.tasks[0].dofs[2]->value, -5.0);
  ASSERT_TRUE(s.tasks[0].dofs[0]);
  EXPECT_EQ(s.tasks[0].dofs[0]->submodule, "hold");
  EXPECT_TRUE(s.tasks[0].dofs[0]->relative);  // a trajectory without target holds the start
  EXPECT_EQ(s.max_acceleration[4], 5.0);
  EXPECT_EQ(s.max_jerk[3], 200.0);
}

// The workspace: min_position / max_position per DOF, none by default; a mapping names some
// DOFs only (the others unbounded); max must lie above min, with file, line and field.
TEST(Scenario, WorkspaceBounds) {
  const Scenario none = parse_scenario(base(), "t.yaml", ".");
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    EXPECT_EQ(none.min_position[k], -std::numeric_limits<double>::infinity());
    EXPECT_EQ(none.max_position[k], std::numeric_limits<double>::infinity());
  }
  const std::string limits = "  max_acceleration: 5\n";
  const Scenario s = parse_scenario(
      replace(base(), limits,
              limits + "  min_position: {x: 0.1, z: 0.05}\n  max_position: [1, 1, 1, 4, 4, 4]\n"),
      "t.yaml", ".");
  EXPECT_EQ(s.min_position[0], 0.1);
  EXPECT_EQ(s.min_position[2], 0.05);
  EXPECT_EQ(s.min_position[1], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(s.max_position[3], 4.0);
  const ScenarioError e = parse_error(
      replace(base(), limits, limits + "  min_position: {x: 0.1}\n  max_position: {x: 0.1}\n"));
  EXPECT_EQ(e.field(), "limits.max_position");
  EXPECT_EQ(e.line(), 10);
  EXPECT_NE(std::string(e.what()).find("DOF x is 0.1, not above min_position 0.1"),
            std::string::npos)
      << e.what();
}

TEST(Scenario, PaperScenariosLoad) {
  for (const char* f : {"scenarios/paper-velocity-stop.yaml", "scenarios/paper-pose-stop.yaml",
                        "scenarios/paper-velocity-stop-sync.yaml", "scenarios/ft-freeze-stop.yaml",
                        "scenarios/workspace-stop.yaml"}) {
    const Scenario s = load_scenario(test::source_path(f));
    EXPECT_FALSE(s.tasks.empty()) << f;
    EXPECT_FALSE(s.detectors.empty()) << f;
    EXPECT_NE(s.model_path.find("models/rx60.xml"), std::string::npos) << f;
  }
}

struct BadCase {
  const char* what;
  std::string text;
  int line;
  const char* field;
  const char* message;  // a part of the message
};

TEST(Scenario, BadFilesNameLineAndField) {
  const std::vector<BadCase> cases = {
      {"missing duration", replace(base(), "duration: 1.0\n", ""), 1, "duration", "missing"},
      {"duration not a number", replace(base(), "duration: 1.0", "duration: long"), 2, "duration",
       "expected a finite number"},
      {"negative duration", replace(base(), "duration: 1.0", "duration: -1"), 2, "duration",
       "positive"},
      {"typo in a section", replace(base(), "duration: 1.0", "duration: 1.0\ndurration: 2"), 3,
       "durration", "unknown field"},
      {"unknown submodule", replace(base(), "submodule: press,", "submodule: pres,"), 16,
       "tasks[0].dofs.z.submodule", "unknown submodule 'pres'"},
      {"wrong set-point for the submodule",
       replace(base(), "press, force: -5", "press, distance: 0.1"), 16, "tasks[0].dofs.z.distance",
       "only a distance submodule"},
      {"five limits", replace(base(), "[0.5, 0.5, 0.5, 1, 1, 1]", "[0.5, 0.5, 0.5, 1, 1]"), 7,
       "limits.max_velocity", "expected 6 values"},
      {"zero limit", replace(base(), "max_acceleration: 5", "max_acceleration: 0"), 8,
       "limits.max_acceleration", "must be positive"},
      {"unknown DOF", replace(base(), "{x: 100,", "{w: 100,"), 9, "limits.max_jerk",
       "unknown DOF 'w'"},
      {"joint out of range", replace(base(), "[0, 30, 90, 0, 60, 0]", "[0, 30, 190, 0, 60, 0]"), 5,
       "robot.start_joints_deg[2]", "outside its range"},
      {"model missing", replace(base(), test::model_path(), "/nowhere/arm.xml"), 4, "robot.model",
       "no such file"},
      {"unknown detector", replace(base(), "type: amplitude", "type: amplitud"), 20,
       "detectors[0].type", "unknown detector type"},
      {"detector field of another type", replace(base(), "max: 3}", "max: 3, cutoff: 5}"), 20,
       "detectors[0].cutoff", "unknown field for a amplitude detector"},
      {"frequency cutoff below three bins",
       replace(base(), "{name: amp, type: amplitude, max: 3}",
               "{name: f, type: frequency, window: 64, cutoff: 40, threshold: 1}"),
       20, "detectors[0].cutoff", "f: cutoff [Hz] (from 3 bins"},
      {"amplitude bound not positive on a watched DOF",
       replace(base(), "max: 3}", "max: {x: 3, y: 3, z: 3, rx: 3, ry: 3, rz: 0}}"), 20,
       "detectors[0].max", "amp: max of DOF 5 is 0"},
      {"position backup without a safe pose",
       replace(base(), "strategy: velocity", "strategy: position"), 22, "backup",
       "needs a safe_pose"},
      {"unknown fault", base() + "faults:\n  - {sensor: range, kind: melt, start: 1}\n", 24,
       "faults[0].kind", "unknown fault 'melt'"},
      {"fault on an unknown sensor", base() + "faults:\n  - {sensor: sonar, kind: nan}\n", 24,
       "faults[0].sensor", "unknown sensor 'sonar'"},
      {"spikes without amplitude", base() + "faults:\n  - {sensor: ft, kind: spikes, rate: 5}\n",
       24, "faults[0].amplitude", "missing"},
      {"YAML syntax", replace(base(), "  max_acceleration: 5", "  max_acceleration: [5, 5"), 0, "",
       "YAML syntax"},
      {"unknown backup synchronization",
       replace(base(), "strategy: velocity\n", "strategy: velocity\n  synchronization: sync\n"), 23,
       "backup.synchronization", "unknown synchronization 'sync' (expected time, phase"},
      {"stop condition without a threshold",
       replace(base(), "stop: {time: 0.5}", "stop: {signal: force, dof: z}"), 18, "tasks[0].stop",
       "needs 'above' or 'below'"},
  };
  for (const BadCase& c : cases) {
    const ScenarioError e = parse_error(c.text);
    const std::string msg = e.what();
    if (c.line > 0) {
      EXPECT_EQ(e.line(), c.line) << c.what << ": " << msg;
    } else {
      EXPECT_GT(e.line(), 0) << c.what << ": " << msg;
    }
    EXPECT_EQ(e.field(), c.field) << c.what << ": " << msg;
    EXPECT_NE(msg.find(c.message), std::string::npos) << c.what << ": " << msg;
    EXPECT_EQ(msg.rfind("bad.yaml:", 0), 0u) << c.what << ": " << msg;
  }
}

// Issue 20.7: limits outside the generator's range are refused with file:line, the field
// and the supported range (1e-300 was accepted, and every cycle of the run then ended in a
// submodule error).
TEST(Scenario, LimitsOutsideTheGeneratorRange) {
  for (const char* value : {"1e-300", "1e13"}) {
    const ScenarioError e = parse_error(
        replace(base(), "max_acceleration: 5", std::string("max_acceleration: ") + value));
    const std::string msg = e.what();
    EXPECT_EQ(e.line(), 8) << msg;
    EXPECT_EQ(e.field(), "limits.max_acceleration") << msg;
    EXPECT_NE(msg.find("outside the supported range [1e-12, 1e+12]"), std::string::npos) << msg;
    EXPECT_EQ(msg.rfind("bad.yaml:8:", 0), 0u) << msg;
  }
  EXPECT_NO_THROW(parse_scenario(replace(base(), "max_acceleration: 5", "max_acceleration: 1e-12"),
                                 "t.yaml", "."));
}

// A frequency detector with the default window and cutoff is accepted (the cutoff is at
// least 3 bins of the window, FrequencyDetector::min_cutoff); the parsed Config is the
// control layer's own, with the scenario's defaults (160 samples, 20 Hz).
TEST(Scenario, FrequencyDefaultsAreAccepted) {
  const Scenario s = parse_scenario(replace(base(), "{name: amp, type: amplitude, max: 3}",
                                            "{name: f, type: frequency, threshold: 1}"),
                                    "t.yaml", ".");
  ASSERT_EQ(s.detectors.size(), 1u);
  const auto* c = std::get_if<control::FrequencyDetector::Config>(&s.detectors[0].config);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->window, 160u);
  EXPECT_EQ(c->cutoff, 20.0);
  EXPECT_GE(c->cutoff, control::FrequencyDetector::min_cutoff(c->window, s.cycle_time));
  EXPECT_EQ(c->threshold[0], 1.0);
}

// The detector's configure is the only validator: a scenario gets the very error the
// control layer gives for the same Config. A cutoff of one bin (160 samples at 1 kHz: a bin
// is 6.25 Hz) is below the 3 bins FrequencyDetector needs; 3 bins (18.75 Hz) is accepted.
TEST(Scenario, DetectorErrorsAreTheDetectorsOwn) {
  control::FrequencyDetector::Config c;
  c.window = 160;
  c.cutoff = 6.25;
  c.threshold.fill(1.0);
  control::FrequencyDetector detector(c, "f");
  std::array<control::MotionLimits, 6> limits{};
  limits.fill({0.5, 5.0, 100.0});
  std::string expected;
  try {
    detector.configure({6, 0.001, limits});
  } catch (const std::invalid_argument& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty());
  const ScenarioError e =
      parse_error(replace(base(), "{name: amp, type: amplitude, max: 3}",
                          "{name: f, type: frequency, window: 160, cutoff: 6.25, threshold: 1}"));
  const std::string msg = e.what();
  EXPECT_EQ(e.field(), "detectors[0].cutoff") << msg;
  EXPECT_NE(msg.find(": " + expected), std::string::npos) << msg << "\nwant " << expected;
  EXPECT_NO_THROW(parse_scenario(
      replace(base(), "{name: amp, type: amplitude, max: 3}",
              "{name: f, type: frequency, window: 160, cutoff: 18.75, threshold: 1}"),
      "t.yaml", "."));
}

TEST(Scenario, BackupSynchronization) {
  // Unset: the control layer's defaults (velocity none, position time).
  EXPECT_FALSE(parse_scenario(base(), "base.yaml", ".").backup.synchronization);
  const std::pair<const char*, otg::Synchronization> values[] = {
      {"time", otg::Synchronization::Time},
      {"phase", otg::Synchronization::Phase},
      {"none", otg::Synchronization::None}};
  for (const auto& [text, value] : values) {
    const Scenario s = parse_scenario(
        replace(base(), "strategy: velocity\n",
                std::string("strategy: velocity\n  synchronization: ") + text + "\n"),
        "base.yaml", ".");
    ASSERT_TRUE(s.backup.synchronization) << text;
    EXPECT_EQ(*s.backup.synchronization, value) << text;
  }
  // The velocity experiment stops each DOF by its own algorithm, as in the paper; its -sync
  // variant stops all six together.
  const Scenario paper = load_scenario(test::source_path("scenarios/paper-velocity-stop.yaml"));
  EXPECT_EQ(paper.backup.synchronization, otg::Synchronization::None);
  const Scenario sync = load_scenario(test::source_path("scenarios/paper-velocity-stop-sync.yaml"));
  EXPECT_EQ(sync.backup.synchronization, otg::Synchronization::Time);
}

TEST(Scenario, MissingFile) {
  try {
    load_scenario("/nowhere/scenario.yaml");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace steady::sim
