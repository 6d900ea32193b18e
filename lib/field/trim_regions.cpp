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
  double rim_radius = 0;  // a
  Vec3 centre = Vec3::Zero(), normal = Vec3::UnitZ();
};

// f(triangle, a, b, c) once for every boundary triangle at the vertices
// `verts` whose three corners are flagged in `in`.
template <class F>
void for_each_triangle_within(const TetMesh& tet, const std::vector<int>& verts, const std::vector<char>& in,
                              const std::vector<std::vector<int>>& tris_of, F&& f) {
  std::vector<char> counted(size_t(tet.boundary_faces.rows()), 0);
  for (int v : verts)
    for (int face : tris_of[size_t(v)]) {
      if (counted[size_t(face)]) continue;
      counted[size_t(face)] = 1;
      const Eigen::RowVector3i t = tet.boundary_faces.row(face);
      if (!in[size_t(t(0))] || !in[size_t(t(1))] || !in[size_t(t(2))]) continue;
      f(t, Vec3(tet.V.row(t(0))), Vec3(tet.V.row(t(1))), Vec3(tet.V.row(t(2))));
    }
}

// Area, rim plane and bulge of the vertex set `in` (flags over tet vertices),
// using the boundary triangles and the boundary-edge neighbours `nbr`.
Patch measure(const TetMesh& tet, const std::vector<int>& verts, const std::vector<char>& in,
              const std::vector<std::vector<int>>& tris_of, const std::vector<std::vector<int>>& nbr,
              const Vec3* fixed_normal) {
  Patch p;
  Vec3 area_centre = Vec3::Zero();
  for_each_triangle_within(tet, verts, in, tris_of,
                           [&](const Eigen::RowVector3i&, const Vec3& a, const Vec3& b, const Vec3& c) {
                             const double A = 0.5 * (b - a).cross(c - a).norm();
                             p.area += A;
                             area_centre += A * (a + b + c) / 3.0;
                           });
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
  p.rim_radius = std::sqrt(a2);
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
    // Outer caps beyond a plane parallel to the rim's, at height h.
    std::vector<double> h(size_t(nv), 0.0);
    int top = K.front();
    for (int v : K) {
      h[size_t(v)] = whole.normal.dot(tet.V.row(v).transpose() - whole.centre);
      if (h[size_t(v)] > h[size_t(top)]) top = v;
    }
    std::vector<char> cap_in(size_t(nv), 0), taken(size_t(nv), 0);
    // The vertices at or above height t joined to `tip`, not in an earlier cap.
    auto cap = [&](int tip, double t) {
      for (int v : K) cap_in[size_t(v)] = 0;
      std::vector<int> out{tip}, stack{tip};
      cap_in[size_t(tip)] = 1;
      while (!stack.empty()) {
        const int v = stack.back();
        stack.pop_back();
        for (int w : nbr[size_t(v)])
          if (in[size_t(w)] && !taken[size_t(w)] && !cap_in[size_t(w)] && h[size_t(w)] >= t) {
            cap_in[size_t(w)] = 1;
            out.push_back(w);
            stack.push_back(w);
          }
      }
      return out;
    };
    // The deepest cap at `tip` whose bulge is at most `target`: the bulge
    // grows as the plane goes down, so bisect on the plane's height.
    auto shallow_cap = [&](int tip, double& bulge, double& rim_radius) {
      double lo = 0, hi = h[size_t(tip)];  // cap(hi) is a point or a tiny patch, cap(lo) the whole
      std::vector<int> best;
      for (int it = 0; it < 40; ++it) {
        const double t = 0.5 * (lo + hi);
        std::vector<int> c = cap(tip, t);
        const Patch m = measure(tet, c, cap_in, tris_of, nbr, &whole.normal);
        if (m.bulge <= target) {
          hi = t;
          best = std::move(c);
          bulge = m.bulge;
          rim_radius = m.rim_radius;
        } else {
          lo = t;
        }
      }
      if (best.size() < 3) {
        // Not even a small cap is shallow (a needle tip): keep the tip and
        // its ring so the region still has an area.
        best = {tip};
        for (int w : nbr[size_t(tip)])
          if (in[size_t(w)] && !taken[size_t(w)]) best.push_back(w);
        for (int v : K) cap_in[size_t(v)] = 0;
        for (int v : best) cap_in[size_t(v)] = 1;
        const Patch m = measure(tet, best, cap_in, tris_of, nbr, &whole.normal);
        bulge = m.bulge;
        rim_radius = m.rim_radius;
      }
      return best;
    };
    // What the caps leave out must be wall, not another end. Surface there
    // facing outwards along the rim's normal (within 30 degrees; the band a
    // hemisphere trimmed to bulge 1.1 leaves out starts at 35) over more than
    // half the first cap's area, reaching out to within 1.5 rim radii of the
    // first cap's tip, is another lobe and gets its own cap at its outermost
    // vertex: both condyles of a femur under one halfspace (one cap alone
    // left 7.5 % of the volume out of the sweep), the prongs of a forked end.
    // (Outward-facing surface farther in, e.g. the underside of a body
    // between its legs, is not an end of the region.)
    std::vector<int> caps;
    double bulge_after = 0, first_cap_area = 0, reach = 0;
    int lobes = 0;
    for (int lobe = 0; lobe < 8; ++lobe) {
      ++lobes;
      double bulge = 0, rim_radius = 0;
      const std::vector<int> c = shallow_cap(top, bulge, rim_radius);
      if (lobe == 0) reach = h[size_t(top)] - 1.5 * rim_radius;
      for (int v : c) taken[size_t(v)] = 1;
      caps.insert(caps.end(), c.begin(), c.end());
      bulge_after = std::max(bulge_after, bulge);
      double cap_area = 0, outward_left_out = 0;
      int next = -1;
      for_each_triangle_within(
          tet, K, in, tris_of,
          [&](const Eigen::RowVector3i& t, const Vec3& a, const Vec3& b, const Vec3& cc) {
            const Vec3 n = (b - a).cross(cc - a);
            const double area = 0.5 * n.norm();
            if (taken[size_t(t(0))] && taken[size_t(t(1))] && taken[size_t(t(2))]) {
              cap_area += area;
            } else if (area > 0 && n.normalized().dot(whole.normal) > std::cos(kPi / 6) &&
                       std::max({h[size_t(t(0))], h[size_t(t(1))], h[size_t(t(2))]}) >= reach) {
              outward_left_out += area;
              for (int k = 0; k < 3; ++k)
                if (!taken[size_t(t(k))] && (next < 0 || h[size_t(t(k))] > h[size_t(next)])) next = t(k);
            }
          });
      if (lobe == 0) first_cap_area = cap_area;
      if (next < 0 || !(outward_left_out > 0.5 * first_cap_area)) break;
      top = next;
    }
    if (trims)
      trims->push_back({whole.centre, whole.bulge, bulge_after, int(K.size()), int(caps.size()), lobes});
    kept.insert(kept.end(), caps.begin(), caps.end());
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

}  // namespace hexsweep
