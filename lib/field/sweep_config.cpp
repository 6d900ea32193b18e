#include "field/sweep_config.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "mesh/error.h"

namespace hexsweep {
namespace {

using nlohmann::json;

struct Parser {
  std::string source;

  [[noreturn]] void fail(const std::string& where, const std::string& problem) const {
    throw ConfigError(source + ": " + (where.empty() ? "" : where + ": ") + problem);
  }

  void only_keys(const json& j, const std::string& where, const std::set<std::string>& keys) const {
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!keys.count(it.key())) {
        std::string list;
        for (const auto& k : keys) list += (list.empty() ? "" : ", ") + k;
        fail(where, "unknown key \"" + it.key() + "\" (expected one of: " + list + ")");
      }
  }

  double number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "expected a number, got " + std::string(j.type_name()));
    const double x = j.get<double>();
    if (!std::isfinite(x)) fail(where, "the number is not finite");
    return x;
  }

  Vec3 point(const json& j, const std::string& where) const {
    if (!j.is_array() || j.size() != 3) fail(where, "expected an array of 3 numbers");
    return Vec3(number(j[0], where + "[0]"), number(j[1], where + "[1]"), number(j[2], where + "[2]"));
  }

  const json& member(const json& j, const std::string& key, const std::string& where) const {
    auto it = j.find(key);
    if (it == j.end()) fail(where, "missing key \"" + key + "\"");
    return *it;
  }

  Selector selector(const json& j, const std::string& where) const {
    if (!j.is_object() || j.size() != 1)
      fail(where,
           "a selector is an object with exactly one key: vertices, ball, halfspace, nearest, geodesic, face or all");
    only_keys(j, where, {"vertices", "ball", "halfspace", "nearest", "all", "geodesic", "face"});
    Selector s;
    s.where = where;
    const std::string key = j.begin().key();
    const json& v = j.begin().value();
    const std::string w = where + "." + key;
    if (key == "vertices") {
      s.kind = Selector::Kind::vertices;
      if (!v.is_array() || v.empty()) fail(w, "expected a non-empty array of vertex indices");
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string wi = w + "[" + std::to_string(i) + "]";
        if (!v[i].is_number_integer()) fail(wi, "expected an integer vertex index");
        const long long id = v[i].get<long long>();
        if (id < 0 || id > 2147483647LL) fail(wi, "vertex index " + std::to_string(id) + " is out of range");
        s.vertices.push_back(int(id));
      }
    } else if (key == "ball" || key == "geodesic") {
      s.kind = key == "ball" ? Selector::Kind::ball : Selector::Kind::geodesic;
      if (!v.is_object()) fail(w, "expected {\"center\": [x, y, z], \"radius\": r}");
      only_keys(v, w, {"center", "radius"});
      s.center = point(member(v, "center", w), w + ".center");
      s.radius = number(member(v, "radius", w), w + ".radius");
      if (!(s.radius > 0)) fail(w + ".radius", "the radius must be positive");
    } else if (key == "halfspace") {
      s.kind = Selector::Kind::halfspace;
      if (!v.is_object()) fail(w, "expected {\"normal\": [nx, ny, nz], \"offset\": c}");
      only_keys(v, w, {"normal", "offset"});
      const Vec3 n = point(member(v, "normal", w), w + ".normal");
      const double len = n.norm();
      if (!(len > 0)) fail(w + ".normal", "the normal must not be zero");
      // n.x <= c is invariant under scaling both by 1/|n|.
      s.normal = n / len;
      s.offset = number(member(v, "offset", w), w + ".offset") / len;
    } else if (key == "face") {
      s.kind = Selector::Kind::face;
      if (!v.is_object()) fail(w, "expected {\"point\": [x, y, z], \"feature_angle\": degrees}");
      only_keys(v, w, {"point", "feature_angle"});
      s.center = point(member(v, "point", w), w + ".point");
      if (v.contains("feature_angle")) s.feature_angle = number(v["feature_angle"], w + ".feature_angle");
      if (!(s.feature_angle > 0 && s.feature_angle < 180))
        fail(w + ".feature_angle", "the feature angle must be between 0 and 180 degrees");
    } else if (key == "nearest") {
      s.kind = Selector::Kind::nearest;
      s.center = point(v, w);
    } else {
      s.kind = Selector::Kind::all;
      if (!v.is_array() || v.empty()) fail(w, "expected a non-empty array of selectors");
      for (size_t i = 0; i < v.size(); ++i) s.children.push_back(selector(v[i], w + "[" + std::to_string(i) + "]"));
    }
    return s;
  }

  Cut cut(const json& j, const std::string& where) const {
    if (!j.is_object()) fail(where, "expected {\"point\": [x, y, z], \"normal\": [nx, ny, nz], \"radius\": r}");
    only_keys(j, where, {"point", "normal", "radius"});
    Cut c;
    c.where = where;
    c.point = point(member(j, "point", where), where + ".point");
    const Vec3 n = point(member(j, "normal", where), where + ".normal");
    if (!(n.norm() > 0)) fail(where + ".normal", "the normal must not be zero");
    c.normal = n.normalized();
    c.radius = number(member(j, "radius", where), where + ".radius");
    if (!(c.radius > 0)) fail(where + ".radius", "the radius must be positive");
    return c;
  }

  std::vector<Selector> selectors(const json& j, const std::string& where) const {
    if (!j.is_array() || j.empty()) fail(where, "expected a non-empty array of selectors");
    std::vector<Selector> out;
    for (size_t i = 0; i < j.size(); ++i) out.push_back(selector(j[i], where + "[" + std::to_string(i) + "]"));
    return out;
  }
};

}  // namespace

SweepConfig parse_sweep_config(const json& j, const std::string& source_name) {
  Parser p{source_name};
  if (!j.is_object()) p.fail("", "the config must be a JSON object");
  p.only_keys(j, "",
              {"min", "max", "cuts", "slices", "allow_holes", "tet_size", "repair", "trim_regions", "bifurcation",
               "time_limit", "description", "model"});
  SweepConfig c;
  c.source = source_name;
  const bool has_min = j.contains("min"), has_max = j.contains("max");
  if (j.contains("cuts")) {
    const json& cuts = j["cuts"];
    if (!cuts.is_array() || cuts.empty()) p.fail("cuts", "expected a non-empty array of cuts");
    for (size_t i = 0; i < cuts.size(); ++i) c.cuts.push_back(p.cut(cuts[i], "cuts[" + std::to_string(i) + "]"));
  }
  // A cut gives both u = 0 and u = 1, so with cuts either region may be left out.
  if (has_min != has_max && c.cuts.empty())
    p.fail("", std::string("\"") + (has_min ? "max" : "min") +
                   "\" is missing: give both \"min\" and \"max\", or neither for the automatic default");
  if (has_min) c.min = p.selectors(j["min"], "min");
  if (has_max) c.max = p.selectors(j["max"], "max");
  if (j.contains("slices")) {
    const json& s = j["slices"];
    if (!s.is_number_integer()) p.fail("slices", "expected an integer");
    const long long n = s.get<long long>();
    if (n < 1 || n > 100000) p.fail("slices", "must be between 1 and 100000, got " + std::to_string(n));
    c.slices = int(n);
  }
  if (j.contains("allow_holes")) {
    if (!j["allow_holes"].is_boolean()) p.fail("allow_holes", "expected true or false");
    c.allow_holes = j["allow_holes"].get<bool>();
  }
  if (j.contains("trim_regions")) {
    if (!j["trim_regions"].is_boolean()) p.fail("trim_regions", "expected true or false");
    c.trim_regions = j["trim_regions"].get<bool>();
  }
  if (j.contains("bifurcation")) {
    const json& b = j["bifurcation"];
    if (!b.is_string() || (b.get<std::string>() != "basic" && b.get<std::string>() != "valence5"))
      p.fail("bifurcation", "expected \"basic\" or \"valence5\"");
    c.bifurcation = b.get<std::string>();
  }
  if (j.contains("repair")) {
    if (!j["repair"].is_boolean()) p.fail("repair", "expected true or false");
    c.repair = j["repair"].get<bool>();
  }
  if (j.contains("tet_size")) {
    c.tet_size = p.number(j["tet_size"], "tet_size");
    if (!(c.tet_size > 0 && c.tet_size < 1)) p.fail("tet_size", "must be in (0, 1) (relative to the bounding-box diagonal)");
  }
  if (j.contains("time_limit")) {
    c.time_limit = p.number(j["time_limit"], "time_limit");
    if (!(c.time_limit >= 0)) p.fail("time_limit", "must be a number of seconds >= 0 (0: no limit)");
  }
  for (const char* key : {"description", "model"})
    if (j.contains(key) && !j[key].is_string()) p.fail(key, "expected a string");
  return c;
}

SweepConfig read_sweep_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the config file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    // e.what() looks like "[json.exception.parse_error.101] parse error at line 3, column 5: ...".
    std::string msg = e.what();
    const auto pos = msg.find("] ");
    throw ConfigError(path + ": invalid JSON: " + (pos == std::string::npos ? msg : msg.substr(pos + 2)));
  }
  return parse_sweep_config(j, path);
}

Selector geodesic_selector(const Vec3& center, double radius) {
  Selector s;
  s.kind = Selector::Kind::geodesic;
  s.center = center;
  s.radius = radius;
  return s;
}

Selector face_selector(const Vec3& point, double feature_angle) {
  Selector s;
  s.kind = Selector::Kind::face;
  s.center = point;
  s.feature_angle = feature_angle;
  return s;
}

}  // namespace hexsweep
