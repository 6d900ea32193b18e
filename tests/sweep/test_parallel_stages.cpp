// Parallel stages against their serial results on a real mesh (the twisted
// U-tube's sweep from analytic layouts, 10k-40k hexes): the hex assembly,
// the optimiser's mesh structure and the optimiser itself give the same bits
// on one thread as on two, and hex_structure (filed per vertex, in parallel)
// gives what the global sort it replaced gave (reference_hex_structure below:
// the code before, kept here as the reference).
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>

#include "geometry/surface_projector.h"
#include "mesh/error.h"
#include "optimize/hex_structure.h"
#include "optimize/optimize_hex_mesh.h"
#include "sweep/assemble_hexes.h"
#include "synthetic_layouts.h"

namespace hexsweep {
namespace {

// The sort-based hex_structure as it was before the per-vertex version.
HexStructure reference_hex_structure(const HexMesh& mesh, double feature_angle_degrees = 50.0,
                                     const std::vector<char>* locked = nullptr) {
  HexStructure s;
  const int nv = int(mesh.V.rows()), nh = int(mesh.H.rows());
  // Faces: sort by their sorted vertex ids; unmatched faces are the boundary.
  struct FaceKey {
    std::array<int, 4> key;
    int hex, face;
  };
  // The keys are filled and sorted in parallel: the result does not depend on
  // the thread count (edge keys are unique after sorting; of two equal face
  // keys, an interior face, neither is kept).
  std::vector<FaceKey> faces(size_t(nh) * 6);
  tbb::parallel_for(0, nh, [&](int h) {
    for (int f = 0; f < 6; ++f) {
      FaceKey& k = faces[size_t(h) * 6 + size_t(f)];
      for (int c = 0; c < 4; ++c) k.key[size_t(c)] = mesh.H(h, hex_topology::faces[f][c]);
      std::sort(k.key.begin(), k.key.end());
      k.hex = h;
      k.face = f;
    }
  });
  tbb::parallel_sort(faces.begin(), faces.end(),
                     [](const FaceKey& a, const FaceKey& b) { return a.key < b.key; });
  std::vector<std::array<int, 4>> bq;
  std::vector<int> bqh;
  for (size_t i = 0; i < faces.size();) {
    size_t j = i;
    while (j < faces.size() && faces[j].key == faces[i].key) ++j;
    if (j - i > 2)
      throw InputError("mesh", "a quad face is shared by more than two hexes (non-conforming mesh)");
    if (j - i == 1) {
      std::array<int, 4> q;
      for (int c = 0; c < 4; ++c) q[size_t(c)] = mesh.H(faces[i].hex, hex_topology::faces[faces[i].face][c]);
      bq.push_back(q);
      bqh.push_back(faces[i].hex);
    }
    i = j;
  }
  s.boundary_quads.resize(Eigen::Index(bq.size()), 4);
  s.boundary_quad_hex.resize(Eigen::Index(bq.size()));
  for (size_t i = 0; i < bq.size(); ++i) {
    for (int c = 0; c < 4; ++c) s.boundary_quads(Eigen::Index(i), c) = bq[i][size_t(c)];
    s.boundary_quad_hex[Eigen::Index(i)] = bqh[i];
  }

  // Edges with valence.
  auto key = [](int a, int b) {
    if (a > b) std::swap(a, b);
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  std::vector<std::uint64_t> keys(size_t(nh) * 12);
  tbb::parallel_for(0, nh, [&](int h) {
    for (size_t e = 0; e < 12; ++e)
      keys[size_t(h) * 12 + e] =
          key(mesh.H(h, hex_topology::edges[e][0]), mesh.H(h, hex_topology::edges[e][1]));
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  for (size_t i = 0; i < keys.size();) {
    size_t j = i;
    while (j < keys.size() && keys[j] == keys[i]) ++j;
    s.edges.push_back({int(keys[i] >> 32), int(keys[i] & 0xffffffffu)});
    s.edge_valence.push_back(int(j - i));
    i = j;
  }
  const size_t ne = s.edges.size();
  auto edge_index = [&](int a, int b) {
    const std::uint64_t k = key(a, b);
    // keys are sorted and unique after the loop above: binary search in `edges`.
    size_t lo = 0, hi = ne;
    while (lo < hi) {
      const size_t mid = (lo + hi) / 2;
      if (key(s.edges[mid][0], s.edges[mid][1]) < k)
        lo = mid + 1;
      else
        hi = mid;
    }
    return lo;
  };
  s.edge_on_boundary.assign(ne, 0);
  s.edge_is_curve.assign(ne, 0);
  // Boundary edges: their two boundary quads give the dihedral angle.
  std::vector<std::array<int, 2>> edge_quads(ne, {-1, -1});
  for (int q = 0; q < s.boundary_quads.rows(); ++q)
    for (int c = 0; c < 4; ++c) {
      const size_t e = edge_index(s.boundary_quads(q, c), s.boundary_quads(q, (c + 1) % 4));
      s.edge_on_boundary[e] = 1;
      if (edge_quads[e][0] < 0)
        edge_quads[e][0] = q;
      else
        edge_quads[e][1] = q;
    }
  auto quad_normal = [&](int q) {
    const Vec3 p0 = mesh.V.row(s.boundary_quads(q, 0)), p1 = mesh.V.row(s.boundary_quads(q, 1));
    const Vec3 p2 = mesh.V.row(s.boundary_quads(q, 2)), p3 = mesh.V.row(s.boundary_quads(q, 3));
    return Vec3((p2 - p0).cross(p3 - p1).normalized());
  };
  const double cos_feature = std::cos(feature_angle_degrees * 3.14159265358979323846 / 180.0);
  for (size_t e = 0; e < ne; ++e) {
    if (s.edge_on_boundary[e]) {
      // Geometric: a valence-1 edge on a smooth part of the surface (the rim of
      // a dome cap) is no feature and its vertices may slide on the surface.
      bool feature = true;
      if (edge_quads[e][1] >= 0)
        feature = quad_normal(edge_quads[e][0]).dot(quad_normal(edge_quads[e][1])) < cos_feature;
      s.edge_is_curve[e] = feature;
      s.feature_edge_count += feature;
    } else if (s.edge_valence[e] != 4) {
      s.edge_is_curve[e] = 1;
      ++s.singular_edge_count;
    }
  }

  s.neighbours.assign(size_t(nv), {});
  s.boundary_neighbours.assign(size_t(nv), {});
  std::vector<std::vector<int>> curve_nb(static_cast<size_t>(nv));
  for (size_t e = 0; e < ne; ++e) {
    const int a = s.edges[e][0], b = s.edges[e][1];
    s.neighbours[size_t(a)].push_back(b);
    s.neighbours[size_t(b)].push_back(a);
    if (s.edge_on_boundary[e]) {
      s.boundary_neighbours[size_t(a)].push_back(b);
      s.boundary_neighbours[size_t(b)].push_back(a);
    }
    if (s.edge_is_curve[e]) {
      curve_nb[size_t(a)].push_back(b);
      curve_nb[size_t(b)].push_back(a);
    }
  }
  s.vertex_hexes.assign(size_t(nv), {});
  for (int h = 0; h < nh; ++h)
    for (int c = 0; c < 8; ++c) s.vertex_hexes[size_t(mesh.H(h, c))].push_back(h);

  s.mobility.assign(size_t(nv), VertexMobility::free);
  s.curve_neighbours.assign(size_t(nv), {-1, -1});
  for (int v = 0; v < nv; ++v) {
    const bool boundary = !s.boundary_neighbours[size_t(v)].empty();
    const size_t nc = curve_nb[size_t(v)].size();
    if (s.vertex_hexes[size_t(v)].empty() || (locked && (*locked)[size_t(v)])) {
      s.mobility[size_t(v)] = VertexMobility::fixed;
    } else if (nc == 0) {
      s.mobility[size_t(v)] = boundary ? VertexMobility::surface : VertexMobility::free;
    } else if (nc == 2) {
      s.mobility[size_t(v)] = VertexMobility::curve;
      s.curve_neighbours[size_t(v)] = {curve_nb[size_t(v)][0], curve_nb[size_t(v)][1]};
    } else {
      s.mobility[size_t(v)] = VertexMobility::fixed;
    }
  }
  return s;
}

template <class F>
auto on_threads(int n, F&& f) {
  tbb::task_arena arena(n);
  return arena.execute(std::forward<F>(f));
}

bool same_bits(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         std::memcmp(a.data(), b.data(), sizeof(double) * size_t(a.size())) == 0;
}

void expect_same_structure(const HexStructure& a, const HexStructure& b) {
  EXPECT_TRUE(a.boundary_quads == b.boundary_quads);
  EXPECT_TRUE(a.boundary_quad_hex == b.boundary_quad_hex);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.edge_valence, b.edge_valence);
  EXPECT_EQ(a.edge_on_boundary, b.edge_on_boundary);
  EXPECT_EQ(a.edge_is_curve, b.edge_is_curve);
  EXPECT_EQ(a.mobility, b.mobility);
  EXPECT_EQ(a.curve_neighbours, b.curve_neighbours);
  EXPECT_EQ(a.neighbours, b.neighbours);
  EXPECT_EQ(a.boundary_neighbours, b.boundary_neighbours);
  EXPECT_EQ(a.vertex_hexes, b.vertex_hexes);
  EXPECT_EQ(a.singular_edge_count, b.singular_edge_count);
  EXPECT_EQ(a.feature_edge_count, b.feature_edge_count);
}

struct Tube {
  explicit Tube(const LayoutResolution& res = {8, 8, 4}, int slices = 120)
      : layouts(testing::tube_layouts(testing::twisted_u_tube_spec(), res, slices, 0.02, 0.98)) {}
  SurfaceMesh surface = shapes::twisted_u_tube(48);
  SurfaceProjector projector{surface};
  std::vector<SliceLayout> layouts;
};

SweepHexes assemble(const Tube& t, SweepEnd ends) {
  AssembleConfig c;
  c.ends = ends;
  return assemble_hexes(chain_graph(t.layouts), &t.projector, c);
}

std::vector<char> corners_locked(const SweepHexes& sh) {
  std::vector<char> locked(size_t(sh.mesh.V.rows()), 0);
  for (int v : sh.corner_vertices) locked[size_t(v)] = 1;
  return locked;
}

TEST(ParallelStages, AssemblyOnTwoThreadsIsTheSerialOne) {
  const Tube t;
  for (SweepEnd ends : {SweepEnd::cap, SweepEnd::padded}) {
    const SweepHexes one = on_threads(1, [&] { return assemble(t, ends); });
    const SweepHexes two = on_threads(2, [&] { return assemble(t, ends); });
    ASSERT_GT(one.mesh.H.rows(), 10000);
    EXPECT_EQ(one.padded, two.padded);
    EXPECT_TRUE(same_bits(one.mesh.V, two.mesh.V));
    EXPECT_TRUE(one.mesh.H == two.mesh.H);
    EXPECT_TRUE(one.hex_patch == two.hex_patch);
    EXPECT_TRUE(one.hex_layer == two.hex_layer);
    EXPECT_TRUE(one.vertex_label == two.vertex_label);
    EXPECT_EQ(one.flipped, two.flipped);
    EXPECT_EQ(one.corner_vertices, two.corner_vertices);
  }
}

TEST(ParallelStages, HexStructureIsTheGlobalSortsOne) {
  const Tube t;
  for (SweepEnd ends : {SweepEnd::cap, SweepEnd::padded}) {
    const SweepHexes sh = assemble(t, ends);
    const std::vector<char> locked = corners_locked(sh);
    const HexStructure ref = reference_hex_structure(sh.mesh, 50.0, &locked);
    EXPECT_GT(ref.singular_edge_count, 0);
    EXPECT_GT(ref.feature_edge_count, 0);
    expect_same_structure(on_threads(1, [&] { return hex_structure(sh.mesh, 50.0, &locked); }), ref);
    expect_same_structure(on_threads(2, [&] { return hex_structure(sh.mesh, 50.0, &locked); }), ref);
  }
}

TEST(ParallelStages, HexStructureOfDegenerateAndNonConformingMeshes) {
  // A hex with a collapsed edge (vertex 1 at two corners) beside a regular
  // one: its degenerate edge and faces count as the global sort counted them.
  HexMesh m;
  m.V.resize(12, 3);
  for (int i = 0; i < 12; ++i) m.V.row(i) << i % 3, (i / 3) % 2, i / 6;
  m.H.resize(2, 8);
  m.H.row(0) << 0, 1, 4, 3, 6, 7, 10, 9;
  m.H.row(1) << 1, 1, 5, 4, 7, 8, 11, 10;
  expect_same_structure(hex_structure(m), reference_hex_structure(m));
  // One face in three hexes.
  HexMesh three = m;
  three.H.resize(3, 8);
  for (int h = 0; h < 3; ++h) three.H.row(h) = m.H.row(0);
  EXPECT_THROW(hex_structure(three), InputError);
  EXPECT_THROW(reference_hex_structure(three), InputError);
}

TEST(ParallelStages, OptimiserOnTwoThreadsIsTheSerialOne) {
  // Interior vertices jittered and a target above most hexes' quality, so the
  // optimisation passes (their active sets and ring) run on most of the mesh
  // (a coarser sweep: the pattern search is slow).
  const Tube t({6, 6, 3}, 40);
  SweepHexes sh = assemble(t, SweepEnd::cap);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.02, 0.02);
  const HexStructure s = hex_structure(sh.mesh);
  for (int v = 0; v < sh.mesh.V.rows(); ++v)
    if (s.boundary_neighbours[size_t(v)].empty())
      sh.mesh.V.row(v) += Eigen::RowVector3d(d(rng), d(rng), d(rng));
  OptimizeConfig c;
  c.target = 0.9;
  c.optimization_passes = 2;
  const std::vector<char> locked = corners_locked(sh);
  HexMesh one = sh.mesh, two = sh.mesh;
  const OptimizeResult r1 = on_threads(1, [&] { return optimize_hex_mesh(one, &t.projector, c, &locked); });
  const OptimizeResult r2 = on_threads(2, [&] { return optimize_hex_mesh(two, &t.projector, c, &locked); });
  EXPECT_FALSE(same_bits(one.V, sh.mesh.V));  // it moved vertices
  EXPECT_TRUE(same_bits(one.V, two.V));
  EXPECT_EQ(r1.min_quality, r2.min_quality);
  EXPECT_EQ(r1.mean_quality, r2.mean_quality);
  EXPECT_EQ(r1.inverted, r2.inverted);
  EXPECT_EQ(r1.fixed_vertices, r2.fixed_vertices);
}

}  // namespace
}  // namespace hexsweep
