// Base complex of a hex mesh (docs/base-complex.md):
//   1. singular edges: interior valence != 4, boundary valence != 2;
//   2. separatrix sheets: every interior face at a singular edge, grown across
//      regular interior edges to the opposite face of the four around the edge;
//      a sheet ends at the boundary and at singular edges;
//   3. blocks: hexes connected through interior faces that are not on a sheet;
//   4. per block a structured grid, found by walking hex to hex and carrying the
//      integer grid frame across each face. A block that closes up on itself
//      (the walk meets a hex with a different frame) gets an extra "seam" sheet
//      through a face where the frames disagree, and steps 3-4 are repeated.
#include "quality/compute_base_complex.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <deque>
#include <map>
#include <string>

#include "mesh/error.h"
#include "quality/block_conflicts.h"
#include "quality/hex_faces.h"

namespace hexsweep {

namespace {

using Vec3i = Eigen::Vector3i;

// Local (x, y, z) in {0,1}^3 of VTK hex node n.
constexpr int node_local[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                  {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

// Integer grid frame of a hex inside its block: grid position of node n is
// origin + x_n * axis[0] + y_n * axis[1] + z_n * axis[2].
struct Frame {
  Vec3i origin = Vec3i::Zero();
  std::array<Vec3i, 3> axis{Vec3i::UnitX(), Vec3i::UnitY(), Vec3i::UnitZ()};
  Vec3i node(int n) const {
    return origin + node_local[n][0] * axis[0] + node_local[n][1] * axis[1] + node_local[n][2] * axis[2];
  }
  bool operator==(const Frame& o) const {
    return origin == o.origin && axis[0] == o.axis[0] && axis[1] == o.axis[1] && axis[2] == o.axis[2];
  }
};

constexpr bool on_face(int lf, int n) {
  for (int k = 0; k < 4; ++k)
    if (hex_topology::faces[lf][k] == n) return true;
  return false;
}

// off_face.n[lf][n]: for node n on local face lf, its neighbour off the face.
struct OffFace {
  int n[6][8];
};
constexpr OffFace make_off_face() {
  OffFace t{};
  for (int lf = 0; lf < 6; ++lf)
    for (int n = 0; n < 8; ++n) {
      t.n[lf][n] = -1;
      if (!on_face(lf, n)) continue;
      for (int k = 0; k < 3; ++k)
        if (!on_face(lf, hex_topology::corner_frames[n][k])) t.n[lf][n] = hex_topology::corner_frames[n][k];
    }
  return t;
}
constexpr OffFace off_face = make_off_face();

// Frame of hex h2 (local face lf2) glued to hex h (frame fr, local face lf):
// shared nodes keep their positions, the others are the mirror images of h's
// nodes across the shared face.
Frame transfer(const RowMatrixX8i& H, int h, const Frame& fr, int lf, int h2, int lf2) {
  std::array<Vec3i, 8> pos;
  for (int k2 = 0; k2 < 4; ++k2) {
    const int x2 = hex_topology::faces[lf2][k2], v = H(h2, x2);
    int n = hex_topology::faces[lf][0];
    for (int k = 1; k < 4; ++k)
      if (H(h, hex_topology::faces[lf][k]) == v) n = hex_topology::faces[lf][k];
    const Vec3i p = fr.node(n);
    pos[size_t(x2)] = p;
    pos[size_t(off_face.n[lf2][x2])] = 2 * p - fr.node(off_face.n[lf][n]);
  }
  Frame out;
  out.origin = pos[0];
  out.axis = {pos[1] - pos[0], pos[3] - pos[0], pos[4] - pos[0]};
  return out;
}

struct Sheets {
  const HexFaces& F;
  std::vector<char> singular;  // per edge
  std::vector<char> on_sheet;  // per face
  int face_edge(int f, int k) const {
    return F.hex_edge(F.face_hex(f, 0), hex_face_edges()[F.face_local(f, 0)][k]);
  }
  bool share_hex(int f, int g) const {
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b)
        if (F.face_hex(f, a) >= 0 && F.face_hex(f, a) == F.face_hex(g, b)) return true;
    return false;
  }
  // Marks the faces in `queue` and grows them across regular interior edges.
  void grow(std::deque<int> queue) {
    for (int f : queue) on_sheet[size_t(f)] = 1;
    while (!queue.empty()) {
      const int f = queue.front();
      queue.pop_front();
      for (int k = 0; k < 4; ++k) {
        const int e = face_edge(f, k);
        if (singular[size_t(e)] || F.edge_boundary[e]) continue;
        for (int s = F.edge_face_offset[size_t(e)]; s < F.edge_face_offset[size_t(e) + 1]; ++s) {
          const int g = F.edge_face[size_t(s)];
          if (g == f || share_hex(f, g) || on_sheet[size_t(g)]) continue;
          on_sheet[size_t(g)] = 1;
          queue.push_back(g);
        }
      }
    }
  }
};

struct BlockResult {
  BaseComplexBlock block;
  int conflict_face = -1;   // face where the walk met a different frame (-1: none)
  std::string problem;      // why the block is not a cuboid (empty: it is)
};

BlockResult extract_block(const RowMatrixX8i& H, const HexFaces& F, const std::vector<char>& on_sheet,
                          const std::vector<int>& hexes, int block_id, const Eigen::VectorXi& hex_block,
                          std::vector<Frame>& frame, std::vector<char>& seen) {
  BlockResult r;
  r.block.hexes = hexes;
  int best_score = -1;
  std::deque<int> queue{hexes.front()};
  frame[size_t(hexes.front())] = Frame();
  seen[size_t(hexes.front())] = 1;
  while (!queue.empty()) {
    const int h = queue.front();
    queue.pop_front();
    for (int lf = 0; lf < 6; ++lf) {
      const int f = F.hex_face(h, lf);
      if (F.is_boundary_face(f) || on_sheet[size_t(f)]) continue;
      const int side = F.face_hex(f, 0) == h ? 1 : 0;
      const int h2 = F.face_hex(f, side), lf2 = F.face_local(f, side);
      if (hex_block[h2] != block_id) continue;
      const Frame fr2 = transfer(H, h, frame[size_t(h)], lf, h2, lf2);
      if (!seen[size_t(h2)]) {
        seen[size_t(h2)] = 1;
        frame[size_t(h2)] = fr2;
        queue.push_back(h2);
      } else if (!(frame[size_t(h2)] == fr2)) {
        // Prefer a face across which the frames differ by a translation along the
        // face normal: the seam through it is a cross-section of the ring.
        const Frame& old = frame[size_t(h2)];
        const Vec3i d = old.origin - fr2.origin;
        const Vec3i step = (fr2.node(0) + fr2.node(6)) - (frame[size_t(h)].node(0) + frame[size_t(h)].node(6));
        const bool same_axes = old.axis == fr2.axis;
        const bool along = same_axes && d.cross(step).isZero();
        const int score = along ? 2 : 1;
        if (score > best_score) {
          best_score = score;
          r.conflict_face = f;
        }
      }
    }
  }
  if (r.conflict_face >= 0) return r;

  Vec3i lo = Vec3i::Constant(1 << 30), hi = Vec3i::Constant(-(1 << 30));
  for (int h : hexes)
    for (int n = 0; n < 8; ++n) {
      lo = lo.cwiseMin(frame[size_t(h)].node(n));
      hi = hi.cwiseMax(frame[size_t(h)].node(n));
    }
  const Vec3i ext = hi - lo;
  BaseComplexBlock& b = r.block;
  b.a = ext[0];
  b.b = ext[1];
  b.c = ext[2];
  const long cells = long(b.a) * b.b * b.c;
  if (cells != long(hexes.size())) {
    r.problem = "its " + std::to_string(hexes.size()) + " hexes span a " + std::to_string(b.a) + " x " +
                std::to_string(b.b) + " x " + std::to_string(b.c) + " grid";
    return r;
  }
  std::vector<char> cell_used(size_t(cells), 0);
  b.grid.assign(size_t(b.a + 1) * size_t(b.b + 1) * size_t(b.c + 1), -1);
  for (int h : hexes) {
    Vec3i cmin = Vec3i::Constant(1 << 30);
    for (int n = 0; n < 8; ++n) cmin = cmin.cwiseMin(frame[size_t(h)].node(n) - lo);
    const size_t cell = size_t(cmin[0] + b.a * (cmin[1] + b.b * cmin[2]));
    if (cell_used[cell]++) {
      r.problem = "two hexes occupy grid cell (" + std::to_string(cmin[0]) + ", " + std::to_string(cmin[1]) +
                  ", " + std::to_string(cmin[2]) + ")";
      return r;
    }
    for (int n = 0; n < 8; ++n) {
      const Vec3i p = frame[size_t(h)].node(n) - lo;
      int& slot = b.grid[size_t(p[0] + (b.a + 1) * (p[1] + (b.b + 1) * p[2]))];
      if (slot >= 0 && slot != H(h, n)) {
        r.problem = "grid point (" + std::to_string(p[0]) + ", " + std::to_string(p[1]) + ", " +
                    std::to_string(p[2]) + ") is two mesh vertices";
        return r;
      }
      slot = H(h, n);
    }
  }
  return r;
}

void singular_structure(const HexFaces& F, const std::vector<char>& singular, BaseComplex& bc) {
  const int ne = int(F.edges.rows());
  for (int e = 0; e < ne; ++e) {
    if (!singular[size_t(e)]) continue;
    int a = F.edges(e, 0), b = F.edges(e, 1);
    bc.singular_edges.push_back({std::min(a, b), std::max(a, b)});
    bc.singular_edge_valence.push_back(F.edge_valence[e]);
    bc.singular_edge_boundary.push_back(F.edge_boundary[e]);
  }
  const int ns = int(bc.singular_edges.size());
  // Vertex -> incident singular edges.
  const int nv = int(F.vertex_boundary.size());
  std::vector<int> off(size_t(nv) + 1, 0), inc(size_t(ns) * 2);
  for (const auto& e : bc.singular_edges) {
    ++off[size_t(e[0]) + 1];
    ++off[size_t(e[1]) + 1];
  }
  for (int v = 0; v < nv; ++v) off[size_t(v) + 1] += off[size_t(v)];
  std::vector<int> fill(off.begin(), off.end() - 1);
  for (int s = 0; s < ns; ++s)
    for (int v : bc.singular_edges[size_t(s)]) inc[size_t(fill[size_t(v)]++)] = s;
  // A singular node: where the number of singular edges is not 2, or where two
  // meet that differ in valence or in being on the boundary.
  std::vector<char> node(size_t(nv), 0);
  for (int v = 0; v < nv; ++v) {
    const int d = off[size_t(v) + 1] - off[size_t(v)];
    if (d == 0) continue;
    bool is_node = d != 2;
    if (d == 2) {
      const int s0 = inc[size_t(off[size_t(v)])], s1 = inc[size_t(off[size_t(v)]) + 1];
      is_node = bc.singular_edge_valence[size_t(s0)] != bc.singular_edge_valence[size_t(s1)] ||
                bc.singular_edge_boundary[size_t(s0)] != bc.singular_edge_boundary[size_t(s1)];
    }
    if (is_node) {
      node[size_t(v)] = 1;
      bc.singular_nodes.push_back(v);
    }
  }
  // Curves: walk from nodes along unvisited edges; what is left are closed loops.
  bc.singular_edge_curve.assign(size_t(ns), -1);
  auto walk = [&](int v, int s, int curve) {
    while (bc.singular_edge_curve[size_t(s)] < 0) {
      bc.singular_edge_curve[size_t(s)] = curve;
      const auto& e = bc.singular_edges[size_t(s)];
      v = e[0] == v ? e[1] : e[0];
      if (node[size_t(v)]) return;
      for (int k = off[size_t(v)]; k < off[size_t(v) + 1]; ++k)
        if (bc.singular_edge_curve[size_t(inc[size_t(k)])] < 0) {
          s = inc[size_t(k)];
          break;
        }
    }
  };
  int curves = 0;
  for (int v : bc.singular_nodes)
    for (int k = off[size_t(v)]; k < off[size_t(v) + 1]; ++k)
      if (bc.singular_edge_curve[size_t(inc[size_t(k)])] < 0) walk(v, inc[size_t(k)], curves++);
  for (int s = 0; s < ns; ++s)
    if (bc.singular_edge_curve[size_t(s)] < 0) walk(bc.singular_edges[size_t(s)][0], s, curves++);
  bc.singular_curves = curves;
}

// The interior face of block `b` across direction d at the middle of the
// block, in its first cell column; -1 if the mesh has no such face.
int mid_face(const HexFaces& F, const BaseComplexBlock& b, int d) {
  const int n = d == 0 ? b.a : (d == 1 ? b.b : b.c);
  std::array<int, 4> want;
  for (int q = 0; q < 4; ++q) {
    std::array<int, 3> ijk{};
    ijk[size_t(d)] = n / 2;
    ijk[size_t((d + 1) % 3)] = q & 1;
    ijk[size_t((d + 2) % 3)] = q >> 1;
    want[size_t(q)] = b.vertex(ijk[0], ijk[1], ijk[2]);
  }
  std::sort(want.begin(), want.end());
  for (int h : b.hexes)
    for (int lf = 0; lf < 6; ++lf) {
      const int f = F.hex_face(h, lf);
      std::array<int, 4> have{F.faces(f, 0), F.faces(f, 1), F.faces(f, 2), F.faces(f, 3)};
      std::sort(have.begin(), have.end());
      if (have == want) return f;
    }
  return -1;
}

}  // namespace

BaseComplex compute_base_complex(const HexMesh& mesh) { return compute_base_complex(mesh, Eigen::MatrixX4i()); }

BaseComplex compute_base_complex(const HexMesh& mesh, const Eigen::MatrixX4i& seam_faces) {
  const HexFaces F = hex_faces(mesh);
  const RowMatrixX8i H = mesh.H;
  const int nh = int(mesh.H.rows()), nf = int(F.faces.rows()), ne = int(F.edges.rows());
  BaseComplex bc;
  Sheets sheets{F, std::vector<char>(size_t(ne), 0), std::vector<char>(size_t(nf), 0)};
  for (int e = 0; e < ne; ++e) sheets.singular[size_t(e)] = !F.is_regular_edge(e);
  singular_structure(F, sheets.singular, bc);

  std::deque<int> seeds;
  for (int e = 0; e < ne; ++e) {
    if (!sheets.singular[size_t(e)]) continue;
    for (int s = F.edge_face_offset[size_t(e)]; s < F.edge_face_offset[size_t(e) + 1]; ++s) {
      const int f = F.edge_face[size_t(s)];
      if (!F.is_boundary_face(f) && !sheets.on_sheet[size_t(f)]) {
        sheets.on_sheet[size_t(f)] = 1;
        seeds.push_back(f);
      }
    }
  }
  sheets.grow(seeds);
  if (seam_faces.rows() > 0) {
    // Faces of the mesh whose corners are all seam corners, by sorted corners.
    std::vector<char> on_seam(size_t(mesh.V.rows()), 0);
    for (Eigen::Index q = 0; q < seam_faces.rows(); ++q)
      for (int k = 0; k < 4; ++k)
        if (seam_faces(q, k) >= 0 && seam_faces(q, k) < mesh.V.rows()) on_seam[size_t(seam_faces(q, k))] = 1;
    std::map<std::array<int, 4>, int> by_corners;
    for (int f = 0; f < nf; ++f) {
      std::array<int, 4> key{F.faces(f, 0), F.faces(f, 1), F.faces(f, 2), F.faces(f, 3)};
      if (!on_seam[size_t(key[0])] || !on_seam[size_t(key[1])] || !on_seam[size_t(key[2])] || !on_seam[size_t(key[3])])
        continue;
      std::sort(key.begin(), key.end());
      by_corners.emplace(key, f);
    }
    for (Eigen::Index q = 0; q < seam_faces.rows(); ++q) {
      std::array<int, 4> key{seam_faces(q, 0), seam_faces(q, 1), seam_faces(q, 2), seam_faces(q, 3)};
      std::sort(key.begin(), key.end());
      auto it = by_corners.find(key);
      if (it == by_corners.end() || F.is_boundary_face(it->second) || sheets.on_sheet[size_t(it->second)]) continue;
      // One sheet per connected seam: a face the growth already reached is skipped above.
      sheets.grow(std::deque<int>{it->second});
      ++bc.seam_sheets;
    }
  }

  std::vector<Frame> frame(static_cast<size_t>(nh));
  std::vector<char> seen(static_cast<size_t>(nh));
  // Each round can only add sheets, and a sheet has at least one face, so this
  // terminates; the bound is a guard against a bug, not a tuning knob.
  for (int round = 0;; ++round) {
    if (round > nf) throw InternalError("base complex: seam cutting does not terminate");
    // Blocks: flood fill across interior non-sheet faces, in hex id order.
    bc.hex_block.setConstant(nh, -1);
    std::vector<std::vector<int>> block_hexes;
    for (int h0 = 0; h0 < nh; ++h0) {
      if (bc.hex_block[h0] >= 0) continue;
      const int id = int(block_hexes.size());
      block_hexes.emplace_back();
      std::vector<int>& list = block_hexes.back();
      bc.hex_block[h0] = id;
      list.push_back(h0);
      for (size_t q = 0; q < list.size(); ++q) {
        const int h = list[q];
        for (int lf = 0; lf < 6; ++lf) {
          const int f = F.hex_face(h, lf);
          if (F.is_boundary_face(f) || sheets.on_sheet[size_t(f)]) continue;
          const int h2 = F.face_hex(f, 0) == h ? F.face_hex(f, 1) : F.face_hex(f, 0);
          if (bc.hex_block[h2] < 0) {
            bc.hex_block[h2] = id;
            list.push_back(h2);
          }
        }
      }
      std::sort(list.begin(), list.end());
    }
    const int nb = int(block_hexes.size());
    std::vector<BlockResult> results(static_cast<size_t>(nb));
    std::fill(seen.begin(), seen.end(), 0);
    tbb::parallel_for(0, nb, [&](int b) {
      results[size_t(b)] =
          extract_block(H, F, sheets.on_sheet, block_hexes[size_t(b)], b, bc.hex_block, frame, seen);
    });
    bool cut = false;
    for (const auto& r : results)
      if (r.conflict_face >= 0 && !sheets.on_sheet[size_t(r.conflict_face)]) {
        sheets.grow(std::deque<int>{r.conflict_face});
        ++bc.seam_sheets;
        cut = true;
      }
    if (cut) continue;
    for (int b = 0; b < nb; ++b)
      if (!results[size_t(b)].problem.empty())
        throw TopologyError("base complex: block " + std::to_string(b) + " (" +
                            std::to_string(block_hexes[size_t(b)].size()) +
                            " hexes) is not a structured cuboid: " + results[size_t(b)].problem);
    bc.blocks.resize(size_t(nb));
    for (int b = 0; b < nb; ++b) bc.blocks[size_t(b)] = std::move(results[size_t(b)].block);
    // Blocks that solvers cannot take as patches (block_conflicts.h) are cut
    // across the middle by one more sheet, which runs on through the mesh.
    if (const auto split = multipatch_conflict(bc.blocks)) {
      const int f = mid_face(F, bc.blocks[size_t(split->block)], split->direction);
      if (f < 0 || sheets.on_sheet[size_t(f)])
        throw InternalError(std::string("base complex: cannot cut block ") + std::to_string(split->block) + " (" +
                            split->reason + ")");
      sheets.grow(std::deque<int>{f});
      ++bc.seam_sheets;
      continue;
    }
    break;
  }

  int nsheet = 0;
  for (int f = 0; f < nf; ++f) nsheet += sheets.on_sheet[size_t(f)];
  bc.sheet_faces.resize(nsheet, 4);
  for (int f = 0, r = 0; f < nf; ++f)
    if (sheets.on_sheet[size_t(f)]) bc.sheet_faces.row(r++) = F.faces.row(f);
  return bc;
}

}  // namespace hexsweep
