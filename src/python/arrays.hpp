// The numpy side of quadrotor_sim.core: batches as (rows x columns) float64
// arrays, checked whole before anything is applied, and output buffers
// filled in place. Glue only: no simulation logic, no ROS.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <vector>

#include "quadrotor_sim/core/dynamics/airframe.hpp"

namespace quadrotor_sim::python {

namespace py = pybind11;

/// A float64 C-order array; other number types convert (one copy of the whole batch).
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using OutArray = py::array_t<double, py::array::c_style>;

/// The columns of a batch, by name, for messages and for Python's *_COLUMNS.
using Columns = std::vector<const char*>;

/// rotor1 ... rotorN, N up to the core's kMaxRotors.
inline Columns rotor_columns(py::ssize_t n) {
  static const char* const names[] = {"rotor1",  "rotor2",  "rotor3",  "rotor4",  "rotor5",  "rotor6",
                                      "rotor7",  "rotor8",  "rotor9",  "rotor10", "rotor11", "rotor12",
                                      "rotor13", "rotor14", "rotor15", "rotor16"};
  static_assert(sizeof names / sizeof names[0] == kMaxRotors);
  return Columns(names, names + n);
}

/// Rows of `columns.size()` numbers, one per vehicle, read from a checked input.
class Rows {
 public:
  /// `a` must be (rows, columns) or (columns,) (one row for every vehicle),
  /// every number finite; otherwise ValueError naming `what`, the shape, the
  /// row and the column.
  Rows(const InArray& a, py::ssize_t rows, const Columns& columns, const std::string& what) : a_(a) {
    const auto cols = static_cast<py::ssize_t>(columns.size());
    const bool one_row = a.ndim() == 1 && a.shape(0) == cols;
    if (!one_row && !(a.ndim() == 2 && a.shape(0) == rows && a.shape(1) == cols)) {
      throw py::value_error(what + ": expected an array of shape (" + std::to_string(rows) + ", " +
                            std::to_string(cols) + ") or (" + std::to_string(cols) + ",), columns " +
                            join(columns) + "; got shape " + shape_of(a));
    }
    stride_ = one_row ? 0 : cols;
    const double* p = a.data();
    const py::ssize_t n = one_row ? cols : rows * cols;
    for (py::ssize_t i = 0; i < n; ++i) {
      if (!std::isfinite(p[i])) {
        throw py::value_error(what + ": row " + std::to_string(i / cols) + ", column " + columns[i % cols] +
                              " is not finite; nothing was applied");
      }
    }
  }
  const double* operator[](py::ssize_t row) const { return a_.data() + row * stride_; }

  static std::string join(const Columns& columns) {
    std::string out;
    for (const char* c : columns) out += (out.empty() ? "" : ",") + std::string(c);
    return out;
  }

 private:
  static std::string shape_of(const py::array& a) {
    std::string s = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
    return s + (a.ndim() == 1 ? ",)" : ")");
  }
  InArray a_;
  py::ssize_t stride_ = 0;
};

/// The entry of `table` (each with a `name`) called `name`, or ValueError
/// naming the `kind` and the known names.
template <typename Entry>
const Entry& named(const std::vector<Entry>& table, const std::string& name, const char* kind) {
  std::string known;
  for (const Entry& e : table) {
    if (name == e.name) return e;
    known += (known.empty() ? "" : ", ") + std::string(e.name);
  }
  throw py::value_error(std::string("unknown ") + kind + " '" + name + "' (known: " + known + ")");
}

/// Column names as a Python tuple.
inline py::tuple as_tuple(const Columns& columns) {
  py::list names;
  for (const char* c : columns) names.append(c);
  return py::tuple(names);
}

/// {name: columns} of a table whose entries have a name and columns (the
/// module's SENSOR_COLUMNS, REFERENCE_COLUMNS).
template <typename Entry>
py::dict columns_by_name(const std::vector<Entry>& table) {
  py::dict out;
  for (const Entry& e : table) out[e.name] = as_tuple(e.columns);
  return out;
}

/// The vehicles a call means: all of the `m` for None; else a bool mask of
/// m, or indices in [0, m) (each once); ValueError naming `what` otherwise.
inline std::vector<int> chosen(const py::object& which, py::ssize_t m, const std::string& what) {
  std::vector<int> out;
  if (which.is_none()) {
    for (py::ssize_t i = 0; i < m; ++i) out.push_back(static_cast<int>(i));
    return out;
  }
  const py::array a = py::array::ensure(which);
  if (!a || a.ndim() != 1) throw py::value_error(what + ": expected a bool mask of " + std::to_string(m) +
                                                 " or a list of vehicle indices");
  if (a.dtype().kind() == 'b') {
    if (a.shape(0) != m) throw py::value_error(what + ": the mask has " + std::to_string(a.shape(0)) +
                                               " entries, not one per vehicle (" + std::to_string(m) + ")");
    const auto mask = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(a);
    for (py::ssize_t i = 0; i < m; ++i) {
      if (mask.at(i)) out.push_back(static_cast<int>(i));
    }
    return out;
  }
  if (a.dtype().kind() != 'i' && a.dtype().kind() != 'u') {
    throw py::value_error(what + ": expected a bool mask or integer vehicle indices");
  }
  const auto index = py::array_t<long, py::array::c_style | py::array::forcecast>::ensure(a);
  std::vector<bool> seen(static_cast<std::size_t>(m), false);
  for (py::ssize_t j = 0; j < index.shape(0); ++j) {
    const long i = index.at(j);
    if (i < 0 || i >= m) throw py::value_error(what + ": vehicle index " + std::to_string(i) + " is not in [0, " +
                                               std::to_string(m) + ")");
    if (seen[static_cast<std::size_t>(i)]) throw py::value_error(what + ": vehicle " + std::to_string(i) + " given twice");
    seen[static_cast<std::size_t>(i)] = true;
    out.push_back(static_cast<int>(i));
  }
  return out;
}

/// The buffer a batch of T is written to: `out` if given (of T, named
/// `dtype`, C order, writeable, of `shape`, else ValueError naming `what`),
/// a new array otherwise.
template <typename T>
py::array_t<T, py::array::c_style> output_of(const py::object& out, const std::vector<py::ssize_t>& shape,
                                             const char* dtype, const std::string& what) {
  using Array = py::array_t<T, py::array::c_style>;
  if (out.is_none()) return Array(shape);
  if (!Array::check_(out)) {
    throw py::value_error(what + ": out must be a C-contiguous " + dtype + " numpy array");
  }
  Array a = py::reinterpret_borrow<Array>(out);
  bool same = a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t d = 0; same && d < shape.size(); ++d) same = a.shape(static_cast<py::ssize_t>(d)) == shape[d];
  if (!same) {
    std::string s;
    for (const py::ssize_t n : shape) s += (s.empty() ? "" : ", ") + std::to_string(n);
    throw py::value_error(what + ": out must have shape (" + s + ")");
  }
  if (!a.writeable()) throw py::value_error(what + ": out is read-only");
  return a;
}

/// A float64 batch's buffer, rows x cols (output_of).
inline OutArray output(const py::object& out, py::ssize_t rows, py::ssize_t cols, const std::string& what) {
  return output_of<double>(out, {rows, cols}, "float64", what);
}

}  // namespace quadrotor_sim::python
