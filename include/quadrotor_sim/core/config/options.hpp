// Tables of options: each option of a set (the World's, a vehicle's, the
// simulator node's) as one row that gives its name, type, default, unit,
// range and meaning once, bound to the field of the set's struct it sets.
// The node's parameter reader, the Python keyword arguments, the launch
// files' defaults and the manual's tables are all read from these rows (or
// checked against them by tests), and check_options is the one check of a
// set's values, called by every front end. No ROS.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace quadrotor_sim {

/// The range of a number or an integer; both ends included unless open.
struct OptionRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
  bool low_open = false;  ///< > low rather than >= low

  static OptionRange any() { return {}; }
  static OptionRange positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
  static OptionRange at_least(double low) { return {low, std::numeric_limits<double>::infinity(), false}; }
  static OptionRange between(double low, double high) { return {low, high, false}; }

  bool contains(double x) const;
  /// "> 0", ">= 1", "[0, 1]", or "" for any finite number.
  std::string text() const;
};

/// How a row binds its field: a function from the set's struct to the field.
template <typename Options>
using OptionField =
    std::variant<double& (*)(Options&), int& (*)(Options&), bool& (*)(Options&), std::string& (*)(Options&),
                 Eigen::Vector3d& (*)(Options&), std::optional<bool>& (*)(Options&),
                 std::optional<std::uint32_t>& (*)(Options&), std::nullptr_t>;

/// The value types, as the docs and the error messages name them.
enum class OptionType { kNumber, kInteger, kBoolean, kText, kVector3, kYaml };
const char* option_type_name(OptionType type);

/// One option.
template <typename Options>
struct Option {
  std::string name;   ///< the node's parameter, the Python keyword, the launch argument
  OptionType type;
  OptionField<Options> field;  ///< nullptr: read by the front end itself (YAML text)
  std::string unit;            ///< "s", "Hz", "m", "" for none
  OptionRange range;           ///< numbers and integers
  std::string meaning;         ///< a sentence for the docs
  /// When the default is not a value of the field (the airframe's, every
  /// core): what applies when the option is not given. Empty: the field's
  /// value in a default-built set.
  std::string default_note = {};
  /// The Python keyword, the offline runner's and launch files' argument,
  /// where it is not `name` ("collisions" for "collisions/enabled").
  std::string keyword_name = {};
  const std::string& keyword() const { return keyword_name.empty() ? name : keyword_name; }
};

/// A row without its binding, for front ends that list the options (the
/// Python module's tables, the docs).
struct OptionInfo {
  std::string name, keyword, type, default_text, unit, range, meaning;
  bool default_is_note = false;  ///< default_text says what applies ("the airframe's"), not a value
};

namespace options_detail {
std::string format_number(double x);
std::string default_text(const double& x);
std::string default_text(const int& x);
std::string default_text(const bool& x);
std::string default_text(const std::string& x);
std::string default_text(const Eigen::Vector3d& x);
std::string default_text(const std::optional<bool>& x);
std::string default_text(const std::optional<std::uint32_t>& x);
/// Throws ConfigError "<where><name> must be finite" unless every component is.
void check_finite(const std::string& where, const std::string& name, const Eigen::Vector3d& x);
/// Throws ConfigError "<where><name> must be <range>, got <x>".
void check_number(const std::string& where, const std::string& name, const OptionRange& range, double x);
}  // namespace options_detail

/// The default as a launch file or the docs write it ("0.001", "true", "").
template <typename Options>
std::string default_text(const Option<Options>& row) {
  if (!row.default_note.empty()) return row.default_note;
  if (std::holds_alternative<std::nullptr_t>(row.field)) return "";
  Options defaults{};
  return std::visit(
      [&](auto field) -> std::string {
        if constexpr (std::is_same_v<decltype(field), std::nullptr_t>) {
          return "";
        } else {
          return options_detail::default_text(field(defaults));
        }
      },
      row.field);
}

template <typename Options>
std::vector<OptionInfo> describe(const std::vector<Option<Options>>& table) {
  std::vector<OptionInfo> out;
  for (const Option<Options>& row : table) {
    const bool numeric = row.type == OptionType::kNumber || row.type == OptionType::kInteger;
    out.push_back({row.name, row.keyword(), option_type_name(row.type), default_text(row), row.unit,
                   numeric ? row.range.text() : std::string(), row.meaning, !row.default_note.empty()});
  }
  return out;
}

/// Checks every numeric value of `options` against its row's range; throws
/// ConfigError naming `where` and the option ("parameter ~dt must be > 0,
/// got -1"), by its keyword when `by_keyword`. A number must be finite.
template <typename Options>
void check_options(const std::vector<Option<Options>>& table, const Options& checked, const std::string& where,
                   bool by_keyword = false) {
  // The bindings read and write; here they only read.
  Options& options = const_cast<Options&>(checked);
  for (const Option<Options>& row : table) {
    if (auto f = std::get_if<double& (*)(Options&)>(&row.field)) {
      options_detail::check_number(where, by_keyword ? row.keyword() : row.name, row.range, (*f)(options));
    } else if (auto g = std::get_if<int& (*)(Options&)>(&row.field)) {
      options_detail::check_number(where, by_keyword ? row.keyword() : row.name, row.range, (*g)(options));
    } else if (auto v = std::get_if<Eigen::Vector3d& (*)(Options&)>(&row.field)) {
      options_detail::check_finite(where, by_keyword ? row.keyword() : row.name, (*v)(options));
    }
  }
}

/// The row whose keyword is `keyword`, or nullptr.
template <typename Options>
const Option<Options>* find_keyword(const std::vector<Option<Options>>& table, const std::string& keyword) {
  for (const Option<Options>& row : table) {
    if (row.keyword() == keyword) return &row;
  }
  return nullptr;
}

}  // namespace quadrotor_sim
