#include "field/cut_tets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

#include "mesh/error.h"
#include "mesh/union_find.h"

namespace hexsweep {
namespace {

constexpr int tet_faces[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
constexpr int tet_edges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};

std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

std::string fmt(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// One cut applied to `m` in place. `on_cut[v]`: index of the earlier cut whose
// disk v lies on, or -1.
CutSide apply_cut(TetMesh& m, const Cut& cut, const std::string& where, std::vector<int>& on_cut,
                  const std::vector<std::string>& earlier) {
  const int nv = int(m.V.rows());
  const int nt = int(m.T.rows());
  const Vec3 n = cut.normal, p = cut.point;
  auto fail = [&](const std::string& problem) -> void { throw ConfigError(where + ": " + problem); };
  CutSide side;

  // 1. Snap vertices near the plane onto it (not those of earlier cuts).
  Eigen::VectorXd s(nv);
  for (int v = 0; v < nv; ++v) s[v] = n.dot(m.V.row(v).transpose() - p);
  std::vector<double> min_height(size_t(nv), std::numeric_limits<double>::infinity());
  for (int t = 0; t < nt; ++t) {
    Vec3 x[4];
    for (int k = 0; k < 4; ++k) x[k] = m.V.row(m.T(t, k));
    const double vol6 = std::abs((x[1] - x[0]).cross(x[2] - x[0]).dot(x[3] - x[0]));
    for (int k = 0; k < 4; ++k) {
      const Vec3& a = x[tet_faces[k][0]];
      const Vec3& b = x[tet_faces[k][1]];
      const Vec3& c = x[tet_faces[k][2]];
      const double area2 = (b - a).cross(c - a).norm();
      if (area2 > 0) {
        double& h = min_height[size_t(m.T(t, k))];
        h = std::min(h, vol6 / area2);
      }
    }
  }
  std::vector<signed char> sign(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) {
    if (on_cut[size_t(v)] < 0 && std::abs(s[v]) < 0.2 * min_height[size_t(v)] &&
        (m.V.row(v).transpose() - p).norm() <= 1.5 * cut.radius && s[v] != 0) {
      m.V.row(v) -= s[v] * n.transpose();
      s[v] = 0;
      ++side.snapped;
    }
    sign[size_t(v)] = s[v] > 0 ? 1 : (s[v] < 0 ? -1 : 0);
  }

  // 2. The section: points are vertices on the plane (id < nv) and crossing
  // edges (id nv + e); one polygon per crossed tet, one per interior face in
  // the plane.
  std::unordered_map<std::uint64_t, int> edge_index;
  std::vector<std::array<int, 2>> edges;
  std::vector<Vec3> edge_point;
  auto crossing = [&](int a, int b) {
    const auto key = edge_key(a, b);
    auto it = edge_index.find(key);
    if (it != edge_index.end()) return nv + it->second;
    const int e = int(edges.size());
    edge_index.emplace(key, e);
    edges.push_back({std::min(a, b), std::max(a, b)});
    const double w = s[a] / (s[a] - s[b]);
    edge_point.push_back((1 - w) * m.V.row(a).transpose() + w * m.V.row(b).transpose());
    return nv + e;
  };
  auto position = [&](int id) -> Vec3 { return id < nv ? Vec3(m.V.row(id)) : edge_point[size_t(id - nv)]; };
  const Vec3 e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  auto order_around = [&](std::vector<int>& pts) {
    Vec3 c = Vec3::Zero();
    for (int q : pts) c += position(q);
    c /= double(pts.size());
    std::vector<std::pair<double, int>> a;
    for (int q : pts) {
      const Vec3 d = position(q) - c;
      a.push_back({std::atan2(d.dot(e2), d.dot(e1)), q});
    }
    std::sort(a.begin(), a.end());
    for (size_t i = 0; i < a.size(); ++i) pts[i] = a[i].second;
  };
  std::vector<std::vector<int>> polys;
  std::vector<int> poly_tet;
  std::vector<char> split(size_t(nt), 0);
  std::map<std::array<int, 3>, int> zero_faces;
  for (int t = 0; t < nt; ++t) {
    int pos = 0, neg = 0;
    for (int k = 0; k < 4; ++k) {
      pos += sign[size_t(m.T(t, k))] > 0;
      neg += sign[size_t(m.T(t, k))] < 0;
    }
    if (pos && neg) {
      std::vector<int> pts;
      for (int k = 0; k < 4; ++k)
        if (sign[size_t(m.T(t, k))] == 0) pts.push_back(m.T(t, k));
      for (const auto& e : tet_edges) {
        const int a = m.T(t, e[0]), b = m.T(t, e[1]);
        if (sign[size_t(a)] * sign[size_t(b)] < 0) pts.push_back(crossing(a, b));
      }
      order_around(pts);
      split[size_t(t)] = 1;
      polys.push_back(pts);
      poly_tet.push_back(t);
    } else {
      for (const auto& f : tet_faces) {
        std::array<int, 3> key{m.T(t, f[0]), m.T(t, f[1]), m.T(t, f[2])};
        if (sign[size_t(key[0])] || sign[size_t(key[1])] || sign[size_t(key[2])]) continue;
        std::sort(key.begin(), key.end());
        ++zero_faces[key];
      }
    }
  }
  for (const auto& [key, count] : zero_faces)
    if (count == 2) {  // interior face in the plane (a boundary face there is the surface, not a cut)
      std::vector<int> pts(key.begin(), key.end());
      order_around(pts);
      polys.push_back(pts);
      poly_tet.push_back(-1);
    }

  // Pieces of the section: polygons sharing an edge.
  const int np = int(polys.size());
  UnionFind uf(np);
  std::unordered_map<std::uint64_t, std::vector<int>> edge_polys;
  for (int q = 0; q < np; ++q)
    for (size_t i = 0; i < polys[size_t(q)].size(); ++i) {
      const int a = polys[size_t(q)][i], b = polys[size_t(q)][(i + 1) % polys[size_t(q)].size()];
      auto& list = edge_polys[edge_key(a, b)];
      for (int o : list) uf.unite(o, q);
      list.push_back(q);
    }
  std::map<int, std::vector<int>> pieces;  // root -> polygons
  for (int q = 0; q < np; ++q) pieces[uf.find(q)].push_back(q);
  std::vector<int> chosen;
  int near_pieces = 0;
  double farthest = 0;
  for (const auto& [root, list] : pieces) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    for (int q : list)
      for (int id : polys[size_t(q)]) {
        const double d = (position(id) - p).norm();
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
    if (lo > cut.radius) continue;
    // A piece through an earlier cut's disk (which the earlier split opened,
    // so the piece may come in two).
    for (int q : list)
      for (int id : polys[size_t(q)]) {
        int other = -1;
        if (id < nv) {
          other = on_cut[size_t(id)];
        } else {
          const auto& e = edges[size_t(id - nv)];
          if (on_cut[size_t(e[0])] >= 0 && on_cut[size_t(e[1])] >= 0) other = on_cut[size_t(e[0])];
        }
        if (other >= 0) fail("the cut crosses " + earlier[size_t(other)] + " (cuts must not meet)");
      }
    ++near_pieces;
    chosen = list;
    farthest = std::max(farthest, hi);
  }
  if (near_pieces == 0)
    fail("the cut touches no surface: the plane meets the shape nowhere within radius " + fmt(cut.radius) +
         " of the point (move the point into the handle or give a larger radius)");
  if (near_pieces > 1)
    fail("the section is not one disk: the plane meets the shape in " + std::to_string(near_pieces) +
         " separate pieces within radius " + fmt(cut.radius) + " of the point (give a smaller radius)");
  if (farthest > cut.radius)
    fail("the cut does not separate: the section of the plane with the shape reaches " + fmt(farthest) +
         " from the point, beyond the radius " + fmt(cut.radius) +
         ", so the disk's rim would lie inside the shape (give a radius of at least " + fmt(farthest) + ")");

  // Disk check: Euler characteristic and one boundary loop.
  std::vector<char> in_piece(size_t(np), 0);
  for (int q : chosen) in_piece[size_t(q)] = 1;
  std::map<int, int> point_degree;  // boundary degree per point
  std::vector<int> points;
  long long n_edges = 0;
  bool manifold = true;
  std::vector<std::array<int, 2>> rim;
  for (const auto& [key, list] : edge_polys) {
    if (!in_piece[size_t(list.front())]) continue;
    ++n_edges;
    if (list.size() > 2) manifold = false;
    if (list.size() == 1) rim.push_back({int(key >> 32), int(key & 0xffffffffu)});
  }
  for (int q : chosen)
    for (int id : polys[size_t(q)]) points.push_back(id);
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  const long long euler = (long long)points.size() - n_edges + (long long)chosen.size();
  int loops = 0;
  {
    std::map<int, int> id;
    for (const auto& e : rim)
      for (int v : e)
        if (!id.count(v)) id.emplace(v, int(id.size()));
    UnionFind rim_uf(int(id.size()));
    std::vector<int> degree(id.size(), 0);
    for (const auto& e : rim) {
      rim_uf.unite(id[e[0]], id[e[1]]);
      ++degree[size_t(id[e[0]])];
      ++degree[size_t(id[e[1]])];
    }
    for (size_t i = 0; i < id.size(); ++i) {
      if (rim_uf.find(int(i)) == int(i)) ++loops;
      if (degree[i] != 2) manifold = false;
    }
  }
  if (!manifold || euler != 1 || loops != 1)
    fail("the section is not one disk: within radius " + fmt(cut.radius) + " it has " + std::to_string(loops) +
         " boundary loop" + (loops == 1 ? "" : "s") + " and Euler characteristic " + std::to_string(euler) +
         (manifold ? "" : ", and is not a manifold") + " (a disk has 1 and 1)");

  // 3. Split. New vertices: a second copy of each disk vertex, two per crossing edge.
  std::vector<int> high_copy(size_t(nv), -1);  // disk vertex -> its u = 1 copy
  std::vector<std::array<int, 2>> edge_copy(edges.size(), {-1, -1});  // (low, high)
  std::vector<Vec3> new_points;
  auto add_point = [&](const Vec3& x) {
    new_points.push_back(x);
    return nv + int(new_points.size()) - 1;
  };
  for (int id : points) {
    if (id < nv) high_copy[size_t(id)] = add_point(position(id));
    else {
      const int a = add_point(position(id));
      const int b = add_point(position(id));
      edge_copy[size_t(id - nv)] = {a, b};
    }
  }
  // Section point id -> mesh vertex id on side sg (-1 low, +1 high).
  auto vertex_of = [&](int id, int sg) {
    if (id < nv) return sg > 0 && high_copy[size_t(id)] >= 0 ? high_copy[size_t(id)] : id;
    return edge_copy[size_t(id - nv)][sg < 0 ? 0 : 1];
  };
  std::vector<char> split_here(size_t(nt), 0);
  for (int q : chosen)
    if (poly_tet[size_t(q)] >= 0) split_here[size_t(poly_tet[size_t(q)])] = 1;
  const int n_total = nv + int(new_points.size());
  Eigen::MatrixX3d V(n_total, 3);
  V.topRows(nv) = m.V;
  for (size_t i = 0; i < new_points.size(); ++i) V.row(nv + Eigen::Index(i)) = new_points[i];
  auto clip = [&](const int* tri, int sg) {
    std::vector<int> out;
    for (int i = 0; i < 3; ++i) {
      const int a = tri[i], b = tri[(i + 1) % 3];
      if (sign[size_t(a)] == sg || sign[size_t(a)] == 0) out.push_back(a);
      if (sign[size_t(a)] * sign[size_t(b)] < 0) out.push_back(crossing(a, b));
    }
    return out;
  };
  // Fan from the lowest id: the rule both faces of a shared polygon follow.
  auto fan = [](std::vector<int> poly) {
    std::rotate(poly.begin(), std::min_element(poly.begin(), poly.end()), poly.end());
    std::vector<std::array<int, 3>> tris;
    for (size_t i = 1; i + 1 < poly.size(); ++i) tris.push_back({poly[0], poly[i], poly[i + 1]});
    return tris;
  };
  std::vector<std::array<int, 4>> tets;
  tets.reserve(size_t(nt) + 4 * chosen.size());
  for (int t = 0; t < nt; ++t) {
    std::array<int, 4> T{m.T(t, 0), m.T(t, 1), m.T(t, 2), m.T(t, 3)};
    const double orig = tet_volume(V.row(T[0]), V.row(T[1]), V.row(T[2]), V.row(T[3]));
    if (!split_here[size_t(t)]) {
      int sg = 0;
      bool touches = false;
      for (int v : T) {
        if (sign[size_t(v)]) sg = sign[size_t(v)];
        touches = touches || high_copy[size_t(v)] >= 0;
      }
      if (touches && split[size_t(t)])
        fail("the section is not one disk: it touches another piece of the plane section at a vertex");
      if (touches && sg > 0)
        for (int& v : T)
          if (high_copy[size_t(v)] >= 0) v = high_copy[size_t(v)];
      tets.push_back(T);
      continue;
    }
    ++side.split_tets;
    int local_tri[4][3];
    for (int f = 0; f < 4; ++f)
      for (int k = 0; k < 3; ++k) local_tri[f][k] = T[size_t(tet_faces[f][k])];
    std::vector<int> section;  // the tet's polygon of the disk
    for (int v : T)
      if (sign[size_t(v)] == 0) section.push_back(v);
    for (const auto& e : tet_edges)
      if (sign[size_t(T[size_t(e[0])])] * sign[size_t(T[size_t(e[1])])] < 0)
        section.push_back(crossing(T[size_t(e[0])], T[size_t(e[1])]));
    order_around(section);
    for (int sg : {-1, 1}) {
      std::vector<std::vector<int>> faces;
      for (auto& tri : local_tri) {
        std::vector<int> poly = clip(tri, sg);
        bool off_plane = false;
        for (int id : poly) off_plane = off_plane || (id < nv && sign[size_t(id)] != 0);
        if (poly.size() >= 3 && off_plane) faces.push_back(poly);
      }
      faces.push_back(section);
      int apex = std::numeric_limits<int>::max();
      for (const auto& f : faces) apex = std::min(apex, *std::min_element(f.begin(), f.end()));
      for (const auto& f : faces) {
        if (std::find(f.begin(), f.end(), apex) != f.end()) continue;
        for (const auto& tri : fan(f)) {
          std::array<int, 4> piece{vertex_of(apex, sg), vertex_of(tri[0], sg), vertex_of(tri[1], sg),
                                   vertex_of(tri[2], sg)};
          const double vol = tet_volume(V.row(piece[0]), V.row(piece[1]), V.row(piece[2]), V.row(piece[3]));
          if (std::abs(vol) <= 1e-12 * std::abs(orig)) continue;  // coplanar corners: no volume
          if ((vol > 0) != (orig > 0)) std::swap(piece[2], piece[3]);
          tets.push_back(piece);
        }
      }
    }
  }

  // Boundary faces: split where the disk meets them, else moved to the copies.
  std::vector<std::array<int, 3>> bfaces;
  std::vector<int> btri;
  for (int f = 0; f < int(m.boundary_faces.rows()); ++f) {
    const int tri[3] = {m.boundary_faces(f, 0), m.boundary_faces(f, 1), m.boundary_faces(f, 2)};
    bool crossed = false, touches = false;
    int sg = 0;
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      if (sign[size_t(a)] * sign[size_t(b)] < 0) {
        auto it = edge_index.find(edge_key(a, b));
        crossed = crossed || (it != edge_index.end() && edge_copy[size_t(it->second)][0] >= 0);
      }
      if (sign[size_t(a)]) sg = sign[size_t(a)];
      touches = touches || high_copy[size_t(a)] >= 0;
    }
    if (crossed) {
      for (int side_sg : {-1, 1}) {
        std::vector<int> poly = clip(tri, side_sg);
        if (poly.size() < 3) continue;
        for (const auto& t : fan(poly)) {
          bfaces.push_back({vertex_of(t[0], side_sg), vertex_of(t[1], side_sg), vertex_of(t[2], side_sg)});
          btri.push_back(m.boundary_face_triangle(f));
        }
      }
      continue;
    }
    std::array<int, 3> out{tri[0], tri[1], tri[2]};
    if (touches && sg > 0)
      for (int& v : out)
        if (high_copy[size_t(v)] >= 0) v = high_copy[size_t(v)];
    bfaces.push_back(out);
    btri.push_back(m.boundary_face_triangle(f));
  }

  // The disk: faces in low ids, oriented along the normal; the side lists.
  std::vector<std::array<int, 3>> disk;
  for (int q : chosen)
    for (const auto& t : fan(polys[size_t(q)])) {
      std::array<int, 3> f{vertex_of(t[0], -1), vertex_of(t[1], -1), vertex_of(t[2], -1)};
      const Vec3 a = V.row(f[0]), b = V.row(f[1]), c = V.row(f[2]);
      const Vec3 normal = (b - a).cross(c - a);
      if (normal.dot(n) < 0) std::swap(f[1], f[2]);
      side.area += 0.5 * normal.norm();
      disk.push_back(f);
    }
  side.low_faces.resize(Eigen::Index(disk.size()), 3);
  for (size_t i = 0; i < disk.size(); ++i)
    for (int k = 0; k < 3; ++k) side.low_faces(Eigen::Index(i), k) = disk[i][size_t(k)];
  for (int id : points) {
    side.low.push_back(vertex_of(id, -1));
    side.high.push_back(vertex_of(id, 1));
  }
  std::sort(side.low.begin(), side.low.end());
  std::sort(side.high.begin(), side.high.end());

  // Write back.
  Eigen::VectorXi vst = Eigen::VectorXi::Constant(n_total, -1);
  vst.head(nv) = m.vertex_surface_triangle;
  for (size_t f = 0; f < bfaces.size(); ++f)
    for (int v : bfaces[f])
      if (v >= nv) vst[v] = btri[f];
  m.V = V;
  m.T.resize(Eigen::Index(tets.size()), 4);
  for (size_t t = 0; t < tets.size(); ++t)
    for (int k = 0; k < 4; ++k) m.T(Eigen::Index(t), k) = tets[t][size_t(k)];
  m.boundary_faces.resize(Eigen::Index(bfaces.size()), 3);
  m.boundary_face_triangle.resize(Eigen::Index(bfaces.size()));
  for (size_t f = 0; f < bfaces.size(); ++f) {
    for (int k = 0; k < 3; ++k) m.boundary_faces(Eigen::Index(f), k) = bfaces[f][size_t(k)];
    m.boundary_face_triangle[Eigen::Index(f)] = btri[f];
  }
  m.vertex_surface_triangle = vst;
  return side;
}

}  // namespace

CutTets cut_tets(const TetMesh& tet, const std::vector<Cut>& cuts, const std::string& source) {
  CutTets out;
  out.tets = tet;
  std::vector<int> on_cut(size_t(tet.V.rows()), -1);
  std::vector<std::string> names;
  for (size_t i = 0; i < cuts.size(); ++i) {
    const std::string where = cuts[i].where.empty() ? "cuts[" + std::to_string(i) + "]" : cuts[i].where;
    CutSide side;
    try {
      side = apply_cut(out.tets, cuts[i], where, on_cut, names);
    } catch (const ConfigError& e) {
      throw ConfigError(source + ": " + e.what());
    }
    side.where = where;
    on_cut.resize(size_t(out.tets.V.rows()), -1);
    for (int v : side.low) on_cut[size_t(v)] = int(i);
    for (int v : side.high) on_cut[size_t(v)] = int(i);
    names.push_back(where);
    out.cuts.push_back(std::move(side));
  }
  return out;
}

}  // namespace hexsweep
