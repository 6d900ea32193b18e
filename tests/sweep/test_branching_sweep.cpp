// The generalized sweep end to end (issue 13): level sets that split and
// merge give one conforming hex mesh through the bifurcation junctions,
// with no inverted hex, every boundary face on the input surface (so no gap
// or T-junction opened inside) and the volume filled.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "field/sweep_config.h"
#include "geometry/surface_projector.h"
#include "io/write_surface.h"
#include "pipeline/run_pipeline.h"
#include "quality/block_conflicts.h"
#include "quality/hex_faces.h"
#include "report/run_report.h"
#include "shapes/branching.h"
#include "shapes/robust_shapes.h"
#include "sweep/automatic_candidates.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {
namespace {

struct Checked {
  HexmeshPipelineResult r;
  int boundary_faces = 0;
  double worst_boundary_distance = 0;  // relative to the bounding-box diagonal
  int components = 0;
};

// Faces shared by more than two hexes fail the test; boundary faces must lie
// on the input surface; the hexes must form one connected piece.
Checked run(const std::string& name, const std::string& bifurcation = "basic") {
  const auto shapes_list = shapes::branching_shapes();
  const auto it = std::find_if(shapes_list.begin(), shapes_list.end(),
                               [&](const shapes::RobustShape& s) { return s.name == name; });
  EXPECT_NE(it, shapes_list.end());
  HexmeshPipelineConfig config;
  config.sweep = parse_sweep_config(nlohmann::json::parse(it->config_json), name);
  config.sweep.bifurcation = bifurcation;
  Checked c;
  c.r = run_hexmesh_pipeline(it->surface, name, config);
  const HexMesh& m = c.r.hex.mesh;
  static constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                      {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  std::map<std::array<int, 4>, std::vector<int>> owner;
  for (int h = 0; h < m.H.rows(); ++h)
    for (const auto& f : faces) {
      std::array<int, 4> k = {m.H(h, f[0]), m.H(h, f[1]), m.H(h, f[2]), m.H(h, f[3])};
      std::sort(k.begin(), k.end());
      owner[k].push_back(h);
    }
  const SurfaceProjector projector(it->surface);
  const double diag = (it->surface.V.colwise().maxCoeff() - it->surface.V.colwise().minCoeff()).norm();
  std::vector<int> parent(size_t(m.H.rows()));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  };
  for (const auto& [key, hs] : owner) {
    EXPECT_LE(hs.size(), 2u) << name << ": a face shared by " << hs.size() << " hexes";
    if (hs.size() == 2) parent[size_t(find(hs[0]))] = find(hs[1]);
    if (hs.size() != 1) continue;
    ++c.boundary_faces;
    Vec3 centre = Vec3::Zero();
    for (int v : key) centre += m.V.row(v).transpose() / 4.0;
    c.worst_boundary_distance =
        std::max(c.worst_boundary_distance, projector.closest(centre).distance / diag);
  }
  for (int h = 0; h < m.H.rows(); ++h) c.components += find(h) == h;
  const auto& q = c.r.hex.quality;
  std::cout << name << ": " << m.H.rows() << " hexes, " << describe(c.r.branching->structure) << ", SJ min "
            << q.min << " mean " << q.mean << ", inverted " << q.inverted << ", volume error "
            << 100 * c.r.hex.fidelity.volume_error << "%, worst boundary face "
            << 100 * c.worst_boundary_distance << "% of the diagonal off the surface\n";
  return c;
}

// Boundary vertices by the number of boundary quads around them.
std::map<int, int> boundary_valences(const HexMesh& m) {
  const HexFaces F = hex_faces(m);
  std::map<int, int> quads_at;
  for (int f = 0; f < F.faces.rows(); ++f)
    if (F.is_boundary_face(f))
      for (int c = 0; c < 4; ++c) ++quads_at[F.faces(f, c)];
  std::map<int, int> histogram;
  for (const auto& [v, n] : quads_at) ++histogram[n];
  return histogram;
}

int count_patch(const HexStageResult& h, int patch) {
  return int((h.sweep.hex_patch.array() == patch).count());
}

void expect_clean(const Checked& c, double min_sj) {
  const HexStageResult& h = c.r.hex;
  EXPECT_EQ(c.components, 1);
  EXPECT_EQ(h.quality.inverted, 0);
  EXPECT_GE(h.quality.min, min_sj);
  EXPECT_GE(h.quality.mean, 0.8);
  // A face left open inside the volume (a T-junction or a gap at the
  // junction) would be a boundary face far from the surface: farther than
  // the chord of a coarse face on the round tips (about 2 % of the diagonal).
  EXPECT_LT(c.worst_boundary_distance, 0.03);
  EXPECT_LT(h.fidelity.volume_error, 0.05);
  EXPECT_GT(count_patch(h, 7), 0);  // hexes joining W to the parts
  EXPECT_GT(count_patch(h, 8), 0);  // crotch hexes on the arches
}

TEST(BranchingSweep, YSplitsIntoTwoBranches) {
  const Checked c = run("y_split");
  ASSERT_TRUE(c.r.branching);
  const SweepStructure& s = c.r.branching->structure;
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].kind, SweepEvent::Kind::split);
  EXPECT_EQ(s.branches.size(), 3u);
  // Conforming sizes: the parent's columns are the children's, the rows shared.
  const auto& res = c.r.branching->resolution;
  const int w = s.events[0].below[0], a = s.events[0].above[0], b = s.events[0].above[1];
  const bool turned = res[size_t(w)].n_u != res[size_t(a)].n_u + res[size_t(b)].n_u;
  EXPECT_EQ(turned ? res[size_t(w)].n_v : res[size_t(w)].n_u, res[size_t(a)].n_u + res[size_t(b)].n_u);
  EXPECT_EQ(res[size_t(a)].n_v, res[size_t(b)].n_v);
  expect_clean(c, 0.15);
  // The basic junction: one valence-6 boundary node on each side of the
  // crotch (paper Fig. 8b, left), cap corners of valence 3, the rest regular.
  const auto v = boundary_valences(c.r.hex.mesh);
  EXPECT_EQ(v.count(6) ? v.at(6) : 0, 2);
  for (const auto& [n, count] : v)
    EXPECT_TRUE(n == 3 || n == 4 || n == 6) << count << " boundary vertices of valence " << n;
}

// Paper §5, Fig. 8: the basic junction leaves one valence-6 node on each side
// of the crotch (where six boundary quads meet); the valence-5 variant puts a
// bridge block between two saddle patches, which splits each of them into two
// valence-5 nodes. The rest of the boundary is regular (valence 4) except the
// cap corners (valence 3).
TEST(BranchingSweep, Valence5JunctionSplitsEachValence6NodeIntoTwo) {
  // (The basic junction's two valence-6 nodes are checked in YSplitsIntoTwoBranches.)
  const Checked c = run("y_split", "valence5");
  ASSERT_TRUE(c.r.branching);
  const auto v = boundary_valences(c.r.hex.mesh);
  EXPECT_EQ(v.count(6), 0u);
  EXPECT_EQ(v.count(5) ? v.at(5) : 0, 4);
  for (const auto& [n, count] : v)
    EXPECT_TRUE(n >= 3 && n <= 5) << count << " boundary vertices of valence " << n;
  // The parent keeps one column more than its children: the bridge.
  const SweepStructure& s = c.r.branching->structure;
  const auto& res = c.r.branching->resolution;
  const int w = s.events[0].below[0], a = s.events[0].above[0], b = s.events[0].above[1];
  const int sum = res[size_t(a)].n_u + res[size_t(b)].n_u + 1;
  EXPECT_TRUE(res[size_t(w)].n_u == sum || res[size_t(w)].n_v == sum);
  EXPECT_EQ(count_patch(c.r.hex, 9), res[size_t(a)].n_v * res[size_t(w)].n_ring);  // one bridge column
  expect_clean(c, 0.15);
  EXPECT_FALSE(multipatch_conflict(c.r.hex.base_complex.blocks).has_value());
}

// Hexes no patch can interpolate (inverted or folded inside) among the
// junctions' hexes (layout_patch 7-9).
int bad_in_junctions(const HexStageResult& h) {
  int count = 0;
  for (Eigen::Index e = 0; e < h.scaled_jacobian.size(); ++e)
    count += h.scaled_jacobian[e] <= 0 && h.sweep.hex_patch[e] >= 7;
  for (int e : h.folded_inside) count += h.sweep.hex_patch[e] >= 7;
  return count;
}

// With the junction style not chosen, basic junctions that leave bad hexes
// are built again in the valence-5 style and the mesh that ranks higher is
// kept: the same mesh as choosing that style, and sweep.json says which. The
// theta (genus 2, two cuts, two splits and two merges) without optimisation
// keeps its junctions as assembled, which are not all valid (docs/layout.md:
// 25 of 860 inverted); a chosen style is never switched.
TEST(BranchingSweep, AnUnchosenJunctionStyleTriesValence5WhereBasicLeavesBadHexes) {
  const auto shapes_list = shapes::cut_shapes();
  const auto y = std::find_if(shapes_list.begin(), shapes_list.end(),
                              [](const shapes::RobustShape& s) { return s.name == "theta"; });
  ASSERT_NE(y, shapes_list.end());
  HexmeshPipelineConfig config;
  config.sweep = parse_sweep_config(nlohmann::json::parse(y->config_json), "theta");
  config.hex.optimize_mesh = false;
  config.cells_across = 8;  // coarser than the default 12: three runs
  auto run_with = [&](const std::string& style) {
    HexmeshPipelineConfig c = config;
    c.sweep.bifurcation = style;
    return run_hexmesh_pipeline(y->surface, "theta", c);
  };
  const HexmeshPipelineResult basic = run_with("basic"), valence5 = run_with("valence5"),
                              unchosen = run_with("");
  const int bad = bad_in_junctions(basic.hex);
  ASSERT_GT(bad, 0) << "the theta's junctions as assembled are all valid: this test needs a bad one";
  for (const std::string& w : basic.warnings) EXPECT_EQ(w.rfind("junctions:", 0), std::string::npos) << w;
  const RankLimits limits;
  const bool v5_better = candidate_rank(valence5.hex, limits) > candidate_rank(basic.hex, limits);
  const HexmeshPipelineResult& expected = v5_better ? valence5 : basic;
  ASSERT_TRUE(unchosen.branching);
  EXPECT_EQ(unchosen.branching->bifurcation, v5_better ? "valence5" : "basic");
  EXPECT_EQ(unchosen.sweep_used.bifurcation, unchosen.branching->bifurcation);
  EXPECT_TRUE(unchosen.hex.mesh.H == expected.hex.mesh.H);
  EXPECT_EQ(unchosen.hex.quality.inverted, expected.hex.quality.inverted);
  EXPECT_EQ(unchosen.hex.folded_inside.size(), expected.hex.folded_inside.size());
  const auto note =
      std::find_if(unchosen.warnings.begin(), unchosen.warnings.end(),
                   [](const std::string& w) { return w.rfind("junctions: basic left ", 0) == 0; });
  ASSERT_NE(note, unchosen.warnings.end());
  EXPECT_NE(note->find("junctions: basic left " + std::to_string(bad) + " hexes"), std::string::npos)
      << *note;
  EXPECT_NE(note->find(v5_better ? "kept valence5, " : "kept basic"), std::string::npos) << *note;
  std::cout << *note << "\n";
}

TEST(BranchingSweep, YMergesTwoBranchesIntoOne) {
  const Checked c = run("y_merge");
  ASSERT_TRUE(c.r.branching);
  ASSERT_EQ(c.r.branching->structure.events.size(), 1u);
  EXPECT_EQ(c.r.branching->structure.events[0].kind, SweepEvent::Kind::merge);
  expect_clean(c, 0.15);
}

TEST(BranchingSweep, ThreeProngsSplitInOneEvent) {
  const Checked c = run("trident");
  ASSERT_TRUE(c.r.branching);
  ASSERT_EQ(c.r.branching->structure.events.size(), 1u);
  EXPECT_EQ(c.r.branching->structure.events[0].above.size(), 3u);
  EXPECT_EQ(c.r.branching->junctions.size(), 1u);
  expect_clean(c, 1e-3);  // the junction of three parts is the weakest spot so far (docs/bifurcations.md)
}

// A ring swept from its left end to its right: the level sets split into the
// two arcs around the hole and merge again (a handle). The mesh closes around
// the hole, and its blocks are a multipatch that MFEM takes: no two block edges
// between the same two singular nodes along both arcs.
TEST(BranchingSweep, RingSplitsAndMergesAroundItsHole) {
  const Checked c = run("ring");
  ASSERT_TRUE(c.r.branching);
  const SweepStructure& s = c.r.branching->structure;
  ASSERT_EQ(s.events.size(), 2u);
  EXPECT_EQ(s.branches.size(), 4u);
  int splits = 0;
  for (const SweepEvent& e : s.events) splits += e.kind == SweepEvent::Kind::split;
  EXPECT_EQ(splits, 1);
  expect_clean(c, 0.3);
  EXPECT_FALSE(multipatch_conflict(c.r.hex.base_complex.blocks).has_value());
}

// `hexsweep run` on shape `name` of `list` with its config, written into
// `dir` (created); the outputs go to dir/out.
RunResult run_shape(const std::vector<shapes::RobustShape>& list, const std::string& name,
                    const std::filesystem::path& dir) {
  const auto it = std::find_if(list.begin(), list.end(), [&](const auto& x) { return x.name == name; });
  if (it == list.end()) throw std::runtime_error("no shape " + name);
  std::filesystem::create_directories(dir);
  write_surface((dir / "shape.off").string(), it->surface);
  std::ofstream(dir / "shape.json") << it->config_json;
  RunConfig rc;
  rc.input = (dir / "shape.off").string();
  rc.config_file = (dir / "shape.json").string();
  rc.output_dir = (dir / "out").string();
  return run_pipeline(rc, [](const std::string&) {});
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// `hexsweep run star.off` with no config (issue 14): the automatic search
// finds the five arm tips, sweeps from one to the other four through one
// 4-way split at the hub, and the run is valid: no inverted hex, the shape
// filled, every patch certified. (Measured: 12,708 hexes, 42 patches, SJ
// 0.299 / 0.891, volume error 1.41 %.)
TEST(BranchingSweep, FiveArmedStarMeshesValidlyWithNoConfig) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexsweep-star-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_surface((dir / "star.off").string(), shapes::star_shape());
  RunConfig rc;
  rc.input = (dir / "star.off").string();
  rc.output_dir = (dir / "out").string();
  const RunResult r = run_pipeline(rc, [](const std::string&) {});
  EXPECT_TRUE(r.quality_ok) << r.quality_problem;
  ASSERT_TRUE(r.report.hex && r.report.hex->branching && r.report.patches);
  EXPECT_EQ(r.report.hex->inverted, 0);
  ASSERT_TRUE(r.report.hex->volume_error);
  EXPECT_LT(*r.report.hex->volume_error, 0.02);
  EXPECT_EQ(certified_patch_count(*r.report.patches), r.report.patches->count);
  ASSERT_TRUE(r.report.automatic_search);
  EXPECT_EQ(r.report.automatic_search->winner.rfind("extremities: ", 0), 0u)
      << r.report.automatic_search->winner;
  // One arm is the minimum, the other four leave the hub in one 4-way split
  // (or in 2-way ones: each adds its parts minus one, 3 in all).
  const auto& b = *r.report.hex->branching;
  size_t parts = 0;
  for (const auto& e : b.events) {
    EXPECT_EQ(e.kind, "split");
    parts += e.above.size() - 1;
  }
  EXPECT_EQ(parts, 3u);
  fs::remove_all(dir);
}

// The whole `hexsweep run` on the Y split: certified patches and a report that
// says how the sweep branched, written and read back.
TEST(BranchingSweep, RunReportsBranchesAndEventsAndCertifiesThePatches) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexsweep-branching-" + std::to_string(::getpid()));
  const RunResult r = run_shape(shapes::branching_shapes(), "y_split", dir);
  ASSERT_TRUE(r.report.patches);
  EXPECT_EQ(certified_patch_count(*r.report.patches), r.report.patches->count);
  const RunReport back = read_report_file((dir / "out" / "report.json").string());
  ASSERT_TRUE(back.hex && back.hex->branching);
  const auto& b = *back.hex->branching;
  ASSERT_EQ(b.branches.size(), 3u);
  ASSERT_EQ(b.events.size(), 1u);
  EXPECT_EQ(b.events[0].kind, "split");
  ASSERT_EQ(b.events[0].above.size(), 2u);
  EXPECT_GT(b.events[0].crotch_hexes, 0);
  const auto& stem = b.branches[size_t(b.events[0].below[0])];
  EXPECT_EQ(stem.start, "min");
  EXPECT_EQ(stem.end, "split 0");
  // The stem's columns are the two branches' (the stem may be numbered a quarter turned).
  int sum = 0;
  for (int p : b.events[0].above) {
    EXPECT_EQ(b.branches[size_t(p)].start, "split 0");
    sum += b.branches[size_t(p)].resolution[0];
  }
  EXPECT_TRUE(stem.resolution[0] == sum || stem.resolution[1] == sum);
  // Where along u: the stem ends below the split, the parts start above it.
  ASSERT_GE(stem.u[1], 0);
  EXPECT_LT(stem.u[1], b.events[0].value);
  for (int p : b.events[0].above) EXPECT_GT(b.branches[size_t(p)].u[0], b.events[0].value);
  // The field's split saddle is listed as one.
  ASSERT_TRUE(back.slices);
  int split_saddles = 0;
  for (const SaddleReport& sd : back.slices->saddles) split_saddles += sd.kind == "split";
  EXPECT_GE(split_saddles, 1);
  // report.html draws the sweep graph: a bar per branch, a connector per event.
  const std::string html = read_text(dir / "out" / "report.html");
  auto count = [&](const std::string& what) {
    int n = 0;
    for (size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<section id=\"sweep\">"), 1);
  EXPECT_EQ(count("<rect class=\"branch\""), 3);
  EXPECT_EQ(count("<g class=\"event\""), 1);
  EXPECT_EQ(count("<path class=\"closure\""), 0);
  fs::remove_all(dir);
}

// `hexsweep run` on a ring cut once, with a minimum arm and a maximum arm:
// the report names the closure (branch ends "cut cuts[0]", hex.branching.closures)
// and report.html draws it.
TEST(BranchingSweep, RunWithACutReportsAndDrawsTheClosure) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexsweep-closure-" + std::to_string(::getpid()));
  const RunResult r = run_shape(shapes::cut_shapes(), "armed_ring", dir);
  EXPECT_TRUE(r.quality_ok) << r.quality_problem;
  const RunReport back = read_report_file((dir / "out" / "report.json").string());
  ASSERT_TRUE(back.hex && back.hex->branching);
  const auto& b = *back.hex->branching;
  ASSERT_EQ(b.closures.size(), 1u);
  const auto& c = b.closures[0];
  EXPECT_EQ(c.cut, "cuts[0]");
  ASSERT_GE(c.from, 0);
  ASSERT_GE(c.to, 0);
  EXPECT_EQ(b.branches[size_t(c.from)].end, "cut cuts[0]");
  EXPECT_EQ(b.branches[size_t(c.to)].start, "cut cuts[0]");
  EXPECT_GT(b.branches[size_t(c.from)].u[1], 0.9);  // it ends near u = 1 ...
  EXPECT_LT(b.branches[size_t(c.to)].u[0], 0.1);    // ... and the other starts near u = 0
  const std::string html = read_text(dir / "out" / "report.html");
  EXPECT_NE(html.find("<path class=\"closure\" data-cut=\"cuts[0]\""), std::string::npos);
  EXPECT_NE(html.find("<caption>closures across cuts</caption>"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexsweep
