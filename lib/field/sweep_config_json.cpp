#include "field/sweep_config_json.h"

#include <nlohmann/json.hpp>

#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

using nlohmann::json;

json point(const Vec3& p) { return json::array({p.x(), p.y(), p.z()}); }

json selector_json(const Selector& s) {
  switch (s.kind) {
    case Selector::Kind::vertices:
      return {{"vertices", s.vertices}};
    case Selector::Kind::ball:
      return {{"ball", {{"center", point(s.center)}, {"radius", s.radius}}}};
    case Selector::Kind::geodesic:
      return {{"geodesic", {{"center", point(s.center)}, {"radius", s.radius}}}};
    case Selector::Kind::halfspace:
      return {{"halfspace", {{"normal", point(s.normal)}, {"offset", s.offset}}}};
    case Selector::Kind::nearest:
      return {{"nearest", point(s.center)}};
    case Selector::Kind::face:
      return {{"face", {{"point", point(s.center)}, {"feature_angle", s.feature_angle}}}};
    case Selector::Kind::all: {
      json children = json::array();
      for (const Selector& c : s.children) children.push_back(selector_json(c));
      return {{"all", children}};
    }
  }
  return json::object();
}

}  // namespace

SweepConfig explicit_sweep_config(const SweepConfig& used, const SweepConstraints& c,
                                  const SurfaceMesh& surface, const TetMesh& tet) {
  if (!used.automatic()) return used;
  SweepConfig out = used;
  const double radius = used.automatic_radius * bounding_box_diagonal(surface.V);
  for (size_t k = 0; k + 1 < c.diameter_ends.size(); k += 2) {
    out.min.push_back(geodesic_selector(tet.V.row(c.diameter_ends[k]).transpose(), radius));
    out.max.push_back(geodesic_selector(tet.V.row(c.diameter_ends[k + 1]).transpose(), radius));
  }
  return out;
}

json sweep_config_json(const SweepConfig& config, const std::string& description) {
  json j;
  if (!description.empty()) j["description"] = description;
  json mn = json::array(), mx = json::array();
  for (const Selector& s : config.min) mn.push_back(selector_json(s));
  for (const Selector& s : config.max) mx.push_back(selector_json(s));
  if (!config.automatic()) {
    if (!mn.empty()) j["min"] = mn;  // a sweep with cuts may leave out either
    if (!mx.empty()) j["max"] = mx;
  }
  if (!config.cuts.empty()) {
    json cuts = json::array();
    for (const Cut& c : config.cuts)
      cuts.push_back({{"point", {c.point.x(), c.point.y(), c.point.z()}},
                      {"normal", {c.normal.x(), c.normal.y(), c.normal.z()}},
                      {"radius", c.radius}});
    j["cuts"] = cuts;
  }
  j["slices"] = config.slices;
  if (config.tet_size > 0) j["tet_size"] = config.tet_size;
  j["allow_holes"] = config.allow_holes;
  j["repair"] = config.repair;
  j["trim_regions"] = config.trim_regions;
  if (!config.bifurcation.empty()) j["bifurcation"] = config.bifurcation;  // else not chosen
  return j;
}

void write_sweep_config(const std::string& path, const SweepConfig& config, const std::string& description) {
  const std::string text = sweep_config_json(config, description).dump(2) + "\n";
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace hexsweep
