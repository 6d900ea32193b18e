#pragma once
// Hand-built multipatch volumes for the iga_export tests: an exact NURBS
// cylinder as a five-patch O-grid (centre square + four rational ring
// patches), optionally with patches re-parameterized so interfaces carry
// swapped and reversed directions. Topology is found from the corners.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "iga_export/patch_topology.h"
#include "spline/multipatch.h"

namespace hexsweep::test {

inline KnotVector knots(int degree, std::vector<double> t) {
  KnotVector kv;
  kv.degree = degree;
  kv.knots = std::move(t);
  return kv;
}

// Greville abscissae of a knot vector (where a linear function's control values sit).
inline std::vector<double> greville(const KnotVector& kv) {
  std::vector<double> g;
  for (int i = 0; i < kv.size(); ++i) {
    double s = 0;
    for (int k = 1; k <= kv.degree; ++k) s += kv.knots[size_t(i + k)];
    g.push_back(s / kv.degree);
  }
  return g;
}

// Reparameterize: new direction d uses old direction perm[d], reversed when flip[d].
inline SplineVolume transform_patch(const SplineVolume& v, std::array<int, 3> perm, std::array<bool, 3> flip) {
  SplineVolume out;
  for (int d = 0; d < 3; ++d) {
    KnotVector kv = v.basis[size_t(perm[size_t(d)])];
    if (flip[size_t(d)]) {
      const double a = kv.knots.front(), b = kv.knots.back();
      std::vector<double> r(kv.knots.rbegin(), kv.knots.rend());
      for (double& t : r) t = a + b - t;
      kv.knots = r;
    }
    out.basis[size_t(d)] = kv;
  }
  const int n = int(v.control_points.rows());
  out.control_points.resize(n, 3);
  if (v.rational()) out.weights.resize(n);
  for (int k = 0; k < out.count(2); ++k)
    for (int j = 0; j < out.count(1); ++j)
      for (int i = 0; i < out.count(0); ++i) {
        int nw[3] = {i, j, k}, old[3];
        for (int d = 0; d < 3; ++d) {
          const int c = flip[size_t(d)] ? out.count(d) - 1 - nw[d] : nw[d];
          old[perm[size_t(d)]] = c;
        }
        const int src = v.index(old[0], old[1], old[2]);
        out.control_points.row(out.index(i, j, k)) = v.control_points.row(src);
        if (v.rational()) out.weights[out.index(i, j, k)] = v.weights[src];
      }
  return out;
}

// Exact cylinder of radius 1 and height 2 as an O-grid: centre patch over the
// square [-a,a]^2 and four quarter-ring patches. Angular direction quadratic
// rational (one span), radial quadratic with an interior knot, axial quadratic
// with an interior knot shared by all patches.
inline Multipatch ogrid_cylinder(bool reorient) {
  const double a = 0.4, s2 = std::sqrt(0.5), height = 2.0;
  const KnotVector ang = knots(2, {0, 0, 0, 1, 1, 1});
  const KnotVector rad = knots(2, {0, 0, 0, 0.4, 1, 1, 1});
  const KnotVector ax = knots(2, {0, 0, 0, 0.3, 1, 1, 1});
  const std::vector<double> gr = greville(rad), gz = greville(ax);
  const double wa[3] = {1, s2, 1};
  Multipatch mp;
  // Centre: straight square, weights w_i w_j so its sides match the ring patches'.
  {
    SplineVolume c;
    c.basis = {ang, ang, ax};
    const int n = 3 * 3 * ax.size();
    c.control_points.resize(n, 3);
    c.weights.resize(n);
    for (int k = 0; k < ax.size(); ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          c.control_points.row(c.index(i, j, k)) << a * (i - 1), a * (j - 1), height * gz[size_t(k)];
          c.weights[c.index(i, j, k)] = wa[i] * wa[j];
        }
    mp.patches.push_back(c);
  }
  for (int q = 0; q < 4; ++q) {
    SplineVolume r;
    r.basis = {rad, ang, ax};  // (radial, angular, axial) is right-handed
    const int n = 3 * rad.size() * ax.size();
    r.control_points.resize(n, 3);
    r.weights.resize(n);
    // Quarter q covers angles (-45 + 90 q, 45 + 90 q) degrees.
    const double phi = q * M_PI / 2;
    const Eigen::Matrix2d rot = (Eigen::Matrix2d() << std::cos(phi), -std::sin(phi), std::sin(phi), std::cos(phi)).finished();
    const Eigen::Vector2d inner[3] = {{a, -a}, {a, 0}, {a, a}};
    const Eigen::Vector2d outer[3] = {{s2, -s2}, {1, 0}, {s2, s2}};
    for (int k = 0; k < ax.size(); ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < rad.size(); ++i) {
          // Arc middle control point sits at (1/cos45, 0) = (sqrt2, 0) with weight cos45.
          Eigen::Vector2d o = outer[j];
          if (j == 1) o = Eigen::Vector2d(1.0 / s2, 0);
          const Eigen::Vector2d xy = rot * (inner[j] + gr[size_t(i)] * (o - inner[j]));
          r.control_points.row(r.index(i, j, k)) << xy[0], xy[1], height * gz[size_t(k)];
          r.weights[r.index(i, j, k)] = wa[j];
        }
    mp.patches.push_back(r);
  }
  if (reorient) {
    // Even permutations / paired flips keep every patch right-handed.
    mp.patches[2] = transform_patch(mp.patches[2], {1, 2, 0}, {false, false, false});
    mp.patches[3] = transform_patch(mp.patches[3], {0, 1, 2}, {true, false, true});
    mp.patches[4] = transform_patch(mp.patches[4], {1, 0, 2}, {true, false, false});
  }
  const auto ids = iga::corner_ids_from_geometry(mp, 1e-9);
  EXPECT_TRUE(iga::topology_from_corner_ids(ids, mp.interfaces, mp.boundary));
  return mp;
}

// The same interface seen from patch b.
inline PatchInterface inverted(const PatchInterface& f) {
  PatchInterface g;
  g.patch_a = f.patch_b, g.side_a = f.side_b, g.patch_b = f.patch_a, g.side_b = f.side_a;
  for (int d = 0; d < 3; ++d) {
    g.direction_map[size_t(f.direction_map[size_t(d)])] = d;
    g.direction_same[size_t(f.direction_map[size_t(d)])] = f.direction_same[size_t(d)];
  }
  return g;
}

// Canonical text of an interface (lower (patch, side) first) for set comparison.
inline std::string canonical(PatchInterface f) {
  if (std::make_pair(f.patch_b, f.side_b) < std::make_pair(f.patch_a, f.side_a)) f = inverted(f);
  std::ostringstream s;
  s << f.patch_a << ":" << f.side_a << "-" << f.patch_b << ":" << f.side_b << " map";
  for (int d = 0; d < 3; ++d) s << f.direction_map[size_t(d)] << (f.direction_same[size_t(d)] ? "+" : "-");
  return s.str();
}

inline std::vector<std::string> canonical_set(const std::vector<PatchInterface>& v) {
  std::vector<std::string> out;
  for (const auto& f : v) out.push_back(canonical(f));
  std::sort(out.begin(), out.end());
  return out;
}

inline std::string temp_path(const std::string& name) {
  return (std::string(::testing::TempDir()) + "hexsweep_iga_" + name);
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs a shell command, returns its exit status and stdout.
inline int run_command(const std::string& cmd, std::string* out = nullptr) {
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return -1;
  std::string text;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) text.append(buf, n);
  const int rc = pclose(p);
  if (out) *out = text;
  return rc;
}

}  // namespace hexsweep::test
