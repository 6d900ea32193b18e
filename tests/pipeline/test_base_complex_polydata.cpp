// base_complex.vtp holds only the points its lines use (not the whole hex
// mesh), each one the hex mesh vertex its `mesh_vertex` names, and reads back
// through our VTK XML reader with the same lines.
#include <gtest/gtest.h>

#include <set>

#include "io/read_vtk_xml.h"
#include "io/temp_dir.h"
#include "pipeline/base_complex_polydata.h"
#include "quality/compute_base_complex.h"
#include "quality/hex_test_meshes.h"

using namespace hexsweep;

TEST(BaseComplexPolyData, OnlyTheUsedPointsAndTheirMeshIds) {
  const HexMesh mesh = test::ogrid_cylinder(6, 3, 8);  // five blocks, singular edges along the axis lines
  const BaseComplex bc = compute_base_complex(mesh);
  ASSERT_GT(bc.blocks.size(), 1u);
  const VtkPolyData p = base_complex_polydata(mesh, bc);
  ASSERT_EQ(p.point_data.size(), 1u);
  ASSERT_EQ(p.point_data[0].name, "mesh_vertex");
  const Eigen::MatrixXd& ids = p.point_data[0].values;
  std::set<std::int64_t> used;
  for (const auto& line : p.lines)
    for (std::int64_t v : line) {
      ASSERT_GE(v, 0);
      ASSERT_LT(v, p.points.rows());
      used.insert(v);
    }
  EXPECT_EQ(Eigen::Index(used.size()), p.points.rows()) << "every point is used by a line";
  EXPECT_LT(p.points.rows(), mesh.V.rows());
  std::set<long long> distinct;
  for (Eigen::Index i = 0; i < p.points.rows(); ++i) {
    const long long v = (long long)ids(i, 0);
    distinct.insert(v);
    EXPECT_EQ(Eigen::RowVector3d(p.points.row(i)), Eigen::RowVector3d(mesh.V.row(v))) << i;
  }
  EXPECT_EQ(Eigen::Index(distinct.size()), p.points.rows()) << "no mesh vertex twice";
  // The first singular edge is the same mesh edge as before the compaction.
  ASSERT_FALSE(bc.singular_edges.empty());
  EXPECT_EQ((long long)ids(p.lines[0][0], 0), (long long)bc.singular_edges[0][0]);
  EXPECT_EQ((long long)ids(p.lines[0][1], 0), (long long)bc.singular_edges[0][1]);

  // Written compressed and read back: same points, same lines.
  test::TempDir dir("bcvtp");
  write_vtp(dir.file("bc.vtp"), p);
  const VtkXmlFile f = read_vtk_xml_file(dir.file("bc.vtp"));
  EXPECT_EQ(f.count("NumberOfPoints"), p.points.rows());
  EXPECT_EQ(f.count("NumberOfLines"), (long long)p.lines.size());
  const VtkXmlArray* conn = f.find("Lines", "connectivity");
  ASSERT_NE(conn, nullptr);
  size_t at = 0;
  for (const auto& line : p.lines)
    for (std::int64_t v : line) ASSERT_EQ(conn->values[at++], double(v));
  const VtkXmlArray* mv = f.find("PointData", "mesh_vertex");
  ASSERT_NE(mv, nullptr);
  for (Eigen::Index i = 0; i < ids.rows(); ++i) EXPECT_EQ(mv->values[size_t(i)], ids(i, 0));
}
