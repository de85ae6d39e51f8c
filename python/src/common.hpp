#pragma once
// Shared pieces of the bindings: conversions between C++ fields and Python values, and
// Fields<T>, which binds a struct's field as a property and as a keyword of its constructor
// with one line:
//
//   Fields fields(cls);   // cls: the py::class_ of Input
//   fields.add("max_jerk", &Input::max_jerk, "Jerk limit per DOF [unit/s^3].");
//
// Per-DOF vectors read as read-only numpy arrays (a copy: assign the whole field to change
// it) and are set from any sequence or array; per-DOF enums and flags also take one value for
// every DOF; optionals take None.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace steady::python {

namespace py = pybind11;

/// A read-only 1-D float64 array holding a copy of values.
inline py::array_t<double> readonly_array(const double* values, std::size_t n) {
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  std::copy(values, values + n, out.mutable_data());
  py::detail::array_proxy(out.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return out;
}

/// A 1-D float64 array from any sequence or array; ValueError naming `what` otherwise.
inline py::array_t<double, py::array::c_style | py::array::forcecast> as_vector(py::handle value,
                                                                                const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(value);
  if (!a || a.ndim() != 1) {
    throw py::value_error(std::string(what) + " must be a 1-D sequence of numbers");
  }
  return a;
}

template <class T>
struct Convert;

template <>
struct Convert<double> {
  static py::object get(double v) { return py::float_(v); }
  static void set(double& out, py::handle v, const char*) { out = py::cast<double>(v); }
};
template <>
struct Convert<bool> {
  static py::object get(bool v) { return py::bool_(v); }
  static void set(bool& out, py::handle v, const char*) { out = py::cast<bool>(v); }
};
template <>
struct Convert<std::size_t> {
  static py::object get(std::size_t v) { return py::int_(v); }
  static void set(std::size_t& out, py::handle v, const char*) { out = py::cast<std::size_t>(v); }
};

/// Enums: the bound enum's value, or its name as a string (any case).
template <class E>
requires std::is_enum_v<E>
struct Convert<E> {
  static py::object get(E v) { return py::cast(v); }
  static void set(E& out, py::handle v, const char* what) {
    if (py::isinstance<py::str>(v)) {
      const py::object type = py::type::of<E>();
      const std::string name = py::cast<std::string>(v);
      for (auto item : type.attr("__members__").cast<py::dict>()) {
        std::string key = py::cast<std::string>(item.first);
        std::string a = key, b = name;
        for (auto& c : a) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        for (auto& c : b) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        std::erase(a, '_');
        std::erase(b, '_');
        if (a == b) {
          out = py::cast<E>(item.second);
          return;
        }
      }
      throw py::value_error(std::string(what) + ": unknown name '" + name + "'");
    }
    out = py::cast<E>(v);
  }
};

template <>
struct Convert<std::vector<double>> {
  static py::object get(const std::vector<double>& v) { return readonly_array(v.data(), v.size()); }
  static void set(std::vector<double>& out, py::handle v, const char* what) {
    const auto a = as_vector(v, what);
    out.assign(a.data(), a.data() + a.size());
  }
};

/// Per-DOF flags and enums: a sequence, or one value for every DOF (the current size kept).
template <class E>
requires(std::is_enum_v<E> || std::is_same_v<E, bool>) struct Convert<std::vector<E>> {
  static py::object get(const std::vector<E>& v) {
    py::list out;
    for (E e : v) out.append(Convert<E>::get(e));
    return py::object(out);
  }
  static void set(std::vector<E>& out, py::handle v, const char* what) {
    const bool scalar = py::isinstance<py::str>(v) || !py::isinstance<py::iterable>(v) ||
                        (py::isinstance<py::array>(v) && py::cast<py::array>(v).ndim() == 0);
    if (scalar) {
      E e{};
      Convert<E>::set(e, v, what);
      for (auto&& x : out) x = e;
      return;
    }
    std::vector<E> values;
    for (auto item : py::cast<py::iterable>(v)) {
      E e{};
      Convert<E>::set(e, item, what);
      values.push_back(e);
    }
    out = std::move(values);
  }
};

/// Fixed per-DOF arrays of the control layer (kMaxDofs entries): a sequence sets the first
/// entries and keeps the rest; a number sets every entry.
template <std::size_t N>
struct Convert<std::array<double, N>> {
  static py::object get(const std::array<double, N>& v) { return readonly_array(v.data(), N); }
  static void set(std::array<double, N>& out, py::handle v, const char* what) {
    if (!py::isinstance<py::iterable>(v)) {
      out.fill(py::cast<double>(v));
      return;
    }
    const auto a = as_vector(v, what);
    if (static_cast<std::size_t>(a.size()) > N) {
      throw py::value_error(std::string(what) + ": " + std::to_string(a.size()) +
                            " values given, at most " + std::to_string(N));
    }
    std::copy(a.data(), a.data() + a.size(), out.begin());
  }
};

template <class T>
struct Convert<std::optional<T>> {
  static py::object get(const std::optional<T>& v) {
    return v ? Convert<T>::get(*v) : py::object(py::none());
  }
  static void set(std::optional<T>& out, py::handle v, const char* what) {
    if (v.is_none()) {
      out.reset();
      return;
    }
    T value = out ? *out : T{};
    Convert<T>::set(value, v, what);
    out = std::move(value);
  }
};

/// Fields of Class's C++ type bound as properties and as constructor keywords.
template <class Class>
class Fields {
 public:
  using T = typename Class::type;
  explicit Fields(Class& cls) : cls_(cls) {}

  /// A field read and written through Convert<F>.
  template <class F>
  Fields& add(const char* name, F T::*member, const char* doc) {
    cls_.def_property(
        name, [member](const T& self) { return Convert<F>::get(self.*member); },
        [member, name](T& self, py::handle v) { Convert<F>::set(self.*member, v, name); }, doc);
    setters_[name] = [member, name](T& self, py::handle v) {
      Convert<F>::set(self.*member, v, name);
    };
    return *this;
  }
  /// A field with its own getter and setter.
  template <class Get, class Set>
  Fields& add(const char* name, Get get, Set set, const char* doc) {
    cls_.def_property(name, get, set, doc);
    setters_[name] = [set](T& self, py::handle v) { set(self, v); };
    return *this;
  }

  /// Applies keyword arguments; TypeError for an unknown keyword.
  void apply(T& self, const py::kwargs& kwargs) const {
    for (auto item : kwargs) {
      const std::string key = py::cast<std::string>(item.first);
      const auto it = setters_.find(key);
      if (it == setters_.end()) {
        std::string known;
        for (const auto& [k, _] : setters_) known += (known.empty() ? "" : ", ") + k;
        throw py::type_error("unknown field '" + key + "' (fields: " + known + ")");
      }
      it->second(self, item.second);
    }
  }
  bool has(const std::string& name) const { return setters_.count(name) != 0; }

 private:
  Class cls_;
  std::map<std::string, std::function<void(T&, py::handle)>> setters_;
};

/// Python exceptions raised inside a callback the C++ side calls as noexcept (a Python
/// submodule or detector): kept here and raised again once the C++ call has returned.
void store_pending_error(py::error_already_set& error) noexcept;
void raise_pending_error();

void bind_otg(py::module_& m);
void bind_control(py::module_& m);
void bind_sim(py::module_& m);

}  // namespace steady::python
