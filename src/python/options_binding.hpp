// A table of options (core/config/options.hpp) as Python keyword arguments:
// each row's keyword, its type checked strictly, its range by the table's
// own check; an unknown keyword is refused with the nearest known one. And
// the tables themselves, for users and for the tests that hold the docs and
// the launch files to them. Glue only.
#pragma once

#include <pybind11/pybind11.h>

#include <set>
#include <string>
#include <vector>

#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/config/options.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"

namespace quadrotor_sim::python {

namespace py = pybind11;

/// Whether `value` is a Python number that is not a bool.
inline bool is_number(const py::handle& value) {
  return !py::isinstance<py::bool_>(value) && (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value));
}

/// The rows Python takes as keywords (not `skipped`, not YAML), in table order.
template <typename Options>
std::vector<const Option<Options>*> keyword_rows(const std::vector<Option<Options>>& table,
                                                 const std::set<std::string>& skipped) {
  std::vector<const Option<Options>*> rows;
  for (const Option<Options>& row : table) {
    if (!std::holds_alternative<std::nullptr_t>(row.field) && !skipped.count(row.keyword())) rows.push_back(&row);
  }
  return rows;
}

/// Sets `options` from the arguments args (in the rows' order) and kwargs,
/// then checks them; throws ConfigError naming `what` and the keyword.
template <typename Options>
void apply_keywords(const std::vector<Option<Options>>& table, const std::set<std::string>& skipped,
                    const py::args& args, const py::kwargs& kwargs, Options& options, const std::string& what) {
  const std::vector<const Option<Options>*> rows = keyword_rows(table, skipped);
  std::vector<std::string> known;
  for (const Option<Options>* row : rows) known.push_back(row->keyword());
  if (args.size() > rows.size()) {
    throw ConfigError(what + ": takes at most " + std::to_string(rows.size()) + " positional options, got " +
                      std::to_string(args.size()));
  }
  const auto set = [&](const Option<Options>& row, const py::handle& value) {
    const std::string where = what + ": " + row.keyword();
    const auto refuse = [&](const char* wanted) {
      throw ConfigError(where + " must be " + wanted + ", got " + py::str(py::repr(value)).cast<std::string>());
    };
    std::visit(
        [&](auto field) {
          using F = decltype(field);
          if constexpr (std::is_same_v<F, double& (*)(Options&)>) {
            if (!is_number(value)) refuse("a number");
            field(options) = value.cast<double>();
          } else if constexpr (std::is_same_v<F, int& (*)(Options&)>) {
            if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) refuse("an integer");
            field(options) = value.cast<int>();
          } else if constexpr (std::is_same_v<F, bool& (*)(Options&)>) {
            if (!py::isinstance<py::bool_>(value)) refuse("True or False");
            field(options) = value.cast<bool>();
          } else if constexpr (std::is_same_v<F, std::optional<bool>& (*)(Options&)>) {
            if (value.is_none()) {
              field(options).reset();
            } else {
              if (!py::isinstance<py::bool_>(value)) refuse("True, False or None");
              field(options) = value.cast<bool>();
            }
          } else if constexpr (std::is_same_v<F, std::optional<std::uint32_t>& (*)(Options&)>) {
            if (value.is_none()) {
              field(options).reset();
            } else {
              if (!py::isinstance<py::int_>(value) || py::isinstance<py::bool_>(value)) refuse("an integer or None");
              const long long x = value.cast<long long>();
              if (x < 0 || x > 0xffffffffLL) refuse("an integer in [0, 4294967295]");
              field(options) = static_cast<std::uint32_t>(x);
            }
          } else if constexpr (std::is_same_v<F, std::string& (*)(Options&)>) {
            if (!py::isinstance<py::str>(value)) refuse("a string");
            field(options) = value.cast<std::string>();
          } else {
            refuse("given another way");
          }
        },
        row.field);
  };
  std::set<std::string> given;
  for (std::size_t i = 0; i < args.size(); ++i) {
    set(*rows[i], args[i]);
    given.insert(rows[i]->keyword());
  }
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    const Option<Options>* row = nullptr;
    for (const Option<Options>* r : rows) {
      if (r->keyword() == key) row = r;
    }
    if (!row) {
      const std::string near = nearest_key(key, known);
      throw ConfigError(what + ": no option '" + key + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
    }
    if (given.count(key)) throw ConfigError(what + ": " + key + " given twice");
    set(*row, item.second);
  }
  check_options(table, options, what + ": ", true);
}

/// "keyword=default (unit): meaning" per row, for a docstring.
template <typename Options>
std::string keyword_doc(const std::vector<Option<Options>>& table, const std::set<std::string>& skipped) {
  std::string doc;
  for (const Option<Options>* row : keyword_rows(table, skipped)) {
    std::string d = default_text(*row);
    if (d.empty()) d = "None";
    doc += "\n  " + row->keyword() + "=" + d + (row->unit.empty() ? "" : " (" + row->unit + ")") + ": " +
           row->meaning;
  }
  return doc;
}

/// The table as a tuple of dicts {name, keyword, type, default, unit, range, meaning}.
template <typename Options>
py::tuple option_rows(const std::vector<Option<Options>>& table) {
  py::list rows;
  for (const OptionInfo& i : describe(table)) {
    py::dict row;
    row["name"] = i.name;
    row["keyword"] = i.keyword;
    row["type"] = i.type;
    row["default"] = i.default_text;
    row["unit"] = i.unit;
    row["range"] = i.range;
    row["meaning"] = i.meaning;
    rows.append(row);
  }
  return py::tuple(rows);
}

}  // namespace quadrotor_sim::python
