#include "skeleton2d/layout_vtp.h"

#include "io/vtk_writer.h"
#include "skeleton2d/uv_locator.h"

namespace hexsweep {
namespace {

VtkArray array(const std::string& name, const std::vector<double>& v, bool integer) {
  VtkArray a;
  a.name = name;
  a.integer = integer;
  a.values = Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()));
  return a;
}

}  // namespace

void write_layouts_vtp(const std::string& dir, const std::vector<SliceLayout>& layouts,
                       const LayoutStats* stats, const std::vector<SliceComponent>* slices,
                       const std::string& corners_file) {
  for (size_t s = 0; s < layouts.size(); ++s) {
    const SliceLayout& L = layouts[s];
    const LayoutTopology T = layout_topology(L.resolution);
    VtkPolyData pd;
    std::vector<Vec3> pts;
    for (int v = 0; v < L.V.rows(); ++v) pts.push_back(L.V.row(v).transpose());
    std::vector<double> kind, patch, corner;
    for (int c = 0; c < 4; ++c) {
      pd.verts.push_back({T.boundary_corner[size_t(c)]});
      kind.push_back(0), patch.push_back(-1), corner.push_back(c);
    }
    for (int c = 0; c < 4; ++c) {
      pd.verts.push_back({T.inner_corner[size_t(c)]});
      kind.push_back(1), patch.push_back(-1), corner.push_back(c);
    }
    Eigen::MatrixX2d uv = L.uv;
    if (stats && slices && s < stats->medial.size() && s < slices->size() && stats->medial[s].centre.rows() > 0) {
      const MedialAxis& m = stats->medial[s];
      const UvLocator loc((*slices)[s]);
      const int base = int(pts.size());
      for (int v = 0; v < m.centre.rows(); ++v) pts.push_back(loc.to_3d(m.centre.row(v).transpose()));
      uv.conservativeResize(L.uv.rows() + m.centre.rows(), 2);
      uv.bottomRows(m.centre.rows()) = m.centre;
      for (int v = 0; v < m.centre.rows(); ++v)
        for (int w : m.adjacency[size_t(v)])
          if (w > v && m.kept[size_t(v)] && m.kept[size_t(w)]) {
            pd.lines.push_back({base + v, base + w});
            kind.push_back(2), patch.push_back(-1), corner.push_back(-1);
          }
    }
    for (int q = 0; q < T.quads.rows(); ++q) {
      pd.polys.push_back({T.quads(q, 0), T.quads(q, 1), T.quads(q, 2), T.quads(q, 3)});
      kind.push_back(3), patch.push_back(T.quad_patch(q)), corner.push_back(-1);
    }
    pd.points.resize(int(pts.size()), 3);
    for (size_t i = 0; i < pts.size(); ++i) pd.points.row(int(i)) = pts[i].transpose();
    Eigen::MatrixXd label = Eigen::MatrixXd::Constant(int(pts.size()), 3, -1);
    label.topRows(T.vertex_count) = T.vertex_label.cast<double>();
    pd.point_data.push_back(VtkArray{"label", label, true});
    pd.point_data.push_back(VtkArray{"uv", uv, false});
    pd.cell_data.push_back(array("kind", kind, true));
    pd.cell_data.push_back(array("patch", patch, true));
    pd.cell_data.push_back(array("corner", corner, true));
    write_vtp(dir + "/layout_" + std::to_string(L.level) + "_" + std::to_string(L.component) + ".vtp", pd);
  }
  if (!stats || stats->chains.raw.empty()) return;
  VtkPolyData pd;
  const auto& raw = stats->chains.raw;
  const auto& sm = stats->chains.smoothed;
  const int n = int(raw.size());
  pd.points.resize(8 * n, 3);
  std::vector<double> chain, smoothed;
  for (int kind = 0; kind < 2; ++kind)
    for (int c = 0; c < 4; ++c) {
      std::vector<std::int64_t> line;
      for (int i = 0; i < n; ++i) {
        const int id = (kind * 4 + c) * n + i;
        pd.points.row(id) = (kind == 0 ? raw : sm)[size_t(i)][size_t(c)].xyz.transpose();
        line.push_back(id);
      }
      pd.lines.push_back(line);
      chain.push_back(c);
      smoothed.push_back(kind);
    }
  pd.cell_data.push_back(array("chain", chain, true));
  pd.cell_data.push_back(array("smoothed", smoothed, true));
  write_vtp(dir + "/" + corners_file, pd);
}

}  // namespace hexsweep
