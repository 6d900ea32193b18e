#include "field/trim_regions.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

#include "mesh/union_find.h"

namespace hexsweep {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Patch {
  double area = 0;    // of the triangles with all three corners in the patch
  double bulge = 0;   // area / (pi a^2); +inf without a rim
  Vec3 centre = Vec3::Zero(), normal = Vec3::UnitZ();
};

// Area, rim plane and bulge of the vertex set `in` (flags over tet vertices),
// using the boundary triangles and the boundary-edge neighbours `nbr`.
Patch measure(const TetMesh& tet, const std::vector<int>& verts, const std::vector<char>& in,
              const std::vector<std::vector<int>>& tris_of, const std::vector<std::vector<int>>& nbr,
              const Vec3* fixed_normal) {
  Patch p;
  Vec3 area_centre = Vec3::Zero();
  std::vector<char> counted(tet.boundary_faces.rows(), 0);
  for (int v : verts)
    for (int f : tris_of[size_t(v)]) {
      if (counted[size_t(f)]) continue;
      counted[size_t(f)] = 1;
      const Eigen::RowVector3i t = tet.boundary_faces.row(f);
      if (!in[size_t(t(0))] || !in[size_t(t(1))] || !in[size_t(t(2))]) continue;
      const Vec3 a = tet.V.row(t(0)), b = tet.V.row(t(1)), c = tet.V.row(t(2));
      const double A = 0.5 * (b - a).cross(c - a).norm();
      p.area += A;
      area_centre += A * (a + b + c) / 3.0;
    }
  std::vector<Vec3> rim;
  for (int v : verts) {
    bool on_rim = false;
    for (int w : nbr[size_t(v)]) on_rim = on_rim || !in[size_t(w)];
    if (on_rim) rim.push_back(tet.V.row(v).transpose());
  }
  if (rim.size() < 3 || !(p.area > 0)) {
    p.bulge = std::numeric_limits<double>::infinity();
    return p;
  }
  for (const Vec3& x : rim) p.centre += x / double(rim.size());
  area_centre /= p.area;
  if (fixed_normal) {
    p.normal = *fixed_normal;
  } else {
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const Vec3& x : rim) C += (x - p.centre) * (x - p.centre).transpose();
    p.normal = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(0);
    if (p.normal.dot(area_centre - p.centre) < 0) p.normal = -p.normal;
  }
  double a2 = 0;
  for (const Vec3& x : rim) {
    const Vec3 d = x - p.centre;
    a2 += (d - d.dot(p.normal) * p.normal).squaredNorm() / double(rim.size());
  }
  p.bulge = a2 > 0 ? p.area / (kPi * a2) : std::numeric_limits<double>::infinity();
  return p;
}

}  // namespace

std::vector<int> trim_bulging_regions(const TetMesh& tet, const std::vector<int>& region, double trigger,
                                      double target, std::vector<RegionTrim>* trims) {
  const int nv = int(tet.V.rows());
  std::vector<char> in(size_t(nv), 0), on_boundary(size_t(nv), 0);
  for (int v : region) in[size_t(v)] = 1;
  std::vector<std::vector<int>> tris_of(static_cast<size_t>(nv)), nbr(static_cast<size_t>(nv));
  for (int f = 0; f < tet.boundary_faces.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = tet.boundary_faces(f, k), b = tet.boundary_faces(f, (k + 1) % 3);
      on_boundary[size_t(a)] = 1;
      if (!in[size_t(a)] && !in[size_t(b)]) continue;
      tris_of[size_t(a)].push_back(f);
      nbr[size_t(a)].push_back(b);
      nbr[size_t(b)].push_back(a);
    }
  // Patches: region vertices joined by boundary edges.
  UnionFind uf(nv);
  for (int v : region)
    for (int w : nbr[size_t(v)])
      if (in[size_t(w)]) uf.unite(v, w);
  std::vector<std::vector<int>> patches;
  std::vector<int> patch_of(size_t(nv), -1);
  std::vector<int> kept;
  for (int v : region) {
    if (!on_boundary[size_t(v)]) {
      kept.push_back(v);
      continue;
    }
    int& id = patch_of[size_t(uf.find(v))];
    if (id < 0) {
      id = int(patches.size());
      patches.emplace_back();
    }
    patches[size_t(id)].push_back(v);
  }
  for (const std::vector<int>& K : patches) {
    const Patch whole = measure(tet, K, in, tris_of, nbr, nullptr);
    if (!(whole.bulge > trigger) || !std::isfinite(whole.bulge)) {
      kept.insert(kept.end(), K.begin(), K.end());
      continue;
    }
    // Outer caps beyond a plane parallel to the rim's, at height t.
    std::vector<double> h(K.size());
    size_t top = 0;
    for (size_t i = 0; i < K.size(); ++i) {
      h[i] = whole.normal.dot(tet.V.row(K[i]).transpose() - whole.centre);
      if (h[i] > h[top]) top = i;
    }
    std::vector<char> cap_in(size_t(nv), 0);
    auto cap = [&](double t) {
      for (int v : K) cap_in[size_t(v)] = 0;
      std::vector<char> above(size_t(nv), 0);
      for (size_t i = 0; i < K.size(); ++i) above[size_t(K[i])] = h[i] >= t;
      std::vector<int> out{K[top]}, stack{K[top]};
      cap_in[size_t(K[top])] = 1;
      while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        for (int w : nbr[size_t(v)])
          if (above[size_t(w)] && !cap_in[size_t(w)]) {
            cap_in[size_t(w)] = 1;
            out.push_back(w);
            stack.push_back(w);
          }
      }
      return out;
    };
    // The bulge of the cap grows as the plane goes down: bisect for the
    // lowest plane whose cap is still shallow enough.
    double lo = 0, hi = h[top];  // cap(hi) is shallow (a point or a tiny patch), cap(lo) is the whole
    std::vector<int> best;
    double best_bulge = 0;
    for (int it = 0; it < 40; ++it) {
      const double t = 0.5 * (lo + hi);
      std::vector<int> c = cap(t);
      const Patch m = measure(tet, c, cap_in, tris_of, nbr, &whole.normal);
      if (m.bulge <= target) {
        hi = t;
        best = std::move(c);
        best_bulge = m.bulge;
      } else {
        lo = t;
      }
    }
    if (best.size() < 3) {
      // Not even a small cap is shallow (a needle tip): keep the outermost
      // vertex and its ring so the region still has an area.
      best = {K[top]};
      for (int w : nbr[size_t(K[top])])
        if (in[size_t(w)]) best.push_back(w);
      for (int v : K) cap_in[size_t(v)] = 0;
      for (int v : best) cap_in[size_t(v)] = 1;
      best_bulge = measure(tet, best, cap_in, tris_of, nbr, &whole.normal).bulge;
    }
    if (trims)
      trims->push_back({whole.centre, whole.bulge, best_bulge, int(K.size()), int(best.size())});
    kept.insert(kept.end(), best.begin(), best.end());
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace hexsweep
