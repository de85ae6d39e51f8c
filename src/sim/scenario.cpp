#include "steady/sim/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <variant>

#include "steady/control/limits.hpp"
#include "steady/sim/cartesian.hpp"

namespace steady::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string join(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

// Reads nodes with the file name at hand, so that every error names file, line and field.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field,
                         const std::string& what) const {
    const int line = at.IsDefined() && at.Mark().line >= 0 ? at.Mark().line + 1 : 0;
    throw ScenarioError(file_, line, field, what);
  }

  void require_map(const YAML::Node& n, const std::string& field) const {
    if (!n.IsMap()) fail(n, field, "expected a mapping (key: value lines)");
  }

  // Rejects keys outside `allowed` (typos would otherwise be silently ignored).
  void check_keys(const YAML::Node& map, const std::string& field,
                  std::initializer_list<const char*> allowed) const {
    require_map(map, field);
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>("");
      const bool known =
          std::any_of(allowed.begin(), allowed.end(), [&key](const char* a) { return key == a; });
      if (!known) {
        fail(kv.first, sub(field, key), "unknown field (expected one of: " + join(allowed) + ")");
      }
    }
  }

  static std::string sub(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string index(const std::string& field, std::size_t i) {
    return field + "[" + std::to_string(i) + "]";
  }

  double number(const YAML::Node& n, const std::string& field) const {
    double v = 0.0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v) || !std::isfinite(v)) {
      fail(n, field, "expected a finite number, got '" + scalar_text(n) + "'");
    }
    return v;
  }
  double number_or(const YAML::Node& map, const std::string& field, const char* key,
                   double fallback) const {
    const YAML::Node n = map[key];
    return n ? number(n, sub(field, key)) : fallback;
  }
  double positive(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (!(v > 0.0)) fail(n, field, "must be positive, got " + scalar_text(n));
    return v;
  }
  double positive_or(const YAML::Node& map, const std::string& field, const char* key,
                     double fallback) const {
    const YAML::Node n = map[key];
    return n ? positive(n, sub(field, key)) : fallback;
  }
  double non_negative_or(const YAML::Node& map, const std::string& field, const char* key,
                         double fallback) const {
    const YAML::Node n = map[key];
    if (!n) return fallback;
    const double v = number(n, sub(field, key));
    if (v < 0.0) fail(n, sub(field, key), "must not be negative, got " + scalar_text(n));
    return v;
  }
  std::size_t count(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (v < 0.0 || v != std::floor(v) || v > 1e9) {
      fail(n, field, "expected a whole number >= 0, got " + scalar_text(n));
    }
    return static_cast<std::size_t>(v);
  }
  bool boolean(const YAML::Node& n, const std::string& field) const {
    bool v = false;
    if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v)) {
      fail(n, field, "expected true or false, got '" + scalar_text(n) + "'");
    }
    return v;
  }
  bool boolean_or(const YAML::Node& map, const std::string& field, const char* key,
                  bool fallback) const {
    const YAML::Node n = map[key];
    return n ? boolean(n, sub(field, key)) : fallback;
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(n, field, "expected a text value");
    return n.as<std::string>();
  }
  const YAML::Node required(const YAML::Node& map, const std::string& field,
                            const char* key) const {
    const YAML::Node n = map[key];
    if (!n) fail(map, sub(field, key), "missing (required)");
    return n;
  }

  std::size_t dof_index(const YAML::Node& n, const std::string& field) const {
    const std::string name = text(n, field);
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      if (kCartesianDofNames[k] == name) return k;
    }
    fail(n, field, "unknown DOF '" + name + "' (expected x, y, z, rx, ry, rz)");
  }

  // A value per DOF: a number (every DOF), a list of six, or a mapping by DOF name (the
  // DOFs not named keep `fallback`).
  DofValues dof_values(const YAML::Node& n, const std::string& field, double fallback,
                       DofFlags* given = nullptr) const {
    DofValues out;
    out.fill(fallback);
    if (given) given->fill(false);
    if (n.IsScalar()) {
      out.fill(number(n, field));
      if (given) given->fill(true);
    } else if (n.IsSequence()) {
      if (n.size() != kCartesianDofs) {
        fail(n, field, "expected 6 values (x, y, z, rx, ry, rz), got " + std::to_string(n.size()));
      }
      for (std::size_t k = 0; k < kCartesianDofs; ++k) {
        out[k] = number(n[k], index(field, k));
        if (given) (*given)[k] = true;
      }
    } else if (n.IsMap()) {
      for (const auto& kv : n) {
        const std::size_t k = dof_index(kv.first, field);
        out[k] = number(kv.second, sub(field, kv.first.as<std::string>()));
        if (given) (*given)[k] = true;
      }
    } else {
      fail(n, field, "expected a number, a list of 6 numbers or a mapping by DOF name");
    }
    return out;
  }
  DofValues dof_values_or(const YAML::Node& map, const std::string& field, const char* key,
                          double fallback) const {
    const YAML::Node n = map[key];
    if (!n) {
      DofValues v;
      v.fill(fallback);
      return v;
    }
    return dof_values(n, sub(field, key), fallback);
  }

  // A list of DOF names, or "all".
  DofFlags dof_list(const YAML::Node& n, const std::string& field) const {
    DofFlags out{};
    if (n.IsScalar() && n.as<std::string>() == "all") {
      out.fill(true);
      return out;
    }
    if (!n.IsSequence()) fail(n, field, "expected a list of DOF names or 'all'");
    for (std::size_t i = 0; i < n.size(); ++i) out[dof_index(n[i], index(field, i))] = true;
    return out;
  }

  const std::string& file() const noexcept { return file_; }

 private:
  static std::string scalar_text(const YAML::Node& n) {
    if (n.IsScalar()) return n.as<std::string>();
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a mapping";
    return "nothing";
  }

  std::string file_;
};

int line_of(const YAML::Node& n) { return n.Mark().line >= 0 ? n.Mark().line + 1 : 0; }

control::Source parse_source(const Reader& r, const YAML::Node& n, const std::string& field) {
  static constexpr std::pair<const char*, control::Source> kSources[] = {
      {"force", control::Source::Force},
      {"distance", control::Source::Distance},
      {"feature", control::Source::Feature},
      {"measured_position", control::Source::MeasuredPosition},
      {"measured_velocity", control::Source::MeasuredVelocity},
      {"effort", control::Source::Effort},
      {"commanded_position", control::Source::CommandedPosition},
      {"commanded_velocity", control::Source::CommandedVelocity},
      {"commanded_acceleration", control::Source::CommandedAcceleration},
  };
  const std::string name = r.text(n, field);
  for (const auto& [key, source] : kSources) {
    if (name == key) return source;
  }
  r.fail(n, field,
         "unknown signal '" + name +
             "' (expected force, distance, feature, measured_position, measured_velocity, "
             "effort, commanded_position, commanded_velocity, commanded_acceleration)");
}

control::Channel parse_channel(const Reader& r, const YAML::Node& n, const std::string& field) {
  static constexpr std::pair<const char*, control::Channel> kChannels[] = {
      {"force", control::Channel::Force},
      {"distance", control::Channel::Distance},
      {"feature", control::Channel::Feature},
      {"measured_position", control::Channel::MeasuredPosition},
      {"measured_velocity", control::Channel::MeasuredVelocity},
      {"effort", control::Channel::Effort},
  };
  const std::string name = r.text(n, field);
  for (const auto& [key, channel] : kChannels) {
    if (name == key) return channel;
  }
  r.fail(n, field,
         "unknown channel '" + name +
             "' (expected force, distance, feature, measured_position, measured_velocity, "
             "effort)");
}

control::Backup parse_backup(const Reader& r, const YAML::Node& n, const std::string& field) {
  const std::string name = r.text(n, field);
  if (name == "velocity" || name == "velocity_otg") return control::Backup::Velocity;
  if (name == "position" || name == "position_otg") return control::Backup::Position;
  if (name == "velocity_then_position") return control::Backup::VelocityThenPosition;
  r.fail(n, field,
         "unknown backup '" + name + "' (expected velocity, position, velocity_then_position)");
}

void parse_robot(const Reader& r, const YAML::Node& n, const std::string& folder, Scenario& s) {
  const std::string f = "robot";
  r.check_keys(n, f, {"model", "start_joints_deg", "joint_bandwidth_hz"});
  const YAML::Node model = r.required(n, f, "model");
  const std::string path = r.text(model, "robot.model");
  std::filesystem::path p(path);
  if (p.is_relative()) p = std::filesystem::path(folder) / p;
  if (!std::filesystem::exists(p)) {
    r.fail(model, "robot.model", "no such file: " + p.string());
  }
  s.model_path = p.lexically_normal().string();
  const YAML::Node q = r.required(n, f, "start_joints_deg");
  if (!q.IsSequence() || q.size() != kJoints) {
    r.fail(q, "robot.start_joints_deg", "expected 6 joint angles in degrees");
  }
  const ArmDescription arm = rx60_controller_description();
  for (std::size_t j = 0; j < kJoints; ++j) {
    const std::string fj = Reader::index("robot.start_joints_deg", j);
    const double deg = r.number(q[j], fj);
    const auto k = static_cast<Eigen::Index>(j);
    if (deg * kDeg < arm.limits.q_min[k] || deg * kDeg > arm.limits.q_max[k]) {
      r.fail(q[j], fj,
             "joint " + std::to_string(j + 1) + " at " + std::to_string(deg) +
                 " deg is outside its range [" + std::to_string(arm.limits.q_min[k] / kDeg) + ", " +
                 std::to_string(arm.limits.q_max[k] / kDeg) + "]");
    }
    s.start_joints[k] = deg * kDeg;
  }
  s.joint_bandwidth_hz = r.positive_or(n, f, "joint_bandwidth_hz", s.joint_bandwidth_hz);
}

void parse_limits(const Reader& r, const YAML::Node& n, Scenario& s) {
  const std::string f = "limits";
  r.check_keys(n, f,
               {"max_velocity", "max_acceleration", "max_jerk", "min_position", "max_position"});
  const char* keys[] = {"max_velocity", "max_acceleration", "max_jerk"};
  DofValues* out[] = {&s.max_velocity, &s.max_acceleration, &s.max_jerk};
  for (int i = 0; i < 3; ++i) {
    const YAML::Node v = r.required(n, f, keys[i]);
    *out[i] = r.dof_values(v, Reader::sub(f, keys[i]), 0.0);
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      const double x = (*out[i])[k];
      if (!(x > 0.0)) {
        r.fail(v, Reader::sub(f, keys[i]),
               "DOF " + std::string(kCartesianDofNames[k]) + " must be positive, got " +
                   std::to_string(x));
      }
      if (!control::MotionLimits::in_range(x)) {
        std::ostringstream m;
        m << "DOF " << kCartesianDofNames[k] << " is " << x << ", outside the supported range ["
          << control::kMinLimit << ", " << control::kMaxLimit << "]";
        r.fail(v, Reader::sub(f, keys[i]), m.str());
      }
    }
  }
  // The workspace (optional; a mapping may name some DOFs only, the others unbounded): the
  // commanded Cartesian positions both backups stop inside (issue 18 part 4).
  const double inf = std::numeric_limits<double>::infinity();
  if (n["min_position"]) {
    s.min_position = r.dof_values(n["min_position"], Reader::sub(f, "min_position"), -inf);
  }
  if (n["max_position"]) {
    s.max_position = r.dof_values(n["max_position"], Reader::sub(f, "max_position"), inf);
  }
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    if (!(s.min_position[k] < s.max_position[k])) {
      std::ostringstream m;
      m << "DOF " << kCartesianDofNames[k] << " is " << s.max_position[k]
        << ", not above min_position " << s.min_position[k];
      r.fail(n["max_position"], Reader::sub(f, "max_position"), m.str());
    }
  }
}

void parse_sensor(const Reader& r, const YAML::Node& n, const std::string& f, SensorSpec& spec,
                  SensorSpec* torque_spec) {
  if (torque_spec) {
    r.check_keys(n, f,
                 {"rate", "latency", "noise_force", "noise_torque", "force_range", "torque_range"});
  } else {
    r.check_keys(n, f, {"rate", "latency", "noise", "min", "max"});
  }
  spec.rate = r.positive_or(n, f, "rate", spec.rate);
  if (n["latency"]) spec.latency = r.count(n["latency"], Reader::sub(f, "latency"));
  if (spec.latency >= kMaxLatency) {
    r.fail(n["latency"], Reader::sub(f, "latency"),
           "must be below " + std::to_string(kMaxLatency) + " cycles");
  }
  if (torque_spec) {
    spec.noise = r.non_negative_or(n, f, "noise_force", spec.noise);
    const double fr = r.positive_or(n, f, "force_range", spec.hi);
    spec.lo = -fr;
    spec.hi = fr;
    torque_spec->rate = spec.rate;
    torque_spec->latency = spec.latency;
    torque_spec->noise = r.non_negative_or(n, f, "noise_torque", torque_spec->noise);
    const double tr = r.positive_or(n, f, "torque_range", torque_spec->hi);
    torque_spec->lo = -tr;
    torque_spec->hi = tr;
  } else {
    spec.noise = r.non_negative_or(n, f, "noise", spec.noise);
    spec.lo = r.number_or(n, f, "min", spec.lo);
    spec.hi = r.number_or(n, f, "max", spec.hi);
    if (!(spec.lo < spec.hi)) r.fail(n, f, "min must be below max");
  }
}

void parse_sensors(const Reader& r, const YAML::Node& n, double cycle_time, Scenario& s) {
  const std::string f = "sensors";
  r.check_keys(n, f, {"ft", "range", "camera", "joint_torque"});
  SensorSuiteConfig& c = s.sensors;
  if (n["ft"]) parse_sensor(r, n["ft"], "sensors.ft", c.ft_force, &c.ft_torque);
  if (n["range"]) parse_sensor(r, n["range"], "sensors.range", c.range, nullptr);
  if (n["camera"]) {
    const YAML::Node cam = n["camera"];
    r.check_keys(cam, "sensors.camera", {"rate", "latency", "noise", "focal"});
    YAML::Node plain = YAML::Clone(cam);
    plain.remove("focal");
    parse_sensor(r, plain, "sensors.camera", c.camera, nullptr);
    c.intrinsics.focal = r.positive_or(cam, "sensors.camera", "focal", c.intrinsics.focal);
  }
  if (n["joint_torque"]) {
    parse_sensor(r, n["joint_torque"], "sensors.joint_torque", c.joint_torque, nullptr);
  }
  for (const auto& [key, spec] : {std::pair<const char*, const SensorSpec*>{"ft", &c.ft_force},
                                  {"range", &c.range},
                                  {"camera", &c.camera},
                                  {"joint_torque", &c.joint_torque}}) {
    if (spec->rate * cycle_time > 1.0 + 1e-12) {
      r.fail(n[key] ? n[key] : n, std::string("sensors.") + key + ".rate",
             "must not exceed the control rate " + std::to_string(1.0 / cycle_time) + " Hz");
    }
  }
}

void parse_submodules(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsSequence()) r.fail(n, "submodules", "expected a list of submodules");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node m = n[i];
    const std::string f = Reader::index("submodules", i);
    r.require_map(m, f);
    SubmoduleSpec spec;
    spec.line = line_of(m);
    spec.name = r.text(r.required(m, f, "name"), Reader::sub(f, "name"));
    if (spec.name == "velocity_otg" || spec.name == "position_otg") {
      r.fail(m["name"], Reader::sub(f, "name"),
             "'" + spec.name + "' is the name of a built-in backup; choose another");
    }
    if (spec.name.empty() || spec.name.size() > control::kMaxNameLength) {
      r.fail(m["name"], Reader::sub(f, "name"),
             "must have 1 to " + std::to_string(control::kMaxNameLength) + " characters");
    }
    for (const SubmoduleSpec& other : s.submodules) {
      if (other.name == spec.name) {
        r.fail(m["name"], Reader::sub(f, "name"), "duplicate submodule name '" + spec.name + "'");
      }
    }
    const YAML::Node type = r.required(m, f, "type");
    const std::string t = r.text(type, Reader::sub(f, "type"));
    if (t == "force") {
      spec.type = SubmoduleType::Force;
      r.check_keys(m, f, {"name", "type", "gain", "damping"});
      spec.gain = r.dof_values(r.required(m, f, "gain"), Reader::sub(f, "gain"), 0.0);
      spec.damping = r.dof_values_or(m, f, "damping", 0.0);
    } else if (t == "distance") {
      spec.type = SubmoduleType::Distance;
      r.check_keys(m, f, {"name", "type", "gain", "direction"});
      spec.gain = r.dof_values(r.required(m, f, "gain"), Reader::sub(f, "gain"), 0.0);
      spec.direction = r.dof_values_or(m, f, "direction", 1.0);
      for (std::size_t k = 0; k < kCartesianDofs; ++k) {
        if (spec.direction[k] != 1.0 && spec.direction[k] != -1.0) {
          r.fail(m["direction"], Reader::sub(f, "direction"),
                 "DOF " + std::string(kCartesianDofNames[k]) + " must be +1 or -1");
        }
      }
    } else if (t == "visual_servo") {
      spec.type = SubmoduleType::VisualServo;
      r.check_keys(m, f, {"name", "type", "gain", "desired_u", "desired_v"});
      spec.servo_gain = r.positive(r.required(m, f, "gain"), Reader::sub(f, "gain"));
      spec.desired_features[0] = r.number_or(m, f, "desired_u", spec.desired_features[0]);
      spec.desired_features[1] = r.number_or(m, f, "desired_v", spec.desired_features[1]);
    } else if (t == "trajectory") {
      spec.type = SubmoduleType::Trajectory;
      r.check_keys(m, f, {"name", "type"});
    } else if (t == "velocity") {
      spec.type = SubmoduleType::Velocity;
      r.check_keys(m, f, {"name", "type"});
    } else {
      r.fail(type, Reader::sub(f, "type"),
             "unknown submodule type '" + t +
                 "' (expected force, distance, visual_servo, trajectory, velocity)");
    }
    s.submodules.push_back(spec);
  }
}

const SubmoduleSpec* find_submodule(const Scenario& s, const std::string& name) {
  for (const SubmoduleSpec& m : s.submodules) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

DofTaskSpec parse_dof_task(const Reader& r, const YAML::Node& n, const std::string& f,
                           const Scenario& s) {
  r.check_keys(n, f,
               {"submodule", "force", "distance", "target", "offset", "velocity", "acceleration"});
  DofTaskSpec t;
  const YAML::Node sub = r.required(n, f, "submodule");
  t.submodule = r.text(sub, Reader::sub(f, "submodule"));
  const SubmoduleSpec* spec = find_submodule(s, t.submodule);
  const bool backup = t.submodule == "velocity_otg" || t.submodule == "position_otg";
  if (spec == nullptr && !backup) {
    std::string known = "velocity_otg, position_otg";
    for (const SubmoduleSpec& m : s.submodules) known += ", " + m.name;
    r.fail(sub, Reader::sub(f, "submodule"),
           "unknown submodule '" + t.submodule + "' (known: " + known + ")");
  }
  if (n["target"] && n["offset"]) r.fail(n, f, "give either target or offset, not both");
  auto allow = [&](const char* key, bool ok, const char* why) {
    if (n[key] && !ok) r.fail(n[key], Reader::sub(f, key), why);
  };
  const SubmoduleType type = spec ? spec->type : SubmoduleType::Trajectory;
  const bool is_position =
      (spec && type == SubmoduleType::Trajectory) || t.submodule == "position_otg";
  const bool is_velocity =
      (spec && type == SubmoduleType::Velocity) || t.submodule == "velocity_otg";
  allow("force", spec && type == SubmoduleType::Force, "only a force submodule takes a force");
  allow("distance", spec && type == SubmoduleType::Distance,
        "only a distance submodule takes a distance");
  allow("target", is_position, "only a trajectory submodule takes a target");
  allow("offset", is_position, "only a trajectory submodule takes an offset");
  allow("velocity", is_position || is_velocity,
        "only trajectory and velocity submodules take a velocity");
  allow("acceleration", is_position, "only a trajectory submodule takes an acceleration");
  if (n["force"]) t.value = r.number(n["force"], Reader::sub(f, "force"));
  if (n["distance"]) t.value = r.positive(n["distance"], Reader::sub(f, "distance"));
  if (n["target"]) t.value = r.number(n["target"], Reader::sub(f, "target"));
  if (n["offset"]) t.value = r.number(n["offset"], Reader::sub(f, "offset"));
  // A trajectory without a target holds the start pose.
  t.relative = is_position && !n["target"];
  t.velocity = r.number_or(n, f, "velocity", 0.0);
  t.acceleration = r.number_or(n, f, "acceleration", 0.0);
  return t;
}

void parse_tasks(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsSequence() || n.size() == 0) r.fail(n, "tasks", "expected a non-empty list of tasks");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node m = n[i];
    const std::string f = Reader::index("tasks", i);
    r.check_keys(m, f, {"name", "dofs", "stop"});
    TaskSpec task;
    task.line = line_of(m);
    task.name = m["name"] ? r.text(m["name"], Reader::sub(f, "name")) : "task" + std::to_string(i);
    const YAML::Node dofs = r.required(m, f, "dofs");
    const std::string fd = Reader::sub(f, "dofs");
    r.require_map(dofs, fd);
    std::optional<DofTaskSpec> others;
    for (const auto& kv : dofs) {
      const std::string key = kv.first.as<std::string>("");
      const std::string fk = Reader::sub(fd, key);
      if (key == "others" || key == "all") {
        others = parse_dof_task(r, kv.second, fk, s);
        continue;
      }
      const std::size_t k = r.dof_index(kv.first, fk);
      task.dofs[k] = parse_dof_task(r, kv.second, fk, s);
    }
    if (others) {
      for (auto& d : task.dofs) {
        if (!d) d = others;
      }
    }
    if (m["stop"]) {
      const YAML::Node stop = m["stop"];
      const std::string fs = Reader::sub(f, "stop");
      r.check_keys(stop, fs, {"time", "finished", "signal", "dof", "above", "below"});
      if (stop["time"]) task.max_duration = r.positive(stop["time"], Reader::sub(fs, "time"));
      task.when_finished = r.boolean_or(stop, fs, "finished", false);
      if (stop["signal"]) {
        SignalCondition c;
        c.source = parse_source(r, stop["signal"], Reader::sub(fs, "signal"));
        c.dof = r.dof_index(r.required(stop, fs, "dof"), Reader::sub(fs, "dof"));
        if (stop["above"] && stop["below"]) r.fail(stop, fs, "give either above or below");
        if (stop["above"]) {
          c.above = true;
          c.threshold = r.number(stop["above"], Reader::sub(fs, "above"));
        } else if (stop["below"]) {
          c.above = false;
          c.threshold = r.number(stop["below"], Reader::sub(fs, "below"));
        } else {
          r.fail(stop, fs, "a signal condition needs 'above' or 'below'");
        }
        task.condition = c;
      } else if (stop["dof"] || stop["above"] || stop["below"]) {
        r.fail(stop, fs, "dof, above and below need a 'signal'");
      }
    }
    s.tasks.push_back(task);
  }
}

// The scenario's defaults where they differ from the control layer's (docs/sim.md).
control::FrequencyDetector::Config frequency_defaults() {
  control::FrequencyDetector::Config c;
  c.window = 160;
  c.cutoff = 20.0;
  return c;
}

// Writes the six Cartesian values into a control-layer array (its other entries unchanged).
void into(const DofValues& values, std::array<double, control::kMaxDofs>& out) {
  std::copy(values.begin(), values.end(), out.begin());
}

control::DofSet to_set(const DofFlags& flags) {
  control::DofSet set{};
  for (std::size_t k = 0; k < kCartesianDofs; ++k) set.set(k, flags[k]);
  return set;
}

// Parses the fields of one detector type into its Config. Types and shapes are checked here
// (a number, a list of six, a known signal); the values only by the detector's configure.
DetectorConfig parse_detector_config(const Reader& r, const YAML::Node& m, const std::string& f,
                                     const std::string& t) {
  const std::initializer_list<const char*> common = {"name",       "type",   "dofs",
                                                     "persistent", "backup", "takes_over"};
  auto keys = [&](std::initializer_list<const char*> extra) {
    std::vector<const char*> all(common);
    all.insert(all.end(), extra.begin(), extra.end());
    for (const auto& kv : m) {
      const std::string key = kv.first.as<std::string>("");
      if (std::none_of(all.begin(), all.end(), [&key](const char* a) { return key == a; })) {
        std::string expected;
        for (const char* a : all) expected += (expected.empty() ? "" : ", ") + std::string(a);
        r.fail(kv.first, Reader::sub(f, key),
               "unknown field for a " + t + " detector (expected one of: " + expected + ")");
      }
    }
  };
  auto source = [&](control::Source& out) {
    if (m["source"]) out = parse_source(r, m["source"], Reader::sub(f, "source"));
  };
  auto values = [&](const char* key, std::array<double, control::kMaxDofs>& out) {
    into(r.dof_values(r.required(m, f, key), Reader::sub(f, key), 0.0), out);
  };
  auto channel = [&] {
    return parse_channel(r, r.required(m, f, "channel"), Reader::sub(f, "channel"));
  };
  if (t == "amplitude") {
    keys({"source", "max"});
    control::AmplitudeDetector::Config c;
    source(c.source);
    values("max", c.max);
    return c;
  }
  if (t == "frequency") {
    keys({"source", "window", "cutoff", "threshold"});
    control::FrequencyDetector::Config c = frequency_defaults();
    source(c.source);
    if (m["window"]) c.window = r.count(m["window"], Reader::sub(f, "window"));
    c.cutoff = r.number_or(m, f, "cutoff", c.cutoff);
    values("threshold", c.threshold);
    return c;
  }
  if (t == "switching_rate") {
    keys({"source", "window", "max_rate", "dead_band"});
    control::SwitchingRateDetector::Config c;
    if (m["source"]) c.source = parse_source(r, m["source"], Reader::sub(f, "source"));
    c.window = r.number_or(m, f, "window", c.window);
    values("max_rate", c.max_rate);
    into(r.dof_values_or(m, f, "dead_band", 0.0), c.dead_band);
    return c;
  }
  if (t == "sensor_range") {
    keys({"channel", "min", "max"});
    control::SensorRangeDetector::Config c;
    c.channel = channel();
    values("min", c.lo);
    values("max", c.hi);
    return c;
  }
  if (t == "workspace") {
    keys({"source", "min", "max", "margin", "predictive"});
    control::WorkspaceDetector::Config c;
    source(c.source);
    values("min", c.lo);
    values("max", c.hi);
    c.margin = r.number_or(m, f, "margin", c.margin);
    c.predictive = r.boolean_or(m, f, "predictive", c.predictive);
    return c;
  }
  if (t == "saturation") {
    keys({"fraction", "cycles"});
    // Channel::Effort carries the joint torques: "DOF" j is joint j, its bound the arm's.
    control::SaturationDetector::Config c;
    const ArmDescription arm = rx60_controller_description();
    for (std::size_t j = 0; j < kJoints; ++j) {
      c.effort_max[j] = arm.limits.tau_max[static_cast<Eigen::Index>(j)];
    }
    c.fraction = r.number_or(m, f, "fraction", c.fraction);
    if (m["cycles"]) c.cycles = r.count(m["cycles"], Reader::sub(f, "cycles"));
    return c;
  }
  if (t == "malfunction") {
    keys({"channel", "stale_after", "stuck_after", "max_jump"});
    control::MalfunctionDetector::Config c;
    c.channel = channel();
    c.stale_after = r.number_or(m, f, "stale_after", c.stale_after);
    c.stuck_after = r.number_or(m, f, "stuck_after", c.stuck_after);
    into(r.dof_values_or(m, f, "max_jump", std::numeric_limits<double>::infinity()), c.max_jump);
    return c;
  }
  r.fail(m["type"], Reader::sub(f, "type"),
         "unknown detector type '" + t +
             "' (expected amplitude, frequency, switching_rate, sensor_range, workspace, "
             "saturation, malfunction)");
}

// The detector's own configure is the validator: its std::invalid_argument ("<name>: <what>
// of DOF k is <value>") becomes the scenario error, at the field it names when the file has
// that field (the Config's lo and hi are the file's min and max).
void validate_detector(const Reader& r, const YAML::Node& m, const std::string& f,
                       const DetectorSpec& d, const Scenario& s) {
  std::array<control::MotionLimits, kCartesianDofs> limits{};
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    limits[k] = {s.max_velocity[k], s.max_acceleration[k], s.max_jerk[k]};
  }
  const std::unique_ptr<control::Detector> detector = make_detector(d);
  try {
    detector->configure({kCartesianDofs, s.cycle_time, limits});
  } catch (const std::invalid_argument& e) {
    // Setup-time translation into the scenario's error (file, line, field); nothing is lost.
    const std::string what = e.what();
    const std::string prefix = d.name + ": ";
    std::string key = what.rfind(prefix, 0) == 0 ? what.substr(prefix.size()) : what;
    key = key.substr(0, key.find(' '));
    if (key == "lo") key = "min";
    if (key == "hi") key = "max";
    const bool named = !key.empty() && m[key];
    r.fail(named ? m[key] : m, named ? Reader::sub(f, key) : f,
           what + (what.find("of DOF ") != std::string::npos ? " (DOFs 0-5: x, y, z, rx, ry, rz)"
                                                             : ""));
  }
}

void parse_detectors(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsSequence()) r.fail(n, "detectors", "expected a list of detectors");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node m = n[i];
    const std::string f = Reader::index("detectors", i);
    r.require_map(m, f);
    DetectorSpec d;
    d.line = line_of(m);
    const YAML::Node type = r.required(m, f, "type");
    const std::string t = r.text(type, Reader::sub(f, "type"));
    d.name = m["name"] ? r.text(m["name"], Reader::sub(f, "name")) : t;
    if (d.name.empty() || d.name.size() > control::kMaxNameLength) {
      r.fail(m["name"], Reader::sub(f, "name"),
             "must have 1 to " + std::to_string(control::kMaxNameLength) + " characters");
    }
    d.dofs.fill(true);
    if (m["dofs"]) d.dofs = r.dof_list(m["dofs"], Reader::sub(f, "dofs"));
    d.config = parse_detector_config(r, m, f, t);
    if (m["persistent"]) d.persistent = r.count(m["persistent"], Reader::sub(f, "persistent"));
    if (m["backup"]) d.backup = parse_backup(r, m["backup"], Reader::sub(f, "backup"));
    d.takes_over = r.boolean_or(m, f, "takes_over", true);
    validate_detector(r, m, f, d, s);
    s.detectors.push_back(d);
  }
}

void parse_backup_section(const Reader& r, const YAML::Node& n, Scenario& s) {
  const std::string f = "backup";
  r.check_keys(n, f,
               {"strategy", "scope", "latch", "stop_velocity", "synchronization", "safe_pose",
                "safe_pose_offset", "acceleration_from_dynamics", "torque_margin"});
  BackupSpec& b = s.backup;
  if (n["strategy"]) b.strategy = parse_backup(r, n["strategy"], Reader::sub(f, "strategy"));
  if (n["scope"]) {
    const std::string scope = r.text(n["scope"], Reader::sub(f, "scope"));
    if (scope == "all") {
      b.scope = control::TakeoverScope::All;
    } else if (scope == "affected") {
      b.scope = control::TakeoverScope::Affected;
    } else {
      r.fail(n["scope"], Reader::sub(f, "scope"), "expected 'all' or 'affected'");
    }
  }
  b.latch = r.boolean_or(n, f, "latch", b.latch);
  b.stop_velocity = r.dof_values_or(n, f, "stop_velocity", 0.0);
  if (n["synchronization"]) {
    const std::string field = Reader::sub(f, "synchronization");
    const std::string sync = r.text(n["synchronization"], field);
    if (sync == "time") {
      b.synchronization = otg::Synchronization::Time;
    } else if (sync == "phase") {
      b.synchronization = otg::Synchronization::Phase;
    } else if (sync == "none") {
      b.synchronization = otg::Synchronization::None;
    } else {
      r.fail(n["synchronization"], field,
             "unknown synchronization '" + sync + "' (expected time, phase or none)");
    }
  }
  if (n["safe_pose"] && n["safe_pose_offset"]) {
    r.fail(n, f, "give either safe_pose or safe_pose_offset, not both");
  }
  if (n["safe_pose"]) {
    b.safe_pose =
        r.dof_values(n["safe_pose"], Reader::sub(f, "safe_pose"), 0.0, &b.safe_pose_given);
  } else if (n["safe_pose_offset"]) {
    b.safe_pose = r.dof_values(n["safe_pose_offset"], Reader::sub(f, "safe_pose_offset"), 0.0,
                               &b.safe_pose_given);
    b.safe_pose_relative = true;
  }
  const bool needs_pose = b.strategy != control::Backup::Velocity;
  const bool any_given =
      std::any_of(b.safe_pose_given.begin(), b.safe_pose_given.end(), [](bool g) { return g; });
  if (needs_pose && !any_given) {
    r.fail(n, f, "the position backup needs a safe_pose or a safe_pose_offset");
  }
  b.acceleration_from_dynamics =
      r.boolean_or(n, f, "acceleration_from_dynamics", b.acceleration_from_dynamics);
  b.torque_margin = r.positive_or(n, f, "torque_margin", b.torque_margin);
  if (b.torque_margin > 1.0) {
    r.fail(n["torque_margin"], Reader::sub(f, "torque_margin"), "must be <= 1");
  }
}

void parse_faults(const Reader& r, const YAML::Node& n, Scenario& s) {
  if (!n.IsSequence()) r.fail(n, "faults", "expected a list of faults");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node m = n[i];
    const std::string f = Reader::index("faults", i);
    r.check_keys(m, f,
                 {"sensor", "channels", "kind", "start", "end", "value", "rate", "amplitude"});
    Fault fault;
    const YAML::Node kind = r.required(m, f, "kind");
    const auto k = fault_kind_from_string(r.text(kind, Reader::sub(f, "kind")));
    if (!k) {
      r.fail(kind, Reader::sub(f, "kind"),
             "unknown fault '" + kind.as<std::string>() +
                 "' (expected freeze, nan, bias, spikes, dropout, saturation)");
    }
    fault.kind = *k;
    if (m["sensor"] && m["channels"]) r.fail(m, f, "give either sensor or channels, not both");
    if (m["sensor"]) {
      const auto sensor = sensor_from_string(r.text(m["sensor"], Reader::sub(f, "sensor")));
      if (!sensor) {
        r.fail(m["sensor"], Reader::sub(f, "sensor"),
               "unknown sensor '" + m["sensor"].as<std::string>() +
                   "' (expected ft, range, camera, joint_torque)");
      }
      fault.channels = channels_of(*sensor);
    } else if (m["channels"]) {
      const YAML::Node c = m["channels"];
      if (!c.IsSequence()) r.fail(c, Reader::sub(f, "channels"), "expected a list of channels");
      for (std::size_t j = 0; j < c.size(); ++j) {
        const std::string fj = Reader::index(Reader::sub(f, "channels"), j);
        const auto ch = channel_from_string(r.text(c[j], fj));
        if (!ch) {
          r.fail(c[j], fj,
                 "unknown channel '" + c[j].as<std::string>() +
                     "' (ft_fx .. ft_tz, range, img_u, img_v, img_size, jt_1 .. jt_6)");
        }
        fault.channels |= mask_of(*ch);
      }
    } else {
      r.fail(m, f, "a fault needs a 'sensor' or 'channels'");
    }
    fault.start = r.non_negative_or(m, f, "start", 0.0);
    fault.end = r.number_or(m, f, "end", fault.end);
    if (!(fault.end > fault.start)) r.fail(m["end"], Reader::sub(f, "end"), "must be after start");
    switch (fault.kind) {
      case FaultKind::Bias:
        fault.value = r.number(r.required(m, f, "value"), Reader::sub(f, "value"));
        break;
      case FaultKind::Saturation:
        fault.value = r.positive(r.required(m, f, "value"), Reader::sub(f, "value"));
        break;
      case FaultKind::Spikes:
        fault.rate = r.positive(r.required(m, f, "rate"), Reader::sub(f, "rate"));
        fault.amplitude = r.positive(r.required(m, f, "amplitude"), Reader::sub(f, "amplitude"));
        break;
      default:
        for (const char* key : {"value", "rate", "amplitude"}) {
          if (m[key]) {
            r.fail(m[key], Reader::sub(f, key),
                   "not used by a " + std::string(to_string(fault.kind)) + " fault");
          }
        }
    }
    s.faults.push_back(fault);
  }
}

}  // namespace

std::unique_ptr<control::Detector> make_detector(const DetectorSpec& spec) {
  std::unique_ptr<control::Detector> detector = std::visit(
      [&spec](const auto& config) -> std::unique_ptr<control::Detector> {
        using C = std::decay_t<decltype(config)>;
        if constexpr (std::is_same_v<C, control::AmplitudeDetector::Config>) {
          return std::make_unique<control::AmplitudeDetector>(config, spec.name);
        } else if constexpr (std::is_same_v<C, control::FrequencyDetector::Config>) {
          return std::make_unique<control::FrequencyDetector>(config, spec.name);
        } else if constexpr (std::is_same_v<C, control::SwitchingRateDetector::Config>) {
          return std::make_unique<control::SwitchingRateDetector>(config, spec.name);
        } else if constexpr (std::is_same_v<C, control::SensorRangeDetector::Config>) {
          return std::make_unique<control::SensorRangeDetector>(config, spec.name);
        } else if constexpr (std::is_same_v<C, control::WorkspaceDetector::Config>) {
          return std::make_unique<control::WorkspaceDetector>(config, spec.name);
        } else if constexpr (std::is_same_v<C, control::SaturationDetector::Config>) {
          return std::make_unique<control::SaturationDetector>(config, spec.name);
        } else {
          static_assert(std::is_same_v<C, control::MalfunctionDetector::Config>);
          return std::make_unique<control::MalfunctionDetector>(config, spec.name);
        }
      },
      spec.config);
  detector->watch(to_set(spec.dofs));
  return detector;
}

ScenarioError::ScenarioError(const std::string& file, int line, const std::string& field,
                             const std::string& what)
    : std::runtime_error(file + ":" + (line > 0 ? std::to_string(line) + ":" : "") + " " +
                         (field.empty() ? "" : field + ": ") + what),
      file_(file),
      line_(line),
      field_(field) {}

Scenario parse_scenario(const std::string& text, const std::string& file,
                        const std::string& folder) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    // Setup-time translation of the parser's error into ours (file, line); nothing is
    // swallowed.
    throw ScenarioError(file, e.mark.line + 1, "", "YAML syntax: " + e.msg);
  }
  const Reader r(file);
  if (!root.IsMap()) r.fail(root, "", "a scenario file is a mapping of sections");
  r.check_keys(root, "",
               {"name", "description", "duration", "seed", "cycle_time", "robot", "limits",
                "sensors", "submodules", "tasks", "detectors", "backup", "faults", "outputs"});
  Scenario s;
  s.file = file;
  s.name =
      root["name"] ? r.text(root["name"], "name") : std::filesystem::path(file).stem().string();
  if (root["description"]) s.description = r.text(root["description"], "description");
  s.duration = r.positive(r.required(root, "", "duration"), "duration");
  if (s.duration > 3600.0) r.fail(root["duration"], "duration", "at most 3600 s");
  if (root["seed"]) s.seed = r.count(root["seed"], "seed");
  s.cycle_time = r.positive_or(root, "", "cycle_time", s.cycle_time);
  parse_robot(r, r.required(root, "", "robot"), folder, s);
  parse_limits(r, r.required(root, "", "limits"), s);
  if (root["sensors"]) parse_sensors(r, root["sensors"], s.cycle_time, s);
  if (root["submodules"]) parse_submodules(r, root["submodules"], s);
  parse_tasks(r, r.required(root, "", "tasks"), s);
  if (root["detectors"]) parse_detectors(r, root["detectors"], s);
  if (root["backup"]) parse_backup_section(r, root["backup"], s);
  if (root["faults"]) parse_faults(r, root["faults"], s);
  if (root["outputs"]) {
    r.check_keys(root["outputs"], "outputs", {"figures"});
    s.figures = r.boolean_or(root["outputs"], "outputs", "figures", s.figures);
  }
  if (s.detectors.size() > control::kMaxDetectors) {
    r.fail(root["detectors"], "detectors",
           "at most " + std::to_string(control::kMaxDetectors) + " detectors");
  }
  if (s.submodules.size() + 2 > control::kMaxSubmodules) {
    r.fail(root["submodules"], "submodules",
           "at most " + std::to_string(control::kMaxSubmodules - 2) + " submodules");
  }
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  const std::filesystem::path p(path);
  return parse_scenario(text.str(), path, p.parent_path().string());
}

}  // namespace steady::sim
