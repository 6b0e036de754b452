// Walks every key of the airframe and controller files: each one missing,
// of the wrong type, NaN, and (where it must be positive) negative, gives one
// error that names the file and that key; nothing loads half-configured.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/core/airframe.hpp"

namespace qs = quadrotor_sim;

namespace {

// One key per line, "key: value", nested by two spaces; lists inline.
const std::string kAirframe = R"(mass: 1.0
inertia: [0.01, 0.01, 0.02]
gravity: 9.81
drag:
  linear: [0.1, 0.1, 0.1]
  quadratic: [0.01, 0.01, 0.01]
ground:
  enabled: true
  height: 0.0
rotors:
  thrust_coefficient: 1.0e-5
  torque_coefficient: 1.0e-7
  time_constant: 0.02
  min_speed: 0.0
  max_speed: 1000.0
  inertia: 1.0e-6
  layout:
    - {position: [ 0.1, -0.1, 0.0], spin: cw}
    - {position: [ 0.1,  0.1, 0.0], spin: ccw}
    - {position: [-0.1,  0.1, 0.0], spin: cw}
    - {position: [-0.1, -0.1, 0.0], spin: ccw}
)";

const std::string kController = R"(position:
  p: [1.2, 1.2, 1.5]
velocity:
  p: [3.0, 3.0, 4.0]
  i: [2.0, 2.0, 2.0]
  d: [0.0, 0.0, 0.0]
  i_limit: [5.0, 5.0, 5.0]
attitude:
  p: [8.0, 8.0, 3.0]
rate:
  p: [20.0, 20.0, 8.0]
  i: [5.0, 5.0, 2.0]
  d: [0.0, 0.0, 0.0]
  i_limit: [10.0, 10.0, 5.0]
limits:
  max_tilt_deg: 35.0
  max_speed_xy: 3.0
  max_speed_z: 1.5
  max_acceleration: 6.0
  max_rate_deg: [220.0, 220.0, 120.0]
gravity_feedforward: true
)";

struct Leaf {
  std::string key;   // dotted
  int line;          // index in the text's lines
  std::string value;
};

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::string::size_type start = 0, end;
  while ((end = text.find('\n', start)) != std::string::npos) {
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

/// The scalar and list leaves ("key: value") with their dotted keys.
std::vector<Leaf> leaves(const std::string& text) {
  std::vector<Leaf> out;
  std::vector<std::string> parents;
  const std::vector<std::string> lines = lines_of(text);
  const std::regex kv(R"(^( *)([a-z_]+): *(.*)$)");
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, kv)) continue;
    const std::size_t depth = m[1].length() / 2;
    parents.resize(depth);
    if (m[3].length() == 0) {
      parents.push_back(m[2]);
      continue;
    }
    std::string key;
    for (const auto& p : parents) key += p + ".";
    out.push_back({key + m[2].str(), i, m[3]});
  }
  return out;
}

std::string with_line(const std::string& text, int line, const std::string& replacement) {
  std::vector<std::string> lines = lines_of(text);
  std::string out;
  for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
    if (i == line) {
      if (!replacement.empty()) out += replacement + "\n";
    } else {
      out += lines[i] + "\n";
    }
  }
  return out;
}

std::string indent_and_key(const std::string& line) { return line.substr(0, line.find(':') + 1); }

template <typename Error, typename Parse>
void walk(const std::string& text, const std::set<std::string>& optional, const std::set<std::string>& may_be_negative,
          Parse parse) {
  EXPECT_NO_THROW(parse(text));
  const std::vector<std::string> lines = lines_of(text);
  int checked = 0;
  for (const Leaf& leaf : leaves(text)) {
    const std::string head = indent_and_key(lines[leaf.line]);
    const bool is_list = !leaf.value.empty() && leaf.value[0] == '[';
    const bool is_bool = leaf.value == "true" || leaf.value == "false";
    std::vector<std::pair<std::string, std::string>> variants;  // (line, why)
    if (!optional.count(leaf.key)) variants.push_back({"", "missing"});
    variants.push_back({head + (is_bool ? " maybe" : " \"text\""), "wrong type"});
    if (!is_bool) {
      variants.push_back({head + (is_list ? " [.nan, 1, 1]" : " .nan"), "NaN"});
      if (!may_be_negative.count(leaf.key)) variants.push_back({head + (is_list ? " [-1, 1, 1]" : " -1"), "negative"});
    }
    for (const auto& [replacement, why] : variants) {
      std::string message;
      try {
        parse(with_line(text, leaf.line, replacement));
      } catch (const Error& e) {
        message = e.what();
      }
      EXPECT_NE(message.find("walk.yaml: key '" + leaf.key), std::string::npos)
          << leaf.key << " " << why << ": '" << message << "'";
      ++checked;
    }
  }
  EXPECT_GT(checked, 40);
}

}  // namespace

TEST(ConfigWalk, EveryAirframeKey) {
  // Optional keys may be left out; heights may be below zero.
  walk<qs::AirframeError>(kAirframe,
                          {"drag.linear", "drag.quadratic", "ground.enabled", "ground.height", "rotors.inertia"},
                          {"ground.height"}, [](const std::string& t) { return qs::parse_airframe(t, "walk.yaml"); });
}

TEST(ConfigWalk, EveryControllerKey) {
  walk<qs::ControllerParamsError>(kController, {}, {},
                                  [](const std::string& t) { return qs::parse_controller_params(t, "walk.yaml"); });
}
