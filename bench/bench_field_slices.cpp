// Benchmark of the sweep-field and slice stages (issue 3): harmonic solve
// (CHOLMOD vs Eigen LDLT), critical points, 300 level sets, flattening, on the
// bunny at the default tet size, with 1 and 2 TBB threads. Each thread count
// runs in a forked child so its peak RSS is its own.
//
// usage: bench_field_slices [SURFACE.off] [CONFIG.json|""] [SLICES] [TET_SIZE]
//   defaults: /work/shared/data/surfaces/bunny.off, automatic constraints, 300, 0.03
#include <sys/resource.h>
#include <sys/wait.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "field/constraints.h"
#include "field/critical_points.h"
#include "field/harmonic_field.h"
#include "field/sweep_config.h"
#include "io/read_surface.h"
#include "mesh/error.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"
#include "validate/validate_surface.h"

using namespace hexsweep;
using Clock = std::chrono::steady_clock;

namespace {
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

void run(const std::string& path, const std::string& config_path, int slices, int threads, double tet_size) {
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
  auto t = Clock::now();
  const ValidatedSurface vs = validate_surface(read_surface(path), path);
  const double t_read = since(t);
  t = Clock::now();
  TetrahedralizeConfig tc;
  if (tet_size > 0) tc.tet_size = tet_size;
  const TetMesh tet = tetrahedralize(vs.mesh, tc);
  const double t_tet = since(t);
  SweepConfig cfg = config_path.empty() ? SweepConfig{} : read_sweep_config(config_path);
  t = Clock::now();
  const SweepConstraints c = resolve_constraints(cfg, vs.mesh, tet, vs.input_vertex);
  const double t_constraints = since(t);
  const SweepField f = solve_harmonic(tet, c.min_vertices, c.max_vertices, SparseSolver::cholmod_supernodal);
  t = Clock::now();
  const SweepField g = solve_harmonic(tet, c.min_vertices, c.max_vertices, SparseSolver::eigen_ldlt);
  const double t_ldlt = since(t);
  // CHOLMOD again: the first factorisation also pays BLAS/thread start-up.
  const SweepField f2 = solve_harmonic(tet, c.min_vertices, c.max_vertices, SparseSolver::cholmod_supernodal);
  std::vector<char> fixed(tet.V.rows(), 0);
  for (int v : c.min_vertices) fixed[v] = 1;
  for (int v : c.max_vertices) fixed[v] = 1;
  t = Clock::now();
  const CriticalPoints cp = classify_critical_points(tet, f.u, fixed);
  const double t_crit = since(t);
  t = Clock::now();
  std::vector<LevelSet> levels = extract_level_sets(tet, f.u, slices);
  const double t_slice = since(t);
  t = Clock::now();
  flatten_level_sets(levels);
  const double t_flat = since(t);
  int comps = 0, disks = 0, lscm = 0, tutte = 0;
  size_t tris = 0;
  double worst_angle = 0, mean_angle = 0;
  for (const auto& ls : levels)
    for (const auto& sc : ls.components) {
      ++comps;
      tris += sc.F.rows();
      if (!sc.is_disk) continue;
      ++disks;
      lscm += sc.flattening == "lscm";
      tutte += sc.flattening == "tutte";
      worst_angle = std::max(worst_angle, sc.angle_distortion);
      mean_angle += sc.angle_distortion;
    }
  if (threads == 1) {
    std::printf("model %s: %d surface vertices; tets %d, tet vertices %d (TetGen %.2f s, read+validate %.2f s)\n",
                path.c_str(), int(vs.mesh.V.rows()), int(tet.T.rows()), int(tet.V.rows()), t_tet, t_read);
    std::printf("constraints: %s; %zu min / %zu max tet vertices (%.3f s)\n", c.description.c_str(),
                c.min_vertices.size(), c.max_vertices.size(), t_constraints);
    std::printf("stiffness: %d edges, %d negative cot weights (%.1f%%)\n", f.edges, f.negative_weights,
                100.0 * f.negative_weights / std::max(1, f.edges));
    std::printf("solve: CHOLMOD supernodal %.3f s then %.3f s (+%.3f s assembly), Eigen SimplicialLDLT %.3f s; "
                "|u_chol - u_ldlt| = %.2e\n",
                f.solve_seconds, f2.solve_seconds, f.assembly_seconds, g.solve_seconds,
                (f.u - g.u).cwiseAbs().maxCoeff());
    std::printf("residual %.2e, max principle violation %.2e; saddles %zu (splits %d, merges %d), "
                "unintended extrema %zu\n",
                f.residual, f.max_principle_violation, cp.saddles.size(), cp.splits(), cp.merges(),
                cp.unintended_extrema.size());
    std::printf("slices: %d levels, %d components (%d disks), %zu triangles; flattening lscm %d, tutte %d, "
                "angle distortion mean %.4f max %.4f\n",
                slices, comps, disks, tris, lscm, tutte, disks ? mean_angle / disks : 0.0, worst_angle);
    (void)t_ldlt;
  }
  const double total = f.assembly_seconds + f.solve_seconds + t_crit + t_slice + t_flat;
  std::printf("threads %d: assembly %.3f s, solve (CHOLMOD) %.3f s, critical points %.3f s, %d slices %.3f s, "
              "flattening %.3f s; total %.3f s\n",
              threads, f.assembly_seconds, f.solve_seconds, t_crit, slices, t_slice, t_flat, total);
  std::fflush(stdout);
}
}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "/work/shared/data/surfaces/bunny.off";
  const std::string config = argc > 2 ? argv[2] : "";
  const int slices = argc > 3 ? std::atoi(argv[3]) : 300;
  const double tet_size = argc > 4 ? std::atof(argv[4]) : 0;  // 0: tetrahedralize's default
  for (int threads : {1, 2}) {
    std::fflush(stdout);  // or the child would print the parent's buffered lines again
    const pid_t pid = fork();
    if (pid == 0) {
      try {
        run(path, config, slices, threads, tet_size);
      } catch (const Error& e) {
        std::fprintf(stderr, "bench: %s\n", e.what());
        _exit(1);
      }
      _exit(0);
    }
    int status = 0;
    rusage ru{};
    wait4(pid, &status, 0, &ru);
    std::printf("threads %d: peak RSS %.1f MB%s\n", threads, ru.ru_maxrss / 1024.0,
                WIFEXITED(status) && WEXITSTATUS(status) == 0 ? "" : " (FAILED)");
  }
  return 0;
}
