#include "shapes/closed_tube.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shapes/procedural.h"

namespace hexsweep::shapes {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

SurfaceMesh closed_tube(const std::function<Vec3(double)>& curve, const std::function<TubeSection(double)>& section,
                        const Vec3& up, double turns, int around, int along) {
  around = std::max(3, around);
  along = std::max(3, along);
  const int shift = int(std::lround(turns * around));
  std::vector<Vec3> V;
  V.reserve(size_t(around) * size_t(along));
  for (int i = 0; i < along; ++i) {
    const double t = double(i) / along, dt = 1e-5;
    const Vec3 c = curve(t);
    const Vec3 T = (curve(t + dt) - curve(t - dt)).normalized();
    const Vec3 N = (up - up.dot(T) * T).normalized();
    const Vec3 B = T.cross(N);
    const TubeSection s = section(t);
    const Vec3 n1 = std::cos(s.twist) * N + std::sin(s.twist) * B;
    const Vec3 b1 = -std::sin(s.twist) * N + std::cos(s.twist) * B;
    for (int k = 0; k < around; ++k) {
      const double ph = 2 * kPi * k / around;
      V.push_back(c + s.a * std::cos(ph) * n1 + s.b * std::sin(ph) * b1);
    }
  }
  auto id = [&](int i, int k) {
    // Ring `along` is ring 0 with the section turned by `turns`.
    const int wrap = i / along;
    i %= along;
    k = ((k + wrap * shift) % around + around) % around;
    return i * around + k;
  };
  std::vector<Eigen::Vector3i> F;
  for (int i = 0; i < along; ++i)
    for (int k = 0; k < around; ++k) {
      const int a = id(i, k), b = id(i + 1, k), c = id(i + 1, k + 1), d = id(i, k + 1);
      // Shorter diagonal, as the other procedural shapes.
      if ((V[size_t(a)] - V[size_t(c)]).squaredNorm() <= (V[size_t(b)] - V[size_t(d)]).squaredNorm()) {
        F.emplace_back(a, b, c);
        F.emplace_back(a, c, d);
      } else {
        F.emplace_back(a, b, d);
        F.emplace_back(b, c, d);
      }
    }
  return outward_surface(V, F);
}

SurfaceMesh twisted_elliptic_ring(double R, double a, double b, int around) {
  around += around % 2;  // a half turn shifts the section by around / 2
  const int along = std::max(12, int(std::lround(2 * kPi * R / (2 * kPi * std::max(a, b) / around))));
  return closed_tube([R](double t) { return Vec3(R * std::cos(2 * kPi * t), R * std::sin(2 * kPi * t), 0); },
                     [a, b](double t) {
                       TubeSection s;
                       s.a = a;
                       s.b = b;
                       s.twist = kPi * t;
                       return s;
                     },
                     Vec3::UnitZ(), 0.5, around, along);
}

SurfaceMesh trefoil_knot(double r, int around) {
  auto knot = [](double t) {
    const double s = 2 * kPi * t;
    return Vec3(std::sin(s) + 2 * std::sin(2 * s), std::cos(s) - 2 * std::cos(2 * s), -std::sin(3 * s));
  };
  // The knot is about 2 pi * 3.5 long.
  const int along = std::max(24, int(std::lround(2 * kPi * 3.5 / (2 * kPi * r / around))));
  // Its tangent is never vertical (|d(x, y)/ds|^2 = 17 + 8 cos 3s >= 9), so z works as `up`.
  return closed_tube(knot,
                     [r](double) {
                       TubeSection s;
                       s.a = s.b = r;
                       return s;
                     },
                     Vec3::UnitZ(), 0.0, around, along);
}

}  // namespace hexsweep::shapes
