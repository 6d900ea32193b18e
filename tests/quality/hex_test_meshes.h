#pragma once
// Hand-built hex meshes with known base complexes, shared by the quality tests.
// Every builder makes positively oriented VTK-ordered hexes by extruding a
// counter-clockwise quad mesh along +z.
#include <cmath>
#include <vector>

#include "mesh/meshes.h"

namespace hexsweep::test {

// Extrudes a counter-clockwise planar quad mesh (x, y) into nz layers of height h.
inline HexMesh extrude(const Eigen::MatrixX2d& P, const Eigen::MatrixX4i& Q, int nz, double h = 1.0) {
  const int np = int(P.rows());
  HexMesh m;
  m.V.resize(np * (nz + 1), 3);
  for (int k = 0; k <= nz; ++k)
    for (int v = 0; v < np; ++v) m.V.row(k * np + v) << P(v, 0), P(v, 1), h * k / nz;
  m.H.resize(Q.rows() * nz, 8);
  for (int k = 0; k < nz; ++k)
    for (int q = 0; q < Q.rows(); ++q)
      for (int c = 0; c < 4; ++c) {
        m.H(k * Q.rows() + q, c) = k * np + Q(q, c);
        m.H(k * Q.rows() + q, c + 4) = (k + 1) * np + Q(q, c);
      }
  return m;
}

// Structured nx x ny quad grid on [0, sx] x [0, sy].
inline void quad_grid(int nx, int ny, double sx, double sy, Eigen::MatrixX2d& P, Eigen::MatrixX4i& Q) {
  P.resize((nx + 1) * (ny + 1), 2);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) P.row(i + (nx + 1) * j) << sx * i / nx, sy * j / ny;
  Q.resize(nx * ny, 4);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int v = i + (nx + 1) * j;
      Q.row(i + nx * j) << v, v + 1, v + nx + 2, v + nx + 1;
    }
}

inline HexMesh structured_box(int nx, int ny, int nz) {
  Eigen::MatrixX2d P;
  Eigen::MatrixX4i Q;
  quad_grid(nx, ny, 1.0, 1.0, P, Q);
  return extrude(P, Q, nz);
}

// O-grid disk: inner n x n square grid on [-0.5, 0.5]^2 plus a ring of depth
// `ring` out to the unit circle, extruded into nz layers. Known answer: 5 blocks,
// 4 interior singular curves of valence 3 (at the inner square's corners).
inline HexMesh ogrid_cylinder(int n, int ring, int nz) {
  const int inner = (n + 1) * (n + 1), L = 4 * n;
  Eigen::MatrixX2d P(inner + ring * L, 2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) P.row(i + (n + 1) * j) << -0.5 + double(i) / n, -0.5 + double(j) / n;
  // Perimeter loop counter-clockwise from (0, 0): bottom, right, top, left.
  std::vector<int> per;
  for (int i = 0; i < n; ++i) per.push_back(i);
  for (int j = 0; j < n; ++j) per.push_back(n + (n + 1) * j);
  for (int i = n; i > 0; --i) per.push_back(i + (n + 1) * n);
  for (int j = n; j > 0; --j) per.push_back((n + 1) * j);
  auto ring_id = [&](int r, int k) { return r == 0 ? per[size_t(k % L)] : inner + (r - 1) * L + k % L; };
  for (int r = 1; r <= ring; ++r)
    for (int k = 0; k < L; ++k) {
      const Eigen::RowVector2d p = P.row(per[size_t(k)]);
      const Eigen::RowVector2d c = p.normalized();
      const double t = double(r) / ring;
      P.row(inner + (r - 1) * L + k) = (1 - t) * p + t * c;
    }
  Eigen::MatrixX4i Q(n * n + ring * L, 4);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int v = i + (n + 1) * j;
      Q.row(i + n * j) << v, v + 1, v + n + 2, v + n + 1;
    }
  for (int r = 0; r < ring; ++r)
    for (int k = 0; k < L; ++k)
      Q.row(n * n + r * L + k) << ring_id(r, k), ring_id(r + 1, k), ring_id(r + 1, k + 1), ring_id(r, k + 1);
  return extrude(P, Q, nz);
}

// Regular polygon with `sectors` quads (each split s x s) around the z axis:
// the axis is an interior singular edge curve of valence `sectors`.
inline HexMesh sector_star(int sectors, int s, int nz) {
  const double pi = std::acos(-1.0);
  auto corner = [&](int k) {
    const double a = 2 * pi * k / sectors;
    return Eigen::RowVector2d(std::cos(a), std::sin(a));
  };
  // Shared vertex ids by exact grid keys: build per-sector bilinear grids and merge.
  std::vector<Eigen::RowVector2d> pts;
  auto find_or_add = [&](const Eigen::RowVector2d& p) {
    for (size_t i = 0; i < pts.size(); ++i)
      if ((pts[i] - p).norm() < 1e-9) return int(i);
    pts.push_back(p);
    return int(pts.size()) - 1;
  };
  std::vector<std::array<int, 4>> quads;
  for (int k = 0; k < sectors; ++k) {
    const Eigen::RowVector2d o(0, 0), m0 = 0.5 * (corner(k - 1) + corner(k)), c = corner(k),
        m1 = 0.5 * (corner(k) + corner(k + 1));
    // Bilinear patch o -> m0 (u) ... o -> m1 (v): counter-clockwise is (o, m1, c, m0)?
    // o, m0, c, m1 runs clockwise when m0 precedes c in angle; use u along m1, v along m0.
    auto at = [&](int i, int j) {
      const double u = double(i) / s, v = double(j) / s;
      return Eigen::RowVector2d((1 - u) * (1 - v) * o + u * (1 - v) * m1 + u * v * c + (1 - u) * v * m0);
    };
    std::vector<int> id((s + 1) * (s + 1));
    for (int j = 0; j <= s; ++j)
      for (int i = 0; i <= s; ++i) id[size_t(i + (s + 1) * j)] = find_or_add(at(i, j));
    for (int j = 0; j < s; ++j)
      for (int i = 0; i < s; ++i) {
        const int v = i + (s + 1) * j;
        // (u, v) = (toward m1, toward m0) is clockwise; reverse to counter-clockwise.
        quads.push_back({id[size_t(v)], id[size_t(v + s + 1)], id[size_t(v + s + 2)], id[size_t(v + 1)]});
      }
  }
  Eigen::MatrixX2d P(pts.size(), 2);
  for (size_t i = 0; i < pts.size(); ++i) P.row(Eigen::Index(i)) = pts[i];
  Eigen::MatrixX4i Q(quads.size(), 4);
  for (size_t q = 0; q < quads.size(); ++q)
    for (int c = 0; c < 4; ++c) Q(Eigen::Index(q), c) = quads[q][size_t(c)];
  return extrude(P, Q, nz);
}

// L-shaped prism: a 2n x 2n grid without its upper-right n x n quarter.
// The concave edge is a boundary edge of valence 3 and cuts it into 3 blocks.
inline HexMesh l_shape(int n, int nz) {
  Eigen::MatrixX2d P;
  Eigen::MatrixX4i Qfull;
  quad_grid(2 * n, 2 * n, 2.0, 2.0, P, Qfull);
  std::vector<int> keep;
  for (int j = 0; j < 2 * n; ++j)
    for (int i = 0; i < 2 * n; ++i)
      if (i < n || j < n) keep.push_back(i + 2 * n * j);
  Eigen::MatrixX4i Q(keep.size(), 4);
  for (size_t q = 0; q < keep.size(); ++q) Q.row(Eigen::Index(q)) = Qfull.row(keep[q]);
  // Drop unused vertices is not needed: unused vertices are allowed.
  return extrude(P, Q, nz);
}

// Square-section ring (annulus r in [1, 2], `around` segments, cross-section
// m x m): no singular edge inside, so the single block closes up on itself.
inline HexMesh square_ring(int around, int m) {
  const double pi = std::acos(-1.0);
  HexMesh mesh;
  const int per = (m + 1) * (m + 1);
  mesh.V.resize(around * per, 3);
  for (int a = 0; a < around; ++a) {
    const double t = 2 * pi * a / around;
    for (int j = 0; j <= m; ++j)
      for (int i = 0; i <= m; ++i) {
        const double r = 1.0 + double(i) / m, z = double(j) / m;
        mesh.V.row(a * per + i + (m + 1) * j) << r * std::cos(t), r * std::sin(t), z;
      }
  }
  mesh.H.resize(around * m * m, 8);
  int h = 0;
  for (int a = 0; a < around; ++a) {
    const int b = (a + 1) % around;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) {
        auto v = [&](int s, int di, int dj) { return s * per + (i + di) + (m + 1) * (j + dj); };
        // Bottom face (z = j): radial i, angular a -> b; counter-clockwise seen from +z.
        mesh.H.row(h++) << v(a, 0, 0), v(a, 1, 0), v(b, 1, 0), v(b, 0, 0), v(a, 0, 1), v(a, 1, 1), v(b, 1, 1),
            v(b, 0, 1);
      }
  }
  return mesh;
}

}  // namespace hexsweep::test

namespace hexsweep::test {

// Like square_ring, but the last segment joins the first with the cross-section
// turned by a quarter: a twisted ring (its four crease lines form one loop).
inline HexMesh twisted_ring(int around, int m) {
  HexMesh mesh = square_ring(around, m);
  const int per = (m + 1) * (m + 1), a = around - 1;
  int h = a * m * m;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      // Cross-section point (i, j) of segment 0 that meets point (i, j) of the last
      // segment after the twist is (m - j, i).
      auto v0 = [&](int di, int dj) { return (m - (j + dj)) + (m + 1) * (i + di); };
      auto va = [&](int di, int dj) { return a * per + (i + di) + (m + 1) * (j + dj); };
      mesh.H.row(h++) << va(0, 0), va(1, 0), v0(1, 0), v0(0, 0), va(0, 1), va(1, 1), v0(1, 1), v0(0, 1);
    }
  return mesh;  // the joining layer is geometrically twisted: topology tests only
}

}  // namespace hexsweep::test
