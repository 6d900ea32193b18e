#include "mesh/triangle_adjacency.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace hexsweep {
namespace {

Vec3 area_vector(const SurfaceMesh& s, int f) {
  const Vec3 a = s.V.row(s.F(f, 0)), b = s.V.row(s.F(f, 1)), c = s.V.row(s.F(f, 2));
  return (b - a).cross(c - a);
}

}  // namespace

std::vector<std::vector<int>> triangle_neighbours(const SurfaceMesh& surface) {
  const int nf = int(surface.F.rows());
  // (edge, k, triangle) sorted by edge: the triangles of one edge are adjacent
  // in the list; sorting (not a map) keeps it O(n log n) with one allocation.
  struct Side {
    std::pair<int, int> edge;
    int k, triangle;
  };
  std::vector<Side> sides;
  sides.reserve(size_t(3 * nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = surface.F(f, k), b = surface.F(f, (k + 1) % 3);
      sides.push_back({{std::min(a, b), std::max(a, b)}, k, f});
    }
  std::sort(sides.begin(), sides.end(), [](const Side& x, const Side& y) {
    return std::tie(x.edge, x.triangle, x.k) < std::tie(y.edge, y.triangle, y.k);
  });
  // Neighbours in edge order: collect (triangle, k, other) and sort per triangle.
  std::vector<std::vector<std::pair<int, int>>> by_edge(static_cast<size_t>(nf));
  for (size_t i = 0; i < sides.size();) {
    size_t j = i;
    while (j < sides.size() && sides[j].edge == sides[i].edge) ++j;
    for (size_t p = i; p < j; ++p)
      for (size_t q = i; q < j; ++q)
        if (p != q) by_edge[size_t(sides[p].triangle)].push_back({sides[p].k, sides[q].triangle});
    i = j;
  }
  std::vector<std::vector<int>> out(static_cast<size_t>(nf));
  for (int f = 0; f < nf; ++f) {
    auto& e = by_edge[size_t(f)];
    std::stable_sort(e.begin(), e.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    out[size_t(f)].reserve(e.size());
    for (const auto& [k, g] : e) out[size_t(f)].push_back(g);
  }
  return out;
}

std::vector<Vec3> unit_triangle_normals(const SurfaceMesh& surface) {
  std::vector<Vec3> n(static_cast<size_t>(surface.F.rows()));
  for (int f = 0; f < int(surface.F.rows()); ++f) {
    const Vec3 v = area_vector(surface, f);
    const double len = v.norm();
    n[size_t(f)] = len > 0 ? Vec3(v / len) : Vec3::Zero();
  }
  return n;
}

double triangle_area(const SurfaceMesh& surface, int triangle) {
  return 0.5 * area_vector(surface, triangle).norm();
}

double triangles_area(const SurfaceMesh& surface, const std::vector<int>& triangles) {
  double a = 0;
  for (int f : triangles) a += triangle_area(surface, f);
  return a;
}

double surface_area(const SurfaceMesh& surface) {
  double a = 0;
  for (int f = 0; f < int(surface.F.rows()); ++f) a += triangle_area(surface, f);
  return a;
}

}  // namespace hexsweep
