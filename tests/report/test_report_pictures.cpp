// Pictures of a hex mesh: boundary quads, block edges, singular polylines, display reduction.
#include <gtest/gtest.h>

#include <set>

#include "report/report_pictures.h"
#include "report/svg_mesh_view.h"
#include "sample_report.h"
#include "shapes/procedural.h"

namespace hexsweep {
namespace {

TEST(ReportPictures, BoxGridBoundaryIsOutwardAndLabelled) {
  const int n = 4;
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::box_grid(n, &blocks);
  const ReportPictures pic = report_pictures_from_hex(mesh, blocks, {});
  ASSERT_EQ(pic.quads.rows(), 6 * n * n);
  const Vec3 centre(0.5, 0.5, 0.5);
  for (Eigen::Index q = 0; q < pic.quads.rows(); ++q) {
    Vec3 c = Vec3::Zero(), normal = Vec3::Zero();
    for (int k = 0; k < 4; ++k) {
      c += pic.V.row(pic.quads(q, k)).transpose() / 4;
      normal += Vec3(pic.V.row(pic.quads(q, k))).cross(Vec3(pic.V.row(pic.quads(q, (k + 1) % 4))));
    }
    EXPECT_GT(normal.dot(c - centre), 0) << "quad " << q << " points inward";
    // The octant of the quad's centre is its block.
    const int octant = (c.x() > 0.5) + 2 * (c.y() > 0.5) + 4 * (c.z() > 0.5);
    EXPECT_EQ(pic.quad_block(q), octant);
  }
}

TEST(ReportPictures, BoxGridBlockEdgesAreTheOctantLattice) {
  const int n = 6;
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::box_grid(n, &blocks);
  const ReportPictures pic = report_pictures_from_hex(mesh, blocks, {});
  // 2x2x2 blocks: lines at {0, 1/2, 1}^2 in each of 3 directions, each cut in
  // two at its middle lattice point (where >= 3 lines meet): 3 * 9 * 2 pieces.
  ASSERT_EQ(pic.block_edges.size(), 54u);
  for (const auto& line : pic.block_edges) {
    ASSERT_EQ(line.rows(), n / 2 + 1);
    // Straight, axis-parallel, half the box long, ending on lattice points.
    const Vec3 d = line.row(line.rows() - 1) - line.row(0);
    EXPECT_NEAR(d.norm(), 0.5, 1e-12);
    EXPECT_NEAR(d.cwiseAbs().maxCoeff(), 0.5, 1e-12);
    for (int end : {0, int(line.rows()) - 1})
      for (int c = 0; c < 3; ++c) {
        const double x = 2 * line(end, c);
        EXPECT_NEAR(x, std::round(x), 1e-12);
      }
  }
  // One block: only the 12 box edges remain.
  const ReportPictures one = report_pictures_from_hex(mesh, Eigen::VectorXi(), {});
  EXPECT_EQ(one.block_edges.size(), 12u);
}

TEST(ReportPictures, ChainEdgesOpenAndClosed) {
  Eigen::MatrixX3d V(5, 3);
  V << 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 5, 5, 5;
  // A closed square (given out of order, with a duplicate) and nothing else.
  const auto loops = chain_edges(V, {{2, 3}, {0, 1}, {3, 0}, {1, 2}, {2, 1}});
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].rows(), 5);
  EXPECT_EQ(Vec3(loops[0].row(0)), Vec3(loops[0].row(4)));
  // A path 0-1-2 plus a spur 1-4: three chains meeting at vertex 1.
  const auto open = chain_edges(V, {{0, 1}, {1, 2}, {1, 4}});
  EXPECT_EQ(open.size(), 3u);
  for (const auto& l : open) EXPECT_EQ(l.rows(), 2);
}

TEST(ReportPictures, SweptTubeMatchesShapesUTubeAndFindsSingularCurves) {
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::swept_u_tube(4, 3, 40, &blocks);
  // The test geometry is the tube of lib/shapes' default U (circular section r = 0.8).
  const SurfaceMesh surface = shapes::u_tube(2.0, 0.8, 3.0, 0.0, 1.0, 48);
  const Vec3 d = (mesh.V.colwise().maxCoeff() - surface.V.colwise().maxCoeff()).transpose();
  const Vec3 e = (mesh.V.colwise().minCoeff() - surface.V.colwise().minCoeff()).transpose();
  EXPECT_LT(std::max(d.cwiseAbs().maxCoeff(), e.cwiseAbs().maxCoeff()), 0.01 * bounding_box_diagonal(surface.V));

  const auto singular = test::singular_edges_of(mesh);
  const ReportPictures pic = report_pictures_from_hex(mesh, blocks, singular);
  std::set<int> labels(blocks.data(), blocks.data() + blocks.size());
  EXPECT_EQ(labels.size(), 15u);
  // The 4 valence-3 curves along the inner square's corners run the whole
  // length; the two cap rims are closed boundary loops of valence 1.
  int long_open = 0, closed = 0;
  for (const auto& l : pic.singular_edges) {
    if ((l.row(0) - l.row(l.rows() - 1)).norm() < 1e-12) ++closed;
    else if (l.rows() == 41) ++long_open;
  }
  EXPECT_EQ(long_open, 4);
  EXPECT_EQ(closed, 2);
  EXPECT_EQ(pic.singular_edges.size(), 6u);
  EXPECT_FALSE(pic.block_edges.empty());
}

TEST(ReportPictures, DisplayReductionKeepsBudgetAndBlocks) {
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::swept_u_tube(12, 6, 200, &blocks);
  const ReportPictures pic = report_pictures_from_hex(mesh, blocks, {});
  ASSERT_GT(pic.quads.rows(), 10000);
  const DisplayMesh small = reduce_for_display(pic, 3000);
  EXPECT_LE(small.polygons.size(), 3000u);
  EXPECT_GT(small.polygons.size(), 1000u);  // not needlessly coarse
  std::set<int> shown(small.block.begin(), small.block.end()), all;
  for (Eigen::Index q = 0; q < pic.quad_block.size(); ++q) all.insert(pic.quad_block(q));
  EXPECT_EQ(shown, all);  // every block still visible
  const DisplayMesh same = reduce_for_display(pic, 1 << 20);
  EXPECT_EQ(same.polygons.size(), size_t(pic.quads.rows()));
}

TEST(ReportPictures, DisplayReductionKeepsBlockCorners) {
  // 40^3 box grid in 2x2x2 blocks: 9600 boundary quads reduced to 1500 polygons.
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::box_grid(40, &blocks);
  const DisplayMesh d = reduce_for_display(report_pictures_from_hex(mesh, blocks, {}), 1500);
  ASSERT_LE(d.polygons.size(), 1500u);
  // The 26 surface points of the {0, 1/2, 1}^3 lattice (where block boundary
  // curves meet, and the box corners) survive exactly.
  int found = 0;
  for (int i = 0; i <= 2; ++i)
    for (int j = 0; j <= 2; ++j)
      for (int k = 0; k <= 2; ++k) {
        if (i == 1 && j == 1 && k == 1) continue;
        const Vec3 p(0.5 * i, 0.5 * j, 0.5 * k);
        for (Eigen::Index v = 0; v < d.V.rows(); ++v)
          if ((d.V.row(v).transpose() - p).norm() < 1e-12) {
            ++found;
            break;
          }
      }
  EXPECT_EQ(found, 26);
  // No reduced polygon mixes two blocks' colours across a boundary: each
  // polygon's centre lies in the octant of its block (up to the cluster size).
  int wrong = 0;
  for (size_t f = 0; f < d.polygons.size(); ++f) {
    Vec3 c = Vec3::Zero();
    const int n = d.polygons[f][3] < 0 ? 3 : 4;
    for (int k = 0; k < n; ++k) c += d.V.row(d.polygons[f][size_t(k)]).transpose() / n;
    const int b = d.block[f];
    const Vec3 lo(0.5 * (b & 1), 0.5 * ((b >> 1) & 1), 0.5 * ((b >> 2) & 1));
    wrong += ((c - lo).minCoeff() < -1e-9 || (c - lo).maxCoeff() > 0.5 + 1e-9);
  }
  EXPECT_EQ(wrong, 0);
}

TEST(ReportPictures, SvgViewHasOnlyFrontFaces) {
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::box_grid(4, &blocks);
  const DisplayMesh d = reduce_for_display(report_pictures_from_hex(mesh, blocks, {}), 4000);
  SvgViewOptions o;
  o.title = "box <test>";
  const std::string svg = render_mesh_svg(d, o);
  size_t paths = 0;
  for (size_t at = svg.find("<path"); at != std::string::npos; at = svg.find("<path", at + 1)) ++paths;
  // A cube seen from a generic direction shows 3 of its 6 faces: 3 * 16 quads.
  EXPECT_EQ(paths, 48u);
  EXPECT_NE(svg.find("<title>box &lt;test&gt;</title>"), std::string::npos);
  o.style = SvgViewOptions::Style::base_complex;
  const std::string complex = render_mesh_svg(d, o);
  EXPECT_NE(complex.find("class=\"block-edge\""), std::string::npos);
  EXPECT_NE(complex.find("class=\"block-edge hidden\""), std::string::npos);  // the back edges
}

}  // namespace
}  // namespace hexsweep
