// validate_surface: combinatorial checks on a halfedge-free edge map (cheap,
// and it must work on the non-manifold soups it rejects), geometric checks,
// then CGAL's self-intersection test on the cleaned mesh.
#include "mesh/union_find.h"
#include "validate/validate_surface.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh/error.h"
#include "repair/repair_surface.h"
#include "validate/self_intersections.h"

namespace hexsweep {
namespace {

std::string plural(long n, const std::string& word) {
  if (n == 1) return "1 " + word;
  const bool ex = word.size() >= 6 && word.compare(word.size() - 6, 6, "vertex") == 0;
  return std::to_string(n) + " " + (ex ? word.substr(0, word.size() - 2) + "ices" : word + "s");
}

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

// Undirected edge -> the faces using it, and in which direction (a->b with a<b: +1).
struct EdgeUse {
  std::vector<int> faces;
  std::vector<int> dirs;
};

double tri_area(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F, Eigen::Index f) {
  const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
  return 0.5 * (b - a).cross(c - a).norm();
}

// Boundary loops: each boundary vertex has as many outgoing as incoming boundary
// edges; union-find over the boundary edges' endpoints counts the loops
// (touching loops count as one, which is fine for a message).
int count_boundary_loops(const std::vector<std::pair<int, int>>& edges, int nv) {
  UnionFind uf(nv);
  for (const auto& [a, b] : edges) uf.unite(a, b);
  std::vector<char> root(size_t(nv), 0);
  int loops = 0;
  for (const auto& [a, b] : edges) {
    (void)b;
    const int r = uf.find(a);
    if (!root[size_t(r)]) root[size_t(r)] = 1, ++loops;
  }
  return loops;
}

ValidatedSurface validate_checked(const SurfaceMesh& input, const std::string& file, const ValidationOptions& options);

}  // namespace

ValidatedSurface validate_surface(const SurfaceMesh& input, const std::string& file, const ValidationOptions& options) {
  if (!options.repair) {
    ValidatedSurface out = validate_checked(input, file, options);
    if (options.on_valid) options.on_valid(out);
    return out;
  }
  if (input.V.rows() == 0 || input.F.rows() == 0) throw InputError(file, "empty mesh");
  if (!input.V.allFinite()) throw InputError(file, "non-finite vertex coordinates");
  for (Eigen::Index f = 0; f < input.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (input.F(f, k) < 0 || input.F(f, k) >= input.V.rows())
        throw InputError(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(input.F(f, k)) +
                                   ", but there are " + std::to_string(input.V.rows()) + " vertices");
  const RepairResult repaired = repair_surface(input, options.repair_options);
  ValidatedSurface out;
  try {
    out = validate_checked(repaired.mesh, file, options);
  } catch (const InputError& e) {
    // The problem the repair could not fix, said as such (vertex and face
    // numbers then refer to the repaired surface).
    std::string what = e.what();
    if (what.compare(0, file.size() + 2, file + ": ") == 0) what = what.substr(file.size() + 2);
    throw InputError(file, "after --repair (" + describe_repairs(repaired.counts) + "): " + what);
  }
  for (Eigen::Index i = 0; i < out.input_vertex.size(); ++i)
    out.input_vertex[i] = repaired.input_row[out.input_vertex[i]];
  out.repairs = repaired.counts;
  out.warnings.insert(out.warnings.begin(), file + ": " + describe_repairs(repaired.counts));
  if (options.on_valid) options.on_valid(out);
  return out;
}

namespace {

ValidatedSurface validate_checked(const SurfaceMesh& input, const std::string& file, const ValidationOptions& options) {
  const Eigen::MatrixX3d& V0 = input.V;
  const Eigen::MatrixX3i& F0 = input.F;
  const int nv0 = int(V0.rows());
  const int nf = int(F0.rows());
  if (nv0 == 0 || nf == 0) throw InputError(file, "empty mesh");
  ValidatedSurface out;

  // Indices and coordinates.
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (F0(f, k) < 0 || F0(f, k) >= nv0)
        throw InputError(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(F0(f, k)) +
                                   ", but there are " + std::to_string(nv0) + " vertices");
  if (!V0.allFinite()) throw InputError(file, "non-finite vertex coordinates");

  // Drop unreferenced vertices (TetGen would keep them as stray interior points).
  std::vector<int> new_id(size_t(nv0), -1);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) new_id[size_t(F0(f, k))] = 0;
  int nv = 0;
  std::vector<int> old_id;
  for (int i = 0; i < nv0; ++i)
    if (new_id[size_t(i)] == 0) new_id[size_t(i)] = nv++, old_id.push_back(i);
  if (nv < nv0) out.warnings.push_back(file + ": removed " + plural(nv0 - nv, "unreferenced vertex"));
  Eigen::MatrixX3d V(nv, 3);
  for (int i = 0; i < nv; ++i) V.row(i) = V0.row(old_id[size_t(i)]);
  Eigen::MatrixX3i F(nf, 3);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) F(f, k) = new_id[size_t(F0(f, k))];

  // Degenerate faces: a repeated corner, or an area that is zero relative to the
  // face's own size (collinear corners up to rounding).
  {
    long repeated = 0, flat = 0;
    int first = -1;
    for (int f = 0; f < nf; ++f) {
      const bool rep = F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2);
      double longest = 0;
      for (int k = 0; k < 3; ++k) longest = std::max(longest, (V.row(F(f, k)) - V.row(F(f, (k + 1) % 3))).squaredNorm());
      const bool zero = !rep && tri_area(V, F, f) <= 1e-12 * longest;
      if (rep) ++repeated;
      if (zero) ++flat;
      if ((rep || zero) && first < 0) first = f;
    }
    if (repeated + flat > 0)
      throw InputError(file, plural(repeated + flat, "degenerate face") + " (" + std::to_string(repeated) +
                                 " repeating a vertex, " + std::to_string(flat) + " of zero area), e.g. face " +
                                 std::to_string(first));
  }

  // Vertices at identical positions (a surface split along seams, or touching sheets).
  {
    std::vector<int> order(static_cast<size_t>(nv));
    std::iota(order.begin(), order.end(), 0);
    auto less = [&](int a, int b) {
      for (int d = 0; d < 3; ++d)
        if (V(a, d) != V(b, d)) return V(a, d) < V(b, d);
      return false;
    };
    std::sort(order.begin(), order.end(), less);
    long dups = 0;
    int ex = -1;
    for (size_t i = 1; i < order.size(); ++i)
      if (!less(order[i - 1], order[i]) && !less(order[i], order[i - 1])) {
        ++dups;
        if (ex < 0) ex = old_id[size_t(order[i])];
      }
    if (dups > 0)
      throw InputError(file, plural(dups, "duplicate vertex") + " (same position as another vertex, e.g. vertex " +
                                 std::to_string(ex) + "); merge them first");
  }

  // Edge map.
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(size_t(3 * nf));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      EdgeUse& e = edges[edge_key(a, b)];
      e.faces.push_back(f);
      e.dirs.push_back(a < b ? 1 : -1);
    }
  {
    long nonmanifold = 0, inconsistent = 0;
    std::uint64_t ex = 0;
    std::vector<std::pair<int, int>> boundary;
    for (const auto& [key, e] : edges) {
      if (e.faces.size() > 2) {
        if (nonmanifold++ == 0) ex = key;
      } else if (e.faces.size() == 1) {
        boundary.emplace_back(int(key >> 32), int(key & 0xffffffffu));
      } else if (e.dirs[0] == e.dirs[1]) {
        ++inconsistent;
      }
    }
    if (nonmanifold > 0)
      throw InputError(file, plural(nonmanifold, "non-manifold edge") + " (shared by more than two faces), e.g. between vertices " +
                                 std::to_string(old_id[size_t(ex >> 32)]) + " and " + std::to_string(old_id[size_t(ex & 0xffffffffu)]));
    if (!boundary.empty())
      throw InputError(file, "open boundary: " + plural(count_boundary_loops(boundary, nv), "boundary loop") + " (" +
                                 plural(long(boundary.size()), "boundary edge") + "); the surface must be closed");
    if (inconsistent > 0)
      throw InputError(file, "inconsistent orientation: " + plural(inconsistent, "edge") +
                                 " where the two neighbouring faces run the same way");
  }

  // Non-manifold vertices: the faces around a vertex must form one fan, i.e. be
  // connected through the edges at that vertex.
  {
    std::vector<std::vector<int>> vf(static_cast<size_t>(nv));
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) vf[size_t(F(f, k))].push_back(f);
    long bad = 0;
    int ex = -1;
    for (int v = 0; v < nv; ++v) {
      const auto& fs = vf[size_t(v)];
      // Around a closed manifold vertex, faces and edges alternate; each edge at v
      // joins its two faces. Count fans by union-find over local indices.
      std::map<int, int> local;
      for (size_t i = 0; i < fs.size(); ++i) local[fs[i]] = int(i);
      UnionFind uf(int(fs.size()));
      for (int f : fs)
        for (int k = 0; k < 3; ++k) {
          if (F(f, k) != v) continue;
          for (int w : {F(f, (k + 1) % 3), F(f, (k + 2) % 3)}) {
            const EdgeUse& e = edges.at(edge_key(v, w));
            uf.unite(local.at(e.faces[0]), local.at(e.faces[1]));
          }
        }
      int fans = 0;
      for (size_t i = 0; i < fs.size(); ++i)
        if (uf.find(int(i)) == int(i)) ++fans;
      if (fans > 1 && bad++ == 0) ex = old_id[size_t(v)];
    }
    if (bad > 0)
      throw InputError(file, plural(bad, "non-manifold vertex") + " (several separate fans of faces meet there), e.g. vertex " +
                                 std::to_string(ex));
  }

  // Components (through edges; vertices are manifold now, so this is also vertex-connectivity).
  UnionFind comp(nf);
  for (const auto& [key, e] : edges) {
    (void)key;
    comp.unite(e.faces[0], e.faces[1]);
  }
  std::map<int, std::vector<int>> groups;
  for (int f = 0; f < nf; ++f) groups[comp.find(f)].push_back(f);
  out.components = int(groups.size());
  std::vector<int> keep_faces;
  if (groups.size() > 1) {
    if (!options.largest_component)
      throw InputError(file, "the surface has " + std::to_string(groups.size()) +
                                 " separate components (use --largest-component to keep only the largest)");
    // Largest by enclosed volume: that is the solid a user means; a small
    // interior shell or a stray part is what gets dropped.
    double best = -1;
    for (const auto& [root, fs] : groups) {
      (void)root;
      SurfaceMesh part{V, Eigen::MatrixX3i(Eigen::Index(fs.size()), 3)};
      for (size_t i = 0; i < fs.size(); ++i) part.F.row(Eigen::Index(i)) = F.row(fs[i]);
      const double vol = std::abs(enclosed_volume(part));
      if (vol > best) best = vol, keep_faces = fs;
    }
    out.warnings.push_back(file + ": kept the largest of " + std::to_string(groups.size()) + " components (" +
                           plural(long(keep_faces.size()), "face") + "), dropped " +
                           plural(long(nf - int(keep_faces.size())), "face"));
  } else {
    keep_faces.resize(size_t(nf));
    std::iota(keep_faces.begin(), keep_faces.end(), 0);
  }

  // Compact to the kept faces.
  SurfaceMesh& m = out.mesh;
  {
    std::vector<int> id(size_t(nv), -1);
    std::vector<int> src;
    for (int f : keep_faces)
      for (int k = 0; k < 3; ++k)
        if (id[size_t(F(f, k))] < 0) id[size_t(F(f, k))] = int(src.size()), src.push_back(F(f, k));
    // Keep the input's vertex order (stable, so TetGen output is reproducible).
    std::vector<int> sorted = src;
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < sorted.size(); ++i) id[size_t(sorted[i])] = int(i);
    m.V.resize(Eigen::Index(sorted.size()), 3);
    out.input_vertex.resize(Eigen::Index(sorted.size()));
    for (size_t i = 0; i < sorted.size(); ++i) {
      m.V.row(Eigen::Index(i)) = V.row(sorted[i]);
      out.input_vertex[Eigen::Index(i)] = old_id[size_t(sorted[i])];
    }
    m.F.resize(Eigen::Index(keep_faces.size()), 3);
    for (size_t i = 0; i < keep_faces.size(); ++i)
      for (int k = 0; k < 3; ++k) m.F(Eigen::Index(i), k) = id[size_t(F(keep_faces[i], k))];
  }

  // Orientation: outward means positive enclosed volume.
  double vol = enclosed_volume(m);
  double area = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) area += tri_area(m.V, m.F, f);
  const double diag = bounding_box_diagonal(m.V);
  if (!(std::abs(vol) > 1e-12 * diag * diag * diag))
    throw InputError(file, "the surface encloses no volume (flat or folded onto itself)");
  if (vol < 0) {
    m.F.col(1).swap(m.F.col(2));
    vol = -vol;
    out.warnings.push_back(file + ": the faces were oriented inward; flipped all of them");
  }
  out.volume = vol;
  out.area = area;

  // Genus from the Euler characteristic of the closed component: V - E + F = 2 - 2g.
  {
    const long E = 3 * long(m.F.rows()) / 2;
    out.genus = int((2 - (long(m.V.rows()) - E + long(m.F.rows()))) / 2);
  }

  std::pair<int, int> hit{-1, -1};
  if (surface_self_intersects(m, &hit)) {
    // Report faces by their row in the input file.
    const int a = hit.first >= 0 ? keep_faces[size_t(hit.first)] : -1;
    const int b = hit.second >= 0 ? keep_faces[size_t(hit.second)] : -1;
    throw InputError(file, "the surface intersects itself (e.g. faces " + std::to_string(a) + " and " + std::to_string(b) + ")");
  }
  return out;
}

}  // namespace

}  // namespace hexsweep
