#include "field/critical_points.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <unordered_map>

namespace hexsweep {
namespace {

// Vertex-to-tet incidence in CSR form.
struct Incidence {
  std::vector<int> start, tets;
};

Incidence vertex_tets(const TetMesh& m) {
  Incidence inc;
  const int n = int(m.V.rows());
  inc.start.assign(n + 1, 0);
  for (int t = 0; t < m.T.rows(); ++t)
    for (int k = 0; k < 4; ++k) ++inc.start[m.T(t, k) + 1];
  for (int v = 0; v < n; ++v) inc.start[v + 1] += inc.start[v];
  inc.tets.resize(inc.start[n]);
  std::vector<int> fill(inc.start.begin(), inc.start.end() - 1);
  for (int t = 0; t < m.T.rows(); ++t)
    for (int k = 0; k < 4; ++k) inc.tets[fill[m.T(t, k)]++] = t;
  return inc;
}

int find(std::vector<int>& p, int x) {
  while (p[x] != x) x = p[x] = p[p[x]];
  return x;
}

}  // namespace

int CriticalPoints::splits() const {
  int s = 0;
  for (const auto& c : saddles) s += c.split_multiplicity;
  return s;
}
int CriticalPoints::merges() const {
  int s = 0;
  for (const auto& c : saddles) s += c.merge_multiplicity;
  return s;
}

std::vector<SaddleGroup> group_saddles(const CriticalPoints& cp, double radius, double du) {
  const int n = int(cp.saddles.size());
  std::vector<int> parent(n);
  for (int i = 0; i < n; ++i) parent[i] = i;
  // Saddles are sorted by value: only pairs within du of each other can join.
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n && cp.saddles[j].value - cp.saddles[i].value <= du; ++j)
      if ((cp.saddles[i].position - cp.saddles[j].position).norm() <= radius)
        parent[find(parent, j)] = find(parent, i);
  std::vector<int> group_of(n, -1);
  std::vector<SaddleGroup> groups;
  for (int i = 0; i < n; ++i) {
    const int r = find(parent, i);
    if (group_of[r] < 0) {
      group_of[r] = int(groups.size());
      groups.emplace_back();
    }
    groups[group_of[r]].members.push_back(i);
  }
  for (SaddleGroup& g : groups) {
    int net = 0;
    for (int i : g.members) net += cp.saddles[i].split_multiplicity - cp.saddles[i].merge_multiplicity;
    g.net_splits = std::max(0, net);
    g.net_merges = std::max(0, -net);
    // Representative: the first member acting in the net direction (else the first).
    int rep = g.members[0];
    for (int i : g.members)
      if ((net > 0 && cp.saddles[i].split_multiplicity > 0) || (net < 0 && cp.saddles[i].merge_multiplicity > 0)) {
        rep = i;
        break;
      }
    g.value = cp.saddles[rep].value;
    g.position = cp.saddles[rep].position;
  }
  return groups;
}

const char* critical_type_name(CriticalType t) {
  switch (t) {
    case CriticalType::regular: return "regular";
    case CriticalType::minimum: return "minimum";
    case CriticalType::maximum: return "maximum";
    case CriticalType::saddle: return "saddle";
    case CriticalType::constrained: return "constrained";
  }
  return "?";
}

const char* saddle_kind(const CriticalPoint& saddle) {
  if (saddle.split_multiplicity > 0 && saddle.merge_multiplicity > 0) return "split+merge";
  return saddle.split_multiplicity > 0 ? "split" : "merge";
}

CriticalPoints classify_critical_points(const TetMesh& tet, const Eigen::VectorXd& u,
                                        const std::vector<char>& constrained) {
  const int n = int(tet.V.rows());
  const Incidence inc = vertex_tets(tet);
  std::vector<CriticalPoint> info(n);
  CriticalPoints out;
  out.type.assign(n, CriticalType::regular);
  auto below = [&](int a, int b) { return u(a) < u(b) || (u(a) == u(b) && a < b); };

  tbb::parallel_for(tbb::blocked_range<int>(0, n), [&](const tbb::blocked_range<int>& r) {
    std::vector<int> local_ids, parent;
    std::unordered_map<int, int> local;
    // Undirected link edges with their triangle count (1 = on the link boundary).
    std::unordered_map<long long, int> edge_count;
    for (int v = r.begin(); v < r.end(); ++v) {
      CriticalPoint& cp = info[v];
      cp.vertex = v;
      cp.value = u(v);
      cp.position = tet.V.row(v);
      if (inc.start[v] == inc.start[v + 1]) continue;
      if (constrained[v]) {
        out.type[v] = CriticalType::constrained;
        continue;
      }
      local.clear();
      local_ids.clear();
      edge_count.clear();
      auto id = [&](int w) {
        auto [it, inserted] = local.emplace(w, int(local_ids.size()));
        if (inserted) local_ids.push_back(w);
        return it->second;
      };
      for (int k = inc.start[v]; k < inc.start[v + 1]; ++k) {
        const int t = inc.tets[k];
        int opp[3], m = 0;
        for (int j = 0; j < 4; ++j)
          if (tet.T(t, j) != v) opp[m++] = id(tet.T(t, j));
        for (int e = 0; e < 3; ++e) {
          int a = opp[e], b = opp[(e + 1) % 3];
          if (a > b) std::swap(a, b);
          ++edge_count[(long long)a << 32 | b];
        }
      }
      const int nl = int(local_ids.size());
      parent.resize(nl);
      for (int i = 0; i < nl; ++i) parent[i] = i;
      std::vector<char> on_rim(nl, 0);
      bool boundary = false;
      for (const auto& [key, count] : edge_count) {
        const int a = int(key >> 32), b = int(key & 0xffffffff);
        if (count == 1) on_rim[a] = on_rim[b] = 1, boundary = true;
        if (below(local_ids[a], v) == below(local_ids[b], v)) parent[find(parent, a)] = find(parent, b);
      }
      std::vector<char> counted(nl, 0), touches(nl, 0);
      for (int i = 0; i < nl; ++i)
        if (on_rim[i]) touches[find(parent, i)] = 1;
      int L = 0, U = 0;
      for (int i = 0; i < nl; ++i) {
        const int r0 = find(parent, i);
        if (counted[r0]) continue;
        counted[r0] = 1;
        const int w = (!boundary || touches[r0]) ? 1 : 2;
        (below(local_ids[i], v) ? L : U) += w;
      }
      cp.on_boundary = boundary;
      cp.lower_components = L;
      cp.upper_components = U;
      if (L == 0) out.type[v] = CriticalType::minimum;
      else if (U == 0) out.type[v] = CriticalType::maximum;
      else if (L > 1 || U > 1) {
        out.type[v] = CriticalType::saddle;
        cp.split_multiplicity = std::max(0, U - 1);
        cp.merge_multiplicity = std::max(0, L - 1);
      }
    }
  });
  for (int v = 0; v < n; ++v) {
    info[v].type = out.type[v];
    if (out.type[v] == CriticalType::saddle) out.saddles.push_back(info[v]);
    if (out.type[v] == CriticalType::minimum || out.type[v] == CriticalType::maximum)
      out.unintended_extrema.push_back(info[v]);
  }
  std::sort(out.saddles.begin(), out.saddles.end(), [&](const CriticalPoint& a, const CriticalPoint& b) {
    return below(a.vertex, b.vertex);
  });
  return out;
}

}  // namespace hexsweep
