#pragma once
// The user's design of the sweep: where the harmonic field u is 0 (minimum) and
// 1 (maximum), read from a JSON config (schema: docs/config.md).
//
//   { "min": [ SELECTOR, ... ], "max": [ SELECTOR, ... ], "slices": 200 }
//
// A SELECTOR picks INPUT-surface vertices (input file numbering):
//   {"vertices": [i, j, ...]}                          the listed vertices
//   {"ball": {"center": [x, y, z], "radius": r}}        |x - center| <= r
//   {"halfspace": {"normal": [nx, ny, nz], "offset": c}} n . x <= c
//   {"nearest": [x, y, z]}                              the one closest vertex
//   {"geodesic": {"center": [x, y, z], "radius": r}}   within geodesic distance r
//                                                      (along the tet-mesh boundary's
//                                                      edges) of the boundary vertex
//                                                      nearest to center
//   {"all": [SELECTOR, ...]}                            intersection
// Several selectors in one list are a union. Parsing checks syntax only; the
// mesh-dependent checks (empty selections, overlap, unconstrained volume
// components) happen in resolve_constraints (field/constraints.h).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "mesh/meshes.h"

namespace hexsweep {

struct Selector {
  enum class Kind { vertices, ball, halfspace, nearest, all, geodesic, face };
  Kind kind = Kind::vertices;
  std::vector<int> vertices;  // Kind::vertices
  Vec3 center = Vec3::Zero();  // ball, nearest, geodesic, face (a point on the face)
  double radius = 0;           // ball, geodesic
  Vec3 normal = Vec3::UnitZ();  // halfspace (normalised)
  double offset = 0;            // halfspace
  double feature_angle = 45;    // face: degrees; edges bending more are the face's creases
  std::vector<Selector> children;  // all
  std::string where;  // JSON path for messages, e.g. "max[1].all[0]"
};

// The selector {"geodesic": {"center": center, "radius": radius}}: how the
// automatic designs write their regions (sweep.json, automatic candidates).
Selector geodesic_selector(const Vec3& center, double radius);

// The selector {"face": {"point": point, "feature_angle": angle}}: the
// crease-bounded face (field/crease_faces.h) of the input triangle nearest
// to `point`, as the automatic "end faces" design writes its regions.
Selector face_selector(const Vec3& point, double feature_angle);

// A cut (docs/config.md, "cuts"): the part of the plane through `point` with
// unit normal `normal` that lies inside the shape within distance `radius` of
// `point`. The tet mesh is split along it (field/cut_tets.h); u = 0 on the side
// the normal points away from, u = 1 on the side it points to.
struct Cut {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // normalised
  double radius = 0;
  std::string where;  // JSON path for messages, e.g. "cuts[0]"
};

struct SweepConfig {
  // Both empty: the automatic default (geodesic diameter, field/constraints.h).
  std::vector<Selector> min, max;
  // Cut surfaces through handles (a periodic sweep around each loop); with
  // cuts, min and max may be left out.
  std::vector<Cut> cuts;
  int slices = 200;          // number of level sets
  bool allow_holes = false;  // keep non-disk slices instead of failing
  // Optional tet size for the tetrahedralization stage (0: its default).
  double tet_size = 0;
  // Repair the input surface before validation (like --repair; validate/validate_surface.h).
  bool repair = false;
  // Whole-run time limit in seconds (like --time-limit, which overrides it;
  // 0: none). Not written back into sweep.json: it is not part of the design.
  double time_limit = 0;
  // Trim min/max regions that bulge far beyond the disk their rim spans to
  // their outer caps (field/trim_regions.h); "trim_regions" in the JSON file.
  bool trim_regions = true;
  // Junctions of a branching sweep: "basic" or "valence5" ("bifurcation" in
  // the JSON file, --bifurcation on the command line; sweep/assemble_hexes.h);
  // empty (not given): basic, and valence5 tried where the basic junctions
  // leave hexes no patch can interpolate (sweep/hexmesh_pipeline.h).
  std::string bifurcation;
  std::string source = "<config>";  // file name used in error messages
  // Automatic default only: end-region radius relative to the bounding-box
  // diagonal (field/constraints.h). Not read from the JSON file.
  double automatic_radius = 0.02;
  bool automatic() const { return min.empty() && max.empty() && cuts.empty(); }
};

// Parses a sweep config. Throws ConfigError "<source_name>: <path>: <problem>"
// on unknown keys, wrong types, non-finite numbers, negative indices, a
// non-positive radius, a zero normal, slices outside [1, 100000], or only one of
// "min"/"max" given without "cuts". Allowed top-level keys: min, max, cuts,
// slices, allow_holes, tet_size, repair, trim_regions, bifurcation, time_limit, description, model.
// A cut is {"point": [x, y, z], "normal": [nx, ny, nz], "radius": r}, all three required.
SweepConfig parse_sweep_config(const nlohmann::json& json, const std::string& source_name);

// Reads and parses a JSON file; InputError-free: a missing or malformed file is a
// ConfigError naming the file.
SweepConfig read_sweep_config(const std::string& path);

}  // namespace hexsweep
