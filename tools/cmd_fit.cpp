// `hexsweep fit HEXMESH [-s SURFACE] [--degree P] [--spans N] -o patches.(xml|mfem|txt|vtu|h5)`:
// one trivariate B-spline patch per base-complex block of any conforming hex
// mesh (.mesh .vtk .vtu), C0 interfaces, certified det J (docs/fitting.md).
// Prints per-patch certification, scaled Jacobian (Gauss points) and surface
// deviation. The file is written in every case; exit code 5 (quality_failure)
// when a patch is not certified.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "iga_export/multipatch_io.h"
#include "io/read_surface.h"
#include "io/volume_mesh_io.h"
#include "mesh/error.h"
#include "number_validators.h"
#include "quality/compute_base_complex.h"
#include "spline/fit_multipatch.h"

namespace hexsweep::cli {

namespace {
struct FitOptions {
  std::string input, surface, output;
  FitConfig config;
  bool no_remedies = false;
  bool ascii = false;  // .vtu as ASCII instead of zlib-compressed binary
};

std::string pct(double rel) {
  if (rel < 0) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f%%", 100 * rel);
  return b;
}
}  // namespace

void add_fit_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opt = std::make_shared<FitOptions>();
  auto* cmd = app.add_subcommand("fit", "Fit one certified trivariate B-spline patch per base-complex block of a hex mesh");
  cmd->add_option("HEXMESH", opt->input, "Conforming hex mesh (.mesh .vtk .vtu)")->required();
  cmd->add_option("-s,--surface", opt->surface, "Input surface (.off .obj .stl .ply) for the deviation measure");
  cmd->add_option("-o,--output", opt->output, "Multipatch file (.xml G+Smo, .mfem, .txt GeoPDEs, .vtu Bezier, .h5)")
      ->required();
  cmd->add_option("--degree", opt->config.degree, "Spline degree per direction (default 3)")->check(CLI::Range(1, 10));
  cmd->add_option("--spans", opt->config.spans,
                  "Knot spans per edge class (default: cells / --cells-per-span)")
      ->check(non_negative_number);
  cmd->add_option("--cells-per-span", opt->config.cells_per_span,
                  "Target hex cells per knot span (default 2)")
      ->check(positive_number);
  cmd->add_option("--fairness", opt->config.fairness,
                  "Weight of the control-net fairness term (default 1e-3)")
      ->check(non_negative_number);
  cmd->add_option("--boundary-weight", opt->config.boundary_weight, "Weight of samples on outer faces (default 10)")
      ->check(CLI::Range(1.0, 1e6));
  cmd->add_flag("--ascii", opt->ascii, "Write a .vtu output as ASCII text instead of zlib-compressed binary");
  cmd->add_flag("--no-remedies", opt->no_remedies, "Report uncertified patches instead of trying remedies");
  cmd->callback([&run, &global, opt] {
    run = [&global, opt] {
      using Clock = std::chrono::steady_clock;
      const auto t0 = Clock::now();
      FitConfig cfg = opt->config;
      cfg.remedies = !opt->no_remedies;
      const HexMesh mesh = read_hex_mesh(opt->input);
      std::unique_ptr<SurfaceMesh> surface;
      if (!opt->surface.empty()) surface = std::make_unique<SurfaceMesh>(read_surface(opt->surface));
      if (!global.quiet) std::cerr << "fit: " << mesh.H.rows() << " hexes, computing base complex\n";
      BaseComplex bc;
      try {
        bc = compute_base_complex(mesh);
      } catch (const InputError& e) {
        throw InputError(opt->input, e.what());
      }
      FitReport rep;
      const Multipatch mp = fit_multipatch(mesh, bc, cfg, surface.get(), &rep);
      write_multipatch(opt->output, mp, opt->ascii ? VtkEncoding::ascii : VtkEncoding::zlib);
      const double total = std::chrono::duration<double>(Clock::now() - t0).count();

      std::printf("input: %s (%ld hexes), %d blocks, %d edge classes, %d interfaces, %d boundary faces\n",
                  opt->input.c_str(), long(mesh.H.rows()), rep.blocks, rep.edge_classes, rep.interfaces,
                  rep.boundary_faces);
      std::printf("patch  degree  spans      status      min det bound  SJ min  SJ mean  dev max    dev rms    remedy\n");
      for (size_t p = 0; p < mp.patches.size(); ++p) {
        const PatchQuality& q = mp.quality[p];
        const FitPatchReport& r = rep.patches[p];
        char spans[32];
        std::snprintf(spans, sizeof spans, "%dx%dx%d", r.spans[0], r.spans[1], r.spans[2]);
        std::printf("%5zu  %d,%d,%d   %-9s  %-10s  %13.4g  %6.3f  %7.3f  %-9s  %-9s  %s\n", p, r.degree[0], r.degree[1],
                    r.degree[2], spans, q.status.c_str(), q.min_det_bound, q.scaled_jacobian_min,
                    q.scaled_jacobian_mean, pct(q.deviation_max_rel).c_str(), pct(q.deviation_rms_rel).c_str(),
                    q.remedy.c_str());
      }
      std::printf("certified %d of %zu patches (negative %d, undecided %d); scaled Jacobian min %.3f mean %.3f\n",
                  rep.certified, mp.patches.size(), rep.negative, rep.undecided, rep.scaled_jacobian_min,
                  rep.scaled_jacobian_mean);
      std::printf("interface gap %.3g (%.3g x bbox diagonal); surface deviation max %s rms %s of the surface diagonal\n",
                  rep.interface_gap, rep.diagonal > 0 ? rep.interface_gap / rep.diagonal : 0.0,
                  pct(rep.deviation_max_rel).c_str(), pct(rep.deviation_rms_rel).c_str());
      std::printf("unknowns %d control points (%d fixed), %d samples; time fit %.2f s, certify %.2f s, measure %.2f s, total %.2f s\n",
                  rep.unknowns, rep.fixed, rep.samples, rep.seconds_fit, rep.seconds_certify, rep.seconds_measure, total);
      std::printf("wrote %s\n", opt->output.c_str());
      if (rep.certified != int(mp.patches.size()))
        throw QualityError(std::to_string(int(mp.patches.size()) - rep.certified) + " of " +
                           std::to_string(mp.patches.size()) + " patches are not certified (det J > 0 not proved)");
    };
  });
}

}  // namespace hexsweep::cli
