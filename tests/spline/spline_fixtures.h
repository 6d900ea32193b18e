#pragma once
// Analytic hex meshes with hand-built base complexes for the spline tests and
// the fit benchmark: a structured box (1 block) and O-grid tubes (5 blocks:
// inner square Q + four ring blocks, the five-patch layout of
// lib/skeleton2d/layout_topology.h extruded along a curve).
#include <cmath>
#include <functional>

#include "mesh/meshes.h"
#include "quality/base_complex.h"

namespace hexsweep::testing {

struct MeshWithBlocks {
  HexMesh mesh;
  BaseComplex complex;
};

// Box grid with the given vertex coordinates per axis (strictly increasing).
inline MeshWithBlocks structured_box(const std::vector<double>& xs, const std::vector<double>& ys,
                                     const std::vector<double>& zs) {
  MeshWithBlocks out;
  const int a = int(xs.size()) - 1, b = int(ys.size()) - 1, c = int(zs.size()) - 1;
  auto id = [&](int i, int j, int k) { return i + (a + 1) * (j + (b + 1) * k); };
  out.mesh.V.resize((a + 1) * (b + 1) * (c + 1), 3);
  BaseComplexBlock bl;
  bl.a = a;
  bl.b = b;
  bl.c = c;
  for (int k = 0; k <= c; ++k)
    for (int j = 0; j <= b; ++j)
      for (int i = 0; i <= a; ++i) {
        out.mesh.V.row(id(i, j, k)) << xs[size_t(i)], ys[size_t(j)], zs[size_t(k)];
        bl.grid.push_back(id(i, j, k));
      }
  out.mesh.H.resize(a * b * c, 8);
  int h = 0;
  for (int k = 0; k < c; ++k)
    for (int j = 0; j < b; ++j)
      for (int i = 0; i < a; ++i) {
        out.mesh.H.row(h) << id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k), id(i, j, k + 1),
            id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1);
        bl.hexes.push_back(h++);
      }
  out.complex.hex_block = Eigen::VectorXi::Zero(h);
  out.complex.blocks.push_back(bl);
  return out;
}

struct TubeSpec {
  std::function<Vec3(double)> curve;    // centre line, t in [0,1]
  std::function<Vec3(double)> tangent;  // unit tangent
  Vec3 binormal = Vec3::UnitY();        // constant B (planar curves); N = B x T
  double a = 1.0, b = 1.0;              // ellipse semi-axes along N and B
  std::function<double(double)> rotation = [](double) { return 0.0; };  // section (and O-grid) rotation about T
  int n = 8;        // inner square cells per side
  int ring = 3;     // ring cells
  int along = 16;   // layers along the curve
  double square = 0.55;  // inner square half-size relative to the unit disk
};

// O-grid tube. Block 0 is the inner square (i along N, j along B, k along T);
// ring block c+1 has i radial (outwards), j along the loop (counter-clockwise), k along T.
inline MeshWithBlocks ogrid_tube(const TubeSpec& s) {
  MeshWithBlocks out;
  const int n = s.n, nr = s.ring, L = 4 * n;
  const int inner = (n + 1) * (n + 1), n2 = inner + nr * L;
  std::vector<Eigen::Vector2d> p2(static_cast<size_t>(n2));
  auto inner_id = [&](int i, int j) { return i + (n + 1) * j; };
  std::vector<int> perim;
  for (int i = 0; i < n; ++i) perim.push_back(inner_id(i, 0));
  for (int j = 0; j < n; ++j) perim.push_back(inner_id(n, j));
  for (int i = n; i > 0; --i) perim.push_back(inner_id(i, n));
  for (int j = n; j > 0; --j) perim.push_back(inner_id(0, j));
  auto ring_id = [&](int r, int k) {
    k = ((k % L) + L) % L;
    return r == 0 ? perim[size_t(k)] : inner + (r - 1) * L + k;
  };
  const double q = s.square;
  // Inner square slightly bulged towards the circle keeps ring cells even.
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      const double bulge = 1.0 + 0.08 * (x * x * (1 - y * y) + y * y * (1 - x * x));
      p2[size_t(inner_id(i, j))] = Eigen::Vector2d(q * x, q * y) * bulge;
    }
  for (int k = 0; k < L; ++k) {
    // Loop position k: side k / n starting at corner (-1,-1), counter-clockwise.
    const double ang = -0.75 * M_PI + 2 * M_PI * k / L;
    const Eigen::Vector2d outer(std::cos(ang), std::sin(ang));
    const Eigen::Vector2d in = p2[size_t(perim[size_t(k)])];
    for (int r = 1; r <= nr; ++r) {
      const double t = double(r) / nr;
      p2[size_t(ring_id(r, k))] = (1 - t) * in + t * outer;
    }
  }
  // Quads (counter-clockwise) and block membership.
  std::vector<std::array<int, 4>> quads;
  std::vector<int> quad_block;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      quads.push_back({inner_id(i, j), inner_id(i + 1, j), inner_id(i + 1, j + 1), inner_id(i, j + 1)});
      quad_block.push_back(0);
    }
  for (int r = 1; r <= nr; ++r)
    for (int k = 0; k < L; ++k) {
      quads.push_back({ring_id(r - 1, k), ring_id(r, k), ring_id(r, k + 1), ring_id(r - 1, k + 1)});
      quad_block.push_back(1 + k / n);
    }
  const int layers = s.along;
  out.mesh.V.resize(n2 * (layers + 1), 3);
  for (int l = 0; l <= layers; ++l) {
    const double t = double(l) / layers;
    const Vec3 T = s.tangent(t), B = s.binormal, N = B.cross(T).normalized();
    const double th = s.rotation(t), c = std::cos(th), sn = std::sin(th);
    for (int v = 0; v < n2; ++v) {
      const Eigen::Vector2d p = p2[size_t(v)];
      // The section (its ellipse and O-grid together) turned by th about T,
      // as shapes::tube turns a twisted section.
      const double xa = s.a * p.x(), yb = s.b * p.y();
      const double x = c * xa - sn * yb, y = sn * xa + c * yb;
      out.mesh.V.row(v + n2 * l) = (s.curve(t) + x * N + y * B).transpose();
    }
  }
  const int nq = int(quads.size());
  out.mesh.H.resize(nq * layers, 8);
  out.complex.hex_block.resize(nq * layers);
  out.complex.blocks.resize(5);
  for (int l = 0; l < layers; ++l)
    for (int qd = 0; qd < nq; ++qd) {
      const int h = qd + nq * l;
      const auto& Q = quads[size_t(qd)];
      for (int m = 0; m < 4; ++m) {
        out.mesh.H(h, m) = Q[size_t(m)] + n2 * l;
        out.mesh.H(h, 4 + m) = Q[size_t(m)] + n2 * (l + 1);
      }
      out.complex.hex_block[h] = quad_block[size_t(qd)];
      out.complex.blocks[size_t(quad_block[size_t(qd)])].hexes.push_back(h);
    }
  BaseComplexBlock& Qb = out.complex.blocks[0];
  Qb.a = n;
  Qb.b = n;
  Qb.c = layers;
  for (int l = 0; l <= layers; ++l)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) Qb.grid.push_back(inner_id(i, j) + n2 * l);
  for (int c = 0; c < 4; ++c) {
    BaseComplexBlock& bl = out.complex.blocks[size_t(c + 1)];
    bl.a = nr;
    bl.b = n;
    bl.c = layers;
    for (int l = 0; l <= layers; ++l)
      for (int t = 0; t <= n; ++t)
        for (int r = 0; r <= nr; ++r) bl.grid.push_back(ring_id(r, c * n + t) + n2 * l);
  }
  return out;
}

// Straight circular cylinder of radius `radius` from z = 0 to z = height (matches shapes::cylinder).
inline MeshWithBlocks ogrid_cylinder(double radius, double height, int n, int ring, int along) {
  TubeSpec s;
  s.curve = [height](double t) { return Vec3(0, 0, height * t); };
  s.tangent = [](double) { return Vec3::UnitZ(); };
  s.binormal = Vec3::UnitY();
  s.a = s.b = radius;
  s.n = n;
  s.ring = ring;
  s.along = along;
  return ogrid_tube(s);
}

// The U-tube of shapes::u_tube(R, r, leg, twist, aspect) (ellipse a = r along the
// in-plane normal, b = aspect r along -z), the section and its O-grid turned by
// `twist` from one end to the other.
inline MeshWithBlocks ogrid_u_tube(double R, double r, double leg, double twist, double aspect, int n, int ring,
                                   int along) {
  const double arc = M_PI * R, total = 2 * leg + arc;
  TubeSpec s;
  s.curve = [=](double t) {
    const double u = t * total;
    if (u <= leg) return Vec3(-R, u, 0);
    if (u <= leg + arc) {
      const double phi = M_PI - (u - leg) / R;
      return Vec3(R * std::cos(phi), leg + R * std::sin(phi), 0);
    }
    return Vec3(R, leg - (u - leg - arc), 0);
  };
  s.tangent = [=](double t) {
    const double u = t * total;
    if (u <= leg) return Vec3(0, 1, 0);
    if (u <= leg + arc) {
      const double phi = M_PI - (u - leg) / R;
      return Vec3(std::sin(phi), -std::cos(phi), 0);
    }
    return Vec3(0, -1, 0);
  };
  s.binormal = -Vec3::UnitZ();
  s.a = r;
  s.b = aspect * r;
  s.rotation = [twist](double t) { return twist * t; };
  s.n = n;
  s.ring = ring;
  s.along = along;
  return ogrid_tube(s);
}

}  // namespace hexsweep::testing
