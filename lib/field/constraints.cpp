#include "field/constraints.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <sstream>

#include "field/crease_faces.h"
#include "field/trim_regions.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

std::vector<std::vector<std::pair<int, double>>> edge_graph(const SurfaceMesh& s) {
  std::vector<std::vector<std::pair<int, double>>> g(s.V.rows());
  for (int f = 0; f < s.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = s.F(f, k), b = s.F(f, (k + 1) % 3);
      const double w = (s.V.row(a) - s.V.row(b)).norm();
      // Each undirected edge appears once per incident triangle; duplicates are harmless.
      g[a].push_back({b, w});
      g[b].push_back({a, w});
    }
  return g;
}

std::vector<double> dijkstra(const std::vector<std::vector<std::pair<int, double>>>& g,
                             const std::vector<int>& sources) {
  std::vector<double> d(g.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  for (int s : sources) {
    d[s] = 0;
    q.push({0.0, s});
  }
  while (!q.empty()) {
    auto [dv, v] = q.top();
    q.pop();
    if (dv > d[v]) continue;
    for (auto [w, len] : g[v])
      if (dv + len < d[w]) {
        d[w] = dv + len;
        q.push({d[w], w});
      }
  }
  return d;
}

void sort_unique(std::vector<int>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

// Connected components of the tet mesh (tets sharing a vertex), per vertex.
std::vector<int> volume_components(const TetMesh& tet, int& count) {
  std::vector<int> parent(tet.V.rows());
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (int t = 0; t < tet.T.rows(); ++t)
    for (int k = 1; k < 4; ++k) parent[find(tet.T(t, k))] = find(tet.T(t, 0));
  std::vector<char> used(tet.V.rows(), 0);
  for (int t = 0; t < tet.T.rows(); ++t)
    for (int k = 0; k < 4; ++k) used[tet.T(t, k)] = 1;
  std::vector<int> label(tet.V.rows(), -1), comp(tet.V.rows(), -1);
  count = 0;
  for (int v = 0; v < int(tet.V.rows()); ++v) {
    if (!used[v]) continue;  // a vertex in no tet carries no volume
    int r = find(v);
    if (label[r] < 0) label[r] = count++;
    comp[v] = label[r];
  }
  return comp;
}

}  // namespace

std::vector<double> surface_edge_distances(const SurfaceMesh& surface, const std::vector<int>& sources) {
  return dijkstra(edge_graph(surface), sources);
}

std::vector<int> select_tet_vertices(const Selector& s, const SurfaceMesh& surface, const TetMesh& tet,
                                     const std::string& source, const Eigen::VectorXi& file_vertex) {
  std::vector<int> out;
  const int nv = int(surface.V.rows());
  auto in_region = [&](const Vec3& x) {
    return s.kind == Selector::Kind::ball ? (x - s.center).norm() <= s.radius : s.normal.dot(x) <= s.offset;
  };
  switch (s.kind) {
    case Selector::Kind::vertices: {
      // File row -> surface vertex (identity unless validation renumbered).
      std::vector<int> row_to_vertex;
      if (file_vertex.size() == nv) {
        row_to_vertex.assign(nv == 0 ? 0 : std::max(0, file_vertex.maxCoeff() + 1), -1);
        for (int v = 0; v < nv; ++v)
          if (file_vertex(v) >= 0) row_to_vertex[file_vertex(v)] = v;  // -1: created by --repair
      }
      const int rows = file_vertex.size() == nv ? int(row_to_vertex.size()) : nv;
      for (int i : s.vertices) {
        if (i >= rows)
          throw ConfigError(source + ": " + s.where + ": vertex index " + std::to_string(i) +
                            " is out of range (the input has " + std::to_string(rows) + " vertices)");
        const int v = row_to_vertex.empty() ? i : row_to_vertex[i];
        if (v < 0)
          throw ConfigError(source + ": " + s.where + ": vertex " + std::to_string(i) +
                            " was removed by validation (unreferenced or in a dropped component)");
        out.push_back(tet.input_vertex(v));
      }
      break;
    }
    case Selector::Kind::ball:
    case Selector::Kind::halfspace:
      for (int i = 0; i < nv; ++i)
        if (in_region(surface.V.row(i))) out.push_back(tet.input_vertex(i));
      for (int v = 0; v < int(tet.V.rows()); ++v)
        if (tet.vertex_surface_triangle(v) >= 0 && in_region(tet.V.row(v))) out.push_back(v);
      break;
    case Selector::Kind::nearest: {
      if (nv == 0) break;
      int best = 0;
      double bd = std::numeric_limits<double>::infinity();
      for (int i = 0; i < nv; ++i) {
        const double d = (Vec3(surface.V.row(i)) - s.center).squaredNorm();
        if (d < bd) bd = d, best = i;  // ties: lowest index
      }
      out.push_back(tet.input_vertex(best));
      break;
    }
    case Selector::Kind::geodesic: {
      // On the tet mesh's boundary surface, with the same edge graph and
      // Dijkstra as the automatic default, so the automatic end regions
      // written as geodesic selectors (sweep.json) select the same vertices.
      SurfaceMesh boundary;
      boundary.V = tet.V;
      boundary.F = tet.boundary_faces;
      const auto g = edge_graph(boundary);
      int start = -1;
      double bd = std::numeric_limits<double>::infinity();
      for (int v = 0; v < int(boundary.V.rows()); ++v) {
        if (g[size_t(v)].empty()) continue;
        const double d = (Vec3(boundary.V.row(v)) - s.center).squaredNorm();
        if (d < bd) bd = d, start = v;  // ties: lowest index
      }
      if (start < 0) break;
      const std::vector<double> d = dijkstra(g, {start});
      for (int v = 0; v < int(d.size()); ++v)
        if (d[size_t(v)] <= s.radius) out.push_back(v);
      break;
    }
    case Selector::Kind::face: {
      // The face's input vertices, and the tet-mesh boundary vertices (TetGen's
      // surface Steiner points) that lie on one of its triangles.
      const int f0 = nearest_triangle(surface, s.center);
      if (f0 < 0) break;
      const std::vector<int> face = crease_face(surface, f0, s.feature_angle);
      std::vector<char> in_face(size_t(surface.F.rows()), 0);
      for (int f : face) {
        in_face[size_t(f)] = 1;
        for (int k = 0; k < 3; ++k) out.push_back(tet.input_vertex(surface.F(f, k)));
      }
      // A Steiner point on one of the face's creases may be filed under the
      // triangle across it: it is on the face if it lies on a face triangle
      // that shares a vertex with its own.
      std::vector<std::vector<int>> face_triangles_at(static_cast<size_t>(nv));
      for (int f : face)
        for (int k = 0; k < 3; ++k) face_triangles_at[size_t(surface.F(f, k))].push_back(f);
      const double tol = 1e-9 * (surface.V.colwise().maxCoeff() - surface.V.colwise().minCoeff()).norm();
      for (int v = 0; v < int(tet.V.rows()); ++v) {
        const int f = tet.vertex_surface_triangle(v);
        if (f < 0 || f >= int(in_face.size())) continue;
        bool on = in_face[size_t(f)];
        for (int k = 0; k < 3 && !on; ++k)
          for (int g : face_triangles_at[size_t(surface.F(f, k))])
            on = on || distance_to_triangle(surface, g, tet.V.row(v).transpose()) <= tol;
        if (on) out.push_back(v);
      }
      break;
    }
    case Selector::Kind::all: {
      out = select_tet_vertices(s.children[0], surface, tet, source, file_vertex);
      for (size_t c = 1; c < s.children.size(); ++c) {
        std::vector<int> other = select_tet_vertices(s.children[c], surface, tet, source, file_vertex), both;
        std::set_intersection(out.begin(), out.end(), other.begin(), other.end(), std::back_inserter(both));
        out.swap(both);
      }
      break;
    }
  }
  sort_unique(out);
  return out;
}

SweepConstraints resolve_constraints(const SweepConfig& config, const SurfaceMesh& surface, const TetMesh& tet,
                                     const Eigen::VectorXi& file_vertex, const std::vector<CutSide>& cuts) {
  SweepConstraints c;
  const std::string& src = config.source;
  if (config.automatic()) {
    // On the tet mesh's boundary surface (input vertices plus TetGen's surface
    // Steiner points), so the end regions are connected patches at tet
    // resolution rather than scattered input vertices (point sources would
    // give spurious merge saddles next to the constraint).
    SurfaceMesh boundary;
    boundary.V = tet.V;
    boundary.F = tet.boundary_faces;
    const auto g = edge_graph(boundary);
    if (!(config.automatic_radius > 0 && config.automatic_radius < 1))
      throw ConfigError(src + ": the automatic end-region radius must be in (0, 1) of the diagonal");
    const double radius = config.automatic_radius * bounding_box_diagonal(surface.V);
    std::vector<char> seen(boundary.V.rows(), 0);
    for (int seed = 0; seed < int(boundary.V.rows()); ++seed) {
      if (seen[seed] || g[seed].empty()) continue;
      const auto d0 = dijkstra(g, {seed});
      int a = seed;
      for (int v = 0; v < int(d0.size()); ++v)
        if (std::isfinite(d0[v])) {
          seen[v] = 1;
          if (d0[v] > d0[a]) a = v;
        }
      const auto da = dijkstra(g, {a});
      int b = a;
      for (int v = 0; v < int(da.size()); ++v)
        if (std::isfinite(da[v]) && da[v] > da[b]) b = v;
      const auto db = dijkstra(g, {b});
      for (int v = 0; v < int(da.size()); ++v) {
        // A vertex within both radii (tiny shapes) goes to the min side only.
        if (da[v] <= radius) c.min_vertices.push_back(v);
        else if (db[v] <= radius) c.max_vertices.push_back(v);
      }
      c.max_vertices.push_back(b);
      c.diameter_ends.push_back(a);
      c.diameter_ends.push_back(b);
    }
    std::ostringstream d;
    d << "automatic: geodesic diameter ends, regions of radius " << 100 * config.automatic_radius << "% of the diagonal";
    c.description = d.str();
  } else {
    auto collect = [&](const std::vector<Selector>& list, std::vector<int>& out) {
      for (const Selector& s : list) {
        std::vector<int> sel = select_tet_vertices(s, surface, tet, src, file_vertex);
        if (sel.empty()) throw ConfigError(src + ": " + s.where + ": the selection catches no vertex");
        out.insert(out.end(), sel.begin(), sel.end());
      }
    };
    collect(config.min, c.min_vertices);
    collect(config.max, c.max_vertices);
    c.description = "config " + src;
    for (const CutSide& cut : cuts) {
      c.min_vertices.insert(c.min_vertices.end(), cut.low.begin(), cut.low.end());
      c.max_vertices.insert(c.max_vertices.end(), cut.high.begin(), cut.high.end());
    }
    if (!cuts.empty()) c.description += " (" + std::to_string(cuts.size()) + " cut" + (cuts.size() > 1 ? "s" : "") + ")";
  }
  sort_unique(c.min_vertices);
  sort_unique(c.max_vertices);
  std::vector<int> both;
  std::set_intersection(c.min_vertices.begin(), c.min_vertices.end(), c.max_vertices.begin(),
                        c.max_vertices.end(), std::back_inserter(both));
  if (!both.empty()) {
    const Vec3 p = tet.V.row(both[0]);
    throw ConfigError(src + ": min and max overlap in " + std::to_string(both.size()) +
                      " vertices (e.g. at " + std::to_string(p.x()) + " " + std::to_string(p.y()) + " " +
                      std::to_string(p.z()) + "); make the regions disjoint");
  }
  // Trimmed after the overlap check: selections that contradict each other
  // are the user's to fix, even where trimming would part them.
  if (config.trim_regions) {
    // 1.5: a cap deeper than two thirds of a hemisphere; 1.1: a cap about a
    // fifth of its sphere's radius deep, which a padded end fills cleanly.
    constexpr double kTrigger = 1.5, kTarget = 1.1;
    for (const bool is_min : {true, false}) {
      std::vector<RegionTrim> trims;
      std::vector<int>& set = is_min ? c.min_vertices : c.max_vertices;
      set = trim_bulging_regions(tet, set, kTrigger, kTarget, &trims);
      for (const RegionTrim& t : trims) {
        std::ostringstream o;
        o.precision(3);
        o << (is_min ? "min" : "max") << " region at (" << t.centre.x() << ", " << t.centre.y() << ", "
          << t.centre.z() << ") covers " << t.bulge_before
          << "x the disk its rim spans (it takes in part of the wall, and the sweep would stop at the wall's "
             "foot): trimmed to its outer "
          << (t.caps > 1 ? std::to_string(t.caps) + " caps, one per lobe (" : std::string("cap ("))
          << t.bulge_after << "x, " << t.vertices_after << " of " << t.vertices_before
          << " vertices); \"trim_regions\": false keeps it whole";
        c.notes.push_back(o.str());
      }
    }
  }
  int ncomp = 0;
  const std::vector<int> comp = volume_components(tet, ncomp);
  std::vector<char> has_min(ncomp, 0), has_max(ncomp, 0);
  for (int v : c.min_vertices)
    if (comp[v] >= 0) has_min[comp[v]] = 1;
  for (int v : c.max_vertices)
    if (comp[v] >= 0) has_max[comp[v]] = 1;
  for (int k = 0; k < ncomp; ++k)
    if (!has_min[k] || !has_max[k]) {
      for (const CutSide& cut : cuts) {
        const bool low_here = std::any_of(cut.low.begin(), cut.low.end(), [&](int v) { return comp[v] == k; });
        const bool high_here = std::any_of(cut.high.begin(), cut.high.end(), [&](int v) { return comp[v] == k; });
        if (low_here != high_here)
          throw ConfigError(src + ": " + cut.where +
                            ": the cut does not separate a handle: it cuts the shape in two, and the part on "
                            "the side its normal points " +
                            (low_here ? "away from" : "to") + " has no " +
                            (has_min[k] ? "u = 1 (max)" : "u = 0 (min)") +
                            " region (cut through a handle, turn the normals of several cuts on one loop the "
                            "same way round it, or add min/max regions)");
      }
      int v0 = int(std::find(comp.begin(), comp.end(), k) - comp.begin());
      const Vec3 p = tet.V.row(v0);
      throw ConfigError(src + ": the volume component containing the point " + std::to_string(p.x()) + " " +
                        std::to_string(p.y()) + " " + std::to_string(p.z()) + " has no " +
                        (has_min[k] ? "max" : "min") + " constraint (each component needs both)");
    }
  return c;
}

}  // namespace hexsweep
