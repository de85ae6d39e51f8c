// steady-sim: runs a scenario on the simulated arm and writes its logs and figures.
//
//   steady-sim run SCENARIO --out DIR [--supervisor on|off] [--seed N] [--no-figures]
//                 [--video [--fps F]]
//
// DIR receives log.csv, events.jsonl, run.json (the summary as data), summary.txt and, unless
// --no-figures, the figures (PNG and SVG) drawn by plot_sim.py with /usr/bin/python3. With
// --video also video.mp4 (the arm rendered off-screen at F frames per simulated second, 30 by
// default) and keyframes.png (a strip of six of its frames); rendering happens between
// cycles and is not part of the summary's timing.

#include <malloc.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "steady/sim/cartesian.hpp"
#include "steady/sim/log.hpp"
#include "steady/sim/scenario.hpp"
#include "steady/sim/simulation.hpp"
#include "steady/sim/video.hpp"

namespace {

namespace fs = std::filesystem;
using steady::sim::format_number;

std::string json_array(const std::array<double, 6>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) {
    s += (i ? ", " : "") + (std::isfinite(v[i]) ? format_number(v[i]) : std::string("null"));
  }
  return s + "]";
}

std::string json_opt(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? format_number(*v) : "null";
}

// What the plotting script needs besides the log: names, limits, poses and the key times.
void write_run_json(const fs::path& path, const steady::sim::Simulation& sim,
                    const steady::sim::RunSummary& s) {
  const steady::sim::Scenario& sc = sim.scenario();
  std::ofstream out(path);
  out << "{\n  \"scenario\": \"" << sc.name << "\",\n  \"description\": \"";
  for (char c : sc.description) out << (c == '"' || c == '\\' ? ' ' : (c == '\n' ? ' ' : c));
  out << "\",\n  \"seed\": " << s.seed
      << ",\n  \"supervisor\": " << (s.supervisor ? "true" : "false")
      << ",\n  \"cycle_time\": " << format_number(sc.cycle_time)
      << ",\n  \"v_max\": " << json_array(sc.max_velocity)
      << ",\n  \"a_max\": " << json_array(sc.max_acceleration)
      << ",\n  \"j_max\": " << json_array(sc.max_jerk)
      << ",\n  \"start_pose\": " << json_array(sim.start_pose())
      << ",\n  \"safe_pose\": " << json_array(sim.safe_pose()) << ",\n  \"position_backup\": "
      << (sc.backup.strategy != steady::control::Backup::Velocity ? "true" : "false")
      << ",\n  \"detection_time\": " << json_opt(s.detection_time) << ",\n  \"detector\": \""
      << s.detector << "\",\n  \"takeover_time\": " << json_opt(s.takeover_time)
      << ",\n  \"backup\": \"" << s.backup
      << "\",\n  \"takeover_a_max\": " << json_array(s.takeover_a_max)
      << ",\n  \"takeover_scale\": " << format_number(s.takeover_scale)
      << ",\n  \"rest_time\": " << json_opt(s.rest_time) << ",\n  \"rest_time_dof\": [";
  for (std::size_t k = 0; k < s.rest_time_dof.size(); ++k) {
    out << (k ? ", " : "") << json_opt(s.rest_time_dof[k]);
  }
  out << "],\n  \"rest_spread\": " << format_number(s.rest_spread)
      << ",\n  \"arrival\": " << json_opt(s.arrival) << ",\n  \"arrival_time\": [";
  for (std::size_t k = 0; k < s.arrival_time.size(); ++k) {
    out << (k ? ", " : "") << json_opt(s.arrival_time[k]);
  }
  out << "],\n  \"simulated\": " << format_number(s.simulated)
      << ",\n  \"wall_seconds\": " << format_number(s.wall_seconds) << "\n}\n";
}

std::string find_plot_script() {
  if (const char* env = std::getenv("STEADY_SIM_PLOT_SCRIPT")) return env;
  const fs::path installed = fs::path(STEADY_SIM_PLOT_SCRIPT_INSTALLED);
  if (fs::exists(installed)) return installed.string();
  return STEADY_SIM_PLOT_SCRIPT_SOURCE;
}

std::string quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// What the video's frames say: the run, the time, and what controls the arm.
struct Caption {
  std::string top;
  std::string bottom;
};

Caption caption(const steady::sim::Simulation& sim, bool supervisor) {
  char time[64];
  std::snprintf(time, sizeof(time), "t = %.3f s", sim.time());
  Caption c{sim.scenario().name + "  " + time,
            std::string("supervisor ") + (supervisor ? "on" : "off") + ": "};
  const steady::sim::SimEvent* takeover = nullptr;
  const steady::sim::SimEvent* detection = nullptr;
  for (const steady::sim::SimEvent& e : sim.events()) {
    if (e.kind == "detection" && detection == nullptr) detection = &e;
    if ((e.kind == "takeover" || e.kind == "guard") && takeover == nullptr) takeover = &e;
  }
  char at[96];
  if (takeover != nullptr) {
    std::snprintf(at, sizeof(at), "%s since %.3f s", takeover->to.c_str(), takeover->time);
    c.bottom += at;
  } else if (detection != nullptr) {
    std::snprintf(at, sizeof(at), "sensor-guided; '%s' reported at %.3f s",
                  detection->detector.c_str(), detection->time);
    c.bottom += at;
  } else {
    c.bottom += "sensor-guided";
  }
  return c;
}

// The key frames of the strip: the start, halfway to the takeover, the takeover, halfway
// through the stop, the end of the stop, the end (evenly spaced without a takeover).
std::vector<double> key_times(const steady::sim::RunSummary& s) {
  const double end = s.simulated;
  if (!s.takeover_time) return {0.0, end / 5, 2 * end / 5, 3 * end / 5, 4 * end / 5, end};
  const double t = *s.takeover_time;
  const double done =
      s.rest_time ? *s.rest_time : (s.arrival ? *s.arrival : std::min(end, t + 0.5));
  return {0.0, t / 2, t, (t + done) / 2, done, end};
}

int run(const std::string& scenario_path, const std::string& out_dir, bool supervisor,
        std::optional<std::uint64_t> seed, bool figures, bool video, double fps) {
  const steady::sim::Scenario scenario = steady::sim::load_scenario(scenario_path);
  steady::sim::RunOptions options;
  options.supervisor = supervisor;
  options.seed = seed;
  const fs::path dir(out_dir);
  fs::create_directories(dir);

  // Wall-clock time is measured for the report only; nothing in the run depends on it. It
  // counts the simulation's cycles, not the rendering between them.
  auto t0 = std::chrono::steady_clock::now();
  steady::sim::Simulation sim(scenario, options);
  double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::unique_ptr<steady::sim::OffscreenRenderer> renderer;
  std::unique_ptr<steady::sim::VideoEncoder> encoder;
  std::vector<steady::sim::Frame> thumbnails;  // every video frame at half size
  std::vector<double> frame_times;
  if (video) {
    renderer = std::make_unique<steady::sim::OffscreenRenderer>(sim.plant().model().get());
    encoder = std::make_unique<steady::sim::VideoEncoder>(
        (dir / "video.mp4").string(), renderer->width(), renderer->height(), fps);
  }
  steady::sim::Frame frame;
  std::size_t frames = 0;
  for (bool more = true; more;) {
    // A frame whenever the simulated time has reached the next frame's time.
    if (video && sim.time() + 1e-9 >= static_cast<double>(frames) / fps) {
      const Caption c = caption(sim, supervisor);
      renderer->render(sim.plant().data(), c.top, c.bottom, frame);
      encoder->add(frame);
      thumbnails.push_back(steady::sim::downscaled(frame, 2));
      frame_times.push_back(sim.time());
      ++frames;
    }
    t0 = std::chrono::steady_clock::now();
    more = sim.step();
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  steady::sim::RunSummary summary = sim.summary();
  summary.wall_seconds = wall;
  if (video) {
    const Caption c = caption(sim, supervisor);
    renderer->render(sim.plant().data(), c.top, c.bottom, frame);
    encoder->add(frame);
    thumbnails.push_back(steady::sim::downscaled(frame, 2));
    frame_times.push_back(sim.time());
    encoder->finish();
    std::vector<steady::sim::Frame> keys;
    for (double t : key_times(summary)) {
      std::size_t best = 0;
      for (std::size_t i = 1; i < frame_times.size(); ++i) {
        if (std::abs(frame_times[i] - t) < std::abs(frame_times[best] - t)) best = i;
      }
      keys.push_back(thumbnails[best]);
    }
    steady::sim::write_strip_png((dir / "keyframes.png").string(), keys);
    std::cout << "video      " << encoder->frames() << " frames of " << renderer->width() << "x"
              << renderer->height() << " at " << fps << " fps: " << (dir / "video.mp4").string()
              << ", keyframes.png\n";
  }

  {
    std::ofstream csv(dir / "log.csv");
    steady::sim::write_csv(csv, sim.records(), sim.submodule_names());
  }
  {
    std::ofstream events(dir / "events.jsonl");
    steady::sim::write_events(events, sim.events());
  }
  write_run_json(dir / "run.json", sim, summary);
  const std::string text = steady::sim::format_summary(summary);
  {
    std::ofstream txt(dir / "summary.txt");
    txt << text;
  }
  std::cout << text << std::flush;

  if (figures && scenario.figures) {
    const std::string python = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd =
        "MPLBACKEND=Agg " + python + " " + quoted(find_plot_script()) + " " + quoted(dir.string());
    if (std::system(cmd.c_str()) != 0) {
      std::cerr << "steady-sim: the figures could not be drawn (" << cmd << ")\n";
      return 3;
    }
  }
  std::cout << "wrote " << (dir / "log.csv").string() << ", events.jsonl, run.json, summary.txt"
            << (figures && scenario.figures ? " and the figures" : "") << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // MuJoCo's model compiler allocates and frees two 3.2 MB mjData blocks before the run makes
  // its own. Served from the heap and kept there (not fresh mmaps), the run's block reuses
  // their pages: some 780 page faults, a quarter of a run's start-up CPU (25 -> 18 ms).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{"steady-sim: the simulated six-joint arm and the paper's experiments"};
  app.require_subcommand(1);
  CLI::App* run_cmd = app.add_subcommand("run", "run a scenario file and write its logs");
  std::string scenario, out_dir, supervisor = "on";
  std::uint64_t seed = 0;
  bool no_figures = false;
  run_cmd->add_option("scenario", scenario, "scenario file (YAML)")->required();
  run_cmd->add_option("--out", out_dir, "output folder")->required();
  run_cmd->add_option("--supervisor", supervisor, "on: detectors take over; off: they only report")
      ->check(CLI::IsMember({"on", "off"}));
  CLI::Option* seed_opt = run_cmd->add_option("--seed", seed, "random seed (default: the file's)");
  run_cmd->add_flag("--no-figures", no_figures, "skip the figures");
  bool video = false;
  double fps = 30.0;
  run_cmd->add_flag("--video", video, "render the arm off-screen: video.mp4 and keyframes.png");
  run_cmd->add_option("--fps", fps, "video frames per simulated second")
      ->check(CLI::Range(1.0, 1000.0));
  CLI11_PARSE(app, argc, argv);

  try {
    std::optional<std::uint64_t> s;
    if (seed_opt->count() > 0) s = seed;
    return run(scenario, out_dir, supervisor == "on", s, !no_figures, video, fps);
  } catch (const std::exception& e) {
    std::cerr << "steady-sim: " << e.what() << "\n";
    return 2;
  }
}
