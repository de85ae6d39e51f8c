#include "steady/control/events.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>
#include <string>
#include <string_view>

namespace steady::control {

const char* to_string(EventKind kind) noexcept {
  switch (kind) {
    case EventKind::Detection:
      return "detection";
    case EventKind::Takeover:
      return "takeover";
    case EventKind::Escalation:
      return "escalation";
    case EventKind::Switch:
      return "switch";
    case EventKind::Release:
      return "release";
    case EventKind::Reset:
      return "reset";
    case EventKind::PrimitiveStarted:
      return "primitive_started";
    case EventKind::PrimitiveDone:
      return "primitive_done";
    case EventKind::PrimitiveRejected:
      return "primitive_rejected";
    case EventKind::Guard:
      return "guard";
    case EventKind::LimitsRejected:
      return "limits_rejected";
    case EventKind::SubmoduleError:
      return "submodule_error";
  }
  return "unknown";
}

namespace {

void append_string(std::string& out, std::string_view s) {
  out += '"';
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned>(c));
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

// Full double precision; JSON has no NaN or infinity, so those become null.
void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  out += buf;
}

}  // namespace

std::string to_json_line(const Event& event) {
  std::string out;
  out.reserve(256);
  out += "{\"cycle\": ";
  out += std::to_string(event.cycle);
  out += ", \"time\": ";
  append_number(out, event.time);
  out += ", \"kind\": ";
  append_string(out, to_string(event.kind));
  out += ", \"dofs\": [";
  bool first = true;
  for (std::size_t k : event.dofs) {
    if (!first) out += ", ";
    first = false;
    out += std::to_string(k);
  }
  out += "], \"detector\": ";
  append_string(out, event.detector.view());
  out += ", \"reason\": ";
  append_string(out, event.reason != nullptr ? event.reason : "");
  out += ", \"value\": ";
  append_number(out, event.value);
  out += ", \"threshold\": ";
  append_number(out, event.threshold);
  out += ", \"from\": ";
  append_string(out, event.from.view());
  out += ", \"to\": ";
  append_string(out, event.to.view());
  out += '}';
  return out;
}

std::size_t drain_json_lines(EventQueue& queue, std::ostream& out) {
  std::size_t count = 0;
  Event event;
  while (queue.pop(event)) {
    out << to_json_line(event) << '\n';
    ++count;
  }
  return count;
}

}  // namespace steady::control
