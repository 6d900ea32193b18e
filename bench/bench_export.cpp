// bench_export [OUTDIR] [THREADS]: fits the O-grid cylinder and the twisted
// U-tube (the spline stage's fixtures), writes patches.h5, then converts it to
// every IGA format the way `hexsweep export patches.h5 -o out.EXT` does, reads
// each file back and prints sizes, times, the largest round-trip difference
// and the largest interface gap. Files stay in OUTDIR (default /tmp) for
// loading into the consumers by hand.
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>

#include "../tests/spline/spline_fixtures.h"
#include "iga_export/multipatch_io.h"
#include "iga_export/patch_topology.h"
#include "quality/compute_base_complex.h"
#include "spline/fit_multipatch.h"

using namespace hexsweep;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

double max_difference(const Multipatch& a, const Multipatch& b) {
  double worst = 0;
  for (size_t p = 0; p < a.patches.size(); ++p) {
    worst = std::max(worst, (a.patches[p].control_points - b.patches[p].control_points).cwiseAbs().maxCoeff());
    for (int d = 0; d < 3; ++d)
      for (size_t i = 0; i < a.patches[p].basis[size_t(d)].knots.size(); ++i)
        worst = std::max(worst, std::abs(a.patches[p].basis[size_t(d)].knots[i] - b.patches[p].basis[size_t(d)].knots[i]));
  }
  return worst;
}

void run(const std::string& name, const testing::MeshWithBlocks& m, const std::string& dir) {
  const BaseComplex cx = compute_base_complex(m.mesh);
  FitConfig cfg;
  cfg.deviation_samples = 0;
  const Multipatch fit = fit_multipatch(m.mesh, cx, cfg, nullptr, nullptr);
  int certified = 0;
  for (const auto& q : fit.quality) certified += q.status == "certified";
  const std::string h5 = dir + "/" + name + "_patches.h5";
  auto t = std::chrono::steady_clock::now();
  write_multipatch(h5, fit);
  std::printf("%s: %zu patches (%d certified), %zu interfaces, %zu boundary faces; %s written in %.3f s (%ju bytes)\n",
              name.c_str(), fit.patches.size(), certified, fit.interfaces.size(), fit.boundary.size(), h5.c_str(),
              seconds_since(t), std::uintmax_t(std::filesystem::file_size(h5)));
  const Multipatch in = read_multipatch(h5);
  for (const char* ext : {".xml", ".mfem", ".txt", ".vtu", ".h5"}) {
    const std::string out = dir + "/" + name + "_out" + ext;
    t = std::chrono::steady_clock::now();
    write_multipatch(out, in);
    const double tw = seconds_since(t);
    std::printf("  %-5s %9ju bytes  write %.3f s", ext, std::uintmax_t(std::filesystem::file_size(out)), tw);
    if (std::string(ext) != ".vtu") {
      t = std::chrono::steady_clock::now();
      const Multipatch back = read_multipatch(out);
      const double tr = seconds_since(t);
      double gap = 0;
      for (const auto& f : back.interfaces) gap = std::max(gap, iga::interface_mismatch(back, f, 5));
      std::printf("  read %.3f s  max |diff| %.3g  interfaces %zu  boundary %zu  interface gap %.3g", tr,
                  max_difference(in, back), back.interfaces.size(), back.boundary.size(), gap);
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : "/tmp";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 2;
  tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
  run("cylinder", testing::ogrid_cylinder(1.0, 4.0, 8, 4, 24), dir);
  run("twisted_u_tube", testing::ogrid_u_tube(2.0, 0.8, 3.0, 0.5 * M_PI, 0.6, 12, 6, 116), dir);
  return 0;
}
