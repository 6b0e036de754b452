#include "quadrotor_sim/core/geometry/world_geometry.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <random>

#include "model_files.hpp"
#include "quadrotor_sim/core/config/config_error.hpp"
#include "quadrotor_sim/core/config/yaml_reader.hpp"
#include "quadrotor_sim/core/sensors/sensor_config.hpp"

namespace quadrotor_sim {
namespace {

using Reader = YamlReader<ConfigError>;

const std::vector<std::string> kTypes = {"box", "sphere", "cylinder", "plane", "mesh", "octomap", "forest", "room"};
const std::vector<std::string> kCommonKeys = {"type", "name", "position", "rpy"};
const std::map<std::string, std::vector<std::string>> kOwnKeys = {
    {"box", {"size"}},
    {"sphere", {"radius"}},
    {"cylinder", {"radius", "height"}},
    {"plane", {}},
    {"mesh", {"file", "scale"}},
    {"octomap", {"file"}},
    {"forest", {"area", "count", "density", "trunk_radius", "height", "seed"}},
    {"room", {"size", "wall_thickness", "floor", "openings", "pillars", "seed"}},
};
const std::vector<std::string> kWalls = {"+x", "-x", "+y", "-y"};

// Generators give at most this many parts, so that a typo cannot fill the memory.
constexpr double kMaxCount = 1e6;

std::string text(const Reader& in, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) in.fail(key, "expected a name");
  return node.Scalar();
}

// One of `allowed`, or an error naming the nearest.
std::string choice(const Reader& in, const YAML::Node& node, const std::string& key,
                   const std::vector<std::string>& allowed) {
  const std::string value = text(in, node, key);
  if (std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return value;
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
  const std::string near = nearest_key(value, allowed);
  in.fail(key, "'" + value + "' is not one of " + list + (near.empty() ? "" : "; did you mean '" + near + "'?"));
}

// A whole number in [0, max].
double whole(const Reader& in, const YAML::Node& node, const std::string& key, double max) {
  const double x = in.number(node, key);
  if (x < 0.0 || x > max || x != std::floor(x)) {
    in.fail(key, "expected a whole number from 0 to " + format_number(max) + ", got " + node.Scalar());
  }
  return x;
}

// [min, max] with min <= max, both > 0.
std::array<double, 2> positive_range(const Reader& in, const YAML::Node& map, const std::string& name,
                                     const std::string& path) {
  const std::string key = key_path(path, name);
  const std::vector<double> v = in.numbers(in.child(map, name, key, true), key);
  if (v.size() != 2) in.fail(key, "expected [min, max], got " + std::to_string(v.size()) + " numbers");
  in.positive(v[0], key + "[0]");
  in.positive(v[1], key + "[1]");
  if (v[0] > v[1]) in.fail(key, "min " + format_number(v[0]) + " is greater than max " + format_number(v[1]));
  return {v[0], v[1]};
}

std::array<double, 2> pair(const Reader& in, const YAML::Node& node, const std::string& key) {
  const std::vector<double> v = in.numbers(node, key);
  if (v.size() != 2) in.fail(key, "expected 2 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1]};
}

std::uint32_t seed_of(const Reader& in, const YAML::Node& map, const std::string& path) {
  const std::string key = key_path(path, "seed");
  const YAML::Node node = map["seed"];
  if (!node) in.fail(key, "missing: a generator needs a seed, so that its world is the same every time");
  return static_cast<std::uint32_t>(whole(in, node, key, 4294967295.0));
}

bool ends_with(std::string s, const std::string& tail) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The file a `file` key names, relative to the world file's folder; it
// must exist and end in one of `extensions`.
std::string model_path(const Reader& in, const YAML::Node& map, const std::string& path, const std::string& base_dir,
                       const std::vector<std::string>& extensions, const std::string& what) {
  const std::string key = key_path(path, "file");
  const std::string file = text(in, in.child(map, "file", key, true), key);
  if (std::none_of(extensions.begin(), extensions.end(), [&](const std::string& e) { return ends_with(file, e); })) {
    in.fail(key, "'" + file + "' is not " + what);
  }
  const std::string resolved = (file.front() == '/' || base_dir.empty()) ? file : base_dir + "/" + file;
  if (!std::ifstream(resolved)) in.fail(key, "no such file '" + resolved + "'");
  return resolved;
}

// Uniform doubles in [0, 1) from a seeded 64-bit Mersenne Twister, whose
// sequence the C++ standard fixes, by the top 53 bits of each draw (the
// standard's distributions may differ between libraries): the same seed
// gives the same world, bit for bit, everywhere.
class Uniform {
 public:
  explicit Uniform(std::uint32_t seed) : generator_(seed) {}
  double operator()(double lo, double hi) {
    const double u = static_cast<double>(generator_() >> 11) * 0x1.0p-53;
    return lo + (hi - lo) * u;
  }

 private:
  std::mt19937_64 generator_;
};

// A part of a generator: its frame is the generator's frame (position p,
// rotation R) moved by `local` in it.
Shape part(const Shape& generator, ShapeType type, const std::string& suffix, const Eigen::Vector3d& local) {
  Shape s;
  s.type = type;
  s.name = generator.name + "/" + suffix;
  s.entry = generator.entry;
  s.position = generator.position + generator.rotation * local;
  s.rotation = generator.rotation;
  return s;
}

// forest: cylinders standing on the generator's z = 0, their centres
// uniform in `area`; each tree draws x, y, radius, height in that order.
void read_forest(const Reader& in, const YAML::Node& map, const std::string& path, const Shape& g,
                 std::vector<Shape>& out) {
  const std::string area_key = key_path(path, "area");
  const YAML::Node area = in.child(map, "area", area_key, true);
  if (!area.IsSequence() || area.size() != 2) in.fail(area_key, "expected [[xmin, ymin], [xmax, ymax]]");
  const auto lo = pair(in, area[0], area_key + "[0]");
  const auto hi = pair(in, area[1], area_key + "[1]");
  if (!(lo[0] < hi[0] && lo[1] < hi[1])) {
    in.fail(area_key, "xmin < xmax and ymin < ymax are needed, got [[" + format_number(lo[0]) + ", " +
                          format_number(lo[1]) + "], [" + format_number(hi[0]) + ", " + format_number(hi[1]) + "]]");
  }
  const YAML::Node count_node = map["count"], density_node = map["density"];
  if (bool(count_node) == bool(density_node)) in.fail(path, "give one of count and density");
  double count = 0.0;
  if (count_node) {
    count = whole(in, count_node, key_path(path, "count"), kMaxCount);
  } else {
    const std::string key = key_path(path, "density");
    const double density = in.number(density_node, key);
    in.non_negative(density, key);
    // trees = round(density x area)
    count = std::round(density * (hi[0] - lo[0]) * (hi[1] - lo[1]));
    if (count > kMaxCount)
      in.fail(key, "gives " + format_number(count) + " trees, more than " + format_number(kMaxCount));
  }
  const auto radius = positive_range(in, map, "trunk_radius", path);
  const auto height = positive_range(in, map, "height", path);
  Uniform draw(seed_of(in, map, path));
  for (long k = 0; k < static_cast<long>(count); ++k) {
    const double x = draw(lo[0], hi[0]), y = draw(lo[1], hi[1]);
    const double r = draw(radius[0], radius[1]), h = draw(height[0], height[1]);
    Shape tree = part(g, ShapeType::kCylinder, "tree" + std::to_string(k), Eigen::Vector3d(x, y, h / 2));
    tree.radius = r;
    tree.height = h;
    out.push_back(std::move(tree));
  }
}

// A rectangle of a wall's plane: u along the wall, z up.
struct Rect {
  double u0, u1, z0, z1;
};

// The wall less its openings as few rectangles: the cells between the
// openings' edges, solid ones joined along u within a row, then rows of
// equal spans joined along z.
std::vector<Rect> solid_parts(const Rect& wall, const std::vector<Rect>& holes) {
  std::vector<double> us = {wall.u0, wall.u1}, zs = {wall.z0, wall.z1};
  for (const Rect& h : holes) {
    us.insert(us.end(), {h.u0, h.u1});
    zs.insert(zs.end(), {h.z0, h.z1});
  }
  for (auto* v : {&us, &zs}) {
    std::sort(v->begin(), v->end());
    v->erase(std::unique(v->begin(), v->end()), v->end());
  }
  const auto solid = [&](double u, double z) {
    return std::none_of(holes.begin(), holes.end(),
                        [&](const Rect& h) { return u > h.u0 && u < h.u1 && z > h.z0 && z < h.z1; });
  };
  std::vector<Rect> done, open;
  for (std::size_t j = 0; j + 1 < zs.size(); ++j) {
    std::vector<Rect> row;
    for (std::size_t i = 0; i + 1 < us.size(); ++i) {
      if (!solid((us[i] + us[i + 1]) / 2, (zs[j] + zs[j + 1]) / 2)) continue;
      if (!row.empty() && row.back().u1 == us[i]) {
        row.back().u1 = us[i + 1];
      } else {
        row.push_back({us[i], us[i + 1], zs[j], zs[j + 1]});
      }
    }
    std::vector<Rect> next;
    for (Rect& r : row) {
      const auto same =
          std::find_if(open.begin(), open.end(), [&](const Rect& o) { return o.u0 == r.u0 && o.u1 == r.u1; });
      if (same != open.end()) {
        r.z0 = same->z0;
        open.erase(same);
      }
      next.push_back(r);
    }
    done.insert(done.end(), open.begin(), open.end());
    open = std::move(next);
  }
  done.insert(done.end(), open.begin(), open.end());
  return done;
}

// room: the interior x in [-sx/2, sx/2], y in [-sy/2, sy/2], z in [0, sz]
// of the generator's frame, walls of wall_thickness outside it (the +-x
// walls cover the corners), split around their openings; optionally a
// floor slab below z = 0 and pillars from floor to top.
void read_room(const Reader& in, const YAML::Node& map, const std::string& path, const Shape& g,
               std::vector<Shape>& out) {
  const std::string size_key = key_path(path, "size");
  const Eigen::Vector3d size = in.vector3(map, "size", size_key);
  in.positive(size, size_key);
  const std::string t_key = key_path(path, "wall_thickness");
  const double t = in.number(map, "wall_thickness", t_key);
  in.positive(t, t_key);
  bool floor = false;
  if (const YAML::Node n = map["floor"]) floor = in.boolean(n, key_path(path, "floor"));
  const std::uint32_t seed = seed_of(in, map, path);
  const double a = size.x() / 2, b = size.y() / 2, H = size.z();

  std::map<std::string, std::vector<Rect>> holes;
  if (const YAML::Node openings = map["openings"]) {
    const std::string key = key_path(path, "openings");
    if (!openings.IsSequence()) in.fail(key, "expected a list of {wall, center, size}");
    for (std::size_t j = 0; j < openings.size(); ++j) {
      const std::string o_key = key + "[" + std::to_string(j) + "]";
      const YAML::Node o = openings[j];
      in.check_keys(o, o_key, {"wall", "center", "size"});
      const std::string wall = choice(in, in.child(o, "wall", o_key + ".wall", true), o_key + ".wall", kWalls);
      const auto c = pair(in, in.child(o, "center", o_key + ".center", true), o_key + ".center");
      const auto s = pair(in, in.child(o, "size", o_key + ".size", true), o_key + ".size");
      in.positive(s[0], o_key + ".size[0]");
      in.positive(s[1], o_key + ".size[1]");
      const double half_length = wall[1] == 'x' ? b : a;
      const Rect r{c[0] - s[0] / 2, c[0] + s[0] / 2, c[1] - s[1] / 2, c[1] + s[1] / 2};
      if (r.u0 < -half_length || r.u1 > half_length || r.z0 < 0.0 || r.z1 > H) {
        in.fail(o_key, "does not fit in wall " + wall + ": it spans u " + format_number(r.u0) + " to " +
                           format_number(r.u1) + " (the wall: " + format_number(-half_length) + " to " +
                           format_number(half_length) + ") and z " + format_number(r.z0) + " to " +
                           format_number(r.z1) + " (the wall: 0 to " + format_number(H) + ")");
      }
      holes[wall].push_back(r);
    }
  }
  for (const std::string& wall : kWalls) {
    const bool along_y = wall[1] == 'x';  // a +-x wall runs along y
    const double sign = wall[0] == '+' ? 1.0 : -1.0;
    const double half_length = along_y ? b + t : a;
    int k = 0;
    for (const Rect& r : solid_parts({-half_length, half_length, 0.0, H}, holes[wall])) {
      const double u = (r.u0 + r.u1) / 2, across = sign * ((along_y ? a : b) + t / 2);
      const Eigen::Vector3d centre =
          along_y ? Eigen::Vector3d(across, u, (r.z0 + r.z1) / 2) : Eigen::Vector3d(u, across, (r.z0 + r.z1) / 2);
      Shape box = part(g, ShapeType::kBox, "wall" + wall + std::to_string(k++), centre);
      box.size = along_y ? Eigen::Vector3d(t, r.u1 - r.u0, r.z1 - r.z0) : Eigen::Vector3d(r.u1 - r.u0, t, r.z1 - r.z0);
      out.push_back(std::move(box));
    }
  }
  if (floor) {
    Shape slab = part(g, ShapeType::kBox, "floor", Eigen::Vector3d(0, 0, -t / 2));
    slab.size = Eigen::Vector3d(size.x() + 2 * t, size.y() + 2 * t, t);
    out.push_back(std::move(slab));
  }
  if (const YAML::Node pillars = map["pillars"]) {
    const std::string key = key_path(path, "pillars");
    in.check_keys(pillars, key, {"count", "radius"});
    const long count =
        static_cast<long>(whole(in, in.child(pillars, "count", key + ".count", true), key + ".count", 1e4));
    const double r = in.number(pillars, "radius", key + ".radius");
    in.positive(r, key + ".radius");
    if (2 * r >= size.x() || 2 * r >= size.y()) in.fail(key + ".radius", "a pillar does not fit in the room");
    // Uniform in the interior, clear of the walls, none overlapping another
    // (rejection sampling: each pillar draws x, y until it fits).
    Uniform draw(seed);
    std::vector<Eigen::Vector2d> placed;
    for (long k = 0; k < count; ++k) {
      bool fits = false;
      for (int attempt = 0; attempt < 1000 && !fits; ++attempt) {
        const Eigen::Vector2d xy(draw(-a + r, a - r), draw(-b + r, b - r));
        fits = std::all_of(placed.begin(), placed.end(),
                           [&](const Eigen::Vector2d& q) { return (q - xy).norm() >= 2 * r; });
        if (fits) placed.push_back(xy);
      }
      if (!fits)
        in.fail(key + ".count", "cannot place " + std::to_string(count) + " pillars of radius " + format_number(r) +
                                    " apart in the room");
      Shape pillar = part(g, ShapeType::kCylinder, "pillar" + std::to_string(k),
                          Eigen::Vector3d(placed.back().x(), placed.back().y(), H / 2));
      pillar.radius = r;
      pillar.height = H;
      out.push_back(std::move(pillar));
    }
  }
}

void read_entry(const Reader& in, const YAML::Node& node, std::size_t index, const std::string& base_dir,
                std::vector<Shape>& out) {
  const std::string path = "shapes[" + std::to_string(index) + "]";
  if (!node.IsMap()) in.fail(path, "expected a mapping with a type");
  const std::string type = choice(in, in.child(node, "type", path + ".type", true), path + ".type", kTypes);
  std::vector<std::string> known = kCommonKeys;
  const std::vector<std::string>& own = kOwnKeys.at(type);
  known.insert(known.end(), own.begin(), own.end());
  in.check_keys(node, path, known);

  Shape s;
  s.entry = index;
  s.name = type + std::to_string(index);
  if (const YAML::Node n = node["name"]) s.name = text(in, n, path + ".name");
  if (s.name.empty()) in.fail(path + ".name", "must not be empty");
  if (const YAML::Node n = node["position"]) s.position = in.vector3(n, path + ".position");
  Mounting frame;  // R = Rz(yaw) Ry(pitch) Rx(roll), as a sensor's mounting
  if (const YAML::Node n = node["rpy"]) frame.rpy = in.vector3(n, path + ".rpy");
  s.rotation = frame.rotation();

  if (type == "box") {
    s.type = ShapeType::kBox;
    s.size = in.vector3(node, "size", path + ".size");
    in.positive(s.size, path + ".size");
  } else if (type == "sphere" || type == "cylinder") {
    s.type = type == "sphere" ? ShapeType::kSphere : ShapeType::kCylinder;
    s.radius = in.number(node, "radius", path + ".radius");
    in.positive(s.radius, path + ".radius");
    if (type == "cylinder") {
      s.height = in.number(node, "height", path + ".height");
      in.positive(s.height, path + ".height");
    }
  } else if (type == "plane") {
    s.type = ShapeType::kPlane;
  } else if (type == "mesh") {
    s.type = ShapeType::kMesh;
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();
    if (const YAML::Node n = node["scale"]) {
      scale =
          n.IsSequence() ? in.vector3(n, path + ".scale") : Eigen::Vector3d::Constant(in.number(n, path + ".scale"));
      in.positive(scale, path + ".scale");
    }
    const std::string file = model_path(in, node, path, base_dir, {".stl", ".obj", ".ply"}, "an STL, OBJ or PLY file");
    const std::string problem = read_mesh_file(file, scale, s);
    if (!problem.empty()) in.fail(path + ".file", "'" + file + "': " + problem);
  } else if (type == "octomap") {
    s.type = ShapeType::kVoxels;
    const std::string file = model_path(in, node, path, base_dir, {".bt", ".ot"}, "an octomap (.bt or .ot)");
    const std::string problem = read_octomap_file(file, s);
    if (!problem.empty()) in.fail(path + ".file", "'" + file + "': " + problem);
  } else if (type == "forest") {
    read_forest(in, node, path, s, out);
    return;
  } else {
    read_room(in, node, path, s, out);
    return;
  }
  out.push_back(std::move(s));
}

ContactConfig read_contact(const Reader& in, const YAML::Node& node) {
  in.check_keys(node, "contact", {"restitution", "friction", "crash_speed"});
  ContactConfig c;
  if (const YAML::Node n = node["restitution"]) c.restitution = in.number(n, "contact.restitution");
  if (const YAML::Node n = node["friction"]) c.friction = in.number(n, "contact.friction");
  if (const YAML::Node n = node["crash_speed"]) c.crash_speed = in.number(n, "contact.crash_speed");
  if (!(c.restitution >= 0.0 && c.restitution <= 1.0)) {
    in.fail("contact.restitution", "must be in [0, 1], got " + format_number(c.restitution));
  }
  in.non_negative(c.friction, "contact.friction");
  in.positive(c.crash_speed, "contact.crash_speed");
  return c;
}

}  // namespace

const char* shape_type_name(ShapeType type) {
  static const char* const kNames[] = {"box", "sphere", "cylinder", "plane", "mesh", "voxels"};  // ShapeType's order
  return kNames[static_cast<int>(type)];
}

WorldGeometry parse_world_geometry(const std::string& yaml_text, const std::string& source,
                                   const std::string& base_dir) {
  const YAML::Node root = load_yaml_mapping<ConfigError>(yaml_text, source, "a world (shapes, contact)");
  const Reader in(source);
  in.check_keys(root, "", {"shapes", "contact"});
  WorldGeometry world;
  if (const YAML::Node contact = root["contact"]) world.contact = read_contact(in, contact);
  const YAML::Node shapes = in.child(root, "shapes", "shapes", true);
  if (!shapes.IsSequence()) in.fail("shapes", "expected a list of shapes ([] for none)");
  world.entries = shapes.size();
  for (std::size_t i = 0; i < shapes.size(); ++i) read_entry(in, shapes[i], i, base_dir, world.shapes);
  std::map<std::string, std::size_t> entry_of;
  for (const Shape& s : world.shapes) {
    const auto [seen, fresh] = entry_of.emplace(s.name, s.entry);
    if (!fresh) {
      in.fail("shapes[" + std::to_string(s.entry) + "].name",
              "'" + s.name + "' is already the name of a shape of shapes[" + std::to_string(seen->second) + "]");
    }
  }
  validate_world_geometry(world, source);
  return world;
}

WorldGeometry load_world_geometry(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::string base_dir = slash == std::string::npos ? "." : path.substr(0, std::max<std::size_t>(slash, 1));
  return parse_world_geometry(read_text_file<ConfigError>(path, "world file"), path, base_dir);
}

void validate_world_geometry(const WorldGeometry& world, const std::string& source) {
  const Reader in(source);
  for (std::size_t i = 0; i < world.shapes.size(); ++i) {
    const Shape& s = world.shapes[i];
    const std::string key = "shape '" + s.name + "'";
    if (!s.position.allFinite()) in.fail(key, "position must be finite");
    if (!s.rotation.allFinite() || !(s.rotation.transpose() * s.rotation).isIdentity(1e-9) ||
        !(s.rotation.determinant() > 0.0)) {
      in.fail(key, "rotation must be a rotation matrix");
    }
    switch (s.type) {
      case ShapeType::kBox:
        in.positive(s.size, key + " size");
        break;
      case ShapeType::kSphere:
        in.positive(s.radius, key + " radius");
        break;
      case ShapeType::kCylinder:
        in.positive(s.radius, key + " radius");
        in.positive(s.height, key + " height");
        break;
      case ShapeType::kPlane:
        break;
      case ShapeType::kMesh:
        if (s.triangles.empty()) in.fail(key, "a mesh needs a triangle");
        for (const Eigen::Vector3d& v : s.vertices) {
          if (!v.allFinite()) in.fail(key, "a vertex is not finite");
        }
        for (const auto& t : s.triangles) {
          for (std::uint32_t v : t) {
            if (v >= s.vertices.size())
              in.fail(key, "a triangle names vertex " + std::to_string(v) + " of " + std::to_string(s.vertices.size()));
          }
        }
        break;
      case ShapeType::kVoxels:
        for (const Voxel& v : s.voxels) {
          if (!v.centre.allFinite()) in.fail(key, "a voxel's centre is not finite");
          in.positive(v.size, key + " voxel size");
        }
        break;
    }
  }
}

}  // namespace quadrotor_sim
