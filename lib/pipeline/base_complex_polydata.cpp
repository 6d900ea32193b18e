#include "pipeline/base_complex_polydata.h"

#include <cstdint>

namespace hexsweep {

VtkPolyData base_complex_polydata(const HexMesh& mesh, const BaseComplex& bc) {
  VtkPolyData p;
  std::vector<double> kind, valence, block;
  for (size_t e = 0; e < bc.singular_edges.size(); ++e) {
    p.lines.push_back({bc.singular_edges[e][0], bc.singular_edges[e][1]});
    kind.push_back(0);
    valence.push_back(bc.singular_edge_valence[e]);
    block.push_back(-1);
  }
  for (size_t b = 0; b < bc.blocks.size(); ++b) {
    const BaseComplexBlock& B = bc.blocks[b];
    const int n[3] = {B.a, B.b, B.c};
    for (int axis = 0; axis < 3; ++axis)
      for (int s = 0; s < 4; ++s) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        std::vector<std::int64_t> line;
        for (int t = 0; t <= n[axis]; ++t) {
          int ijk[3];
          ijk[axis] = t;
          ijk[a1] = (s & 1) ? n[a1] : 0;
          ijk[a2] = (s & 2) ? n[a2] : 0;
          line.push_back(B.vertex(ijk[0], ijk[1], ijk[2]));
        }
        p.lines.push_back(line);
        kind.push_back(1);
        valence.push_back(-1);
        block.push_back(double(b));
      }
  }
  // Only the mesh vertices the lines use, in order of first use: the file
  // stays proportional to the base complex, not to the mesh. The point data
  // `mesh_vertex` keeps the link to hex.vtu.
  std::vector<std::int64_t> compact(size_t(mesh.V.rows()), -1);
  std::vector<std::int64_t> used;
  for (auto& line : p.lines)
    for (std::int64_t& v : line) {
      std::int64_t& c = compact[size_t(v)];
      if (c < 0) {
        c = std::int64_t(used.size());
        used.push_back(v);
      }
      v = c;
    }
  p.points.resize(Eigen::Index(used.size()), 3);
  Eigen::MatrixXd mesh_vertex(Eigen::Index(used.size()), 1);
  for (size_t i = 0; i < used.size(); ++i) {
    p.points.row(Eigen::Index(i)) = mesh.V.row(Eigen::Index(used[i]));
    mesh_vertex(Eigen::Index(i), 0) = double(used[i]);
  }
  p.point_data.push_back({"mesh_vertex", mesh_vertex, true});
  auto column = [](const std::vector<double>& v) {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size())).eval();
  };
  p.cell_data.push_back({"kind", column(kind), true});
  p.cell_data.push_back({"valence", column(valence), true});
  p.cell_data.push_back({"block", column(block), true});
  return p;
}

}  // namespace hexsweep
