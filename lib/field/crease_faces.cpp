#include "field/crease_faces.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace hexsweep {
namespace {

// Closest point to p on triangle abc (Ericson, "Real-Time Collision
// Detection", 5.1.5: Voronoi regions of the vertices, edges and face).
Vec3 closest_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + (d1 / (d1 - d3)) * ab;
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + (d2 / (d2 - d6)) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const double den = va + vb + vc;
  if (!(den > 0)) return a;  // degenerate triangle
  return a + (vb / den) * ab + (vc / den) * ac;
}

// Triangles across each edge and unit normals, built once per query.
struct Adjacency {
  std::vector<std::vector<int>> across;  // per triangle: the triangles across its edges
  std::vector<Vec3> normal;              // zero for degenerate triangles
};

Adjacency adjacency(const SurfaceMesh& s) { return {triangle_neighbours(s), unit_triangle_normals(s)}; }

std::vector<int> flood(const Adjacency& a, int triangle, double feature_angle_deg) {
  const double cos_limit = std::cos(feature_angle_deg * M_PI / 180.0);
  std::vector<char> in(a.across.size(), 0);
  std::vector<int> face{triangle}, stack{triangle};
  in[size_t(triangle)] = 1;
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    if (a.normal[size_t(f)].isZero()) continue;
    for (int g : a.across[size_t(f)]) {
      if (g < 0 || in[size_t(g)] || a.normal[size_t(g)].isZero()) continue;
      if (a.normal[size_t(f)].dot(a.normal[size_t(g)]) < cos_limit) continue;  // a crease
      in[size_t(g)] = 1;
      face.push_back(g);
      stack.push_back(g);
    }
  }
  std::sort(face.begin(), face.end());
  return face;
}

}  // namespace

std::vector<int> crease_face(const SurfaceMesh& s, int triangle, double feature_angle_deg) {
  if (triangle < 0 || triangle >= int(s.F.rows())) return {};
  return flood(adjacency(s), triangle, feature_angle_deg);
}

double distance_to_triangle(const SurfaceMesh& s, int f, const Vec3& p) {
  return (closest_on_triangle(p, s.V.row(s.F(f, 0)), s.V.row(s.F(f, 1)), s.V.row(s.F(f, 2))) - p).norm();
}

int nearest_triangle(const SurfaceMesh& s, const Vec3& p) {
  int best = -1;
  double bd = std::numeric_limits<double>::infinity();
  for (int f = 0; f < int(s.F.rows()); ++f) {
    const Vec3 q = closest_on_triangle(p, s.V.row(s.F(f, 0)), s.V.row(s.F(f, 1)), s.V.row(s.F(f, 2)));
    const double d = (q - p).squaredNorm();
    if (d < bd) bd = d, best = f;
  }
  return best;
}

std::vector<std::vector<int>> crease_faces_at(const SurfaceMesh& s, int vertex, double feature_angle_deg) {
  std::vector<std::vector<int>> faces;
  std::vector<char> seen(size_t(s.F.rows()), 0);
  const Adjacency a = adjacency(s);
  for (int f = 0; f < int(s.F.rows()); ++f) {
    if (seen[size_t(f)] || (s.F(f, 0) != vertex && s.F(f, 1) != vertex && s.F(f, 2) != vertex)) continue;
    faces.push_back(flood(a, f, feature_angle_deg));
    for (int g : faces.back()) seen[size_t(g)] = 1;
  }
  return faces;
}

}  // namespace hexsweep
