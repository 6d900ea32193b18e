#include "iga_export/mfem_nurbs.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "iga_export/patch_topology.h"
#include "iga_export/text_scan.h"
#include "iga_export/volume_check.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"

namespace hexsweep {
namespace {

using iga::format_double;

// MFEM's CUBE (fem/geom.cpp): vertex m sits at these (u,v,w); we store corners
// lexicographically (c = i + 2j + 4k).
constexpr int mfem_to_lex[8] = {0, 1, 3, 2, 4, 5, 7, 6};
// CUBE edges (MFEM vertex pairs), each running in increasing local parameter.
constexpr int cube_edges[12][2] = {{0, 1}, {1, 2}, {3, 2}, {0, 3}, {4, 5}, {5, 6},
                                   {7, 6}, {4, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
constexpr int cube_edge_direction[12] = {0, 1, 0, 1, 0, 1, 0, 1, 2, 2, 2, 2};
// CUBE faces (outward), indexed by our side number 0..5.
constexpr int cube_face_of_side[6][4] = {{3, 0, 4, 7}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                         {2, 3, 7, 6}, {3, 2, 1, 0}, {4, 5, 6, 7}};

struct EdgeUse {
  int node;  // patch * 3 + direction
  int sign;  // +1 when the local direction runs from the lower to the higher global vertex
};

}  // namespace

std::string mfem_nurbs_string(const Multipatch& mp, const std::string& path) {
  const int n = int(mp.patches.size());
  const std::vector<iga::CornerIds> ids = iga::corner_ids_from_interfaces(mp);
  int nv = 0;
  for (int p = 0; p < n; ++p) {
    iga::CornerIds s = ids[size_t(p)];
    std::sort(s.begin(), s.end());
    if (std::adjacent_find(s.begin(), s.end()) != s.end())
      throw OutputError(path, "patch " + std::to_string(p) +
                                  ": two of its corners are glued together by the interfaces; MFEM needs 8 distinct patch vertices");
    nv = std::max(nv, s.back() + 1);
  }
  // Global edges by vertex pair, and the patch directions using each.
  std::map<std::pair<int, int>, std::vector<EdgeUse>> edges;
  for (int p = 0; p < n; ++p)
    for (int e = 0; e < 12; ++e) {
      const int a = ids[size_t(p)][size_t(mfem_to_lex[cube_edges[e][0]])];
      const int b = ids[size_t(p)][size_t(mfem_to_lex[cube_edges[e][1]])];
      edges[{std::min(a, b), std::max(a, b)}].push_back({3 * p + cube_edge_direction[e], a < b ? 1 : -1});
    }
  // Knot-vector classes with orientation: o[node] = +1 if the patch direction
  // runs along the class's direction. Breadth-first over shared edges.
  std::vector<std::vector<std::pair<int, int>>> adj(size_t(3 * n));  // (other node, relative sign)
  for (const auto& [key, uses] : edges)
    for (size_t i = 1; i < uses.size(); ++i) {
      const int rel = uses[0].sign * uses[i].sign;
      adj[size_t(uses[0].node)].push_back({uses[i].node, rel});
      adj[size_t(uses[i].node)].push_back({uses[0].node, rel});
    }
  std::vector<int> cls(size_t(3 * n), -1), orient(size_t(3 * n), 0);
  int nk = 0;
  std::vector<int> representative;
  for (int start = 0; start < 3 * n; ++start) {
    if (cls[size_t(start)] >= 0) continue;
    cls[size_t(start)] = nk, orient[size_t(start)] = 1;
    representative.push_back(start);
    std::vector<int> queue{start};
    for (size_t q = 0; q < queue.size(); ++q) {
      const int x = queue[q];
      for (const auto& [y, rel] : adj[size_t(x)]) {
        const int want = orient[size_t(x)] * rel;
        if (cls[size_t(y)] < 0) {
          cls[size_t(y)] = nk, orient[size_t(y)] = want;
          queue.push_back(y);
        } else if (orient[size_t(y)] != want) {
          // E.g. a closed sweep whose layout comes back turned (sweep/closed_sweep.h):
          // a patch's four parallel edges would need two directions.
          throw OutputError(path, "patch directions around a shared edge cannot be oriented consistently for MFEM "
                                  "(a knot-vector class meets itself reversed, as around a closed sweep whose layout "
                                  "comes back turned)");
        }
      }
    }
    ++nk;
  }
  // Patches sharing a knot vector must agree on degree and control-point count.
  for (int x = 0; x < 3 * n; ++x) {
    const int r = representative[size_t(cls[size_t(x)])];
    const KnotVector& a = mp.patches[size_t(x / 3)].basis[size_t(x % 3)];
    const KnotVector& b = mp.patches[size_t(r / 3)].basis[size_t(r % 3)];
    if (a.degree != b.degree || a.size() != b.size())
      throw OutputError(path, "patches " + std::to_string(x / 3) + " and " + std::to_string(r / 3) +
                                  " share an edge but their knot vectors differ (degree or count); MFEM needs conforming patches");
  }

  std::ostringstream out;
  out << "MFEM NURBS mesh v1.0\n\n# written by hexsweep: " << n << " patches\n\ndimension\n3\n\nelements\n" << n << "\n";
  for (int p = 0; p < n; ++p) {
    out << "1 5";
    for (int m = 0; m < 8; ++m) out << " " << ids[size_t(p)][size_t(mfem_to_lex[m])];
    out << "\n";
  }
  out << "\nboundary\n" << mp.boundary.size() << "\n";
  for (const PatchBoundary& b : mp.boundary) {
    out << "1 3";
    for (int q = 0; q < 4; ++q) out << " " << ids[size_t(b.patch)][size_t(mfem_to_lex[cube_face_of_side[b.side][q]])];
    out << "\n";
  }
  out << "\nedges\n" << edges.size() << "\n";
  for (const auto& [key, uses] : edges) {
    // Listed from->to along the knot vector's own direction.
    const int dir = orient[size_t(uses[0].node)] * uses[0].sign;  // +1: kv runs low -> high
    out << cls[size_t(uses[0].node)] << " " << (dir > 0 ? key.first : key.second) << " "
        << (dir > 0 ? key.second : key.first) << "\n";
  }
  out << "\nvertices\n" << nv << "\n\npatches\n";
  for (int p = 0; p < n; ++p) {
    const SplineVolume& v = mp.patches[size_t(p)];
    out << "\n# patch " << p << "\nknotvectors\n3\n";
    for (int d = 0; d < 3; ++d) {
      const KnotVector& kv = v.basis[size_t(d)];
      out << kv.degree << " " << kv.size();
      for (double t : kv.knots) out << " " << format_double(t);
      out << "\n";
    }
    out << "\ndimension\n3\n\ncontrolpoints_cartesian\n";
    for (Eigen::Index i = 0; i < v.control_points.rows(); ++i)
      out << format_double(v.control_points(i, 0)) << " " << format_double(v.control_points(i, 1)) << " "
          << format_double(v.control_points(i, 2)) << " " << format_double(v.rational() ? v.weights[i] : 1.0) << "\n";
  }
  return out.str();
}

void write_mfem_nurbs_file(const std::string& path, const Multipatch& mp) {
  iga::check_multipatch_for_output(path, mp);
  const std::string text = mfem_nurbs_string(mp, path);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

void write_mfem_nurbs_file(const std::string& path, const Multipatch& mp, const std::string& text) {
  iga::check_multipatch_for_output(path, mp);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

namespace {

KnotVector read_mfem_knot_vector(iga::TextScanner& in) {
  KnotVector kv;
  kv.degree = int(in.next_int("knot vector order", 1, iga::max_degree));
  const long long ncp = in.next_int("knot vector control-point count", kv.degree + 1, iga::max_control_points);
  if ((long long)in.remaining() < ncp + kv.degree + 1) in.fail("knot vector shorter than order + ncp + 1 knots");
  for (long long i = 0; i < ncp + kv.degree + 1; ++i) kv.knots.push_back(in.next_double("knot"));
  const std::string problem = iga::knot_vector_problem(kv);
  if (!problem.empty()) in.fail(problem);
  return kv;
}


void read_patches_form(iga::TextScanner& in, long long ne, Multipatch& mp) {
  for (long long p = 0; p < ne; ++p) {
    SplineVolume v;
    in.expect("knotvectors");
    if (in.next_int("patch knot-vector count", 1, 3) != 3) in.fail("a volume patch needs 3 knot vectors");
    long long total = 1;
    for (int d = 0; d < 3; ++d) {
      v.basis[size_t(d)] = read_mfem_knot_vector(in);
      total *= v.count(d);
      if (total > iga::max_control_points) in.fail("too many control points");
    }
    in.expect("dimension");
    if (in.next_int("patch dimension", 1, 3) != 3) in.fail("patch space dimension must be 3");
    const std::string kind = in.next("controlpoints");
    const bool cartesian = kind == "controlpoints_cartesian";
    if (!cartesian && kind != "controlpoints" && kind != "controlpoints_homogeneous")
      in.fail("expected controlpoints, controlpoints_homogeneous or controlpoints_cartesian");
    if ((long long)in.remaining() < 4 * total) in.fail("file ends before all " + std::to_string(total) + " control points");
    v.control_points.resize(total, 3);
    Eigen::VectorXd w(total);
    for (long long i = 0; i < total; ++i) {
      double c[4];
      for (double& x : c) x = in.next_double("control point coordinate");
      if (!(c[3] > 0)) in.fail("control point weight is not positive");
      for (int k = 0; k < 3; ++k) v.control_points(i, k) = cartesian ? c[k] : c[k] / c[3];
      w[i] = c[3];
    }
    if (!v.control_points.allFinite()) in.fail("control point overflow");
    if (!(w.array() == 1.0).all()) v.weights = w;
    mp.patches.push_back(std::move(v));
  }
}


// MFEM's CheckPatches: within a patch the four parallel edges must carry one
// knot vector with one sign (signed index -1-kv when an edge is listed from its
// higher vertex, flipped again when the patch runs along it from its higher
// vertex). MFEM aborts on such files, so we reject them too.
void check_edge_knot_mapping(iga::TextScanner& in, const std::vector<iga::CornerIds>& lex_ids,
                             const std::vector<std::array<int, 3>>& edge_rows) {
  std::map<std::pair<int, int>, int> signed_kv;
  for (const auto& r : edge_rows)
    signed_kv[{std::min(r[1], r[2]), std::max(r[1], r[2])}] = r[1] <= r[2] ? r[0] : -1 - r[0];
  for (size_t p = 0; p < lex_ids.size(); ++p) {
    int value[12];
    for (int e = 0; e < 12; ++e) {
      const int a = lex_ids[p][size_t(mfem_to_lex[cube_edges[e][0]])], b = lex_ids[p][size_t(mfem_to_lex[cube_edges[e][1]])];
      const auto it = signed_kv.find({std::min(a, b), std::max(a, b)});
      if (it == signed_kv.end())
        in.fail("patch " + std::to_string(p) + " edge " + std::to_string(a) + "-" + std::to_string(b) + " is not in the edges list");
      value[e] = a < b ? it->second : -1 - it->second;
    }
    for (int e = 0; e < 12; ++e) {
      const int first = e < 8 ? e % 2 : 8;
      if (value[e] != value[first])
        in.fail("patch " + std::to_string(p) + ": inconsistent edge-to-knot-vector mapping (the four parallel edges must share one knot vector and direction)");
    }
  }
}

// ---- the global form: MFEM's own DOF numbering (NURBSExtension::GenerateOffsets,
// NURBSPatchMap): patch-topology vertices, then the interior control points of
// every edge (in `edges` order), of every face (numbered by first appearance
// over the patches' CUBE faces), then of every patch.

constexpr int cube_faces[6][4] = {{3, 2, 1, 0}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}, {4, 5, 6, 7}};

// Mesh::GetQuadOrientation(base, test).
int quad_orientation(const std::array<int, 4>& base, const std::array<int, 4>& test) {
  int i = 3;
  for (int q = 0; q < 4; ++q)
    if (test[size_t(q)] == base[0]) {
      i = q;
      break;
    }
  return test[size_t((i + 1) % 4)] == base[1] ? 2 * i : 2 * i + 1;
}

int or1d(int n, int N, int o) { return o > 0 ? n : N - 1 - n; }

int or2d(int n1, int n2, int N1, int N2, int o) {
  switch (o) {
    case 0: return n1 + n2 * N1;
    case 1: return n2 + n1 * N2;
    case 2: return n2 + (N1 - 1 - n1) * N2;
    case 3: return (N1 - 1 - n1) + n2 * N1;
    case 4: return (N1 - 1 - n1) + (N2 - 1 - n2) * N1;
    case 5: return (N2 - 1 - n2) + (N1 - 1 - n1) * N2;
    case 6: return (N2 - 1 - n2) + n1 * N2;
    default: return n1 + (N2 - 1 - n2) * N1;
  }
}

KnotVector flipped(const KnotVector& kv) {
  KnotVector r = kv;
  const double a = kv.knots.front(), b = kv.knots.back();
  for (size_t i = 0; i < kv.knots.size(); ++i) r.knots[i] = a + b - kv.knots[kv.knots.size() - 1 - i];
  return r;
}

std::vector<SplineVolume> read_global_form(iga::TextScanner& in, const std::vector<iga::CornerIds>& lex_ids, int nv,
                                           const std::vector<std::array<int, 3>>& edge_rows) {
  const long long nk = in.next_int("knot vector count", 1, (long long)in.remaining() / 4 + 1);
  std::vector<KnotVector> kvs;
  for (long long k = 0; k < nk; ++k) kvs.push_back(read_mfem_knot_vector(in));
  if (edge_rows.empty()) in.fail("the global form needs an explicit edges list");
  // Edges in file order; signed knot vector (MFEM: -1-kv when listed high -> low).
  std::map<std::pair<int, int>, int> edge_of;
  std::vector<int> edge_kv;
  for (size_t e = 0; e < edge_rows.size(); ++e) {
    const auto& r = edge_rows[e];
    if (r[0] >= nk) in.fail("edge uses knot vector " + std::to_string(r[0]) + " of " + std::to_string(nk));
    if (r[1] >= nv || r[2] >= nv || r[1] == r[2]) in.fail("edge " + std::to_string(e) + " has bad vertices");
    if (!edge_of.emplace(std::make_pair(std::min(r[1], r[2]), std::max(r[1], r[2])), int(e)).second)
      in.fail("edge " + std::to_string(r[1]) + "-" + std::to_string(r[2]) + " listed twice");
    edge_kv.push_back(r[1] <= r[2] ? r[0] : -1 - r[0]);
  }
  auto unsign = [](int k) { return k >= 0 ? k : -1 - k; };
  const int np = int(lex_ids.size());
  std::vector<std::array<int, 8>> pv(static_cast<size_t>(np));  // MFEM vertex order
  for (int p = 0; p < np; ++p)
    for (int m = 0; m < 8; ++m) pv[size_t(p)][size_t(m)] = lex_ids[size_t(p)][size_t(mfem_to_lex[m])];
  std::vector<std::array<int, 12>> pe(static_cast<size_t>(np)), po(static_cast<size_t>(np));
  for (int p = 0; p < np; ++p)
    for (int e = 0; e < 12; ++e) {
      const int a = pv[size_t(p)][size_t(cube_edges[e][0])], b = pv[size_t(p)][size_t(cube_edges[e][1])];
      const auto it = edge_of.find({std::min(a, b), std::max(a, b)});
      if (it == edge_of.end())
        in.fail("patch " + std::to_string(p) + " edge " + std::to_string(a) + "-" + std::to_string(b) + " is not in the edges list");
      pe[size_t(p)][size_t(e)] = it->second;
      po[size_t(p)][size_t(e)] = a < b ? 1 : -1;
    }
  std::map<std::array<int, 4>, int> face_index;
  std::vector<std::array<int, 4>> face_verts;
  std::vector<std::array<int, 6>> pf(static_cast<size_t>(np)), pfo(static_cast<size_t>(np));
  for (int p = 0; p < np; ++p)
    for (int f = 0; f < 6; ++f) {
      std::array<int, 4> v;
      for (int q = 0; q < 4; ++q) v[size_t(q)] = pv[size_t(p)][size_t(cube_faces[f][q])];
      std::array<int, 4> key = v;
      std::sort(key.begin(), key.end());
      const auto it = face_index.find(key);
      if (it == face_index.end()) {
        pf[size_t(p)][size_t(f)] = int(face_verts.size());
        pfo[size_t(p)][size_t(f)] = 0;
        face_index.emplace(key, int(face_verts.size()));
        face_verts.push_back(v);
      } else {
        pf[size_t(p)][size_t(f)] = it->second;
        pfo[size_t(p)][size_t(f)] = quad_orientation(face_verts[size_t(it->second)], v);
      }
    }
  auto kv_of_edge = [&](int e) -> const KnotVector& { return kvs[size_t(unsign(edge_kv[size_t(e)]))]; };
  auto interior = [&](int e) { return kv_of_edge(e).size() - 2; };
  // Offsets (GenerateOffsets order).
  long long n = nv;
  std::vector<long long> eoff, foff, poff;
  for (size_t e = 0; e < edge_rows.size(); ++e) eoff.push_back(n), n += interior(int(e));
  for (const auto& fv : face_verts) {
    foff.push_back(n);
    const int e0 = edge_of.at({std::min(fv[0], fv[1]), std::max(fv[0], fv[1])});
    const int e1 = edge_of.at({std::min(fv[1], fv[2]), std::max(fv[1], fv[2])});
    n += (long long)interior(e0) * interior(e1);
  }
  for (int p = 0; p < np; ++p) {
    poff.push_back(n);
    n += (long long)interior(pe[size_t(p)][0]) * interior(pe[size_t(p)][3]) * interior(pe[size_t(p)][8]);
    if (n > 50LL * iga::max_control_points) in.fail("too many control points");
  }
  const long long ndofs = n;
  // Weights, then the FiniteElementSpace with the Cartesian control points.
  in.expect("weights");
  if ((long long)in.remaining() < ndofs) in.fail("fewer weights than the " + std::to_string(ndofs) + " control points");
  std::vector<double> w(static_cast<size_t>(ndofs));
  for (double& x : w) {
    x = in.next_double("weight");
    if (!(x > 0)) in.fail("weight is not positive");
  }
  in.expect("FiniteElementSpace");
  in.expect("FiniteElementCollection:");
  const std::string fec = in.next("collection name");
  if (fec.rfind("NURBS", 0) != 0) in.fail("nodes are not in a NURBS space ('" + fec.substr(0, 40) + "')");
  in.expect("VDim:");
  if (in.next_int("VDim", 1, 3) != 3) in.fail("VDim must be 3");
  in.expect("Ordering:");
  const long long ordering = in.next_int("Ordering", 0, 1);
  // Newer MFEM writes "NURBSext: 0|1" here (whether a NURBS extension follows); it does not change the nodes.
  if (in.remaining() > 0 && in.peek() == "NURBSext:") {
    in.next("NURBSext");
    in.next_int("NURBSext", 0, 1);
  }
  if ((long long)in.remaining() < 3 * ndofs) in.fail("fewer node coordinates than 3 x " + std::to_string(ndofs));
  std::vector<double> x(static_cast<size_t>(3 * ndofs));
  for (double& c : x) c = in.next_double("node coordinate");
  auto coord = [&](long long dof, int c) { return ordering == 1 ? x[size_t(3 * dof + c)] : x[size_t(c * ndofs + dof)]; };

  std::vector<SplineVolume> out;
  for (int p = 0; p < np; ++p) {
    // Patch knot vectors from its u, v, w edges, flipped where the edge's
    // knot vector runs against the patch direction (CheckKVDirection).
    const int pairs[3][2] = {{pv[size_t(p)][0], pv[size_t(p)][1]}, {pv[size_t(p)][0], pv[size_t(p)][3]}, {pv[size_t(p)][0], pv[size_t(p)][4]}};
    int kvdir[3] = {0, 0, 0};
    for (int e = 0; e < 12; ++e) {
      const auto& r = edge_rows[size_t(pe[size_t(p)][size_t(e)])];
      const int ks = edge_kv[size_t(pe[size_t(p)][size_t(e)])] >= 0 ? 1 : -1;
      for (int d = 0; d < 3; ++d) {
        if (r[1] == pairs[d][0] && r[2] == pairs[d][1]) kvdir[d] = ks;
        if (r[1] == pairs[d][1] && r[2] == pairs[d][0]) kvdir[d] = -ks;
      }
    }
    SplineVolume v;
    const int dir_edge[3] = {0, 3, 8};
    for (int d = 0; d < 3; ++d) {
      const KnotVector& kv = kv_of_edge(pe[size_t(p)][size_t(dir_edge[d])]);
      v.basis[size_t(d)] = kvdir[d] == -1 ? flipped(kv) : kv;
    }
    const int I = v.count(0) - 2, J = v.count(1) - 2, K = v.count(2) - 2;
    const auto& E = pe[size_t(p)];
    const auto& O = po[size_t(p)];
    const auto& F = pf[size_t(p)];
    const auto& FO = pfo[size_t(p)];
    const auto& V = pv[size_t(p)];
    auto ec = [&](int e, int m, int N) { return eoff[size_t(E[size_t(e)])] + or1d(m, N, O[size_t(e)]); };
    auto fc = [&](int f, int m1, int m2, int N1, int N2) { return foff[size_t(F[size_t(f)])] + or2d(m1, m2, N1, N2, FO[size_t(f)]); };
    auto band = [](int m, int N) { return m < 0 ? 0 : (m >= N ? 2 : 1); };
    const long long total = (long long)v.count(0) * v.count(1) * v.count(2);
    v.control_points.resize(total, 3);
    v.weights.resize(total);
    for (int k = 0; k < v.count(2); ++k)
      for (int j = 0; j < v.count(1); ++j)
        for (int i = 0; i < v.count(0); ++i) {
          const int i1 = i - 1, j1 = j - 1, k1 = k - 1;
          long long g = 0;
          switch (9 * band(k1, K) + 3 * band(j1, J) + band(i1, I)) {
            case 0: g = V[0]; break;
            case 1: g = ec(0, i1, I); break;
            case 2: g = V[1]; break;
            case 3: g = ec(3, j1, J); break;
            case 4: g = fc(0, i1, J - 1 - j1, I, J); break;
            case 5: g = ec(1, j1, J); break;
            case 6: g = V[3]; break;
            case 7: g = ec(2, i1, I); break;
            case 8: g = V[2]; break;
            case 9: g = ec(8, k1, K); break;
            case 10: g = fc(1, i1, k1, I, K); break;
            case 11: g = ec(9, k1, K); break;
            case 12: g = fc(4, J - 1 - j1, k1, J, K); break;
            case 13: g = poff[size_t(p)] + (long long)I * ((long long)J * k1 + j1) + i1; break;
            case 14: g = fc(2, j1, k1, J, K); break;
            case 15: g = ec(11, k1, K); break;
            case 16: g = fc(3, I - 1 - i1, k1, I, K); break;
            case 17: g = ec(10, k1, K); break;
            case 18: g = V[4]; break;
            case 19: g = ec(4, i1, I); break;
            case 20: g = V[5]; break;
            case 21: g = ec(7, j1, J); break;
            case 22: g = fc(5, i1, j1, I, J); break;
            case 23: g = ec(5, j1, J); break;
            case 24: g = V[7]; break;
            case 25: g = ec(6, i1, I); break;
            default: g = V[6]; break;
          }
          if (g < 0 || g >= ndofs) in.fail("control point numbering out of range (inconsistent edges or knot vectors)");
          const int r = v.index(i, j, k);
          for (int c = 0; c < 3; ++c) v.control_points(r, c) = coord(g, c);
          v.weights[r] = w[size_t(g)];
        }
    if ((v.weights.array() == 1.0).all()) v.weights.resize(0);
    out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

Multipatch read_mfem_nurbs(const std::string& text, const std::string& name) {
  iga::TextScanner in(text, name, '#');
  {
    const std::string a = in.next("header"), b = in.next("header"), c = in.next("header"), d = in.next("header");
    if (a != "MFEM" || b != "NURBS" || c != "mesh") in.fail("not an MFEM NURBS mesh (header 'MFEM NURBS mesh v1.0')");
    if (d != "v1.0" && d != "v1.1") in.fail("unsupported MFEM NURBS mesh version '" + d.substr(0, 20) + "'");
  }
  in.expect("dimension");
  if (in.next_int("dimension", 1, 3) != 3) in.fail("only 3D NURBS meshes (volumes) are supported");
  in.expect("elements");
  const long long ne = in.next_int("element count", 1, (long long)in.remaining() / 10 + 1);
  std::vector<iga::CornerIds> ids(static_cast<size_t>(ne));
  for (long long e = 0; e < ne; ++e) {
    in.next_int("element attribute", -1000000000, 1000000000);
    if (in.next_int("element geometry", 0, 100) != 5) in.fail("element is not a CUBE (geometry 5)");
    for (int m = 0; m < 8; ++m) ids[size_t(e)][size_t(mfem_to_lex[m])] = int(in.next_int("vertex", 0, 1000000000));
  }
  in.expect("boundary");
  const long long nb = in.next_int("boundary count", 0, (long long)in.remaining() / 6 + 1);
  std::vector<std::array<int, 4>> bdr(static_cast<size_t>(nb));
  for (long long b = 0; b < nb; ++b) {
    in.next_int("boundary attribute", -1000000000, 1000000000);
    if (in.next_int("boundary geometry", 0, 100) != 3) in.fail("boundary element is not a SQUARE (geometry 3)");
    for (int q = 0; q < 4; ++q) bdr[size_t(b)][size_t(q)] = int(in.next_int("vertex", 0, 1000000000));
  }
  in.expect("edges");
  const long long nedges = in.next_int("edge count", 0, (long long)in.remaining() / 3 + 1);
  std::vector<std::array<int, 3>> edge_rows;
  for (long long e = 0; e < nedges; ++e) {
    const int kv = int(in.next_int("edge knot-vector index", 0, 1000000000));
    const int a = int(in.next_int("edge vertex", 0, 1000000000));
    const int b = int(in.next_int("edge vertex", 0, 1000000000));
    edge_rows.push_back({kv, a, b});
  }
  in.expect("vertices");
  const long long nv = in.next_int("vertex count", 1, 1000000000);
  for (const auto& c : ids)
    for (int v : c)
      if (v >= nv) in.fail("element vertex " + std::to_string(v) + " not below the vertex count " + std::to_string(nv));
  for (const auto& q : bdr)
    for (int v : q)
      if (v >= nv) in.fail("boundary vertex " + std::to_string(v) + " not below the vertex count " + std::to_string(nv));
  if (!edge_rows.empty()) check_edge_knot_mapping(in, ids, edge_rows);
  Multipatch mp;
  const std::string form = in.next("patches or knotvectors");
  if (form == "knotvectors") {
    mp.patches = read_global_form(in, ids, int(nv), edge_rows);
  } else if (form == "patches") {
    read_patches_form(in, ne, mp);
  } else {
    in.fail("expected 'patches' or 'knotvectors', found '" + form.substr(0, 40) + "'");
  }
  if (!in.done()) in.fail("unexpected data after the last patch: '" + in.peek().substr(0, 40) + "'");
  std::vector<PatchBoundary> unshared;
  if (!iga::topology_from_corner_ids(ids, mp.interfaces, unshared))
    throw InputError(name, "patch topology is not conforming (repeated corner vertices or a face shared by more than two patches)");
  if (nb == 0) {
    mp.boundary = unshared;
  } else {
    std::map<std::array<int, 4>, PatchBoundary> face_of;
    for (const PatchBoundary& b : unshared) {
      std::array<int, 4> key;
      for (int q = 0; q < 4; ++q) key[size_t(q)] = ids[size_t(b.patch)][size_t(iga::face_corner(b.side, q & 1, q >> 1))];
      std::sort(key.begin(), key.end());
      face_of[key] = b;
    }
    for (size_t b = 0; b < bdr.size(); ++b) {
      std::array<int, 4> key = bdr[b];
      std::sort(key.begin(), key.end());
      const auto it = face_of.find(key);
      if (it == face_of.end())
        throw InputError(name, "boundary element " + std::to_string(b) + " is not an unshared patch face");
      mp.boundary.push_back(it->second);
    }
  }
  iga::check_multipatch(name, mp);
  return mp;
}

Multipatch read_mfem_nurbs_file(const std::string& path) { return read_mfem_nurbs(iga::read_text_file(path), path); }

}  // namespace hexsweep
