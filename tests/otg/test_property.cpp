// Seeded random property tests of the OTG over its whole input domain: 1, 3, 6 and 7 DOFs
// (compile-time counts) and 1..7 (run-time count); position, velocity and mixed interfaces;
// time, phase and no synchronization; starts inside and outside the limits (|v0| > v_max,
// |a0| > a_max, unavoidable overshoot); non-zero reachable targets; asymmetric limits;
// disabled DOFs; magnitudes from 1e-4 to 1e6; edge states (EdgeStates: at, and within
// rounding of, every bound and the start, with its own expected errors and bounds; issue 17).
// Every trajectory goes through the independent checker (checker.hpp); beyond it, per case:
//   * no error: every generated problem is valid and its duration is within range;
//   * each DOF's minimum duration equals that DOF planned alone (every 8th case);
//   * time/phase synchronization picks the smallest common duration: when it is longer than
//     the largest minimum, some DOF must be unable to reach the durations in between (checked
//     with the feasibility probe of test_util.hpp);
//   * phase synchronization of collinear in-limit states moves on a straight line.
// Case i of a test uses std::mt19937_64 seeded with case_seed(test seed, i), a mix of both, so
// that a failure is reproducible: it is printed with its seed, index and the full input as a
// batch-format JSON line (`steady-otg batch` reads it; add it to
// data/property_regressions.jsonl to keep it). Seeds a few apart draw different cases (with
// seed + i they drew the same ones, shifted).
//
// Count: `--count N` or STEADY_PROPERTY_COUNT=N is the total number of trajectories over all
// property tests of the run (each test takes its share, see kTests), default kDefaultCount.
// `--seed S` (STEADY_PROPERTY_SEED) shifts every test's seed; `--jobs J`
// (STEADY_PROPERTY_JOBS) runs J threads per test; `--dump FILE` (STEADY_PROPERTY_DUMP)
// appends every failing case to FILE as a JSON line; `--show K` prints the first K.
//
// CI:        ctest --test-dir build -L property -j2          (kDefaultCount trajectories)
// Campaign:  1e8 trajectories, about 20 min on 2 cores (Release; measured ~23 µs per case):
//            build/tests/otg/steady_otg_test_property --count 100000000 --jobs 2
//            or STEADY_PROPERTY_COUNT=100000000 ctest --test-dir build -L property -j2
//            --timeout 100000

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <random>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "steady/otg/generator.hpp"
#include "test_util.hpp"

namespace steady::otg::testing {
namespace {

constexpr std::uint64_t kDefaultCount = 2'000'000;

struct Config {
  std::uint64_t count = kDefaultCount;
  std::uint64_t seed = 0;
  unsigned jobs = 1;
  int show = 8;
  std::string dump;  // file that receives every failing case as a JSON line
};
Config g_config;

// ---------------------------------------------------------------------------------------
// Random problems.

using Rng = std::mt19937_64;

// The seed of case i of a test with base seed s: s + (i + 1) times the golden ratio's 64-bit
// fraction, through SplitMix64's finalizer (a bijection). Two pairs (s, i) collide only when
// s1 - s2 = 0x9E37...7C15 (i2 - i1) modulo 2^64, and for index differences up to 1e9 that
// product is at least 1.2e10 away from zero (checked by enumeration): seeds closer than that,
// as all of these are, never draw the same case.
std::uint64_t case_seed(std::uint64_t s, std::uint64_t i) {
  std::uint64_t z = s + 0x9E3779B97F4A7C15ull * (i + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double uniform(Rng& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}
bool chance(Rng& rng, double p) { return uniform(rng, 0.0, 1.0) < p; }
double log_uniform(Rng& rng, double lo_exp, double hi_exp) {
  return std::pow(10.0, uniform(rng, lo_exp, hi_exp));
}
double normal(Rng& rng, double sigma) { return std::normal_distribution<double>(0.0, sigma)(rng); }

enum class Magnitude { Normal, Scaled, Extreme, Discrete };
const char* name(Magnitude m) {
  switch (m) {
    case Magnitude::Normal:
      return "normal";
    case Magnitude::Scaled:
      return "scaled";
    case Magnitude::Extreme:
      return "extreme";
    case Magnitude::Discrete:
      return "discrete";
  }
  return "?";
}

enum class Start { Inside, VelocityOut, AccelerationOut, BothOut, Overshoot, Rest };
const char* name(Start s) {
  switch (s) {
    case Start::Inside:
      return "inside";
    case Start::VelocityOut:
      return "v-out";
    case Start::AccelerationOut:
      return "a-out";
    case Start::BothOut:
      return "va-out";
    case Start::Overshoot:
      return "overshoot";
    case Start::Rest:
      return "rest";
  }
  return "?";
}

struct Case {
  std::vector<DofProblem> problems;
  Synchronization sync = Synchronization::Time;
  Magnitude magnitude = Magnitude::Normal;
  bool collinear = false;  // generated on one straight line (phase test)
  std::string category;    // for the failure statistics
};

/// A rough upper estimate of a DOF's duration, to keep random problems within the supported
/// range (durations up to 1e6 s): generous sums of the brake, stop, travel and final change.
double duration_estimate(const DofProblem& d) {
  const Limits& l = d.limits;
  const double a = std::min(l.a_max, -l.a_min), j = l.j_max;
  const double v = std::min(l.v_max, -l.v_min);
  // The speed the motion can reach: the current one plus what the acceleration adds until
  // the jerk has brought it down (a brake from |a0| > a_max included).
  const double a0 = std::abs(d.current.a);
  const double v_peak = std::abs(d.current.v) + a0 * a0 / (2 * j) + a0 * a / j;
  double t = (a0 + std::abs(d.target.a) + 2 * a) / j + (v_peak + std::abs(d.target.v)) / a;
  if (d.interface == Interface::Position) {
    const double stop = v_peak * v_peak / a + v_peak * (a0 + a) / j;
    t += (std::abs(d.target.p - d.current.p) + stop) / v + 2 * v / a;
  }
  return t;
}

/// Limits and state of one DOF in "normal" units (order one), by start category.
void random_dof(Rng& rng, DofProblem& d, Start start, bool asymmetric) {
  Limits& l = d.limits;
  l.v_max = uniform(rng, 0.1, 10.0);
  l.a_max = uniform(rng, 0.1, 10.0);
  l.j_max = uniform(rng, 0.1, 10.0);
  l.v_min = asymmetric ? -uniform(rng, 0.1, 10.0) : -l.v_max;
  l.a_min = asymmetric ? -uniform(rng, 0.1, 10.0) : -l.a_max;
  const double j = l.j_max;
  const bool position = d.interface == Interface::Position;

  // Target: af inside the bounds (sometimes on one), vf with vf -/+ af^2/(2j) inside the
  // velocity bounds (position interface), sometimes on a bound.
  double af = 0.0, vf = 0.0;
  if (chance(rng, 0.6)) {
    af =
        chance(rng, 0.05) ? (chance(rng, 0.5) ? l.a_max : l.a_min) : uniform(rng, l.a_min, l.a_max);
  }
  if (position) {
    const double reach = std::sqrt(j * (l.v_max - l.v_min) / 2.0) * 0.999;
    af = std::clamp(af, -reach, reach);
    const double h = af * af / (2 * j);
    const double lo = l.v_min + (af > 0 ? h : 0.0), hi = l.v_max - (af < 0 ? h : 0.0);
    if (chance(rng, 0.6)) {
      vf = chance(rng, 0.05) ? (chance(rng, 0.5) ? lo : hi) : uniform(rng, lo, hi);
    } else {
      vf = std::clamp(0.0, lo, hi);
    }
  } else {
    vf = chance(rng, 0.7) ? normal(rng, 3.0) : 0.0;
  }
  d.target = {normal(rng, 4.0), vf, af};
  d.current.p = normal(rng, 4.0);

  // Current state.
  auto inside_a = [&] { return chance(rng, 0.2) ? 0.0 : uniform(rng, l.a_min, l.a_max); };
  auto inside_v = [&](double a0) {
    if (!position) return normal(rng, 3.0);
    const double h = a0 * a0 / (2 * j);
    const double lo = l.v_min + (a0 < 0 ? h : 0.0), hi = l.v_max - (a0 > 0 ? h : 0.0);
    return lo <= hi ? uniform(rng, lo, hi) : 0.5 * (lo + hi);  // (lo > hi: overshoot anyway)
  };
  double a0 = 0.0, v0 = 0.0;
  switch (start) {
    case Start::Inside: {
      a0 = inside_a();
      if (position) {  // keep the acceleration small enough for an inside velocity to exist
        const double room = std::sqrt(j * (l.v_max - l.v_min)) * 0.999;
        a0 = std::clamp(a0, -room, room);
      }
      v0 = inside_v(a0);
      break;
    }
    case Start::VelocityOut:
      a0 = inside_a();
      v0 = chance(rng, 0.5) ? l.v_max * uniform(rng, 1.01, 3.0) : l.v_min * uniform(rng, 1.01, 3.0);
      break;
    case Start::AccelerationOut:
      a0 = chance(rng, 0.5) ? l.a_max * uniform(rng, 1.01, 3.0) : l.a_min * uniform(rng, 1.01, 3.0);
      v0 = position ? uniform(rng, l.v_min, l.v_max) : normal(rng, 3.0);
      break;
    case Start::BothOut:
      a0 = chance(rng, 0.5) ? l.a_max * uniform(rng, 1.01, 3.0) : l.a_min * uniform(rng, 1.01, 3.0);
      v0 = chance(rng, 0.5) ? l.v_max * uniform(rng, 1.01, 3.0) : l.v_min * uniform(rng, 1.01, 3.0);
      break;
    case Start::Overshoot: {
      // a0 toward a bound and v0 so close to it that v0 + a0^2/(2j) passes it.
      if (chance(rng, 0.5)) {
        a0 = uniform(rng, 0.2, 1.0) * l.a_max;
        v0 = l.v_max - uniform(rng, 0.0, 0.95) * a0 * a0 / (2 * j);
      } else {
        a0 = uniform(rng, 0.2, 1.0) * l.a_min;
        v0 = l.v_min + uniform(rng, 0.0, 0.95) * a0 * a0 / (2 * j);
      }
      break;
    }
    case Start::Rest:
      break;
  }
  d.current.v = v0;
  d.current.a = a0;
}

Start random_start(Rng& rng, bool position) {
  const double x = uniform(rng, 0.0, 1.0);
  if (!position)
    return x < 0.75 ? Start::Inside : (x < 0.95 ? Start::AccelerationOut : Start::Rest);
  if (x < 0.58) return Start::Inside;
  if (x < 0.68) return Start::VelocityOut;
  if (x < 0.78) return Start::AccelerationOut;
  if (x < 0.83) return Start::BothOut;
  if (x < 0.95) return Start::Overshoot;
  return Start::Rest;
}

/// Scales a normal-units DOF by a length L and a time s.
void scale_dof(DofProblem& d, double L, double s) {
  d.current = {d.current.p * L, d.current.v * L / s, d.current.a * L / (s * s)};
  d.target = {d.target.p * L, d.target.v * L / s, d.target.a * L / (s * s)};
  d.limits.v_max *= L / s;
  d.limits.v_min *= L / s;
  d.limits.a_max *= L / (s * s);
  d.limits.a_min *= L / (s * s);
  d.limits.j_max *= L / (s * s * s);
}

/// Puts the target back inside its bounds after scaling (rounding can push a target that was
/// on a bound 1 ulp outside), recomputing the reachability bounds in the scaled units.
void clamp_target(DofProblem& d) {
  const Limits& l = d.limits;
  d.target.a = std::clamp(d.target.a, l.a_min, l.a_max);
  if (d.interface != Interface::Position) return;
  const double reach = std::sqrt(l.j_max * (l.v_max - l.v_min) / 2.0) * 0.999;
  d.target.a = std::clamp(d.target.a, -reach, reach);
  const double h = d.target.a * d.target.a / (2 * l.j_max);
  d.target.v = std::clamp(d.target.v, l.v_min + (d.target.a > 0 ? h : 0.0),
                          l.v_max - (d.target.a < 0 ? h : 0.0));
}

/// Independent magnitudes of every limit and distance, in [1e-4, 1e6].
void extreme_dof(Rng& rng, DofProblem& d, Start start, bool asymmetric) {
  random_dof(rng, d, start, asymmetric);
  // Rescale each limit independently; the state and target follow their limit's scale.
  const double sv = log_uniform(rng, -4, 6) / 5.0, sa = log_uniform(rng, -4, 6) / 5.0;
  const double sj = log_uniform(rng, -4, 6) / 5.0, sp = log_uniform(rng, -4, 6) / 4.0;
  Limits& l = d.limits;
  l.v_max *= sv, l.v_min *= sv, l.a_max *= sa, l.a_min *= sa, l.j_max *= sj;
  // Keep the relations that made the state and target what they are: v relative to the
  // velocity bounds, a relative to the acceleration bounds; the overshoot/reachability
  // terms a^2/(2j) change with the scales, so recompute the target velocity and, for
  // overshoot starts, the velocity.
  d.current.v *= sv, d.current.a *= sa, d.target.v *= sv, d.target.a *= sa;
  d.current.p *= sp, d.target.p *= sp;
  clamp_target(d);
  if (d.interface == Interface::Position) {
    if (start == Start::Inside) {
      const double room = std::sqrt(l.j_max * (l.v_max - l.v_min)) * 0.999;
      d.current.a = std::clamp(d.current.a, -room, room);
      const double h0 = d.current.a * d.current.a / (2 * l.j_max);
      d.current.v = std::clamp(d.current.v, l.v_min + (d.current.a < 0 ? h0 : 0.0),
                               l.v_max - (d.current.a > 0 ? h0 : 0.0));
    }
  }
}

void discrete_dof(Rng& rng, DofProblem& d) {
  auto pick = [&](std::initializer_list<double> values) {
    const std::size_t i = std::uniform_int_distribution<std::size_t>(0, values.size() - 1)(rng);
    return *(values.begin() + static_cast<std::ptrdiff_t>(i));
  };
  d.current = {pick({-1, 0, 1}), pick({-1, 0, 1}), pick({-1, 0, 1})};
  d.target = {pick({-1, 0, 1}), pick({-1, 0, 1}), pick({-1, 0, 1})};
  const double v = pick({1, 2}) + std::abs(d.target.v);
  const double a = pick({1, 2}) + std::abs(d.target.a);
  d.limits = {v, -v, a, -a, pick({1, 2})};
}

/// One random case of n DOFs.
void random_case(Rng& rng, std::size_t n, Case& c) {
  c.problems.assign(n, DofProblem{});
  c.collinear = false;
  const double m = uniform(rng, 0.0, 1.0);
  c.magnitude = m < 0.45   ? Magnitude::Normal
                : m < 0.70 ? Magnitude::Scaled
                : m < 0.90 ? Magnitude::Extreme
                           : Magnitude::Discrete;
  const double s = uniform(rng, 0.0, 1.0);
  c.sync = s < 0.5   ? Synchronization::Time
           : s < 0.7 ? Synchronization::Phase
                     : Synchronization::None;
  const double i = uniform(rng, 0.0, 1.0);
  const int interface_mode = i < 0.55 ? 0 : (i < 0.8 || n == 1) ? 1 : 2;  // pos, vel, mixed
  // One length and time scale for the whole case (Scaled), with every limit's scale
  // (L/s^k, k = 0..3) inside [1e-3, 1e5] so that limits stay in [1e-4, 1e6].
  double L = 1.0, T = 1.0;
  if (c.magnitude == Magnitude::Scaled) {
    for (int attempt = 0; attempt < 100; ++attempt) {
      L = log_uniform(rng, -3, 5);
      T = log_uniform(rng, -2, 2);
      const double j = L / (T * T * T);
      if (L / T >= 1e-3 && L / T <= 1e5 && L / (T * T) >= 1e-3 && L / (T * T) <= 1e5 && j >= 1e-3 &&
          j <= 1e5) {
        break;
      }
      L = T = 1.0;
    }
  }
  std::string starts;
  for (std::size_t k = 0; k < n; ++k) {
    DofProblem& d = c.problems[k];
    d.interface = interface_mode == 0 ? Interface::Position
                  : interface_mode == 1
                      ? Interface::Velocity
                      : (chance(rng, 0.5) ? Interface::Position : Interface::Velocity);
    const Start start = random_start(rng, d.interface == Interface::Position);
    const bool asymmetric = chance(rng, 0.3);
    for (int attempt = 0;; ++attempt) {
      switch (c.magnitude) {
        case Magnitude::Normal:
          random_dof(rng, d, start, asymmetric);
          break;
        case Magnitude::Scaled:
          random_dof(rng, d, start, asymmetric);
          scale_dof(d, L, T);
          clamp_target(d);
          break;
        case Magnitude::Extreme:
          extreme_dof(rng, d, start, asymmetric);
          break;
        case Magnitude::Discrete:
          discrete_dof(rng, d);
          break;
      }
      if (duration_estimate(d) < 1e5 || attempt > 50) break;
    }
    d.enabled = n == 1 || !chance(rng, 0.15);
    starts += std::string(k ? "," : "") + name(start);
  }
  if (n > 1 && chance(rng, 0.02)) {
    for (DofProblem& d : c.problems) d.enabled = false;
  }
  c.category = std::string(name(c.magnitude)) + "/" +
               (interface_mode == 0   ? "position"
                : interface_mode == 1 ? "velocity"
                                      : "mixed") +
               "/" +
               (c.sync == Synchronization::Time    ? "time"
                : c.sync == Synchronization::Phase ? "phase"
                                                   : "none");
}

/// Collinear in-limit position cases: start and target differences, v0, a0, vf, af all
/// along one direction; symmetric limits; all DOFs enabled; phase synchronization.
void collinear_case(Rng& rng, std::size_t n, Case& c) {
  c.problems.assign(n, DofProblem{});
  c.collinear = true;
  c.magnitude = Magnitude::Normal;
  c.sync = Synchronization::Phase;
  c.category = "collinear/phase";
  std::vector<double> dir(n);
  double norm = 0.0;
  for (double& x : dir) {
    x = normal(rng, 1.0);
    norm += x * x;
  }
  norm = std::sqrt(norm);
  for (double& x : dir) x /= norm;
  // Scalar motion along the line, with limits of the line (the tightest over the DOFs
  // scaled by |dir|) such that the scalar state is inside them.
  const double dp = normal(rng, 6.0);
  const bool moving = chance(rng, 0.5);
  const double v0 = moving ? normal(rng, 0.3) : 0.0, a0 = moving ? normal(rng, 0.3) : 0.0;
  const double vf = chance(rng, 0.5) ? normal(rng, 0.3) : 0.0;
  const double af = chance(rng, 0.5) ? normal(rng, 0.2) : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    DofProblem& d = c.problems[k];
    const double p0 = normal(rng, 3.0);
    d.current = {p0, v0 * dir[k], a0 * dir[k]};
    d.target = {p0 + dp * dir[k], vf * dir[k], af * dir[k]};
    double v = uniform(rng, 1.0, 5.0), a = uniform(rng, 1.0, 5.0);
    const double j = uniform(rng, 1.0, 5.0);
    // Inside the limits, brake criterion included (a start that needs a brake is planned
    // time-synchronized, not on the line): raised where a rare large draw would leave them.
    const double u0 = std::abs(d.current.v), b0 = std::abs(d.current.a);
    const double uf = std::abs(d.target.v), bf = std::abs(d.target.a);
    a = std::max({a, 1.5 * b0, 1.5 * bf});
    v = std::max({v, 1.5 * (u0 + b0 * b0 / (2 * j)), 1.5 * (uf + bf * bf / (2 * j))});
    d.limits = {v, -v, a, -a, j};
  }
}

// ---------------------------------------------------------------------------------------
// Running and checking.

struct Failure {
  std::string category;
  std::string text;
};

/// Ids of the known, open defects: the lines of the regression file marked "!" (see
/// Property.Regressions). A random case with such an id is reported, not failed on.
const std::set<std::string>& known_defects() {
  static const std::set<std::string> ids = [] {
    std::set<std::string> out;
    std::ifstream file(STEADY_OTG_TEST_DATA "/property_regressions.jsonl");
    std::string line;
    while (std::getline(file, line)) {
      if (line.empty() || line[0] != '!') continue;
      const std::size_t at = line.find("\"id\": \"");
      if (at == std::string::npos) continue;
      const std::size_t from = at + 7, to = line.find('"', from);
      out.insert(line.substr(from, to - from));
    }
    return out;
  }();
  return ids;
}

struct Tally {
  std::mutex mutex;
  std::atomic<std::uint64_t> cases{0}, failures{0}, blocked{0}, exact_checked{0}, fragile{0},
      known{0}, too_long{0};
  // The long-double check by magnitude (Magnitude's order): checked, and missed.
  std::atomic<std::uint64_t> exact_by_magnitude[4]{}, fragile_by_magnitude[4]{};
  std::string fragile_example;
  // Which miss it shows: the mildest magnitude's (Magnitude's order), then the first case.
  std::pair<std::size_t, std::uint64_t> fragile_rank{SIZE_MAX, 0};
  std::map<std::string, std::uint64_t> by_category;
  std::vector<std::string> shown;

  void fail(const Case& c, std::uint64_t seed, std::uint64_t index, const std::string& what) {
    const std::string id = "prop-" + std::to_string(seed) + "-" + std::to_string(index);
    if (known_defects().count(id)) {
      known.fetch_add(1);
      std::printf("[ known    ] %s still fails (a known defect, not counted):\n%s", id.c_str(),
                  what.c_str());
      return;
    }
    failures.fetch_add(1);
    const std::string line = to_json_line(id, c.problems, c.sync);
    std::lock_guard<std::mutex> lock(mutex);
    ++by_category[c.category];
    if (static_cast<int>(shown.size()) < g_config.show) {
      shown.push_back("seed " + std::to_string(seed) + " index " + std::to_string(index) + " (" +
                      c.category + "):\n" + what + line + "\n");
    }
    if (!g_config.dump.empty()) {
      std::ofstream out(g_config.dump, std::ios::app);
      out << line << "\n";
    }
  }
};

/// The planner a test uses: a Generator with a compile-time or run-time DOF count.
template <std::size_t N>
struct Planner {
  Generator<N> generator;
  InputParameters<N> input;
  Trajectory<N> trajectory;

  Planner() requires(N != kDynamicDofs) : generator(0.001) {
    input.min_velocity = input.max_velocity;
    input.min_acceleration = input.max_acceleration;
  }
  explicit Planner(std::size_t n) requires(N == kDynamicDofs)
      : generator(n, 0.001), input(n), trajectory(n) {
    input.min_velocity = input.max_velocity;
    input.min_acceleration = input.max_acceleration;
  }

  Result plan(const Case& c) {
    for (std::size_t k = 0; k < c.problems.size(); ++k) set_dof(input, k, c.problems[k]);
    input.synchronization = c.sync;
    return generator.calculate(input, trajectory);
  }
};

/// Everything checked for one case; returns the violations (empty: passed).
template <std::size_t N>
std::string check_case(const Case& c, Planner<N>& planner, std::uint64_t index, Tally& tally) {
  const Result r = planner.plan(c);
  if (is_error(r)) {
    return std::string("  result ") + to_string(r) + ": " + planner.generator.error().message +
           "\n";
  }
  const Trajectory<N>& t = planner.trajectory;
  CheckOptions options;
  options.sync_velocity_dofs = true;  // design.md: every enabled DOF ends at the duration
  Report report = check_trajectory<N>(c.problems, c.sync, t, options);
  // Every 16th passing case also integrated in long double: a trajectory that holds only
  // under double rounding is counted (reported, not failed: verify_otg.py integrates in
  // double too).
  if (report.ok() && index % 16 == 0) {
    CheckOptions exact = options;
    exact.exact = true;
    tally.exact_checked.fetch_add(1);
    const auto m = static_cast<std::size_t>(c.magnitude);
    tally.exact_by_magnitude[m].fetch_add(1);
    const Report e = check_trajectory<N>(c.problems, c.sync, t, exact);
    if (!e.ok()) {
      tally.fragile.fetch_add(1);
      tally.fragile_by_magnitude[m].fetch_add(1);
      std::lock_guard<std::mutex> lock(tally.mutex);
      if (std::make_pair(m, index) < tally.fragile_rank) {
        tally.fragile_rank = {m, index};
        tally.fragile_example = std::string("  case ") + std::to_string(index) + " (" + c.category +
                                "):\n" + e.str() + to_json_line("fragile", c.problems, c.sync) +
                                "\n";
      }
    }
  }

  std::size_t enabled = 0;
  double longest_minimum = 0.0;
  for (std::size_t k = 0; k < c.problems.size(); ++k) {
    if (!c.problems[k].enabled) continue;
    ++enabled;
    longest_minimum = std::max(longest_minimum, t.minimum_duration(k));
  }
  // Each DOF's minimum equals the DOF planned alone, and the start of its whole feasible set
  // (feasible_durations(): both directions solved, where a plan solves one when it can).
  if (index % 8 == 0) {
    for (std::size_t k = 0; k < c.problems.size(); ++k) {
      if (!c.problems[k].enabled) continue;
      const Plan alone = plan(c.problems[k], Synchronization::Time);
      FeasibleDurations whole;
      ErrorInfo error;
      const Result r_whole = feasible_durations(c.problems[k], whole, error);
      char buffer[160];
      if (is_error(alone.result)) {
        report.add(static_cast<int>(k), std::string("alone: ") + to_string(alone.result));
      } else if (!near_rel(alone.duration(), t.minimum_duration(k), 1e-9)) {
        std::snprintf(buffer, sizeof buffer, "minimum duration %.17g, planned alone %.17g",
                      t.minimum_duration(k), alone.duration());
        report.add(static_cast<int>(k), buffer);
      }
      if (is_error(r_whole)) {
        report.add(static_cast<int>(k), std::string("feasible_durations: ") + error.message);
      } else if (!near_rel(whole.minimum(), t.minimum_duration(k), 1e-9)) {
        std::snprintf(buffer, sizeof buffer, "minimum duration %.17g, feasible set from %.17g",
                      t.minimum_duration(k), whole.minimum());
        report.add(static_cast<int>(k), buffer);
      }
    }
  }
  // The smallest common duration: durations between the largest minimum and T must be
  // blocked for some DOF. (Phase synchronization may take longer: a straight line under
  // the line's limits when the reference profile scaled does not fit every DOF.)
  if (c.sync == Synchronization::Time && enabled > 1 &&
      t.duration() > longest_minimum * (1 + 1e-9) + 1e-12) {
    tally.blocked.fetch_add(1);
    for (double T : {longest_minimum, 0.5 * (longest_minimum + t.duration())}) {
      bool someone_blocks = false;
      for (std::size_t k = 0; k < c.problems.size() && !someone_blocks; ++k) {
        if (!c.problems[k].enabled) continue;
        // Reached: the probe's calculation ends at T (to 1e-9, floored at 1 s) and before
        // the synchronized duration. A probe that ends at that duration itself shows no
        // smaller one: T within 1e-9 of it is "reached" by tolerance alone (a DOF's set from
        // 1986.3753372743233 s, isolated, then from 1986.3753402786901 s: the midpoint is
        // 1.5e-6 s from both, inside 1e-9 of 1986 s).
        const double reached = probe(c.problems[k], T);
        someone_blocks =
            !(std::abs(reached - T) <= 1e-9 * std::max(1.0, T)) || !(reached < t.duration());
      }
      if (!someone_blocks) {
        char buffer[200];
        std::snprintf(buffer, sizeof buffer,
                      "synchronized duration %.17g is not the smallest: every DOF reaches %.17g",
                      t.duration(), T);
        report.add(-1, buffer);
      }
    }
  }
  // Phase synchronization on a straight line.
  if (c.collinear) {
    const std::size_t n = c.problems.size();
    std::vector<double> dp(n);
    double norm = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      dp[k] = c.problems[k].target.p - c.problems[k].current.p;
      norm = std::max(norm, std::abs(dp[k]));
    }
    if (norm > 1e-6) {
      std::size_t ref = 0;
      for (std::size_t k = 0; k < n; ++k) {
        if (std::abs(dp[k]) > std::abs(dp[ref])) ref = k;
      }
      for (int s = 1; s < 16; ++s) {
        const double time = t.duration() * s / 16.0;
        const double lambda = (t.at_time(ref, time).p - c.problems[ref].current.p) / dp[ref];
        for (std::size_t k = 0; k < n; ++k) {
          const double off = t.at_time(k, time).p - c.problems[k].current.p - lambda * dp[k];
          if (std::abs(off) > 1e-7 * std::max(1.0, norm)) {
            char buffer[200];
            std::snprintf(buffer, sizeof buffer,
                          "phase synchronization leaves the straight line by %.3g at t = %.6g", off,
                          time);
            report.add(static_cast<int>(k), buffer);
            s = 16;
            break;
          }
        }
      }
    }
  }
  return report.str();
}

/// Starts far outside the limits: each DOF's limits over ten decades each (as extreme_dof),
/// its velocity and acceleration up to 30 times their bounds, the target inside the limits.
/// Many such motions last longer than kMaxDuration (a brake of years, or one that leaves the
/// DOF at astronomical distances from its target): the result must then be
/// ErrorDurationTooLong, never another error.
void far_case(Rng& rng, std::size_t n, Case& c) {
  c.problems.assign(n, DofProblem{});
  c.collinear = false;
  c.magnitude = Magnitude::Extreme;
  c.sync = chance(rng, 0.7) ? Synchronization::Time : Synchronization::None;
  // One interface for the whole case, as the batch format has it (a failing case's line then
  // replays it).
  const Interface interface = chance(rng, 0.75) ? Interface::Position : Interface::Velocity;
  for (DofProblem& d : c.problems) {
    d.interface = interface;
    d.enabled = true;
    extreme_dof(rng, d, Start::Inside, chance(rng, 0.3));
    const double f =
        std::array<double, 4>{1.5, 3.0, 10.0, 30.0}[std::uniform_int_distribution<int>(0, 3)(rng)];
    d.current.v = uniform(rng, -f, f) * d.limits.v_max;
    d.current.a = uniform(rng, -f, f) * d.limits.a_max;
  }
  c.category = "far/" + std::string(c.sync == Synchronization::Time ? "time" : "none");
}

struct TestSpec {
  const char* name;
  double share;        // of the total count
  std::uint64_t seed;  // base seed
};

// Shares of the total count: cheap 1-DOF cases get more, 6 and 7 DOFs cost ~6x each.
constexpr TestSpec kOneDof{"OneDof", 0.40, 1000001};
constexpr TestSpec kThreeDofs{"ThreeDofs", 0.20, 3000003};
constexpr TestSpec kSixDofs{"SixDofs", 0.15, 6000006};
constexpr TestSpec kSevenDofs{"SevenDofs", 0.10, 7000007};
constexpr TestSpec kRunTime{"RunTimeDofs", 0.10, 9000009};
constexpr TestSpec kCollinear{"PhaseCollinear", 0.05, 5000005};
constexpr TestSpec kFar{"FarOutside", 0.02, 8000008};
constexpr TestSpec kEdge{"EdgeStates", 0.01, 1700017};
constexpr TestSpec kBrake{"BrakeEdges", 0.005, 1700171};

std::uint64_t share(const TestSpec& spec) {
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(g_config.count * spec.share));
}

/// Runs count cases of a test over the configured threads. make(rng, index, case) draws the
/// case; Planner type fixed per test (N), run-time tests pick a planner per DOF count.
const Case& as_case(const Case& c) { return c; }

template <class C = Case, class MakeCase, class Check>
void run(const TestSpec& spec, MakeCase make, Check check_one) {
  const std::uint64_t count = share(spec);
  const std::uint64_t seed = spec.seed + g_config.seed;
  Tally tally;
  const unsigned jobs = std::max(1u, g_config.jobs);
  std::vector<std::thread> threads;
  for (unsigned job = 0; job < jobs; ++job) {
    threads.emplace_back([&, job] {
      auto state = check_one.make_state();
      C c;
      Rng rng;
      for (std::uint64_t i = job; i < count; i += jobs) {
        rng.seed(case_seed(seed, i));
        make(rng, c);
        const std::string problems = check_one(state, c, i, tally);
        tally.cases.fetch_add(1);
        if (!problems.empty()) tally.fail(as_case(c), seed, i, problems);
      }
    });
  }
  for (std::thread& t : threads) t.join();
  std::string summary;
  for (const auto& [category, n] : tally.by_category) {
    summary += "  " + category + ": " + std::to_string(n) + "\n";
  }
  std::string shown;
  for (const std::string& s : tally.shown) shown += s;
  std::printf(
      "[ property ] %s: %llu cases (seed %llu), %llu failed, %llu hit a blocked "
      "interval\n",
      spec.name, static_cast<unsigned long long>(tally.cases.load()),
      static_cast<unsigned long long>(seed), static_cast<unsigned long long>(tally.failures.load()),
      static_cast<unsigned long long>(tally.blocked.load()));
  if (tally.too_long.load() > 0) {
    std::printf("[ property ] %s: %llu cases longer than kMaxDuration (ErrorDurationTooLong)\n",
                spec.name, static_cast<unsigned long long>(tally.too_long.load()));
  }
  if (tally.fragile.load() > 0) {
    std::string by;
    for (const Magnitude m :
         {Magnitude::Normal, Magnitude::Scaled, Magnitude::Extreme, Magnitude::Discrete}) {
      const auto i = static_cast<std::size_t>(m);
      by += std::string(by.empty() ? "" : ", ") + name(m) + " " +
            std::to_string(tally.fragile_by_magnitude[i].load()) + " of " +
            std::to_string(tally.exact_by_magnitude[i].load());
    }
    std::printf(
        "[ property ] %s: %llu of %llu cases integrated in long double miss (they pass "
        "only under double rounding; %s); the mildest:\n%s",
        spec.name, static_cast<unsigned long long>(tally.fragile.load()),
        static_cast<unsigned long long>(tally.exact_checked.load()), by.c_str(),
        tally.fragile_example.c_str());
  }
  ::testing::Test::RecordProperty("cases", static_cast<int>(tally.cases.load()));
  EXPECT_EQ(tally.failures.load(), 0u) << "failures by category:\n"
                                       << summary << "first failures:\n"
                                       << shown;
}

template <std::size_t N>
struct FixedCheck {
  Planner<N> make_state() const { return Planner<N>(); }
  std::string operator()(Planner<N>& p, const Case& c, std::uint64_t i, Tally& t) const {
    return check_case<N>(c, p, i, t);
  }
};

struct DynamicCheck {
  struct State {
    std::vector<Planner<kDynamicDofs>> planners;
  };
  State make_state() const {
    State s;
    for (std::size_t n = 0; n <= 7; ++n) s.planners.emplace_back(n);
    return s;
  }
  std::string operator()(State& s, const Case& c, std::uint64_t i, Tally& t) const {
    return check_case<kDynamicDofs>(c, s.planners[c.problems.size()], i, t);
  }
};

/// Whether check_case's problems are that the calculation ended in ErrorDurationTooLong (the
/// generator's error() keeps the last error, also after a later calculation succeeded).
bool ended_too_long(const std::string& problems) {
  static const std::string kTooLong =
      std::string("  result ") + to_string(Result::ErrorDurationTooLong) + ":";
  return problems.compare(0, kTooLong.size(), kTooLong) == 0;
}

/// check_case, with ErrorDurationTooLong counted as a pass (far_case).
struct FarCheck : DynamicCheck {
  std::string operator()(State& s, const Case& c, std::uint64_t i, Tally& t) const {
    Planner<kDynamicDofs>& planner = s.planners[c.problems.size()];
    std::string problems = check_case<kDynamicDofs>(c, planner, i, t);
    if (ended_too_long(problems)) {
      t.too_long.fetch_add(1);
      problems.clear();
    }
    return problems;
  }
};

// ---------------------------------------------------------------------------------------
// Edge states (issue 17): limits over seven decades each ([1e-3, 1e4]), current and target
// states exactly at a bound or within rounding of it (one to a few ulps inside and outside,
// 1e-12 relative), at the brake's and the arrival's edges (v -/+ a^2/2j on a bound), zero and
// tiny velocities and accelerations, targets at the start or within 1e-15..1e-9 of it, targets
// on the start's own arc of full jerk, and degenerate synchronization (exact copies of a DOF,
// copies scaled by a power of two, which normalize to the very same problem, and copies in
// other units). A target outside its bounds must give the error that names its DOF; a valid
// case must give a trajectory the checker accepts. Independent bounds: a target on the
// start's own arc (from a start inside the limits, the arc keeping them) is reached by that
// arc, so the DOF's minimum is no longer than it; an exact copy has the same
// minimum as its original.

/// x moved by k ulps (k > 0 up, k < 0 down).
double ulps(double x, int k) {
  for (; k > 0; --k) x = std::nextafter(x, HUGE_VAL);
  for (; k < 0; ++k) x = std::nextafter(x, -HUGE_VAL);
  return x;
}

/// A value at, or within rounding of, b (on either side: the caller decides validity).
double near_bound(Rng& rng, double b) {
  const double x = uniform(rng, 0.0, 1.0);
  if (x < 0.35) return b;
  if (x < 0.75) return ulps(b, std::uniform_int_distribution<int>(-4, 4)(rng));
  const double rel = chance(rng, 0.5) ? 1e-12 : log_uniform(rng, -15, -9);
  return b * (1.0 + (chance(rng, 0.5) ? rel : -rel));
}

/// An acceleration of the edge menu within [lo, hi] (lo < 0 < hi) or, when outside is
/// allowed, a rounding beyond them.
double edge_acceleration(Rng& rng, double lo, double hi, bool outside) {
  const double x = uniform(rng, 0.0, 1.0);
  double a;
  if (x < 0.25) {
    a = 0.0;
  } else if (x < 0.35) {
    a = (chance(rng, 0.5) ? hi : lo) * log_uniform(rng, -16, -9);
  } else if (x < 0.85) {
    a = near_bound(rng, chance(rng, 0.5) ? hi : lo);
  } else {
    a = uniform(rng, lo, hi);
  }
  return outside ? a : std::clamp(a, lo, hi);
}

/// A velocity of the edge menu for acceleration a: 0, tiny, on or near a bound, on or near
/// the edge where a ramp at full jerk from a ends on a bound (v + a|a|/2j: the brake's
/// criterion for a current state, arrival reachability for a target, where the sign is
/// reversed), or inside.
double edge_velocity(Rng& rng, const Limits& l, double a, bool target) {
  const double h = a * a / (2 * l.j_max);
  const double x = uniform(rng, 0.0, 1.0);
  if (x < 0.2) return 0.0;
  if (x < 0.3) return (chance(rng, 0.5) ? l.v_max : l.v_min) * log_uniform(rng, -16, -9);
  if (x < 0.55) return near_bound(rng, chance(rng, 0.5) ? l.v_max : l.v_min);
  if (x < 0.85) {
    // current: a > 0 heads for v_max (v_max - h), a < 0 for v_min; target: arriving with
    // af < 0 came from v + h (so vf = v_max - h), af > 0 from v - h (vf = v_min + h).
    const bool up = target ? a < 0 : a > 0;
    return near_bound(rng, up ? l.v_max - h : l.v_min + h);
  }
  return uniform(rng, l.v_min, l.v_max);
}

enum class Validity { Valid, OutsideLimits, Unreachable };

/// The documented validation of a target (problem.cpp, docs/otg.md "Errors"): vf and af
/// inside their bounds exactly; the arrival velocity vf -/+ af^2/2j within the velocity
/// bounds up to 1e-12 relative of vf (floored at 1).
Validity target_validity(const DofProblem& d) {
  const Limits& l = d.limits;
  const bool position = d.interface == Interface::Position;
  if (position && (d.target.v > l.v_max || d.target.v < l.v_min)) return Validity::OutsideLimits;
  if (d.target.a > l.a_max || d.target.a < l.a_min) return Validity::OutsideLimits;
  if (!position) return Validity::Valid;
  const double h = d.target.a * d.target.a / (2 * l.j_max);
  const double tol = 1e-12 * std::max(1.0, std::abs(d.target.v));
  if ((d.target.a < 0 && d.target.v + h > l.v_max + tol) ||
      (d.target.a > 0 && d.target.v - h < l.v_min - tol)) {
    return Validity::Unreachable;
  }
  return Validity::Valid;
}

struct EdgeCase {
  Case c;
  std::vector<double> arc;   // per DOF: the duration of its own arc to the target, or NaN
  std::vector<int> copy_of;  // per DOF: the DOF it is an exact copy of, or -1
  int invalid_dof = -1;      // the first DOF whose target is invalid (in validation order)
  Result expected = Result::Working;
};

/// An edge family's limits: each spread over seven decades, asymmetric for 30% of the DOFs.
void edge_limits(Rng& rng, Limits& l) {
  l.v_max = log_uniform(rng, -3, 4);
  l.a_max = log_uniform(rng, -3, 4);
  l.j_max = log_uniform(rng, -3, 4);
  const bool asymmetric = chance(rng, 0.3);
  l.v_min = asymmetric ? -l.v_max * log_uniform(rng, -1, 1) : -l.v_max;
  l.a_min = asymmetric ? -l.a_max * log_uniform(rng, -1, 1) : -l.a_max;
}

/// An edge family's target velocity and acceleration (a position DOF's acceleration within
/// what it can reach at rest between its velocity bounds).
void edge_target_motion(Rng& rng, const Limits& l, bool position, double t_unit, State& f) {
  f.a = edge_acceleration(rng, l.a_min, l.a_max, false);
  if (position) {
    const double reach = std::sqrt(l.j_max * (l.v_max - l.v_min) / 2.0);
    f.a = std::clamp(f.a, -reach, reach);
  }
  f.v = position ? edge_velocity(rng, l, f.a, true)
                 : (chance(rng, 0.5) ? 0.0 : normal(rng, 2.0) * l.a_max * t_unit);
}

/// One edge DOF, position or velocity interface.
void edge_dof(Rng& rng, DofProblem& d, double& arc, bool allow_invalid) {
  Limits& l = d.limits;
  edge_limits(rng, l);
  const bool position = d.interface == Interface::Position;
  const double t_unit = l.a_max / l.j_max, p_scale = l.v_max * t_unit;
  arc = NAN;

  // Current state: may lie outside the limits (by rounding or more: a brake).
  State& s = d.current;
  s.a = edge_acceleration(rng, l.a_min, l.a_max, true);
  s.v = position ? edge_velocity(rng, l, s.a, false)
                 : (chance(rng, 0.5) ? 0.0 : normal(rng, 2.0) * l.a_max * t_unit);
  s.p = chance(rng, 0.2) ? 0.0 : normal(rng, 3.0) * p_scale * (chance(rng, 0.2) ? 1e3 : 1.0);

  State& f = d.target;
  const double x = uniform(rng, 0.0, 1.0);
  if (x < 0.3) {
    // At the start, or next to it.
    f = s;
    auto nudge = [&](double& y, double scale) {
      const double u = uniform(rng, 0.0, 1.0);
      if (u < 0.3) return;
      if (u < 0.6) {
        y = ulps(y, std::uniform_int_distribution<int>(-3, 3)(rng));
      } else {
        const double rel = log_uniform(rng, -15, -9);
        y += (chance(rng, 0.5) ? rel : -rel) * std::max(std::abs(y), scale);
      }
    };
    nudge(f.p, p_scale);
    if (chance(rng, 0.5)) nudge(f.v, l.v_max);
    if (chance(rng, 0.5)) nudge(f.a, l.a_max);
  } else if (x < 0.5) {
    // On the start's own arc of full jerk, reached after t (short or long).
    const double jerk = chance(rng, 0.5) ? l.j_max : -l.j_max;
    const double t =
        t_unit * (chance(rng, 0.5) ? log_uniform(rng, -9, -2) : uniform(rng, 0.0, 2.0));
    f = integrate(s, jerk, t);
    arc = t;
    // The arc bounds the minimum when it is itself a motion within the limits: from a start
    // inside them (no brake), its acceleration and velocity within the bounds throughout.
    CheckOptions tight;
    tight.limit_tol = 0.0;
    tight.limit_floor = 0.0;
    bool keeps = inside_limits(d, s.v, s.a, tight) && f.a <= l.a_max && f.a >= l.a_min;
    if (keeps && position) {
      double lo = std::min(s.v, f.v), hi = std::max(s.v, f.v);
      const double tc = -s.a / jerk;
      if (tc > 0 && tc < t) {
        const double vc = s.v - s.a * s.a / (2 * jerk);
        lo = std::min(lo, vc), hi = std::max(hi, vc);
      }
      keeps = lo >= l.v_min && hi <= l.v_max;
    }
    // (And when the target's rounding is far below the solver's precision: a target far
    // from zero, near its start, is stored 1e-16 of |p| off the arc, and near the fastest
    // velocity change that can take a duration off by the cube root of it.)
    const double dp = std::abs(f.p - s.p);
    if (!keeps || !(std::max(std::abs(s.p), std::abs(f.p)) <= 1e6 * dp)) arc = NAN;
  } else {
    edge_target_motion(rng, l, position, t_unit, f);
    f.p = chance(rng, 0.3) ? s.p : s.p + normal(rng, 3.0) * p_scale;
  }
  // Targets outside their bounds: kept only when invalid cases are wanted, else pulled in
  // (to the bound itself, or a few ulps inside).
  const State drawn = f;
  if (!allow_invalid || chance(rng, 0.5)) {
    f.a = std::clamp(f.a, l.a_min, l.a_max);
    if (position) {
      f.v = std::clamp(f.v, l.v_min, l.v_max);
      const double h = f.a * f.a / (2 * l.j_max);
      if (target_validity(d) == Validity::Unreachable) {
        f.v = f.a < 0 ? l.v_max - h : l.v_min + h;
        if (f.v > l.v_max || f.v < l.v_min || target_validity(d) != Validity::Valid) {
          f = {f.p, 0.0, 0.0};
        }
      }
    }
    if (target_validity(d) != Validity::Valid) f = {f.p, 0.0, 0.0};
  }
  const bool moved = f.p != drawn.p || f.v != drawn.v || f.a != drawn.a;
  if (moved || target_validity(d) != Validity::Valid) arc = NAN;
}

/// Copies of DOF m into DOF k: exact, scaled in length by a power of two (the same problem
/// in normalized units), or in other units (length and time scaled by random factors).
void copy_dof(Rng& rng, const DofProblem& m, DofProblem& d, bool& exact_copy) {
  const bool enabled = d.enabled;
  d = m;
  d.enabled = enabled;
  const double x = uniform(rng, 0.0, 1.0);
  // (A power-of-two copy is the same normalized problem, but the precision promised is
  // floored at one SI unit: a target within it of the start may differ in its minimum.)
  exact_copy = x < 0.4;
  if (x < 0.4) return;
  const double L = x < 0.7 ? std::ldexp(1.0, std::uniform_int_distribution<int>(-6, 6)(rng))
                           : log_uniform(rng, -1, 1);
  const double s = x < 0.7 ? 1.0 : log_uniform(rng, -0.5, 0.5);
  scale_dof(d, L, s);
  if (x >= 0.7) clamp_target(d);
}

void edge_case(Rng& rng, std::size_t n, EdgeCase& e) {
  Case& c = e.c;
  c.problems.assign(n, DofProblem{});
  c.collinear = false;
  c.magnitude = Magnitude::Extreme;
  const double s = uniform(rng, 0.0, 1.0);
  c.sync = s < 0.45   ? Synchronization::Time
           : s < 0.75 ? Synchronization::Phase
                      : Synchronization::None;
  const double i = uniform(rng, 0.0, 1.0);
  const int interface_mode = i < 0.6 ? 0 : (i < 0.8 || n == 1) ? 1 : 2;
  e.arc.assign(n, NAN);
  e.copy_of.assign(n, -1);
  const bool allow_invalid = chance(rng, 0.1);
  for (std::size_t k = 0; k < n; ++k) {
    DofProblem& d = c.problems[k];
    d.interface = interface_mode == 0 ? Interface::Position
                  : interface_mode == 1
                      ? Interface::Velocity
                      : (chance(rng, 0.5) ? Interface::Position : Interface::Velocity);
    d.enabled = n == 1 || !chance(rng, 0.1);
    if (k > 0 && chance(rng, 0.3)) {
      const std::size_t m = std::uniform_int_distribution<std::size_t>(0, k - 1)(rng);
      bool exact = false;
      copy_dof(rng, c.problems[m], d, exact);
      if (exact) e.copy_of[k] = static_cast<int>(m);
      e.arc[k] = exact ? e.arc[m] : NAN;
      if (duration_estimate(d) < 1e5) continue;
      e.copy_of[k] = -1;
    }
    for (int attempt = 0;; ++attempt) {
      edge_dof(rng, d, e.arc[k], allow_invalid);
      if (duration_estimate(d) < 1e5 || attempt > 50) break;
    }
  }
  e.invalid_dof = -1;
  e.expected = Result::Working;
  for (std::size_t k = 0; k < n && e.invalid_dof < 0; ++k) {
    const Validity v = target_validity(c.problems[k]);
    if (v == Validity::Valid) continue;
    e.invalid_dof = static_cast<int>(k);
    e.expected = v == Validity::OutsideLimits ? Result::ErrorTargetOutsideLimits
                                              : Result::ErrorTargetUnreachable;
  }
  c.category = std::string("edge/") +
               (e.invalid_dof >= 0    ? "invalid"
                : interface_mode == 0 ? "position"
                : interface_mode == 1 ? "velocity"
                                      : "mixed") +
               "/" +
               (c.sync == Synchronization::Time    ? "time"
                : c.sync == Synchronization::Phase ? "phase"
                                                   : "none") +
               (n > 1 ? "/multi" : "/one");
}

/// check_case for edge cases, with the expected error of an invalid target and the
/// independent bounds of arcs and copies.
struct EdgeCheck : DynamicCheck {
  std::string operator()(State& s, EdgeCase& e, std::uint64_t i, Tally& t) const {
    const Case& c = e.c;
    Planner<kDynamicDofs>& planner = s.planners[c.problems.size()];
    if (e.invalid_dof >= 0) {
      const Result r = planner.plan(c);
      const ErrorInfo& error = planner.generator.error();
      if (r == e.expected && error.dof == e.invalid_dof) return "";
      return std::string("  expected ") + to_string(e.expected) + " for DOF " +
             std::to_string(e.invalid_dof) + ", got " + to_string(r) + " (DOF " +
             std::to_string(error.dof) + "): " + error.message + "\n";
    }
    std::string problems = check_case<kDynamicDofs>(c, planner, i, t);
    if (!problems.empty()) return problems;
    const Trajectory<kDynamicDofs>& trajectory = planner.trajectory;
    char buffer[200];
    for (std::size_t k = 0; k < c.problems.size(); ++k) {
      if (!c.problems[k].enabled) continue;
      const double minimum = trajectory.minimum_duration(k);
      if (!std::isnan(e.arc[k]) && !(minimum <= e.arc[k] * (1 + 1e-9) + 1e-12)) {
        std::snprintf(buffer, sizeof buffer,
                      "  DOF %zu: minimum duration %.17g, but its own arc reaches the target "
                      "after %.17g\n",
                      k, minimum, e.arc[k]);
        problems += buffer;
      }
      const int m = e.copy_of[k];
      if (m >= 0 && c.problems[static_cast<std::size_t>(m)].enabled) {
        const double original = trajectory.minimum_duration(static_cast<std::size_t>(m));
        if (!(std::abs(minimum - original) <= 1e-12 * std::max(1.0, original))) {
          std::snprintf(buffer, sizeof buffer,
                        "  DOF %zu: minimum duration %.17g, its original DOF %d's %.17g\n", k,
                        minimum, m, original);
          problems += buffer;
        }
      }
    }
    return problems;
  }
};

const Case& as_case(const EdgeCase& e) { return e.c; }

// ---------------------------------------------------------------------------------------
// Brake edges (issue 17): starts outside the limits, from a few ulps to a thousand times
// beyond a bound (the velocity, the acceleration, both, or the brake's own criterion
// v + a|a|/2j on a velocity bound), limits over seven decades each, and targets at rest at
// the point where the fastest stop leaves the DOF (exactly, or within rounding of it: the
// one duration that reaches it is the end of a brake of up to 1e13 of the solver's units),
// at the start, or elsewhere. Every such input is valid: it must give a trajectory the
// checker accepts, or ErrorDurationTooLong when the motion may last longer than
// kMaxDuration (its generous estimate says so).

/// A factor beyond 1: 1e-15..1e-9 relative, or 1.5 to 1000.
double beyond_factor(Rng& rng) {
  if (chance(rng, 0.3)) return 1.0 + log_uniform(rng, -15, -9);
  return std::array<double, 6>{
             1.5, 3.0, 10.0, 30.0, 100.0, 1000.0}[std::uniform_int_distribution<int>(0, 5)(rng)] *
         uniform(rng, 0.9, 1.1);
}

/// b != 0 moved outward (away from zero): by a few ulps, or by a factor of beyond_factor.
double beyond(Rng& rng, double b) {
  if (chance(rng, 0.2))
    return ulps(b, (b > 0 ? 1 : -1) * std::uniform_int_distribution<int>(1, 4)(rng));
  return b * beyond_factor(rng);
}

void brake_dof(Rng& rng, DofProblem& d) {
  Limits& l = d.limits;
  edge_limits(rng, l);
  const bool position = d.interface == Interface::Position;
  const double t_unit = l.a_max / l.j_max, p_scale = l.v_max * t_unit;
  State& s = d.current;
  const double x = uniform(rng, 0.0, 1.0);
  const bool up = chance(rng, 0.5);
  if (!position || x < 0.3) {
    // The acceleration outside (the velocity interface's only brake).
    s.a = beyond(rng, up ? l.a_max : l.a_min);
    s.v = position ? edge_velocity(rng, l, std::clamp(s.a, l.a_min, l.a_max), false)
                   : (chance(rng, 0.5) ? 0.0 : normal(rng, 2.0) * l.a_max * t_unit);
    if (position && chance(rng, 0.3)) s.v = beyond(rng, chance(rng, 0.5) ? l.v_max : l.v_min);
  } else if (x < 0.65) {
    // The velocity outside.
    s.v = beyond(rng, up ? l.v_max : l.v_min);
    s.a = edge_acceleration(rng, l.a_min, l.a_max, false);
  } else {
    // An unavoidable overshoot: v + a|a|/2j beyond a velocity bound, a inside its bounds.
    s.a = edge_acceleration(rng, l.a_min, l.a_max, false);
    if (s.a == 0.0) s.a = up ? l.a_max : l.a_min;
    const double h = s.a * std::abs(s.a) / (2 * l.j_max);
    const double bound = s.a > 0 ? l.v_max : l.v_min;
    s.v = bound - h +
          (beyond_factor(rng) - 1.0) * std::max(std::abs(bound), std::abs(h)) *
              (s.a > 0 ? 1.0 : -1.0);
  }
  s.p = chance(rng, 0.2) ? 0.0 : normal(rng, 3.0) * p_scale * (chance(rng, 0.2) ? 1e3 : 1.0);
  // Where the fastest stop leaves it: the velocity interface's motion to rest.
  DofProblem stop = d;
  stop.interface = Interface::Velocity;
  stop.target = {0.0, 0.0, 0.0};
  const Plan halt = plan(stop);
  const double p_stop = is_error(halt.result) ? s.p : halt.profiles[0].final_state().p;
  State& f = d.target;
  const double y = uniform(rng, 0.0, 1.0);
  if (y < 0.4) {
    f = {p_stop, 0.0, 0.0};
    if (chance(rng, 0.5)) {
      f.p = chance(rng, 0.5) ? ulps(f.p, std::uniform_int_distribution<int>(-3, 3)(rng))
                             : f.p + (chance(rng, 0.5) ? 1.0 : -1.0) * log_uniform(rng, -15, -9) *
                                         std::max(std::abs(f.p), p_scale);
    }
  } else if (y < 0.55) {
    f = {s.p, 0.0, 0.0};
  } else {
    edge_target_motion(rng, l, position, t_unit, f);
    f.p = p_stop + normal(rng, 3.0) * p_scale;
  }
  // Valid targets only (as edge_dof pulls them in).
  f.a = std::clamp(f.a, l.a_min, l.a_max);
  if (position) {
    f.v = std::clamp(f.v, l.v_min, l.v_max);
    if (target_validity(d) == Validity::Unreachable) {
      const double h = f.a * f.a / (2 * l.j_max);
      f.v = f.a < 0 ? l.v_max - h : l.v_min + h;
    }
  }
  if (target_validity(d) != Validity::Valid) f = {f.p, 0.0, 0.0};
}

void brake_case(Rng& rng, std::size_t n, Case& c) {
  c.problems.assign(n, DofProblem{});
  c.collinear = false;
  c.magnitude = Magnitude::Extreme;
  const double s = uniform(rng, 0.0, 1.0);
  c.sync = s < 0.4   ? Synchronization::Time
           : s < 0.6 ? Synchronization::Phase
                     : Synchronization::None;
  const Interface interface = chance(rng, 0.75) ? Interface::Position : Interface::Velocity;
  for (DofProblem& d : c.problems) {
    d.interface = interface;
    d.enabled = true;
    for (int attempt = 0;; ++attempt) {
      brake_dof(rng, d);
      if (duration_estimate(d) < 1e8 || attempt > 50) break;
    }
  }
  c.category = std::string("brake/") +
               (interface == Interface::Position ? "position" : "velocity") + "/" +
               (c.sync == Synchronization::Time    ? "time"
                : c.sync == Synchronization::Phase ? "phase"
                                                   : "none") +
               (n > 1 ? "/multi" : "/one");
}

/// check_case, with ErrorDurationTooLong counted as a pass only when the motion does last
/// longer than kMaxDuration: the same problem 128 times faster (time and length scaled by
/// 2^-7, which normalizes to the very same problem, so its duration is exactly 2^-7 of the
/// original's; the velocities, whose tolerances validation floors at 1 m/s, stay as they are)
/// must be planned with a duration beyond 2^-7 kMaxDuration, or be too long itself.
struct TooLongVerified : DynamicCheck {
  std::string operator()(State& s, const Case& c, std::uint64_t i, Tally& t) const {
    Planner<kDynamicDofs>& planner = s.planners[c.problems.size()];
    std::string problems = check_case<kDynamicDofs>(c, planner, i, t);
    if (!ended_too_long(problems)) {
      return problems;
    }
    constexpr double kFaster = 0x1p-7;
    std::vector<DofProblem> faster = c.problems;
    for (DofProblem& d : faster) scale_dof(d, kFaster, kFaster);
    const Plan p = plan(faster, c.sync);
    if (p.result == Result::ErrorDurationTooLong ||
        (!is_error(p.result) && p.duration() > kFaster * kMaxDuration)) {
      t.too_long.fetch_add(1);
      return "";
    }
    char buffer[200];
    std::snprintf(buffer, sizeof buffer,
                  "  but 128 times faster it is %s, lasting %.17g s (x128: %.17g s)\n",
                  to_string(p.result), p.duration(), p.duration() / kFaster);
    return problems + buffer;
  }
};

template <std::size_t N>
void run_fixed(const TestSpec& spec) {
  run(
      spec, [](Rng& rng, Case& c) { random_case(rng, N, c); }, FixedCheck<N>{});
}

TEST(Property, OneDof) { run_fixed<1>(kOneDof); }
TEST(Property, ThreeDofs) { run_fixed<3>(kThreeDofs); }
TEST(Property, SixDofs) { run_fixed<6>(kSixDofs); }
TEST(Property, SevenDofs) { run_fixed<7>(kSevenDofs); }

TEST(Property, RunTimeDofs) {
  run(
      kRunTime,
      [](Rng& rng, Case& c) {
        random_case(rng, std::uniform_int_distribution<std::size_t>(1, 7)(rng), c);
      },
      DynamicCheck{});
}

TEST(Property, PhaseCollinear) {
  run(
      kCollinear,
      [](Rng& rng, Case& c) {
        collinear_case(rng, std::uniform_int_distribution<std::size_t>(2, 7)(rng), c);
      },
      DynamicCheck{});
}

TEST(Property, FarOutside) {
  run(
      kFar, [](Rng& rng, Case& c) { far_case(rng, chance(rng, 0.5) ? 1 : 6, c); }, FarCheck{});
}

TEST(Property, EdgeStates) {
  run<EdgeCase>(
      kEdge,
      [](Rng& rng, EdgeCase& e) {
        edge_case(rng, std::uniform_int_distribution<std::size_t>(1, 7)(rng), e);
      },
      EdgeCheck{});
}

TEST(Property, BrakeEdges) {
  run(
      kBrake,
      [](Rng& rng, Case& c) {
        brake_case(rng,
                   chance(rng, 0.6) ? 1 : std::uniform_int_distribution<std::size_t>(2, 6)(rng), c);
      },
      TooLongVerified{});
}

TEST(Property, Regressions) {
  // Cases that once failed, kept as data (one batch-format line each).
  std::ifstream file(STEADY_OTG_TEST_DATA "/property_regressions.jsonl");
  if (!file) GTEST_SKIP() << "no regression file";
  Tally tally;
  TooLongVerified check;  // the far and brake cases among them may last too long
  auto state = check.make_state();
  std::string line;
  std::uint64_t n = 0;
  std::uint64_t known = 0;
  while (std::getline(file, line)) {
    if (line.empty() || line[0] == '#') continue;
    // "!" marks a known, open defect (see the issue's notes): checked and reported, not
    // failed on, so that the fix shows up here.
    const bool known_issue = line[0] == '!';
    if (known_issue) line.erase(0, 1);
    OracleCase oc;
    std::string error;
    ASSERT_TRUE(parse_case(line, oc, error)) << error << ": " << line;
    ASSERT_LE(oc.problems.size(), 7u);
    Case c;
    c.problems = oc.problems;
    c.sync = oc.synchronization;
    c.category = oc.id;
    const std::string problems = check(state, c, 0, tally);
    if (known_issue) {
      if (!problems.empty()) {
        ++known;
        std::printf("[ known    ] %s still fails:\n%s", oc.id.c_str(), problems.c_str());
      } else {
        std::printf("[ known    ] %s passes now: drop its '!'\n", oc.id.c_str());
      }
    } else {
      EXPECT_TRUE(problems.empty()) << oc.id << ":\n" << problems << line;
    }
    ++n;
  }
  RecordProperty("cases", static_cast<int>(n));
  RecordProperty("known_failures", static_cast<int>(known));
}

// ---------------------------------------------------------------------------------------
// Optimality against a brute-force search (1 DOF, position, inside the limits, af = 0).
//
// Every candidate is a velocity change from (v0, a0) to (vp, 0) with its acceleration
// plateau at a1, a cruise at vp, and a velocity change from (vp, 0) to (vf, 0) with its
// plateau at a2: a feasible motion whenever the plateaus and the cruise have non-negative
// lengths and the checker accepts it. The grid over (vp, a1, a2) includes the bounds, so for
// rest-to-rest motions that reach v_max it contains the optimum itself. Any feasible
// candidate is an upper bound of the optimal duration: the solver must never be slower.

struct Candidate {
  std::vector<Segment> segments;
  double duration = 0.0;
};

/// Appends the velocity change from (v, a) to (v_to, 0) with plateau acceleration a_p;
/// false if the plateau would be negative.
bool velocity_change(double& v, double a, double v_to, double a_p, double j,
                     std::vector<Segment>& out) {
  if (a_p == 0.0) return false;
  const double t1 = std::abs(a_p - a) / j, t3 = std::abs(a_p) / j;
  const double dv = (a + a_p) / 2 * t1 + a_p / 2 * t3;
  const double t2 = (v_to - v - dv) / a_p;
  if (t2 < 0.0) return false;
  out.push_back({t1, a_p > a ? j : -j});
  out.push_back({t2, 0.0});
  out.push_back({t3, a_p > 0 ? -j : j});
  v = v_to;
  return true;
}

double brute_force(const DofProblem& d, int grid_v, int grid_a) {
  const Limits& l = d.limits;
  const double j = l.j_max;
  double best = std::numeric_limits<double>::infinity();
  std::vector<Segment> segs;
  std::vector<double> accels;
  for (int i = 0; i <= grid_a; ++i) {
    const double f = static_cast<double>(i) / grid_a;
    if (f > 0.0) accels.push_back(f * l.a_max);
    if (f > 0.0) accels.push_back(f * l.a_min);
  }
  const DofProblem one[] = {d};
  for (int iv = 0; iv <= grid_v; ++iv) {
    const double vp = l.v_min + (l.v_max - l.v_min) * iv / grid_v;
    if (vp == 0.0) continue;
    for (double a1 : accels) {
      segs.clear();
      double v = d.current.v;
      if (!velocity_change(v, d.current.a, vp, a1, j, segs)) continue;
      const std::size_t first = segs.size();
      for (double a2 : accels) {
        segs.resize(first);
        double w = vp;
        if (!velocity_change(w, 0.0, d.target.v, a2, j, segs)) continue;
        // Cruise between the two changes, from the distance left.
        State s = d.current;
        double t = 0.0;
        for (const Segment& g : segs) s = integrate(s, g.jerk, g.duration), t += g.duration;
        const double cruise = (d.target.p - s.p) / vp;
        if (cruise < 0.0 || t + cruise >= best) continue;
        std::vector<Segment> full(segs.begin(), segs.begin() + static_cast<std::ptrdiff_t>(first));
        full.push_back({cruise, 0.0});
        full.insert(full.end(), segs.begin() + static_cast<std::ptrdiff_t>(first), segs.end());
        const Motion m{full, std::nullopt};
        const Report r =
            check_motion(one, Synchronization::Time, t + cruise, std::span<const Motion>(&m, 1));
        if (r.ok()) best = t + cruise;
      }
    }
  }
  return best;
}

TEST(Property, NeverSlowerThanABruteForceSearch) {
  const std::uint64_t count = std::max<std::uint64_t>(50, g_config.count / 1000);
  const std::uint64_t seed = 4000004 + g_config.seed;
  std::uint64_t failures = 0, bounded = 0;
  std::string shown;
  Rng rng;
  for (std::uint64_t i = 0; i < count; ++i) {
    rng.seed(case_seed(seed, i));
    DofProblem d;
    random_dof(rng, d, chance(rng, 0.5) ? Start::Rest : Start::Inside, chance(rng, 0.3));
    d.target.a = 0.0;
    d.target.v = chance(rng, 0.5) ? 0.0 : uniform(rng, d.limits.v_min, d.limits.v_max);
    const Plan p = plan(d);
    if (is_error(p.result)) {
      ++failures;
      shown += std::string("  ") + to_string(p.result) + ": " +
               to_json_line("brute-" + std::to_string(i), {&d, 1}, Synchronization::Time) + "\n";
      continue;
    }
    const double ub = brute_force(d, 120, 12);
    if (!std::isfinite(ub)) continue;
    ++bounded;
    if (p.duration() > ub * (1 + 1e-9) + 1e-12) {
      ++failures;
      if (failures <= 8) {
        char buffer[160];
        std::snprintf(buffer, sizeof buffer,
                      "  duration %.17g, brute force found %.17g: ", p.duration(), ub);
        shown += buffer +
                 to_json_line("brute-" + std::to_string(i), {&d, 1}, Synchronization::Time) + "\n";
      }
    }
  }
  std::printf(
      "[ property ] NeverSlowerThanABruteForceSearch: %llu cases, %llu with a bound, "
      "%llu failed\n",
      static_cast<unsigned long long>(count), static_cast<unsigned long long>(bounded),
      static_cast<unsigned long long>(failures));
  EXPECT_EQ(failures, 0u) << shown;
  EXPECT_GT(bounded, count / 2);
}

TEST(Property, BruteForceFindsTheKnownOptimum) {
  // The search itself: rest to rest over 10 with v 2, a 1, j 1 has the optimum 8 on the grid.
  const DofProblem d = make_dof({0, 0, 0}, {10, 0, 0}, 2, 1, 1);
  EXPECT_NEAR(brute_force(d, 120, 12), 8.0, 1e-12);
}

}  // namespace
}  // namespace steady::otg::testing

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  using steady::otg::testing::g_config;
  auto env = [](const char* name) -> const char* { return std::getenv(name); };
  if (const char* s = env("STEADY_PROPERTY_COUNT")) g_config.count = std::strtoull(s, nullptr, 10);
  if (const char* s = env("STEADY_PROPERTY_SEED")) g_config.seed = std::strtoull(s, nullptr, 10);
  if (const char* s = env("STEADY_PROPERTY_JOBS"))
    g_config.jobs = static_cast<unsigned>(std::atoi(s));
  if (const char* s = env("STEADY_PROPERTY_DUMP")) g_config.dump = s;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--count" && has_value)
      g_config.count = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--seed" && has_value)
      g_config.seed = std::strtoull(argv[++i], nullptr, 10);
    else if (arg == "--jobs" && has_value)
      g_config.jobs = static_cast<unsigned>(std::atoi(argv[++i]));
    else if (arg == "--show" && has_value)
      g_config.show = std::atoi(argv[++i]);
    else if (arg == "--dump" && has_value)
      g_config.dump = argv[++i];
    else {
      std::fprintf(
          stderr,
          "unknown argument %s (use --count N, --seed S, --jobs J, --show K, --dump FILE)\n",
          arg.c_str());
      return 2;
    }
  }
  return RUN_ALL_TESTS();
}
