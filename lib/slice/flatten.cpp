#include "slice/flatten.h"

#include <tbb/parallel_for.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <sstream>

#include "mesh/error.h"

namespace hexsweep {
namespace {

// The triangle in its own orthonormal frame: q0 = 0, q1 on the x axis, q2 above.
struct Local {
  Vec2 q[3];
  double area;
};
Local local_frame(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, int f) {
  const Vec3 p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
  const Vec3 n = (p1 - p0).cross(p2 - p0);
  Local l;
  l.area = 0.5 * n.norm();
  const double len = (p1 - p0).norm();
  Vec3 e1 = len > 0 ? Vec3((p1 - p0) / len) : Vec3::UnitX();
  Vec3 e2 = n.norm() > 0 ? Vec3(n.normalized().cross(e1)) : Vec3::UnitY();
  l.q[0] = Vec2::Zero();
  l.q[1] = Vec2(len, 0);
  l.q[2] = Vec2((p2 - p0).dot(e1), (p2 - p0).dot(e2));
  return l;
}

inline Vec2 rot90(const Vec2& a) { return Vec2(-a.y(), a.x()); }
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

double signed_area(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F, int f) {
  const Vec2 a = uv.row(F(f, 0)), b = uv.row(F(f, 1)), c = uv.row(F(f, 2));
  return 0.5 * cross2(b - a, c - a);
}

// Two boundary vertices far apart: farthest from loop[0], then farthest from that.
std::pair<int, int> far_pair(const Eigen::MatrixX3d& V, const std::vector<int>& loop) {
  auto farthest = [&](int from) {
    int best = loop[0];
    double bd = -1;
    for (int v : loop) {
      const double d = (V.row(v) - V.row(from)).squaredNorm();
      if (d > bd) bd = d, best = v;
    }
    return best;
  };
  const int a = farthest(loop[0]);
  return {a, farthest(a)};
}

bool lscm(const SliceComponent& c, Eigen::MatrixX2d& uv) {
  const int n = int(c.V.rows()), nf = int(c.F.rows());
  const auto [pa, pb] = far_pair(c.V, c.boundary_loops[0]);
  if (pa == pb) return false;
  // Residual rows per triangle (weighted by sqrt(area)) of grad v - rot90(grad u);
  // unknowns [u_0..u_{n-1}, v_0..v_{n-1}].
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(size_t(nf) * 12);
  int row = 0;
  for (int f = 0; f < nf; ++f) {
    const Local l = local_frame(c.V, c.F, f);
    if (!(l.area > 0)) continue;  // a zero-area triangle carries no conformal energy
    const double w = std::sqrt(l.area);
    for (int j = 0; j < 3; ++j) {
      const Vec2 g = rot90(l.q[(j + 2) % 3] - l.q[(j + 1) % 3]) / (2 * l.area);
      const int vj = c.F(f, j);
      trip.emplace_back(row, vj, w * g.y());
      trip.emplace_back(row, n + vj, w * g.x());
      trip.emplace_back(row + 1, vj, -w * g.x());
      trip.emplace_back(row + 1, n + vj, w * g.y());
    }
    row += 2;
  }
  Eigen::SparseMatrix<double> A(row, 2 * n);
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::VectorXd fixed_val = Eigen::VectorXd::Zero(2 * n);
  std::vector<int> index(2 * n, -1);
  const double d = (c.V.row(pa) - c.V.row(pb)).norm();
  fixed_val(pb) = d;  // u of pb; all other pinned values are 0
  std::vector<char> fixed(2 * n, 0);
  fixed[pa] = fixed[n + pa] = fixed[pb] = fixed[n + pb] = 1;
  int nfree = 0;
  for (int i = 0; i < 2 * n; ++i)
    if (!fixed[i]) index[i] = nfree++;
  const Eigen::SparseMatrix<double> M = A.transpose() * A;
  std::vector<Eigen::Triplet<double>> mt;
  mt.reserve(M.nonZeros());
  Eigen::VectorXd b = Eigen::VectorXd::Zero(nfree);
  for (int col = 0; col < M.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(M, col); it; ++it) {
      const int i = index[it.row()];
      if (i < 0) continue;
      const int j = index[it.col()];
      if (j >= 0) mt.emplace_back(i, j, it.value());
      else b(i) -= it.value() * fixed_val(it.col());
    }
  Eigen::SparseMatrix<double> K(nfree, nfree);
  K.setFromTriplets(mt.begin(), mt.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success) return false;
  const Eigen::VectorXd x = solver.solve(b);
  if (solver.info() != Eigen::Success || !x.allFinite()) return false;
  uv.resize(n, 2);
  for (int v = 0; v < n; ++v)
    for (int k = 0; k < 2; ++k) {
      const int i = k * n + v;
      uv(v, k) = index[i] >= 0 ? x(index[i]) : fixed_val(i);
    }
  return true;
}

// Boundary on a circle of the loop's perimeter by arc length; interior by
// mean-value weights (or uniform weights), solved with SparseLU.
bool tutte(const SliceComponent& c, bool mean_value, Eigen::MatrixX2d& uv) {
  const int n = int(c.V.rows());
  const std::vector<int>& loop = c.boundary_loops[0];
  std::vector<double> arc(loop.size() + 1, 0);
  for (size_t i = 0; i < loop.size(); ++i)
    arc[i + 1] = arc[i] + (c.V.row(loop[i]) - c.V.row(loop[(i + 1) % loop.size()])).norm();
  const double perimeter = arc.back();
  if (!(perimeter > 0)) return false;
  const double radius = perimeter / (2 * M_PI);
  std::vector<int> index(n, -1);
  uv.setZero(n, 2);
  std::vector<char> on_boundary(n, 0);
  for (size_t i = 0; i < loop.size(); ++i) {
    const double a = 2 * M_PI * arc[i] / perimeter;
    uv.row(loop[i]) = Vec2(radius * std::cos(a), radius * std::sin(a));  // counter-clockwise
    on_boundary[loop[i]] = 1;
  }
  int nfree = 0;
  for (int v = 0; v < n; ++v)
    if (!on_boundary[v]) index[v] = nfree++;
  if (nfree == 0) return true;
  // Row i: sum_j w_ij (x_i - x_j) = 0. Mean-value weight of edge ij seen from
  // triangle (i, j, l): tan(theta_i / 2) / |x_j - x_i| (Floater 2003), always
  // positive, clamped so degenerate triangles stay finite.
  std::vector<Eigen::Triplet<double>> mat;
  Eigen::MatrixX2d rhs = Eigen::MatrixX2d::Zero(nfree, 2);
  for (int f = 0; f < c.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int i = c.F(f, k), j = c.F(f, (k + 1) % 3), l = c.F(f, (k + 2) % 3);
      if (index[i] < 0) continue;
      double wj = 0.5, wl = 0.5;  // uniform: each interior edge is seen from two triangles
      if (mean_value) {
        const Vec3 a = c.V.row(j) - c.V.row(i), b = c.V.row(l) - c.V.row(i);
        const double la = a.norm(), lb = b.norm();
        const double theta = std::atan2(a.cross(b).norm(), a.dot(b));
        const double th = std::tan(std::min(theta, M_PI - 1e-6) / 2);
        wj = std::min(std::max(la > 0 ? th / la : 1e12, 1e-12), 1e12);
        wl = std::min(std::max(lb > 0 ? th / lb : 1e12, 1e-12), 1e12);
      }
      for (const auto& [w, o] : {std::pair<double, int>{wj, j}, std::pair<double, int>{wl, l}}) {
        mat.emplace_back(index[i], index[i], w);
        if (index[o] >= 0) mat.emplace_back(index[i], index[o], -w);
        else rhs.row(index[i]) += w * uv.row(o);
      }
    }
  Eigen::SparseMatrix<double> A(nfree, nfree);
  A.setFromTriplets(mat.begin(), mat.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if (lu.info() != Eigen::Success) return false;
  const Eigen::MatrixX2d x = lu.solve(rhs);
  if (lu.info() != Eigen::Success || !x.allFinite()) return false;
  for (int v = 0; v < n; ++v)
    if (index[v] >= 0) uv.row(v) = x.row(index[v]);
  return true;
}

bool segments_cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a);
  const double d3 = cross2(d - c, a - c), d4 = cross2(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  auto on = [](const Vec2& p, const Vec2& q, const Vec2& r, double o) {  // r on segment pq, collinear
    return o == 0 && std::min(p.x(), q.x()) <= r.x() && r.x() <= std::max(p.x(), q.x()) &&
           std::min(p.y(), q.y()) <= r.y() && r.y() <= std::max(p.y(), q.y());
  };
  return on(a, b, c, d1) || on(a, b, d, d2) || on(c, d, a, d3) || on(c, d, b, d4);
}

}  // namespace

bool is_bijective(const Eigen::MatrixX2d& uv, const Eigen::MatrixX3i& F, const std::vector<int>& loop) {
  if (uv.rows() == 0 || !uv.allFinite()) return false;
  for (int f = 0; f < F.rows(); ++f)
    if (!(signed_area(uv, F, f) > 0)) return false;
  const int m = int(loop.size());
  if (m < 3) return false;
  // Sort edges by their x-range and sweep, so the test is near-linear in practice.
  std::vector<std::pair<double, int>> order(m);
  for (int i = 0; i < m; ++i)
    order[i] = {std::min(uv(loop[i], 0), uv(loop[(i + 1) % m], 0)), i};
  std::sort(order.begin(), order.end());
  for (int a = 0; a < m; ++a) {
    const int i = order[a].second;
    const Vec2 p = uv.row(loop[i]), q = uv.row(loop[(i + 1) % m]);
    const double xmax = std::max(p.x(), q.x());
    for (int b = a + 1; b < m && order[b].first <= xmax; ++b) {
      const int j = order[b].second;
      if (j == (i + 1) % m || i == (j + 1) % m) continue;  // adjacent edges share a vertex
      if (segments_cross(p, q, uv.row(loop[j]), uv.row(loop[(j + 1) % m]))) return false;
    }
  }
  return true;
}

void flattening_distortion(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, const Eigen::MatrixX2d& uv,
                           double& area, double& angle) {
  double a3 = 0, a2 = 0;
  std::vector<double> s3(F.rows()), s2(F.rows());
  for (int f = 0; f < F.rows(); ++f) {
    s3[f] = local_frame(V, F, f).area;
    s2[f] = signed_area(uv, F, f);
    a3 += s3[f];
    a2 += s2[f];
  }
  area = 1;
  double wsum = 0, acc = 0;
  for (int f = 0; f < F.rows(); ++f) {
    if (!(s3[f] > 0) || !(s2[f] > 0)) continue;
    const double r = (s2[f] / a2) / (s3[f] / a3);
    area = std::max(area, std::max(r, 1 / r));
    const Local l = local_frame(V, F, f);
    Eigen::Matrix2d Q, W;
    Q << l.q[1] - l.q[0], l.q[2] - l.q[0];
    const Vec2 w0 = uv.row(F(f, 0));
    W << Vec2(uv.row(F(f, 1))) - w0, Vec2(uv.row(F(f, 2))) - w0;
    const Eigen::Matrix2d J = W * Q.inverse();
    const Eigen::Vector2d sv = Eigen::JacobiSVD<Eigen::Matrix2d>(J).singularValues();
    if (!(sv(1) > 0)) continue;
    acc += s3[f] * sv(0) / sv(1);
    wsum += s3[f];
  }
  angle = wsum > 0 ? acc / wsum : 0;
}

void flatten_component(SliceComponent& c, FlattenMethod method) {
  c.uv.resize(0, 2);
  c.flattening = "none";
  c.area_distortion = c.angle_distortion = 0;
  if (!c.is_disk) return;
  const std::vector<int>& loop = c.boundary_loops[0];
  Eigen::MatrixX2d uv;
  auto orient = [&](Eigen::MatrixX2d& m) {
    double total = 0;
    for (int f = 0; f < c.F.rows(); ++f) total += signed_area(m, c.F, f);
    if (total < 0) m.col(1) *= -1;
  };
  if (method == FlattenMethod::lscm && lscm(c, uv)) {
    orient(uv);
    if (is_bijective(uv, c.F, loop)) c.flattening = "lscm";
  }
  if (c.flattening == "none" && tutte(c, true, uv) && is_bijective(uv, c.F, loop)) c.flattening = "tutte";
  if (c.flattening == "none" && tutte(c, false, uv) && is_bijective(uv, c.F, loop)) c.flattening = "tutte";
  if (c.flattening == "none") {
    std::ostringstream msg;
    msg << "flattening slice " << c.level << " (u = " << c.value << ") component " << c.component
        << ": no bijective map found (LSCM, mean-value and Tutte all fold; degenerate slice triangles?)";
    throw InternalError(msg.str());
  }
  c.uv = uv;
  flattening_distortion(c.V, c.F, c.uv, c.area_distortion, c.angle_distortion);
}

void flatten_level_sets(std::vector<LevelSet>& levels, FlattenMethod method) {
  std::vector<SliceComponent*> all;
  for (auto& ls : levels)
    for (auto& c : ls.components) all.push_back(&c);
  tbb::parallel_for(size_t(0), all.size(), [&](size_t i) { flatten_component(*all[i], method); });
}

UvLocation locate_uv(const SliceComponent& c, const Vec2& p) {
  UvLocation best;
  double best_min = -std::numeric_limits<double>::infinity();
  for (int f = 0; f < c.F.rows(); ++f) {
    const Vec2 a = c.uv.row(c.F(f, 0)), b = c.uv.row(c.F(f, 1)), d = c.uv.row(c.F(f, 2));
    const double area = cross2(b - a, d - a);
    if (!(area > 0)) continue;
    const Vec3 l(cross2(b - p, d - p) / area, cross2(d - p, a - p) / area, cross2(a - p, b - p) / area);
    const double m = l.minCoeff();
    if (m > best_min) best_min = m, best.triangle = f, best.barycentric = l;
  }
  // Accept points on edges up to rounding; otherwise p is outside the slice.
  if (best_min < -1e-9) best.triangle = -1;
  return best;
}

Vec3 uv_to_3d(const SliceComponent& c, const UvLocation& loc) {
  Vec3 x = Vec3::Zero();
  for (int k = 0; k < 3; ++k) x += loc.barycentric(k) * Vec3(c.V.row(c.F(loc.triangle, k)));
  return x;
}

}  // namespace hexsweep
