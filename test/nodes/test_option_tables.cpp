// The manual's tables of the simulator's parameters are the option tables
// (world_option_table, vehicle_option_table, simulator_node_option_table),
// rendered: a row changed in code and not in docs/nodes.md fails here.
// QS_WRITE_DOCS=1 writes the tables into docs/nodes.md instead.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "quadrotor_sim/core/runtime/vehicle.hpp"
#include "quadrotor_sim/core/runtime/world.hpp"
#include "quadrotor_sim/nodes/simulator/simulator_node.hpp"

namespace qs = quadrotor_sim;

namespace {

const std::string kNodesDoc = std::string(QS_CONFIG_DIR) + "/../docs/nodes.md";

std::string cell(const std::string& text, bool code = false) {
  if (text.empty()) return "";
  return code ? "`" + text + "`" : text;
}

std::string markdown(const std::vector<qs::OptionInfo>& rows) {
  std::string out =
      "| parameter | launch, Python | type | default | unit | range | meaning |\n"
      "| --- | --- | --- | --- | --- | --- | --- |\n";
  for (const qs::OptionInfo& r : rows) {
    out += "| `~" + r.name + "` | " + cell(r.keyword == r.name ? "" : r.keyword, true) + " | " + r.type + " | " +
           cell(r.default_text, !r.default_is_note) + " | " + r.unit + " | " + r.range + " | " + r.meaning + " |\n";
  }
  return out;
}

/// The text between "<!-- options: NAME -->\n" and "<!-- /options -->".
struct Section {
  std::size_t begin = std::string::npos, end = std::string::npos;
};
Section find(const std::string& doc, const std::string& name) {
  Section s;
  const std::string open = "<!-- options: " + name + " -->\n";
  const std::size_t at = doc.find(open);
  if (at == std::string::npos) return s;
  s.begin = at + open.size();
  s.end = doc.find("<!-- /options -->", s.begin);
  return s;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

TEST(OptionTables, TheManualShowsEachTableAsItIs) {
  const std::vector<std::pair<std::string, std::string>> tables = {
      {"world", markdown(qs::describe(qs::world_option_table()))},
      {"vehicle", markdown(qs::describe(qs::vehicle_option_table()))},
      {"simulator_node", markdown(qs::describe(qs::simulator_node_option_table()))},
  };
  std::string doc = read(kNodesDoc);
  ASSERT_FALSE(doc.empty()) << kNodesDoc;
  const bool write = std::getenv("QS_WRITE_DOCS") != nullptr;
  for (const auto& [name, table] : tables) {
    const Section s = find(doc, name);
    ASSERT_NE(s.begin, std::string::npos) << "docs/nodes.md has no <!-- options: " << name << " --> section";
    ASSERT_NE(s.end, std::string::npos) << name;
    if (write) {
      doc.replace(s.begin, s.end - s.begin, table);
    } else {
      EXPECT_EQ(doc.substr(s.begin, s.end - s.begin), table)
          << "docs/nodes.md's " << name << " table differs from the code's: QS_WRITE_DOCS=1 rewrites it";
    }
  }
  if (write) std::ofstream(kNodesDoc) << doc;
}

TEST(OptionTables, EachDefaultIsTheDefaultBuiltSetsValue) {
  // The defaults the docs show come from the structs, not from a copy.
  const qs::WorldOptions w;
  const auto find_row = [](const std::vector<qs::OptionInfo>& rows, const std::string& name) {
    for (const qs::OptionInfo& r : rows) {
      if (r.name == name) return r;
    }
    return qs::OptionInfo{};
  };
  const auto world = qs::describe(qs::world_option_table());
  EXPECT_EQ(find_row(world, "dt").default_text, "0.001");
  EXPECT_EQ(std::stod(find_row(world, "odom_rate").default_text), w.odom_rate);
  EXPECT_EQ(std::stod(find_row(world, "collisions/radius").default_text), w.spheres.radius);
  EXPECT_EQ(find_row(world, "collisions/radius").range, "> 0");
  EXPECT_EQ(find_row(world, "collisions/restitution").range, "[0, 1]");
  const auto vehicle = qs::describe(qs::vehicle_option_table());
  EXPECT_EQ(std::stod(find_row(vehicle, "command_timeout").default_text), qs::VehicleOptions().command_timeout);
  EXPECT_EQ(find_row(vehicle, "sensors_noise").keyword, "noise");
}

TEST(OptionTables, EveryFrontEndsCheckIsTheTables) {
  qs::WorldOptions w;
  w.dt = -0.001;
  try {
    qs::check_options(qs::world_option_table(), w, "parameter ~");
    FAIL() << "a negative dt passed";
  } catch (const qs::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "parameter ~dt must be > 0, got -0.001");
  }
  w = qs::WorldOptions();
  w.spheres.restitution = 1.5;
  EXPECT_THROW(qs::World{w}, qs::ConfigError);
  qs::VehicleOptions v;
  v.command_timeout = 0.0;
  EXPECT_THROW(qs::check_options(qs::vehicle_option_table(), v, ""), qs::ConfigError);
  qs::SimulatorNodeOptions n;
  n.command_queue_size = 0;
  EXPECT_THROW(qs::check_options(qs::simulator_node_option_table(), n, ""), qs::ConfigError);
}
