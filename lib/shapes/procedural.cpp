#include "shapes/procedural.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <vector>

namespace hexsweep::shapes {

SurfaceMesh outward_surface(const std::vector<Vec3>& V, const std::vector<Eigen::Vector3i>& F) {
  SurfaceMesh m;
  m.V.resize(Eigen::Index(V.size()), 3);
  m.F.resize(Eigen::Index(F.size()), 3);
  for (size_t i = 0; i < V.size(); ++i) m.V.row(Eigen::Index(i)) = V[i];
  for (size_t i = 0; i < F.size(); ++i) m.F.row(Eigen::Index(i)) = F[i];
  if (enclosed_volume(m) < 0) m.F.col(1).swap(m.F.col(2));
  return m;
}
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Builder {
  std::vector<Vec3> V;
  std::vector<Eigen::Vector3i> F;
  int add(const Vec3& p) {
    V.push_back(p);
    return int(V.size()) - 1;
  }
  void tri(int a, int b, int c) { F.emplace_back(a, b, c); }
  // Quad a-b-c-d counter-clockwise, split along its shorter diagonal.
  void quad(int a, int b, int c, int d) {
    if ((V[a] - V[c]).squaredNorm() <= (V[b] - V[d]).squaredNorm()) {
      tri(a, b, c);
      tri(a, c, d);
    } else {
      tri(a, b, d);
      tri(b, c, d);
    }
  }
  SurfaceMesh finish() const { return outward_surface(V, F); }
};

// Fills a planar ring of vertices (ordered) with concentric rings towards its
// centroid; `flip` reverses the triangle orientation.
void cap(Builder& b, const std::vector<int>& ring, bool flip) {
  const int n = int(ring.size());
  Vec3 c = Vec3::Zero();
  for (int v : ring) c += b.V[v];
  c /= n;
  double mean_r = 0;
  for (int v : ring) mean_r += (b.V[v] - c).norm();
  mean_r /= n;
  const double edge = 2 * kPi * mean_r / n;
  const int rings = std::max(1, int(std::round(mean_r / edge)) - 1);
  std::vector<int> outer = ring;
  for (int k = 1; k <= rings; ++k) {
    const double s = 1.0 - double(k) / (rings + 1);
    std::vector<int> inner(n);
    for (int i = 0; i < n; ++i) inner[i] = b.add(c + s * (b.V[ring[i]] - c));
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      if (flip)
        b.quad(outer[i], inner[i], inner[j], outer[j]);
      else
        b.quad(outer[i], outer[j], inner[j], inner[i]);
    }
    outer = inner;
  }
  const int centre = b.add(c);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (flip)
      b.tri(outer[i], centre, outer[j]);
    else
      b.tri(outer[i], outer[j], centre);
  }
}

Vec3 any_perpendicular(const Vec3& t) {
  Vec3 a = std::abs(t.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return (a - a.dot(t) * t).normalized();
}

}  // namespace

SurfaceMesh box(const Vec3& lo, const Vec3& hi, int n) {
  n = std::max(1, n);
  Builder b;
  // Shared grid vertices keyed by integer lattice coordinates on the box surface.
  std::vector<int> id((n + 1) * (n + 1) * (n + 1), -1);
  auto vid = [&](int i, int j, int k) {
    int& slot = id[(i * (n + 1) + j) * (n + 1) + k];
    if (slot < 0) {
      Vec3 t(double(i) / n, double(j) / n, double(k) / n);
      slot = b.add(lo + (hi - lo).cwiseProduct(t));
    }
    return slot;
  };
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      for (int s = 0; s < n; ++s) {
        for (int t = 0; t < n; ++t) {
          int c[4][3];
          const int uv[4][2] = {{s, t}, {s + 1, t}, {s + 1, t + 1}, {s, t + 1}};
          for (int q = 0; q < 4; ++q) {
            c[q][axis] = side * n;
            c[q][(axis + 1) % 3] = uv[q][0];
            c[q][(axis + 2) % 3] = uv[q][1];
          }
          int v[4];
          for (int q = 0; q < 4; ++q) v[q] = vid(c[q][0], c[q][1], c[q][2]);
          // (axis+1, axis+2) is right-handed with +axis; flip on the low side.
          if (side == 1)
            b.quad(v[0], v[1], v[2], v[3]);
          else
            b.quad(v[0], v[3], v[2], v[1]);
        }
      }
    }
  }
  return b.finish();
}

SurfaceMesh tube(const std::function<Vec3(double)>& curve,
                 const std::function<TubeSection(double)>& section, int around, int along) {
  around = std::max(3, around);
  // Arc length and mean section size decide the number of sections.
  const int probe = 512;
  double length = 0, size = 0;
  for (int i = 0; i < probe; ++i) {
    length += (curve(double(i + 1) / probe) - curve(double(i) / probe)).norm();
    const TubeSection s = section(double(i) / probe);
    size += 0.5 * (s.a + s.b) / probe;
  }
  if (along <= 0) {
    const double edge = 2 * kPi * size / around;
    along = std::max(2, int(std::round(length / edge)));
  }
  std::vector<double> ts(size_t(along) + 1);
  for (int i = 0; i <= along; ++i) ts[size_t(i)] = double(i) / along;
  return tube_through(curve, section, ts, around);
}

SurfaceMesh tube_through(const std::function<Vec3(double)>& curve,
                         const std::function<TubeSection(double)>& section, const std::vector<double>& ts,
                         int around) {
  around = std::max(3, around);
  const int along = int(ts.size()) - 1;
  // Rotation-minimising frames by the double-reflection method (Wang et al. 2008).
  std::vector<Vec3> P(along + 1), T(along + 1), N(along + 1);
  const double h = 1e-5;
  for (int i = 0; i <= along; ++i) {
    const double t = ts[size_t(i)];
    P[i] = curve(t);
    T[i] = (curve(std::min(1.0, t + h)) - curve(std::max(0.0, t - h))).normalized();
  }
  N[0] = any_perpendicular(T[0]);
  for (int i = 0; i < along; ++i) {
    const Vec3 v1 = P[i + 1] - P[i];
    const double c1 = v1.squaredNorm();
    const Vec3 rL = N[i] - (2 / c1) * v1.dot(N[i]) * v1;
    const Vec3 tL = T[i] - (2 / c1) * v1.dot(T[i]) * v1;
    const Vec3 v2 = T[i + 1] - tL;
    const double c2 = v2.squaredNorm();
    N[i + 1] = c2 > 1e-30 ? Vec3(rL - (2 / c2) * v2.dot(rL) * v2) : rL;
    N[i + 1] = (N[i + 1] - N[i + 1].dot(T[i + 1]) * T[i + 1]).normalized();
  }
  Builder b;
  std::vector<std::vector<int>> rings(along + 1, std::vector<int>(around));
  for (int i = 0; i <= along; ++i) {
    const TubeSection s = section(ts[size_t(i)]);
    // The section's axes: the frame turned by the twist about T. (Adding the
    // twist to the angle parameter instead, as this did until 2026-12-18, only
    // re-parameterises the same untwisted ellipse.)
    const Vec3 B0 = T[i].cross(N[i]);
    const Vec3 Na = std::cos(s.twist) * N[i] + std::sin(s.twist) * B0;
    const Vec3 Nb = T[i].cross(Na);
    for (int k = 0; k < around; ++k) {
      const double phi = 2 * kPi * k / around;
      rings[i][k] = b.add(P[i] + s.offset_n * N[i] + s.a * std::cos(phi) * Na + s.b * std::sin(phi) * Nb);
    }
  }
  for (int i = 0; i < along; ++i)
    for (int k = 0; k < around; ++k) {
      const int k1 = (k + 1) % around;
      b.quad(rings[i][k], rings[i][k1], rings[i + 1][k1], rings[i + 1][k]);
    }
  // The side quads are counter-clockwise seen from outside (phi grows around T);
  // the start cap looks along -T, the end cap along +T.
  cap(b, rings[0], true);
  cap(b, rings[along], false);
  return b.finish();
}

SurfaceMesh cylinder(double radius, double height, int around) {
  return elliptic_cylinder(radius, radius, height, around);
}

SurfaceMesh elliptic_cylinder(double a, double b, double height, int around) {
  // Straight curve: the RMF starts at +x for the z axis, so a lies along x.
  return tube([height](double t) { return Vec3(0, 0, height * t); },
              [a, b](double) { return TubeSection{a, b, 0.0}; }, around);
}

SurfaceMesh bent_tube(double R, double r, int around) {
  return tube(
      [R](double t) {
        const double phi = 0.5 * kPi * t;
        return Vec3(R * std::cos(phi), R * std::sin(phi), 0);
      },
      [r](double) { return TubeSection{r, r, 0.0}; }, around);
}

SurfaceMesh u_tube(double R, double r, double leg, double twist, double aspect, int around) {
  // Piecewise curve by arc length: leg up at x=-R, half circle over the top, leg down at x=+R.
  const double arc = kPi * R;
  const double total = 2 * leg + arc;
  auto curve = [=](double t) {
    const double s = t * total;
    if (s <= leg) return Vec3(-R, s, 0);
    if (s <= leg + arc) {
      const double phi = kPi - (s - leg) / R;
      return Vec3(R * std::cos(phi), leg + R * std::sin(phi), 0);
    }
    return Vec3(R, leg - (s - leg - arc), 0);
  };
  return tube(curve, [=](double t) { return TubeSection{r, aspect * r, twist * t}; }, around);
}

SurfaceMesh twisted_u_tube(int around) { return u_tube(2.0, 0.8, 3.0, 0.5 * kPi, 0.6, around); }

SurfaceMesh torus(double R, double r, int around) {
  around = std::max(3, around);
  const int big = std::max(3, int(std::round(around * R / r)));
  Builder b;
  std::vector<std::vector<int>> id(big, std::vector<int>(around));
  for (int i = 0; i < big; ++i) {
    const double th = 2 * kPi * i / big;
    for (int k = 0; k < around; ++k) {
      const double ph = 2 * kPi * k / around;
      id[i][k] = b.add(Vec3((R + r * std::cos(ph)) * std::cos(th), (R + r * std::cos(ph)) * std::sin(th),
                            r * std::sin(ph)));
    }
  }
  for (int i = 0; i < big; ++i)
    for (int k = 0; k < around; ++k) {
      const int i1 = (i + 1) % big, k1 = (k + 1) % around;
      b.quad(id[i][k], id[i1][k], id[i1][k1], id[i][k1]);
    }
  return b.finish();
}

}  // namespace hexsweep::shapes
