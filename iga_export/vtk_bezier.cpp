#include "iga_export/vtk_bezier.h"

#include <sstream>

#include "iga_export/text_scan.h"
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

std::string vtk_bezier_string(const Multipatch& mp) {
  using iga::format_double;
  std::ostringstream pts, wts, det, conn, offs, types, degs, pid;
  long long point_base = 0, cells = 0, offset = 0;
  for (size_t p = 0; p < mp.patches.size(); ++p) {
    const SplineVolume& v = mp.patches[p];
    // The refined net is every element's Bezier net, boundary points shared.
    const SplineVolume net = bezier_refinement(v);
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
    for (int k = 0; k < count[2]; ++k)
      for (int j = 0; j < count[1]; ++j)
        for (int i = 0; i < count[0]; ++i) {
          const Eigen::Index r = net.index(i, j, k);
          pts << format_double(net.control_points(r, 0)) << " " << format_double(net.control_points(r, 1)) << " "
              << format_double(net.control_points(r, 2)) << "\n";
          wts << format_double(net.rational() ? net.weights[r] : 1.0) << "\n";
          Eigen::Matrix3d J;
          evaluate_jacobian(v, Vec3(par[0][size_t(i)], par[1][size_t(j)], par[2][size_t(k)]), J);
          det << format_double(J.determinant()) << "\n";
        }
    const int P = net.basis[0].degree, Q = net.basis[1].degree, R = net.basis[2].degree;
    std::vector<long long> local(size_t((P + 1) * (Q + 1) * (R + 1)));
    for (int e2 = 0; e2 < elements[2]; ++e2)
      for (int e1 = 0; e1 < elements[1]; ++e1)
        for (int e0 = 0; e0 < elements[0]; ++e0) {
          for (int c = 0; c <= R; ++c)
            for (int b = 0; b <= Q; ++b)
              for (int a = 0; a <= P; ++a)
                local[size_t(vtk_hex_point_index(a, b, c, P, Q, R))] = point_base + net.index(e0 * P + a, e1 * Q + b, e2 * R + c);
          for (size_t m = 0; m < local.size(); ++m) conn << (m ? " " : "") << local[m];
          conn << "\n";
          offset += (long long)local.size();
          offs << offset << "\n";
          types << "79\n";
          degs << P << " " << Q << " " << R << "\n";
          pid << p << "\n";
          ++cells;
        }
    point_base += net.control_points.rows();
  }
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"2.2\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << point_base << "\" NumberOfCells=\"" << cells << "\">\n"
      << "      <PointData RationalWeights=\"RationalWeights\">\n"
      << "        <DataArray type=\"Float64\" Name=\"RationalWeights\" format=\"ascii\">\n" << wts.str()
      << "        </DataArray>\n"
      << "        <DataArray type=\"Float64\" Name=\"DetJ\" format=\"ascii\">\n" << det.str() << "        </DataArray>\n"
      << "      </PointData>\n"
      << "      <CellData HigherOrderDegrees=\"HigherOrderDegrees\">\n"
      << "        <DataArray type=\"Int32\" Name=\"HigherOrderDegrees\" NumberOfComponents=\"3\" format=\"ascii\">\n"
      << degs.str() << "        </DataArray>\n"
      << "        <DataArray type=\"Int32\" Name=\"PatchId\" format=\"ascii\">\n" << pid.str() << "        </DataArray>\n"
      << "      </CellData>\n"
      << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n" << pts.str()
      << "        </DataArray>\n"
      << "      </Points>\n"
      << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n" << conn.str() << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n" << offs.str() << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n" << types.str() << "        </DataArray>\n"
      << "      </Cells>\n"
      << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  return out.str();
}

void write_vtk_bezier_file(const std::string& path, const Multipatch& mp) {
  iga::check_multipatch_for_output(path, mp);
  const std::string text = vtk_bezier_string(mp);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace hexsweep
