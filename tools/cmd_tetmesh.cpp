// `hexsweep tetmesh [INPUT] -o OUT.(mesh|vtu) [--tet-size R] [--largest-component]`:
// read + validate a closed surface, tetrahedralize it with TetGen, write the tet
// mesh, print a one-line summary. Without INPUT the built-in example
// (shapes::twisted_u_tube) is meshed.
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "commands.h"
#include "mesh_output_validator.h"
#include "io/read_surface.h"
#include "io/volume_mesh_io.h"
#include "mesh/error.h"
#include "shapes/procedural.h"
#include "tetra/tetrahedralize.h"
#include "validate/validate_surface.h"

namespace hexsweep::cli {
namespace {

struct TetmeshOptions {
  std::string input, output;
  TetrahedralizeConfig tet;
  bool largest_component = false;
};

// Smallest dihedral angle (degrees) and largest radius-edge ratio over all tets.
struct TetStats {
  double min_dihedral = 180, max_radius_edge = 0;
};

TetStats tet_stats(const TetMesh& m) {
  return tbb::parallel_reduce(
      tbb::blocked_range<Eigen::Index>(0, m.T.rows()), TetStats{},
      [&](const tbb::blocked_range<Eigen::Index>& r, TetStats s) {
        static constexpr int opp[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
        for (Eigen::Index t = r.begin(); t != r.end(); ++t) {
          Vec3 p[4];
          for (int k = 0; k < 4; ++k) p[k] = m.V.row(m.T(t, k));
          // Dihedral angle at edge (a,b) between faces (a,b,c) and (a,b,d).
          for (const auto& e : opp) {
            int o[2], n = 0;
            for (int k = 0; k < 4; ++k)
              if (k != e[0] && k != e[1]) o[n++] = k;
            const Vec3 ab = (p[e[1]] - p[e[0]]).normalized();
            Vec3 u = p[o[0]] - p[e[0]], w = p[o[1]] - p[e[0]];
            u -= u.dot(ab) * ab;
            w -= w.dot(ab) * ab;
            const double c = std::clamp(u.normalized().dot(w.normalized()), -1.0, 1.0);
            s.min_dihedral = std::min(s.min_dihedral, std::acos(c) * 180.0 / M_PI);
          }
          // Circumradius / shortest edge.
          const Vec3 a = p[1] - p[0], b = p[2] - p[0], c = p[3] - p[0];
          const Vec3 num = a.squaredNorm() * b.cross(c) + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b);
          const double R = num.norm() / (2.0 * std::abs(a.dot(b.cross(c))));
          double lmin = INFINITY;
          for (const auto& e : opp) lmin = std::min(lmin, (p[e[0]] - p[e[1]]).norm());
          s.max_radius_edge = std::max(s.max_radius_edge, R / lmin);
        }
        return s;
      },
      [](TetStats a, const TetStats& b) {
        a.min_dihedral = std::min(a.min_dihedral, b.min_dihedral);
        a.max_radius_edge = std::max(a.max_radius_edge, b.max_radius_edge);
        return a;
      });
}

void run_tetmesh(const TetmeshOptions& o, const GlobalOptions& global) {
  require_output_folder(o.output);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  auto say = [&](const std::string& line) {
    if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
  };
  SurfaceMesh surface;
  std::string name = o.input;
  if (o.input.empty()) {
    surface = shapes::twisted_u_tube();
    name = "built-in twisted U-tube";
  } else {
    std::vector<std::string> notes;
    surface = read_surface(o.input, &notes);
    for (const auto& n : notes) say(n);
  }
  ValidationOptions vopt;
  vopt.largest_component = o.largest_component;
  const ValidatedSurface valid = validate_surface(surface, name, vopt);
  for (const auto& w : valid.warnings) say("warning: " + w);
  const auto t1 = clock::now();
  TetStageInfo info;
  const TetMesh tets = tetrahedralize_input(valid.mesh, o.tet, name, &info);
  const auto t2 = clock::now();
  for (const auto& n : info.notes) say("note: " + n);
  if (info.mesher != "TetGen") say(name + ": tets made by " + info.mesher);
  Eigen::MatrixXd on_surface = tets.vertex_surface_triangle.cast<double>();
  write_tet_mesh(o.output, tets, {{"surface_triangle", on_surface, true}});
  const auto t3 = clock::now();
  const TetStats s = tet_stats(tets);
  auto sec = [](auto a, auto b) { return std::chrono::duration<double>(b - a).count(); };
  char line[512];
  std::snprintf(line, sizeof line,
                "%s: %ld vertices, %ld tets (surface: %ld vertices, %ld triangles, genus %d), min dihedral %.2f deg, "
                "max radius-edge %.2f; read+validate %.2fs, tetrahedralize %.2fs, write %.2fs -> %s",
                name.c_str(), long(tets.V.rows()), long(tets.T.rows()), long(valid.mesh.V.rows()),
                long(valid.mesh.F.rows()), valid.genus, s.min_dihedral, s.max_radius_edge, sec(t0, t1), sec(t1, t2),
                sec(t2, t3), o.output.c_str());
  std::cout << line << std::endl;
}

}  // namespace

void add_tetmesh_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<TetmeshOptions>();
  auto* cmd = app.add_subcommand("tetmesh", "Tetrahedralize a closed triangle surface (TetGen)");
  cmd->add_option("input", opts->input,
                  "Closed surface (.off .obj .stl .ply); without it the built-in twisted U-tube is used");
  cmd->add_option("-o,--output", opts->output, "Tet mesh to write (.mesh MEDIT or .vtu VTK XML)")
      ->required()
      ->check(mesh_output_validator("OUT.(mesh|vtu)"));
  cmd->add_option("--tet-size", opts->tet.tet_size, "Target tet edge length relative to the bounding-box diagonal")
      ->check(CLI::Range(0.002, 1.0))
      ->capture_default_str();
  cmd->add_flag("--largest-component", opts->largest_component,
                "Keep only the component enclosing the largest volume instead of failing");
  cmd->callback([opts, &run, &global] { run = [opts, &global] { run_tetmesh(*opts, global); }; });
}

}  // namespace hexsweep::cli
