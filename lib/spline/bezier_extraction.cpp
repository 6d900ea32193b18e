#include "spline/bezier_extraction.h"

#include "spline/knot_vector.h"
#include "spline/refine.h"

namespace hexsweep {

SplineVolume bezier_refinement(const SplineVolume& volume) {
  SplineVolume v = volume;
  for (int d = 0; d < 3; ++d) {
    const KnotVector& kv = v.basis[size_t(d)];
    const std::vector<double> br = breaks(kv);
    std::vector<double> ins;
    for (size_t e = 1; e + 1 < br.size(); ++e) {
      const double t = br[e];
      int mult = 0;
      for (double k : kv.knots) mult += (k == t);
      for (int r = mult; r < kv.degree; ++r) ins.push_back(t);
    }
    if (!ins.empty()) v = insert_knots(v, d, ins);
  }
  return v;
}

std::vector<BezierElement> extract_bezier_elements(const SplineVolume& volume) {
  const SplineVolume v = bezier_refinement(volume);
  std::vector<double> br[3];
  for (int d = 0; d < 3; ++d) br[d] = breaks(volume.basis[size_t(d)]);
  const int p[3] = {v.basis[0].degree, v.basis[1].degree, v.basis[2].degree};
  const int ne[3] = {int(br[0].size()) - 1, int(br[1].size()) - 1, int(br[2].size()) - 1};
  std::vector<BezierElement> out(static_cast<size_t>(ne[0]) * size_t(ne[1]) * size_t(ne[2]));
  for (int e2 = 0; e2 < ne[2]; ++e2)
    for (int e1 = 0; e1 < ne[1]; ++e1)
      for (int e0 = 0; e0 < ne[0]; ++e0) {
        BezierElement& el = out[size_t(e0 + ne[0] * (e1 + ne[1] * e2))];
        el.degree = {p[0], p[1], p[2]};
        el.element = {e0, e1, e2};
        const int e[3] = {e0, e1, e2};
        for (int d = 0; d < 3; ++d) {
          el.lo[size_t(d)] = br[d][size_t(e[d])];
          el.hi[size_t(d)] = br[d][size_t(e[d] + 1)];
        }
        const int cnt = (p[0] + 1) * (p[1] + 1) * (p[2] + 1);
        el.net.resize(cnt, 3);
        if (v.rational()) el.weights.resize(cnt);
        for (int k = 0; k <= p[2]; ++k)
          for (int j = 0; j <= p[1]; ++j)
            for (int i = 0; i <= p[0]; ++i) {
              const int src = v.index(e0 * p[0] + i, e1 * p[1] + j, e2 * p[2] + k);
              el.net.row(el.index(i, j, k)) = v.control_points.row(src);
              if (v.rational()) el.weights[el.index(i, j, k)] = v.weights[src];
            }
      }
  return out;
}

namespace {
void bernstein_values(int p, double s, std::vector<double>& B) {
  B.assign(size_t(p + 1), 0.0);
  B[0] = 1.0;
  for (int j = 1; j <= p; ++j) {
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double t = B[size_t(r)];
      B[size_t(r)] = saved + (1.0 - s) * t;
      saved = s * t;
    }
    B[size_t(j)] = saved;
  }
}
}  // namespace

Vec3 evaluate_bezier(const BezierElement& el, const Vec3& s) {
  std::vector<double> B[3];
  for (int d = 0; d < 3; ++d) bernstein_values(el.degree[size_t(d)], s[d], B[d]);
  Vec3 x = Vec3::Zero();
  double w = 0;
  for (int k = 0; k <= el.degree[2]; ++k)
    for (int j = 0; j <= el.degree[1]; ++j)
      for (int i = 0; i <= el.degree[0]; ++i) {
        const int id = el.index(i, j, k);
        const double b = B[0][size_t(i)] * B[1][size_t(j)] * B[2][size_t(k)] *
                         (el.weights.size() ? el.weights[id] : 1.0);
        x += b * el.net.row(id).transpose();
        w += b;
      }
  return x / w;
}

}  // namespace hexsweep
