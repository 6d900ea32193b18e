// One test per repair operation, each on a small mesh built here with that
// defect: the repaired surface validates, the count is right, and vertices no
// repair touched keep their exact position. Then CGAL's defective models
// (when scripts/fetch-data.sh fetched them) and the default: no repair.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "io/read_surface.h"
#include "mesh/error.h"
#include "repair/repair_surface.h"
#include "repair/simplify_surface.h"
#include "shapes/procedural.h"
#include "validate/validate_surface.h"

using namespace hexsweep;

namespace {

SurfaceMesh clean() { return shapes::cylinder(1.0, 2.0, 16); }

// Every output vertex that has an input row sits exactly where that row was.
void expect_positions_kept(const SurfaceMesh& input, const RepairResult& r) {
  ASSERT_EQ(r.input_row.size(), r.mesh.V.rows());
  for (Eigen::Index i = 0; i < r.mesh.V.rows(); ++i)
    if (r.input_row[i] >= 0) {
      EXPECT_EQ(Vec3(r.mesh.V.row(i)), Vec3(input.V.row(r.input_row[i]))) << "vertex " << i;
    }
}

ValidatedSurface expect_valid(const SurfaceMesh& m) {
  try {
    return validate_surface(m, "repaired.off");
  } catch (const Error& e) {
    ADD_FAILURE() << e.what();
    return {};
  }
}

}  // namespace

TEST(RepairSurface, CleanSurfaceIsUnchanged) {
  const SurfaceMesh s = clean();
  const RepairResult r = repair_surface(s);
  EXPECT_EQ(r.counts.total(), 0);
  EXPECT_EQ(r.counts.open_holes, 0);
  EXPECT_EQ(r.mesh.V, s.V);
  EXPECT_EQ(r.mesh.F.rows(), s.F.rows());
  EXPECT_EQ(describe_repairs(r.counts), "repair: nothing to repair");
}

TEST(RepairSurface, MergesDuplicateVertices) {
  const SurfaceMesh s = clean();
  SurfaceMesh soup;  // every face with its own three vertices (an STL-like soup)
  soup.V.resize(3 * s.F.rows(), 3);
  soup.F.resize(s.F.rows(), 3);
  for (Eigen::Index f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      soup.V.row(3 * f + k) = s.V.row(s.F(f, k));
      soup.F(f, k) = int(3 * f + k);
    }
  EXPECT_THROW(validate_surface(soup, "soup.off"), InputError);  // off by default
  const RepairResult r = repair_surface(soup);
  EXPECT_EQ(r.counts.merged_vertices, 3 * s.F.rows() - s.V.rows());
  EXPECT_EQ(r.mesh.V.rows(), s.V.rows());
  EXPECT_EQ(r.mesh.F.rows(), s.F.rows());
  expect_positions_kept(soup, r);
  const ValidatedSurface v = expect_valid(r.mesh);
  EXPECT_NEAR(v.volume, validate_surface(s, "s.off").volume, 1e-12);
}

TEST(RepairSurface, RemovesDuplicateAndRepeatedVertexFaces) {
  SurfaceMesh s = clean();
  const Eigen::Index n = s.F.rows();
  s.F.conservativeResize(n + 3, 3);
  s.F.row(n) = s.F.row(0);                                    // the same face again
  s.F.row(n + 1) << s.F(1, 0), s.F(1, 2), s.F(1, 1);          // face 1 reversed
  s.F.row(n + 2) << s.F(2, 0), s.F(2, 0), s.F(2, 1);          // a repeated corner
  const RepairResult r = repair_surface(s);
  EXPECT_EQ(r.counts.duplicate_faces, 2);
  EXPECT_EQ(r.counts.degenerate_faces, 1);
  EXPECT_EQ(r.mesh.F.rows(), n);
  EXPECT_EQ(r.mesh.V, s.V);
  expect_valid(r.mesh);
}

TEST(RepairSurface, OrientsFlippedFaces) {
  SurfaceMesh s = clean();
  for (int f : {3, 10, 17, 40, 41}) std::swap(s.F(f, 1), s.F(f, 2));
  const RepairResult r = repair_surface(s);
  EXPECT_EQ(r.counts.reoriented_faces, 5);
  EXPECT_EQ(r.mesh.V, s.V);
  const ValidatedSurface v = expect_valid(r.mesh);
  EXPECT_NEAR(v.volume, validate_surface(clean(), "s.off").volume, 1e-12);
}

TEST(RepairSurface, RemovesZeroAreaFace) {
  // Split edge (a, b) by its midpoint m on one side only and close the gap
  // with the zero-area triangle (b, m, a).
  SurfaceMesh s = clean();
  const int a = s.F(0, 0), b = s.F(0, 1), c = s.F(0, 2);
  const int m = int(s.V.rows());
  s.V.conservativeResize(m + 1, 3);
  s.V.row(m) = 0.5 * (s.V.row(a) + s.V.row(b));
  const Eigen::Index n = s.F.rows();
  s.F.row(0) << a, m, c;
  s.F.conservativeResize(n + 2, 3);
  s.F.row(n) << m, b, c;
  s.F.row(n + 1) << b, m, a;
  EXPECT_THROW(validate_surface(s, "s.off"), InputError);
  const RepairResult r = repair_surface(s);
  // The midpoint is exact here (coordinates halve without rounding) or close
  // to it: the zero-area test or the cap test (an angle above 179 degrees)
  // takes the face, by an edge flip or a collapse.
  EXPECT_EQ(r.counts.degenerate_faces + r.counts.needle_faces, 1) << describe_repairs(r.counts);
  expect_positions_kept(s, r);
  expect_valid(r.mesh);
}

TEST(RepairSurface, RemovesNeedleFaces) {
  // A point 1e-6 from corner a inside face 0: two needles (edge ratio ~1e6).
  SurfaceMesh s = clean();
  const int a = s.F(0, 0), b = s.F(0, 1), c = s.F(0, 2);
  const Vec3 pa = s.V.row(a), pb = s.V.row(b), pc = s.V.row(c);
  const int p = int(s.V.rows());
  s.V.conservativeResize(p + 1, 3);
  s.V.row(p) = pa + 1e-6 * ((pb - pa) + (pc - pa));
  const Eigen::Index n = s.F.rows();
  s.F.row(0) << a, b, p;
  s.F.conservativeResize(n + 2, 3);
  s.F.row(n) << b, c, p;
  s.F.row(n + 1) << c, a, p;
  const RepairResult r = repair_surface(s);
  EXPECT_GE(r.counts.needle_faces, 2);
  EXPECT_EQ(r.mesh.F.rows(), n);
  expect_positions_kept(s, r);
  expect_valid(r.mesh);
}

TEST(RepairSurface, FillsSmallHoleKeepsLargeOneOpen) {
  const SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 8);
  // Small: drop one triangle (3 border edges, 0.24 x the diagonal).
  const int side = 5;
  SurfaceMesh holed = s;
  holed.F.row(side) = holed.F.row(holed.F.rows() - 1);
  holed.F.conservativeResize(holed.F.rows() - 1, 3);
  RepairResult r = repair_surface(holed);
  EXPECT_EQ(r.counts.filled_holes, 1);
  EXPECT_GE(r.counts.hole_faces, 1);
  EXPECT_EQ(r.counts.open_holes, 0);
  expect_positions_kept(holed, r);
  expect_valid(r.mesh);

  // Large: a hole longer than the limit (tight limit here) stays open: exit 2.
  RepairOptions tight;
  tight.max_hole_perimeter = 1e-3;
  r = repair_surface(holed, tight);
  EXPECT_EQ(r.counts.filled_holes, 0);
  EXPECT_EQ(r.counts.open_holes, 1);
  ValidationOptions vo;
  vo.repair = true;
  vo.repair_options = tight;
  try {
    validate_surface(holed, "holed.off", vo);
    ADD_FAILURE() << "a hole above the limit was not reported";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("holed.off: after --repair (", 0), 0u) << what;
    EXPECT_NE(what.find("open boundary"), std::string::npos) << what;
  }
}

TEST(RepairSurface, RemovesSelfIntersection) {
  // Push one wall vertex through the opposite wall: a spike crossing the surface.
  SurfaceMesh s = shapes::box(Vec3(0, 0, 0), Vec3(1, 1, 1), 4);
  int v = -1;
  for (Eigen::Index i = 0; i < s.V.rows() && v < 0; ++i)
    if (s.V(i, 0) == 0 && s.V(i, 1) > 0.3 && s.V(i, 1) < 0.7 && s.V(i, 2) > 0.3 && s.V(i, 2) < 0.7) v = int(i);
  ASSERT_GE(v, 0);
  s.V(v, 0) = 1.3;
  EXPECT_THROW(validate_surface(s, "s.off"), InputError);
  const RepairResult r = repair_surface(s);
  EXPECT_GT(r.counts.self_intersecting_pairs, 0);
  EXPECT_TRUE(r.counts.self_intersections_removed);
  expect_positions_kept(s, r);
  expect_valid(r.mesh);
}

TEST(RepairSurface, ValidationRepairsOnlyWhenAsked) {
  SurfaceMesh s = clean();
  s.F.conservativeResize(s.F.rows() + 1, 3);
  s.F.row(s.F.rows() - 1) = s.F.row(0);
  try {
    validate_surface(s, "dup.off");
    ADD_FAILURE() << "a duplicated face passed validation without --repair";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("non-manifold edge"), std::string::npos) << e.what();
  }
  ValidationOptions vo;
  vo.repair = true;
  int calls = 0;
  vo.on_valid = [&](const ValidatedSurface&) { ++calls; };
  const ValidatedSurface v = validate_surface(s, "dup.off", vo);
  ASSERT_TRUE(v.repairs.has_value());
  EXPECT_EQ(v.repairs->duplicate_faces, 1);
  EXPECT_EQ(calls, 1);
  ASSERT_FALSE(v.warnings.empty());
  EXPECT_EQ(v.warnings.front(), "dup.off: repaired: 1 duplicate face removed");
  EXPECT_EQ(v.input_vertex.size(), v.mesh.V.rows());
  for (Eigen::Index i = 0; i < v.mesh.V.rows(); ++i) EXPECT_EQ(Vec3(v.mesh.V.row(i)), Vec3(s.V.row(v.input_vertex[i])));
}

TEST(RepairSurface, CgalModelsWithDefectsValidateAfterRepair) {
  const std::string dir = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/";
  int checked = 0;
  ValidationOptions vo;
  vo.repair = true;
  for (const char* name : {"cow.off", "bull.off", "camel.off", "elk.off", "blade.off"}) {
    if (!std::filesystem::exists(dir + name)) continue;
    const SurfaceMesh s = read_surface(dir + name);
    EXPECT_THROW(validate_surface(s, name), InputError) << name << " is valid already: pick another model";
    // The cow's self-intersection removal leaves two small loose pieces
    // (218 of 5804 faces): it validates with --largest-component.
    vo.largest_component = std::string(name) == "cow.off";
    try {
      const ValidatedSurface v = validate_surface(s, name, vo);
      EXPECT_GT(v.repairs->total(), 0) << name;
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "fetched data missing";
}

// Found by the reliability sweep: on CGAL's corner_poly.off (two pinched
// corners) CGAL's experimental self-intersection removal throws "Non-handled
// triple intersection of input triangles", which ended the run as an
// internal error (exit 7). The repair now keeps the surface as it was and
// validation names the intersection: exit 2.
TEST(RepairSurface, SelfIntersectionRemoverThatGivesUpIsABadInputNotACrash) {
  const std::string file = std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/cgal/meshes/corner_poly.off";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "fetched data missing";
  const SurfaceMesh s = read_surface(file);
  EXPECT_NO_THROW(repair_surface(s));
  ValidationOptions vo;
  vo.repair = true;
  try {
    validate_surface(s, "corner_poly.off", vo);
    SUCCEED() << "repaired";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("corner_poly.off: after --repair"), std::string::npos) << e.what();
  }
}

TEST(SimplifySurface, CoarsensWithinTheDistanceBound) {
  const SurfaceMesh s = shapes::cylinder(1.0, 2.0, 128);
  const auto c = simplify_surface(s, 0.3, 0.01);
  ASSERT_TRUE(c.has_value());
  EXPECT_LT(c->F.rows(), s.F.rows() / 2);
  const ValidatedSurface v = expect_valid(*c);
  // Every simplified vertex lies within the bound of the cylinder (radius 1).
  for (Eigen::Index i = 0; i < c->V.rows(); ++i) {
    const double r = std::hypot(c->V(i, 0), c->V(i, 1));
    const double z = c->V(i, 2);
    const double d = std::min(std::abs(r - 1.0), std::min(std::abs(z - 0.0), std::abs(z - 2.0)));
    EXPECT_LE(d, 0.01 + 1e-9) << "vertex " << i;
  }
  // The bound is on vertices; chords of ~0.3 on radius 1 cut ~1 % deep.
  EXPECT_NEAR(v.volume, validate_surface(s, "s.off").volume, 0.08 * v.volume);
}
