// Walks every key of the airframe and controller files: each one missing,
// of the wrong type, NaN, (where it must be positive) negative, misspelt or
// given twice, gives one error that names the file and that key; nothing
// loads half-configured.
#include <gtest/gtest.h>

#include <regex>
#include <set>
#include <string>
#include <vector>

#include "quadrotor_sim/control/controller_params.hpp"
#include "quadrotor_sim/core/dynamics/airframe.hpp"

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
  time_constant_down: 0.03
  spin_up_torque: true
  layout:
    - {position: [ 0.1, -0.1, 0.0], spin: cw}
    - {position: [ 0.1,  0.1, 0.0], spin: ccw}
    - {position: [-0.1,  0.1, 0.0], spin: cw}
    - {position: [-0.1, -0.1, 0.0], spin: ccw}
aerodynamics:
  rotor_drag: [1.0e-4, 1.0e-4, 2.0e-4]
  translational_lift: 3.0e-3
  flapping: 1.0e-6
  parasitic_drag: [0.005, 0.005, 0.01]
  ground_effect:
    rotor_radius: 0.1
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
geometric:
  k_x: [3.6, 3.6, 6.0]
  k_v: [3.0, 3.0, 4.0]
  k_i: [2.0, 2.0, 2.0]
  i_limit: [5.0, 5.0, 5.0]
  k_R: [160.0, 160.0, 24.0]
  k_Omega: [20.0, 20.0, 8.0]
geometric_law: false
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
                          {"drag.linear", "drag.quadratic", "ground.enabled", "ground.height", "rotors.inertia",
                           "rotors.time_constant_down", "rotors.spin_up_torque", "aerodynamics.rotor_drag",
                           "aerodynamics.translational_lift", "aerodynamics.flapping", "aerodynamics.parasitic_drag"},
                          {"ground.height"}, [](const std::string& t) { return qs::parse_airframe(t, "walk.yaml"); });
}

TEST(ConfigWalk, EveryControllerKey) {
  walk<qs::ControllerParamsError>(kController, {}, {},
                                  [](const std::string& t) { return qs::parse_controller_params(t, "walk.yaml"); });
}

namespace {

// Each key misspelt (its last letter doubled) and each key given twice: one
// error naming the full key, the misspelt one with the key meant.
template <typename Error, typename Parse>
void walk_names(const std::string& text, Parse parse) {
  const std::vector<std::string> lines = lines_of(text);
  int checked = 0;
  for (const Leaf& leaf : leaves(text)) {
    const std::string& line = lines[leaf.line];
    const std::size_t colon = line.find(':');
    const std::size_t dot = leaf.key.rfind('.');
    const std::string name = leaf.key.substr(dot == std::string::npos ? 0 : dot + 1);
    const std::string parent = dot == std::string::npos ? "" : leaf.key.substr(0, dot + 1);
    const std::string misspelt = line.substr(0, colon) + name.back() + line.substr(colon);
    const std::vector<std::pair<std::string, std::string>> variants = {
        {misspelt, "walk.yaml: key '" + parent + name + name.back() + "': unknown key; did you mean '" + name + "'?"},
        {line + "\n" + line, "walk.yaml: key '" + leaf.key + "': given twice (lines " + std::to_string(leaf.line + 1) +
                                 " and " + std::to_string(leaf.line + 2) + ")"},
    };
    for (const auto& [replacement, expected] : variants) {
      std::string message;
      try {
        parse(with_line(text, leaf.line, replacement));
      } catch (const Error& e) {
        message = e.what();
      }
      EXPECT_NE(message.find(expected), std::string::npos) << "expected '" << expected << "', got '" << message << "'";
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
}

}  // namespace

TEST(ConfigWalk, EveryAirframeKeyMisspeltOrRepeated) {
  walk_names<qs::AirframeError>(kAirframe, [](const std::string& t) { return qs::parse_airframe(t, "walk.yaml"); });
}

TEST(ConfigWalk, EveryControllerKeyMisspeltOrRepeated) {
  walk_names<qs::ControllerParamsError>(kController,
                                        [](const std::string& t) { return qs::parse_controller_params(t, "walk.yaml"); });
}

TEST(ConfigWalk, ControllerFileMisspellingsAndRepeats) {
  auto error = [](const std::string& from, const std::string& to) {
    std::string s = kController;
    s.replace(s.find(from), from.size(), to);
    try {
      qs::parse_controller_params(s, "walk.yaml");
    } catch (const qs::ControllerParamsError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error("  max_tilt_deg:", "  max_tilt:").find("walk.yaml: key 'limits.max_tilt': unknown key; did you "
                                                         "mean 'max_tilt_deg'?"),
            std::string::npos);
  EXPECT_NE(error("gravity_feedforward:", "gravity_feed_forward:")
                .find("walk.yaml: key 'gravity_feed_forward': unknown key; did you mean 'gravity_feedforward'?"),
            std::string::npos);
  EXPECT_NE(error("velocity:", "velocty:").find("walk.yaml: key 'velocty': unknown key; did you mean 'velocity'?"),
            std::string::npos);
  EXPECT_NE(error("rate:\n  p: [20.0, 20.0, 8.0]", "rate:\n  p: [20.0, 20.0, 8.0]\n  kp: [1, 1, 1]")
                .find("walk.yaml: key 'rate.kp': unknown key; did you mean 'p'?"),
            std::string::npos);
  EXPECT_NE(error("attitude:", "position:\n  p: [1, 1, 1]\nattitude:")
                .find("walk.yaml: key 'position': given twice (lines 1 and 8)"),
            std::string::npos);
  // The flight manager's section is its own parser's to read.
  EXPECT_EQ(error("gravity_feedforward:", "flight: {any_key: 1}\ngravity_feedforward:"), "");
}
