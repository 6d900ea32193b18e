// Times the stages after the hex mesh on any hex mesh file (e.g. the hex.vtu of
// a large `hexsweep run`): read, scaled Jacobians, base complex, fit +
// certification, and the writers of `hexsweep run`'s export stage one by one.
// Prints wall and CPU seconds per step, so the non-linear parts of a size
// series show up (bench/bench_scaling.sh gives the whole-run table).
//
//   bench_mesh_stages HEX.(vtu|mesh|vtk) [threads] [outdir]
#include <sys/resource.h>
#include <tbb/global_control.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "iga_export/multipatch_io.h"
#include "io/volume_mesh_io.h"
#include "pipeline/base_complex_polydata.h"
#include "quality/compute_base_complex.h"
#include "quality/scaled_jacobian.h"
#include "spline/fit_multipatch.h"

using namespace hexsweep;

namespace {

double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void timed(const char* what, const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  f();
  std::printf("%-22s wall %7.3f s  cpu %7.3f s\n", what,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              cpu_seconds() - c0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_mesh_stages HEX.(vtu|mesh|vtk) [threads] [outdir]\n");
    return 1;
  }
  std::unique_ptr<tbb::global_control> limit;
  if (argc > 2 && std::atoi(argv[2]) > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  size_t(std::atoi(argv[2])));
  const std::string out = argc > 3 ? argv[3] : std::filesystem::temp_directory_path().string();
  std::filesystem::create_directories(out);
  HexMesh mesh;
  timed("read", [&] { mesh = read_hex_mesh(argv[1]); });
  std::printf("%lld hexes, %lld vertices\n", (long long)mesh.H.rows(), (long long)mesh.V.rows());
  Eigen::VectorXd sj;
  timed("scaled_jacobians", [&] { sj = scaled_jacobians(mesh); });
  BaseComplex bc;
  timed("compute_base_complex", [&] { bc = compute_base_complex(mesh); });
  Multipatch mp;
  FitReport rep;
  timed("fit + certify", [&] { mp = fit_multipatch(mesh, bc, FitConfig{}, nullptr, &rep); });
  std::printf("  fit %.3f s (solve %.3f s, %d CG iterations, %d unknowns), certify %.3f s, measure %.3f s\n",
              rep.seconds_fit, rep.seconds_solve, rep.solver_iterations, rep.unknowns, rep.seconds_certify,
              rep.seconds_measure);
  const Eigen::MatrixXd block = bc.hex_block.cast<double>();
  const std::vector<VtkArray> cells = {{"scaled_jacobian", sj, false}, {"block", block, true}};
  timed("hex.vtu", [&] { write_hex_mesh(out + "/hex.vtu", mesh, {}, cells); });
  timed("hex.vtu (ascii)",
        [&] { write_hex_mesh(out + "/hex_ascii.vtu", mesh, {}, cells, VtkEncoding::ascii); });
  timed("hex.mesh", [&] { write_hex_mesh(out + "/hex.mesh", mesh, {}, cells); });
  timed("base_complex.vtp", [&] { write_vtp(out + "/base_complex.vtp", base_complex_polydata(mesh, bc)); });
  for (const char* f : {"patches.xml", "patches.mfem", "patches_geopdes.txt", "patches.vtu", "patches.h5"})
    timed(f, [&] { write_multipatch(out + "/" + f, mp); });
  timed("read hex.vtu back", [&] { read_hex_mesh(out + "/hex.vtu"); });
  return 0;
}
