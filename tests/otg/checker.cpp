#include "checker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

namespace steady::otg::testing {
namespace {

// The checker integrates in Real: double by default, the sequential per-segment integration
// that verify_otg.py and Profile::at do; long double with CheckOptions::exact, so that its
// reference does not share the solver's rounding (x86-64: 64-bit mantissa).
template <class Real>
struct RealState {
  Real p{0}, v{0}, a{0};
};

template <class Real>
RealState<Real> integrate_real(const RealState<Real>& s, std::type_identity_t<Real> j,
                               std::type_identity_t<Real> t) {
  return {s.p + t * (s.v + t * (s.a / 2 + t * j / 6)), s.v + t * (s.a + t * j / 2), s.a + t * j};
}

template <class Real>
RealState<Real> to_real(const State& s) {
  return {s.p, s.v, s.a};
}

/// Smallest and largest velocity over a segment: the ends and the stationary point
/// (a + j tau = 0) when it lies inside.
template <class Real>
void velocity_range(const RealState<Real>& s, std::type_identity_t<Real> j,
                    std::type_identity_t<Real> t, Real& lo, Real& hi) {
  const Real v_end = s.v + t * (s.a + t * j / 2);
  lo = std::min(s.v, v_end);
  hi = std::max(s.v, v_end);
  if (j != 0) {
    const Real tc = -s.a / j;
    if (tc > 0 && tc < t) {
      const Real vc = s.v + tc * (s.a + tc * j / 2);
      lo = std::min(lo, vc);
      hi = std::max(hi, vc);
    }
  }
}

/// Smallest and largest position over a segment, with the times (relative to the segment
/// start) where they occur: the ends and the roots of v + a tau + j tau^2 / 2 inside.
template <class Real>
struct PositionRange {
  Real lo, t_lo, hi, t_hi;
};

template <class Real>
PositionRange<Real> position_range(const RealState<Real>& s, std::type_identity_t<Real> j,
                                   std::type_identity_t<Real> t) {
  const Real p_end = integrate_real(s, j, t).p;
  PositionRange<Real> r{s.p, 0, s.p, 0};
  auto consider = [&r](Real p, Real tau) {
    if (p < r.lo) r.lo = p, r.t_lo = tau;
    if (p > r.hi) r.hi = p, r.t_hi = tau;
  };
  consider(p_end, t);
  // Roots of (j/2) tau^2 + a tau + v = 0, in the cancellation-free form (a tiny j must not
  // lose the root near -v/a).
  Real roots[2];
  int n = 0;
  const Real A = j / 2, B = s.a, C = s.v;
  if (A == 0) {
    if (B != 0) roots[n++] = -C / B;
  } else {
    const Real disc = B * B - 4 * A * C;
    if (disc >= 0) {
      const Real q = -(B + std::copysign(std::sqrt(disc), B)) / 2;
      if (q != 0) {
        roots[n++] = q / A;
        roots[n++] = C / q;
      } else {
        roots[n++] = 0;  // B = 0 and C = 0
      }
    }
  }
  for (int i = 0; i < n; ++i) {
    if (roots[i] > 0 && roots[i] < t) consider(integrate_real(s, j, roots[i]).p, roots[i]);
  }
  return r;
}

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
  char buffer[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buffer, sizeof buffer, format, args);
  va_end(args);
  return buffer;
}

double tol_of(double bound, const CheckOptions& o) {
  return o.limit_tol * std::max(o.limit_floor, std::abs(bound));
}

/// The state of a motion at time t, integrated by the checker (zero jerk after the end).
template <class Real>
RealState<Real> state_at(const State& start, std::span<const Segment> segments, Real t) {
  RealState<Real> s = to_real<Real>(start);
  for (const Segment& seg : segments) {
    const Real d = seg.duration;
    if (t <= d) return integrate_real(s, seg.jerk, std::max<Real>(t, 0));
    s = integrate_real(s, seg.jerk, d);
    t -= d;
  }
  return integrate_real(s, 0, t);
}

const char* interface_name(Interface i) {
  return i == Interface::Position ? "position" : "velocity";
}

const char* sync_name(Synchronization s) {
  switch (s) {
    case Synchronization::Time:
      return "time";
    case Synchronization::Phase:
      return "phase";
    case Synchronization::None:
      return "none";
    case Synchronization::TimeIfNecessary:
      return "time_if_necessary";
  }
  return "time";
}

}  // namespace

std::string Report::str(const char* indent) const {
  std::string out;
  for (const std::string& v : violations) out += indent + v + "\n";
  return out;
}

void Report::add(int dof, const std::string& what) {
  violations.push_back(dof >= 0 ? fmt("dof %d: ", dof) + what : what);
}

bool inside_limits(const DofProblem& d, double v, double a, const CheckOptions& o) {
  const Limits& l = d.limits;
  if (a > l.a_max + tol_of(l.a_max, o) || a < l.a_min - tol_of(l.a_min, o)) return false;
  if (d.interface == Interface::Velocity) return true;
  double v_peak = v, v_low = v;
  if (l.j_max > 0) {
    if (a > 0) v_peak = v + a * a / (2 * l.j_max);
    if (a < 0) v_low = v - a * a / (2 * l.j_max);
  } else {  // without jerk the acceleration never changes
    if (a > 0) v_peak = std::numeric_limits<double>::infinity();
    if (a < 0) v_low = -std::numeric_limits<double>::infinity();
  }
  return v_peak <= l.v_max + tol_of(l.v_max, o) && v_low >= l.v_min - tol_of(l.v_min, o);
}

namespace {

template <class Real>
Report check_motion_t(std::span<const DofProblem> problems, Synchronization sync,
                      double reported_duration, std::span<const Motion> motions,
                      const CheckOptions& o) {
  Report report;
  if (motions.size() != problems.size()) {
    report.add(-1, fmt("%zu DOFs exported, %zu expected", motions.size(), problems.size()));
    return report;
  }
  std::vector<double> end_time(problems.size(), 0.0);
  struct End {
    RealState<Real> hold{};             // the state the DOF holds after its end (free steps taken)
    Real p_lo{0}, p_hi{0}, scale_p{1};  // its position range over the segments
  };
  std::vector<End> ends(problems.size());
  bool any_enabled = false;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const int dof = static_cast<int>(k);
    const DofProblem& d = problems[k];
    const Limits& l = d.limits;
    const std::vector<Segment>& segments = motions[k].segments;
    if (!d.enabled) {
      for (std::size_t i = 0; i < segments.size(); ++i) {
        if (segments[i].jerk != 0.0 && segments[i].duration > 0.0) {
          report.add(dof, fmt("disabled, but segment %zu has jerk %.17g", i, segments[i].jerk));
          break;
        }
      }
      continue;
    }
    any_enabled = true;
    const bool position = d.interface == Interface::Position;
    RealState<Real> s = to_real<Real>(d.current);
    Real scale_p = std::max({Real(1), std::abs(s.p), std::abs(Real(d.target.p))});
    Real scale_v = std::max({Real(1), std::abs(s.v), std::abs(Real(d.target.v))});
    Real scale_a = std::max({Real(1), std::abs(s.a), std::abs(Real(d.target.a))});
    bool inside = inside_limits(d, d.current.v, d.current.a, o);
    Real p_lo = s.p, p_hi = s.p;  // position range, for the position limits
    Real t_total = 0;
    int reported_limit_violations = 0;
    const bool j_free = std::isinf(l.j_max);
    const std::vector<double>& set_a = motions[k].set_acceleration;
    const std::vector<double>& set_v = motions[k].set_velocity;
    const bool stepped = set_a.size() == segments.size() && set_v.size() == segments.size();
    if (!stepped && !(set_a.empty() && set_v.empty())) {
      report.add(dof, "the values set at segments' starts do not match the segments");
    }
    for (std::size_t i = 0; i < segments.size(); ++i) {
      const double dt = segments[i].duration;
      const double j = segments[i].jerk;
      if (!std::isfinite(dt) || !std::isfinite(j) || dt < 0.0) {
        report.add(dof, fmt("segment %zu: bad segment (%.17g s, jerk %.17g)", i, dt, j));
        break;
      }
      if (stepped && !(std::isnan(set_a[i]) && std::isnan(set_v[i]))) {
        // A step at the segment's start: the acceleration only where the jerk is unbounded,
        // the velocity only where the acceleration is unbounded in the step's direction.
        const double sa = set_a[i], sv = set_v[i];
        if (!std::isfinite(sa) || (!std::isnan(sv) && !std::isfinite(sv))) {
          report.add(dof, fmt("segment %zu: bad step (a %.17g, v %.17g)", i, sa, sv));
          break;
        }
        if (!j_free && std::abs(Real(sa) - s.a) > o.limit_tol * std::max(Real(1), std::abs(s.a))) {
          report.add(dof, fmt("segment %zu: acceleration step %.17g -> %.17g with bounded jerk", i,
                              static_cast<double>(s.a), sa));
        }
        s.a = sa;
        if (!std::isnan(sv)) {
          const bool free = j_free && (Real(sv) > s.v ? std::isinf(l.a_max) && l.a_max > 0
                                                      : std::isinf(l.a_min) && l.a_min < 0);
          if (!free && std::abs(Real(sv) - s.v) > o.limit_tol * std::max(Real(1), std::abs(s.v))) {
            report.add(dof,
                       fmt("segment %zu: velocity step %.17g -> %.17g with bounded acceleration", i,
                           static_cast<double>(s.v), sv));
          }
          s.v = sv;
          scale_v = std::max(scale_v, std::abs(s.v));
        }
        if (!inside)
          inside = inside_limits(d, static_cast<double>(s.v), static_cast<double>(s.a), o);
      }
      if (std::abs(j) > l.j_max * (1.0 + o.jerk_tol)) {
        report.add(dof, fmt("segment %zu: |jerk| %.17g > j_max %.17g", i, std::abs(j), l.j_max));
      }
      const RealState<Real> e = integrate_real(s, j, dt);
      Real v_lo, v_hi;
      velocity_range(s, j, dt, v_lo, v_hi);
      if (inside && reported_limit_violations < 3) {
        for (Real acc : {s.a, e.a}) {
          if (acc > l.a_max + tol_of(l.a_max, o) || acc < l.a_min - tol_of(l.a_min, o)) {
            report.add(dof, fmt("segment %zu: acceleration %.17g outside [%.17g, %.17g]", i,
                                static_cast<double>(acc), l.a_min, l.a_max));
            ++reported_limit_violations;
            break;
          }
        }
        if (position &&
            (v_hi > l.v_max + tol_of(l.v_max, o) || v_lo < l.v_min - tol_of(l.v_min, o))) {
          report.add(dof,
                     fmt("segment %zu: velocity range [%.17g, %.17g] outside [%.17g, %.17g]", i,
                         static_cast<double>(v_lo), static_cast<double>(v_hi), l.v_min, l.v_max));
          ++reported_limit_violations;
        }
      }
      const PositionRange<Real> pr = position_range(s, j, dt);
      scale_p = std::max({scale_p, std::abs(pr.lo), std::abs(pr.hi)});
      p_lo = std::min(p_lo, pr.lo);
      p_hi = std::max(p_hi, pr.hi);
      scale_v = std::max({scale_v, std::abs(v_lo), std::abs(v_hi)});
      scale_a = std::max(scale_a, std::abs(e.a));
      s = e;
      t_total += dt;
      if (!inside) inside = inside_limits(d, static_cast<double>(s.v), static_cast<double>(s.a), o);
    }
    end_time[k] = static_cast<double>(t_total);
    // Free steps at the end (as verify_otg.py): to the target acceleration where the jerk is
    // unbounded, and to the target velocity where the acceleration is unbounded that way.
    const bool v_free = j_free && (Real(d.target.v) > s.v ? std::isinf(l.a_max) && l.a_max > 0
                                                          : std::isinf(l.a_min) && l.a_min < 0);
    ends[k] = {s, p_lo, p_hi, scale_p};
    if (j_free) ends[k].hold.a = d.target.a;
    if (v_free) ends[k].hold.v = d.target.v;
    const double ep =
        position ? static_cast<double>(std::abs(s.p - Real(d.target.p)) / scale_p) : 0.0;
    const double ev =
        v_free ? 0.0 : static_cast<double>(std::abs(s.v - Real(d.target.v)) / scale_v);
    const double ea =
        j_free ? 0.0 : static_cast<double>(std::abs(s.a - Real(d.target.a)) / scale_a);
    report.worst_final_error = std::max({report.worst_final_error, ep, ev, ea});
    if (ep > o.final_pv_tol || ev > o.final_pv_tol || ea > o.final_a_tol) {
      report.add(dof,
                 fmt("final state (%.17g, %.17g, %.17g), target (%.17g, %.17g, %.17g): "
                     "off by (p %.3g, v %.3g, a %.3g) relative",
                     static_cast<double>(s.p), static_cast<double>(s.v), static_cast<double>(s.a),
                     d.target.p, d.target.v, d.target.a, ep, ev, ea));
    }
  }

  double longest = 0.0;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    if (problems[k].enabled) longest = std::max(longest, end_time[k]);
  }
  report.segments_duration = longest;
  // Position limits (as verify_otg.py: within the final-state tolerance of the largest
  // position met), over the segments and the hold (zero jerk from the final state, after the
  // free steps) of a DOF that ends before the trajectory's duration.
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const Limits& l = problems[k].limits;
    if (!problems[k].enabled || (!std::isfinite(l.p_max) && !std::isfinite(l.p_min))) continue;
    End& e = ends[k];
    if (longest > end_time[k]) {
      const PositionRange<Real> pr = position_range(e.hold, 0, Real(longest) - Real(end_time[k]));
      e.p_lo = std::min(e.p_lo, pr.lo);
      e.p_hi = std::max(e.p_hi, pr.hi);
      e.scale_p = std::max({e.scale_p, std::abs(pr.lo), std::abs(pr.hi)});
    }
    const Real p_tol_hi = o.final_pv_tol * std::max(e.scale_p, Real(std::abs(l.p_max)));
    const Real p_tol_lo = o.final_pv_tol * std::max(e.scale_p, Real(std::abs(l.p_min)));
    if ((std::isfinite(l.p_max) && e.p_hi > l.p_max + p_tol_hi) ||
        (std::isfinite(l.p_min) && e.p_lo < l.p_min - p_tol_lo)) {
      report.add(static_cast<int>(k),
                 fmt("position range [%.17g, %.17g] outside the position limits [%.17g, %.17g]",
                     static_cast<double>(e.p_lo), static_cast<double>(e.p_hi), l.p_min, l.p_max));
    }
  }
  if (!std::isfinite(reported_duration) ||
      std::abs(reported_duration - longest) > o.sync_tol * std::max(1.0, longest)) {
    report.add(
        -1, fmt("reported duration %.17g but the segments last %.17g", reported_duration, longest));
  }
  if (!any_enabled) return report;
  const double tol = o.sync_tol * std::max(1.0, reported_duration);
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const DofProblem& d = problems[k];
    if (!d.enabled) continue;
    const int dof = static_cast<int>(k);
    const std::optional<double>& t_min = motions[k].minimum_duration;
    // Time-if-necessary leaves a DOF at rest at its target unsynchronized (synchronization.hpp).
    if (sync == Synchronization::None ||
        (sync == Synchronization::TimeIfNecessary && d.target.v == 0.0 && d.target.a == 0.0)) {
      if (t_min && std::abs(end_time[k] - *t_min) > o.sync_tol * std::max(1.0, *t_min)) {
        report.add(dof, fmt("without synchronization ends at %.17g, its minimum is %.17g",
                            end_time[k], *t_min));
      }
      continue;
    }
    if (d.interface == Interface::Position || o.sync_velocity_dofs) {
      if (std::abs(end_time[k] - reported_duration) > tol) {
        report.add(
            dof, fmt("%s-synchronized %s DOF ends at %.17g, the trajectory at %.17g",
                     sync_name(sync), interface_name(d.interface), end_time[k], reported_duration));
      }
    }
    if (t_min && *t_min > reported_duration + tol) {
      report.add(dof, fmt("minimum duration %.17g exceeds the synchronized duration %.17g", *t_min,
                          reported_duration));
    }
  }
  return report;
}

template <class Real>
Report check_profiles_t(std::span<const DofProblem> problems, Synchronization sync,
                        double reported_duration, std::span<const Profile* const> profiles,
                        std::span<const double> minimum_durations, const CheckOptions& o) {
  std::vector<Motion> motions(profiles.size());
  for (std::size_t k = 0; k < profiles.size(); ++k) {
    motions[k].segments.assign(profiles[k]->begin(), profiles[k]->end());
    if (k < minimum_durations.size()) motions[k].minimum_duration = minimum_durations[k];
  }
  Report report = check_motion_t<Real>(problems, sync, reported_duration, motions, o);
  if (profiles.size() != problems.size()) return report;

  for (std::size_t k = 0; k < problems.size(); ++k) {
    const int dof = static_cast<int>(k);
    const DofProblem& d = problems[k];
    const Profile& profile = *profiles[k];
    const State& st = profile.start();
    if (st.p != d.current.p || st.v != d.current.v || st.a != d.current.a) {
      report.add(dof, fmt("profile starts at (%.17g, %.17g, %.17g), not at the current state "
                          "(%.17g, %.17g, %.17g)",
                          st.p, st.v, st.a, d.current.p, d.current.v, d.current.a));
      continue;
    }
    // The motion a disabled DOF must follow: its current state with zero jerk.
    static const std::vector<Segment> kNone;
    const std::span<const Segment> segments =
        d.enabled ? std::span<const Segment>(motions[k].segments) : std::span<const Segment>(kNone);

    // Sample times: every boundary on both sides, every midpoint, the end, after the end.
    std::vector<double> times{0.0};
    Real t = 0;
    for (const Segment& seg : segments) {
      times.push_back(static_cast<double>(t + Real(seg.duration) / 2));
      t += seg.duration;
      const double b = static_cast<double>(t);
      times.push_back(std::nextafter(b, 0.0));
      times.push_back(b);
      times.push_back(std::nextafter(b, std::numeric_limits<double>::infinity()));
    }
    times.push_back(reported_duration);
    times.push_back(reported_duration / 3.0);
    times.push_back(reported_duration * 1.25 + 0.5);
    Real scale_p = 1, scale_v = 1, scale_a = 1;
    std::vector<RealState<Real>> expected(times.size());
    for (std::size_t i = 0; i < times.size(); ++i) {
      expected[i] = state_at<Real>(st, segments, times[i]);
      scale_p = std::max(scale_p, std::abs(expected[i].p));
      scale_v = std::max(scale_v, std::abs(expected[i].v));
      scale_a = std::max(scale_a, std::abs(expected[i].a));
    }
    // Sampling at an absolute time t subtracts segment durations in double: the local time
    // is off by a few ulps of t, which moves p, v, a by their rates times that.
    Real j_abs = 0;
    for (const Segment& seg : segments) j_abs = std::max(j_abs, Real(std::abs(seg.jerk)));
    for (std::size_t i = 0; i < times.size(); ++i) {
      const State got = profile.at(times[i]);
      const RealState<Real>& e = expected[i];
      const Real dt = 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, times[i]);
      if (std::abs(got.p - e.p) > o.sample_tol * scale_p + scale_v * dt ||
          std::abs(got.v - e.v) > o.sample_tol * scale_v + scale_a * dt ||
          std::abs(got.a - e.a) > o.sample_tol * scale_a + j_abs * dt) {
        report.add(
            dof, fmt("%sstate at t = %.17g is (%.17g, %.17g, %.17g), the integrated "
                     "segments give (%.17g, %.17g, %.17g)",
                     d.enabled ? "sampled " : "disabled, sampled ", times[i], got.p, got.v, got.a,
                     static_cast<double>(e.p), static_cast<double>(e.v), static_cast<double>(e.a)));
        break;
      }
    }
    if (!d.enabled) continue;

    // Position extrema over [0, duration()].
    RealState<Real> s = to_real<Real>(st);
    Real lo = s.p, hi = s.p;
    for (const Segment& seg : segments) {
      const PositionRange<Real> r = position_range(s, seg.jerk, seg.duration);
      lo = std::min(lo, r.lo);
      hi = std::max(hi, r.hi);
      s = integrate_real(s, seg.jerk, seg.duration);
    }
    const PositionExtrema ex = profile.position_extrema();
    const Real tol_p = o.sample_tol * scale_p;
    if (std::abs(ex.p_min - lo) > tol_p || std::abs(ex.p_max - hi) > tol_p) {
      report.add(dof, fmt("position extrema [%.17g, %.17g], the segments give [%.17g, %.17g]",
                          ex.p_min, ex.p_max, static_cast<double>(lo), static_cast<double>(hi)));
    } else if (std::abs(state_at<Real>(st, segments, ex.t_min).p - lo) > tol_p ||
               std::abs(state_at<Real>(st, segments, ex.t_max).p - hi) > tol_p) {
      report.add(dof, fmt("position extrema times %.17g, %.17g do not hold the extrema", ex.t_min,
                          ex.t_max));
    }
  }
  return report;
}

}  // namespace

Report check_motion(std::span<const DofProblem> problems, Synchronization sync,
                    double reported_duration, std::span<const Motion> motions,
                    const CheckOptions& o) {
  return o.exact ? check_motion_t<long double>(problems, sync, reported_duration, motions, o)
                 : check_motion_t<double>(problems, sync, reported_duration, motions, o);
}

Report check_profiles(std::span<const DofProblem> problems, Synchronization sync,
                      double reported_duration, std::span<const Profile* const> profiles,
                      std::span<const double> minimum_durations, const CheckOptions& o) {
  return o.exact ? check_profiles_t<long double>(problems, sync, reported_duration, profiles,
                                                 minimum_durations, o)
                 : check_profiles_t<double>(problems, sync, reported_duration, profiles,
                                            minimum_durations, o);
}

// ---------------------------------------------------------------------------------------
// JSON Lines.

namespace {

using nlohmann::json;

bool number_array(const json& j, const char* name, std::size_t n, std::vector<double>& out,
                  double fallback, std::string& error) {
  out.assign(n, fallback);
  const auto it = j.find(name);
  if (it == j.end() || it->is_null()) return true;
  if (!it->is_array() || it->size() != n) {
    error = fmt("\"%s\" must be an array of %zu numbers", name, n);
    return false;
  }
  for (std::size_t k = 0; k < n; ++k) {
    const json& x = (*it)[k];
    if (x.is_null()) continue;
    if (x.is_string()) {  // an unbounded limit: "inf", "+inf" or "-inf"
      const std::string v = x.get<std::string>();
      if (v == "inf" || v == "+inf" || v == "-inf") {
        out[k] = v == "-inf" ? -std::numeric_limits<double>::infinity()
                             : std::numeric_limits<double>::infinity();
        continue;
      }
    }
    if (!x.is_number()) {
      error = fmt("\"%s\"[%zu] is not a number", name, k);
      return false;
    }
    out[k] = x.get<double>();
  }
  return true;
}

std::string id_of(const json& j) {
  const auto it = j.find("id");
  if (it == j.end()) return "";
  return it->is_string() ? it->get<std::string>() : it->dump();
}

bool parse_interface(const std::string& s, Interface& out) {
  if (s == "position") return out = Interface::Position, true;
  if (s == "velocity") return out = Interface::Velocity, true;
  return false;
}

void append_number(std::string& out, double x) {
  if (std::isinf(x)) {  // an unbounded limit, as the batch contract writes it
    out += x > 0 ? "\"inf\"" : "\"-inf\"";
    return;
  }
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  out += buffer;
}

}  // namespace

bool parse_case(const std::string& line, OracleCase& out, std::string& error) {
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    error = "not a JSON object";
    return false;
  }
  out = OracleCase{};
  out.id = id_of(j);
  const auto cp = j.find("current_position");
  if (cp == j.end() || !cp->is_array() || cp->empty()) {
    error = "\"current_position\" missing";
    return false;
  }
  const std::size_t n = cp->size();
  std::vector<double> p0, v0, a0, pf, vf, af, v_max, a_max, j_max, v_min, a_min, p_min, p_max;
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!number_array(j, "current_position", n, p0, 0.0, error) ||
      !number_array(j, "current_velocity", n, v0, 0.0, error) ||
      !number_array(j, "current_acceleration", n, a0, 0.0, error) ||
      !number_array(j, "target_position", n, pf, 0.0, error) ||
      !number_array(j, "target_velocity", n, vf, 0.0, error) ||
      !number_array(j, "target_acceleration", n, af, 0.0, error) ||
      !number_array(j, "max_velocity", n, v_max, inf, error) ||
      !number_array(j, "max_acceleration", n, a_max, nan, error) ||
      !number_array(j, "max_jerk", n, j_max, nan, error) ||
      !number_array(j, "min_velocity", n, v_min, nan, error) ||
      !number_array(j, "min_acceleration", n, a_min, nan, error) ||
      !number_array(j, "min_position", n, p_min, -inf, error) ||
      !number_array(j, "max_position", n, p_max, inf, error)) {
    return false;
  }
  Interface interface = Interface::Position;
  std::vector<Interface> per_dof_interface;  // "interface" as an array (the contract's form)
  if (const auto it = j.find("interface"); it != j.end()) {
    bool ok = it->is_string() ? parse_interface(it->get<std::string>(), interface) : it->is_array();
    for (std::size_t k = 0; ok && it->is_array() && k < it->size(); ++k) {
      per_dof_interface.push_back(Interface::Position);
      ok = (*it)[k].is_string() &&
           parse_interface((*it)[k].get<std::string>(), per_dof_interface.back());
    }
    if (!ok || (it->is_array() && it->size() != n)) {
      error = "\"interface\" must be \"position\" or \"velocity\", or one of them per DOF";
      return false;
    }
  }
  std::vector<Interface> interfaces(n, interface);
  if (!per_dof_interface.empty()) interfaces = per_dof_interface;
  if (const auto it = j.find("interfaces"); it != j.end() && it->is_array()) {
    for (std::size_t k = 0; k < n && k < it->size(); ++k) {
      if (!(*it)[k].is_string() || !parse_interface((*it)[k].get<std::string>(), interfaces[k])) {
        error = "\"interfaces\" entries must be \"position\" or \"velocity\"";
        return false;
      }
    }
  }
  auto parse_sync = [](const json& v, Synchronization& sync) {
    const std::string s = v.is_string() ? v.get<std::string>() : "";
    if (s == "time")
      sync = Synchronization::Time;
    else if (s == "phase")
      sync = Synchronization::Phase;
    else if (s == "none")
      sync = Synchronization::None;
    else if (s == "time_if_necessary")
      sync = Synchronization::TimeIfNecessary;
    else
      return false;
    return true;
  };
  if (const auto it = j.find("synchronization"); it != j.end()) {
    bool ok = it->is_array() ? it->size() == n : parse_sync(*it, out.synchronization);
    for (std::size_t k = 0; ok && it->is_array() && k < n; ++k) {
      out.per_dof_synchronization.push_back(Synchronization::Time);
      ok = parse_sync((*it)[k], out.per_dof_synchronization.back());
    }
    if (!ok) {
      error =
          "\"synchronization\" must be \"time\", \"phase\", \"none\" or \"time_if_necessary\", "
          "or one of them per DOF";
      return false;
    }
  }
  if (const auto it = j.find("minimum_duration"); it != j.end() && it->is_number()) {
    out.minimum_duration = it->get<double>();
  }
  if (const auto it = j.find("duration_discretization"); it != j.end() && it->is_string()) {
    out.discrete = it->get<std::string>() == "discrete";
  }
  if (const auto it = j.find("cycle_time"); it != j.end() && it->is_number()) {
    out.cycle_time = it->get<double>();
  }
  std::vector<bool> enabled(n, true);
  if (const auto it = j.find("enabled"); it != j.end() && it->is_array()) {
    for (std::size_t k = 0; k < n && k < it->size(); ++k)
      enabled[k] = (*it)[k].is_boolean() ? (*it)[k].get<bool>() : true;
  }
  if (const auto it = j.find("expected_result"); it != j.end() && it->is_string()) {
    const std::string e = it->get<std::string>();
    out.error_allowed = e == "ok_or_error";
    out.expect_error = e != "ok" && !out.error_allowed;
  }
  if (const auto it = j.find("lower_bound_duration"); it != j.end() && it->is_number()) {
    out.lower_bound_duration = it->get<double>();
  }
  if (const auto it = j.find("expected_duration"); it != j.end() && it->is_number()) {
    out.expected_duration = it->get<double>();
  }
  out.reference_failed = j.contains("reference_failed");
  out.problems.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    DofProblem& d = out.problems[k];
    d.current = {p0[k], v0[k], a0[k]};
    d.target = {pf[k], vf[k], af[k]};
    d.limits.v_max = v_max[k];
    d.limits.v_min = std::isnan(v_min[k]) ? -v_max[k] : v_min[k];
    d.limits.a_max = a_max[k];
    d.limits.a_min = std::isnan(a_min[k]) ? -a_max[k] : a_min[k];
    d.limits.j_max = j_max[k];
    d.limits.p_min = p_min[k];
    d.limits.p_max = p_max[k];
    d.enabled = enabled[k];
    d.interface = interfaces[k];
  }
  return true;
}

bool parse_result(const std::string& line, OracleResult& out, std::string& error) {
  const json j = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) {
    error = "not a JSON object";
    return false;
  }
  out = OracleResult{};
  out.id = id_of(j);
  if (const auto it = j.find("result"); it != j.end() && it->is_string()) {
    out.result = it->get<std::string>();
  }
  if (const auto it = j.find("message"); it != j.end() && it->is_string()) {
    out.message = it->get<std::string>();
  }
  if (const auto it = j.find("duration"); it != j.end() && it->is_number()) {
    out.duration = it->get<double>();
  }
  if (const auto it = j.find("dofs"); it != j.end() && it->is_array()) {
    for (const json& dof : *it) {
      Motion m;
      const auto segs = dof.is_object() ? dof.find("segments") : dof.end();
      if (dof.is_object() && segs != dof.end() && segs->is_array()) {
        bool stepped = false;
        for (const json& seg : *segs) {
          bool numbers = seg.is_array() && seg.size() >= 2 && seg.size() <= 4;
          for (std::size_t i = 0; numbers && i < seg.size(); ++i) numbers = seg[i].is_number();
          if (!numbers) {
            error =
                "a segment is not [duration, jerk], [duration, jerk, acceleration] or "
                "[duration, jerk, acceleration, velocity] (numbers)";
            return false;
          }
          m.segments.push_back({seg[0].get<double>(), seg[1].get<double>()});
          const double nan = std::numeric_limits<double>::quiet_NaN();
          m.set_acceleration.push_back(seg.size() >= 3 ? seg[2].get<double>() : nan);
          m.set_velocity.push_back(seg.size() == 4 ? seg[3].get<double>() : nan);
          stepped = stepped || seg.size() > 2;
        }
        if (!stepped) m.set_acceleration.clear(), m.set_velocity.clear();
      }
      out.dofs.push_back(std::move(m));
    }
  }
  return true;
}

std::string to_json_line(const std::string& id, std::span<const DofProblem> problems,
                         Synchronization sync) {
  std::string out = "{\"id\": " + json(id).dump();
  const Interface first = problems.empty() ? Interface::Position : problems[0].interface;
  bool mixed = false;
  for (const DofProblem& d : problems) mixed = mixed || d.interface != first;
  out += ", \"interface\": ";
  if (mixed) {  // the contract's per-DOF form
    out += "[";
    for (std::size_t k = 0; k < problems.size(); ++k) {
      out += k ? ", \"" : "\"";
      out += interface_name(problems[k].interface);
      out += "\"";
    }
    out += "]";
  } else {
    out += "\"";
    out += interface_name(first);
    out += "\"";
  }
  out += ", \"synchronization\": \"";
  out += sync_name(sync);
  out += "\"";
  auto field = [&](const char* name, auto get) {
    out += ", \"";
    out += name;
    out += "\": [";
    for (std::size_t k = 0; k < problems.size(); ++k) {
      if (k) out += ", ";
      append_number(out, get(problems[k]));
    }
    out += "]";
  };
  field("current_position", [](const DofProblem& d) { return d.current.p; });
  field("current_velocity", [](const DofProblem& d) { return d.current.v; });
  field("current_acceleration", [](const DofProblem& d) { return d.current.a; });
  field("target_position", [](const DofProblem& d) { return d.target.p; });
  field("target_velocity", [](const DofProblem& d) { return d.target.v; });
  field("target_acceleration", [](const DofProblem& d) { return d.target.a; });
  field("max_velocity", [](const DofProblem& d) { return d.limits.v_max; });
  field("min_velocity", [](const DofProblem& d) { return d.limits.v_min; });
  field("max_acceleration", [](const DofProblem& d) { return d.limits.a_max; });
  field("min_acceleration", [](const DofProblem& d) { return d.limits.a_min; });
  field("max_jerk", [](const DofProblem& d) { return d.limits.j_max; });
  bool position_limits = false;
  for (const DofProblem& d : problems) {
    position_limits =
        position_limits || std::isfinite(d.limits.p_min) || std::isfinite(d.limits.p_max);
  }
  if (position_limits) {
    // Finite stand-ins for an absent side (the JSON numbers have no infinity).
    field("min_position", [](const DofProblem& d) {
      return std::isfinite(d.limits.p_min) ? d.limits.p_min : -1e300;
    });
    field("max_position", [](const DofProblem& d) {
      return std::isfinite(d.limits.p_max) ? d.limits.p_max : 1e300;
    });
  }
  out += ", \"enabled\": [";
  for (std::size_t k = 0; k < problems.size(); ++k) {
    out += k ? ", " : "";
    out += problems[k].enabled ? "true" : "false";
  }
  out += "]";
  out += "}";
  return out;
}

OracleVerdict check_oracle_case(const OracleCase& c, const OracleResult* result,
                                double duration_tol, const CheckOptions& options) {
  OracleVerdict verdict;
  if (result == nullptr) {
    verdict.report.add(-1, "no result line");
    return verdict;
  }
  if (c.expect_error) {
    if (result->result == "ok") verdict.report.add(-1, "result ok where an error was expected");
    return verdict;
  }
  if (result->result != "ok") {
    if (c.error_allowed) return verdict;  // "ok_or_error": feasibility not known
    verdict.report.add(-1, "result \"" + result->result + "\": " + result->message);
    return verdict;
  }
  verdict.solved = true;
  double longest = 0.0;
  for (std::size_t k = 0; k < result->dofs.size() && k < c.problems.size(); ++k) {
    if (!c.problems[k].enabled) continue;
    double t = 0.0;
    for (const Segment& s : result->dofs[k].segments) t += s.duration;
    longest = std::max(longest, t);
  }
  // Per-DOF synchronization: the limits and final states as without synchronization, then the
  // synchronized DOFs' ends here (as verify_otg.py: they end together at the longest DOF's end).
  const bool per_dof = !c.per_dof_synchronization.empty();
  verdict.report = check_motion(c.problems, per_dof ? Synchronization::None : c.synchronization,
                                result->duration.value_or(longest), result->dofs, options);
  const double tol = options.sync_tol * std::max(1.0, longest);
  bool any_synchronized = false;
  for (std::size_t k = 0; k < result->dofs.size() && k < c.problems.size(); ++k) {
    const DofProblem& d = c.problems[k];
    const Synchronization s = per_dof ? c.per_dof_synchronization[k] : c.synchronization;
    const bool synchronized =
        s == Synchronization::Time || s == Synchronization::Phase ||
        (s == Synchronization::TimeIfNecessary && !(d.target.v == 0.0 && d.target.a == 0.0));
    if (!d.enabled || !synchronized) continue;
    any_synchronized = true;
    double t = 0.0;
    for (const Segment& seg : result->dofs[k].segments) t += seg.duration;
    if (per_dof && std::abs(t - longest) > tol) {
      verdict.report.add(
          static_cast<int>(k),
          fmt("synchronized DOF ends at %.17g, the trajectory at %.17g", t, longest));
    }
  }
  if (any_synchronized && longest < c.minimum_duration - tol) {
    verdict.report.add(-1, fmt("duration %.17g is shorter than the minimum duration %.17g", longest,
                               c.minimum_duration));
  }
  if (c.discrete) {
    const double cycles = longest / c.cycle_time;
    if (std::abs(cycles - std::round(cycles)) > 1e-9 * std::max(1.0, cycles)) {
      verdict.report.add(-1, fmt("duration %.17g is not a multiple of the cycle time %.17g",
                                 longest, c.cycle_time));
    }
  }
  if (c.lower_bound_duration) {
    const double bound = *c.lower_bound_duration;
    const double gap = (verdict.report.segments_duration - bound) / std::max(1.0, bound);
    if (gap < -duration_tol) {
      verdict.report.add(-1, fmt("duration %.17g is shorter than the lower bound %.17g "
                                 "(relative %.3g)",
                                 verdict.report.segments_duration, bound, gap));
    }
  }
  if (c.expected_duration) {
    const double ref = *c.expected_duration;
    const double gap = (verdict.report.segments_duration - ref) / std::max(1.0, ref);
    verdict.gap = gap;
    if (gap > duration_tol) {
      verdict.report.add(-1,
                         fmt("duration %.17g is longer than the reference %.17g (relative %.3g)",
                             verdict.report.segments_duration, ref, gap));
    }
  }
  return verdict;
}

}  // namespace steady::otg::testing
