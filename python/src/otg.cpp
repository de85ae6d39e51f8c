// steady.otg: the trajectory generator with a run-time DOF count (Generator<kDynamicDofs>).
//
//   InputParameters(dofs, **fields)  => Generator.update(input, output) => Result (per cycle)
//                                    => Generator.calculate(input)      => Trajectory (or raises)
//   Trajectory.at_time(t | array)    => (p, v, a): one call for any number of times

#include "steady/otg/otg.hpp"

#include <time.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common.hpp"

namespace steady::python {
namespace {

using otg::kDynamicDofs;
using Input = otg::InputParameters<kDynamicDofs>;
using Output = otg::OutputParameters<kDynamicDofs>;
using Generator = otg::Generator<kDynamicDofs>;
using Trajectory = otg::Trajectory<kDynamicDofs>;

// steady.otg.InputError (a ValueError) with .result, .dof and .value.
py::object& input_error_type() {
  static py::object type;
  return type;
}

[[noreturn]] void raise_input_error(const otg::ErrorInfo& error, otg::Result code) {
  const std::string message = error.message[0] != '\0' ? error.message : otg::to_string(code);
  py::object e = input_error_type()(message);
  e.attr("result") = py::cast(code);
  e.attr("dof") = error.dof;
  e.attr("value") = error.value;
  PyErr_SetObject(input_error_type().ptr(), e.ptr());
  throw py::error_already_set();
}

std::size_t checked_dof(const Trajectory& t, std::size_t dof) {
  if (dof >= t.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
  return dof;
}

py::tuple state_tuple(const otg::State& s) { return py::make_tuple(s.p, s.v, s.a); }

std::string state_repr(const otg::State& s) {
  return "State(p=" + py::repr(py::float_(s.p)).cast<std::string>() +
         ", v=" + py::repr(py::float_(s.v)).cast<std::string>() +
         ", a=" + py::repr(py::float_(s.a)).cast<std::string>() + ")";
}

// Samples every DOF at every time: p, v, a of shape times.shape + (dofs,), or times.shape for
// one DOF. Each DOF keeps a cursor, so increasing times cost one segment step each; any order
// gives Profile::at(t) bit for bit.
py::tuple sample(const Trajectory& traj, py::handle times, std::optional<std::size_t> dof) {
  const std::size_t dofs = traj.dofs();
  if (dof && *dof >= dofs) {
    throw py::index_error("DOF " + std::to_string(*dof) + " of a trajectory with " +
                          std::to_string(dofs) + " DOFs");
  }
  auto t = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(times);
  if (!t) throw py::type_error("times must be a number or an array of numbers");
  const bool scalar = t.ndim() == 0;
  const std::size_t n = static_cast<std::size_t>(t.size());
  const std::size_t first = dof ? *dof : 0, last = dof ? *dof + 1 : dofs;
  const std::size_t width = last - first;

  std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
  if (!dof) shape.push_back(static_cast<py::ssize_t>(dofs));
  py::array_t<double> p(shape), v(shape), a(shape);
  const double* tp = t.data();
  double* pp = p.mutable_data();
  double* vp = v.mutable_data();
  double* ap = a.mutable_data();
  std::vector<otg::Profile::Cursor> cursors(width);
  {
    py::gil_scoped_release release;
    if (width == 1) {  // one DOF: its profile and cursor held in the loop
      const otg::Profile& profile = traj.profile(first);
      otg::Profile::Cursor& cursor = cursors[0];
      for (std::size_t i = 0; i < n; ++i) {
        const otg::State s = profile.at(tp[i], cursor);
        pp[i] = s.p;
        vp[i] = s.v;
        ap[i] = s.a;
      }
    } else {
      // Time by time, so that the outputs are written in order (one pass over memory).
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t col = 0; col < width; ++col) {
          const otg::State s = traj.at_time(first + col, tp[i], cursors[col]);
          pp[i * width + col] = s.p;
          vp[i * width + col] = s.v;
          ap[i * width + col] = s.a;
        }
      }
    }
  }
  if (scalar && dof) {
    return py::make_tuple(p.attr("item")(), v.attr("item")(), a.attr("item")());
  }
  return py::make_tuple(p, v, a);
}

}  // namespace

void bind_otg(py::module_& m) {
  m.doc() =
      "The on-line trajectory generator: time-optimal jerk-limited motion of several DOFs\n"
      "from any state to a target state, within one control cycle.\n\n"
      "Per cycle: Generator.update(input, output) returns a Result (errors as codes, no\n"
      "exception). Offline: Generator.calculate(input) or calculate(input) returns a\n"
      "Trajectory, or raises InputError (a ValueError) naming the DOF and the value.";

  input_error_type() = py::reinterpret_steal<py::object>(
      PyErr_NewExceptionWithDoc("steady.otg.InputError",
                                "Bad input to a throwing call (calculate): a ValueError with\n"
                                ".result (Result), .dof (int, -1 for none) and .value (float).",
                                PyExc_ValueError, nullptr));
  m.attr("InputError") = input_error_type();

  py::enum_<otg::Interface>(m, "Interface", "Which target a DOF is driven to.")
      .value("Position", otg::Interface::Position, "reach the target p with the target v and a")
      .value("Velocity", otg::Interface::Velocity,
             "reach the target v and a; the position is free and max_velocity unused");
  py::enum_<otg::Synchronization> sync(m, "Synchronization", "How the DOFs' durations relate.");
  sync.value("Time", otg::Synchronization::Time, "every enabled DOF arrives together")
      .value("Phase", otg::Synchronization::Phase,
             "one straight line in DOF space where the states allow it, else Time")
      // "None" is a keyword of Python: Synchronization.None_ (the string "none" works too).
      .value("None_", otg::Synchronization::None, "every DOF takes its own minimum duration")
      .value("TimeIfNecessary", otg::Synchronization::TimeIfNecessary,
             "Time, except for a DOF whose target v and a are zero: its own minimum duration");
  py::enum_<otg::DurationDiscretization>(m, "DurationDiscretization",
                                         "Whether the duration is any real or whole cycles.")
      .value("Continuous", otg::DurationDiscretization::Continuous,
             "the smallest feasible duration")
      .value("Discrete", otg::DurationDiscretization::Discrete,
             "the smallest feasible integer multiple of cycle_time");

  py::enum_<otg::Result> result(m, "Result",
                                "What a calculation or an update returns; errors are negative.");
  result.value("ErrorPositionLimits", otg::Result::ErrorPositionLimits,
               "no motion inside the position limits reaches the target");
  result.value("Working", otg::Result::Working, "the trajectory is being followed")
      .value("Finished", otg::Result::Finished, "the target state is reached")
      .value("ErrorNonFinite", otg::Result::ErrorNonFinite, "NaN or Inf in the input")
      .value("ErrorNegativeLimit", otg::Result::ErrorNegativeLimit,
             "a limit below zero (or a min limit above zero)")
      .value("ErrorZeroLimit", otg::Result::ErrorZeroLimit, "a zero limit where motion needs it")
      .value("ErrorTargetOutsideLimits", otg::Result::ErrorTargetOutsideLimits,
             "target velocity or acceleration outside the limits")
      .value("ErrorTargetUnreachable", otg::Result::ErrorTargetUnreachable,
             "no motion within the limits arrives in the target state")
      .value("ErrorSizeMismatch", otg::Result::ErrorSizeMismatch,
             "input arrays of different lengths")
      .value("ErrorCapacity", otg::Result::ErrorCapacity,
             "more DOFs than the generator was built for")
      .value("ErrorInvalidCycleTime", otg::Result::ErrorInvalidCycleTime,
             "cycle time not positive and finite")
      .value("ErrorDurationTooLong", otg::Result::ErrorDurationTooLong,
             "the motion would last longer than the supported range")
      .value("ErrorNumerical", otg::Result::ErrorNumerical,
             "no valid profile found (a solver defect; please report)")
      .value("ErrorOutOfRange", otg::Result::ErrorOutOfRange,
             "a limit or state beyond the supported magnitudes")
      .def_property_readonly(
          "is_error", [](otg::Result r) { return otg::is_error(r); }, "True for every error code.")
      .def(
          "to_string", [](otg::Result r) { return otg::to_string(r); },
          "The stable lower-case name used by the CLI and the batch JSON ('error_zero_limit').");
  m.def(
      "is_error", [](otg::Result r) { return otg::is_error(r); }, py::arg("result"),
      "True for every error code.");
  m.def(
      "to_string", [](otg::Result r) { return otg::to_string(r); }, py::arg("result"),
      "The stable lower-case name of a result ('working', 'error_zero_limit', ...).");
  m.attr("MAX_DURATION") = otg::kMaxDuration;

  py::class_<otg::State>(m, "State", "Position, velocity and acceleration of one DOF.")
      .def(py::init([](double p, double v, double a) {
             return otg::State{p, v, a};
           }),
           py::arg("p") = 0.0, py::arg("v") = 0.0, py::arg("a") = 0.0)
      .def_readwrite("p", &otg::State::p, "position")
      .def_readwrite("v", &otg::State::v, "velocity")
      .def_readwrite("a", &otg::State::a, "acceleration")
      .def("__iter__", [](const otg::State& s) { return py::iter(state_tuple(s)); })
      .def("__eq__", [](const otg::State& x,
                        const otg::State& y) { return x.p == y.p && x.v == y.v && x.a == y.a; })
      .def("__repr__", &state_repr);
  m.def(
      "integrate",
      [](const otg::State& s, double jerk, double t) { return otg::integrate(s, jerk, t); },
      py::arg("state"), py::arg("jerk"), py::arg("t"),
      "Exact integration of a constant jerk over time t from state.");

  py::class_<otg::ErrorInfo>(m, "ErrorInfo", "Details of the last error of a generator.")
      .def_readonly("code", &otg::ErrorInfo::code, "the Result")
      .def_readonly("dof", &otg::ErrorInfo::dof, "the DOF at fault, or -1")
      .def_readonly("value", &otg::ErrorInfo::value, "the offending value")
      .def_property_readonly(
          "message", [](const otg::ErrorInfo& e) { return std::string(e.message); },
          "a readable message naming the DOF and the value")
      .def("__repr__", [](const otg::ErrorInfo& e) {
        return std::string("ErrorInfo(") + otg::to_string(e.code) +
               ", dof=" + std::to_string(e.dof) + ", message='" + e.message + "')";
      });

  // ---- the input: one line per field ---------------------------------------------------
  py::class_<Input> input(m, "InputParameters", R"doc(
What the generator is asked, per DOF as lists or numpy arrays.

InputParameters(dofs=None, **fields): every field below is also a keyword; dofs may be left
out when current_position is given. Per-DOF fields read as read-only numpy arrays (copies):
assign the whole field to change it (input.target_position = [1.0, 2.0]). interface and
enabled also take one value for every DOF; enum fields also take their names as strings.
)doc");
  auto fields = std::make_shared<Fields<decltype(input)>>(input);
  fields->add("current_position", &Input::current_position, "Current position per DOF.")
      .add("current_velocity", &Input::current_velocity, "Current velocity per DOF.")
      .add("current_acceleration", &Input::current_acceleration, "Current acceleration per DOF.")
      .add("target_position", &Input::target_position, "Target position per DOF.")
      .add("target_velocity", &Input::target_velocity, "Target velocity per DOF.")
      .add("target_acceleration", &Input::target_acceleration, "Target acceleration per DOF.")
      .add("max_velocity", &Input::max_velocity, "Velocity limit per DOF (> 0).")
      .add("max_acceleration", &Input::max_acceleration, "Acceleration limit per DOF (> 0).")
      .add("max_jerk", &Input::max_jerk, "Jerk limit per DOF (> 0).")
      .add("min_velocity", &Input::min_velocity,
           "Lower velocity bound per DOF (<= 0), or None for -max_velocity.")
      .add("min_acceleration", &Input::min_acceleration,
           "Lower acceleration bound per DOF (< 0), or None for -max_acceleration.")
      .add("min_position", &Input::min_position, "Lower position limit per DOF, or None.")
      .add("max_position", &Input::max_position, "Upper position limit per DOF, or None.")
      .add("enabled", &Input::enabled,
           "Selection per DOF: a disabled DOF keeps its state, integrated with zero jerk.")
      .add("interface", &Input::interface, "Interface per DOF (or one for all).")
      .add("synchronization", &Input::synchronization, "Synchronization of the DOFs.")
      .add("per_dof_synchronization", &Input::per_dof_synchronization,
           "One synchronization per DOF instead of synchronization for all, or None.")
      .add("minimum_duration", &Input::minimum_duration,
           "The duration is the smallest feasible one at or above this [s], or None.")
      .add("duration_discretization", &Input::duration_discretization,
           "Continuous, or Discrete: the duration a multiple of the generator's cycle_time.");
  input
      .def(py::init([fields](std::optional<std::size_t> dofs, const py::kwargs& kwargs) {
             if (!dofs) {
               if (!kwargs.contains("current_position")) {
                 throw py::type_error("InputParameters needs dofs or current_position");
               }
               dofs = static_cast<std::size_t>(
                   as_vector(kwargs["current_position"], "current_position").size());
             }
             Input in(*dofs);
             fields->apply(in, kwargs);
             return in;
           }),
           py::arg("dofs") = py::none())
      .def_property_readonly("dofs", &Input::dofs, "Number of DOFs (of current_position).")
      .def(
          "copy", [](const Input& in) { return Input(in); }, "A copy of the input.")
      .def("__copy__", [](const Input& in) { return Input(in); })
      .def("__deepcopy__", [](const Input& in, py::handle) { return Input(in); })
      .def("__eq__", [](const Input& x, const Input& y) { return x == y; })
      .def("__repr__", [](py::handle self) {
        return "InputParameters(dofs=" + py::str(self.attr("dofs")).cast<std::string>() +
               ", target_position=" +
               py::repr(self.attr("target_position").attr("tolist")()).cast<std::string>() + ")";
      });

  // ---- profiles and trajectories ------------------------------------------------------
  py::class_<otg::PositionExtrema>(m, "PositionExtrema",
                                   "Smallest and largest position of a DOF and when.")
      .def_readonly("p_min", &otg::PositionExtrema::p_min, "smallest position")
      .def_readonly("t_min", &otg::PositionExtrema::t_min, "when it occurs [s]")
      .def_readonly("p_max", &otg::PositionExtrema::p_max, "largest position")
      .def_readonly("t_max", &otg::PositionExtrema::t_max, "when it occurs [s]")
      .def("__repr__", [](const otg::PositionExtrema& e) {
        return "PositionExtrema(p_min=" + std::to_string(e.p_min) +
               ", t_min=" + std::to_string(e.t_min) + ", p_max=" + std::to_string(e.p_max) +
               ", t_max=" + std::to_string(e.t_max) + ")";
      });

  py::class_<otg::Profile>(m, "Profile",
                           "The motion of one DOF: a start state and constant-jerk segments.")
      .def_property_readonly("start", &otg::Profile::start, "State at t = 0.")
      .def_property_readonly(
          "segments",
          [](const otg::Profile& p) {
            py::list out;
            for (const otg::Segment& s : p) out.append(py::make_tuple(s.duration, s.jerk));
            return out;
          },
          "The segments as (duration, jerk) tuples, the brake's first.")
      .def_property_readonly(
          "steps",
          [](const otg::Profile& p) {
            py::list out;
            for (std::size_t i = 0; i <= p.size(); ++i) {
              if (const otg::Step* st = p.step_at(i)) {
                out.append(py::make_tuple(
                    i, st->a, st->sets_v ? py::object(py::float_(st->v)) : py::object(py::none())));
              }
            }
            return out;
          },
          "Steps of an unbounded-jerk (or acceleration) DOF: (segment, a, v or None) at that\n"
          "segment's start (segment == len(profile): at the end).")
      .def_property_readonly("brake_size", &otg::Profile::brake_size,
                             "How many leading segments are the brake pre-profile.")
      .def_property_readonly("duration", &otg::Profile::duration, "Sum of the segment durations.")
      .def(
          "at", [](const otg::Profile& p, double t) { return p.at(t); }, py::arg("t"),
          "State at time t >= 0 (after the end: zero jerk).")
      .def("final_state", &otg::Profile::final_state, "State after the last segment.")
      .def("position_extrema", &otg::Profile::position_extrema,
           "Smallest and largest position over [0, duration].")
      .def("__len__", &otg::Profile::size);

  py::class_<Trajectory>(m, "Trajectory", R"doc(
The computed motion of every DOF: a profile per DOF and the common duration.

at_time(t) samples it: t a number gives (p, v, a) as arrays of shape (dofs,); t an array of
any shape gives arrays of shape t.shape + (dofs,), in one call without a Python loop (the GIL
is released). With dof=k, only that DOF (shape t.shape, floats for a number).
)doc")
      .def_property_readonly("duration", &Trajectory::duration, "Time until every DOF arrived [s].")
      .def_property_readonly("dofs", &Trajectory::dofs, "Number of DOFs.")
      .def(
          "at_time",
          [](const Trajectory& t, py::handle times, std::optional<std::size_t> dof) {
            return sample(t, times, dof);
          },
          py::arg("t"), py::arg("dof") = py::none(),
          "States at time(s) t since the start: (p, v, a) (see the class doc).")
      .def(
          "profile",
          [](const Trajectory& t, std::size_t dof) {
            if (dof >= t.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
            return t.profile(dof);
          },
          py::arg("dof"), "A copy of one DOF's profile.")
      .def(
          "position_extrema",
          [](const Trajectory& t, std::optional<std::size_t> dof) -> py::object {
            if (dof) return py::cast(t.position_extrema(checked_dof(t, *dof)));
            py::list out;
            for (std::size_t k = 0; k < t.dofs(); ++k) out.append(t.position_extrema(k));
            return py::object(out);
          },
          py::arg("dof") = py::none(),
          "Position extrema over [0, duration] of one DOF, or a list of every DOF's.")
      .def(
          "first_time_at_position",
          [](const Trajectory& t, std::size_t dof, double position) {
            return t.first_time_at_position(checked_dof(t, dof), position);
          },
          py::arg("dof"), py::arg("position"),
          "The first time in [0, duration] a DOF is at a position, or None if never.")
      .def(
          "jerk_at",
          [](const Trajectory& t, std::size_t dof, double time) {
            return t.jerk_at(checked_dof(t, dof), time);
          },
          py::arg("dof"), py::arg("t"), "The jerk of a DOF at time t.")
      .def(
          "segment_index",
          [](const Trajectory& t, std::size_t dof, double time) {
            return t.segment_index(checked_dof(t, dof), time);
          },
          py::arg("dof"), py::arg("t"),
          "Index of the segment of a DOF's profile at time t (its size once it holds after "
          "its end).")
      .def(
          "minimum_duration",
          [](const Trajectory& t, std::size_t dof) {
            if (dof >= t.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
            return t.minimum_duration(dof);
          },
          py::arg("dof"), "The shortest duration this DOF alone could reach [s].")
      .def(
          "feasible_durations",
          [](Trajectory& t, std::size_t dof) {
            if (dof >= t.dofs()) throw py::index_error("no DOF " + std::to_string(dof));
            otg::FeasibleDurations out;
            otg::ErrorInfo error;
            const otg::Result r = otg::feasible_durations(t.mutable_problems()[dof], out, error);
            if (otg::is_error(r)) raise_input_error(error, r);
            py::list intervals;
            for (std::size_t i = 0; i < out.size(); ++i) {
              intervals.append(py::make_tuple(out[i].lo, out[i].hi));
            }
            return intervals;
          },
          py::arg("dof"),
          "The durations this DOF can reach exactly, as sorted (lo, hi) intervals; the last\n"
          "has hi = inf, the gaps between them are the blocked intervals.");

  py::class_<Output>(m, "OutputParameters", "What the generator answers each cycle.")
      .def(py::init<std::size_t>(), py::arg("dofs"))
      .def_property_readonly(
          "new_position",
          [](const Output& o) { return Convert<std::vector<double>>::get(o.new_position); },
          "Commanded position for the next cycle, per DOF (a read-only copy).")
      .def_property_readonly(
          "new_velocity",
          [](const Output& o) { return Convert<std::vector<double>>::get(o.new_velocity); },
          "Commanded velocity for the next cycle, per DOF.")
      .def_property_readonly(
          "new_acceleration",
          [](const Output& o) { return Convert<std::vector<double>>::get(o.new_acceleration); },
          "Commanded acceleration for the next cycle, per DOF.")
      .def_property_readonly(
          "trajectory", [](const Output& o) { return o.trajectory; },
          "A copy of the trajectory being followed.")
      .def_readonly("time", &Output::time, "Time since the trajectory started [s].")
      .def_readonly("new_calculation", &Output::new_calculation,
                    "True when this cycle recomputed the trajectory.")
      .def_readonly("calculation_duration_us", &Output::calculation_duration_us,
                    "Wall-clock time of this cycle's calculation [us] (0 when only sampled).")
      .def_property_readonly("duration", &Output::duration, "Duration of the trajectory [s].")
      .def("pass_to_input", &Output::pass_to_input, py::arg("input"),
           "Feeds the new state back as the input's current state (the control-loop step).");

  py::class_<Generator>(m, "Generator", R"doc(
The on-line trajectory generator for a given number of DOFs.

update(input, output) is one control cycle: an unchanged input only samples the stored
trajectory, a changed one recomputes it. It returns a Result and never raises for bad input
(error holds the details), as in C++. calculate(input) is one calculation: it returns the
Trajectory or raises InputError (a ValueError) naming the DOF and the value. cycle_time [s]
is required: the time each update advances by, and the unit of discrete durations.
)doc")
      .def(py::init<std::size_t, double>(), py::arg("dofs"), py::arg("cycle_time"))
      .def_property_readonly("dofs", &Generator::dofs, "Number of DOFs.")
      .def_property("cycle_time", &Generator::cycle_time, &Generator::set_cycle_time,
                    "The cycle time [s]: what each update advances by (settable).")
      .def("update", &Generator::update, py::arg("input"), py::arg("output"),
           "One control cycle; returns Working, Finished or an error code.")
      .def(
          "calculate",
          [](Generator& g, const Input& in, Trajectory* out) -> py::object {
            std::optional<Trajectory> local;
            if (out == nullptr) {
              local.emplace(g.dofs());
              out = &*local;
            } else if (out->dofs() != g.dofs()) {
              throw py::value_error("the trajectory has " + std::to_string(out->dofs()) +
                                    " DOFs, the generator " + std::to_string(g.dofs()));
            }
            const otg::Result r = g.calculate(in, *out);
            if (otg::is_error(r)) raise_input_error(g.error(), r);
            return local ? py::cast(std::move(*local)) : py::none();
          },
          py::arg("input"), py::arg("out") = nullptr,
          "Plans the motion; returns a Trajectory (or fills out and returns None).\n"
          "Raises InputError (ValueError) on bad input.")
      .def(
          "calculate_result",
          [](Generator& g, const Input& in, Trajectory& out) { return g.calculate(in, out); },
          py::arg("input"), py::arg("out"),
          "The non-throwing calculate: fills out, returns the Result (error has the details).")
      .def("reset", &Generator::reset,
           "Forgets the stored trajectory: the next update calculates from its input even when\n"
           "it is unchanged, and its time starts at 0 again.")
      .def_property_readonly("error", &Generator::error, "Details of the last error.");

  m.def(
      "calculate",
      [](const Input& in, double cycle_time) {
        Generator g(in.dofs(), cycle_time);
        Trajectory out(in.dofs());
        const otg::Result r = g.calculate(in, out);
        if (otg::is_error(r)) raise_input_error(g.error(), r);
        return out;
      },
      py::arg("input"), py::arg("cycle_time"),
      "Plans the motion of input (a generator of its size and cycle_time [s], the unit of\n"
      "discrete durations); raises InputError on bad input.");

  // Timing helpers for bench/python_bindings.py: n calculations of input in C++ [ns of this
  // thread's CPU time each, so that other processes on the machine count less], and a call
  // with calculate's arguments that does nothing (the binding's own cost).
  m.def(
      "_cpp_calculate_ns",
      [](const Input& in, std::size_t n) {
        Generator g(in.dofs(), 0.001);
        Trajectory out(in.dofs());
        py::gil_scoped_release release;
        timespec t0{}, t1{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
        for (std::size_t i = 0; i < n; ++i) g.calculate(in, out);
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
        const double ns = (static_cast<double>(t1.tv_sec - t0.tv_sec) * 1e9 +
                           static_cast<double>(t1.tv_nsec - t0.tv_nsec));
        return ns / static_cast<double>(n);
      },
      py::arg("input"), py::arg("n"));
  m.def(
      "_noop_calculate", [](Generator&, const Input&, Trajectory*) { return py::none(); },
      py::arg("generator"), py::arg("input"), py::arg("out") = nullptr);
}

}  // namespace steady::python
