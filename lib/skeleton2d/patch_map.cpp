#include "skeleton2d/patch_map.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>

#include "mesh/error.h"
#include "skeleton2d/cdt2.h"
#include "skeleton2d/polygon2d.h"

namespace hexsweep {
namespace {

using cdt2::CDT;
using cdt2::K;

// Midpoints of the unconstrained edges of the patch (an inside face on either
// side) whose two end vertices lie on the same side (side_mask bits in common),
// each edge once, in the order of the triangulation's face storage: an edge
// comes with the first of its two faces in finite-face order, as edge (f, i)
// for i = 0, 1, 2. That order follows from the sequence of insertions alone.
// CGAL's finite_edges iterator is not used: it reports an edge from whichever
// of its faces has the lower address, and the face blocks' addresses depend on
// the heap (one run in ten, and every run with ASLR off, split the edges of
// one patch in another order, numbered the new vertices differently and gave
// other last bits). Precondition: face info 1 inside, -1 outside (mark_inside);
// restored on return.
std::vector<Vec2> same_side_midpoints(CDT& cdt, const std::vector<Vec2>& X,
                                      const std::vector<int>& side_mask) {
  std::vector<Vec2> mids;
  // info +-2: the face has been passed (its edges are taken).
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    for (int i = 0; i < 3; ++i) {
      const auto g = f->neighbor(i);
      if (std::abs(g->info()) == 2 || cdt.is_infinite(g)) continue;  // taken with g, or a hull edge
      if (f->info() != 1 && g->info() != 1) continue;
      if (cdt.is_constrained(CDT::Edge(f, i))) continue;
      const int a = f->vertex(CDT::cw(i))->info(), b = f->vertex(CDT::ccw(i))->info();
      if (side_mask[size_t(a)] & side_mask[size_t(b)]) mids.push_back(0.5 * (X[size_t(a)] + X[size_t(b)]));
    }
    f->info() *= 2;
  }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) f->info() /= 2;
  return mids;
}

}  // namespace

Eigen::MatrixX2d map_patch_grid(const std::array<Eigen::MatrixX2d, 4>& sides, int W, int H, double spacing,
                                PatchMapStats* stats) {
  if (W < 1 || H < 1) throw InternalError("map_patch_grid: rectangle needs W, H >= 1");
  if (W < 2 || H < 2) {  // no interior grid points
    if (stats) *stats = PatchMapStats{};
    return Eigen::MatrixX2d(0, 2);
  }
  const int n_side[4] = {W, H, W, H};
  double len[4], perimeter = 0;
  for (int k = 0; k < 4; ++k) {
    const Eigen::VectorXd arc = polyline_arc(sides[size_t(k)], false);
    len[k] = arc(arc.size() - 1);
    perimeter += len[k];
  }
  if (!(perimeter > 0)) throw TopologyError("patch map: degenerate patch");
  if (spacing <= 0) spacing = perimeter / 80;
  // Boundary: each side resampled to n_side * sub segments (grid points are samples).
  std::vector<Vec2> X;   // uv of all vertices
  std::vector<Vec2> Y;   // rectangle image (boundary only meaningful)
  std::vector<int> side_of;  // side id, or -1 interior; corners get the side they start
  std::vector<int> side_mask;  // bit k set if the vertex lies on side k
  const Vec2 rc[4] = {Vec2(0, 0), Vec2(W, 0), Vec2(W, H), Vec2(0, H)};
  for (int k = 0; k < 4; ++k) {
    const int sub = std::clamp(int(std::ceil(len[k] / (n_side[k] * spacing))), 2, 64);
    const int m = n_side[k] * sub;
    const Eigen::MatrixX2d R = resample_polyline(sides[size_t(k)], false, m);
    for (int i = 0; i < m; ++i) {
      X.push_back(R.row(i).transpose());
      const double f = double(i) / m;
      Y.push_back((1 - f) * rc[k] + f * rc[(k + 1) % 4]);
      side_mask.push_back((1 << k) | (i == 0 ? (1 << ((k + 3) % 4)) : 0));
    }
  }
  const int nb = int(X.size());
  Eigen::MatrixX2d poly(nb, 2);
  for (int i = 0; i < nb; ++i) poly.row(i) = X[size_t(i)].transpose();

  CDT cdt;
  std::vector<CDT::Vertex_handle> vh;
  vh.reserve(size_t(nb));
  try {
    for (int i = 0; i < nb; ++i) {
      vh.push_back(cdt.insert(K::Point_2(X[size_t(i)].x(), X[size_t(i)].y())));
      vh.back()->info() = i;
    }
    if (int(cdt.number_of_vertices()) != nb) throw TopologyError("patch map: repeated boundary points");
    for (int i = 0; i < nb; ++i) cdt.insert_constraint(vh[size_t(i)], vh[size_t((i + 1) % nb)]);
  } catch (const TopologyError&) {
    throw;
  } catch (const std::exception&) {
    throw TopologyError("patch map: patch boundary intersects itself");
  }
  if (int(cdt.number_of_vertices()) != nb) throw TopologyError("patch map: patch boundary intersects itself");
  // Interior lattice, kept half a spacing away from the boundary.
  {
    SegmentGrid sg(poly);
    const Vec2 lo = poly.colwise().minCoeff().transpose(), hi = poly.colwise().maxCoeff().transpose();
    const double h = spacing;
    for (double y = lo.y() + 0.5 * h; y < hi.y(); y += h * 0.866)
      for (double x = lo.x() + ((int(std::floor((y - lo.y()) / (0.866 * h))) % 2) ? 0.5 * h : 0.0); x < hi.x(); x += h) {
        const Vec2 p(x, y);
        if (!point_in_polygon(poly, p) || sg.closest(p) < 0.5 * h) continue;
        const auto before = cdt.number_of_vertices();
        auto v = cdt.insert(K::Point_2(x, y));
        if (cdt.number_of_vertices() == before) continue;  // coincides with a vertex
        v->info() = int(X.size());
        X.push_back(p);
        side_mask.push_back(0);
      }
  }
  cdt2::mark_inside(cdt, 1);
  // Split edges joining two vertices of the same side (they would map onto a line).
  for (int guard = 0; guard < 200; ++guard) {
    const std::vector<Vec2> mids = same_side_midpoints(cdt, X, side_mask);
    if (mids.empty()) break;
    for (const Vec2& p : mids) {
      const auto before = cdt.number_of_vertices();
      auto v = cdt.insert(K::Point_2(p.x(), p.y()));
      if (cdt.number_of_vertices() == before) continue;
      v->info() = int(X.size());
      X.push_back(p);
      side_mask.push_back(0);
    }
    cdt2::mark_inside(cdt, 1);
  }

  // Mean value coordinates for interior vertices.
  const int nv = int(X.size());
  std::vector<int> unknown(size_t(nv), -1);
  int nu = 0;
  for (int i = nb; i < nv; ++i) unknown[size_t(i)] = nu++;
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(std::max(nu, 1), 2);
  std::vector<double> diag(size_t(std::max(nu, 1)), 0.0);
  std::vector<Eigen::Vector3i> tris;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info() != 1) continue;
    const int id[3] = {f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    tris.emplace_back(id[0], id[1], id[2]);
    for (int c = 0; c < 3; ++c) {
      const int i = id[c], j = id[(c + 1) % 3], k = id[(c + 2) % 3];
      if (unknown[size_t(i)] < 0) continue;
      const Vec2 ej = X[size_t(j)] - X[size_t(i)], ek = X[size_t(k)] - X[size_t(i)];
      const double lj = ej.norm(), lk = ek.norm();
      const double alpha = std::atan2(std::abs(cross2(ej, ek)), ej.dot(ek));
      const double tn = std::tan(0.5 * alpha);
      const int r = unknown[size_t(i)];
      for (int q = 0; q < 2; ++q) {
        const int o = q == 0 ? j : k;
        const double w = tn / (q == 0 ? lj : lk);
        diag[size_t(r)] += w;
        if (unknown[size_t(o)] >= 0) trip.emplace_back(r, unknown[size_t(o)], -w);
        else rhs.row(r) += w * Y[size_t(o)].transpose();
      }
    }
  }
  Y.resize(size_t(nv), Vec2::Zero());
  if (nu > 0) {
    for (int r = 0; r < nu; ++r) trip.emplace_back(r, r, diag[size_t(r)]);
    Eigen::SparseMatrix<double> A(nu, nu);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) throw InternalError("patch map: mean value system is singular");
    const Eigen::MatrixX2d sol = lu.solve(rhs);
    for (int i = nb; i < nv; ++i) Y[size_t(i)] = sol.row(unknown[size_t(i)]).transpose();
  }

  // Locate the interior integer points in the image triangulation.
  const int ni = W - 1, nj = H - 1;
  Eigen::MatrixX2d out = Eigen::MatrixX2d::Zero(std::max(0, ni * nj), 2);
  std::vector<char> found(size_t(std::max(0, ni * nj)), 0);
  int flipped = 0;
  for (const auto& t : tris) {
    const Vec2 a = Y[size_t(t(0))], b = Y[size_t(t(1))], c = Y[size_t(t(2))];
    const double area = cross2(b - a, c - a);
    if (area <= 0) {
      ++flipped;
      continue;
    }
    const int i0 = std::max(1, int(std::ceil(std::min({a.x(), b.x(), c.x()}) - 1e-9)));
    const int i1 = std::min(W - 1, int(std::floor(std::max({a.x(), b.x(), c.x()}) + 1e-9)));
    const int j0 = std::max(1, int(std::ceil(std::min({a.y(), b.y(), c.y()}) - 1e-9)));
    const int j1 = std::min(H - 1, int(std::floor(std::max({a.y(), b.y(), c.y()}) + 1e-9)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const size_t idx = size_t(j - 1) * ni + (i - 1);
        if (found[idx]) continue;
        const Vec2 p(i, j);
        const double l0 = cross2(b - p, c - p) / area, l1 = cross2(c - p, a - p) / area;
        const double l2 = 1 - l0 - l1;
        const double tol = -1e-10;
        if (l0 < tol || l1 < tol || l2 < tol) continue;
        out.row(int(idx)) = (l0 * X[size_t(t(0))] + l1 * X[size_t(t(1))] + l2 * X[size_t(t(2))]).transpose();
        found[idx] = 1;
      }
  }
  int unlocated = 0;
  for (int j = 1; j <= nj; ++j)
    for (int i = 1; i <= ni; ++i) {
      const size_t idx = size_t(j - 1) * ni + (i - 1);
      if (found[idx]) continue;
      ++unlocated;
      // Nearest triangle by the most negative barycentric (clamped).
      double best = -1e300;
      Vec2 bp = Vec2::Zero();
      const Vec2 p(i, j);
      for (const auto& t : tris) {
        const Vec2 a = Y[size_t(t(0))], b = Y[size_t(t(1))], c = Y[size_t(t(2))];
        const double area = cross2(b - a, c - a);
        if (area <= 0) continue;
        double l[3] = {cross2(b - p, c - p) / area, cross2(c - p, a - p) / area, 0};
        l[2] = 1 - l[0] - l[1];
        const double m = std::min({l[0], l[1], l[2]});
        if (m > best) {
          best = m;
          for (double& x : l) x = std::max(x, 0.0);
          const double s = l[0] + l[1] + l[2];
          bp = (l[0] * X[size_t(t(0))] + l[1] * X[size_t(t(1))] + l[2] * X[size_t(t(2))]) / s;
        }
      }
      out.row(int(idx)) = bp.transpose();
    }
  if (stats) {
    stats->triangles = int(tris.size());
    stats->interior_vertices = nu;
    stats->flipped_image_triangles = flipped;
    stats->unlocated_points = unlocated;
  }
  return out;
}

}  // namespace hexsweep
