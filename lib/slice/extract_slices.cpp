#include "slice/extract_slices.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <numeric>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "mesh/error.h"

namespace hexsweep {
namespace {

inline long long edge_key(int a, int b) { return (long long)std::min(a, b) << 32 | std::max(a, b); }

int find(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

// Traces boundary loops of a triangle mesh along the triangles' orientation.
// Returns false if a vertex has more than one outgoing boundary half-edge.
bool boundary_loops(const Eigen::MatrixX3i& F, int nv, std::vector<std::vector<int>>& loops, int& nb) {
  std::unordered_map<long long, int> half;  // directed (i, j) -> count
  half.reserve(size_t(F.rows()) * 3);
  for (int f = 0; f < F.rows(); ++f)
    for (int k = 0; k < 3; ++k) ++half[(long long)F(f, k) << 32 | F(f, (k + 1) % 3)];
  std::vector<int> next(nv, -1);
  bool manifold = true;
  nb = 0;
  for (const auto& [key, count] : half) {
    const int i = int(key >> 32), j = int(key & 0xffffffff);
    if (count != 1) manifold = false;
    if (half.count((long long)j << 32 | i)) continue;
    ++nb;
    if (next[i] >= 0) manifold = false;
    next[i] = j;
  }
  std::vector<char> seen(nv, 0);
  for (int s = 0; s < nv; ++s) {
    if (next[s] < 0 || seen[s]) continue;
    std::vector<int> loop;
    int v = s;
    while (v >= 0 && !seen[v]) {
      seen[v] = 1;
      loop.push_back(v);
      v = next[v];
    }
    if (v != s) manifold = false;  // open chain: not a closed loop
    loops.push_back(std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(),
                   [](const auto& a, const auto& b) { return a.size() > b.size(); });
  return manifold;
}

// Makes the triangles of one slice component agree with their neighbours
// (every interior edge used once in each direction). extract_one orients each
// triangle by its own tet, which is sound in a tet of positive volume but
// arbitrary in a flat one: TetGen keeps zero-volume tets where four surface
// points are coplanar (the quads of a tessellated torus), and one wrongly
// turned triangle there breaks the slice's boundary loop into pieces. So the
// orientation is propagated across manifold edges, and each connected patch
// keeps the orientation that most of its emitted area agrees with; flat tets
// give zero-area triangles, which do not vote.
void orient_consistently(const Eigen::MatrixX3d& V, Eigen::MatrixX3i& F) {
  const int nf = int(F.rows());
  std::unordered_map<long long, std::array<int, 2>> faces_of;  // undirected edge -> up to two faces (-2: more)
  faces_of.reserve(size_t(nf) * 2);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = faces_of.emplace(edge_key(F(f, k), F(f, (k + 1) % 3)), std::array<int, 2>{f, -1});
      if (inserted) continue;
      it->second[1] = it->second[1] == -1 ? f : -2;
    }
  // Does face f use the directed edge a -> b?
  auto uses = [&](int f, int a, int b) {
    for (int k = 0; k < 3; ++k)
      if (F(f, k) == a && F(f, (k + 1) % 3) == b) return true;
    return false;
  };
  std::vector<signed char> flip(size_t(nf), -1);
  std::vector<int> patch, queue;
  for (int seed = 0; seed < nf; ++seed) {
    if (flip[size_t(seed)] >= 0) continue;
    patch.clear();
    queue.assign(1, seed);
    flip[size_t(seed)] = 0;
    double agree = 0;
    while (!queue.empty()) {
      const int f = queue.back();
      queue.pop_back();
      patch.push_back(f);
      const Vec3 a = V.row(F(f, 0)), b = V.row(F(f, 1)), c = V.row(F(f, 2));
      agree += (flip[size_t(f)] ? -1.0 : 1.0) * (b - a).cross(c - a).norm();
      for (int k = 0; k < 3; ++k) {
        const int i = F(f, k), j = F(f, (k + 1) % 3);
        const auto& pair = faces_of[edge_key(i, j)];
        if (pair[1] < 0) continue;  // boundary or non-manifold edge: no neighbour to agree with
        const int g = pair[0] == f ? pair[1] : pair[0];
        if (flip[size_t(g)] >= 0) continue;
        // g agrees with f when it uses the edge the other way round.
        flip[size_t(g)] = static_cast<signed char>(flip[size_t(f)] ^ (uses(g, i, j) ? 1 : 0));
        queue.push_back(g);
      }
    }
    if (agree < 0)
      for (int f : patch) flip[size_t(f)] ^= 1;
  }
  for (int f = 0; f < nf; ++f)
    if (flip[size_t(f)]) std::swap(F(f, 1), F(f, 2));
}

LevelSet extract_one(const TetMesh& tet, const Eigen::VectorXd& u, double c, int level,
                     const int* tets, int ntets) {
  LevelSet ls;
  ls.level = level;
  ls.value = c;
  std::unordered_map<long long, int> vid;
  vid.reserve(size_t(ntets) * 2);
  std::vector<Vec3> P;
  std::vector<Eigen::Vector2i> E;
  std::vector<double> T;
  std::vector<Eigen::Vector3i> tri;
  std::vector<int> tri_tet;
  auto vertex = [&](int a, int b) {  // a below, b above
    auto [it, inserted] = vid.emplace(edge_key(a, b), int(P.size()));
    if (inserted) {
      const double t = (c - u(a)) / (u(b) - u(a));
      P.push_back((1 - t) * Vec3(tet.V.row(a)) + t * Vec3(tet.V.row(b)));
      E.emplace_back(a, b);
      T.push_back(t);
    }
    return it->second;
  };
  // Orientation is decided on the proxy triangle through the edge midpoints: it
  // never degenerates inside a positive tet, and it is oriented like the real
  // triangle for every t in (0, 1), so even a nearly degenerate real triangle
  // gets the consistent orientation.
  auto mid = [&](int i) { return Vec3(0.5 * (tet.V.row(E[i](0)) + tet.V.row(E[i](1)))); };
  auto emit = [&](int i, int j, int k, const Vec3& dir, int t) {
    const Vec3 m0 = mid(i);
    if ((mid(j) - m0).cross(mid(k) - m0).dot(dir) < 0) std::swap(j, k);
    tri.emplace_back(i, j, k);
    tri_tet.push_back(t);
  };
  for (int q = 0; q < ntets; ++q) {
    const int t = tets[q];
    int up[4], dn[4], nu = 0, nd = 0;
    for (int k = 0; k < 4; ++k) {
      const int v = tet.T(t, k);
      if (u(v) >= c) up[nu++] = v;
      else dn[nd++] = v;
    }
    if (nu == 0 || nd == 0) continue;
    Vec3 cu = Vec3::Zero(), cd = Vec3::Zero();
    for (int k = 0; k < nu; ++k) cu += tet.V.row(up[k]).transpose() / nu;
    for (int k = 0; k < nd; ++k) cd += tet.V.row(dn[k]).transpose() / nd;
    const Vec3 dir = cu - cd;
    if (nu == 1) {
      emit(vertex(dn[0], up[0]), vertex(dn[1], up[0]), vertex(dn[2], up[0]), dir, t);
    } else if (nd == 1) {
      emit(vertex(dn[0], up[0]), vertex(dn[0], up[1]), vertex(dn[0], up[2]), dir, t);
    } else {
      // Quad in cyclic order d0u0, d0u1, d1u1, d1u0; split along the shorter diagonal.
      const int q0 = vertex(dn[0], up[0]), q1 = vertex(dn[0], up[1]), q2 = vertex(dn[1], up[1]),
                q3 = vertex(dn[1], up[0]);
      if ((P[q0] - P[q2]).squaredNorm() <= (P[q1] - P[q3]).squaredNorm()) {
        emit(q0, q1, q2, dir, t);
        emit(q0, q2, q3, dir, t);
      } else {
        emit(q0, q1, q3, dir, t);
        emit(q1, q2, q3, dir, t);
      }
    }
  }
  // Components over shared vertices.
  const int nv = int(P.size());
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& f : tri) {
    parent[find(parent, f(1))] = find(parent, f(0));
    parent[find(parent, f(2))] = find(parent, f(0));
  }
  std::vector<int> comp_of_root(nv, -1), tri_comp(tri.size());
  int ncomp = 0;
  for (size_t f = 0; f < tri.size(); ++f) {
    const int r = find(parent, tri[f](0));
    if (comp_of_root[r] < 0) comp_of_root[r] = ncomp++;
    tri_comp[f] = comp_of_root[r];
  }
  ls.components.resize(ncomp);
  std::vector<int> local(nv, -1);
  std::vector<std::vector<int>> comp_tris(ncomp), comp_verts(ncomp);
  for (size_t f = 0; f < tri.size(); ++f) {
    comp_tris[tri_comp[f]].push_back(int(f));
    for (int k = 0; k < 3; ++k) {
      const int v = tri[f](k);
      if (local[v] < 0) {
        local[v] = int(comp_verts[tri_comp[f]].size());
        comp_verts[tri_comp[f]].push_back(v);
      }
    }
  }
  for (int ci = 0; ci < ncomp; ++ci) {
    SliceComponent& s = ls.components[ci];
    s.level = level;
    s.component = ci;
    s.value = c;
    const auto& vs = comp_verts[ci];
    const auto& fs = comp_tris[ci];
    s.V.resize(vs.size(), 3);
    s.edge.resize(vs.size(), 2);
    s.t.resize(vs.size());
    for (size_t i = 0; i < vs.size(); ++i) {
      s.V.row(i) = P[vs[i]];
      s.edge.row(i) = E[vs[i]];
      s.t(i) = T[vs[i]];
    }
    s.F.resize(fs.size(), 3);
    s.tet.resize(fs.size());
    for (size_t f = 0; f < fs.size(); ++f) {
      for (int k = 0; k < 3; ++k) s.F(f, k) = local[tri[fs[f]](k)];
      s.tet(f) = tri_tet[fs[f]];
    }
    orient_consistently(s.V, s.F);
    int nb = 0;
    const bool manifold = boundary_loops(s.F, int(vs.size()), s.boundary_loops, nb);
    s.is_disk = manifold && s.boundary_loops.size() == 1 && euler_characteristic(s) == 1;
  }
  return ls;
}

// A level within kTieTolerance of a vertex value would cut tet edges at t ~ 1 and
// give nearly degenerate triangles (e.g. exactly linear fields on layered
// meshes); such a level is moved by a few kTieStep, alternating sides.
constexpr double kTieTolerance = 1e-6, kTieStep = 2.5e-6;

double tie_free_value(const std::vector<double>& sorted, double c) {
  auto clear = [&](double x) {
    auto it = std::lower_bound(sorted.begin(), sorted.end(), x - kTieTolerance);
    return it == sorted.end() || *it > x + kTieTolerance;
  };
  for (int j = 0; j <= 40; ++j) {
    const double x = c + (j % 2 ? 1 : -1) * ((j + 1) / 2) * kTieStep;
    if (clear(x)) return x;
  }
  return c;
}

}  // namespace

int euler_characteristic(const SliceComponent& c) {
  std::unordered_map<long long, int> edges;
  for (int f = 0; f < c.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) edges.emplace(edge_key(c.F(f, k), c.F(f, (k + 1) % 3)), 0);
  return int(c.V.rows()) - int(edges.size()) + int(c.F.rows());
}

std::vector<double> uniform_level_values(int n) {
  std::vector<double> v(std::max(0, n));
  for (int k = 0; k < n; ++k) v[k] = (k + 0.5) / n;
  return v;
}

std::vector<double> level_values_clear_of(std::vector<double> values, const std::vector<double>& avoid,
                                          double margin) {
  if (!(margin > 0) || avoid.empty()) return values;
  std::vector<double> a = avoid;
  std::sort(a.begin(), a.end());
  for (double& v : values) {
    auto within = [&](double x) {  // the values to avoid closer than margin to x, as [lo, hi)
      return std::make_pair(std::upper_bound(a.begin(), a.end(), x - margin),
                            std::lower_bound(a.begin(), a.end(), x + margin));
    };
    auto [lo, hi] = within(v);
    if (lo == hi) continue;
    // Off the nearest one, on v's side of it, and on in that direction past
    // any others it lands next to (monotone, so it ends).
    const double nearest = *std::min_element(lo, hi, [&](double p, double q) { return std::abs(p - v) < std::abs(q - v); });
    const bool up = v >= nearest;
    // A hair more than the margin, so rounding cannot leave v inside it.
    const double step = margin * (1 + 1e-9);
    for (size_t guard = 0; lo != hi && guard <= a.size(); ++guard) {
      v = up ? *(hi - 1) + step : *lo - step;
      std::tie(lo, hi) = within(v);
    }
  }
  std::sort(values.begin(), values.end());
  values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !(v > 0 && v < 1); }),
               values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  return values;
}

std::vector<double> sweep_level_values(int n, const std::vector<double>& saddle_values) {
  return level_values_clear_of(uniform_level_values(n), saddle_values, n > 0 ? 1.0 / (3.0 * n) : 0.0);
}

std::vector<LevelSet> extract_level_sets(const TetMesh& tet, const Eigen::VectorXd& u, int n) {
  return extract_level_sets(tet, u, uniform_level_values(n));
}

std::vector<LevelSet> extract_level_sets(const TetMesh& tet, const Eigen::VectorXd& u,
                                         const std::vector<double>& requested) {
  const int nt = int(tet.T.rows());
  std::vector<double> sorted(u.data(), u.data() + u.size());
  std::sort(sorted.begin(), sorted.end());
  std::vector<double> values(requested.size());
  for (size_t k = 0; k < requested.size(); ++k) values[k] = tie_free_value(sorted, requested[k]);
  if (!std::is_sorted(values.begin(), values.end())) values = requested;  // levels closer than the nudges
  const int nl = int(values.size());
  // Bucket the tets by the levels that cut them: umin < value <= umax.
  std::vector<int> lo(nt), hi(nt), start(nl + 1, 0);
  for (int t = 0; t < nt; ++t) {
    double a = u(tet.T(t, 0)), b = a;
    for (int k = 1; k < 4; ++k) a = std::min(a, u(tet.T(t, k))), b = std::max(b, u(tet.T(t, k)));
    lo[t] = int(std::upper_bound(values.begin(), values.end(), a) - values.begin());
    hi[t] = int(std::upper_bound(values.begin(), values.end(), b) - values.begin());
    for (int k = lo[t]; k < hi[t]; ++k) ++start[k + 1];
  }
  for (int k = 0; k < nl; ++k) start[k + 1] += start[k];
  std::vector<int> bucket(start[nl]), fill(start.begin(), start.end() - 1);
  for (int t = 0; t < nt; ++t)
    for (int k = lo[t]; k < hi[t]; ++k) bucket[fill[k]++] = t;

  std::vector<LevelSet> out(nl);
  tbb::parallel_for(0, nl, [&](int k) {
    out[k] = extract_one(tet, u, values[k], k, bucket.data() + start[k], start[k + 1] - start[k]);
  });
  return out;
}

void require_disk_slices(const std::vector<LevelSet>& levels) {
  for (const LevelSet& ls : levels)
    for (const SliceComponent& c : ls.components) {
      if (c.is_disk) continue;
      // The centroid of an annulus lies in its hole: name a point on the slice too.
      const Vec3 p = c.V.colwise().mean(), q = c.V.row(0);
      std::ostringstream msg;
      msg << "slice " << ls.level << " (u = " << ls.value << ") component " << c.component << " centred at ("
          << p.x() << ", " << p.y() << ", " << p.z() << "), through (" << q.x() << ", " << q.y() << ", " << q.z()
          << "), is not a disk (" << c.boundary_loops.size()
          << " boundary loops, Euler characteristic " << euler_characteristic(c)
          << "): the sweep's cross-sections have holes; choose other min/max constraints so the "
             "level sets cut the shape like a tube (docs/config.md), or pass --allow-holes to inspect";
      throw TopologyError(msg.str());
    }
}

}  // namespace hexsweep
