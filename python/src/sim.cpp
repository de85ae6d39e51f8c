// steady.sim (C++ part): one run of a scenario, with the GIL released while it runs.
//
//   (scenario file | scenario text) => Simulation::run => (log columns, events, summary)
//
// The log columns are read back from the exact text log.csv gets (write_csv), so that the
// arrays equal the file; steady/sim.py writes the files and draws the figures.

#include <chrono>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "common.hpp"
#include "steady/sim/log.hpp"
#include "steady/sim/scenario.hpp"
#include "steady/sim/simulation.hpp"

namespace steady::python {
namespace {

namespace sim = steady::sim;

py::list opt_list(const std::array<std::optional<double>, sim::kCartesianDofs>& v) {
  py::list out;
  for (const auto& x : v) out.append(x ? py::object(py::float_(*x)) : py::object(py::none()));
  return out;
}
py::object opt(const std::optional<double>& v) {
  return v ? py::object(py::float_(*v)) : py::object(py::none());
}
template <class A>
py::list list_of(const A& a) {
  py::list out;
  for (auto x : a) out.append(x);
  return out;
}
py::list joints(const sim::JointVector& v) {
  py::list out;
  for (Eigen::Index j = 0; j < v.size(); ++j) out.append(v[j]);
  return out;
}

// log.csv text => {column: array}: numbers as float64, submodule names as str.
py::dict columns_of(const std::string& csv, py::list& names) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string name;
    while (std::getline(h, name, ',')) header.push_back(name);
  }
  std::vector<std::vector<std::string>> cells(header.size());
  while (std::getline(in, line)) {
    std::size_t start = 0;
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::size_t end = line.find(',', start);
      cells[c].push_back(line.substr(start, end == std::string::npos ? end : end - start));
      start = end == std::string::npos ? line.size() : end + 1;
    }
  }
  py::dict out;
  py::module_ np = py::module_::import("numpy");
  for (std::size_t c = 0; c < header.size(); ++c) {
    names.append(header[c]);
    const std::vector<std::string>& col = cells[c];
    std::vector<double> values(col.size());
    bool numeric = true;
    for (std::size_t i = 0; i < col.size() && numeric; ++i) {
      char* end = nullptr;
      values[i] = std::strtod(col[i].c_str(), &end);
      numeric = !col[i].empty() && end == col[i].c_str() + col[i].size();
    }
    if (numeric) {
      py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
      std::copy(values.begin(), values.end(), a.mutable_data());
      out[py::str(header[c])] = a;
    } else {
      out[py::str(header[c])] = np.attr("array")(py::cast(col));
    }
  }
  return out;
}

py::dict event_dict(const sim::SimEvent& e) {
  py::dict d;
  d["time"] = e.time;
  d["cycle"] = e.cycle;
  d["kind"] = e.kind;
  d["detector"] = e.detector;
  d["dofs"] = py::cast(e.dofs);
  d["value"] = e.value;
  d["threshold"] = e.threshold;
  d["reason"] = e.reason;
  d["from"] = e.from;
  d["to"] = e.to;
  return d;
}

// The summary as data: what run.json holds (plot_sim.py reads it) and the rest of RunSummary.
py::dict summary_dict(const sim::Simulation& s, const sim::RunSummary& r) {
  const sim::Scenario& sc = s.scenario();
  py::dict d;
  d["scenario"] = sc.name;
  d["description"] = sc.description;
  d["seed"] = r.seed;
  d["supervisor"] = r.supervisor;
  d["cycle_time"] = sc.cycle_time;
  d["v_max"] = list_of(sc.max_velocity);
  d["a_max"] = list_of(sc.max_acceleration);
  d["j_max"] = list_of(sc.max_jerk);
  d["start_pose"] = list_of(s.start_pose());
  d["safe_pose"] = list_of(s.safe_pose());
  d["position_backup"] = sc.backup.strategy != control::Backup::Velocity;
  d["detection_time"] = opt(r.detection_time);
  d["detector"] = r.detector;
  d["takeover_time"] = opt(r.takeover_time);
  d["backup"] = r.backup;
  d["takeover_a_max"] = list_of(r.takeover_a_max);
  d["takeover_scale"] = r.takeover_scale;
  d["rest_time"] = opt(r.rest_time);
  d["rest_time_dof"] = opt_list(r.rest_time_dof);
  d["rest_spread"] = r.rest_spread;
  d["arrival"] = opt(r.arrival);
  d["arrival_time"] = opt_list(r.arrival_time);
  d["simulated"] = r.simulated;
  d["wall_seconds"] = r.wall_seconds;
  // Beyond run.json.
  d["detection_dofs"] = py::cast(r.detection_dofs);
  d["detection_value"] = r.detection_value;
  d["detection_threshold"] = r.detection_threshold;
  d["takeover_limiting_joint"] = r.takeover_limiting_joint;
  d["arrival_spread"] = r.arrival_spread;
  d["safe_pose_error"] = r.safe_pose_error;
  d["peak_v"] = list_of(r.peak_v);
  d["peak_a"] = list_of(r.peak_a);
  d["peak_jerk"] = list_of(r.peak_jerk);
  d["final_measured_speed"] = list_of(r.final_measured_speed);
  d["peak_torque_ratio"] = joints(r.peak_torque_ratio);
  d["saturated_cycles_after_takeover"] = r.saturated_cycles_after_takeover;
  d["ik_events"] = r.ik_events;
  d["events"] = r.events;
  d["figures"] = sc.figures;
  return d;
}

}  // namespace

void bind_sim(py::module_& m) {
  m.doc() = "The simulated six-joint arm (MuJoCo); use steady.sim.run.";
  m.def(
      "_run",
      [](const std::string& path, const std::optional<std::string>& text, const std::string& folder,
         bool supervisor, std::optional<std::uint64_t> seed) {
        sim::Scenario scenario =
            text ? sim::parse_scenario(*text, path, folder) : sim::load_scenario(path);
        sim::RunOptions options;
        options.supervisor = supervisor;
        options.seed = seed;
        std::string csv, events_text, summary_text;
        std::vector<sim::SimEvent> events;
        std::optional<sim::Simulation> run;
        sim::RunSummary summary;
        {
          py::gil_scoped_release release;  // the whole run, without Python
          const auto t0 = std::chrono::steady_clock::now();
          run.emplace(scenario, options);
          run->run();
          const auto t1 = std::chrono::steady_clock::now();
          summary = run->summary();
          summary.wall_seconds = std::chrono::duration<double>(t1 - t0).count();
          std::ostringstream c, e;
          sim::write_csv(c, run->records(), run->submodule_names());
          sim::write_events(e, run->events());
          csv = c.str();
          events_text = e.str();
          summary_text = sim::format_summary(summary);
          events = run->events();
        }
        py::list names;
        py::dict log = columns_of(csv, names);
        py::list event_list;
        for (const sim::SimEvent& e : events) event_list.append(event_dict(e));
        py::dict out;
        out["log"] = log;
        out["columns"] = names;
        out["events"] = event_list;
        out["summary"] = summary_dict(*run, summary);
        out["summary_text"] = summary_text;
        out["log_csv"] = py::bytes(csv);
        out["events_jsonl"] = py::bytes(events_text);
        out["submodule_names"] = py::cast(run->submodule_names());
        return out;
      },
      py::arg("path"), py::arg("text"), py::arg("folder"), py::arg("supervisor"), py::arg("seed"));
#ifdef STEADY_PLOT_SIM_SOURCE
  m.attr("_PLOT_SCRIPT_SOURCE") = STEADY_PLOT_SIM_SOURCE;
#endif
  py::register_exception<sim::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
}

}  // namespace steady::python
