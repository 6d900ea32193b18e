// A sweep around a cut handle (issue 15): the procedural torus cut once gives
// one closed conforming hex mesh (no duplicate vertices on the cut, every
// interior face shared by two hexes, no boundary inside the shape), blocks as
// derived by hand, volume within 1 %, patches certified with C0 interfaces at
// machine precision; a cut through a genus-0 shape is a config error.
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>

#include "field/cut_fixture.h"
#include "field/sweep_config_json.h"
#include "iga_export/gismo_xml.h"
#include "iga_export/mfem_nurbs.h"
#include "iga_export/patch_topology.h"
#include "mesh/error.h"
#include "quality/hex_faces.h"
#include "shapes/closed_tube.h"
#include "shapes/procedural.h"
#include "shapes/robust_shapes.h"
#include "spline/fit_multipatch.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {
namespace {

using hexsweep::testing::cut_at;

// Runs `f`, which must throw an E whose message holds `part`.
template <class E, class F>
void expect_error(F&& f, const std::string& part) {
  try {
    f();
    FAIL() << "no error (expected one saying: " << part << ")";
  } catch (const E& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

HexmeshPipelineConfig torus_config() {
  HexmeshPipelineConfig config;
  config.sweep.source = "torus_cut.json";
  config.sweep.cuts = {cut_at({3, 0, 0}, {0, 1, 0}, 1.5)};
  config.sweep.slices = 200;
  config.tetra.tet_size = 0.06;  // keeps the suite fast
  return config;
}

// The closed-mesh and export checks every sweep closed across cuts must pass.
// `inside(c)`: true for a point well inside the shape (no boundary face there).
void expect_closed_mesh(const char* name, const HexmeshPipelineResult& r,
                        const std::function<bool(const Vec3&)>& inside, double volume_limit = 0.01,
                        bool* mfem_written = nullptr) {
  const HexStageResult& h = r.hex;
  const HexMesh& m = h.mesh;
  std::cout << name << ": " << m.H.rows() << " hexes, layout " << r.layout_stats.resolution.n_u << "x"
            << r.layout_stats.resolution.n_v << "+" << r.layout_stats.resolution.n_ring << ", n_w " << h.sweep.n_w
            << ", rotation " << h.sweep.seam_rotation << ", SJ min " << h.quality.min << " mean " << h.quality.mean
            << ", blocks " << h.base_complex.blocks.size() << ", volume error " << h.fidelity.volume_error;
  Eigen::Index worst = 0;
  h.scaled_jacobian.minCoeff(&worst);
  std::cout << ", worst hex in layer " << h.sweep.hex_layer[worst] << " patch " << h.sweep.hex_patch[worst] << "\n";
  ASSERT_TRUE(h.sweep.closed);
  EXPECT_EQ(h.quality.inverted, 0);
  EXPECT_LE(h.fidelity.volume_error, volume_limit);

  // No two vertices at one place (the cut's copies were merged).
  const double diag = bounding_box_diagonal(m.V);
  std::map<std::array<long long, 3>, int> cells;
  int coincident = 0;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    std::array<long long, 3> key;
    for (int k = 0; k < 3; ++k) key[size_t(k)] = (long long)std::llround(m.V(v, k) / (1e-7 * diag));
    coincident += cells[key]++ > 0;
  }
  EXPECT_EQ(coincident, 0);

  // Conforming and closed: faces shared by at most two hexes, the boundary
  // quads are the torus' surface only (none inside the tube, e.g. on the cut).
  const HexFaces F = hex_faces(m);
  int boundary = 0, inside_faces = 0;
  for (Eigen::Index f = 0; f < F.faces.rows(); ++f) {
    if (!F.is_boundary_face(int(f))) continue;
    ++boundary;
    Vec3 c = Vec3::Zero();
    for (int k = 0; k < 4; ++k) c += m.V.row(F.faces(f, k)).transpose();
    c /= 4;
    inside_faces += inside(c);
  }
  EXPECT_GT(boundary, 0);
  EXPECT_EQ(inside_faces, 0);
  const HexBoundary b = hex_boundary(F);
  std::map<std::pair<int, int>, int> boundary_edges;
  for (Eigen::Index q = 0; q < b.quads.rows(); ++q)
    for (int k = 0; k < 4; ++k) {
      int a = b.quads(q, k), c = b.quads(q, (k + 1) % 4);
      ++boundary_edges[{std::min(a, c), std::max(a, c)}];
    }
  for (const auto& [e, n] : boundary_edges) ASSERT_EQ(n, 2) << "boundary edge " << e.first << "-" << e.second;

  // Fitting: one patch per block, all certified, C0 across the cut.
  FitConfig fit;
  FitReport report;
  const Multipatch mp = fit_multipatch(m, h.base_complex, fit, &r.surface.mesh, &report);
  EXPECT_EQ(report.certified, int(h.base_complex.blocks.size()));
  EXPECT_LE(report.interface_gap, 1e-12 * diag);
  EXPECT_EQ(mp.patches.size(), h.base_complex.blocks.size());

  // Export rules. MFEM identifies patch edges by their two end corners: no two
  // block edges may join the same corners along different grid lines.
  std::map<std::pair<int, int>, int> edge_middle;
  for (const BaseComplexBlock& bl : h.base_complex.blocks) {
    const int n[3] = {bl.a, bl.b, bl.c};
    for (int d = 0; d < 3; ++d)
      for (int f = 0; f < 4; ++f) {
        // The grid vertex next to the edge's lower-numbered end tells edges apart.
        int lo[3], hi[3], next_lo[3], next_hi[3];
        const int o1 = (d + 1) % 3, o2 = (d + 2) % 3;
        lo[d] = 0, hi[d] = n[d], next_lo[d] = 1, next_hi[d] = n[d] - 1;
        lo[o1] = hi[o1] = next_lo[o1] = next_hi[o1] = (f & 1) ? n[o1] : 0;
        lo[o2] = hi[o2] = next_lo[o2] = next_hi[o2] = (f & 2) ? n[o2] : 0;
        const int a = bl.vertex(lo[0], lo[1], lo[2]), c = bl.vertex(hi[0], hi[1], hi[2]);
        const int m = a < c ? bl.vertex(next_lo[0], next_lo[1], next_lo[2]) : bl.vertex(next_hi[0], next_hi[1], next_hi[2]);
        ASSERT_NE(a, c);
        auto [it, fresh] = edge_middle.insert({{std::min(a, c), std::max(a, c)}, m});
        if (!fresh) {
          EXPECT_EQ(it->second, m) << "two block edges join vertices " << a << " and " << c;
        }
      }
  }
  // A layout that comes back turned can make a knot-vector class meet itself
  // reversed: MFEM cannot hold that (run_pipeline leaves patches.mfem out).
  // Without a turn MFEM's file must be written and read back.
  bool mfem_ok = true;
  try {
    EXPECT_EQ(read_mfem_nurbs(mfem_nurbs_string(mp), "ring.mfem").patches.size(), mp.patches.size());
  } catch (const OutputError&) {
    mfem_ok = false;
  }
  if (h.sweep.seam_rotation == 0) {
    EXPECT_TRUE(mfem_ok);
  }
  if (mfem_written) *mfem_written = mfem_ok;
  EXPECT_NO_THROW(gismo_xml_string(mp));
  // The interfaces the corners induce (MFEM, GeoPDEs) are the fitter's.
  std::vector<PatchInterface> interfaces;
  std::vector<PatchBoundary> sides;
  ASSERT_TRUE(iga::topology_from_corner_ids(iga::corner_ids_from_interfaces(mp), interfaces, sides));
  EXPECT_EQ(interfaces.size(), mp.interfaces.size());
  for (const PatchInterface& f : mp.interfaces) EXPECT_LE(iga::interface_mismatch(mp, f), 1e-9 * diag);
}

// A ring (one cut, no branches): the closed-mesh checks, and the blocks by
// hand: the five-patch layout's four singular curves close into loops
// (gcd(q, 4) of them when the layout comes back turned by q quarters: each
// loop runs 4 / gcd round), so without the seams its five patches would be
// rings; the cut and the layers a third and two thirds round make each ring
// three cuboids: 15 blocks.
void expect_closed_ring(const char* name, const HexmeshPipelineResult& r,
                        const std::function<bool(const Vec3&)>& inside, double volume_limit = 0.01) {
  bool mfem_written = false;
  expect_closed_mesh(name, r, inside, volume_limit, &mfem_written);
  const HexStageResult& h = r.hex;
  // Around a ring a turned layout always meets itself reversed.
  EXPECT_EQ(mfem_written, h.sweep.seam_rotation == 0);
  EXPECT_EQ(h.base_complex.singular_curves, std::gcd(h.sweep.seam_rotation, 4));
  EXPECT_EQ(h.base_complex.seam_sheets, 3);
  EXPECT_EQ(h.base_complex.blocks.size(), 15u);
}

TEST(ClosedSweep, TorusWithOneCut) {
  const HexmeshPipelineResult r = run_hexmesh_pipeline(shapes::torus(3.0, 1.0, 32), "torus", torus_config());
  expect_closed_ring("torus", r, [](const Vec3& c) { return std::hypot(std::hypot(c.x(), c.y()) - 3.0, c.z()) < 0.8; });
  EXPECT_GE(r.hex.quality.min, 0.6);
}

TEST(ClosedSweep, TwistedEllipticRing) {
  // The ellipse turns by half a turn around the ring, so the layout's corners
  // come back turned by two quarters: the first layout is renumbered by 2.
  HexmeshPipelineConfig config = torus_config();
  const HexmeshPipelineResult r =
      run_hexmesh_pipeline(shapes::twisted_elliptic_ring(3.0, 1.0, 0.6, 32), "twisted ring", config);
  expect_closed_ring("twisted ring", r,
                     [](const Vec3& c) { return std::hypot(std::hypot(c.x(), c.y()) - 3.0, c.z()) < 0.5; });
  EXPECT_EQ(r.hex.sweep.seam_rotation, 2);
  EXPECT_GE(r.hex.quality.min, 0.5);
}

TEST(ClosedSweep, CutThroughACylinderDoesNotSeparateAHandle) {
  HexmeshPipelineConfig config = torus_config();
  config.sweep.cuts = {cut_at({0, 0, 2}, {0, 0, 1}, 1.5)};
  expect_error<ConfigError>([&] { run_hexmesh_pipeline(shapes::cylinder(1.0, 4.0, 24), "cylinder", config); },
                            "torus_cut.json: cuts[0]: the cut does not separate a handle");
}

}  // namespace
}  // namespace hexsweep

namespace hexsweep {
namespace {

TEST(ClosedSweep, TrefoilKnot) {
  // A knotted ring: the tube around the trefoil, cut across at t = 0 (centre
  // (0, -1, 0), tangent (5, 0, -3)).
  HexmeshPipelineConfig config = torus_config();
  config.sweep.cuts = {cut_at({0, -1, 0}, {5, 0, -3}, 0.7)};
  config.tetra.tet_size = 0.04;  // the tube is thin for its bounding box
  config.sweep.slices = 150;
  const HexmeshPipelineResult r = run_hexmesh_pipeline(shapes::trefoil_knot(0.45, 20), "trefoil", config);
  // The tube bends with a radius about twice its own, so the flat hex faces
  // along it lose more volume than on the torus: 2 % measured.
  expect_closed_ring("trefoil", r, [](const Vec3&) { return false; }, 0.03);
  // An odd quarter turn on return: the layouts were rebuilt square.
  EXPECT_EQ(r.hex.sweep.seam_rotation % 2, 1);
  EXPECT_EQ(r.layout_stats.resolution.n_u, r.layout_stats.resolution.n_v);
  EXPECT_GE(r.hex.quality.min, 0.5);
}

}  // namespace
}  // namespace hexsweep

// Cuts with a branching sweep: every loop closes across its cut between two
// branches (branching_sweep.h).
namespace hexsweep {
namespace {

HexmeshPipelineResult run_cut_shape(const std::string& name,
                                    const std::function<void(SweepConfig&)>& edit = {}) {
  const auto list = shapes::cut_shapes();
  const auto it =
      std::find_if(list.begin(), list.end(), [&](const shapes::RobustShape& s) { return s.name == name; });
  EXPECT_NE(it, list.end());
  HexmeshPipelineConfig config;
  config.sweep = parse_sweep_config(nlohmann::json::parse(it->config_json), name + ".json");
  if (edit) edit(config.sweep);
  return run_hexmesh_pipeline(it->surface, name, config);
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

TEST(ClosedSweep, ThetaWithTwoCutsMergesAndSplitsAndClosesAcrossBoth) {
  // Genus 2: the sweep starts on the x < 0 sides of both cuts, the two fronts
  // merge at the left side, run along the middle bar and split at the right
  // side into the two branches that end on the cuts' other sides.
  const HexmeshPipelineResult r = run_cut_shape("theta");
  ASSERT_TRUE(r.branching.has_value());
  const BranchingSummary& b = *r.branching;
  ASSERT_EQ(b.structure.events.size(), 2u);
  int splits = 0;
  for (const SweepEvent& e : b.structure.events) splits += e.kind == SweepEvent::Kind::split;
  EXPECT_EQ(splits, 1);
  ASSERT_EQ(b.closures.size(), 2u);
  for (const SweepClosure& c : b.closures) {
    // From a part of the split to a part of the merge.
    const int from_event = b.structure.branches[size_t(c.from)].start_event;
    const int to_event = b.structure.branches[size_t(c.to)].end_event;
    ASSERT_GE(from_event, 0);
    ASSERT_GE(to_event, 0);
    EXPECT_EQ(b.structure.events[size_t(from_event)].kind, SweepEvent::Kind::split);
    EXPECT_EQ(b.structure.events[size_t(to_event)].kind, SweepEvent::Kind::merge);
    EXPECT_LT(b.structure.branches[size_t(c.to)].start_event, 0);
    EXPECT_LT(b.structure.branches[size_t(c.from)].end_event, 0);
    // The cut ties the two layouts: one size (turned by an odd quarter: swapped).
    auto rf = b.resolution[size_t(c.from)], rt = b.resolution[size_t(c.to)];
    if (c.rotation % 2) std::swap(rt.n_u, rt.n_v);
    EXPECT_EQ(rf.n_u, rt.n_u);
    EXPECT_EQ(rf.n_v, rt.n_v);
  }
  // Both cuts are block boundaries.
  EXPECT_EQ(r.hex.base_complex.seam_sheets, 2);
  const double w = 2.0, hh = 1.5;
  const std::vector<std::array<Vec3, 2>> bars = {{Vec3(-w, hh, 0), Vec3(w, hh, 0)},
                                                 {Vec3(-w, -hh, 0), Vec3(w, -hh, 0)},
                                                 {Vec3(-w, -hh, 0), Vec3(-w, hh, 0)},
                                                 {Vec3(w, -hh, 0), Vec3(w, hh, 0)},
                                                 {Vec3(-w, 0, 0), Vec3(w, 0, 0)}};
  expect_closed_mesh(
      "theta", r,
      [&](const Vec3& c) {
        double d = 1e300;
        for (const auto& s : bars) d = std::min(d, distance_to_segment(c, s[0], s[1]));
        return d < 0.2;
      },
      0.015);
  EXPECT_GE(r.hex.quality.min, 0.4);
}

TEST(ClosedSweep, RingWithAMinimumArmAndAMaximumArmClosesAcrossItsCut) {
  // The loop takes an arm in (a merge from the arm's minimum) and gives one
  // off (a split into the arm ending at its maximum) of the same size.
  const HexmeshPipelineResult r = run_cut_shape("armed_ring");
  ASSERT_TRUE(r.branching.has_value());
  ASSERT_EQ(r.branching->closures.size(), 1u);
  ASSERT_EQ(r.branching->structure.events.size(), 2u);
  EXPECT_EQ(r.hex.base_complex.seam_sheets, 1);
  const double c60 = 0.5, s60 = std::sqrt(3.0) / 2;
  expect_closed_mesh("armed ring", r, [&](const Vec3& c) {
    const bool in_ring = std::hypot(std::hypot(c.x(), c.y()) - 3.0, c.z()) < 0.35;
    const bool in_arm =
        distance_to_segment(c, Vec3(3 * c60, 3 * s60, 0), Vec3(4.4 * c60, 4.4 * s60, 0)) < 0.2 ||
        distance_to_segment(c, Vec3(3 * c60, -3 * s60, 0), Vec3(4.4 * c60, -4.4 * s60, 0)) < 0.2;
    return in_ring || in_arm;
  });
  EXPECT_GT(r.hex.quality.min, 0.05);
}

TEST(ClosedSweep, TwoCutsOnOneLoopGiveTwoArcsClosedAcrossBoth) {
  // The torus cut at +x and at -x, the normals the same way round the ring:
  // the level sets are two disks, one per half (two branches, no event), and
  // each half closes onto the other across both cuts.
  HexmeshPipelineConfig config = torus_config();
  config.sweep.cuts = {cut_at({3, 0, 0}, {0, 1, 0}, 1.5), cut_at({-3, 0, 0}, {0, -1, 0}, 1.5)};
  config.sweep.cuts[1].where = "cuts[1]";
  const HexmeshPipelineResult r = run_hexmesh_pipeline(shapes::torus(3.0, 1.0, 32), "torus", config);
  ASSERT_TRUE(r.branching.has_value());
  EXPECT_EQ(r.branching->structure.branches.size(), 2u);
  EXPECT_TRUE(r.branching->structure.events.empty());
  ASSERT_EQ(r.branching->closures.size(), 2u);
  EXPECT_NE(r.branching->closures[0].from, r.branching->closures[1].from);
  // The two turns add up to whole turns round the ring.
  EXPECT_EQ((r.branching->closures[0].rotation + r.branching->closures[1].rotation) % 4, 0);
  bool mfem_written = false;
  expect_closed_mesh(
      "torus, two cuts", r,
      [](const Vec3& c) { return std::hypot(std::hypot(c.x(), c.y()) - 3.0, c.z()) < 0.8; }, 0.01,
      &mfem_written);
  EXPECT_TRUE(mfem_written);  // the two half turns make a whole one: no class meets itself reversed
  EXPECT_GE(r.hex.quality.min, 0.6);
}

TEST(ClosedSweep, TwoCutsOnOneLoopTurnedAgainstEachOtherAreAConfigError) {
  HexmeshPipelineConfig config = torus_config();
  config.sweep.cuts = {cut_at({3, 0, 0}, {0, 1, 0}, 1.5), cut_at({-3, 0, 0}, {0, 1, 0}, 1.5)};
  config.sweep.cuts[1].where = "cuts[1]";
  expect_error<ConfigError>([&] { run_hexmesh_pipeline(shapes::torus(3.0, 1.0, 32), "torus", config); },
                            "turn the normals of several cuts on one loop the same way round it");
}

TEST(ClosedSweep, ALoopThatLosesCellsToABranchItNeverGetsBackIsATopologyError) {
  // Only the arm at +60 degrees as a maximum: the loop splits it off and no
  // merge gives its cells back, so the cut's two layouts cannot be one size.
  expect_error<TopologyError>([] { run_cut_shape("armed_ring", [](SweepConfig& s) { s.min.clear(); }); },
                              "a loop around a cut must get back every cell a split takes off it");
}

}  // namespace
}  // namespace hexsweep
