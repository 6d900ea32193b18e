#include "iga_export/patch_topology.h"

#include <algorithm>
#include <map>
#include <numeric>

#include "spline/spline_eval.h"

namespace hexsweep::iga {

std::array<int, 2> face_tangents(int side) {
  const int n = side_direction(side);
  if (n == 0) return {1, 2};
  if (n == 1) return {0, 2};
  return {0, 1};
}

int face_corner(int side, int x, int y) {
  int c[3];
  c[side_direction(side)] = side_is_max(side) ? 1 : 0;
  const auto t = face_tangents(side);
  c[t[0]] = x;
  c[t[1]] = y;
  return c[0] + 2 * c[1] + 4 * c[2];
}

Vec3 map_across(const PatchInterface& f, const Vec3& t_a) {
  Vec3 t_b;
  for (int d = 0; d < 3; ++d) {
    const int e = f.direction_map[size_t(d)];
    t_b[e] = f.direction_same[size_t(d)] ? t_a[d] : 1.0 - t_a[d];
  }
  // On the face the normal coordinate is fixed by side_b (the orientation entry
  // of the normal direction describes the crossing, not a point map).
  t_b[side_direction(f.side_b)] = side_is_max(f.side_b) ? 1.0 : 0.0;
  return t_b;
}

namespace {

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(size_t(n)) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[size_t(a)] != a) a = parent[size_t(a)] = parent[size_t(parent[size_t(a)])];
    return a;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
  }
};

std::vector<CornerIds> number_classes(UnionFind& uf, int patches) {
  std::vector<CornerIds> ids(static_cast<size_t>(patches));
  std::map<int, int> number;
  for (int p = 0; p < patches; ++p)
    for (int c = 0; c < 8; ++c) {
      const int root = uf.find(8 * p + c);
      auto it = number.find(root);
      if (it == number.end()) it = number.emplace(root, int(number.size())).first;
      ids[size_t(p)][size_t(c)] = it->second;
    }
  return ids;
}

int corner_of(const Vec3& t) { return int(t[0] > 0.5) + 2 * int(t[1] > 0.5) + 4 * int(t[2] > 0.5); }

Vec3 corner_parameter(int c) { return Vec3(c & 1, (c >> 1) & 1, c >> 2); }

}  // namespace

std::vector<CornerIds> corner_ids_from_interfaces(const Multipatch& mp) {
  const int n = int(mp.patches.size());
  UnionFind uf(8 * n);
  for (const PatchInterface& f : mp.interfaces)
    for (int x = 0; x < 2; ++x)
      for (int y = 0; y < 2; ++y) {
        const int ca = face_corner(f.side_a, x, y);
        const int cb = corner_of(map_across(f, corner_parameter(ca)));
        uf.unite(8 * f.patch_a + ca, 8 * f.patch_b + cb);
      }
  return number_classes(uf, n);
}

std::vector<CornerIds> corner_ids_from_geometry(const Multipatch& mp, double tol) {
  const int n = int(mp.patches.size());
  std::vector<Vec3> x(size_t(8 * n));
  for (int p = 0; p < n; ++p)
    for (int c = 0; c < 8; ++c)
      x[size_t(8 * p + c)] = evaluate(mp.patches[size_t(p)], domain_point(mp.patches[size_t(p)], corner_parameter(c)));
  UnionFind uf(8 * n);
  // Sort along x so only nearby candidates are compared.
  std::vector<int> order(x.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return x[size_t(a)][0] < x[size_t(b)][0]; });
  for (size_t i = 0; i < order.size(); ++i)
    for (size_t j = i + 1; j < order.size() && x[size_t(order[j])][0] - x[size_t(order[i])][0] <= tol; ++j)
      if ((x[size_t(order[i])] - x[size_t(order[j])]).norm() <= tol) uf.unite(order[i], order[j]);
  return number_classes(uf, n);
}

bool topology_from_corner_ids(const std::vector<CornerIds>& ids, std::vector<PatchInterface>& interfaces,
                              std::vector<PatchBoundary>& boundary) {
  std::map<std::array<int, 4>, std::vector<std::pair<int, int>>> faces;  // sorted ids -> (patch, side)
  std::vector<std::pair<int, int>> order;
  for (int p = 0; p < int(ids.size()); ++p)
    for (int s = 0; s < 6; ++s) {
      std::array<int, 4> key;
      for (int q = 0; q < 4; ++q) key[size_t(q)] = ids[size_t(p)][size_t(face_corner(s, q & 1, q >> 1))];
      std::sort(key.begin(), key.end());
      if (std::adjacent_find(key.begin(), key.end()) != key.end()) return false;
      faces[key].push_back({p, s});
      order.push_back({p, s});
    }
  std::vector<PatchInterface> out_interfaces;
  std::vector<PatchBoundary> out_boundary;
  std::map<std::pair<int, int>, bool> done;
  for (const auto& [p, s] : order) {
    if (done[{p, s}]) continue;
    std::array<int, 4> key;
    for (int q = 0; q < 4; ++q) key[size_t(q)] = ids[size_t(p)][size_t(face_corner(s, q & 1, q >> 1))];
    std::sort(key.begin(), key.end());
    const auto& users = faces[key];
    if (users.size() > 2) return false;
    done[{p, s}] = true;
    if (users.size() == 1) {
      out_boundary.push_back({p, s});
      continue;
    }
    const auto [pb, sb] = users[0] == std::make_pair(p, s) ? users[1] : users[0];
    done[{pb, sb}] = true;
    // Face coordinates on b of each corner id.
    std::map<int, std::pair<int, int>> on_b;
    for (int q = 0; q < 4; ++q) on_b[ids[size_t(pb)][size_t(face_corner(sb, q & 1, q >> 1))]] = {q & 1, q >> 1};
    PatchInterface f;
    f.patch_a = p, f.side_a = s, f.patch_b = pb, f.side_b = sb;
    const auto ta = face_tangents(s), tb = face_tangents(sb);
    const auto origin = on_b.at(ids[size_t(p)][size_t(face_corner(s, 0, 0))]);
    for (int e = 0; e < 2; ++e) {
      const auto end = on_b.at(ids[size_t(p)][size_t(face_corner(s, e == 0, e == 1))]);
      const int b_dir = end.first != origin.first ? 0 : 1;  // which b face coordinate changes
      f.direction_map[size_t(ta[size_t(e)])] = tb[size_t(b_dir)];
      f.direction_same[size_t(ta[size_t(e)])] = (b_dir == 0 ? end.first : end.second) == 1;
    }
    f.direction_map[size_t(side_direction(s))] = side_direction(sb);
    f.direction_same[size_t(side_direction(s))] = side_is_max(s) != side_is_max(sb);
    out_interfaces.push_back(f);
  }
  interfaces = std::move(out_interfaces);
  boundary = std::move(out_boundary);
  return true;
}

double interface_mismatch(const Multipatch& mp, const PatchInterface& f, int n) {
  const SplineVolume& a = mp.patches[size_t(f.patch_a)];
  const SplineVolume& b = mp.patches[size_t(f.patch_b)];
  const auto t = face_tangents(f.side_a);
  double worst = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      Vec3 ta;
      ta[side_direction(f.side_a)] = side_is_max(f.side_a) ? 1.0 : 0.0;
      ta[t[0]] = n > 1 ? double(i) / (n - 1) : 0.5;
      ta[t[1]] = n > 1 ? double(j) / (n - 1) : 0.5;
      const Vec3 xa = evaluate(a, domain_point(a, ta));
      const Vec3 xb = evaluate(b, domain_point(b, map_across(f, ta)));
      worst = std::max(worst, (xa - xb).norm());
    }
  return worst;
}

}  // namespace hexsweep::iga
