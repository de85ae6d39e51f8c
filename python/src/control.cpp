// steady.control: the supervisor of the switched system, its detectors and combinators, the
// built-in submodules, primitives and events. Python subclasses of Submodule and Detector run
// inside Supervisor.update (prototyping: they hold the GIL and allocate, so not real-time); an
// exception they raise is kept and raised again when update returns.

#include "steady/control/control.hpp"

#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "common.hpp"

namespace steady::python {
namespace {

namespace ctl = steady::control;
using otg::State;

constexpr auto kRef = py::return_value_policy::reference;

// Python callables captured by real-time callbacks (predicates): kept alive for the life of
// the process (a primitive is copied into the supervisor's queue, past its Python object).
std::vector<py::object>& kept_callables() {
  static auto* kept = new std::vector<py::object>();
  return *kept;
}

ctl::DofSet to_dofset(py::handle v) {
  if (py::isinstance<ctl::DofSet>(v)) return py::cast<ctl::DofSet>(v);
  ctl::DofSet s;
  for (auto item : py::cast<py::iterable>(v)) {
    const auto k = py::cast<std::size_t>(item);
    if (k >= ctl::kMaxDofs) {
      throw py::value_error("DOF " + std::to_string(k) + " is beyond the " +
                            std::to_string(ctl::kMaxDofs) + " DOFs of steady::control");
    }
    s.insert(k);
  }
  return s;
}

py::list dof_list(ctl::DofSet s) {
  py::list out;
  for (std::size_t k : s) out.append(k);
  return out;
}

// (n, 3) float64 array of states: a copy, or (writable) a view of the C++ memory.
py::array_t<double> states_array(std::span<const State> s) {
  py::array_t<double> out({static_cast<py::ssize_t>(s.size()), py::ssize_t{3}});
  double* d = out.mutable_data();
  for (std::size_t k = 0; k < s.size(); ++k) {
    d[3 * k] = s[k].p;
    d[3 * k + 1] = s[k].v;
    d[3 * k + 2] = s[k].a;
  }
  return out;
}
static_assert(sizeof(State) == 3 * sizeof(double), "State is three doubles");
py::array_t<double> states_view(std::span<State> s) {
  return py::array_t<double>({static_cast<py::ssize_t>(s.size()), py::ssize_t{3}},
                             {py::ssize_t{sizeof(State)}, py::ssize_t{sizeof(double)}},
                             reinterpret_cast<double*>(s.data()), py::none());
}

std::vector<State> to_states(py::handle v) {
  std::vector<State> out;
  if (py::isinstance<py::array>(v)) {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(v);
    if (!a || a.ndim() != 2 || a.shape(1) != 3) {
      throw py::value_error("states must be State objects or an (n, 3) array of (p, v, a)");
    }
    for (py::ssize_t k = 0; k < a.shape(0); ++k) {
      out.push_back({a.at(k, 0), a.at(k, 1), a.at(k, 2)});
    }
    return out;
  }
  for (auto item : py::cast<py::iterable>(v)) {
    if (py::isinstance<State>(item)) {
      out.push_back(py::cast<State>(item));
    } else {
      auto t = py::cast<py::sequence>(item);
      if (t.size() != 3) throw py::value_error("a state is (p, v, a)");
      out.push_back({py::cast<double>(t[0]), py::cast<double>(t[1]), py::cast<double>(t[2])});
    }
  }
  return out;
}

py::dict event_dict(const ctl::Event& e) {
  py::dict d;
  d["cycle"] = e.cycle;
  d["time"] = e.time;
  d["kind"] = ctl::to_string(e.kind);
  d["dofs"] = dof_list(e.dofs);
  d["detector"] = std::string(e.detector.view());
  d["reason"] = std::string(e.reason);
  d["value"] = e.value;
  d["threshold"] = e.threshold;
  d["from"] = std::string(e.from.view());
  d["to"] = std::string(e.to.view());
  return d;
}

// What configure sees, with the limits it points to.
struct Setup {
  std::size_t dofs{0};
  double cycle_time{0.001};
  std::vector<ctl::MotionLimits> limits;
};

Setup from_setup(std::size_t dofs, double cycle_time, std::span<const ctl::MotionLimits> limits) {
  return {dofs, cycle_time, std::vector<ctl::MotionLimits>(limits.begin(), limits.end())};
}

// ---- trampolines: Python subclasses ------------------------------------------------------

class PyDetector : public ctl::Detector {
 public:
  using ctl::Detector::Detector;

 protected:
  void on_configure(const ctl::DetectorSetup& setup) override {
    py::gil_scoped_acquire gil;
    if (py::function f = py::get_override(this, "on_configure")) {
      f(from_setup(setup.dofs, setup.cycle_time, setup.limits));
    }
  }
  void on_reset() noexcept override {
    py::gil_scoped_acquire gil;
    try {
      if (py::function f = py::get_override(this, "on_reset")) f();
    } catch (py::error_already_set& e) {
      store_pending_error(e);
    }
  }
  void on_evaluate(const ctl::CycleView& view, ctl::DetectorOutput& out) noexcept override {
    py::gil_scoped_acquire gil;
    try {
      if (py::function f = py::get_override(this, "on_evaluate")) {
        f(py::cast(&view, kRef), py::cast(&out, kRef));
      }
    } catch (py::error_already_set& e) {
      store_pending_error(e);
    }
  }
};

class PySubmodule : public ctl::Submodule {
 public:
  using ctl::Submodule::Submodule;
  // For Python subclasses (the members are protected in C++).
  using ctl::Submodule::mark_failed;
  using ctl::Submodule::set_finished;

 protected:
  void on_configure(const ctl::SubmoduleSetup& setup) override {
    py::gil_scoped_acquire gil;
    if (py::function f = py::get_override(this, "on_configure")) {
      f(from_setup(setup.dofs, setup.cycle_time, setup.limits));
    }
  }
  void on_activate(ctl::DofSet dofs, std::span<const State> commanded,
                   const ctl::Signals& signals) noexcept override {
    py::gil_scoped_acquire gil;
    try {
      if (py::function f = py::get_override(this, "on_activate")) {
        f(dofs, states_array(commanded), py::cast(&signals, kRef));
      }
    } catch (py::error_already_set& e) {
      store_pending_error(e);
    }
  }
  void on_deactivate(ctl::DofSet dofs) noexcept override {
    py::gil_scoped_acquire gil;
    try {
      if (py::function f = py::get_override(this, "on_deactivate")) f(dofs);
    } catch (py::error_already_set& e) {
      store_pending_error(e);
    }
  }
  ctl::SubmoduleStatus on_update(const ctl::SubmoduleContext& context, ctl::DofSet owned,
                                 std::span<State> command) noexcept override {
    py::gil_scoped_acquire gil;
    try {
      py::function f = py::get_override(this, "on_update");
      if (!f) {
        for (std::size_t k : owned) mark_failed(k);
        return ctl::SubmoduleStatus::Error;
      }
      py::object r = f(py::cast(&context, kRef), owned, states_view(command));
      return r.is_none() ? ctl::SubmoduleStatus::Working : py::cast<ctl::SubmoduleStatus>(r);
    } catch (py::error_already_set& e) {
      store_pending_error(e);
    } catch (const std::exception&) {
    }
    for (std::size_t k : owned) mark_failed(k);
    return ctl::SubmoduleStatus::Error;
  }
};

// Public access to the protected helpers for Python subclasses.
struct SubmoduleAccess : ctl::Submodule {
  static void finished(ctl::Submodule& s, std::size_t dof, bool value) {
    (s.*static_cast<void (ctl::Submodule::*)(std::size_t, bool)>(&SubmoduleAccess::set_finished))(
        dof, value);
  }
  static void failed(ctl::Submodule& s, std::size_t dof) {
    (s.*(&SubmoduleAccess::mark_failed))(dof);
  }
};

template <class G, std::size_t... I>
std::unique_ptr<G> make_group(const std::vector<ctl::Detector*>& c, const std::string& name,
                              std::index_sequence<I...>) {
  return std::make_unique<G>(std::initializer_list<ctl::Detector*>{c[I]...}, name);
}

// AnyOf / AllOf from Python positional arguments (the C++ constructors take a braced list).
template <class G>
std::unique_ptr<G> make_group(const py::args& children, const std::string& name) {
  std::vector<ctl::Detector*> c;
  for (auto ch : children) c.push_back(ch.cast<ctl::Detector*>());
  switch (c.size()) {
    case 0:
      return make_group<G>(c, name, std::make_index_sequence<0>{});
    case 1:
      return make_group<G>(c, name, std::make_index_sequence<1>{});
    case 2:
      return make_group<G>(c, name, std::make_index_sequence<2>{});
    case 3:
      return make_group<G>(c, name, std::make_index_sequence<3>{});
    case 4:
      return make_group<G>(c, name, std::make_index_sequence<4>{});
    case 5:
      return make_group<G>(c, name, std::make_index_sequence<5>{});
    case 6:
      return make_group<G>(c, name, std::make_index_sequence<6>{});
    case 7:
      return make_group<G>(c, name, std::make_index_sequence<7>{});
    case 8:
      return make_group<G>(c, name, std::make_index_sequence<8>{});
    default:
      throw py::value_error("at most " + std::to_string(ctl::kMaxChildren) + " children, " +
                            std::to_string(c.size()) + " given");
  }
}

void check_dof(std::size_t dof) {
  if (dof >= ctl::kMaxDofs) throw py::index_error("DOF " + std::to_string(dof) + " out of range");
}

// A built-in detector with a Config: Config(**fields) and D(config=None, name=..., **fields).
template <class D, class Bind>
void bind_configured_detector(py::module_& m, const char* name, const char* default_name,
                              const char* doc, Bind fields_of) {
  using Config = typename D::Config;
  py::class_<D, ctl::Detector> cls(m, name, doc);
  py::class_<Config> config(cls, "Config", (std::string("Settings of ") + name + ".").c_str());
  auto fields = std::make_shared<Fields<decltype(config)>>(config);
  fields_of(*fields);
  config.def(py::init([fields](const py::kwargs& kw) {
    Config c;
    fields->apply(c, kw);
    return c;
  }));
  cls.def(py::init([fields](std::optional<Config> c, const std::string& n, const py::kwargs& kw) {
            Config config = c.value_or(Config{});
            fields->apply(config, kw);
            return std::make_unique<D>(config, n);
          }),
          py::arg("config") = py::none(), py::arg("name") = default_name,
          "From a Config and/or its fields as keywords (per-DOF lists; a number for all).");
}

template <class S, class Bind>
void bind_configured_submodule(py::module_& m, const char* name, const char* default_name,
                               const char* doc, Bind fields_of) {
  using Config = typename S::Config;
  py::class_<S, ctl::Submodule> cls(m, name, doc);
  py::class_<Config> config(cls, "Config", (std::string("Settings of ") + name + ".").c_str());
  auto fields = std::make_shared<Fields<decltype(config)>>(config);
  fields_of(*fields);
  config.def(py::init([fields](const py::kwargs& kw) {
    Config c;
    fields->apply(c, kw);
    return c;
  }));
  cls.def(py::init([fields](std::optional<Config> c, const std::string& n, const py::kwargs& kw) {
            Config config = c.value_or(Config{});
            fields->apply(config, kw);
            return std::make_unique<S>(config, n);
          }),
          py::arg("config") = py::none(), py::arg("name") = default_name,
          "From a Config and/or its fields as keywords (per-DOF lists; a number for all).");
  cls.def_property_readonly(
      "config", [](const S& s) { return s.config(); }, "A copy of the settings.");
}

}  // namespace

void bind_control(py::module_& m) {
  m.doc() =
      "Switched control: a Supervisor switches each DOF between submodules (the user's\n"
      "controllers and two OTG backups) and hands DOFs to a backup in the same cycle when a\n"
      "detector fires, with a command continuous in p, v and a. Events come as dicts.\n\n"
      "Python subclasses of Submodule and Detector work for prototyping; they run with the\n"
      "GIL inside Supervisor.update and are not real-time.";

  m.attr("MAX_DOFS") = ctl::kMaxDofs;
  m.attr("MAX_SUBMODULES") = ctl::kMaxSubmodules;
  m.attr("MAX_DETECTORS") = ctl::kMaxDetectors;
  m.attr("MAX_CHILDREN") = ctl::kMaxChildren;
  m.attr("VELOCITY_OTG") = ctl::kVelocityOtg;
  m.attr("POSITION_OTG") = ctl::kPositionOtg;
  m.attr("FIRST_USER_SUBMODULE") = ctl::kFirstUserSubmodule;
  m.attr("NO_SUBMODULE") = ctl::kNoSubmodule;
  py::module_ otg = py::module_::import("steady._steady.otg");
  m.attr("State") = otg.attr("State");
  m.attr("Synchronization") = otg.attr("Synchronization");

  py::enum_<ctl::Channel>(m, "Channel", "Sensor channels of Signals.")
      .value("Force", ctl::Channel::Force, "force/torque along the DOF")
      .value("Distance", ctl::Channel::Distance, "distance to a surface along the DOF")
      .value("Feature", ctl::Channel::Feature, "image-feature error, indexed by feature")
      .value("MeasuredPosition", ctl::Channel::MeasuredPosition, "measured position")
      .value("MeasuredVelocity", ctl::Channel::MeasuredVelocity, "measured velocity")
      .value("Effort", ctl::Channel::Effort, "actuator force/torque driving the DOF");
  py::enum_<ctl::Source>(m, "Source", "A per-DOF scalar a detector watches.")
      .value("Force", ctl::Source::Force)
      .value("Distance", ctl::Source::Distance)
      .value("Feature", ctl::Source::Feature)
      .value("MeasuredPosition", ctl::Source::MeasuredPosition)
      .value("MeasuredVelocity", ctl::Source::MeasuredVelocity)
      .value("Effort", ctl::Source::Effort)
      .value("CommandedPosition", ctl::Source::CommandedPosition)
      .value("CommandedVelocity", ctl::Source::CommandedVelocity)
      .value("CommandedAcceleration", ctl::Source::CommandedAcceleration);
  py::enum_<ctl::Backup>(m, "Backup", "Which backup a detection hands the DOFs to.")
      .value("Velocity", ctl::Backup::Velocity, "velocity OTG to the stop velocity")
      .value("Position", ctl::Backup::Position, "position OTG to the safe pose")
      .value("VelocityThenPosition", ctl::Backup::VelocityThenPosition,
             "stop first, then the safe pose once at rest")
      .value("Default", ctl::Backup::Default, "the supervisor's backup (detector option only)");
  py::enum_<ctl::TakeoverScope>(m, "TakeoverScope", "Which DOFs a detection takes over.")
      .value("Affected", ctl::TakeoverScope::Affected, "only the DOFs the detector fired for")
      .value("All", ctl::TakeoverScope::All, "every DOF");
  py::enum_<ctl::Status>(m, "Status", "What Supervisor.update returns.")
      .value("Ok", ctl::Status::Ok, "command computed; no takeover this cycle")
      .value("TookOver", ctl::Status::TookOver, "command computed; DOFs taken over this cycle")
      .value("ErrorNotActive", ctl::Status::ErrorNotActive, "configure and activate first")
      .value("ErrorCycleTime", ctl::Status::ErrorCycleTime, "dt not positive and finite")
      .value("ErrorSignals", ctl::Status::ErrorSignals, "signals.dofs differs from the DOFs")
      .def("to_string", [](ctl::Status s) { return ctl::to_string(s); });
  py::enum_<ctl::SubmoduleStatus>(m, "SubmoduleStatus", "What a submodule's update returns.")
      .value("Working", ctl::SubmoduleStatus::Working, "commands computed")
      .value("Finished", ctl::SubmoduleStatus::Finished, "every owned DOF reached its set-point")
      .value("Error", ctl::SubmoduleStatus::Error, "a DOF could not be computed (safe stop)");
  py::enum_<ctl::EventKind> kinds(m, "EventKind", "Kinds of events (their 'kind' string).");
  for (auto k : {ctl::EventKind::Detection, ctl::EventKind::Takeover, ctl::EventKind::Escalation,
                 ctl::EventKind::Switch, ctl::EventKind::Release, ctl::EventKind::Reset,
                 ctl::EventKind::PrimitiveStarted, ctl::EventKind::PrimitiveDone,
                 ctl::EventKind::PrimitiveRejected, ctl::EventKind::Guard,
                 ctl::EventKind::LimitsRejected, ctl::EventKind::SubmoduleError}) {
    std::string name = ctl::to_string(k);  // "primitive_started" -> "PrimitiveStarted"
    std::string camel;
    bool up = true;
    for (char c : name) {
      if (c == '_') {
        up = true;
        continue;
      }
      camel += up ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
      up = false;
    }
    kinds.value(camel.c_str(), k);
  }
  kinds.def("to_string", [](ctl::EventKind k) { return ctl::to_string(k); });

  py::class_<ctl::DofSet>(m, "DofSet",
                          "A set of DOF indices (a list, tuple or set converts to it).")
      .def(py::init<>())
      .def(py::init([](py::iterable dofs) { return to_dofset(dofs); }), py::arg("dofs"))
      .def_static("first", &ctl::DofSet::first, py::arg("count"), "The DOFs 0 .. count-1.")
      .def_static("from_bits", &ctl::DofSet::from_bits, py::arg("bits"))
      .def_property_readonly("bits", &ctl::DofSet::bits, "The bit mask.")
      .def("__contains__", &ctl::DofSet::contains)
      .def("__len__", &ctl::DofSet::count)
      .def("__bool__", [](ctl::DofSet s) { return !s.empty(); })
      .def("__iter__", [](ctl::DofSet s) { return py::iter(dof_list(s)); })
      .def("__or__", &ctl::DofSet::operator|)
      .def("__and__", &ctl::DofSet::operator&)
      .def("__sub__", &ctl::DofSet::operator-)
      .def("__eq__", &ctl::DofSet::operator==)
      .def("__eq__", [](ctl::DofSet s, py::iterable o) { return s == to_dofset(o); })
      .def("__hash__", [](ctl::DofSet s) { return s.bits(); })
      .def("tolist", &dof_list, "The DOFs as a sorted list.")
      .def("__repr__", [](ctl::DofSet s) {
        return "DofSet(" + py::repr(dof_list(s)).cast<std::string>() + ")";
      });
  py::implicitly_convertible<py::list, ctl::DofSet>();
  py::implicitly_convertible<py::tuple, ctl::DofSet>();
  py::implicitly_convertible<py::set, ctl::DofSet>();

  py::class_<ctl::MotionLimits>(
      m, "MotionLimits",
      R"doc(Limits of one controlled DOF: the OTG's bounds, upper and lower.

v_min and a_min (negative) default to None: the mirrored -v_max and -a_max. p_min and p_max
are the DOF's workspace (default -inf, +inf: none); with them both backups stop inside.)doc")
      .def(py::init([](double v, double a, double j, std::optional<double> v_min,
                       std::optional<double> a_min, double p_min, double p_max) {
             return ctl::MotionLimits{v, a, j, v_min, a_min, p_min, p_max};
           }),
           py::arg("v_max") = 0.0, py::arg("a_max") = 0.0, py::arg("j_max") = 0.0,
           py::arg("v_min") = py::none(), py::arg("a_min") = py::none(),
           py::arg("p_min") = -std::numeric_limits<double>::infinity(),
           py::arg("p_max") = std::numeric_limits<double>::infinity())
      .def(py::init([](py::tuple t) {
        if (t.size() != 3) throw py::value_error("limits are (v_max, a_max, j_max)");
        return ctl::MotionLimits{t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>()};
      }))
      .def_readwrite("v_max", &ctl::MotionLimits::v_max, "upper velocity limit")
      .def_readwrite("a_max", &ctl::MotionLimits::a_max, "upper acceleration limit")
      .def_readwrite("j_max", &ctl::MotionLimits::j_max, "jerk limit")
      .def_readwrite("v_min", &ctl::MotionLimits::v_min,
                     "lower velocity limit (negative), None: -v_max")
      .def_readwrite("a_min", &ctl::MotionLimits::a_min,
                     "lower acceleration limit (negative), None: -a_max")
      .def_readwrite("p_min", &ctl::MotionLimits::p_min, "lower position bound (-inf: none)")
      .def_readwrite("p_max", &ctl::MotionLimits::p_max, "upper position bound (+inf: none)")
      .def("v_lower", &ctl::MotionLimits::v_lower, "The lower velocity bound in effect.")
      .def("a_lower", &ctl::MotionLimits::a_lower, "The lower acceleration bound in effect.")
      .def("valid", &ctl::MotionLimits::valid,
           "True when every limit is in the generator's range (lower bounds by magnitude) and "
           "p_min <= p_max.")
      .def("__repr__", [](const ctl::MotionLimits& l) {
        std::string r = "MotionLimits(v_max=" + py::repr(py::float_(l.v_max)).cast<std::string>() +
                        ", a_max=" + py::repr(py::float_(l.a_max)).cast<std::string>() +
                        ", j_max=" + py::repr(py::float_(l.j_max)).cast<std::string>();
        if (l.v_min) r += ", v_min=" + py::repr(py::float_(*l.v_min)).cast<std::string>();
        if (l.a_min) r += ", a_min=" + py::repr(py::float_(*l.a_min)).cast<std::string>();
        if (std::isfinite(l.p_min))
          r += ", p_min=" + py::repr(py::float_(l.p_min)).cast<std::string>();
        if (std::isfinite(l.p_max))
          r += ", p_max=" + py::repr(py::float_(l.p_max)).cast<std::string>();
        return r + ")";
      });
  py::implicitly_convertible<py::tuple, ctl::MotionLimits>();

  py::class_<ctl::Setpoint>(m, "Setpoint",
                            "A DOF's set-point: a force, a distance or a target state "
                            "(value = p, velocity, acceleration). A number converts to it.")
      .def(py::init([](double value, double velocity, double acceleration) {
             return ctl::Setpoint{value, velocity, acceleration};
           }),
           py::arg("value") = 0.0, py::arg("velocity") = 0.0, py::arg("acceleration") = 0.0)
      .def_readwrite("value", &ctl::Setpoint::value, "force, distance or target position")
      .def_readwrite("velocity", &ctl::Setpoint::velocity, "target velocity")
      .def_readwrite("acceleration", &ctl::Setpoint::acceleration, "target acceleration")
      .def("__repr__", [](const ctl::Setpoint& s) {
        return "Setpoint(value=" + std::to_string(s.value) +
               ", velocity=" + std::to_string(s.velocity) +
               ", acceleration=" + std::to_string(s.acceleration) + ")";
      });
  py::implicitly_convertible<py::float_, ctl::Setpoint>();
  py::implicitly_convertible<py::int_, ctl::Setpoint>();

  py::class_<ctl::Reading>(m, "Reading", "One sample of one sensor.")
      .def(py::init<>())
      .def_readwrite("value", &ctl::Reading::value)
      .def_readwrite("stamp", &ctl::Reading::stamp, "when the sensor took it [s]")
      .def_readwrite("sequence", &ctl::Reading::sequence, "advanced on every new sample");

  py::class_<ctl::Signals>(m, "Signals", "The sensor readings of one cycle, per channel and DOF.")
      .def(py::init([](std::size_t dofs, std::size_t features) {
             if (dofs > ctl::kMaxDofs || features > ctl::kMaxDofs) {
               throw py::value_error("at most " + std::to_string(ctl::kMaxDofs) + " DOFs");
             }
             ctl::Signals s;
             s.dofs = dofs;
             s.features = features;
             return s;
           }),
           py::arg("dofs") = 0, py::arg("features") = 0)
      .def_readwrite("time", &ctl::Signals::time, "time of this read [s]")
      .def_readwrite("dofs", &ctl::Signals::dofs, "DOFs filled (the supervisor's count)")
      .def_readwrite("features", &ctl::Signals::features, "image features filled")
      .def(
          "sample",
          [](ctl::Signals& s, ctl::Channel c, std::size_t i, double value) {
            check_dof(i);
            s.sample(c, i, value);
          },
          py::arg("channel"), py::arg("index"), py::arg("value"),
          "Stores a new sample: value, stamp = time, sequence advanced.")
      .def(
          "value",
          [](const ctl::Signals& s, ctl::Channel c, std::size_t i) {
            check_dof(i);
            return s.value(c, i);
          },
          py::arg("channel"), py::arg("index"))
      .def(
          "reading",
          [](const ctl::Signals& s, ctl::Channel c, std::size_t i) {
            check_dof(i);
            return s(c, i);
          },
          py::arg("channel"), py::arg("index"), "A copy of one reading.")
      .def(
          "set_reading",
          [](ctl::Signals& s, ctl::Channel c, std::size_t i, const ctl::Reading& r) {
            check_dof(i);
            s(c, i) = r;
          },
          py::arg("channel"), py::arg("index"), py::arg("reading"),
          "Sets a reading as is (stale or stuck sensors in tests).")
      .def(
          "values",
          [](const ctl::Signals& s, ctl::Channel c) {
            std::vector<double> v;
            const std::size_t n = c == ctl::Channel::Feature ? s.features : s.dofs;
            for (std::size_t i = 0; i < n; ++i) v.push_back(s.value(c, i));
            return readonly_array(v.data(), v.size());
          },
          py::arg("channel"), "The values of a channel (dofs, or features for Feature).");

  py::class_<ctl::CycleView>(m, "CycleView",
                             "What detectors and predicates see in one cycle (valid during the "
                             "call only: do not keep it).")
      .def_property_readonly(
          "signals", [](const ctl::CycleView& v) -> const ctl::Signals& { return v.signals; },
          py::return_value_policy::reference_internal, "The signals of this cycle.")
      .def_property_readonly(
          "command", [](const ctl::CycleView& v) { return states_array(v.command); },
          "The last command, (dofs, 3) array of p, v, a (a copy).")
      .def_property_readonly(
          "sigma",
          [](const ctl::CycleView& v) { return std::vector<int>(v.sigma.begin(), v.sigma.end()); },
          "The switching signal per DOF before this cycle's switches.")
      .def_readonly("switched", &ctl::CycleView::switched, "DOFs whose sigma changed last cycle")
      .def_readonly("cycle", &ctl::CycleView::cycle, "Index of this cycle since activation.")
      .def_readonly("time", &ctl::CycleView::time, "Supervisor time of this cycle [s].")
      .def_readonly("dt", &ctl::CycleView::dt, "Cycle time of this update [s].")
      .def_readonly("dofs", &ctl::CycleView::dofs, "DOF count.")
      .def("read", &ctl::CycleView::read, py::arg("source"), py::arg("dof"),
           "The value of a source for a DOF.");

  py::class_<Setup>(m, "Setup", "What configure sees: DOF count, cycle time, limits per DOF.")
      .def(py::init([](std::size_t dofs, double cycle_time, std::vector<ctl::MotionLimits> l) {
             return Setup{dofs, cycle_time, std::move(l)};
           }),
           py::arg("dofs"), py::arg("cycle_time") = 0.001,
           py::arg("limits") = std::vector<ctl::MotionLimits>{})
      .def_readonly("dofs", &Setup::dofs, "DOF count of the system")
      .def_readonly("cycle_time", &Setup::cycle_time, "nominal cycle time [s]")
      .def_readonly("limits", &Setup::limits, "MotionLimits per DOF");

  py::class_<ctl::SubmoduleContext>(m, "SubmoduleContext",
                                    "What a submodule's update sees besides its DOFs "
                                    "(valid during the call only).")
      .def_property_readonly(
          "signals",
          [](const ctl::SubmoduleContext& c) -> const ctl::Signals& { return c.signals; },
          py::return_value_policy::reference_internal, "The signals of this cycle.")
      .def_readonly("time", &ctl::SubmoduleContext::time,
                    "Supervisor time of the command being computed minus dt [s].")
      .def_readonly("dt", &ctl::SubmoduleContext::dt, "Cycle time of this update [s].")
      .def_readonly("cycle", &ctl::SubmoduleContext::cycle, "Index of this cycle.");

  py::class_<ctl::DetectorOutput>(m, "DetectorOutput", "Which DOFs a detector fired for.")
      .def(py::init<>())
      .def_readwrite("fired", &ctl::DetectorOutput::fired, "The DOFs it fired for.")
      .def_property_readonly("value",
                             [](const ctl::DetectorOutput& o) {
                               return readonly_array(o.value.data(), ctl::kMaxDofs);
                             })
      .def_property_readonly(
          "threshold",
          [](const ctl::DetectorOutput& o) {
            return readonly_array(o.threshold.data(), ctl::kMaxDofs);
          },
          "The threshold it crossed, per DOF.")
      .def_property_readonly(
          "reason",
          [](const ctl::DetectorOutput& o) {
            return std::vector<int>(o.reason.begin(), o.reason.end());
          },
          "The detector's reason code per DOF (reason_name explains it).")
      .def(
          "fire",
          [](ctl::DetectorOutput& o, std::size_t dof, double value, double threshold, int reason) {
            check_dof(dof);
            o.fire(dof, value, threshold, static_cast<std::uint8_t>(reason));
          },
          py::arg("dof"), py::arg("value"), py::arg("threshold"), py::arg("reason") = 0,
          "Fires for a DOF with the value that crossed and its threshold.")
      .def("clear", &ctl::DetectorOutput::clear, "Fires for no DOF.");

  // ---- detectors ---------------------------------------------------------------------
  py::class_<ctl::Detector, PyDetector>(m, "Detector", R"doc(
An instability detector. Subclass it in Python to prototype one (not real-time):

    class Spike(Detector):
        def __init__(self):
            super().__init__("spike")
        def on_evaluate(self, view, out):       # view: CycleView, out: DetectorOutput
            if abs(view.signals.value(Channel.Force, 0)) > 50:
                out.fire(0, view.signals.value(Channel.Force, 0), 50.0)

on_configure(setup) and on_reset() may be defined too. Do not keep view or out.
)doc")
      .def(py::init<std::string_view>(), py::arg("name"))
      .def_property_readonly("name", [](const ctl::Detector& d) { return std::string(d.name()); })
      .def(
          "watch", [](ctl::Detector& d, ctl::DofSet s) { d.watch(s); }, py::arg("dofs"),
          "Restricts the detector to these DOFs (before configure; empty: every DOF).")
      .def_property_readonly("dofs", &ctl::Detector::dofs, "The watched DOFs (after configure).")
      .def(
          "configure",
          [](ctl::Detector& d, const Setup& s) {
            d.configure({s.dofs, s.cycle_time, s.limits});
          },
          py::arg("setup"), "Validates (ValueError naming the DOF and the value).")
      .def_property_readonly("configured", &ctl::Detector::configured, "True after configure.")
      .def("reset", &ctl::Detector::reset, "Forgets the history.")
      .def(
          "reason_name",
          [](const ctl::Detector& d, int r) {
            return std::string(d.reason_name(static_cast<std::uint8_t>(r)));
          },
          py::arg("reason"), "What a reason code means ('nan', 'stale', ...).");

  bind_configured_detector<ctl::AmplitudeDetector>(
      m, "AmplitudeDetector", "amplitude",
      "Fires for DOF k when |x_k| > max_k, x a commanded or measured motion variable.",
      [](auto& f) {
        using C = ctl::AmplitudeDetector::Config;
        f.add("source", &C::source, "Source watched.")
            .add("max", &C::max, "Largest tolerated magnitude per DOF (> 0).");
      });
  bind_configured_detector<ctl::FrequencyDetector>(
      m, "FrequencyDetector", "frequency",
      "Fires for DOF k when the part of a signal's spectrum above cutoff exceeds threshold\n"
      "(sliding DFT over the last `window` samples).",
      [](auto& f) {
        using C = ctl::FrequencyDetector::Config;
        f.add("source", &C::source, "Source watched.")
            .add("window", &C::window,
                 "Window length N in samples (4 .. the C++ kMaxFrequencyWindow).")
            .add("cutoff", &C::cutoff,
                 "Frequencies above this are 'high' [Hz]: at least min_cutoff(window, dt).")
            .add("threshold", &C::threshold, "Largest tolerated amplitude per DOF (> 0).");
      });
  m.attr("FrequencyDetector").attr("amplitude") = py::cpp_function(
      [](const ctl::FrequencyDetector& d, std::size_t dof) {
        check_dof(dof);
        return d.amplitude(dof);
      },
      py::is_method(m.attr("FrequencyDetector")), py::arg("dof"),
      "The current high-frequency amplitude of a DOF.");
  m.attr("FrequencyDetector").attr("min_cutoff") = py::staticmethod(py::cpp_function(
      &ctl::FrequencyDetector::min_cutoff, py::arg("window"), py::arg("cycle_time"),
      "The lowest cutoff [Hz] a window of `window` samples at `cycle_time` supports (3 bins)."));
  bind_configured_detector<ctl::MalfunctionDetector>(
      m, "MalfunctionDetector", "malfunction",
      "Sensor malfunction on one channel: nan (reason 1), stale (2), stuck (3), jump (4).\n"
      "An infinite threshold turns its check off.",
      [](auto& f) {
        using C = ctl::MalfunctionDetector::Config;
        f.add("channel", &C::channel, "Channel watched.")
            .add("stale_after", &C::stale_after, "No new sample for longer than this [s].")
            .add("use_stamps", &C::use_stamps, "Also judge staleness by the sample stamps.")
            .add("stuck_after", &C::stuck_after, "Bit-identical samples for longer [s].")
            .add("max_jump", &C::max_jump, "Largest jump between samples per DOF.");
      });
  bind_configured_detector<ctl::SaturationDetector>(
      m, "SaturationDetector", "saturation",
      "Fires when |effort_k| >= fraction * effort_max_k for `cycles` consecutive cycles.",
      [](auto& f) {
        using C = ctl::SaturationDetector::Config;
        f.add("effort_max", &C::effort_max, "Largest actuator effort per DOF (> 0).")
            .add("fraction", &C::fraction, "Share of effort_max that counts as saturated.")
            .add("cycles", &C::cycles, "Consecutive saturated cycles before firing.");
      });
  bind_configured_detector<ctl::SensorRangeDetector>(
      m, "SensorRangeDetector", "sensor_range",
      "Fires when a sensor reading leaves its metering range [lo, hi] (NaN is outside).",
      [](auto& f) {
        using C = ctl::SensorRangeDetector::Config;
        f.add("channel", &C::channel, "Channel watched.")
            .add("lo", &C::lo, "Lower end per DOF.")
            .add("hi", &C::hi, "Upper end per DOF.");
      });
  bind_configured_detector<ctl::SwitchingRateDetector>(
      m, "SwitchingRateDetector", "switching_rate",
      "Fires when more than max_rate * window switches (of sigma, or sign changes of a\n"
      "source) happened within the last window seconds.",
      [](auto& f) {
        using C = ctl::SwitchingRateDetector::Config;
        f.add("source", &C::source, "Watch sign changes of this source; None: sigma.")
            .add("dead_band", &C::dead_band, "Sign changes smaller than this are ignored.")
            .add("window", &C::window, "Sliding window [s].")
            .add("max_rate", &C::max_rate, "Largest tolerated switching frequency [Hz].");
      });
  bind_configured_detector<ctl::WorkspaceDetector>(
      m, "WorkspaceDetector", "workspace",
      "Fires when a DOF's (predicted) position leaves [lo + margin, hi - margin].", [](auto& f) {
        using C = ctl::WorkspaceDetector::Config;
        f.add("source", &C::source, "CommandedPosition or MeasuredPosition.")
            .add("lo", &C::lo, "Lower bound per DOF.")
            .add("hi", &C::hi, "Upper bound per DOF.")
            .add("margin", &C::margin, "Distance kept from the bounds (>= 0).")
            .add("predictive", &C::predictive, "Predict the stopping position.");
      });

  py::class_<ctl::PredicateDetector, ctl::Detector>(
      m, "PredicateDetector",
      "A detector from a callable f(view, dof) returning a bool or (fired, value, threshold),\n"
      "evaluated per watched DOF. A Python callable holds the GIL: not real-time.")
      .def(py::init([](py::function f, const std::string& name) {
             kept_callables().push_back(f);
             PyObject* fn = f.ptr();
             ctl::PredicateDetector::Function function = [fn](const ctl::CycleView& view,
                                                              std::size_t dof) noexcept {
               py::gil_scoped_acquire gil;
               try {
                 py::object r = py::handle(fn)(py::cast(&view, kRef), dof);
                 if (py::isinstance<py::tuple>(r)) {
                   auto t = py::cast<py::tuple>(r);
                   return ctl::PredicateResult{t[0].cast<bool>(), t[1].cast<double>(),
                                               t[2].cast<double>()};
                 }
                 return ctl::PredicateResult{r.cast<bool>(), 0.0, 0.0};
               } catch (py::error_already_set& e) {
                 store_pending_error(e);
               } catch (const std::exception&) {
               }
               return ctl::PredicateResult{};
             };
             return std::make_unique<ctl::PredicateDetector>(function, name);
           }),
           py::arg("function"), py::arg("name") = "predicate");

  // Combinators: the children (positional arguments) are kept alive by the combinator.
  py::class_<ctl::AnyOf, ctl::Detector>(m, "AnyOf",
                                        "AnyOf(*children, name='any_of'): fires for a DOF when "
                                        "any child fires for it (value of the first).")
      .def(py::init([](const py::args& c, const std::string& name) {
             return make_group<ctl::AnyOf>(c, name);
           }),
           py::kw_only(), py::arg("name") = "any_of", py::keep_alive<1, 2>());
  py::class_<ctl::AllOf, ctl::Detector>(m, "AllOf",
                                        "AllOf(*children, name='all_of'): fires for a DOF when "
                                        "every child fires for it (value of the last).")
      .def(py::init([](const py::args& c, const std::string& name) {
             return make_group<ctl::AllOf>(c, name);
           }),
           py::kw_only(), py::arg("name") = "all_of", py::keep_alive<1, 2>());
  py::class_<ctl::NotOf, ctl::Detector>(m, "NotOf",
                                        "Fires for a watched DOF when the child does not.")
      .def(py::init([](ctl::Detector& child, const std::string& name) {
             return std::make_unique<ctl::NotOf>(child, name);
           }),
           py::arg("child"), py::arg("name") = "not", py::keep_alive<1, 2>());
  py::class_<ctl::Persistent, ctl::Detector>(
      m, "Persistent", "Fires for a DOF once the child fired for it `cycles` consecutive cycles.")
      .def(py::init([](ctl::Detector& child, std::size_t cycles, const std::string& name) {
             return std::make_unique<ctl::Persistent>(child, cycles, name);
           }),
           py::arg("child"), py::arg("cycles"), py::arg("name") = "persistent",
           py::keep_alive<1, 2>());
  py::class_<ctl::Hysteresis, ctl::Detector>(
      m, "Hysteresis",
      "On for a DOF after the child fired on_cycles consecutive cycles, off after it was\n"
      "quiet off_cycles consecutive cycles.")
      .def(py::init(
               [](ctl::Detector& child, std::size_t on, std::size_t off, const std::string& name) {
                 return std::make_unique<ctl::Hysteresis>(child, on, off, name);
               }),
           py::arg("child"), py::arg("on_cycles"), py::arg("off_cycles"),
           py::arg("name") = "hysteresis", py::keep_alive<1, 2>());

  // ---- submodules --------------------------------------------------------------------
  py::class_<ctl::Submodule, PySubmodule>(m, "Submodule", R"doc(
A controller that produces the next command (p, v, a) of the DOFs it owns. Subclass it in
Python to prototype one (not real-time):

    class Hold(Submodule):
        def __init__(self):
            super().__init__("hold")
        def on_update(self, context, owned, command):
            for k in owned:                  # command: (dofs, 3) array view, write yours
                command[k] = (self.setpoint(k).value, 0.0, 0.0)
            return SubmoduleStatus.Working   # or None

on_configure(setup), on_activate(dofs, commanded, signals) and on_deactivate(dofs) (the DOFs
that leave it, in the cycle they leave) may be defined too. command is valid during the call
only. set_finished(dof) and mark_failed(dof) report per DOF.
)doc")
      .def(py::init<std::string_view>(), py::arg("name"))
      .def_property_readonly("name", [](const ctl::Submodule& s) { return std::string(s.name()); })
      .def(
          "configure",
          [](ctl::Submodule& s, const Setup& setup) {
            s.configure({setup.dofs, setup.cycle_time, setup.limits});
          },
          py::arg("setup"), "Validates and sizes (ValueError naming the DOF and the value).")
      .def_property_readonly("configured", &ctl::Submodule::configured, "True after configure.")
      .def_property_readonly("dofs", &ctl::Submodule::dofs, "DOF count given at configure.")
      .def_property_readonly("cycle_time", &ctl::Submodule::cycle_time,
                             "Nominal cycle time given at configure [s].")
      .def(
          "setpoint",
          [](const ctl::Submodule& s, std::size_t dof) {
            check_dof(dof);
            return s.setpoint(dof);
          },
          py::arg("dof"), "The set-point of a DOF.")
      .def(
          "set_setpoint",
          [](ctl::Submodule& s, std::size_t dof, const ctl::Setpoint& p) {
            check_dof(dof);
            s.set_setpoint(dof, p);
          },
          py::arg("dof"), py::arg("setpoint"), "Sets the set-point of a DOF.")
      .def(
          "limits",
          [](const ctl::Submodule& s, std::size_t dof) {
            check_dof(dof);
            return s.limits(dof);
          },
          py::arg("dof"), "Limits in use for a DOF.")
      .def(
          "set_limits",
          [](ctl::Submodule& s, std::size_t dof, const ctl::MotionLimits& l) {
            check_dof(dof);
            s.set_limits(dof, l);
          },
          py::arg("dof"), py::arg("limits"), "Limits used from now on for a DOF.")
      .def(
          "configured_limits",
          [](const ctl::Submodule& s, std::size_t dof) {
            check_dof(dof);
            return s.configured_limits(dof);
          },
          py::arg("dof"), "The limits given at configure.")
      .def("restore_limits", &ctl::Submodule::restore_limits, py::arg("dofs"),
           "Restores the limits given at configure.")
      .def_property_readonly("finished", &ctl::Submodule::finished,
                             "DOFs whose motion is complete after the last update.")
      .def_property_readonly("failed", &ctl::Submodule::failed,
                             "DOFs the last update could not compute.")
      .def(
          "set_finished",
          [](ctl::Submodule& s, std::size_t dof, bool value) {
            check_dof(dof);
            SubmoduleAccess::finished(s, dof, value);
          },
          py::arg("dof"), py::arg("finished") = true, "Marks a DOF finished (from on_update).")
      .def(
          "mark_failed",
          [](ctl::Submodule& s, std::size_t dof) {
            check_dof(dof);
            SubmoduleAccess::failed(s, dof);
          },
          py::arg("dof"), "Marks a DOF failed: the supervisor hands it to a backup.");

  bind_configured_submodule<ctl::ForceControl>(
      m, "ForceControl", "force_control",
      "Force control as an admittance: a_des = gain (F_set - F) - damping v, jerk-limited.",
      [](auto& f) {
        using C = ctl::ForceControl::Config;
        f.add("gain", &C::gain, "Admittance gain per DOF [(m/s^2)/N].")
            .add("damping", &C::damping, "Velocity damping per DOF [1/s].");
      });
  bind_configured_submodule<ctl::DistanceControl>(
      m, "DistanceControl", "distance_control",
      "Distance control: v_des = gain direction (d - d_set), jerk-limited.", [](auto& f) {
        using C = ctl::DistanceControl::Config;
        f.add("gain", &C::gain, "Proportional gain per DOF [1/s].")
            .add("direction", &C::direction, "+1 or -1 per DOF.");
      });
  bind_configured_submodule<ctl::VisualServo>(
      m, "VisualServo", "visual_servo", "Image-based visual servoing: v_des = -gain pinv(L) e.",
      [](auto& f) {
        using C = ctl::VisualServo::Config;
        f.add("features", &C::features, "Number of image features m.")
            .add("interaction", &C::interaction,
                 "L, row-major m x dofs, flat; all zero means identity.")
            .add("gain", &C::gain, "Convergence gain [1/s].");
      });

  py::class_<ctl::OtgSubmodule, ctl::Submodule>(m, "OtgSubmodule",
                                                "A submodule driven by the trajectory generator.")
      .def_property_readonly("interface", &ctl::OtgSubmodule::interface,
                             "The OTG interface it drives (Position or Velocity).")
      .def_property_readonly("synchronization", &ctl::OtgSubmodule::synchronization,
                             "Synchronization of its generator.")
      .def("set_synchronization", &ctl::OtgSubmodule::set_synchronization, py::arg("value"),
           "Takes effect at the next configure.")
      .def_property_readonly("last_result", &ctl::OtgSubmodule::last_result,
                             "The generator's result in the last update.")
      .def_property_readonly("last_error", &ctl::OtgSubmodule::last_error,
                             "Details of the generator's last error.")
      .def_property_readonly("duration", &ctl::OtgSubmodule::duration,
                             "Duration of the trajectory being followed [s].")
      .def_property_readonly("time", &ctl::OtgSubmodule::time, "Time since it started [s].");
  py::class_<ctl::VelocityOtg, ctl::OtgSubmodule>(
      m, "VelocityOtg", "The velocity backup: to the set-point velocity with a = 0.")
      .def(py::init([](otg::Synchronization s, const std::string& name) {
             return std::make_unique<ctl::VelocityOtg>(s, name);
           }),
           py::arg("synchronization") = otg::Synchronization::None,
           py::arg("name") = "velocity_otg");
  py::class_<ctl::PositionOtg, ctl::OtgSubmodule>(
      m, "PositionOtg", "The position backup: to the safe pose, DOFs arriving together.")
      .def(py::init([](otg::Synchronization s, const std::string& name) {
             return std::make_unique<ctl::PositionOtg>(s, name);
           }),
           py::arg("synchronization") = otg::Synchronization::Time,
           py::arg("name") = "position_otg");
  py::class_<ctl::TrajectoryFollower, ctl::OtgSubmodule>(
      m, "TrajectoryFollower", "Ordinary motion to a target pose (set-point = target state).")
      .def(py::init([](otg::Synchronization s, const std::string& name) {
             return std::make_unique<ctl::TrajectoryFollower>(s, name);
           }),
           py::arg("synchronization") = otg::Synchronization::Time, py::arg("name") = "trajectory");

  // ---- primitives --------------------------------------------------------------------
  py::class_<ctl::Primitive>(m, "Primitive", R"doc(
A manipulation primitive: per DOF a submodule and its set-point, and a stop condition
(max_duration [s], when_finished, predicate(view) -> bool; the first that holds ends it).
)doc")
      .def(py::init([](const std::string& name) {
             ctl::Primitive p;
             p.name.assign(name);
             return p;
           }),
           py::arg("name") = "")
      .def_property(
          "name", [](const ctl::Primitive& p) { return std::string(p.name.view()); },
          [](ctl::Primitive& p, const std::string& n) { p.name.assign(n); })
      .def_readonly("dofs", &ctl::Primitive::dofs, "The DOFs it assigns.")
      .def(
          "assign",
          [](ctl::Primitive& p, std::size_t dof, int submodule,
             const ctl::Setpoint& setpoint) -> ctl::Primitive& {
            check_dof(dof);
            return p.assign(dof, static_cast<ctl::SubmoduleId>(submodule), setpoint);
          },
          py::arg("dof"), py::arg("submodule"), py::arg("setpoint") = ctl::Setpoint{},
          py::return_value_policy::reference_internal,
          "Adds a DOF driven by submodule (an id from add_submodule) towards setpoint; "
          "returns self.")
      .def(
          "task",
          [](const ctl::Primitive& p, std::size_t dof) {
            check_dof(dof);
            return py::make_tuple(static_cast<int>(p.tasks[dof].submodule), p.tasks[dof].setpoint);
          },
          py::arg("dof"), "(submodule id, setpoint) of a DOF.")
      .def_property(
          "max_duration", [](const ctl::Primitive& p) { return p.stop.max_duration; },
          [](ctl::Primitive& p, double v) { p.stop.max_duration = v; },
          "Stop after this time since the start [s] (inf: no limit).")
      .def_property(
          "when_finished", [](const ctl::Primitive& p) { return p.stop.when_finished; },
          [](ctl::Primitive& p, bool v) { p.stop.when_finished = v; },
          "Stop when every DOF is reported finished.")
      .def_property(
          "predicate", [](const ctl::Primitive& p) { return static_cast<bool>(p.stop.predicate); },
          [](ctl::Primitive& p, py::object f) {
            if (f.is_none()) {
              p.stop.predicate = {};
              return;
            }
            kept_callables().push_back(f);
            PyObject* fn = f.ptr();
            p.stop.predicate = [fn](const ctl::CycleView& view) noexcept {
              py::gil_scoped_acquire gil;
              try {
                return py::handle(fn)(py::cast(&view, kRef)).cast<bool>();
              } catch (py::error_already_set& e) {
                store_pending_error(e);
              } catch (const std::exception&) {
              }
              return false;
            };
          },
          "Stop when predicate(view) is true (set a callable, None to clear; reads back a bool).");

  // ---- the supervisor ----------------------------------------------------------------
  py::class_<ctl::SupervisorConfig> config(m, "SupervisorConfig",
                                           "How the supervisor is configured (fields below).");
  auto fields = std::make_shared<Fields<decltype(config)>>(config);
  using SC = ctl::SupervisorConfig;
  fields->add("dofs", &SC::dofs, "DOF count (1 .. MAX_DOFS).")
      .add("cycle_time", &SC::cycle_time, "Nominal cycle time [s].")
      .add(
          "limits",
          [](const SC& c) {
            return std::vector<ctl::MotionLimits>(c.limits.begin(), c.limits.begin() + c.dofs);
          },
          [](SC& c, py::handle v) {
            std::size_t k = 0;
            for (auto item : py::cast<py::iterable>(v)) {
              check_dof(k);
              c.limits[k++] =
                  py::isinstance<py::tuple>(item)
                      ? py::cast<ctl::MotionLimits>(py::module_::import("steady._steady.control")
                                                        .attr("MotionLimits")(item))
                      : py::cast<ctl::MotionLimits>(item);
            }
          },
          "Limits per DOF: MotionLimits or (v_max, a_max, j_max) tuples (reads the first dofs).")
      .add("backup", &SC::backup, "Backup a detection hands the DOFs to.")
      .add("scope", &SC::scope, "Which DOFs a detection takes over.")
      .add("latch", &SC::latch, "Keep taken-over DOFs on the backup until reset().")
      .add("stop_velocity", &SC::stop_velocity, "Target velocity of the velocity OTG per DOF.")
      .add("safe_position", &SC::safe_position, "Safe pose of the position OTG per DOF.")
      .add("safe_velocity", &SC::safe_velocity, "Velocity at the safe pose per DOF.")
      .add("safe_acceleration", &SC::safe_acceleration, "Acceleration at the safe pose per DOF.")
      .add("velocity_synchronization", &SC::velocity_synchronization, "Of the velocity OTG.")
      .add("position_synchronization", &SC::position_synchronization, "Of the position OTG.")
      .add("guard_factor", &SC::guard_factor,
           "A command with |da| > guard_factor j_max dt is replaced by a takeover.");
  config.def(py::init([fields](const py::kwargs& kw) {
    SC c;
    fields->apply(c, kw);
    return c;
  }));

  py::class_<ctl::Supervisor>(m, "Supervisor", R"doc(
The supervisor of the switched system.

    add_submodule / add_detector   register (before configure; kept alive by the supervisor)
    configure(config)              validate and size (ValueError naming the DOF and value)
    activate(states, signals)      seed the command; every DOF held by the velocity OTG
    push_primitive(p)              the task layer
    update(signals, dt)            one cycle: detectors -> switching -> submodules -> Status
    drain_events()                 the events since the last drain, as dicts
)doc")
      .def(py::init<>())
      .def(
          "add_submodule",
          [](ctl::Supervisor& s, ctl::Submodule& sub) {
            return static_cast<int>(s.add_submodule(sub));
          },
          py::arg("submodule"), py::keep_alive<1, 2>(), "Registers a submodule; returns its id.")
      .def(
          "add_detector",
          [](ctl::Supervisor& s, ctl::Detector& d, ctl::Backup backup, bool takes_over) {
            return static_cast<int>(s.add_detector(d, {backup, takes_over}));
          },
          py::arg("detector"), py::arg("backup") = ctl::Backup::Default,
          py::arg("takes_over") = true, py::keep_alive<1, 2>(),
          "Registers a top-level detector (takes_over=False: it only reports); returns its id.")
      .def("configure", &ctl::Supervisor::configure, py::arg("config"),
           "Validates the configuration and configures every submodule and detector;\n"
           "ValueError naming the DOF and the value.")
      .def_property_readonly("config", &ctl::Supervisor::config, "A copy of the configuration.")
      .def(
          "activate",
          [](ctl::Supervisor& s, py::handle states, const ctl::Signals& signals) {
            const std::vector<State> st = to_states(states);
            const bool ok = s.activate(st, signals);
            raise_pending_error();
            return ok;
          },
          py::arg("states"), py::arg("signals"),
          "Seeds the command (State list or (dofs, 3) array); False when not configured or "
          "of the wrong size.")
      .def_property_readonly("active", &ctl::Supervisor::active, "True once activated.")
      .def("push_primitive", &ctl::Supervisor::push_primitive, py::arg("primitive"),
           "Queues a primitive; False when the queue is full.")
      .def("clear_primitives", &ctl::Supervisor::clear_primitives,
           "Drops the queued primitives (the running one keeps running).")
      .def_property_readonly("primitive_running", &ctl::Supervisor::primitive_running,
                             "True while a primitive runs.")
      .def("reset", &ctl::Supervisor::reset, "Clears the latch.")
      .def(
          "set_safe_pose",
          [](ctl::Supervisor& s, std::size_t dof, const ctl::Setpoint& pose) {
            check_dof(dof);
            s.set_safe_pose(dof, pose);
          },
          py::arg("dof"), py::arg("pose"), "Sets the safe pose of the position OTG from now on.")
      .def(
          "update",
          [](ctl::Supervisor& s, const ctl::Signals& signals, double dt) {
            const ctl::Status status = s.update(signals, dt);
            raise_pending_error();  // from a Python submodule or detector
            return status;
          },
          py::arg("signals"), py::arg("dt"), "One cycle; returns a Status.")
      .def_property_readonly("dofs", &ctl::Supervisor::dofs, "The configured DOF count.")
      .def_property_readonly(
          "command", [](const ctl::Supervisor& s) { return states_array(s.command()); },
          "This cycle's command: (dofs, 3) array of p, v, a.")
      .def(
          "command_state",
          [](const ctl::Supervisor& s, std::size_t dof) {
            if (dof >= s.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
            return s.command()[dof];
          },
          py::arg("dof"), "This cycle's command of one DOF as a State.")
      .def_property_readonly(
          "sigma",
          [](const ctl::Supervisor& s) {
            return std::vector<int>(s.sigma().begin(), s.sigma().end());
          },
          "The switching signal (submodule id) per DOF.")
      .def(
          "active_submodule_name",
          [](const ctl::Supervisor& s, std::size_t dof) {
            if (dof >= s.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
            return std::string(s.active_submodule_name(dof));
          },
          py::arg("dof"), "Name of the submodule driving a DOF.")
      .def(
          "submodule",
          [](ctl::Supervisor& s, int id) -> ctl::Submodule& {
            if (id < 0 || static_cast<std::size_t>(id) >= s.submodule_count()) {
              throw py::index_error("no submodule " + std::to_string(id));
            }
            return s.submodule(static_cast<ctl::SubmoduleId>(id));
          },
          py::arg("id"), py::return_value_policy::reference_internal,
          "The submodule of an id (the value of sigma).")
      .def_property_readonly("submodule_count", &ctl::Supervisor::submodule_count,
                             "Submodules, the two backups included.")
      .def_property_readonly("velocity_otg", &ctl::Supervisor::velocity_otg,
                             py::return_value_policy::reference_internal,
                             "The built-in velocity backup (id VELOCITY_OTG).")
      .def_property_readonly("position_otg", &ctl::Supervisor::position_otg,
                             py::return_value_policy::reference_internal,
                             "The built-in position backup (id POSITION_OTG).")
      .def_property_readonly("taken_over", &ctl::Supervisor::taken_over,
                             "DOFs on a backup because of a detection.")
      .def_property_readonly("last_takeover", &ctl::Supervisor::last_takeover,
                             "DOFs taken over in the last update.")
      .def_property_readonly("last_switched", &ctl::Supervisor::last_switched,
                             "DOFs whose sigma changed in the last update.")
      .def(
          "detector_output",
          [](const ctl::Supervisor& s, int id) {
            if (id < 0 || static_cast<std::size_t>(id) >= s.detector_count()) {
              throw py::index_error("no detector " + std::to_string(id));
            }
            return s.detector_output(static_cast<ctl::DetectorId>(id));
          },
          py::arg("id"), "A copy of what a detector reported in the last update.")
      .def_property_readonly("detector_count", &ctl::Supervisor::detector_count,
                             "Top-level detectors.")
      .def_property_readonly("cycle", &ctl::Supervisor::cycle, "Updates since activation.")
      .def_property_readonly("time", &ctl::Supervisor::time,
                             "Supervisor time [s]: the time of the command.")
      .def(
          "drain_events",
          [](ctl::Supervisor& s) {
            py::list out;
            ctl::Event e;
            while (s.events().pop(e)) out.append(event_dict(e));
            return out;
          },
          "Pops the waiting events, as dicts (cycle, time, kind, dofs, detector, reason, "
          "value, threshold, from, to).");

  // ---- one-cycle motion steps ---------------------------------------------------------
  m.def("step_toward_acceleration", &ctl::step_toward_acceleration, py::arg("state"),
        py::arg("a_des"), py::arg("limits"), py::arg("dt"),
        "One jerk-limited cycle towards the desired acceleration.");
  m.def("step_toward_velocity", &ctl::step_toward_velocity, py::arg("state"), py::arg("v_des"),
        py::arg("limits"), py::arg("dt"), "One jerk-limited cycle towards the desired velocity.");
  m.def("stopping_distance",
        py::overload_cast<double, double, double, double>(&ctl::stopping_distance), py::arg("v"),
        py::arg("a"), py::arg("a_max"), py::arg("j_max"),
        "Signed distance of the time-optimal jerk-limited stop from (v, a).");
  m.def("stopping_distance",
        py::overload_cast<double, double, const ctl::MotionLimits&>(&ctl::stopping_distance),
        py::arg("v"), py::arg("a"), py::arg("limits"),
        "The same with asymmetric limits: forward the stop decelerates with a_min, back with "
        "a_max.");
}

}  // namespace steady::python
