#include "steady/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

#include "steady/control/control.hpp"
#include "steady/sim/arm_dynamics.hpp"
#include "steady/sim/cartesian.hpp"
#include "steady/sim/cartesian_to_joint.hpp"
#include "steady/sim/joint_controller.hpp"
#include "steady/sim/mujoco_arm.hpp"
#include "steady/sim/sensors.hpp"
#include "steady/sim/takeover_limits.hpp"

namespace steady::sim {
namespace {

constexpr double kRestSpeed = 1e-6;  // |v| below this is rest (the criterion)
constexpr double kArrival = 1e-9;    // |p - p_safe|, |v| below this is arrival

std::vector<std::string> dof_names(control::DofSet dofs) {
  std::vector<std::string> out;
  for (std::size_t k : dofs) {
    if (k < kCartesianDofs) out.emplace_back(kCartesianDofNames[k]);
  }
  return out;
}

template <class T>
std::array<double, control::kMaxDofs> to_control(const std::array<T, kCartesianDofs>& v) {
  std::array<double, control::kMaxDofs> out{};
  for (std::size_t k = 0; k < kCartesianDofs; ++k) out[k] = v[k];
  return out;
}

// A stop condition on one signal, small enough for the primitive's inline predicate.
struct ConditionPredicate {
  control::Source source;
  std::size_t dof;
  bool above;
  double threshold;
  bool operator()(const control::CycleView& view) const noexcept {
    const double x = view.read(source, dof);
    return above ? x > threshold : x < threshold;
  }
};

// Spread (last − first) of the given times that lie after t0: the DOFs that had to move; a DOF
// without a time (never settled) or settled at t0 already does not count. 0 when at most one.
double spread_after(const std::array<std::optional<double>, kCartesianDofs>& times, double t0) {
  double first = std::numeric_limits<double>::infinity();
  double last = -first;
  for (const std::optional<double>& t : times) {
    if (!t || *t <= t0) continue;
    first = std::min(first, *t);
    last = std::max(last, *t);
  }
  return last > first ? last - first : 0.0;
}

}  // namespace

struct Simulation::Impl {
  Impl(const Scenario& s, const RunOptions& o)
      : scenario(s),
        options(o),
        model(s.model_path),
        arm(model),
        dynamics(rx60_controller_description()),
        sensors(s.sensors, dynamics.description().tool,
                dynamics.description().p_6T - dynamics.description().p_6F, s.cycle_time),
        faults(s.faults),
        rng(o.seed.value_or(s.seed)) {}

  void build();
  void build_submodules();
  void build_detectors();
  void configure_supervisor();
  void push_tasks();
  void fill_signals(const SensorReadings& readings, const Vector6& x, const Vector6& xd);
  void on_takeover_limits(const control::TakeoverRequest& request,
                          std::span<control::MotionLimits> limits);
  void drain_events();
  SimEvent event_at(std::uint64_t at_cycle, std::string kind, std::string detector) const;
  void add_event(SimEvent e) { events.push_back(std::move(e)); }
  control::SubmoduleId id_of(const std::string& name) const;
  std::array<double, 2> desired_image_features() const;
  Eigen::Matrix2d image_interaction(const PlantReadout& readout) const;
  bool step();

  Scenario scenario;
  RunOptions options;
  MujocoArmModel model;
  MujocoArm arm;
  ArmDynamics dynamics;  // the controller's model of the arm
  std::unique_ptr<CartesianToJoint> to_joint;
  std::unique_ptr<JointController> joint_controller;
  SensorSuite sensors;
  FaultInjector faults;
  std::mt19937_64 rng;

  control::Supervisor supervisor;
  std::vector<std::unique_ptr<control::Submodule>> submodules;
  std::vector<std::unique_ptr<control::Detector>> detectors;  // children first
  std::vector<std::string> names;                             // by submodule id
  control::Signals signals{};

  Eigen::Matrix3d R_WR{Eigen::Matrix3d::Identity()};
  DofValues start{}, safe{};
  // Desired image features (u*, v*) of each visual servo, by submodule id; the feature error
  // in the signals is relative to the one driving x (or y), else the first one.
  std::vector<std::optional<std::array<double, 2>>> desired_features;

  std::uint64_t cycle{0};
  std::uint64_t cycles_total{0};
  int substeps{10};
  JointVector q_meas{JointVector::Zero()}, qd_meas{JointVector::Zero()};
  JointCommand joint_command{};
  IkStatus last_ik{IkStatus::Ok};
  std::vector<bool> fault_was_active;
  TakeoverLimits takeover{};
  bool takeover_computed{false};

  std::vector<CycleRecord> records;
  std::vector<SimEvent> events;
};

control::SubmoduleId Simulation::Impl::id_of(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<control::SubmoduleId>(i);
  }
  throw std::invalid_argument("unknown submodule " + name);
}

std::array<double, 2> Simulation::Impl::desired_image_features() const {
  for (std::size_t dof : {std::size_t{0}, std::size_t{1}}) {
    const std::size_t id = supervisor.active() ? supervisor.sigma(dof) : control::kNoSubmodule;
    if (id < desired_features.size() && desired_features[id]) return *desired_features[id];
  }
  for (const auto& d : desired_features) {
    if (d) return *d;
  }
  return {0.0, 0.0};
}

// ∂(u, v)/∂(x, y) of the target centroid for a translation of the camera with the TCP, at
// the given state: the controller's interaction matrix, estimated once at the start.
Eigen::Matrix2d Simulation::Impl::image_interaction(const PlantReadout& readout) const {
  constexpr double h = 1e-4;
  Eigen::Matrix2d L;
  for (int c = 0; c < 2; ++c) {
    PlantReadout plus = readout;
    PlantReadout minus = readout;
    plus.p_WC[c] += h;
    minus.p_WC[c] -= h;
    const auto fp = sensors.physical(plus);
    const auto fm = sensors.physical(minus);
    for (int r = 0; r < 2; ++r) {
      const std::size_t ch = static_cast<std::size_t>(SensorChannel::ImageU) + r;
      L(r, c) = (fp[ch] - fm[ch]) / (2.0 * h);
    }
  }
  return L;
}

void Simulation::Impl::build() {
  const double ratio = scenario.cycle_time / model.timestep();
  substeps = static_cast<int>(std::lround(ratio));
  if (substeps < 1 || std::abs(ratio - substeps) > 1e-9) {
    throw std::invalid_argument("cycle_time " + std::to_string(scenario.cycle_time) +
                                " s is not a whole multiple of the model's time step " +
                                std::to_string(model.timestep()) + " s");
  }
  cycles_total = static_cast<std::uint64_t>(std::llround(scenario.duration / scenario.cycle_time));

  // The start: at rest at the start joints; the reference orientation is the start's.
  arm.reset(scenario.start_joints);
  q_meas = arm.q();
  qd_meas = arm.qd();
  const Pose X0 = dynamics.tcp_pose(q_meas);
  R_WR = X0.R_WT;
  const Vector6 x0 = dofs_from_pose(X0, R_WR);
  for (std::size_t k = 0; k < kCartesianDofs; ++k) start[k] = x0[static_cast<Eigen::Index>(k)];
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const BackupSpec& b = scenario.backup;
    safe[k] = !b.safe_pose_given[k]  ? start[k]
              : b.safe_pose_relative ? start[k] + b.safe_pose[k]
                                     : b.safe_pose[k];
  }

  to_joint = std::make_unique<CartesianToJoint>(dynamics, R_WR, IkOptions{});
  to_joint->reset(q_meas);
  joint_command.q = q_meas;
  joint_controller = std::make_unique<JointController>(
      dynamics, JointGains::critically_damped(scenario.joint_bandwidth_hz),
      dynamics.description().limits.tau_max);
  fault_was_active.assign(scenario.faults.size(), false);

  build_submodules();
  build_detectors();
  configure_supervisor();

  // Signals of the start, then activation from the start pose at rest.
  SensorReadings readings;
  sensors.read(arm.readout(), Eigen::Vector3d::Zero(), 0, rng, readings);
  signals.dofs = kCartesianDofs;
  signals.features = kCartesianDofs;
  fill_signals(readings, x0, Vector6::Zero());
  std::array<otg::State, kCartesianDofs> state{};
  for (std::size_t k = 0; k < kCartesianDofs; ++k) state[k] = {start[k], 0.0, 0.0};
  if (!supervisor.activate(state, signals)) {
    throw std::runtime_error("the supervisor refused to activate");
  }
  push_tasks();
  records.reserve(cycles_total);
}

void Simulation::Impl::build_submodules() {
  names = {"velocity_otg", "position_otg"};
  for (const SubmoduleSpec& spec : scenario.submodules) {
    std::unique_ptr<control::Submodule> m;
    switch (spec.type) {
      case SubmoduleType::Force: {
        control::ForceControl::Config c;
        c.gain = to_control(spec.gain);
        c.damping = to_control(spec.damping);
        m = std::make_unique<control::ForceControl>(c, spec.name);
        break;
      }
      case SubmoduleType::Distance: {
        control::DistanceControl::Config c;
        c.gain = to_control(spec.gain);
        c.direction = to_control(spec.direction);
        m = std::make_unique<control::DistanceControl>(c, spec.name);
        break;
      }
      case SubmoduleType::VisualServo: {
        // Features: e_u, e_v (pixels) of the target centroid, then four zero features so
        // that L = diag(L_uv, I4) is square: the (u, v) block maps x, y (numerically at the
        // start pose); z and the rotations get zero feature error.
        const Eigen::Matrix2d L_uv = image_interaction(arm.readout());
        if (!L_uv.allFinite()) {
          throw std::invalid_argument("submodule " + spec.name +
                                      ": the visual target is not in the camera image at the "
                                      "start pose");
        }
        control::VisualServo::Config c;
        c.features = kCartesianDofs;
        c.gain = spec.servo_gain;
        for (std::size_t i = 0; i < kCartesianDofs; ++i) {
          for (std::size_t j = 0; j < kCartesianDofs; ++j) {
            double v = (i == j) ? 1.0 : 0.0;
            if (i < 2 && j < 2) v = L_uv(static_cast<int>(i), static_cast<int>(j));
            c.interaction[i * kCartesianDofs + j] = v;
          }
        }
        desired_features.resize(names.size() + 1);
        desired_features[names.size()] = spec.desired_features;
        m = std::make_unique<control::VisualServo>(c, spec.name);
        break;
      }
      case SubmoduleType::Trajectory:
        m = std::make_unique<control::TrajectoryFollower>(otg::Synchronization::Time, spec.name);
        break;
      case SubmoduleType::Velocity:
        m = std::make_unique<control::VelocityOtg>(otg::Synchronization::None, spec.name);
        break;
    }
    const control::SubmoduleId id = supervisor.add_submodule(*m);
    if (id != names.size()) throw std::logic_error("submodule ids out of order");
    names.push_back(spec.name);
    submodules.push_back(std::move(m));
  }
}

void Simulation::Impl::build_detectors() {
  for (const DetectorSpec& d : scenario.detectors) {
    // The control layer's Config as parsed (validated at load by the detector's configure).
    std::unique_ptr<control::Detector> det = make_detector(d);
    control::Detector* top = det.get();
    detectors.push_back(std::move(det));
    if (d.persistent > 0) {
      auto wrap = std::make_unique<control::Persistent>(*top, d.persistent, d.name);
      top = wrap.get();
      detectors.push_back(std::move(wrap));
    }
    control::DetectorOptions options;
    if (d.backup) options.backup = *d.backup;
    options.takes_over = d.takes_over && this->options.supervisor;
    supervisor.add_detector(*top, options);
  }
}

void Simulation::Impl::configure_supervisor() {
  // The start pose (where the backups hold the arm before any task) and the safe pose must lie
  // in the workspace: said in the scenario's terms before the supervisor refuses them.
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const double lo = scenario.min_position[k];
    const double hi = scenario.max_position[k];
    for (const auto& [what, p] :
         {std::pair{"the start pose", start[k]}, {"the safe pose", safe[k]}}) {
      if (p >= lo && p <= hi) continue;
      std::ostringstream m;
      m << "DOF " << kCartesianDofNames[k] << ": " << what << " " << p
        << " lies outside the workspace [" << lo << ", " << hi << "]";
      throw ScenarioError(scenario.file, 0, p > hi ? "limits.max_position" : "limits.min_position",
                          m.str());
    }
  }
  control::SupervisorConfig c;
  c.dofs = kCartesianDofs;
  c.cycle_time = scenario.cycle_time;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    c.limits[k] = {scenario.max_velocity[k], scenario.max_acceleration[k], scenario.max_jerk[k]};
    c.limits[k].p_min = scenario.min_position[k];
    c.limits[k].p_max = scenario.max_position[k];
    c.stop_velocity[k] = scenario.backup.stop_velocity[k];
    c.safe_position[k] = safe[k];
  }
  c.backup = scenario.backup.strategy;
  c.scope = scenario.backup.scope;
  c.latch = scenario.backup.latch;
  if (scenario.backup.synchronization) {
    c.velocity_synchronization = *scenario.backup.synchronization;
    c.position_synchronization = *scenario.backup.synchronization;
  }
  if (scenario.backup.acceleration_from_dynamics) {
    c.takeover_limits = [this](const control::TakeoverRequest& request,
                               std::span<control::MotionLimits> limits) {
      on_takeover_limits(request, limits);
    };
  }
  supervisor.configure(c);
}

void Simulation::Impl::push_tasks() {
  for (const TaskSpec& task : scenario.tasks) {
    control::Primitive p;
    p.name.assign(task.name);
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      if (!task.dofs[k]) continue;
      const DofTaskSpec& t = *task.dofs[k];
      const double value = t.relative ? start[k] + t.value : t.value;
      p.assign(k, id_of(t.submodule), {value, t.velocity, t.acceleration});
    }
    p.stop.max_duration = task.max_duration;
    p.stop.when_finished = task.when_finished;
    if (task.condition) {
      const SignalCondition& c = *task.condition;
      p.stop.predicate = ConditionPredicate{c.source, c.dof, c.above, c.threshold};
    }
    if (!supervisor.push_primitive(p)) {
      throw std::invalid_argument("too many tasks (at most " +
                                  std::to_string(control::kMaxQueuedPrimitives) + ")");
    }
  }
}

// (readings, measured x, ẋ) => Signals. Fresh sensor samples advance the sequence counters;
// a stale sensor leaves them (and the values) alone.
void Simulation::Impl::fill_signals(const SensorReadings& r, const Vector6& x, const Vector6& xd) {
  using control::Channel;
  const double t = static_cast<double>(cycle) * scenario.cycle_time;
  signals.time = t;
  auto sample = [&](Channel c, std::size_t i, SensorChannel s, double offset, std::size_t latency) {
    const auto idx = static_cast<std::size_t>(s);
    if (!r.fresh[idx]) return;
    control::Reading& reading = signals(c, i);
    reading.value = r.value[idx] - offset;
    reading.stamp = t - static_cast<double>(latency) * scenario.cycle_time;
    ++reading.sequence;
  };
  const SensorSuiteConfig& sc = scenario.sensors;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    sample(Channel::Force, k, static_cast<SensorChannel>(k), 0.0, sc.ft_force.latency);
  }
  sample(Channel::Distance, 2, SensorChannel::Range, 0.0, sc.range.latency);
  const std::array<double, 2> desired = desired_image_features();
  sample(Channel::Feature, 0, SensorChannel::ImageU, desired[0], sc.camera.latency);
  sample(Channel::Feature, 1, SensorChannel::ImageV, desired[1], sc.camera.latency);
  for (std::size_t j = 0; j < kJoints; ++j) {
    sample(Channel::Effort, j,
           static_cast<SensorChannel>(static_cast<std::size_t>(SensorChannel::Tau1) + j), 0.0,
           sc.joint_torque.latency);
  }
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    signals.sample(Channel::MeasuredPosition, k, x[i]);
    signals.sample(Channel::MeasuredVelocity, k, xd[i]);
  }
}

// eqn (11): a_max at the takeover instant from the forward dynamics and the torque limits,
// at the measured joint state and the last commanded Cartesian state.
void Simulation::Impl::on_takeover_limits(const control::TakeoverRequest& request,
                                          std::span<control::MotionLimits> limits) {
  Vector6 x, xd;
  TakeoverLimitOptions o;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    x[i] = request.command[k].p;
    xd[i] = request.command[k].v;
    o.a_nominal[i] = limits[k].a_max;
  }
  o.torque_margin = scenario.backup.torque_margin;
  takeover = takeover_acceleration_limits(dynamics, q_meas, qd_meas, x, xd, o);
  takeover_computed = true;
  for (std::size_t k : request.dofs) {
    if (k < kCartesianDofs) limits[k].a_max = takeover.a_max[static_cast<Eigen::Index>(k)];
  }
}

// An event at a cycle, on the log's clock: the cycle's time as log.csv writes it (the
// supervisor's own clock sums the dt, which can differ in the last bits).
SimEvent Simulation::Impl::event_at(std::uint64_t at_cycle, std::string kind,
                                    std::string detector) const {
  SimEvent e;
  e.time = static_cast<double>(at_cycle) * scenario.cycle_time;
  e.cycle = at_cycle;
  e.kind = std::move(kind);
  e.detector = std::move(detector);
  return e;
}

void Simulation::Impl::drain_events() {
  control::Event e;
  while (supervisor.events().pop(e)) {
    SimEvent s = event_at(e.cycle, control::to_string(e.kind), std::string(e.detector.view()));
    s.dofs = dof_names(e.dofs);
    s.value = e.value;
    s.threshold = e.threshold;
    s.reason = e.reason != nullptr ? e.reason : "";
    s.from = std::string(e.from.view());
    s.to = std::string(e.to.view());
    const bool is_takeover = e.kind == control::EventKind::Takeover ||
                             e.kind == control::EventKind::Guard ||
                             e.kind == control::EventKind::Escalation;
    events.push_back(std::move(s));
    if (is_takeover && takeover_computed) {
      SimEvent l = event_at(e.cycle, "takeover_limits", "eqn11");
      l.dofs = dof_names(e.dofs);
      l.value = takeover.scale;
      l.threshold = 1.0;
      l.reason = "a_max scale s at the takeover; limiting joint " +
                 std::to_string(takeover.limiting_joint + 1);
      events.push_back(std::move(l));
      takeover_computed = false;
    }
  }
}

bool Simulation::Impl::step() {
  if (cycle >= cycles_total) return false;
  const double dt = scenario.cycle_time;
  const double t = static_cast<double>(cycle) * dt;

  // (mjData) => sensors, noise, faults => readings
  SensorReadings readings;
  const std::span<const otg::State> last = supervisor.command();
  const Eigen::Vector3d a_WT(last[0].a, last[1].a, last[2].a);
  sensors.read(arm.readout(), a_WT, cycle, rng, readings);
  faults.apply(t, dt, readings, rng);
  for (std::size_t f = 0; f < scenario.faults.size(); ++f) {
    const bool on = faults.active()[f];
    if (on != fault_was_active[f]) {
      SimEvent e = event_at(cycle, on ? "fault_start" : "fault_end",
                            std::string(to_string(scenario.faults[f].kind)));
      for (std::size_t i = 0; i < kSensorChannels; ++i) {
        if (scenario.faults[f].channels & (ChannelMask{1} << i)) {
          e.dofs.emplace_back(to_string(static_cast<SensorChannel>(i)));
        }
      }
      e.value = scenario.faults[f].value;
      e.reason = "injected";
      add_event(std::move(e));
      fault_was_active[f] = on;
    }
  }

  // (q, q̇) => controller-side FK and Jacobian => measured x, ẋ
  q_meas = arm.q();
  qd_meas = arm.qd();
  Pose X_meas;
  const Matrix6 J_meas = dynamics.jacobian(q_meas, X_meas);
  const Vector6 x = dofs_from_pose(X_meas, R_WR);
  const Vector6 xd = dof_rates_from_twist(x, J_meas * qd_meas);

  // (signals) => supervisor => command
  fill_signals(readings, x, xd);
  supervisor.update(signals, dt);
  drain_events();
  const std::span<const otg::State> cmd = supervisor.command();

  // (command) => IK, damped least squares => joint command
  CartesianState c;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    c.p[i] = cmd[k].p;
    c.v[i] = cmd[k].v;
    c.a[i] = cmd[k].a;
  }
  const IkReport ik = to_joint->map(c, joint_command);
  if (ik.status != last_ik) {
    SimEvent e = event_at(cycle, "ik", "cartesian_to_joint");
    e.reason = to_string(ik.status);
    e.value = ik.status == IkStatus::Damped ? ik.sigma_min : ik.residual;
    e.threshold =
        ik.status == IkStatus::Damped ? IkOptions{}.sigma_threshold : IkOptions{}.failure_tolerance;
    add_event(std::move(e));
    last_ik = ik.status;
  }

  // 10 × (joint controllers => τ => mj_step). The command is the state at t + dt; the
  // reference over the cycle is its Taylor expansion backwards from there.
  CycleRecord rec;
  const double h = model.timestep();
  for (int s = 0; s < substeps; ++s) {
    const double elapsed = (s + 1) * h - dt;
    const JointCommand ref = JointController::interpolate(joint_command, elapsed);
    const JointTorques tau = joint_controller->update(ref, arm.q(), arm.qd());
    // Only the last step's sensor values are read (at the next cycle's start).
    arm.step(tau.tau, s == substeps - 1);
    rec.tau = tau.tau;
    rec.torque_ratio =
        rec.torque_ratio.cwiseMax(tau.demand.cwiseAbs().cwiseQuotient(joint_controller->tau_max()));
  }

  rec.time = t;
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    rec.sigma[k] = supervisor.sigma(k);
    rec.cmd_p[k] = cmd[k].p;
    rec.cmd_v[k] = cmd[k].v;
    rec.cmd_a[k] = cmd[k].a;
    rec.meas_p[k] = x[i];
    rec.meas_v[k] = xd[i];
  }
  rec.q = q_meas;
  rec.sensors = readings;
  records.push_back(rec);
  ++cycle;
  return cycle < cycles_total;
}

Simulation::Simulation(const Scenario& scenario, const RunOptions& options)
    : impl_(std::make_unique<Impl>(scenario, options)) {
  impl_->build();
}

Simulation::~Simulation() = default;

bool Simulation::step() { return impl_->step(); }

void Simulation::run() {
  while (impl_->step()) {
  }
}

const std::vector<CycleRecord>& Simulation::records() const noexcept { return impl_->records; }
const std::vector<SimEvent>& Simulation::events() const noexcept { return impl_->events; }
const std::vector<std::string>& Simulation::submodule_names() const noexcept {
  return impl_->names;
}
const Scenario& Simulation::scenario() const noexcept { return impl_->scenario; }
const DofValues& Simulation::safe_pose() const noexcept { return impl_->safe; }
const DofValues& Simulation::start_pose() const noexcept { return impl_->start; }
MujocoArm& Simulation::plant() noexcept { return impl_->arm; }
double Simulation::time() const noexcept {
  return static_cast<double>(impl_->cycle) * impl_->scenario.cycle_time;
}

RunSummary Simulation::summary() const {
  const Impl& m = *impl_;
  const Scenario& s = m.scenario;
  RunSummary out;
  out.scenario = s.name;
  out.seed = m.options.seed.value_or(s.seed);
  out.supervisor = m.options.supervisor;
  out.simulated = static_cast<double>(m.records.size()) * s.cycle_time;
  out.cycle_time = s.cycle_time;
  out.v_max = s.max_velocity;
  out.a_max = s.max_acceleration;
  out.j_max = s.max_jerk;
  out.events = m.events.size();

  for (const SimEvent& e : m.events) {
    if (e.kind == "detection" && !out.detection_time) {
      out.detection_time = e.time;
      out.detector = e.detector;
      out.detection_dofs = e.dofs;
      out.detection_value = e.value;
      out.detection_threshold = e.threshold;
    }
    if ((e.kind == "takeover" || e.kind == "guard") && !out.takeover_time) {
      out.takeover_time = e.time;
      out.backup = e.to;
    }
    if (e.kind == "takeover_limits" && out.takeover_time && e.time == *out.takeover_time) {
      out.takeover_scale = e.value;
    }
    if (e.kind == "ik") ++out.ik_events;
  }
  if (m.takeover.scale > 0.0) {
    out.takeover_limiting_joint = m.takeover.limiting_joint;
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      out.takeover_a_max[k] = m.takeover.a_max[static_cast<Eigen::Index>(k)];
    }
  }

  const double dt = s.cycle_time;
  for (std::size_t i = 0; i < m.records.size(); ++i) {
    const CycleRecord& r = m.records[i];
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      out.peak_v[k] = std::max(out.peak_v[k], std::abs(r.cmd_v[k]));
      out.peak_a[k] = std::max(out.peak_a[k], std::abs(r.cmd_a[k]));
      if (i > 0) {
        out.peak_jerk[k] =
            std::max(out.peak_jerk[k], std::abs(r.cmd_a[k] - m.records[i - 1].cmd_a[k]) / dt);
      }
      if (r.time >= out.simulated - 0.2) {
        out.final_measured_speed[k] = std::max(out.final_measured_speed[k], std::abs(r.meas_v[k]));
      }
    }
    const bool after = !out.takeover_time || r.time >= *out.takeover_time;
    if (after) {
      out.peak_torque_ratio = out.peak_torque_ratio.cwiseMax(r.torque_ratio);
      if (out.takeover_time && r.torque_ratio.maxCoeff() > 1.0)
        ++out.saturated_cycles_after_takeover;
    }
  }

  // Rest: the first cycle after the takeover from which every |v_cmd| stays below 1e-6 to
  // the end. Arrival: per DOF, the first cycle from which the command stays at the safe pose.
  if (out.takeover_time && !m.records.empty()) {
    const double t0 = *out.takeover_time;
    auto trailing = [&m, t0](auto holds) -> std::optional<double> {
      std::optional<double> first;
      for (std::size_t i = m.records.size(); i-- > 0;) {
        const CycleRecord& r = m.records[i];
        if (r.time < t0 || !holds(r)) break;
        first = r.time;
      }
      return first;
    };
    out.rest_time = trailing([](const CycleRecord& r) {
      return std::all_of(r.cmd_v.begin(), r.cmd_v.end(),
                         [](double v) { return std::abs(v) < kRestSpeed; });
    });
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      out.rest_time_dof[k] =
          trailing([k](const CycleRecord& r) { return std::abs(r.cmd_v[k]) < kRestSpeed; });
    }
    out.rest_spread = spread_after(out.rest_time_dof, t0);
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      const double target = m.safe[k];
      out.arrival_time[k] = trailing([k, target](const CycleRecord& r) {
        return std::abs(r.cmd_p[k] - target) < kArrival && std::abs(r.cmd_v[k]) < kArrival;
      });
      out.safe_pose_error =
          std::max(out.safe_pose_error, std::abs(m.records.back().cmd_p[k] - target));
    }
    const bool all = std::all_of(out.arrival_time.begin(), out.arrival_time.end(),
                                 [](const std::optional<double>& a) { return a.has_value(); });
    if (all) {
      double last = t0;
      for (const std::optional<double>& a : out.arrival_time) last = std::max(last, *a);
      out.arrival = last;
      out.arrival_spread = spread_after(out.arrival_time, t0);
    }
  }
  return out;
}

std::string format_summary(const RunSummary& s) {
  std::string out;
  char line[256];
  auto add = [&out, &line](int n) {
    if (n > 0)
      out.append(line, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof(line) - 1));
  };
  add(std::snprintf(line, sizeof(line), "scenario   %s (seed %llu, supervisor %s)\n",
                    s.scenario.c_str(), static_cast<unsigned long long>(s.seed),
                    s.supervisor ? "on" : "off"));
  const double rtf = s.wall_seconds > 0.0 ? s.simulated / s.wall_seconds : 0.0;
  add(std::snprintf(line, sizeof(line),
                    "simulated  %.3f s in %.3f s wall clock (real-time factor %.1f)\n", s.simulated,
                    s.wall_seconds, rtf));
  if (s.detection_time) {
    std::string dofs;
    for (const std::string& d : s.detection_dofs) dofs += (dofs.empty() ? "" : ",") + d;
    add(std::snprintf(line, sizeof(line),
                      "detection  t = %.3f s by '%s' on %s (value %.4g, threshold %.4g)\n",
                      *s.detection_time, s.detector.c_str(), dofs.c_str(), s.detection_value,
                      s.detection_threshold));
  } else {
    add(std::snprintf(line, sizeof(line), "detection  none\n"));
  }
  if (s.takeover_time) {
    add(std::snprintf(
        line, sizeof(line),
        "takeover   t = %.3f s to %s; a_max scale from eqn (11) %.3f (joint %zu limits)\n",
        *s.takeover_time, s.backup.c_str(), s.takeover_scale, s.takeover_limiting_joint + 1));
    if (s.rest_time) {
      add(std::snprintf(line, sizeof(line),
                        "rest       t = %.3f s (%.3f s after the detection), |v_cmd| < 1e-6; the "
                        "moving DOFs within %.0f cycle(s)\n",
                        *s.rest_time, *s.rest_time - *s.takeover_time,
                        std::round(s.rest_spread / s.cycle_time)));
    }
    if (s.backup == "position_otg") {
      if (s.arrival) {
        add(std::snprintf(line, sizeof(line),
                          "arrival    t = %.3f s (%.3f s after the detection), the moving DOFs "
                          "within %.0f cycle(s); pose error %.2g\n",
                          *s.arrival, *s.arrival - *s.takeover_time,
                          std::round(s.arrival_spread / s.cycle_time), s.safe_pose_error));
      } else {
        add(std::snprintf(line, sizeof(line), "arrival    not reached (pose error %.3g)\n",
                          s.safe_pose_error));
      }
    }
  } else {
    add(std::snprintf(line, sizeof(line), "takeover   none\n"));
  }
  add(std::snprintf(line, sizeof(line), "peaks      DOF   |v|/v_max   |a|/a_max   |jerk|/j_max\n"));
  for (std::size_t k = 0; k < kCartesianDofs; ++k) {
    add(std::snprintf(line, sizeof(line), "           %-4s  %8.3f    %8.3f    %8.3f\n",
                      std::string(kCartesianDofNames[k]).c_str(), s.peak_v[k] / s.v_max[k],
                      s.peak_a[k] / s.a_max[k], s.peak_jerk[k] / s.j_max[k]));
  }
  add(std::snprintf(
      line, sizeof(line),
      "torques    peak |tau|/tau_max %s: %.2f %.2f %.2f %.2f %.2f %.2f; over-limit cycles %zu\n",
      s.takeover_time ? "after takeover" : "(whole run)", s.peak_torque_ratio[0],
      s.peak_torque_ratio[1], s.peak_torque_ratio[2], s.peak_torque_ratio[3],
      s.peak_torque_ratio[4], s.peak_torque_ratio[5], s.saturated_cycles_after_takeover));
  add(std::snprintf(line, sizeof(line), "events     %zu (ik: %zu)\n", s.events, s.ik_events));
  return out;
}

}  // namespace steady::sim
