#include "platoon/io/formats/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "platoon/camera/camera_response.hpp"
#include "platoon/core/config_error.hpp"
#include "platoon/core/enum_names.hpp"
#include "platoon/render/scene.hpp"
#include "platoon/render/textures.hpp"

namespace platoon {
namespace {

constexpr std::array<EnumName<SensorType>, 2> kSensorTypes{
    {{SensorType::ideal, "ideal"}, {SensorType::image, "image"}}};

std::string joinKey(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

// YAML's plain numbers, read in full: an optional sign, then what std::from_chars reads. No
// surrounding space, no trailing text ("0.3x"), no hexadecimal; the caller checks the range.
template <typename T>
bool parseWhole(const std::string& s, T& value) {
  const std::size_t start = !s.empty() && s[0] == '+' && s.size() > 1 && s[1] != '-' ? 1 : 0;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data() + start, end, value);
  return r.ec == std::errc() && r.ptr == end;
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

/// Reads the keys of one YAML map, remembering which ones were used, so that leftovers can be
/// reported as unknown keys. All errors name the full dotted key.
class MapReader {
 public:
  MapReader(YAML::Node node, std::string prefix, const std::string& source)
      : node_(std::move(node)), prefix_(std::move(prefix)), source_(source) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(prefix_, "expected a map of keys");
    // yaml-cpp keeps duplicate keys and lookups see only the first: refuse them.
    // A key that is itself a list or a map has no name to report or to look up.
    std::set<std::string> seen;
    if (node_ && node_.IsMap())
      for (const auto& kv : node_) {
        if (!kv.first.IsScalar())
          fail(prefix_, "line " + std::to_string(kv.first.Mark().line + 1) +
                            ": a key must be a plain name, not a list or a map");
        if (!seen.insert(kv.first.Scalar()).second) fail(joinKey(prefix_, kv.first.Scalar()), "duplicate key");
      }
  }

  /// The key is given; a key with no value (`k_d:`) is an error, not the default.
  bool has(const std::string& key) {
    used_.insert(key);
    if (!node_ || !node_.IsMap() || !node_[key]) return false;
    if (node_[key].IsNull()) fail(joinKey(prefix_, key), "has no value (leave the key out for the default)");
    return true;
  }

  double number(const std::string& key, double fallback) {
    if (!has(key)) return fallback;
    return toNumber(node_[key], joinKey(prefix_, key));
  }

  std::string text(const std::string& key, const std::string& fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar()) fail(joinKey(prefix_, key), "expected a string");
    return n.Scalar();
  }

  /// One of an enum's names, read by its `parse` function (which throws ConfigError naming the key).
  template <typename E>
  E named(const std::string& key, E fallback, E (*parse)(const std::string&, const std::string&)) {
    if (!has(key)) return fallback;
    const std::string name = text(key, "");
    try {
      return parse(name, joinKey(prefix_, key));
    } catch (const ConfigError& e) {
      fail(e.field(), e.reason());
    }
  }

  /// A whole number in [lo, hi], checked before it is narrowed to any smaller type.
  long long integer(const std::string& key, long long fallback, long long lo, long long hi) {
    if (!has(key)) return fallback;
    const std::string k = joinKey(prefix_, key);
    const YAML::Node n = node_[key];
    long long v = 0;
    if (!n.IsScalar() || !parseWhole(n.Scalar(), v)) {
      double x = 0.0;  // a whole number too big for long long is out of range, not "not a number"
      if (n.IsScalar() && n.Scalar().find_first_not_of("+-0123456789") == std::string::npos &&
          parseWhole(n.Scalar(), x))
        fail(k, range(lo, hi));
      fail(k, "expected a whole number");
    }
    if (v < lo || v > hi) fail(k, range(lo, hi));
    return v;
  }

  /// `true` or `false`, spelt so: anything else (True, yes, 1, ture) is an error, not false.
  bool flag(const std::string& key, bool fallback) {
    if (!has(key)) return fallback;
    const YAML::Node n = node_[key];
    if (!n.IsScalar() || (n.Scalar() != "true" && n.Scalar() != "false"))
      fail(joinKey(prefix_, key), "expected true or false");
    return n.Scalar() == "true";
  }

  /// A scalar (same value for every entry) or a list of exactly `count` values (extra entries of
  /// a longer list are ignored, so --followers can shrink a scenario).
  std::vector<double> perFollower(const std::string& key, std::size_t count, double fallback) {
    if (!has(key)) return std::vector<double>(count, fallback);
    const YAML::Node n = node_[key];
    const std::string k = joinKey(prefix_, key);
    if (n.IsScalar()) return std::vector<double>(count, toNumber(n, k));
    if (!n.IsSequence()) fail(k, "expected a number or a list of numbers");
    if (n.size() < count) {
      fail(k, "has " + std::to_string(n.size()) + " entries but there are " + std::to_string(count) + " followers");
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < count; ++i) out.push_back(toNumber(n[i], k + "[" + std::to_string(i) + "]"));
    return out;
  }

  YAML::Node child(const std::string& key) {
    used_.insert(key);
    return node_ && node_.IsMap() ? node_[key] : YAML::Node();
  }

  void rejectUnknownKeys() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_)
      if (!used_.count(kv.first.Scalar())) fail(joinKey(prefix_, kv.first.Scalar()), "unknown key");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw ConfigError(key, reason, source_);
  }

 private:
  double toNumber(const YAML::Node& n, const std::string& key) const {
    double v = 0.0;
    if (!n.IsScalar() || !parseWhole(n.Scalar(), v)) fail(key, "expected a number");
    if (!std::isfinite(v)) fail(key, "must be finite");
    return v;
  }

  static std::string range(long long lo, long long hi) {
    return "must be in " + std::to_string(lo) + ".." + std::to_string(hi);
  }

  YAML::Node node_;
  std::string prefix_;
  const std::string& source_;
  std::set<std::string> used_;
};

// yaml-cpp's Node::operator= rebinds shared nodes, so walk the path with fresh copies.
void applyOverride(YAML::Node& root, const std::string& assignment, const std::string& source) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set", "expected key=value (got '" + assignment + "')", source);
  const std::string path = assignment.substr(0, eq);
  YAML::Node value;
  try {
    value = YAML::Load(assignment.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, "cannot parse override value: " + e.msg, source);
  }
  std::vector<std::string> keys;
  std::stringstream ss(path);
  for (std::string k; std::getline(ss, k, '.');) keys.push_back(k);
  if (path.back() == '.' || std::find(keys.begin(), keys.end(), "") != keys.end())
    throw ConfigError(path, "--set: empty key between dots", source);

  // Walks into a list by index, or into a map by key (creating it); a plain value has no keys.
  auto descend = [&](YAML::Node parent, std::size_t depth) -> YAML::Node {
    const std::string& key = keys[depth];
    if (parent.IsScalar()) {
      std::string parent_key = depth == 0 ? "the scenario" : keys[0];
      for (std::size_t i = 1; i < depth; ++i) parent_key += "." + keys[i];
      throw ConfigError(path, parent_key + " is a value, not a map or a list: it has no key '" + key + "'", source);
    }
    if (!parent.IsSequence()) return parent[key];
    std::size_t idx = 0;
    if (!parseWhole(key, idx) || key[0] == '+') throw ConfigError(path, "'" + key + "' is not a list index", source);
    if (idx >= parent.size()) throw ConfigError(path, "list index " + key + " out of range", source);
    return parent[idx];
  };
  std::vector<YAML::Node> chain{root};
  for (std::size_t i = 0; i + 1 < keys.size(); ++i) chain.push_back(descend(chain.back(), i));
  YAML::Node target = descend(chain.back(), keys.size() - 1);
  target = value;
}

LeaderSpec readLeader(MapReader& top, Pose2& start, int& substeps, const std::string& source) {
  YAML::Node node = top.child("leader");
  if (!node || !node.IsMap()) throw ConfigError("leader.segments", "required: the leader's maneuver", source);
  MapReader r(node, "leader", source);
  start.x = r.number("x", 0.0);
  start.y = r.number("y", 0.0);
  start.phi = deg2rad(r.number("phi_deg", 0.0));
  substeps = static_cast<int>(r.integer("substeps", 10, 1, 1000));

  LeaderSpec spec;
  spec.ramp_s = r.number("ramp_s", spec.ramp_s);
  spec.start_speed = r.number("start_speed", spec.start_speed);
  YAML::Node segs = r.child("segments");
  if (!segs || !segs.IsSequence() || segs.size() == 0)
    r.fail("leader.segments", "required: a non-empty list of segments");
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const std::string prefix = "leader.segments[" + std::to_string(i) + "]";
    MapReader s(segs[i], prefix, source);
    ManeuverSegment seg;
    const std::string type = s.text("type", "");
    if (!parseSegmentType(type, seg.type))
      s.fail(prefix + ".type", "expected straight, turn or s_curve (got '" + type + "')");
    seg.duration_s = s.number("duration_s", 0.0);
    seg.v = s.number("v", 0.0);
    seg.omega = s.number("omega", 0.0);
    s.rejectUnknownKeys();
    spec.segments.push_back(seg);
  }
  r.rejectUnknownKeys();
  return spec;
}

// A path relative to the scenario file, made absolute so that a resolved copy written elsewhere
// still finds it.
std::string resolvePath(const std::string& path, const std::string& source) {
  if (path.empty()) return path;
  std::filesystem::path p(path);
  const auto slash = source.find_last_of('/');
  if (p.is_relative() && slash != std::string::npos) p = source.substr(0, slash + 1) + path;
  return std::filesystem::absolute(p).lexically_normal().string();
}

PanelSpec readPanel(YAML::Node node, const std::string& prefix, PanelSpec p, const std::string& source) {
  MapReader r(node, prefix, source);
  p.enabled = r.flag("enabled", p.enabled);
  p.width_m = r.number("width_m", p.width_m);
  p.height_m = r.number("height_m", p.height_m);
  p.bottom_m = r.number("bottom_m", p.bottom_m);
  p.offset_m = r.number("offset_m", p.offset_m);
  p.albedo = r.number("albedo", p.albedo);
  p.texture = resolvePath(r.text("texture", p.texture), source);
  r.rejectUnknownKeys();
  return p;
}

// render.lights: a list of {x, y, z, intensity}; absent or null keeps the defaults.
void readLights(MapReader& r, SceneSpec& s, const std::string& source) {
  const YAML::Node lights = r.child("lights");
  if (lights && !lights.IsNull()) {
    if (!lights.IsSequence()) r.fail("render.lights", "expected a list of {x, y, z, intensity}");
    s.lights.clear();
    for (std::size_t i = 0; i < lights.size(); ++i) {
      MapReader l(lights[i], "render.lights[" + std::to_string(i) + "]", source);
      Light L;
      L.x = l.number("x", 0.0), L.y = l.number("y", 0.0), L.z = l.number("z", 0.0);
      L.intensity = l.number("intensity", L.intensity);
      l.rejectUnknownKeys();
      s.lights.push_back(L);
    }
  }
}

void readFloor(MapReader& r, SceneSpec& s, const std::string& source) {
  MapReader f(r.child("floor"), "render.floor", source);
  const std::string pattern = f.text("pattern", toString(s.floor.pattern));
  if (pattern == "uniform")
    s.floor.pattern = FloorPattern::uniform;
  else if (pattern == "checker")
    s.floor.pattern = FloorPattern::checker;
  else if (pattern == "image")
    s.floor.pattern = FloorPattern::image;
  else
    f.fail("render.floor.pattern", "expected uniform, checker or image (got '" + pattern + "')");
  s.floor.square_m = f.number("square_m", s.floor.square_m);
  s.floor.albedo_a = f.number("albedo_a", s.floor.albedo_a);
  s.floor.albedo_b = f.number("albedo_b", s.floor.albedo_b);
  s.floor.texture = resolvePath(f.text("texture", s.floor.texture), source);
  s.floor.tile_m = f.number("tile_m", s.floor.tile_m);
  f.rejectUnknownKeys();
}

void readWalls(MapReader& r, SceneSpec& s, const std::string& source) {
  MapReader w(r.child("walls"), "render.walls", source);
  s.walls.distance_m = w.number("distance_m", s.walls.distance_m);
  s.walls.height_m = w.number("height_m", s.walls.height_m);
  s.walls.albedo = w.number("albedo", s.walls.albedo);
  s.walls.texture = resolvePath(w.text("texture", s.walls.texture), source);
  s.walls.tile_m = w.number("tile_m", s.walls.tile_m);
  w.rejectUnknownKeys();
}

void readBodies(MapReader& r, SceneSpec& s, const std::string& source) {
  MapReader b(r.child("bodies"), "render.bodies", source);
  BodySpec& B = s.bodies;
  B.enabled = b.flag("enabled", B.enabled);
  B.length_m = b.number("length_m", B.length_m);
  B.width_m = b.number("width_m", B.width_m);
  B.height_m = b.number("height_m", B.height_m);
  B.clearance_m = b.number("clearance_m", B.clearance_m);
  B.albedo = b.number("albedo", B.albedo);
  B.wheel_radius_m = b.number("wheel_radius_m", B.wheel_radius_m);
  B.wheel_width_m = b.number("wheel_width_m", B.wheel_width_m);
  B.wheel_albedo = b.number("wheel_albedo", B.wheel_albedo);
  B.mast_radius_m = b.number("mast_radius_m", B.mast_radius_m);
  B.mast_albedo = b.number("mast_albedo", B.mast_albedo);
  b.rejectUnknownKeys();
}

void readRender(MapReader& top, RenderOptions& o, const std::string& source) {
  MapReader r(top.child("render"), "render", source);
  SceneSpec& s = o.scene;
  const std::string scene = r.text("scene", toString(s.type));
  if (scene == "room")
    s.type = SceneType::room;
  else if (scene == "void")
    s.type = SceneType::grey_void;
  else
    r.fail("render.scene", "expected room or void (got '" + scene + "')");
  o.supersampling = static_cast<int>(r.integer("supersampling", o.supersampling, 1, 16));
  s.background = r.number("background", s.background);
  o.response.noise_sigma = r.number("noise_sigma", o.response.noise_sigma);
  o.blur_sigma = r.number("blur_sigma", o.blur_sigma);
  try {
    o.response.curve = CameraResponse::parse(r.text("gamma", o.response.curve.spec()), "render.gamma");
  } catch (const ConfigError& e) {
    r.fail(e.field(), e.reason());
  }
  o.response.exposure = r.number("exposure", o.response.exposure);
  o.response.vignetting = r.number("vignetting", o.response.vignetting);
  o.exposure_s = r.number("exposure_s", o.exposure_s);
  s.ambient = r.number("ambient", s.ambient);
  s.sphere_albedo = r.number("sphere_albedo", s.sphere_albedo);
  s.tag_black = r.number("tag_black", s.tag_black);
  s.tag_white = r.number("tag_white", s.tag_white);
  readLights(r, s, source);
  readFloor(r, s, source);
  readWalls(r, s, source);
  s.door = readPanel(r.child("door"), "render.door", s.door, source);
  s.painting = readPanel(r.child("painting"), "render.painting", s.painting, source);
  readBodies(r, s, source);
  r.rejectUnknownKeys();
}

template <typename Fail>
void validateRender(const Scenario& sc, const Fail& fail) {
  const RenderOptions& ro = sc.render;
  const SceneSpec& s = ro.scene;
  auto unit = [&](const std::string& key, double v) {
    if (!(v >= 0.0 && v <= 1.0)) fail(key, "must be in [0, 1]");
  };
  auto positive = [&](const std::string& key, double v) {
    if (!(v > 0.0)) fail(key, "must be > 0");
  };
  if (!(s.background >= 0.0 && s.background <= 255.0)) fail("render.background", "must be in [0, 255]");
  if (!(ro.response.noise_sigma >= 0.0)) fail("render.noise_sigma", "must be >= 0");
  if (!(ro.blur_sigma >= 0.0)) fail("render.blur_sigma", "must be >= 0");
  positive("render.exposure", ro.response.exposure);
  if (!(ro.response.vignetting >= 0.0 && ro.response.vignetting < 1.0)) fail("render.vignetting", "must be in [0, 1)");
  if (!(ro.exposure_s >= 0.0 && ro.exposure_s <= 1.0 / sc.sim.control_rate_hz))
    fail("render.exposure_s", "must be in [0, 1 / control_rate_hz] (an exposure fits in a frame period)");
  if (!(s.ambient >= 0.0)) fail("render.ambient", "must be >= 0");
  if (!(s.sphere_albedo > 0.0 && s.sphere_albedo <= 1.0)) fail("render.sphere_albedo", "must be in (0, 1]");
  unit("render.tag_black", s.tag_black);
  unit("render.tag_white", s.tag_white);
  if (!(s.tag_black < s.tag_white)) fail("render.tag_white", "must be > render.tag_black");
  if (s.lights.size() > 4) fail("render.lights", "at most 4 lights");
  for (std::size_t i = 0; i < s.lights.size(); ++i) {
    const Light& L = s.lights[i];
    const std::string k = "render.lights[" + std::to_string(i) + "]";
    if (!(std::hypot(L.x, L.y, L.z) > 0.0)) fail(k, "direction (x, y, z) must not be zero");
    if (!(L.intensity >= 0.0)) fail(k + ".intensity", "must be >= 0");
  }
  positive("render.floor.square_m", s.floor.square_m);
  unit("render.floor.albedo_a", s.floor.albedo_a);
  unit("render.floor.albedo_b", s.floor.albedo_b);
  positive("render.floor.tile_m", s.floor.tile_m);
  if (s.floor.pattern == FloorPattern::image && s.floor.texture.empty())
    fail("render.floor.texture", "required for render.floor.pattern: image");
  if (!(s.walls.distance_m >= sc.camera.range_m))
    fail("render.walls.distance_m",
         "must be >= camera.range_m = " + formatNumber(sc.camera.range_m) + " (the predecessor stays in the room)");
  if (!(s.walls.height_m > sc.camera_mount.height_m)) fail("render.walls.height_m", "must be > camera.height_m");
  unit("render.walls.albedo", s.walls.albedo);
  positive("render.walls.tile_m", s.walls.tile_m);
  for (const auto& [name, p] :
       {std::pair<const char*, const PanelSpec&>{"render.door", s.door}, {"render.painting", s.painting}}) {
    positive(std::string(name) + ".width_m", p.width_m);
    positive(std::string(name) + ".height_m", p.height_m);
    unit(std::string(name) + ".albedo", p.albedo);
  }
  const BodySpec& B = s.bodies;
  positive("render.bodies.length_m", B.length_m);
  positive("render.bodies.width_m", B.width_m);
  positive("render.bodies.height_m", B.height_m);
  if (!(B.clearance_m >= 0.0)) fail("render.bodies.clearance_m", "must be >= 0");
  unit("render.bodies.albedo", B.albedo);
  if (!(B.wheel_radius_m > 0.0 && B.wheel_radius_m <= 0.5 * B.length_m))
    fail("render.bodies.wheel_radius_m", "must be in (0, length_m / 2]");
  positive("render.bodies.wheel_width_m", B.wheel_width_m);
  unit("render.bodies.wheel_albedo", B.wheel_albedo);
  positive("render.bodies.mast_radius_m", B.mast_radius_m);
  unit("render.bodies.mast_albedo", B.mast_albedo);
}

template <typename Fail>
void validateRun(const Scenario& sc, const Fail& fail) {
  const SimulationConfig& c = sc.sim;
  if (!(c.duration_s > 0.0)) fail("duration_s", "must be > 0");
  if (!(c.control_rate_hz > 0.0 && c.control_rate_hz <= 1000.0)) fail("control_rate_hz", "must be in (0, 1000]");
  // The name goes into figure titles and summaries: one line, no control characters.
  if (sc.name.size() > 200) fail("name", "at most 200 characters");
  for (const char ch : sc.name)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f)
      fail("name", "must be one line without control characters");
}

template <typename Fail>
void validateMarker(const Scenario& sc, const Fail& fail) {
  const MarkerSpec& mk = sc.marker;
  if (!(mk.sphere_radius_m > 0.0)) fail("marker.sphere_radius_m", "must be > 0");
  if (!(mk.tag_size_m > 0.0)) fail("marker.tag_size_m", "must be > 0");
  // Vehicle k carries tag id k, and followers 1..N see the tags of vehicles 0..N-1.
  const std::size_t followers = sc.sim.followers;
  if (sc.sensor == SensorType::image && mk.type == MarkerType::apriltag) {
    const int codes = aprilTagCodes(mk.tag_family);
    if (followers > static_cast<std::size_t>(codes))
      fail("marker.tag_family", std::string(toString(mk.tag_family)) + " has " + std::to_string(codes) +
                                    " codes, too few for " + std::to_string(followers) + " followers (tag ids 0.." +
                                    std::to_string(followers - 1) + "): use fewer followers or 36h11");
  }
}

template <typename Fail>
void validateTracker(const Scenario& sc, const Fail& fail) {
  try {
    CameraResponse::parse(sc.tracker.response, "tracker.response");
  } catch (const ConfigError& e) {
    fail(e.field(), e.reason());
  }
  if (!(sc.tracker.min_range_m > sc.marker.sphere_radius_m && sc.tracker.min_range_m < sc.camera.range_m))
    fail("tracker.min_range_m", "must be > marker.sphere_radius_m and < camera.range_m");
  if (!(sc.tracker.min_contrast > 0.0)) fail("tracker.min_contrast", "must be > 0");
  if (!(sc.tracker.quad_decimate >= 1.0)) fail("tracker.quad_decimate", "must be >= 1");
  if (!(sc.tracker.quad_sigma >= 0.0)) fail("tracker.quad_sigma", "must be >= 0");
}

// The PPC's own checks, reported under the scenario's key names; the constraints against the
// camera; Assumption A1 for every follower.
template <typename Fail>
void validatePpc(const Scenario& sc, const Fail& fail) {
  const SimulationConfig& c = sc.sim;
  const PpcSpec& p = c.spec;
  try {
    PpcController::validate(p, c.gains);
  } catch (const ConfigError& e) {
    const std::string& f = e.field();
    fail(f == "beta_con" || f == "rho_inf_beta" ? f + "_deg" : f, e.reason());
  }
  // The constraints must fit the camera (paper, after eq. Md_Mbeta).
  if (p.d_con > sc.camera.range_m)
    fail("d_con",
         "must be <= camera.range_m = " + formatNumber(sc.camera.range_m) + " (the marker must stay detectable)");
  if (p.beta_con > 0.5 * sc.camera.aov_rad + 1e-5)  // 1e-5 rad: u0 = 320 on 640 px makes AoV 89.99993 deg
    fail("beta_con_deg", "must be <= camera.aov_deg / 2 = " + formatNumber(rad2deg(0.5 * sc.camera.aov_rad)));

  // Assumption A1: every follower starts inside the constraints.
  for (std::size_t i = 0; i < c.initial.size(); ++i) {
    const RelativeState& s = c.initial[i];
    const std::string idx = "[" + std::to_string(i) + "]";
    if (!(s.d > p.d_col && s.d < p.d_con))
      fail("initial.d" + idx, "follower " + std::to_string(i + 1) + " starts at d = " + formatNumber(s.d) +
                                  " m, outside (d_col, d_con) = (" + formatNumber(p.d_col) + ", " +
                                  formatNumber(p.d_con) + "): violates Assumption A1");
    if (!(std::abs(s.beta) < p.beta_con))
      fail("initial.beta_deg" + idx,
           "follower " + std::to_string(i + 1) + " starts at beta = " + formatNumber(rad2deg(s.beta)) +
               " deg, not inside +-beta_con = " + formatNumber(rad2deg(p.beta_con)) + " deg: violates Assumption A1");
  }
}

void validate(const Scenario& sc) {
  const std::string& src = sc.source;
  auto fail = [&](const std::string& key, const std::string& reason) { throw ConfigError(key, reason, src); };
  validateRun(sc, fail);
  validateMarker(sc, fail);
  validateRender(sc, fail);
  validateTracker(sc, fail);
  if (sc.sensor_noise.range_sigma_m < 0.0) fail("sensor_noise.range_sigma_m", "must be >= 0");
  if (sc.sensor_noise.bearing_sigma_rad < 0.0) fail("sensor_noise.bearing_sigma_deg", "must be >= 0");
  if (!(sc.sim.marker_loss.hold_s >= 0.0)) fail("marker_loss.hold_s", "must be >= 0");
  if (sc.steady_state_from_s >= sc.sim.duration_s) fail("steady_state_from_s", "must be < duration_s");
  validatePpc(sc, fail);
  try {
    makeLeaderManeuver(sc);
  } catch (const ConfigError& e) {
    fail(e.field(), e.reason());
  }
  // Last, so that a copy of a scenario without its textures still reports its other errors first.
  try {
    const SceneTextures textures(sc.render.scene);  // every texture file must be readable
  } catch (const ConfigError& e) {
    fail(e.field(), e.reason());
  }
}

// The top level's plain keys: the run, the PPC's spec and gains.
void readTopLevel(MapReader& top, Scenario& sc) {
  SimulationConfig& c = sc.sim;
  PpcSpec& p = c.spec;
  PpcGains& g = c.gains;
  sc.name = top.text("name", "scenario");
  c.followers = static_cast<std::size_t>(top.integer("followers", 7, 1, 1000));
  c.duration_s = top.number("duration_s", 60.0);
  c.control_rate_hz = top.number("control_rate_hz", 30.0);
  sc.seed = static_cast<unsigned long long>(top.integer("seed", 1, 0, std::numeric_limits<long long>::max()));
  sc.sensor = top.named("sensor", SensorType::ideal, parseSensorType);
  sc.steady_state_from_s = top.number("steady_state_from_s", -1.0);

  p.d_des = top.number("d_des", p.d_des);
  p.d_col = top.number("d_col", p.d_col);
  p.d_con = top.number("d_con", p.d_con);
  p.beta_con = deg2rad(top.number("beta_con_deg", rad2deg(p.beta_con)));
  p.rho_inf_d = top.number("rho_inf_d", p.rho_inf_d);
  p.rho_inf_beta = deg2rad(top.number("rho_inf_beta_deg", rad2deg(p.rho_inf_beta)));
  p.l_d = top.number("l_d", p.l_d);
  p.l_beta = top.number("l_beta", p.l_beta);
  g.k_d = top.number("k_d", g.k_d);
  g.k_beta = top.number("k_beta", g.k_beta);
  g.v_max = top.number("v_max", g.v_max);
  g.omega_max = top.number("omega_max", g.omega_max);
  g.xi_margin = top.number("xi_margin", g.xi_margin);
  g.bearing_step_period_s = top.flag("bearing_step_limit", true) ? 1.0 / c.control_rate_hz : 0.0;
}

void readCamera(MapReader& top, Scenario& sc, const std::string& source) {
  MapReader r(top.child("camera"), "camera", source);
  sc.camera.range_m = r.number("range_m", sc.camera.range_m);
  if (!(sc.camera.range_m > 0.0)) r.fail("camera.range_m", "must be > 0");
  sc.camera_file = resolvePath(r.text("file", ""), source);  // absolute, so that toYaml's copy finds it
  const std::string camera_name = r.text("name", "");
  sc.camera_distortion = r.flag("distortion", false);
  sc.camera_mount.forward_m = r.number("forward_m", 0.0);
  sc.camera_mount.height_m = r.number("height_m", 0.0);
  if (!sc.camera_file.empty()) {
    if (r.has("aov_deg")) r.fail("camera.aov_deg", "give either camera.file or camera.aov_deg, not both");
    try {
      sc.camera_model =
          loadCameraXml(sc.camera_file, camera_name, sc.camera_distortion, sc.camera.range_m, &sc.camera_name);
    } catch (const ConfigError& e) {
      r.fail("camera.file", e.what());
    }
  } else {
    const double aov = deg2rad(r.number("aov_deg", 90.0));
    if (!(aov > 0.0 && aov < kPi)) r.fail("camera.aov_deg", "must be in (0, 180)");
    // 640 x 480, square pixels (as initFromFov); rounded so that 90 deg gives exactly 320.
    const double f = std::round(320.0 / std::tan(0.5 * aov) * 1e9) / 1e9;
    sc.camera_model.cam.initPersProjWithoutDistortion(f, f, 320.0, 240.0);
    sc.camera_model.range_m = sc.camera.range_m;
  }
  sc.camera.aov_rad = sc.camera_model.horizontalAov();
  r.rejectUnknownKeys();
}

void readMarker(MapReader& top, Scenario& sc, const std::string& source) {
  MapReader r(top.child("marker"), "marker", source);
  MarkerSpec& m = sc.marker;
  const std::string type = r.text("type", "sphere");
  if (!parseMarkerType(type, m.type)) r.fail("marker.type", "expected sphere or apriltag (got '" + type + "')");
  m.sphere_radius_m = r.number("sphere_radius_m", m.sphere_radius_m);
  m.tag_size_m = r.number("tag_size_m", m.tag_size_m);
  m.tag_family = r.named("tag_family", m.tag_family, parseTagFamily);
  // Each marker has its own mount, so --marker switches both the marker and where it sits.
  sc.sphere_height_m = r.number("sphere_height_m", sc.sphere_height_m);
  sc.tag_forward_m = r.number("tag_forward_m", sc.tag_forward_m);
  sc.tag_height_m = r.number("tag_height_m", sc.tag_height_m);
  m.forward_m = m.type == MarkerType::sphere ? 0.0 : sc.tag_forward_m;
  m.height_m = m.type == MarkerType::sphere ? sc.sphere_height_m : sc.tag_height_m;
  r.rejectUnknownKeys();
}

void readTracker(MapReader& top, TrackerOptions& o, const std::string& source) {
  MapReader r(top.child("tracker"), "tracker", source);
  o.pose_method = r.named("pose_method", o.pose_method, parsePoseMethod);
  o.quad_decimate = r.number("quad_decimate", o.quad_decimate);
  o.quad_sigma = r.number("quad_sigma", o.quad_sigma);
  o.max_fit_rms_px = r.number("max_fit_rms_px", o.max_fit_rms_px);
  o.response = r.text("response", o.response);
  o.refine_corners = r.flag("refine_corners", o.refine_corners);
  o.min_range_m = r.number("min_range_m", o.min_range_m);
  o.min_contrast = r.number("min_contrast", o.min_contrast);
  o.max_candidates = static_cast<int>(r.integer("max_candidates", o.max_candidates, 1, 1000));
  r.rejectUnknownKeys();
}

// sensor_noise, marker_loss and initial: the per-follower starting states.
void readLoop(MapReader& top, Scenario& sc, const std::string& source) {
  SimulationConfig& c = sc.sim;
  {
    MapReader r(top.child("sensor_noise"), "sensor_noise", source);
    sc.sensor_noise.range_sigma_m = r.number("range_sigma_m", 0.0);
    sc.sensor_noise.bearing_sigma_rad = deg2rad(r.number("bearing_sigma_deg", 0.0));
    r.rejectUnknownKeys();
  }
  {
    MapReader r(top.child("marker_loss"), "marker_loss", source);
    c.marker_loss.hold_s = r.number("hold_s", c.marker_loss.hold_s);
    r.rejectUnknownKeys();
  }
  MapReader r(top.child("initial"), "initial", source);
  const auto d = r.perFollower("d", c.followers, c.spec.d_des);
  const auto beta = r.perFollower("beta_deg", c.followers, 0.0);
  const auto gamma = r.perFollower("gamma_deg", c.followers, 0.0);
  r.rejectUnknownKeys();
  c.initial.clear();
  for (std::size_t i = 0; i < c.followers; ++i)
    c.initial.push_back(RelativeState{d[i], deg2rad(beta[i]), deg2rad(gamma[i])});
}

Scenario readScenario(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ConfigError("", "YAML syntax error at line " + std::to_string(e.mark.line + 1) + ": " + e.msg, source);
  }
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  for (const std::string& o : overrides) applyOverride(root, o, source);

  Scenario sc;
  sc.source = source;
  MapReader top(root, "", source);
  readTopLevel(top, sc);
  readCamera(top, sc, source);
  readMarker(top, sc, source);
  readRender(top, sc.render, source);
  readTracker(top, sc.tracker, source);
  readLoop(top, sc, source);
  sc.leader = readLeader(top, sc.sim.leader_start, sc.sim.leader_substeps, source);
  top.rejectUnknownKeys();
  sc.render.seed = sc.seed;

  validate(sc);
  return sc;
}

// Numbers for toYaml, as decimals that read back as exactly the same double, so that the written
// scenario reproduces the run bit for bit: the shortest of 15, 16 and 17 significant digits.
std::string number(double v) {
  char b[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    double back = 0.0;
    if (parseWhole(b, back) && back == v) break;
  }
  return b;
}

// An angle the scenario holds in radians but reads in degrees: a decimal d with deg2rad(d) == rad
// exactly. Since rad came from deg2rad of the file's own decimal, one lies within a few ulp of
// rad2deg(rad).
std::string degrees(double rad) {
  const double d = rad2deg(rad);
  for (int digits = 15; digits <= 17; ++digits) {
    char b[32];
    std::snprintf(b, sizeof b, "%.*g", digits, d);
    double back = 0.0;
    if (parseWhole(b, back) && deg2rad(back) == rad) return b;
  }
  double up = d, down = d;
  for (int k = 0; k < 8; ++k) {
    up = std::nextafter(up, HUGE_VAL), down = std::nextafter(down, -HUGE_VAL);
    if (deg2rad(up) == rad) return number(up);
    if (deg2rad(down) == rad) return number(down);
  }
  return number(d);
}

// camera.aov_deg that gives back the same px: parsing rounds px to 1e-9 px, which absorbs the last
// bits of the arctangent.
std::string aovDegrees(const CameraModel& camera) {
  return number(rad2deg(2.0 * std::atan(320.0 / camera.cam.get_px())));
}

}  // namespace

const char* toString(SensorType sensor) { return nameIn(kSensorTypes, sensor); }

SensorType parseSensorType(const std::string& name, const std::string& key) {
  if (const std::optional<SensorType> s = valueIn(kSensorTypes, name)) return *s;
  throw ConfigError(key, "unknown sensor '" + name + "' (available: " + listOf(kSensorTypes) + ")");
}

std::vector<std::string> sensorTypeNames() { return namesIn(kSensorTypes); }

LeaderManeuver makeLeaderManeuver(const Scenario& sc) {
  return LeaderManeuver(sc.leader.segments, sc.leader.ramp_s, sc.leader.start_speed);
}

Scenario parseScenario(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  try {
    return readScenario(text, source, overrides);
  } catch (const YAML::Exception& e) {  // a shape the readers do not expect still ends as one line naming the file
    throw ConfigError("",
                      "YAML error" +
                          (e.mark.is_null() ? std::string() : " at line " + std::to_string(e.mark.line + 1)) + ": " +
                          e.msg,
                      source);
  }
}

Scenario loadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path);
  if (!in) throw ConfigError("", "cannot open scenario file", path);
  std::stringstream text;
  text << in.rdbuf();
  return parseScenario(text.str(), path, overrides);
}

namespace {

// The run, the sensor and its noise.
void emitRun(YAML::Emitter& out, const Scenario& sc) {
  const SimulationConfig& c = sc.sim;
  out << YAML::Key << "name" << YAML::Value << sc.name;
  out << YAML::Key << "followers" << YAML::Value << c.followers;
  out << YAML::Key << "duration_s" << YAML::Value << number(c.duration_s);
  out << YAML::Key << "control_rate_hz" << YAML::Value << number(c.control_rate_hz);
  out << YAML::Key << "seed" << YAML::Value << sc.seed;
  out << YAML::Key << "sensor" << YAML::Value << toString(sc.sensor);
  out << YAML::Key << "sensor_noise" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "range_sigma_m"
      << YAML::Value << number(sc.sensor_noise.range_sigma_m) << YAML::Key << "bearing_sigma_deg" << YAML::Value
      << degrees(sc.sensor_noise.bearing_sigma_rad) << YAML::EndMap;
}

void emitCamera(YAML::Emitter& out, const Scenario& sc) {
  out << YAML::Key << "camera" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "range_m" << YAML::Value
      << number(sc.camera.range_m);
  if (sc.camera_file.empty())
    out << YAML::Key << "aov_deg" << YAML::Value << aovDegrees(sc.camera_model);
  else
    out << YAML::Key << "file" << YAML::Value << sc.camera_file << YAML::Key << "name" << YAML::Value << sc.camera_name
        << YAML::Key << "distortion" << YAML::Value << sc.camera_distortion;
  out << YAML::Key << "forward_m" << YAML::Value << number(sc.camera_mount.forward_m) << YAML::Key << "height_m"
      << YAML::Value << number(sc.camera_mount.height_m) << YAML::EndMap;
}

void emitMarker(YAML::Emitter& out, const Scenario& sc) {
  out << YAML::Key << "marker" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value
      << toString(sc.marker.type) << YAML::Key << "sphere_radius_m" << YAML::Value << number(sc.marker.sphere_radius_m)
      << YAML::Key << "tag_size_m" << YAML::Value << number(sc.marker.tag_size_m) << YAML::Key << "tag_family"
      << YAML::Value << toString(sc.marker.tag_family) << YAML::Key << "sphere_height_m" << YAML::Value
      << number(sc.sphere_height_m) << YAML::Key << "tag_forward_m" << YAML::Value << number(sc.tag_forward_m)
      << YAML::Key << "tag_height_m" << YAML::Value << number(sc.tag_height_m) << YAML::EndMap;
}

// The room's surfaces, inside the render map.
void emitRoom(YAML::Emitter& out, const SceneSpec& rs) {
  out << YAML::Key << "floor" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "pattern" << YAML::Value
      << toString(rs.floor.pattern) << YAML::Key << "square_m" << YAML::Value << number(rs.floor.square_m) << YAML::Key
      << "albedo_a" << YAML::Value << number(rs.floor.albedo_a) << YAML::Key << "albedo_b" << YAML::Value
      << number(rs.floor.albedo_b) << YAML::Key << "texture" << YAML::Value << rs.floor.texture << YAML::Key << "tile_m"
      << YAML::Value << number(rs.floor.tile_m) << YAML::EndMap;
  out << YAML::Key << "walls" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "distance_m" << YAML::Value
      << number(rs.walls.distance_m) << YAML::Key << "height_m" << YAML::Value << number(rs.walls.height_m) << YAML::Key
      << "albedo" << YAML::Value << number(rs.walls.albedo) << YAML::Key << "texture" << YAML::Value << rs.walls.texture
      << YAML::Key << "tile_m" << YAML::Value << number(rs.walls.tile_m) << YAML::EndMap;
  for (const auto& [name, panel] :
       {std::pair<const char*, const PanelSpec&>{"door", rs.door}, {"painting", rs.painting}})
    out << YAML::Key << name << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value
        << panel.enabled << YAML::Key << "width_m" << YAML::Value << number(panel.width_m) << YAML::Key << "height_m"
        << YAML::Value << number(panel.height_m) << YAML::Key << "bottom_m" << YAML::Value << number(panel.bottom_m)
        << YAML::Key << "offset_m" << YAML::Value << number(panel.offset_m) << YAML::Key << "albedo" << YAML::Value
        << number(panel.albedo) << YAML::Key << "texture" << YAML::Value << panel.texture << YAML::EndMap;
  const BodySpec& B = rs.bodies;
  out << YAML::Key << "bodies" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "enabled" << YAML::Value
      << B.enabled << YAML::Key << "length_m" << YAML::Value << number(B.length_m) << YAML::Key << "width_m"
      << YAML::Value << number(B.width_m) << YAML::Key << "height_m" << YAML::Value << number(B.height_m) << YAML::Key
      << "clearance_m" << YAML::Value << number(B.clearance_m) << YAML::Key << "albedo" << YAML::Value
      << number(B.albedo) << YAML::Key << "wheel_radius_m" << YAML::Value << number(B.wheel_radius_m) << YAML::Key
      << "wheel_width_m" << YAML::Value << number(B.wheel_width_m) << YAML::Key << "wheel_albedo" << YAML::Value
      << number(B.wheel_albedo) << YAML::Key << "mast_radius_m" << YAML::Value << number(B.mast_radius_m) << YAML::Key
      << "mast_albedo" << YAML::Value << number(B.mast_albedo) << YAML::EndMap;
}

void emitRender(YAML::Emitter& out, const RenderOptions& ro) {
  const SceneSpec& rs = ro.scene;
  out << YAML::Key << "render" << YAML::Value << YAML::BeginMap << YAML::Key << "scene" << YAML::Value
      << toString(rs.type) << YAML::Key << "supersampling" << YAML::Value << ro.supersampling << YAML::Key
      << "background" << YAML::Value << number(rs.background) << YAML::Key << "noise_sigma" << YAML::Value
      << number(ro.response.noise_sigma) << YAML::Key << "blur_sigma" << YAML::Value << number(ro.blur_sigma)
      << YAML::Key << "gamma" << YAML::Value << ro.response.curve.spec() << YAML::Key << "exposure" << YAML::Value
      << number(ro.response.exposure) << YAML::Key << "vignetting" << YAML::Value << number(ro.response.vignetting)
      << YAML::Key << "exposure_s" << YAML::Value << number(ro.exposure_s) << YAML::Key << "ambient" << YAML::Value
      << number(rs.ambient) << YAML::Key << "sphere_albedo" << YAML::Value << number(rs.sphere_albedo) << YAML::Key
      << "tag_black" << YAML::Value << number(rs.tag_black) << YAML::Key << "tag_white" << YAML::Value
      << number(rs.tag_white) << YAML::Key << "lights" << YAML::Value << YAML::BeginSeq;
  for (const Light& L : rs.lights)
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "x" << YAML::Value << number(L.x) << YAML::Key << "y"
        << YAML::Value << number(L.y) << YAML::Key << "z" << YAML::Value << number(L.z) << YAML::Key << "intensity"
        << YAML::Value << number(L.intensity) << YAML::EndMap;
  out << YAML::EndSeq;
  emitRoom(out, rs);
  out << YAML::EndMap;
}

void emitTracker(YAML::Emitter& out, const TrackerOptions& o) {
  out << YAML::Key << "tracker" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "pose_method"
      << YAML::Value << toString(o.pose_method) << YAML::Key << "quad_decimate" << YAML::Value
      << number(o.quad_decimate) << YAML::Key << "quad_sigma" << YAML::Value << number(o.quad_sigma) << YAML::Key
      << "max_fit_rms_px" << YAML::Value << number(o.max_fit_rms_px) << YAML::Key << "response" << YAML::Value
      << o.response << YAML::Key << "refine_corners" << YAML::Value << o.refine_corners << YAML::Key << "min_range_m"
      << YAML::Value << number(o.min_range_m) << YAML::Key << "min_contrast" << YAML::Value << number(o.min_contrast)
      << YAML::Key << "max_candidates" << YAML::Value << o.max_candidates << YAML::EndMap;
}

// The PPC's spec and gains, the marker-loss policy.
void emitPpc(YAML::Emitter& out, const Scenario& sc) {
  const SimulationConfig& c = sc.sim;
  const PpcSpec& p = c.spec;
  const PpcGains& g = c.gains;
  if (sc.steady_state_from_s >= 0.0)
    out << YAML::Key << "steady_state_from_s" << YAML::Value << number(sc.steady_state_from_s);
  out << YAML::Key << "d_des" << YAML::Value << number(p.d_des);
  out << YAML::Key << "d_col" << YAML::Value << number(p.d_col);
  out << YAML::Key << "d_con" << YAML::Value << number(p.d_con);
  out << YAML::Key << "beta_con_deg" << YAML::Value << degrees(p.beta_con);
  out << YAML::Key << "rho_inf_d" << YAML::Value << number(p.rho_inf_d);
  out << YAML::Key << "rho_inf_beta_deg" << YAML::Value << degrees(p.rho_inf_beta);
  out << YAML::Key << "l_d" << YAML::Value << number(p.l_d);
  out << YAML::Key << "l_beta" << YAML::Value << number(p.l_beta);
  out << YAML::Key << "k_d" << YAML::Value << number(g.k_d);
  out << YAML::Key << "k_beta" << YAML::Value << number(g.k_beta);
  out << YAML::Key << "v_max" << YAML::Value << number(g.v_max);
  out << YAML::Key << "omega_max" << YAML::Value << number(g.omega_max);
  out << YAML::Key << "xi_margin" << YAML::Value << number(g.xi_margin);
  out << YAML::Key << "bearing_step_limit" << YAML::Value << (g.bearing_step_period_s > 0.0);
  out << YAML::Key << "marker_loss" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "hold_s"
      << YAML::Value << number(c.marker_loss.hold_s) << YAML::EndMap;
}

void emitInitial(YAML::Emitter& out, const SimulationConfig& c) {
  std::vector<std::string> d, beta, gamma;
  for (const RelativeState& s : c.initial) {
    d.push_back(number(s.d));
    beta.push_back(degrees(s.beta));
    gamma.push_back(degrees(s.gamma));
  }
  out << YAML::Key << "initial" << YAML::Value << YAML::BeginMap << YAML::Key << "d" << YAML::Value << YAML::Flow << d
      << YAML::Key << "beta_deg" << YAML::Value << YAML::Flow << beta << YAML::Key << "gamma_deg" << YAML::Value
      << YAML::Flow << gamma << YAML::EndMap;
}

void emitLeader(YAML::Emitter& out, const Scenario& sc) {
  const SimulationConfig& c = sc.sim;
  out << YAML::Key << "leader" << YAML::Value << YAML::BeginMap << YAML::Key << "x" << YAML::Value
      << number(c.leader_start.x) << YAML::Key << "y" << YAML::Value << number(c.leader_start.y) << YAML::Key
      << "phi_deg" << YAML::Value << degrees(c.leader_start.phi) << YAML::Key << "substeps" << YAML::Value
      << c.leader_substeps << YAML::Key << "start_speed" << YAML::Value << number(sc.leader.start_speed) << YAML::Key
      << "ramp_s" << YAML::Value << number(sc.leader.ramp_s) << YAML::Key << "segments" << YAML::Value
      << YAML::BeginSeq;
  for (const ManeuverSegment& s : sc.leader.segments) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "type" << YAML::Value << toString(s.type) << YAML::Key
        << "duration_s" << YAML::Value << number(s.duration_s) << YAML::Key << "v" << YAML::Value << number(s.v)
        << YAML::Key << "omega" << YAML::Value << number(s.omega) << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
}

}  // namespace

std::string toYaml(const Scenario& sc) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  emitRun(out, sc);
  emitCamera(out, sc);
  emitMarker(out, sc);
  emitRender(out, sc.render);
  emitTracker(out, sc.tracker);
  emitPpc(out, sc);
  emitInitial(out, sc.sim);
  emitLeader(out, sc);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace platoon
