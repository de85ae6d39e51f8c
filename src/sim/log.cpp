#include "steady/sim/log.hpp"

#include <charconv>
#include <cmath>
#include <ostream>

#include "steady/sim/cartesian.hpp"

namespace steady::sim {
namespace {

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, res.ptr);
}

void append_json_string(std::string& out, const std::string& s) {
  out += '"';
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  out += '"';
}

// JSON has no NaN or infinity; they become null.
void append_json_number(std::string& out, double v) {
  if (!std::isfinite(v)) {
    out += "null";
    return;
  }
  append_number(out, v);
}

}  // namespace

std::string format_number(double value) {
  std::string s;
  append_number(s, value);
  return s;
}

std::string csv_header() {
  std::string h = "time";
  for (std::string_view d : kCartesianDofNames) {
    for (const char* col : {"sigma_", "cmd_p_", "cmd_v_", "cmd_a_", "meas_p_", "meas_v_"}) {
      h += ',';
      h += col;
      h += d;
    }
  }
  for (int j = 1; j <= 6; ++j) h += ",q_" + std::to_string(j);
  for (int j = 1; j <= 6; ++j) h += ",tau_" + std::to_string(j);
  for (std::size_t i = 0; i < kSensorChannels; ++i) {
    h += ',';
    h += to_string(static_cast<SensorChannel>(i));
  }
  return h;
}

void write_csv(std::ostream& out, const std::vector<CycleRecord>& records,
               const std::vector<std::string>& names) {
  out << csv_header() << '\n';
  std::string line;
  for (const CycleRecord& r : records) {
    line.clear();
    append_number(line, r.time);
    for (std::size_t k = 0; k < kCartesianDofs; ++k) {
      line += ',';
      line += r.sigma[k] < names.size() ? names[r.sigma[k]] : std::string("none");
      for (double v : {r.cmd_p[k], r.cmd_v[k], r.cmd_a[k], r.meas_p[k], r.meas_v[k]}) {
        line += ',';
        append_number(line, v);
      }
    }
    for (Eigen::Index j = 0; j < 6; ++j) {
      line += ',';
      append_number(line, r.q[j]);
    }
    for (Eigen::Index j = 0; j < 6; ++j) {
      line += ',';
      append_number(line, r.tau[j]);
    }
    for (double v : r.sensors.value) {
      line += ',';
      append_number(line, v);
    }
    line += '\n';
    out << line;
  }
}

std::string to_json_line(const SimEvent& e) {
  std::string s = "{\"time\": ";
  append_json_number(s, e.time);
  s += ", \"cycle\": " + std::to_string(e.cycle) + ", \"kind\": ";
  append_json_string(s, e.kind);
  s += ", \"detector\": ";
  append_json_string(s, e.detector);
  s += ", \"dofs\": [";
  for (std::size_t i = 0; i < e.dofs.size(); ++i) {
    if (i) s += ", ";
    append_json_string(s, e.dofs[i]);
  }
  s += "], \"value\": ";
  append_json_number(s, e.value);
  s += ", \"threshold\": ";
  append_json_number(s, e.threshold);
  s += ", \"reason\": ";
  append_json_string(s, e.reason);
  if (!e.from.empty() || !e.to.empty()) {
    s += ", \"from\": ";
    append_json_string(s, e.from);
    s += ", \"to\": ";
    append_json_string(s, e.to);
  }
  s += '}';
  return s;
}

void write_events(std::ostream& out, const std::vector<SimEvent>& events) {
  for (const SimEvent& e : events) out << to_json_line(e) << '\n';
}

}  // namespace steady::sim
