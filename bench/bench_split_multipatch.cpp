// bench_split_multipatch IN OUT PIECES: splits every patch of a multipatch into
// PIECES patches along its direction with the most knot spans (exact: knots
// inserted to multiplicity p at existing breaks, the control net cut there),
// derives the topology from coinciding corners and writes OUT (format by
// extension). Used to make many-patch models for the report's size and time
// figures (docs/report-html.md), e.g. the U-tube's 5 patches x 60 = 300.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "iga_export/multipatch_io.h"
#include "iga_export/patch_topology.h"
#include "mesh/error.h"
#include "spline/refine.h"

namespace {
using namespace hexsweep;

std::vector<double> breaks(const KnotVector& kv) {
  std::vector<double> b;
  for (int i = kv.degree; i <= kv.size(); ++i)
    if (b.empty() || kv.knots[size_t(i)] > b.back()) b.push_back(kv.knots[size_t(i)]);
  return b;
}

// Cuts v at parameter t of direction d (t an interior break): left and right patches.
std::pair<SplineVolume, SplineVolume> split(const SplineVolume& v0, int d, double t) {
  const int p = v0.basis[size_t(d)].degree;
  const int have = int(std::count(v0.basis[size_t(d)].knots.begin(), v0.basis[size_t(d)].knots.end(), t));
  const SplineVolume v = have < p ? insert_knots(v0, d, std::vector<double>(size_t(p - have), t)) : v0;
  const KnotVector& K = v.basis[size_t(d)];
  const int s = int(std::find(K.knots.begin(), K.knots.end(), t) - K.knots.begin());  // first copy of t
  KnotVector left{p, std::vector<double>(K.knots.begin(), K.knots.begin() + s + p)};
  left.knots.push_back(t);
  KnotVector right{p, {t}};
  right.knots.insert(right.knots.end(), K.knots.begin() + s, K.knots.end());
  auto part = [&](const KnotVector& kv, int first) {
    SplineVolume out = v;
    out.basis[size_t(d)] = kv;
    out.control_points.resize(Eigen::Index(out.count(0)) * out.count(1) * out.count(2), 3);
    if (v.rational()) out.weights.resize(out.control_points.rows());
    for (int k = 0; k < out.count(2); ++k)
      for (int j = 0; j < out.count(1); ++j)
        for (int i = 0; i < out.count(0); ++i) {
          int src[3] = {i, j, k};
          src[d] += first;
          out.control_points.row(out.index(i, j, k)) = v.control_points.row(v.index(src[0], src[1], src[2]));
          if (v.rational()) out.weights[out.index(i, j, k)] = v.weights[v.index(src[0], src[1], src[2])];
        }
    return out;
  };
  return {part(left, 0), part(right, s - 1)};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: bench_split_multipatch IN OUT PIECES\n";
    return 1;
  }
  try {
    const Multipatch in = read_multipatch(argv[1]);
    const int pieces = std::max(1, std::atoi(argv[3]));
    Multipatch out;
    for (const SplineVolume& v : in.patches) {
      int d = 0;
      for (int e = 1; e < 3; ++e)
        if (breaks(v.basis[size_t(e)]).size() > breaks(v.basis[size_t(d)]).size()) d = e;
      const std::vector<double> b = breaks(v.basis[size_t(d)]);
      const int spans = int(b.size()) - 1;
      const int n = std::min(pieces, spans);
      SplineVolume rest = v;
      for (int k = 1; k < n; ++k) {
        auto [left, right] = split(rest, d, b[size_t((k * spans) / n)]);
        out.patches.push_back(std::move(left));
        rest = std::move(right);
      }
      out.patches.push_back(std::move(rest));
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& v : out.patches) {
      lo = lo.cwiseMin(v.control_points.colwise().minCoeff().transpose());
      hi = hi.cwiseMax(v.control_points.colwise().maxCoeff().transpose());
    }
    const auto ids = iga::corner_ids_from_geometry(out, 1e-9 * (hi - lo).norm());
    if (!iga::topology_from_corner_ids(ids, out.interfaces, out.boundary))
      throw InternalError("split patches do not form a conforming multipatch");
    write_multipatch(argv[2], out);
    std::printf("%zu patches -> %zu patches, %zu interfaces, %zu boundary faces: %s\n", in.patches.size(),
                out.patches.size(), out.interfaces.size(), out.boundary.size(), argv[2]);
  } catch (const std::exception& e) {
    std::cerr << "bench_split_multipatch: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
