#include "report/report_spline.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "spline/spline_eval.h"

namespace hexsweep {
namespace {

// Rounds positions to a fine grid so points evaluated twice (shared face or
// patch corners) get one key.
struct PointKey {
  double cell;
  std::array<long long, 3> operator()(const Vec3& p) const {
    return {std::llround(p.x() / cell), std::llround(p.y() / cell), std::llround(p.z() / cell)};
  }
};

double diagonal_of(const Multipatch& mp) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& v : mp.patches) {
    if (v.control_points.rows() == 0) continue;
    lo = lo.cwiseMin(v.control_points.colwise().minCoeff().transpose());
    hi = hi.cwiseMax(v.control_points.colwise().maxCoeff().transpose());
  }
  return (hi.array() >= lo.array()).all() ? (hi - lo).norm() : 1.0;
}

// Normalized parameter t in [0,1]^3 on side `side` at face coordinates (a, b).
Vec3 face_parameter(int side, double a, double b) {
  const int d = side_direction(side);
  Vec3 t;
  t[d] = side_is_max(side) ? 1.0 : 0.0;
  t[(d + 1) % 3] = a;
  t[(d + 2) % 3] = b;
  return t;
}

double scaled_jacobian_at(const SplineVolume& v, const Vec3& uvw) {
  Eigen::Matrix3d J;
  evaluate_jacobian(v, uvw, J);
  const double n = J.col(0).norm() * J.col(1).norm() * J.col(2).norm();
  return n > 0 ? J.determinant() / n : -1.0;
}

// The 12 edges of the unit cube as (fixed direction values, running direction).
struct CubeEdge {
  int run;      // direction the edge runs along
  double s, t;  // values of the other two directions ((run+1)%3, (run+2)%3)
};
std::array<CubeEdge, 12> cube_edges() {
  std::array<CubeEdge, 12> e{};
  int k = 0;
  for (int run = 0; run < 3; ++run)
    for (double s : {0.0, 1.0})
      for (double t : {0.0, 1.0}) e[size_t(k++)] = {run, s, t};
  return e;
}
Vec3 edge_parameter(const CubeEdge& e, double x) {
  Vec3 t;
  t[e.run] = x;
  t[(e.run + 1) % 3] = e.s;
  t[(e.run + 2) % 3] = e.t;
  return t;
}
// The two sides of the cube containing an edge.
std::array<int, 2> edge_sides(const CubeEdge& e) {
  const int d1 = (e.run + 1) % 3, d2 = (e.run + 2) % 3;
  return {2 * d1 + (e.s > 0.5), 2 * d2 + (e.t > 0.5)};
}

}  // namespace

ReportPictures report_pictures_from_multipatch(const Multipatch& mp, int max_quads) {
  ReportPictures pic;
  pic.block_label = "patch";
  pic.value_name = "scaled Jacobian (on the faces)";
  const bool topology = !mp.boundary.empty() || !mp.interfaces.empty();
  std::vector<std::pair<int, int>> faces;  // (patch, side)
  if (topology) {
    for (const PatchBoundary& b : mp.boundary) faces.push_back({b.patch, b.side});
  } else {
    for (int p = 0; p < int(mp.patches.size()); ++p)
      for (int s = 0; s < 6; ++s) faces.push_back({p, s});
  }
  const int n =
      std::clamp(int(std::floor(std::sqrt(double(max_quads) / std::max<size_t>(1, faces.size())))), 2, 24);
  const PointKey key{1e-9 * diagonal_of(mp)};
  std::map<std::array<long long, 3>, int> weld;
  std::vector<Vec3> points;
  auto vertex = [&](const Vec3& x) {
    auto [it, inserted] = weld.emplace(key(x), int(points.size()));
    if (inserted) points.push_back(x);
    return it->second;
  };
  std::vector<std::array<int, 4>> quads;
  std::vector<int> block;
  std::vector<double> value;
  for (const auto& [p, side] : faces) {
    if (p < 0 || p >= int(mp.patches.size()) || side < 0 || side > 5) continue;
    const SplineVolume& v = mp.patches[size_t(p)];
    Eigen::Matrix3d J;
    evaluate_jacobian(v, domain_point(v, face_parameter(side, 0.5, 0.5)), J);
    const bool left_handed = J.determinant() < 0;
    std::vector<int> grid(size_t((n + 1) * (n + 1)));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        grid[size_t(i + (n + 1) * j)] =
            vertex(evaluate(v, domain_point(v, face_parameter(side, double(i) / n, double(j) / n))));
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        std::array<int, 4> q = {grid[size_t(i + (n + 1) * j)], grid[size_t(i + 1 + (n + 1) * j)],
                                grid[size_t(i + 1 + (n + 1) * (j + 1))], grid[size_t(i + (n + 1) * (j + 1))]};
        // (a, b, normal direction) is cyclic, so a x b points along +normal: outwards on a max
        // side of a right-handed patch; a left-handed one (det J < 0) flips it again.
        if (!side_is_max(side) != left_handed) std::swap(q[1], q[3]);
        quads.push_back(q);
        block.push_back(p);
        value.push_back(
            scaled_jacobian_at(v, domain_point(v, face_parameter(side, (i + 0.5) / n, (j + 0.5) / n))));
      }
  }
  pic.V.resize(Eigen::Index(points.size()), 3);
  for (size_t i = 0; i < points.size(); ++i) pic.V.row(Eigen::Index(i)) = points[i].transpose();
  pic.quads.resize(Eigen::Index(quads.size()), 4);
  pic.quad_block.resize(Eigen::Index(quads.size()));
  pic.quad_value.resize(Eigen::Index(quads.size()));
  for (size_t q = 0; q < quads.size(); ++q) {
    for (int k = 0; k < 4; ++k) pic.quads(Eigen::Index(q), k) = quads[q][size_t(k)];
    pic.quad_block(Eigen::Index(q)) = block[q];
    pic.quad_value(Eigen::Index(q)) = value[q];
  }

  // Patch edges: one polyline per distinct edge; valence = patches sharing it.
  std::set<std::pair<int, int>> outer(faces.begin(), faces.end());
  struct EdgeInfo {
    Eigen::MatrixX3d line;
    int valence = 0;
    bool boundary = false;
  };
  std::map<std::array<long long, 9>, EdgeInfo> edges;
  constexpr int kEdgeSamples = 16;
  for (int p = 0; p < int(mp.patches.size()); ++p) {
    const SplineVolume& v = mp.patches[size_t(p)];
    for (const CubeEdge& e : cube_edges()) {
      Eigen::MatrixX3d line(kEdgeSamples + 1, 3);
      for (int i = 0; i <= kEdgeSamples; ++i)
        line.row(i) = evaluate(v, domain_point(v, edge_parameter(e, double(i) / kEdgeSamples))).transpose();
      auto a = key(line.row(0).transpose()), b = key(line.row(kEdgeSamples).transpose());
      if (b < a) std::swap(a, b);
      const auto m = key(line.row(kEdgeSamples / 2).transpose());
      const std::array<long long, 9> k = {a[0], a[1], a[2], b[0], b[1], b[2], m[0], m[1], m[2]};
      EdgeInfo& info = edges[k];
      if (info.valence++ == 0) info.line = line;
      for (int s : edge_sides(e)) info.boundary = info.boundary || outer.count({p, s}) > 0;
    }
  }
  for (const auto& [k, info] : edges) {
    pic.block_edges.push_back(info.line);
    if (topology && info.valence != (info.boundary ? 2 : 4)) pic.singular_edges.push_back(info.line);
  }
  return pic;
}

WorstPoint worst_point_at(const SplineVolume& v, const Vec3& parameter, double value,
                          const std::string& what) {
  WorstPoint w;
  w.what = what;
  const Vec3 x = evaluate(v, parameter);
  for (int k = 0; k < 3; ++k) w.parameter[size_t(k)] = parameter[k], w.position[size_t(k)] = x[k];
  w.value = value;
  return w;
}

WorstPoint min_det_point(const SplineVolume& v, int n) {
  double best = std::numeric_limits<double>::infinity();
  Vec3 at = domain_point(v, Vec3::Zero());
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 uvw = domain_point(v, Vec3(i, j, k) / n);
        Eigen::Matrix3d J;
        evaluate_jacobian(v, uvw, J);
        const double d = J.determinant();
        if (d < best) best = d, at = uvw;
      }
  return worst_point_at(v, at, best, "min det J sampled (" + std::to_string(n + 1) + "^3 points)");
}

void add_worst_points(const Multipatch& mp, PatchesReport& patches) {
  for (PatchEntry& e : patches.per_patch) {
    if (e.status == "certified" || e.id < 0 || e.id >= int(mp.patches.size())) continue;
    const SplineVolume& v = mp.patches[size_t(e.id)];
    const bool witness = e.id < int(mp.quality.size()) && mp.quality[size_t(e.id)].status == "negative";
    if (witness) {
      Eigen::Matrix3d J;
      evaluate_jacobian(v, mp.quality[size_t(e.id)].negative_point, J);
      e.worst_point =
          worst_point_at(v, mp.quality[size_t(e.id)].negative_point, J.determinant(), "det J <= 0 (witness)");
    } else {
      e.worst_point = min_det_point(v);
    }
  }
}

}  // namespace hexsweep
