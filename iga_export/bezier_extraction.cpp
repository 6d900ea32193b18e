#include "iga_export/bezier_extraction.h"

namespace hexsweep::iga {
namespace {

using Vec4 = Eigen::Vector4d;

// Inserts knot t once into (kv, line) by Boehm's algorithm (NURBS Book A5.1 for
// one insertion), on homogeneous points.
void insert_knot(std::vector<double>& knots, int p, double t, std::vector<Vec4>& line) {
  const int n = int(line.size());
  int k = p;  // span: knots[k] <= t < knots[k+1]
  while (k + 1 < n && knots[size_t(k + 1)] <= t) ++k;
  std::vector<Vec4> out(size_t(n + 1));
  for (int i = 0; i <= k - p; ++i) out[size_t(i)] = line[size_t(i)];
  for (int i = k - p + 1; i <= k; ++i) {
    const double a = (t - knots[size_t(i)]) / (knots[size_t(i + p)] - knots[size_t(i)]);
    out[size_t(i)] = a * line[size_t(i)] + (1.0 - a) * line[size_t(i - 1)];
  }
  for (int i = k + 1; i <= n; ++i) out[size_t(i)] = line[size_t(i - 1)];
  knots.insert(knots.begin() + k + 1, t);
  line.swap(out);
}

// The knots to insert so every interior knot reaches multiplicity p (in order).
std::vector<double> insertions(const KnotVector& kv) {
  std::vector<double> todo;
  const auto& t = kv.knots;
  const int p = kv.degree, m = int(t.size());
  for (int i = p + 1; i < m - p - 1;) {
    int j = i;
    while (j + 1 < m - p - 1 && t[size_t(j + 1)] == t[size_t(i)]) ++j;
    for (int r = j - i + 1; r < p; ++r) todo.push_back(t[size_t(i)]);
    i = j + 1;
  }
  return todo;
}

}  // namespace

BezierNet bezier_extraction(const SplineVolume& v) {
  std::array<int, 3> n{{v.count(0), v.count(1), v.count(2)}};
  std::vector<Vec4> grid(size_t(n[0]) * size_t(n[1]) * size_t(n[2]));
  for (size_t r = 0; r < grid.size(); ++r) {
    const double w = v.rational() ? v.weights[Eigen::Index(r)] : 1.0;
    grid[r] << w * v.control_points.row(Eigen::Index(r)).transpose(), w;
  }
  BezierNet net;
  for (int d = 0; d < 3; ++d) {
    const KnotVector& kv = v.basis[size_t(d)];
    const int p = kv.degree;
    const std::vector<double> todo = insertions(kv);
    const int nn = n[size_t(d)] + int(todo.size());
    std::array<int, 3> m = n;
    m[size_t(d)] = nn;
    std::vector<Vec4> next(size_t(m[0]) * size_t(m[1]) * size_t(m[2]));
    // Strides of direction d in the old and the new grid.
    auto idx = [](const std::array<int, 3>& dims, int i, int j, int k) {
      return size_t(i) + size_t(dims[0]) * (size_t(j) + size_t(dims[1]) * size_t(k));
    };
    const int o1 = (d + 1) % 3, o2 = (d + 2) % 3;
    for (int a = 0; a < n[size_t(o1)]; ++a)
      for (int b = 0; b < n[size_t(o2)]; ++b) {
        std::vector<Vec4> line(size_t(n[size_t(d)]));
        int c[3];
        c[o1] = a, c[o2] = b;
        for (int s = 0; s < n[size_t(d)]; ++s) {
          c[d] = s;
          line[size_t(s)] = grid[idx(n, c[0], c[1], c[2])];
        }
        std::vector<double> knots = kv.knots;
        for (double t : todo) insert_knot(knots, p, t, line);
        for (int s = 0; s < nn; ++s) {
          c[d] = s;
          next[idx(m, c[0], c[1], c[2])] = line[size_t(s)];
        }
      }
    grid.swap(next);
    n = m;
    net.degree[size_t(d)] = p;
    net.count[size_t(d)] = nn;
    net.elements[size_t(d)] = (nn - 1) / p;
    std::vector<double>& br = net.breaks[size_t(d)];
    for (int i = p; i <= kv.size(); ++i)
      if (br.empty() || kv.knots[size_t(i)] != br.back()) br.push_back(kv.knots[size_t(i)]);
  }
  net.points.resize(Eigen::Index(grid.size()), 3);
  net.weights.resize(Eigen::Index(grid.size()));
  for (size_t r = 0; r < grid.size(); ++r) {
    net.weights[Eigen::Index(r)] = grid[r][3];
    net.points.row(Eigen::Index(r)) = (grid[r].head<3>() / grid[r][3]).transpose();
  }
  return net;
}

}  // namespace hexsweep::iga
