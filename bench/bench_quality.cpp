// Times the quality stage on structured and O-grid hex meshes of about 50k and
// 500k hexes: hex_faces (connectivity), scaled_jacobians, compute_base_complex.
// Prints one line per mesh and stage (wall-clock seconds, best of 3).
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "quality/compute_base_complex.h"
#include "quality/hex_faces.h"
#include "quality/scaled_jacobian.h"

using namespace hexsweep;

namespace {

HexMesh extrude(const Eigen::MatrixX2d& P, const Eigen::MatrixX4i& Q, int nz) {
  const int np = int(P.rows());
  HexMesh m;
  m.V.resize(np * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int v = 0; v < np; ++v) m.V.row(k * np + v) << P(v, 0), P(v, 1), double(k) / nz;
  m.H.resize(Q.rows() * nz, 8);
  for (int k = 0; k < nz; ++k)
    for (int q = 0; q < Q.rows(); ++q)
      for (int c = 0; c < 4; ++c) {
        m.H(k * Q.rows() + q, c) = k * np + Q(q, c);
        m.H(k * Q.rows() + q, c + 4) = (k + 1) * np + Q(q, c);
      }
  return m;
}

HexMesh box(int n, int nz) {
  Eigen::MatrixX2d P((n + 1) * (n + 1), 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) P.row(i + (n + 1) * j) << double(i) / n, double(j) / n;
  Eigen::MatrixX4i Q(n * n, 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j;
      Q.row(i + n * j) << v, v + 1, v + n + 2, v + n + 1;
    }
  return extrude(P, Q, nz);
}

// O-grid disk (inner n x n square, ring of depth `ring`) extruded: 5 blocks.
HexMesh ogrid(int n, int ring, int nz) {
  const int inner = (n + 1) * (n + 1), L = 4 * n;
  Eigen::MatrixX2d P(inner + ring * L, 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) P.row(i + (n + 1) * j) << -0.5 + double(i) / n, -0.5 + double(j) / n;
  std::vector<int> per;
  for (int i = 0; i < n; ++i) per.push_back(i);
  for (int j = 0; j < n; ++j) per.push_back(n + (n + 1) * j);
  for (int i = n; i > 0; --i) per.push_back(i + (n + 1) * n);
  for (int j = n; j > 0; --j) per.push_back((n + 1) * j);
  auto id = [&](int r, int k) { return r == 0 ? per[size_t(k % L)] : inner + (r - 1) * L + k % L; };
  for (int r = 1; r <= ring; ++r)
    for (int k = 0; k < L; ++k) {
      const Eigen::RowVector2d p = P.row(per[size_t(k)]);
      const double t = double(r) / ring;
      P.row(inner + (r - 1) * L + k) = (1 - t) * p + t * p.normalized();
    }
  Eigen::MatrixX4i Q(n * n + ring * L, 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j;
      Q.row(i + n * j) << v, v + 1, v + n + 2, v + n + 1;
    }
  for (int r = 0; r < ring; ++r)
    for (int k = 0; k < L; ++k) Q.row(n * n + r * L + k) << id(r, k), id(r + 1, k), id(r + 1, k + 1), id(r, k + 1);
  return extrude(P, Q, nz);
}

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
  if (only < 0 || only == 0) run("box 37x37x37", box(37, 37));
  if (only < 0 || only == 1) run("box 80x80x80", box(80, 80));
  if (only < 0 || only == 2) run("o-grid 20/10 x 42", ogrid(20, 10, 42));    // 1200 hexes per layer
  if (only < 0 || only == 3) run("o-grid 40/20 x 104", ogrid(40, 20, 104));  // 4800 hexes per layer
  return 0;
}
