#include "shapes/branching.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace hexsweep::shapes {
namespace {

double segment_distance(const Vec3& p, const Capsule& c) {
  const Vec3 d = c.b - c.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0 ? std::clamp((p - c.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p - (c.a + t * d)).norm();
}

struct Field {
  const std::vector<Capsule>& caps;
  double blend;
  double operator()(const Vec3& p) const {
    // Log-sum-exp with the minimum factored out, for stability.
    double m = 1e300;
    std::vector<double> d(caps.size());
    for (size_t i = 0; i < caps.size(); ++i) m = std::min(m, d[i] = segment_distance(p, caps[i]) - caps[i].radius);
    double s = 0;
    for (double di : d) s += std::exp(-(di - m) / blend);
    return m - blend * std::log(s);
  }
  Vec3 gradient(const Vec3& p, double h) const {
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
      Vec3 e = Vec3::Zero();
      e(k) = h;
      g(k) = ((*this)(p + e) - (*this)(p - e)) / (2 * h);
    }
    return g;
  }
};

// The 6 Kuhn tets of the unit cube: corner index bit 0 = x, bit 1 = y, bit 2 = z;
// each tet walks from corner 0 to corner 7 adding one axis at a time.
constexpr int kuhn[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                            {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};

}  // namespace

SurfaceMesh capsule_union(const std::vector<Capsule>& capsules, double blend, double cell, int smoothing) {
  const Field f{capsules, blend};
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (const Capsule& c : capsules) {
    lo = lo.cwiseMin(c.a.cwiseMin(c.b) - Vec3::Constant(c.radius));
    hi = hi.cwiseMax(c.a.cwiseMax(c.b) + Vec3::Constant(c.radius));
  }
  lo -= Vec3::Constant(2 * cell);
  hi += Vec3::Constant(2 * cell);
  const Eigen::Vector3i n = ((hi - lo) / cell).array().ceil().cast<int>() + 1;
  auto node = [&](int i, int j, int k) { return (long long)(k * n.y() + j) * n.x() + i; };
  std::vector<double> val(size_t(n.x()) * n.y() * n.z());
  std::vector<Vec3> pos(val.size());
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        const Vec3 p = lo + cell * Vec3(i, j, k);
        double v = f(p);
        if (v == 0) v = 1e-12;  // no grid node on the surface: the zero set stays a manifold
        val[node(i, j, k)] = v;
        pos[node(i, j, k)] = p;
      }

  std::vector<Vec3> P;
  std::vector<Eigen::Vector3i> F;
  std::unordered_map<long long, int> on_edge;
  const long long total = (long long)val.size();
  auto vertex = [&](long long a, long long b) {  // a inside, b outside
    auto [it, inserted] = on_edge.emplace(std::min(a, b) * total + std::max(a, b), int(P.size()));
    if (inserted) {
      const double t = val[a] / (val[a] - val[b]);
      P.push_back((1 - t) * pos[a] + t * pos[b]);
    }
    return it->second;
  };
  auto emit = [&](int i, int j, int k, const Vec3& out) {
    if ((P[j] - P[i]).cross(P[k] - P[i]).dot(out) < 0) std::swap(j, k);
    F.emplace_back(i, j, k);
  };
  for (int k = 0; k + 1 < n.z(); ++k)
    for (int j = 0; j + 1 < n.y(); ++j)
      for (int i = 0; i + 1 < n.x(); ++i) {
        long long corner[8];
        for (int c = 0; c < 8; ++c) corner[c] = node(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
        for (const auto& t : kuhn) {
          long long in[4], outv[4];
          int ni = 0, no = 0;
          for (int q = 0; q < 4; ++q) {
            const long long v = corner[t[q]];
            if (val[v] < 0) in[ni++] = v;
            else outv[no++] = v;
          }
          if (ni == 0 || no == 0) continue;
          Vec3 ci = Vec3::Zero(), co = Vec3::Zero();
          for (int q = 0; q < ni; ++q) ci += pos[in[q]] / ni;
          for (int q = 0; q < no; ++q) co += pos[outv[q]] / no;
          const Vec3 dir = co - ci;
          if (ni == 1) {
            emit(vertex(in[0], outv[0]), vertex(in[0], outv[1]), vertex(in[0], outv[2]), dir);
          } else if (no == 1) {
            emit(vertex(in[0], outv[0]), vertex(in[1], outv[0]), vertex(in[2], outv[0]), dir);
          } else {
            const int q0 = vertex(in[0], outv[0]), q1 = vertex(in[0], outv[1]), q2 = vertex(in[1], outv[1]),
                      q3 = vertex(in[1], outv[0]);
            if ((P[q0] - P[q2]).squaredNorm() <= (P[q1] - P[q3]).squaredNorm()) {
              emit(q0, q1, q2, dir);
              emit(q0, q2, q3, dir);
            } else {
              emit(q0, q1, q3, dir);
              emit(q1, q2, q3, dir);
            }
          }
        }
      }

  // Smoothing: move each vertex to its neighbours' mean, project back onto f = 0.
  std::vector<std::vector<int>> nbr(P.size());
  for (const auto& t : F)
    for (int e = 0; e < 3; ++e) {
      nbr[t(e)].push_back(t((e + 1) % 3));
      nbr[t((e + 1) % 3)].push_back(t(e));
    }
  for (auto& l : nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  auto normal = [&](const std::vector<Vec3>& X, const Eigen::Vector3i& t) {
    return Vec3((X[t(1)] - X[t(0)]).cross(X[t(2)] - X[t(0)]));
  };
  for (int round = 0; round < smoothing; ++round) {
    std::vector<Vec3> Q(P.size());
    for (size_t v = 0; v < P.size(); ++v) {
      Vec3 m = Vec3::Zero();
      for (int w : nbr[v]) m += P[w];
      Vec3 p = nbr[v].empty() ? P[v] : Vec3(m / double(nbr[v].size()));
      for (int it = 0; it < 4; ++it) {
        const Vec3 g = f.gradient(p, 1e-4 * cell);
        const double g2 = g.squaredNorm();
        if (!(g2 > 0)) break;
        p -= f(p) * g / g2;
      }
      Q[v] = p;
    }
    bool ok = true;
    for (const auto& t : F)
      if (normal(Q, t).dot(normal(P, t)) <= 0) ok = false;
    if (!ok) break;
    P.swap(Q);
  }

  SurfaceMesh s;
  s.V.resize(P.size(), 3);
  for (size_t v = 0; v < P.size(); ++v) s.V.row(v) = P[v];
  s.F.resize(F.size(), 3);
  for (size_t t = 0; t < F.size(); ++t) s.F.row(t) = F[t];
  return s;
}

SurfaceMesh y_shape(double cell) {
  return capsule_union({{Vec3(0, 0, -1.5), Vec3(0, 0, 0), 0.5},
                        {Vec3(0, 0, 0), Vec3(1.3, 0, 1.5), 0.45},
                        {Vec3(0, 0, 0), Vec3(-1.3, 0, 1.5), 0.45}},
                       0.1, cell);
}

double star_arm_length(int k) {
  static const double len[5] = {1.6, 1.9, 1.7, 2.0, 1.8};
  return len[((k % 5) + 5) % 5];
}

SurfaceMesh star_shape(double cell) {
  std::vector<Capsule> c;
  for (int k = 0; k < 5; ++k) {
    const double phi = 2 * M_PI * k / 5;
    c.push_back({Vec3::Zero(), star_arm_length(k) * Vec3(std::cos(phi), std::sin(phi), 0), 0.3});
  }
  c.push_back({Vec3::Zero(), Vec3::Zero(), 0.6});
  return capsule_union(c, 0.06, cell);
}

SurfaceMesh hand_shape(double cell) {
  std::vector<Capsule> c;
  // Palm: three parallel capsules, blended into a slab about 2.2 wide and 0.9 thick.
  for (double x : {-0.7, 0.0, 0.7}) c.push_back({Vec3(x, 0, 0), Vec3(x, 0, 2.0), 0.45});
  // Fingers.
  const double fx[4] = {-0.9, -0.3, 0.3, 0.9}, len[4] = {1.6, 2.0, 1.9, 1.4};
  for (int i = 0; i < 4; ++i) c.push_back({Vec3(fx[i], 0, 2.0), Vec3(fx[i] * 1.3, 0, 2.0 + len[i]), 0.24});
  // Thumb.
  c.push_back({Vec3(-0.9, 0, 0.9), Vec3(-2.2, 0, 2.0), 0.27});
  // Wrist.
  c.push_back({Vec3(0, 0, -1.0), Vec3(0, 0, 0), 0.55});
  return capsule_union(c, 0.08, cell);
}

SurfaceMesh theta_shape(double cell) {
  const double w = 2.0, h = 1.5, r = 0.4;
  return capsule_union({{Vec3(-w, h, 0), Vec3(w, h, 0), r},
                        {Vec3(-w, -h, 0), Vec3(w, -h, 0), r},
                        {Vec3(-w, -h, 0), Vec3(-w, h, 0), r},
                        {Vec3(w, -h, 0), Vec3(w, h, 0), r},
                        {Vec3(-w, 0, 0), Vec3(w, 0, 0), r}},
                       0.08, cell);
}

}  // namespace hexsweep::shapes
