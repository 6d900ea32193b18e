#pragma once
// Test helpers for the report module.
//
// Geometry is real: structured hex meshes built here (a box grid with 2x2x2
// blocks, and a five-patch tube swept along the centreline of
// shapes::u_tube's default U, 3 x 5 blocks). The RunReport numbers of
// `sample_report` are FABRICATED TEST DATA (plausible values, nothing
// measured) except the counts taken from the geometry.
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mesh/meshes.h"
#include "report/report_pictures.h"
#include "report/run_report.h"

namespace hexsweep::test {

// Box [0,1]^3 as an n x n x n hex grid; block id = octant (n even).
inline HexMesh box_grid(int n, Eigen::VectorXi* hex_block) {
  HexMesh m;
  auto vid = [n](int i, int j, int k) { return i + (n + 1) * (j + (n + 1) * k); };
  m.V.resize((n + 1) * (n + 1) * (n + 1), 3);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.V.row(vid(i, j, k)) = Vec3(i, j, k) / n;
  m.H.resize(n * n * n, 8);
  hex_block->resize(n * n * n);
  int h = 0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++h) {
        m.H.row(h) << vid(i, j, k), vid(i + 1, j, k), vid(i + 1, j + 1, k), vid(i, j + 1, k), vid(i, j, k + 1),
            vid(i + 1, j, k + 1), vid(i + 1, j + 1, k + 1), vid(i, j + 1, k + 1);
        (*hex_block)(h) = (i >= n / 2) + 2 * (j >= n / 2) + 4 * (k >= n / 2);
      }
  return m;
}

// Five-patch disk layout (inner square + 4 ring patches), n cells per square
// side, m radially; 2D points, CCW quads and patch id per quad.
struct DiskLayout {
  std::vector<Vec2> points;
  std::vector<std::array<int, 4>> quads;
  std::vector<int> patch;
};

inline DiskLayout five_patch_disk(double r, int n, int m) {
  DiskLayout d;
  std::map<std::pair<long, long>, int> index;  // merge points shared by patches
  auto point = [&](const Vec2& p) {
    const auto key = std::make_pair(std::lround(p.x() * 1e9), std::lround(p.y() * 1e9));
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    d.points.push_back(p);
    return index[key] = int(d.points.size()) - 1;
  };
  const double s = 0.42 * r;
  std::vector<std::vector<int>> grid(size_t(n + 1), std::vector<int>(size_t(n + 1)));
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) grid[size_t(i)][size_t(j)] = point(Vec2(-s + 2 * s * i / n, -s + 2 * s * j / n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      d.quads.push_back({grid[size_t(i)][size_t(j)], grid[size_t(i + 1)][size_t(j)], grid[size_t(i + 1)][size_t(j + 1)],
                         grid[size_t(i)][size_t(j + 1)]});
      d.patch.push_back(0);
    }
  const double pi = 3.14159265358979323846;
  for (int side = 0; side < 4; ++side) {
    // Square side from corner c0 to c1 (CCW), arc from angle a0 to a1.
    const double a0 = -pi / 4 + side * pi / 2, a1 = a0 + pi / 2;
    const Vec2 c0 = std::sqrt(2.0) * s * Vec2(std::cos(a0), std::sin(a0));
    const Vec2 c1 = std::sqrt(2.0) * s * Vec2(std::cos(a1), std::sin(a1));
    std::vector<std::vector<int>> g(size_t(n + 1), std::vector<int>(size_t(m + 1)));
    for (int i = 0; i <= n; ++i)
      for (int k = 0; k <= m; ++k) {
        const double t = double(i) / n, rho = double(k) / m;
        const double a = a0 + t * (a1 - a0);
        const Vec2 inner = c0 + t * (c1 - c0), outer = r * Vec2(std::cos(a), std::sin(a));
        g[size_t(i)][size_t(k)] = point((1 - rho) * inner + rho * outer);
      }
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < m; ++k) {  // (along side, outward) is CCW
        d.quads.push_back({g[size_t(i)][size_t(k)], g[size_t(i)][size_t(k + 1)], g[size_t(i + 1)][size_t(k + 1)],
                           g[size_t(i + 1)][size_t(k)]});
        d.patch.push_back(1 + side);
      }
  }
  return d;
}

// shapes::u_tube's default centreline (R = 2, leg = 3: up at x = -R, half
// circle over the top, down at x = +R) by arc length, as three pieces.
inline Vec3 u_curve(double t, int* piece) {
  const double R = 2, leg = 3, pi = 3.14159265358979323846;
  const double arc = pi * R, total = 2 * leg + arc;
  const double s = t * total;
  if (s < leg) {
    *piece = 0;
    return Vec3(-R, s, 0);
  }
  if (s < leg + arc) {
    *piece = 1;
    const double phi = pi - (s - leg) / R;
    return Vec3(R * std::cos(phi), leg + R * std::sin(phi), 0);
  }
  *piece = 2;
  return Vec3(R, leg - (s - leg - arc), 0);
}

// The tube of radius r = 0.8 around u_curve, twisted by a quarter turn, as a
// hex mesh; block label = 5 * piece + layout patch: 15 cuboid blocks (a valid
// block partition, finer than the minimal base complex, which has the 5
// layout patches as blocks: compute_base_complex finds 5 blocks, 288 singular
// edges in 6 curves for (6, 4, 60)).
inline HexMesh swept_u_tube(int n, int m, int layers, Eigen::VectorXi* hex_block) {
  const DiskLayout disk = five_patch_disk(0.8, n, m);
  const int np = int(disk.points.size());
  HexMesh mesh;
  mesh.V.resize((layers + 1) * np, 3);
  std::vector<int> layer_piece(static_cast<size_t>(layers));
  const double pi = 3.14159265358979323846;
  for (int l = 0; l <= layers; ++l) {
    const double t = double(l) / layers;
    int piece = 0;
    const Vec3 c = u_curve(t, &piece);
    int p0 = 0, p1 = 0;
    const double dt = 1e-6;
    const Vec3 T = (u_curve(std::min(1.0, t + dt), &p0) - u_curve(std::max(0.0, t - dt), &p1)).normalized();
    const Vec3 B(0, 0, 1), N = B.cross(T);  // N x B = T: right-handed (T, N, B)
    const double twist = 0.5 * pi * t;
    for (int p = 0; p < np; ++p) {
      const Vec2 q = disk.points[size_t(p)];
      const double x = std::cos(twist) * q.x() - std::sin(twist) * q.y();
      const double y = std::sin(twist) * q.x() + std::cos(twist) * q.y();
      mesh.V.row(l * np + p) = c + x * N + y * B;
    }
    if (l < layers) u_curve((l + 0.5) / layers, &layer_piece[size_t(l)]);
  }
  const int nq = int(disk.quads.size());
  mesh.H.resize(layers * nq, 8);
  hex_block->resize(layers * nq);
  for (int l = 0; l < layers; ++l)
    for (int q = 0; q < nq; ++q) {
      const auto& Q = disk.quads[size_t(q)];
      const int h = l * nq + q;
      for (int k = 0; k < 4; ++k) {
        mesh.H(h, k) = l * np + Q[size_t(k)];
        mesh.H(h, 4 + k) = (l + 1) * np + Q[size_t(k)];
      }
      (*hex_block)(h) = 5 * layer_piece[size_t(l)] + disk.patch[size_t(q)];
    }
  return mesh;
}

// Singular edges of a hex mesh by the DESIGN.md definition (interior valence
// != 4, boundary valence != 2), computed independently of the report module.
inline std::vector<std::array<int, 2>> singular_edges_of(const HexMesh& mesh) {
  std::map<std::array<int, 2>, int> valence, boundary;
  std::map<std::array<int, 4>, int> face_count;
  for (Eigen::Index h = 0; h < mesh.H.rows(); ++h) {
    for (const auto& e : hex_topology::edges) {
      int a = mesh.H(h, e[0]), b = mesh.H(h, e[1]);
      ++valence[{std::min(a, b), std::max(a, b)}];
    }
    for (const auto& f : hex_topology::faces) {
      std::array<int, 4> key{mesh.H(h, f[0]), mesh.H(h, f[1]), mesh.H(h, f[2]), mesh.H(h, f[3])};
      std::sort(key.begin(), key.end());
      ++face_count[key];
    }
  }
  for (Eigen::Index h = 0; h < mesh.H.rows(); ++h)
    for (const auto& f : hex_topology::faces) {
      std::array<int, 4> key{mesh.H(h, f[0]), mesh.H(h, f[1]), mesh.H(h, f[2]), mesh.H(h, f[3])};
      std::sort(key.begin(), key.end());
      if (face_count[key] != 1) continue;
      for (int k = 0; k < 4; ++k) {
        int a = mesh.H(h, f[k]), b = mesh.H(h, f[(k + 1) % 4]);
        boundary[{std::min(a, b), std::max(a, b)}] = 1;
      }
    }
  std::vector<std::array<int, 2>> out;
  for (const auto& [e, v] : valence)
    if (boundary.count(e) ? v != 2 : v != 4) out.push_back(e);
  return out;
}

// A realistic-looking report for the swept U-tube: FABRICATED TEST DATA.
inline RunReport sample_report(const HexMesh& mesh, int blocks, int singular_edges) {
  RunReport r;
  r.tool_version = "0.1.0-test";
  r.command_line = {"hexsweep", "run", "--resolution", "8,4,60", "--degree", "3", "-o", "out dir/<test>"};
  r.resolution = std::array<int, 3>{8, 4, 60};
  r.degree = 3;
  r.input = InputReport{"models/u_tube & <friends>.off", 2178, 4352, 0, bounding_box_diagonal(mesh.V), std::nullopt};
  r.tet = TetReport{10423, 51877, "TetGen", {}};
  r.slices = SlicesReport{60, {{0.4123, {{-1.2, 4.6, 0.0}}, "split", true}}};
  HexReport h;
  h.elements = mesh.H.rows();
  h.scaled_jacobian.min = 0.5432;
  h.scaled_jacobian.mean = 0.9137;
  h.scaled_jacobian.histogram.edges = {-1, 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1};
  const long long e = h.elements;  // bins 0.5..1 hold 4 %, 9 %, 17 %, 28 %, the rest
  h.scaled_jacobian.histogram.counts = {0, 0, 0, 0, 0, 0, e * 4 / 100, e * 9 / 100, e * 17 / 100, e * 28 / 100,
                                        e - e * 4 / 100 - e * 9 / 100 - e * 17 / 100 - e * 28 / 100};
  h.inverted = 0;
  h.folded_inside = 2;
  h.folded_inside_ids = {41, 977};
  h.untangle = HexReport::Untangle{3, 0, 17, 2411, {612, 2411}, 0.84};
  h.optimizer_rounds = 2;
  r.hex = h;
  r.base_complex = BaseComplexReport{blocks, singular_edges, 6, 8, {}};
  PatchesReport p;
  p.count = blocks;
  p.degree = 3;
  for (int i = 0; i < blocks; ++i) {
    PatchEntry e;
    e.id = i;
    e.status = i == 7 ? "undecided" : "certified";
    e.min_det_bound = i == 7 ? -0.0021 : 0.011 + 0.003 * i;
    e.scaled_min = 0.48 + 0.02 * (i % 9);
    e.scaled_mean = 0.90 + 0.005 * (i % 5);
    if (i % 5 != 0) {  // patch 5k is an inner (square) patch: no outer face
      e.deviation_max_rel = 0.0012 + 0.0001 * i;
      e.deviation_rms_rel = 0.0003 + 0.00002 * i;
    }
    e.remedy = i == 7 ? "knot insertion x2" : "none";
    p.per_patch.push_back(e);
  }
  p.jacobian = PatchJacobianReport{false, -0.0021, 0.48, 0.9116};
  p.interface_gap_max = 3.2e-15;
  p.surface_deviation = SurfaceDeviationReport{0.0026, 0.00061};
  r.patches = p;
  r.timings_s = {{"validate", 0.012}, {"tetrahedralize", 0.41}, {"field", 0.93}, {"slices", 0.22},
                 {"layouts", 0.61},   {"hexes", 0.08},          {"optimize", 1.7}, {"base complex", 0.05},
                 {"fit", 0.95},       {"certify", 2.3},         {"export", 0.19},  {"report", 0.03}};
  r.total_s = 7.52;
  r.peak_memory_mb = 187.4;
  r.warnings = {"patch 7: det J not proved positive after 6 subdivision levels <undecided>"};
  r.output_files = {"hex.vtu", "hex.mesh", "base_complex.vtp", "patches.xml", "patches.mfem", "patches_geopdes.txt",
                    "patches.vtu", "patches.h5", "report.json", "report.html"};
  return r;
}

inline std::string run_capture(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe.get())) > 0) out.append(buf, n);
  return out;
}

// A fresh temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path p = fs::temp_directory_path() / ("hexsweep_report_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

}  // namespace hexsweep::test
