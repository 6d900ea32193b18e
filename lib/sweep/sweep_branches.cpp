#include "sweep/sweep_branches.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>

#include "mesh/error.h"
#include "mesh/union_find.h"

namespace hexsweep {
namespace {

// Face neighbours of every tet (-1 on the boundary).
Eigen::MatrixX4i tet_neighbours(const TetMesh& m) {
  struct Face {
    std::array<int, 3> v;
    int tet;
  };
  std::vector<Face> faces;
  faces.reserve(size_t(m.T.rows()) * 4);
  for (int t = 0; t < m.T.rows(); ++t)
    for (int k = 0; k < 4; ++k) {
      std::array<int, 3> f;
      for (int j = 0, c = 0; j < 4; ++j)
        if (j != k) f[size_t(c++)] = m.T(t, j);
      std::sort(f.begin(), f.end());
      faces.push_back({f, t});
    }
  std::sort(faces.begin(), faces.end(), [](const Face& a, const Face& b) { return a.v < b.v; });
  Eigen::MatrixX4i nb = Eigen::MatrixX4i::Constant(m.T.rows(), 4, -1);
  std::vector<int> fill(size_t(m.T.rows()), 0);
  for (size_t i = 0; i + 1 < faces.size(); ++i)
    if (faces[i].v == faces[i + 1].v) {
      const int a = faces[i].tet, b = faces[i + 1].tet;
      nb(a, fill[size_t(a)]++) = b;
      nb(b, fill[size_t(b)]++) = a;
      ++i;
    }
  return nb;
}

}  // namespace

SweepStructure sweep_structure(const std::vector<LevelSet>& levels, const TetMesh& tets, const Eigen::VectorXd& u) {
  SweepStructure out;
  const int nl = int(levels.size());
  if (nl == 0) throw TopologyError("the sweep has no level sets");
  std::vector<int> first(size_t(nl) + 1, 0);  // node id of (l, 0)
  for (int l = 0; l < nl; ++l) first[size_t(l) + 1] = first[size_t(l)] + int(levels[size_t(l)].components.size());
  out.node_count = first[size_t(nl)];
  std::vector<std::vector<int>> next(size_t(out.node_count)), prev(size_t(out.node_count));

  const Eigen::MatrixX4i nb = tet_neighbours(tets);
  Eigen::VectorXd lo(tets.T.rows()), hi(tets.T.rows());
  for (int t = 0; t < tets.T.rows(); ++t) {
    lo[t] = hi[t] = u[tets.T(t, 0)];
    for (int k = 1; k < 4; ++k) {
      lo[t] = std::min(lo[t], u[tets.T(t, k)]);
      hi[t] = std::max(hi[t], u[tets.T(t, k)]);
    }
  }
  // Tets sorted by their lowest value: the band of a level pair is a prefix
  // window, found without scanning all tets per pair.
  std::vector<int> by_lo(size_t(tets.T.rows()));
  std::iota(by_lo.begin(), by_lo.end(), 0);
  std::sort(by_lo.begin(), by_lo.end(), [&](int a, int b) { return lo[a] < lo[b]; });
  UnionFind uf(int(tets.T.rows()));
  std::vector<char> in_band(size_t(tets.T.rows()), 0);
  for (int l = 0; l + 1 < nl; ++l) {
    const double a = levels[size_t(l)].value, b = levels[size_t(l) + 1].value;
    std::vector<int> band;
    for (int t : by_lo) {
      if (lo[t] > b) break;
      if (hi[t] >= a) band.push_back(t);
    }
    for (int t : band) in_band[size_t(t)] = 1;
    // Two band tets are joined within the slab a <= u <= b only if the face
    // they share meets the slab too: tets on either side of a saddle just
    // below a (or above b) both reach into the slab, but only at vertices the
    // saddle keeps apart, and joining them would merge disks that split there.
    auto face_meets_slab = [&](int t, int o) {
      double flo = 1e300, fhi = -1e300;
      for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
          if (tets.T(t, i) == tets.T(o, j)) {
            flo = std::min(flo, u[tets.T(t, i)]);
            fhi = std::max(fhi, u[tets.T(t, i)]);
          }
      return fhi >= a && flo <= b;
    };
    for (int t : band)
      for (int k = 0; k < 4; ++k) {
        const int o = nb(t, k);
        if (o > t && in_band[size_t(o)] && face_meets_slab(t, o)) uf.unite(t, o);
      }
    std::map<int, std::vector<int>> below, above;  // band root -> nodes
    for (int side = 0; side < 2; ++side) {
      const LevelSet& ls = levels[size_t(l + side)];
      for (size_t c = 0; c < ls.components.size(); ++c) {
        const auto& tet = ls.components[c].tet;
        if (tet.size() == 0) continue;
        (side == 0 ? below : above)[uf.find(tet[0])].push_back(first[size_t(l + side)] + int(c));
      }
    }
    for (const auto& [root, lows] : below) {
      const auto it = above.find(root);
      if (it == above.end()) continue;
      for (int x : lows)
        for (int y : it->second) {
          next[size_t(x)].push_back(y);
          prev[size_t(y)].push_back(x);
          ++out.edge_count;
        }
    }
    for (int t : band) {
      in_band[size_t(t)] = 0;
      uf.reset(t);
    }
  }

  auto level_of = [&](int node) { return int(std::upper_bound(first.begin(), first.end(), node) - first.begin()) - 1; };
  auto key = [&](int node) {
    const int l = level_of(node);
    return std::array<int, 2>{l, node - first[size_t(l)]};
  };
  // Branches: start at every node that does not continue a one-to-one edge.
  auto one_to_one = [&](int x) { return next[size_t(x)].size() == 1 && prev[size_t(next[size_t(x)][0])].size() == 1; };
  std::vector<int> branch_of(size_t(out.node_count), -1);
  for (int n = 0; n < out.node_count; ++n) {
    const bool continues = prev[size_t(n)].size() == 1 && one_to_one(prev[size_t(n)][0]);
    if (continues) continue;
    SweepBranch b;
    for (int x = n;; x = next[size_t(x)][0]) {
      b.slices.push_back(key(x));
      branch_of[size_t(x)] = int(out.branches.size());
      if (!one_to_one(x)) break;
    }
    out.branches.push_back(std::move(b));
  }
  // Events: connected groups of the non-one-to-one edges between two levels.
  std::vector<char> seen(size_t(out.node_count), 0);
  for (int n = 0; n < out.node_count; ++n) {
    if (seen[size_t(n)] || next[size_t(n)].empty() || one_to_one(n)) continue;
    std::vector<int> lows, highs, stack{n};
    std::vector<char> high_seen(size_t(out.node_count), 0);
    seen[size_t(n)] = 1;
    while (!stack.empty()) {
      const int x = stack.back();
      stack.pop_back();
      lows.push_back(x);
      for (int y : next[size_t(x)]) {
        if (high_seen[size_t(y)]) continue;
        high_seen[size_t(y)] = 1;
        highs.push_back(y);
        for (int z : prev[size_t(y)])
          if (!seen[size_t(z)]) {
            seen[size_t(z)] = 1;
            stack.push_back(z);
          }
      }
    }
    const int l = level_of(n);
    SweepEvent e;
    e.level_below = l;
    e.value = 0.5 * (levels[size_t(l)].value + levels[size_t(l) + 1].value);
    if (lows.size() > 1 && highs.size() > 1) {
      std::ostringstream msg;
      msg << "between level " << l << " (u = " << levels[size_t(l)].value << ") and the next, " << lows.size()
          << " slice disks merge while " << highs.size()
          << " split: the sweep needs more slices there to separate the two saddles (--slices); if they lie at "
             "one value (a symmetric design that leaves u flat between them), no number of slices does: move "
             "a constraint";
      throw TopologyError(msg.str());
    }
    e.kind = lows.size() == 1 ? SweepEvent::Kind::split : SweepEvent::Kind::merge;
    for (int x : lows) e.below.push_back(branch_of[size_t(x)]);
    for (int y : highs) e.above.push_back(branch_of[size_t(y)]);
    const int id = int(out.events.size());
    for (int b : e.below) out.branches[size_t(b)].end_event = id;
    for (int b : e.above) out.branches[size_t(b)].start_event = id;
    out.events.push_back(std::move(e));
  }
  return out;
}

std::string describe(const SweepStructure& s) {
  std::ostringstream o;
  int splits = 0, merges = 0;
  for (const auto& e : s.events) (e.kind == SweepEvent::Kind::split ? splits : merges)++;
  o << s.branches.size() << " branch" << (s.branches.size() == 1 ? "" : "es") << ", " << splits << " split"
    << (splits == 1 ? "" : "s") << ", " << merges << " merge" << (merges == 1 ? "" : "s");
  if (!s.events.empty()) {
    o << " (u =";
    for (size_t i = 0; i < s.events.size(); ++i) o << (i ? ", " : " ") << s.events[i].value;
    o << ")";
  }
  return o.str();
}

}  // namespace hexsweep

namespace hexsweep {

void join_events_through(SweepStructure& s, int b) {
  SweepBranch& br = s.branches[size_t(b)];
  const int e1 = br.start_event, e2 = br.end_event;
  if (e1 < 0 || e2 < 0 || s.events[size_t(e1)].kind != s.events[size_t(e2)].kind)
    throw InternalError("join_events_through: the branch does not join two events of one kind");
  const bool split = s.events[size_t(e1)].kind == SweepEvent::Kind::split;
  // Split: e1 (below) takes e2's parts in place of b; merge: e2 (above) takes e1's.
  const int keep = split ? e1 : e2, drop = split ? e2 : e1;
  SweepEvent& k = s.events[size_t(keep)];
  const SweepEvent& d = s.events[size_t(drop)];
  std::vector<int>& parts = split ? k.above : k.below;
  const std::vector<int>& more = split ? d.above : d.below;
  parts.erase(std::remove(parts.begin(), parts.end(), b), parts.end());
  parts.insert(parts.end(), more.begin(), more.end());
  for (int p : more) (split ? s.branches[size_t(p)].start_event : s.branches[size_t(p)].end_event) = keep;
  // Remove the event and the branch, renumbering the rest.
  s.events.erase(s.events.begin() + drop);
  for (auto& x : s.branches) {
    if (x.start_event > drop) --x.start_event;
    if (x.end_event > drop) --x.end_event;
  }
  s.branches.erase(s.branches.begin() + b);
  for (auto& e : s.events)
    for (auto* list : {&e.below, &e.above})
      for (int& id : *list)
        if (id > b) --id;
}

}  // namespace hexsweep
