#include "json_io.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "steady/otg/limits.hpp"
#include "steady/otg/profile.hpp"

namespace steady::otg_cli {
namespace {

using nlohmann::json;

// Strings that came from outside (ids, parser messages) may hold invalid UTF-8: replace it
// instead of throwing.
std::string dump(const json& value) {
  return value.dump(-1, ' ', false, json::error_handler_t::replace);
}

const json* find(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

// unbounded: a limit array, whose entries may also be the strings "inf" and "-inf".
std::vector<double> number_array(const json& field, const char* key, bool unbounded = false) {
  if (!field.is_array()) throw std::invalid_argument(std::string(key) + " must be an array");
  std::vector<double> out;
  out.reserve(field.size());
  for (std::size_t i = 0; i < field.size(); ++i) {
    if (unbounded && field[i].is_string()) {
      const std::string& text = field[i].get_ref<const std::string&>();
      if (text == "inf" || text == "-inf") {
        out.push_back(text == "inf" ? std::numeric_limits<double>::infinity()
                                    : -std::numeric_limits<double>::infinity());
        continue;
      }
    }
    if (!field[i].is_number()) {
      throw std::invalid_argument(std::string(key) + "[" + std::to_string(i) +
                                  "] must be a number, not " + dump(field[i]));
    }
    out.push_back(field[i].get<double>());
  }
  return out;
}

// An optional per-DOF array: absent keeps `target` (already sized with the default).
void read_numbers(const json& object, const char* key, std::vector<double>& target) {
  if (const json* field = find(object, key)) target = number_array(*field, key);
}

std::vector<double> required_numbers(const json& object, const char* key, bool unbounded = false) {
  const json* field = find(object, key);
  if (field == nullptr) throw std::invalid_argument(std::string(key) + " is required");
  return number_array(*field, key, unbounded);
}

std::string_view string_field(const json& object, const char* key, std::string_view fallback) {
  const json* field = find(object, key);
  if (field == nullptr) return fallback;
  if (!field->is_string()) throw std::invalid_argument(std::string(key) + " must be a string");
  return field->get_ref<const std::string&>();
}

otg::Interface interface_named(std::string_view name, const std::string& key) {
  if (name == "position") return otg::Interface::Position;
  if (name == "velocity") return otg::Interface::Velocity;
  throw std::invalid_argument(key + " must be \"position\" or \"velocity\", not \"" +
                              std::string(name) + "\"");
}

otg::Synchronization synchronization_named(std::string_view name, const std::string& key) {
  if (name == "time") return otg::Synchronization::Time;
  if (name == "phase") return otg::Synchronization::Phase;
  if (name == "none") return otg::Synchronization::None;
  if (name == "time_if_necessary") return otg::Synchronization::TimeIfNecessary;
  throw std::invalid_argument(key +
                              " must be \"time\", \"phase\", \"none\" or \"time_if_necessary\", "
                              "not \"" +
                              std::string(name) + "\"");
}

// A field that is one name for every DOF or an array of one name per DOF (kept at the length
// given: the generator reports a size mismatch). Absent: empty.
template <class T, class Named>
std::vector<T> names(const json& object, const char* key, Named named) {
  const json* field = find(object, key);
  if (field == nullptr) return {};
  if (field->is_string()) return {named(field->get_ref<const std::string&>(), key)};
  if (!field->is_array()) {
    throw std::invalid_argument(std::string(key) + " must be a string or an array of strings");
  }
  std::vector<T> out;
  for (std::size_t i = 0; i < field->size(); ++i) {
    const std::string item = std::string(key) + "[" + std::to_string(i) + "]";
    if (!(*field)[i].is_string()) throw std::invalid_argument(item + " must be a string");
    out.push_back(named((*field)[i].get_ref<const std::string&>(), item));
  }
  return out;
}

double number_field(const json& object, const char* key, double fallback) {
  const json* field = find(object, key);
  if (field == nullptr) return fallback;
  if (!field->is_number()) throw std::invalid_argument(std::string(key) + " must be a number");
  return field->get<double>();
}

// The optional fields of the durations (contract: "Optional fields").
void read_durations(const json& object, DynamicInput& in) {
  if (find(object, "minimum_duration") != nullptr) {
    in.minimum_duration = number_field(object, "minimum_duration", 0.0);
  }
  const std::string_view discretization =
      string_field(object, "duration_discretization", "continuous");
  if (discretization == "discrete") {
    in.duration_discretization = otg::DurationDiscretization::Discrete;
  } else if (discretization != "continuous") {
    throw std::invalid_argument(
        "duration_discretization must be \"continuous\" or \"discrete\", not \"" +
        std::string(discretization) + "\"");
  }
}

void read_enabled(const json& object, std::vector<bool>& enabled) {
  const json* field = find(object, "enabled");
  if (field == nullptr) return;
  if (!field->is_array()) throw std::invalid_argument("enabled must be an array");
  enabled.assign(field->size(), true);
  for (std::size_t i = 0; i < field->size(); ++i) {
    if (!(*field)[i].is_boolean()) {
      throw std::invalid_argument("enabled[" + std::to_string(i) + "] must be true or false");
    }
    enabled[i] = (*field)[i].get<bool>();
  }
}

// Throws std::invalid_argument naming the field when the object is not a problem.
DynamicInput read_input(const json& object) {
  std::vector<double> p0 = required_numbers(object, "current_position");
  if (p0.empty()) throw std::invalid_argument("current_position is empty: no DOFs");
  const std::vector<otg::Interface> interfaces =
      names<otg::Interface>(object, "interface", interface_named);
  const bool all_velocity = !interfaces.empty() &&
                            std::all_of(interfaces.begin(), interfaces.end(), [](otg::Interface i) {
                              return i == otg::Interface::Velocity;
                            });

  DynamicInput in(p0.size());
  in.current_position = std::move(p0);
  read_numbers(object, "current_velocity", in.current_velocity);
  read_numbers(object, "current_acceleration", in.current_acceleration);
  read_numbers(object, "target_position", in.target_position);
  read_numbers(object, "target_velocity", in.target_velocity);
  read_numbers(object, "target_acceleration", in.target_acceleration);
  if (find(object, "max_velocity") != nullptr) {
    in.max_velocity = required_numbers(object, "max_velocity", true);
  } else if (all_velocity) {
    // Not used by the velocity interface: no bound.
    in.max_velocity.assign(in.dofs(), std::numeric_limits<double>::infinity());
  } else {
    throw std::invalid_argument("max_velocity is required for the position interface");
  }
  in.max_acceleration = required_numbers(object, "max_acceleration", true);
  in.max_jerk = required_numbers(object, "max_jerk", true);
  if (const json* field = find(object, "min_velocity")) {
    in.min_velocity = number_array(*field, "min_velocity", true);
  }
  if (const json* field = find(object, "min_acceleration")) {
    in.min_acceleration = number_array(*field, "min_acceleration", true);
  }
  if (const json* field = find(object, "min_position")) {
    in.min_position = number_array(*field, "min_position", true);
  }
  if (const json* field = find(object, "max_position")) {
    in.max_position = number_array(*field, "max_position", true);
  }
  read_enabled(object, in.enabled);
  if (interfaces.size() == 1 && !find(object, "interface")->is_array()) {
    in.set_interface(interfaces[0]);
  } else if (!interfaces.empty()) {
    in.interface = interfaces;
  }
  const std::vector<otg::Synchronization> syncs =
      names<otg::Synchronization>(object, "synchronization", synchronization_named);
  if (syncs.size() == 1 && !find(object, "synchronization")->is_array()) {
    in.synchronization = syncs[0];
  } else if (!syncs.empty()) {
    in.per_dof_synchronization = syncs;
  }
  read_durations(object, in);
  return in;
}

void append_segments(std::string& out, const otg::Profile& profile) {
  out += "[";
  for (std::size_t i = 0; i < profile.size(); ++i) {
    if (i > 0) out += ",";
    out += "[";
    append_number(out, profile[i].duration);
    out += ",";
    append_number(out, profile[i].jerk);
    // A step at the segment's start: the values that hold from there (the contract's 3- and
    // 4-element segments). The free step at the end is not written.
    if (const otg::Step* step = profile.step_at(i)) {
      out += ",";
      append_number(out, step->a);
      if (step->sets_v) {
        out += ",";
        append_number(out, step->v);
      }
    }
    out += "]";
  }
  out += "]";
}

}  // namespace

ParsedProblem parse_problem(std::string_view text) {
  json value;
  try {
    value = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    ParsedProblem out;
    out.error = std::string("not JSON: ") + e.what();
    return out;
  }
  return read_problem(value);
}

ParsedProblem read_problem(const json& value) {
  ParsedProblem out;
  if (!value.is_object()) {
    out.error = "a problem must be a JSON object";
    return out;
  }
  if (const json* id = find(value, "id")) out.id = *id;
  try {
    out.input = read_input(value);
    out.cycle_time = number_field(value, "cycle_time", out.cycle_time);
  } catch (const std::invalid_argument& e) {
    out.error = e.what();
  }
  return out;
}

std::string_view result_name(otg::Result result) {
  return otg::is_error(result) ? std::string_view(otg::to_string(result)) : "ok";
}

std::string format_result(const json& id, otg::Result result, const otg::ErrorInfo& error,
                          const DynamicTrajectory& trajectory) {
  std::string out = "{\"id\":" + dump(id) + ",\"result\":\"";
  out += result_name(result);
  out += "\"";
  if (otg::is_error(result)) {
    out += ",\"message\":" + dump(std::string(error.message));
    out += "}";
    return out;
  }
  out += ",\"duration\":";
  append_number(out, trajectory.duration());
  out += ",\"dofs\":[";
  for (std::size_t k = 0; k < trajectory.dofs(); ++k) {
    if (k > 0) out += ",";
    const otg::Profile& profile = trajectory.profile(k);
    out += "{\"duration\":";
    append_number(out, profile.duration());
    out += ",\"segments\":";
    append_segments(out, profile);
    out += "}";
  }
  out += "]}";
  return out;
}

std::string format_invalid(const json& id, std::string_view message) {
  std::string out = "{\"id\":" + dump(id) + ",\"result\":\"";
  out += kInvalidInput;
  out += "\",\"message\":" + dump(std::string(message)) + "}";
  return out;
}

void append_number(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto end =
      std::to_chars(buffer, buffer + sizeof(buffer), value, std::chars_format::general, 17).ptr;
  out.append(buffer, end);
}

}  // namespace steady::otg_cli
