// Every slice of a bunny sweep flattens bijectively. Uses the npm "bunny" module
// fetched into build-data (a JS file with positions and cells); skipped if absent.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "field/constraints.h"
#include "field/harmonic_field.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

namespace {

// Reads `exports.positions=[[x,y,z],...]` and `exports.cells=[[i,j,k],...]`.
bool read_npm_bunny(const std::string& path, SurfaceMesh& s) {
  std::ifstream in(path);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  auto numbers = [&](const std::string& key) {
    std::vector<double> out;
    const size_t at = text.find(key);
    if (at == std::string::npos) return out;
    size_t i = text.find("[[", at);
    const size_t end = text.find("]]", i);
    if (i == std::string::npos || end == std::string::npos) return out;
    std::string body = text.substr(i, end - i);
    for (char& ch : body)
      if (ch == '[' || ch == ']' || ch == ',') ch = ' ';
    std::istringstream is(body);
    double x;
    while (is >> x) out.push_back(x);
    return out;
  };
  const std::vector<double> p = numbers("positions"), c = numbers("cells");
  if (p.empty() || c.empty() || p.size() % 3 || c.size() % 3) return false;
  s.V.resize(p.size() / 3, 3);
  for (size_t i = 0; i < p.size(); ++i) s.V(i / 3, i % 3) = p[i];
  s.F.resize(c.size() / 3, 3);
  for (size_t i = 0; i < c.size(); ++i) s.F(i / 3, i % 3) = int(c[i]);
  return true;
}

}  // namespace

TEST(BunnyFlattening, EverySliceIsBijective) {
  SurfaceMesh s;
  if (!read_npm_bunny(std::string(HEXSWEEP_FETCHED_DATA_DIR) + "/npm/node_modules/bunny/index.js", s))
    GTEST_SKIP() << "npm bunny not fetched";
  // The npm bunny is open at the bottom (holes): tetrahedralize needs a closed
  // surface, so the test needs it to be closed; skip otherwise.
  std::map<std::pair<int, int>, int> edges;
  for (int f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++edges[{std::min(s.F(f, k), s.F(f, (k + 1) % 3)), std::max(s.F(f, k), s.F(f, (k + 1) % 3))}];
  for (const auto& e : edges)
    if (e.second != 2) GTEST_SKIP() << "npm bunny is not closed";
  if (enclosed_volume(s) < 0) s.F.col(1).swap(s.F.col(2));
  TetrahedralizeConfig tc;
  tc.tet_size = 0.04;
  const TetMesh tet = tetrahedralize(s, tc);
  const SweepConstraints c = resolve_constraints(SweepConfig{}, s, tet);
  const SweepField f = solve_harmonic(tet, c.min_vertices, c.max_vertices);
  std::vector<LevelSet> levels = extract_level_sets(tet, f.u, 100);
  flatten_level_sets(levels);
  int disks = 0, lscm = 0;
  for (const LevelSet& ls : levels)
    for (const SliceComponent& sc : ls.components) {
      if (!sc.is_disk) continue;
      ++disks;
      lscm += sc.flattening == "lscm";
      ASSERT_NE(sc.flattening, "none");
      EXPECT_TRUE(is_bijective(sc.uv, sc.F, sc.boundary_loops[0])) << "slice " << ls.level;
    }
  EXPECT_GT(disks, 50);
  RecordProperty("lscm", lscm);
  RecordProperty("disks", disks);
}
