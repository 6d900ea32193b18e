#include "iga_export/vtk_bezier.h"

#include <tbb/parallel_for.h>

#include <algorithm>

#include "iga_export/volume_check.h"
#include "mesh/atomic_file.h"
#include "spline/bezier_extraction.h"
#include "spline/knot_vector.h"
#include "spline/spline_eval.h"

namespace hexsweep {

int vtk_hex_point_index(int i, int j, int k, int p, int q, int r) {
  const bool ib = i == 0 || i == p, jb = j == 0 || j == q, kb = k == 0 || k == r;
  const int nb = int(ib) + int(jb) + int(kb);
  if (nb == 3) return (i ? (j ? 2 : 1) : (j ? 3 : 0)) + (k ? 4 : 0);  // corners
  int offset = 8;
  if (nb == 2) {  // edge interiors
    if (!ib) return (i - 1) + (j ? p + q - 2 : 0) + (k ? 2 * (p + q - 2) : 0) + offset;
    if (!jb) return (j - 1) + (i ? p - 1 : 2 * (p - 1) + q - 1) + (k ? 2 * (p + q - 2) : 0) + offset;
    offset += 4 * (p - 1) + 4 * (q - 1);
    return (k - 1) + (r - 1) * (i ? (j ? 2 : 1) : (j ? 3 : 0)) + offset;
  }
  offset += 4 * (p + q + r - 3);
  if (nb == 1) {  // face interiors
    if (ib) return (j - 1) + (q - 1) * (k - 1) + (i ? (q - 1) * (r - 1) : 0) + offset;
    offset += 2 * (q - 1) * (r - 1);
    if (jb) return (i - 1) + (p - 1) * (k - 1) + (j ? (p - 1) * (r - 1) : 0) + offset;
    offset += 2 * (p - 1) * (r - 1);
    return (i - 1) + (p - 1) * (j - 1) + (k ? (p - 1) * (q - 1) : 0) + offset;
  }
  offset += 2 * ((q - 1) * (r - 1) + (p - 1) * (r - 1) + (p - 1) * (q - 1));
  return offset + (i - 1) + (p - 1) * ((j - 1) + (q - 1) * (k - 1));
}

VtkUnstructuredGrid vtk_bezier_grid(const Multipatch& mp) {
  VtkUnstructuredGrid g;
  g.version = "2.2";  // VTK >= 9.1 node order of higher-order hexahedra
  g.point_data_attributes = {{"RationalWeights", "RationalWeights"}};
  g.cell_data_attributes = {{"HigherOrderDegrees", "HigherOrderDegrees"}};
  // One refined net per patch: every element's Bezier net, boundary points shared.
  std::vector<SplineVolume> nets(mp.patches.size());
  tbb::parallel_for(size_t(0), mp.patches.size(), [&](size_t p) { nets[p] = bezier_refinement(mp.patches[p]); });
  Eigen::Index points = 0;
  size_t cells = 0;
  for (size_t p = 0; p < nets.size(); ++p) {
    points += nets[p].control_points.rows();
    size_t e = 1;
    for (int d = 0; d < 3; ++d) e *= breaks(mp.patches[p].basis[size_t(d)]).size() - 1;
    cells += e;
  }
  g.points.resize(points, 3);
  Eigen::MatrixXd weights(points, 1), det(points, 1), degrees(Eigen::Index(cells), 3), patch_id(Eigen::Index(cells), 1);
  g.offsets.reserve(cells);
  size_t corners = 0;  // connectivity length, reserved: no regrowth copies of ~70 MB at 1M hexes
  for (size_t p = 0; p < nets.size(); ++p) {
    size_t e = 1, n = 1;
    for (int d = 0; d < 3; ++d) {
      e *= breaks(mp.patches[p].basis[size_t(d)]).size() - 1;
      n *= size_t(nets[p].basis[size_t(d)].degree + 1);
    }
    corners += e * n;
  }
  g.connectivity.reserve(corners);
  g.types.assign(cells, vtk_bezier_hexahedron);
  Eigen::Index point_base = 0, cell = 0;
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    const SplineVolume& net = nets[p];
    std::array<int, 3> elements, count;
    // Parameter of each refined point: element start + local lattice fraction.
    std::array<std::vector<double>, 3> par;
    for (int d = 0; d < 3; ++d) {
      const int deg = net.basis[size_t(d)].degree;
      const std::vector<double> br = breaks(v.basis[size_t(d)]);
      elements[size_t(d)] = int(br.size()) - 1;
      count[size_t(d)] = net.count(d);
      for (int s = 0; s < count[size_t(d)]; ++s) {
        const int e = std::min(s / deg, elements[size_t(d)] - 1);
        const double a = br[size_t(e)], b = br[size_t(e + 1)];
        par[size_t(d)].push_back(a + (b - a) * double(s - e * deg) / deg);
      }
    }
    // det J at every net point: the basis per direction tabulated once, the
    // evaluations independent, parallel over layers.
    std::array<std::vector<BasisAt>, 3> basis;
    for (int d = 0; d < 3; ++d)
      for (double t : par[size_t(d)]) basis[size_t(d)].push_back(basis_at(v.basis[size_t(d)], t));
    // The net's points in its own order (index(i, j, k)), one block per patch.
    const Eigen::Index n = net.control_points.rows();
    g.points.middleRows(point_base, n) = net.control_points;
    if (net.rational())
      weights.middleRows(point_base, n) = net.weights;
    else
      weights.middleRows(point_base, n).setOnes();
    evaluate_jacobian_grid(v, basis, [&](int i, int j, int k, const Eigen::Matrix3d& J) {
      // 0 instead of -0: the same bytes for the same geometry.
      const double dj = J.determinant();
      det(point_base + net.index(i, j, k), 0) = dj == 0 ? 0.0 : dj;
    });
    const int P = net.basis[0].degree, Q = net.basis[1].degree, R = net.basis[2].degree;
    // VTK's node order, once per patch: local[vtk index] = lattice offset in the net.
    std::vector<std::int64_t> order(size_t((P + 1) * (Q + 1) * (R + 1)));
    for (int c = 0; c <= R; ++c)
      for (int b = 0; b <= Q; ++b)
        for (int a = 0; a <= P; ++a)
          order[size_t(vtk_hex_point_index(a, b, c, P, Q, R))] = net.index(a, b, c);
    std::vector<std::int64_t> local(order.size());
    for (int e2 = 0; e2 < elements[2]; ++e2)
      for (int e1 = 0; e1 < elements[1]; ++e1)
        for (int e0 = 0; e0 < elements[0]; ++e0) {
          const std::int64_t first = point_base + net.index(e0 * P, e1 * Q, e2 * R);
          for (size_t n = 0; n < order.size(); ++n) local[n] = first + order[n];
          g.connectivity.insert(g.connectivity.end(), local.begin(), local.end());
          g.offsets.push_back(std::int64_t(g.connectivity.size()));
          degrees.row(cell) << P, Q, R;
          patch_id(cell, 0) = double(p);
          ++cell;
        }
    point_base += net.control_points.rows();
  }
  // Moved in one by one (an initializer list would copy the arrays).
  g.point_data.resize(2);
  g.point_data[0] = {"RationalWeights", std::move(weights), false};
  g.point_data[1] = {"DetJ", std::move(det), false};
  g.cell_data.resize(2);
  g.cell_data[0] = {"HigherOrderDegrees", std::move(degrees), true};
  g.cell_data[1] = {"PatchId", std::move(patch_id), true};
  return g;
}

void write_vtk_bezier_file(const std::string& path, const Multipatch& mp, VtkEncoding encoding) {
  iga::check_multipatch_for_output(path, mp);
  write_vtu(path, vtk_bezier_grid(mp), encoding);
}

}  // namespace hexsweep
