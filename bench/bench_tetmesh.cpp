// bench_tetmesh [MODEL.off ...]: read + validate + tetrahedralize at the default
// tet size, per model: times of each step, tet counts, peak RSS (getrusage;
// the process's peak, so it grows monotonically across models).
// Default models: the bunny and the armadillo of /work/shared/data/surfaces.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "io/read_surface.h"
#include "mesh/error.h"
#include "report/run_report.h"
#include "tetra/tetrahedralize.h"
#include "validate/validate_surface.h"

using namespace hexsweep;

namespace {
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> models(argv + 1, argv + argc);
  if (models.empty())
    models = {"/work/shared/data/surfaces/bunny.off", "/work/shared/data/surfaces/armadillo.off"};
  using clock = std::chrono::steady_clock;
  auto sec = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  std::printf("%-40s %9s %9s %9s %9s %9s %9s %9s %10s\n", "model", "tris", "read_s", "valid_s", "tet_s", "total_s",
              "tet_verts", "tets", "peakRSS_MB");
  int failures = 0;
  for (const std::string& path : models) {
    try {
      const auto t0 = clock::now();
      const SurfaceMesh s = read_surface(path);
      const auto t1 = clock::now();
      const ValidatedSurface v = validate_surface(s, path);
      const auto t2 = clock::now();
      const TetMesh m = tetrahedralize(v.mesh);
      const auto t3 = clock::now();
      std::printf("%-40s %9ld %9.3f %9.3f %9.3f %9.3f %9ld %9ld %10.1f\n", path.c_str(), long(v.mesh.F.rows()),
                  sec(t0, t1), sec(t1, t2), sec(t2, t3), sec(t0, t3), long(m.V.rows()), long(m.T.rows()), peak_memory_mb());
    } catch (const Error& e) {
      std::fprintf(stderr, "bench_tetmesh: %s\n", e.what());
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
