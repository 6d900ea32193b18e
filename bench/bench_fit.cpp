// Fit + certification figures: analytic O-grid cylinder and twisted U-tube hex
// meshes (5 blocks), base complex from compute_base_complex(), default FitConfig.
// Prints blocks, certification, scaled Jacobian, interface gap, two-sided
// surface deviation, times and peak memory. Usage: bench_fit [threads]
#include <tbb/global_control.h>

#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "../tests/spline/spline_fixtures.h"
#include "quality/compute_base_complex.h"
#include "shapes/procedural.h"
#include "report/run_report.h"
#include "spline/fit_multipatch.h"

using namespace hexsweep;

namespace {
double cpu_seconds() {
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void run(const char* name, const testing::MeshWithBlocks& m, const SurfaceMesh& surface) {
  const auto t0 = std::chrono::steady_clock::now();
  const BaseComplex cx = compute_base_complex(m.mesh);
  const double t_bc = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  FitConfig cfg;
  FitReport rep;
  const auto t1 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  cfg.deviation_samples = 0;  // first pass: fit + certify only (no surface measure)
  fit_multipatch(m.mesh, cx, cfg, nullptr, &rep);
  const double cpu_fit = cpu_seconds() - c0;
  const double wall_fit = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
  cfg.deviation_samples = FitConfig{}.deviation_samples;
  const Multipatch mp = fit_multipatch(m.mesh, cx, cfg, &surface, &rep);
  const double t_all = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() - wall_fit;
  std::printf("%s: %ld hexes, base complex %zu blocks (%.2f s)\n", name, long(m.mesh.H.rows()), cx.blocks.size(), t_bc);
  std::printf("  classes %d, interfaces %d, boundary faces %d, unknowns %d (x3), samples %d, remedy rounds %d\n",
              rep.edge_classes, rep.interfaces, rep.boundary_faces, rep.unknowns, rep.samples, rep.remedy_rounds);
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const PatchQuality& q = mp.quality[p];
    const FitPatchReport& r = rep.patches[p];
    std::printf("  patch %zu: degree %d,%d,%d spans %d,%d,%d  %s (min det bound %.3g) SJ min %.3f mean %.3f  dev max %.4f%% rms %.4f%%  remedy %s\n",
                p, r.degree[0], r.degree[1], r.degree[2], r.spans[0], r.spans[1], r.spans[2], q.status.c_str(),
                q.min_det_bound, q.scaled_jacobian_min, q.scaled_jacobian_mean, 100 * q.deviation_max_rel,
                100 * q.deviation_rms_rel, q.remedy.c_str());
  }
  std::printf("  certified %d/%zu, interface gap %.2e (= %.2e diag), deviation max %.4f%% rms %.4f%% of diag\n",
              rep.certified, mp.patches.size(), rep.interface_gap, rep.interface_gap / rep.diagonal,
              100 * rep.deviation_max_rel, 100 * rep.deviation_rms_rel);
  std::printf("  fit + certify + scaled Jacobian + gap, no surface: wall %.3f s, CPU %.3f s (all threads)\n", wall_fit, cpu_fit);
  std::printf("  solver: %s, %.3f s\n", rep.solver_iterations ? ("CG + Jacobi, " + std::to_string(rep.solver_iterations) + " iterations").c_str() : "SimplicialLDLT", rep.seconds_solve);
  std::printf("  time: fit %.3f s, certify %.3f s, fit+certify %.3f s, measure (SJ, gap, deviation) %.3f s, total %.3f s; peak RSS %.1f MB\n",
              rep.seconds_fit, rep.seconds_certify, rep.seconds_fit + rep.seconds_certify, rep.seconds_measure, t_all,
              peak_memory_mb());
}
}  // namespace

int main(int argc, char** argv) {
  const int threads = argc > 1 ? std::atoi(argv[1]) : 2;
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
  std::printf("bench_fit, %d threads\n", threads);
  run("O-grid cylinder r=1 h=4 (8x8 + ring 4, 24 layers)", testing::ogrid_cylinder(1.0, 4.0, 8, 4, 24),
      shapes::cylinder(1.0, 4.0, 256));
  // shapes::twisted_u_tube() = u_tube(2, 0.8, 3, pi/2, 0.6): the O-grid turns by pi/2 inside the section.
  run("twisted U-tube (12x12 + ring 6, 116 layers)", testing::ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 12, 6, 116),
      shapes::u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 128));
  return 0;
}
