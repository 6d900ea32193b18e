// Times the quality stage on structured and O-grid hex meshes of about 50k and
// 500k hexes: hex_faces (connectivity), scaled_jacobians, compute_base_complex.
// Prints one line per mesh and stage (wall-clock seconds, best of 3).
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

// The known meshes of the quality tests (structured box, O-grid cylinder).
#include "../tests/quality/hex_test_meshes.h"
#include "quality/compute_base_complex.h"
#include "quality/hex_faces.h"
#include "quality/scaled_jacobian.h"

using namespace hexsweep;

namespace {

// Best of 3 runs: wall-clock seconds and process CPU seconds (all threads); on
// a shared machine CPU time is the steadier figure.
struct Timing {
  double wall = 1e300, cpu = 1e300;
};
Timing best_of_3(const std::function<void()>& f) {
  Timing best;
  for (int r = 0; r < 3; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    f();
    best.cpu = std::min(best.cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
    best.wall = std::min(best.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

void run(const std::string& name, const HexMesh& m) {
  Eigen::VectorXd sj;
  BaseComplex bc;
  const Timing t_faces = best_of_3([&] { (void)hex_faces(m); });
  const Timing t_sj = best_of_3([&] { sj = scaled_jacobians(m); });
  const Timing t_bc = best_of_3([&] { bc = compute_base_complex(m); });
  const QualitySummary q = summarize_quality(sj);
  std::printf("%-20s %7ld hexes  wall/cpu s: hex_faces %.3f/%.3f  scaled_jacobians %.3f/%.3f  "
              "base_complex (incl. hex_faces) %.3f/%.3f  (min SJ %.3f, %zu blocks, %d singular curves)\n",
              name.c_str(), long(m.H.rows()), t_faces.wall, t_faces.cpu, t_sj.wall, t_sj.cpu, t_bc.wall, t_bc.cpu,
              q.min, bc.blocks.size(), bc.singular_curves);
}

}  // namespace

// Optional argument: run only the case with that index (0-3).
int main(int argc, char** argv) {
  const int only = argc > 1 ? std::atoi(argv[1]) : -1;
  std::printf("threads: %d (wall-clock times; the machine is shared, see the load average)\n",
              tbb::info::default_concurrency());
  if (only < 0 || only == 0) run("box 37x37x37", test::structured_box(37, 37, 37));
  if (only < 0 || only == 1) run("box 80x80x80", test::structured_box(80, 80, 80));
  if (only < 0 || only == 2) run("o-grid 20/10 x 42", test::ogrid_cylinder(20, 10, 42));    // 1200 hexes per layer
  if (only < 0 || only == 3) run("o-grid 40/20 x 104", test::ogrid_cylinder(40, 20, 104));  // 4800 hexes per layer
  return 0;
}
