#include "spline/fit_multipatch.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <Eigen/SparseCholesky>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <string>

#include "mesh/error.h"
#include "spline/block_topology.h"
#include "spline/certify_multipatch.h"
#include "spline/fit_system.h"
#include "spline/knot_vector.h"

namespace hexsweep {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

struct ClassSetting {
  int degree = 3, spans = 1;
  bool interpolate = false;  // degree 1, knots at the grid parameters
};
struct PatchSetting {
  int level = 0;  // remedy level reached
  double fairness_factor = 1.0;
  bool trilinear = false;
};

const char* remedy_name(int level) {
  static const char* names[] = {"none",        "fairness x10", "fairness x100",
                                "fewer spans", "lower degree", "trilinear"};
  return names[std::clamp(level, 0, 5)];
}

KnotVector class_knots(const ClassSetting& cs, const std::vector<double>& params) {
  if (cs.interpolate) {
    KnotVector kv;
    kv.degree = 1;
    kv.knots.push_back(0.0);
    for (double t : params) kv.knots.push_back(t);
    kv.knots.push_back(1.0);
    return kv;
  }
  return fitting_knots(cs.degree, cs.spans + cs.degree, params);
}

// Union-find over control-point slots.
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[size_t(x)] != x) x = parent[size_t(x)] = parent[size_t(parent[size_t(x)])];
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[size_t(std::max(a, b))] = std::min(a, b);
  }
};

// Applies M (rows x n_d) along direction d of a tensor (dims, u fastest) with 3 columns.
Eigen::MatrixX3d tensor_apply(const Eigen::MatrixX3d& X, std::array<int, 3>& dims, int d,
                              const Eigen::MatrixXd& M) {
  std::array<int, 3> nd = dims;
  nd[size_t(d)] = int(M.rows());
  Eigen::MatrixX3d Y = Eigen::MatrixX3d::Zero(Eigen::Index(nd[0]) * nd[1] * nd[2], 3);
  const int so[3] = {1, dims[0], dims[0] * dims[1]}, sn[3] = {1, nd[0], nd[0] * nd[1]};
  const int a = (d + 1) % 3, b = (d + 2) % 3;
  for (int ib = 0; ib < dims[size_t(b)]; ++ib)
    for (int ia = 0; ia < dims[size_t(a)]; ++ia) {
      const int bo = ia * so[a] + ib * so[b], bn = ia * sn[a] + ib * sn[b];
      for (int c = 0; c < dims[size_t(d)]; ++c) {
        const Eigen::RowVector3d x = X.row(bo + c * so[d]);
        for (int r = 0; r < nd[size_t(d)]; ++r) {
          const double m = M(r, c);
          if (m != 0.0) Y.row(bn + r * sn[d]) += m * x;
        }
      }
    }
  dims = nd;
  return Y;
}

struct Problem {
  const HexMesh* mesh;
  const BaseComplex* cx;
  const BlockTopology* topo;
  const FitConfig* cfg;
};

// Builds the knot vectors of every patch from the class settings.
std::vector<SplineVolume> make_volumes(const Problem& pb, const std::vector<ClassSetting>& cls) {
  const int nb = int(pb.cx->blocks.size());
  std::vector<KnotVector> ckv(cls.size());
  for (size_t c = 0; c < cls.size(); ++c) {
    ckv[c] = class_knots(cls[c], pb.topo->class_params[c]);
    // A class used both ways round (block_topology.h) needs knots that read
    // the same reversed; the averaging rule is not exactly symmetric.
    if (c < pb.topo->class_symmetric.size() && pb.topo->class_symmetric[c]) {
      std::vector<double>& k = ckv[c].knots;
      const size_t n = k.size();
      const std::vector<double> o = k;
      for (size_t i = 0; i < n; ++i) k[i] = 0.5 * (o[i] + 1.0 - o[n - 1 - i]);
      for (size_t i = 0; i < n / 2; ++i) k[n - 1 - i] = 1.0 - k[i];
    }
  }
  std::vector<SplineVolume> vols(static_cast<size_t>(nb));
  for (int b = 0; b < nb; ++b)
    for (int d = 0; d < 3; ++d) {
      const int c = pb.topo->edge_class[size_t(b)][size_t(d)];
      vols[size_t(b)].basis[size_t(d)] =
          pb.topo->class_forward[size_t(b)][size_t(d)] ? ckv[size_t(c)] : reversed(ckv[size_t(c)]);
    }
  return vols;
}

// Solves the global least-squares problem; fills control points of `vols`.
// SimplicialLDLT whose cost is known between its symbolic and numeric
// factorisation: a column with c entries below the diagonal costs about c^2
// multiply-adds (the up-looking LDLT updates it from each earlier column that
// has an entry in its row).
class CostedLDLT : public Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> {
 public:
  double multiply_adds() const {
    double sum = 0;
    for (Eigen::Index j = 0; j < m_nonZerosPerCol.size(); ++j)
      sum += double(m_nonZerosPerCol[j]) * m_nonZerosPerCol[j];
    return sum;
  }
};

// Solves the global least-squares system into `vols`' control points. Returns
// false, leaving `vols` unsolved, when `deadline` stops it: CG had not
// converged when it came, or the factorisation it needs is predicted
// (CostedLDLT, cfg.factorization_rate) to end after it.
bool solve_global(const Problem& pb, const std::vector<PatchSetting>& ps, std::vector<SplineVolume>& vols,
                  const Deadline& deadline, FitReport* report) {
  const int nb = int(vols.size());
  const BlockTopology& topo = *pb.topo;
  std::vector<int> offset(size_t(nb + 1), 0);
  for (int b = 0; b < nb; ++b)
    offset[size_t(b + 1)] =
        offset[size_t(b)] + vols[size_t(b)].count(0) * vols[size_t(b)].count(1) * vols[size_t(b)].count(2);
  UnionFind uf(static_cast<size_t>(offset[size_t(nb)]));
  auto slot = [&](int b, const std::array<int, 3>& ijk) {
    return offset[size_t(b)] + vols[size_t(b)].index(ijk[0], ijk[1], ijk[2]);
  };
  // Shared faces.
  for (const PatchInterface& pi : topo.interfaces) {
    const SplineVolume &A = vols[size_t(pi.patch_a)], &B = vols[size_t(pi.patch_b)];
    const int da = pi.side_a / 2, db = pi.side_b / 2;
    std::array<int, 3> lo{0, 0, 0}, hi{A.count(0) - 1, A.count(1) - 1, A.count(2) - 1};
    lo[size_t(da)] = hi[size_t(da)] = side_is_max(pi.side_a) ? A.count(da) - 1 : 0;
    for (int d = 0; d < 3; ++d)
      if (d != da && A.count(d) != B.count(pi.direction_map[size_t(d)]))
        throw InternalError("interface control counts differ despite conforming classes");
    std::array<int, 3> ia;
    for (ia[2] = lo[2]; ia[2] <= hi[2]; ++ia[2])
      for (ia[1] = lo[1]; ia[1] <= hi[1]; ++ia[1])
        for (ia[0] = lo[0]; ia[0] <= hi[0]; ++ia[0]) {
          std::array<int, 3> ib{0, 0, 0};
          ib[size_t(db)] = side_is_max(pi.side_b) ? B.count(db) - 1 : 0;
          for (int d = 0; d < 3; ++d) {
            if (d == da) continue;
            const int e = pi.direction_map[size_t(d)];
            ib[size_t(e)] = pi.direction_same[size_t(d)] ? ia[size_t(d)] : B.count(e) - 1 - ia[size_t(d)];
          }
          uf.unite(slot(pi.patch_a, ia), slot(pi.patch_b, ib));
        }
  }
  // Shared edges (blocks meeting along an edge without a shared face included).
  auto edge_slot = [&](int b, int e, int t, bool fwd) {
    const int d = e / 4;
    const SplineVolume& V = vols[size_t(b)];
    const int o0 = d == 0 ? 1 : 0, o1 = d == 2 ? 1 : 2;
    std::array<int, 3> ijk{0, 0, 0};
    ijk[size_t(o0)] = (e & 1) ? V.count(o0) - 1 : 0;
    ijk[size_t(o1)] = (e & 2) ? V.count(o1) - 1 : 0;
    ijk[size_t(d)] = fwd ? t : V.count(d) - 1 - t;
    return slot(b, ijk);
  };
  for (const auto& list : topo.shared_edges) {
    const auto& f = list.front();
    const int n = vols[size_t(f[0])].count(f[1] / 4);
    for (size_t i = 1; i < list.size(); ++i) {
      const auto& g = list[i];
      if (vols[size_t(g[0])].count(g[1] / 4) != n) throw InternalError("edge control counts differ");
      for (int t = 0; t < n; ++t)
        uf.unite(edge_slot(f[0], f[1], t, true), edge_slot(g[0], g[1], t, g[2] == 1));
    }
  }
  for (const auto& list : topo.shared_corners)
    for (size_t i = 1; i < list.size(); ++i) {
      auto cs = [&](int b, int c) {
        const SplineVolume& V = vols[size_t(b)];
        return slot(
            b, {(c & 1) ? V.count(0) - 1 : 0, (c & 2) ? V.count(1) - 1 : 0, (c & 4) ? V.count(2) - 1 : 0});
      };
      uf.unite(cs(list[0][0], list[0][1]), cs(list[i][0], list[i][1]));
    }

  // Fixed slots: control points of trilinear patches are the block's hex vertices.
  const int nslots = offset[size_t(nb)];
  std::vector<int> root(static_cast<size_t>(nslots));
  for (int s = 0; s < nslots; ++s) root[size_t(s)] = uf.find(s);
  std::vector<char> fixed_root(size_t(nslots), 0);
  Eigen::MatrixX3d fixed_value = Eigen::MatrixX3d::Zero(nslots, 3);
  for (int b = 0; b < nb; ++b) {
    if (!ps[size_t(b)].trilinear) continue;
    const auto& bl = pb.cx->blocks[size_t(b)];
    for (int k = 0; k <= bl.c; ++k)
      for (int j = 0; j <= bl.b; ++j)
        for (int i = 0; i <= bl.a; ++i) {
          const int r = root[size_t(slot(b, {i, j, k}))];
          fixed_root[size_t(r)] = 1;
          fixed_value.row(r) = pb.mesh->V.row(bl.vertex(i, j, k));
        }
  }
  // Unknown numbering: free roots >= 0, fixed roots as -(id+1) into fixed_value rows.
  std::vector<int> unknown(size_t(nslots), -1);
  int nfree = 0, nfixed = 0;
  for (int s = 0; s < nslots; ++s)
    if (root[size_t(s)] == s) {
      if (fixed_root[size_t(s)]) {
        unknown[size_t(s)] = -(s + 1);
        ++nfixed;
      } else {
        unknown[size_t(s)] = nfree++;
      }
    }
  for (int s = 0; s < nslots; ++s) unknown[size_t(s)] = unknown[size_t(root[size_t(s)])];

  // Outer faces per block.
  std::vector<std::array<bool, 6>> outer(size_t(nb), {false, false, false, false, false, false});
  for (const PatchBoundary& pbd : topo.boundary) outer[size_t(pbd.patch)][size_t(pbd.side)] = true;

  // Per-patch Kronecker factors and right-hand sides (parallel); the matrix
  // is then gathered row by row from the patches' stencils (fit_system.h).
  std::vector<PatchStencil> stencil(static_cast<size_t>(nb));
  std::vector<std::vector<std::pair<int, Eigen::RowVector3d>>> rhs(static_cast<size_t>(nb));
  std::vector<int> samples(size_t(nb), 0);
  for (int b = 0; b < nb; ++b) {
    const auto& bl = pb.cx->blocks[size_t(b)];
    samples[size_t(b)] = (bl.a + 1) * (bl.b + 1) * (bl.c + 1);
  }
  const FitConfig& cfg = *pb.cfg;
  // With every control point fixed (all patches trilinear) there is nothing to assemble.
  if (nfree > 0)
    tbb::parallel_for(0, nb, [&](int b) {
      const SplineVolume& V = vols[size_t(b)];
      const auto& bl = pb.cx->blocks[size_t(b)];
      const int n[3] = {V.count(0), V.count(1), V.count(2)};
      const int m[3] = {bl.a + 1, bl.b + 1, bl.c + 1};
      // Factors per direction d: G (Gram), Rlo/Rhi (first/last sample row), S (fairness), I.
      enum { kG = 0, kRlo = 3, kRhi = 6, kS = 9, kI = 12 };
      PatchStencil& P = stencil[size_t(b)];
      P.matrices.resize(15);
      Eigen::MatrixXd Bm[3];
      for (int d = 0; d < 3; ++d) {
        Bm[d] = collocation_matrix(V.basis[size_t(d)], block_params(topo, b, d));
        P.matrices[size_t(kG + d)] = Bm[d].transpose() * Bm[d];
        P.matrices[size_t(kRlo + d)] = Bm[d].row(0).transpose() * Bm[d].row(0);
        P.matrices[size_t(kRhi + d)] = Bm[d].row(m[d] - 1).transpose() * Bm[d].row(m[d] - 1);
        P.matrices[size_t(kI + d)] = Eigen::MatrixXd::Identity(n[d], n[d]);
        // Second divided differences over the Greville abscissae, scaled by the
        // squared mean spacing (dimension of a length).
        const std::vector<double> g = greville(V.basis[size_t(d)]);
        Eigen::MatrixXd D = Eigen::MatrixXd::Zero(std::max(0, n[d] - 2), n[d]);
        for (int i = 1; i + 1 < n[d]; ++i) {
          const double h0 = g[size_t(i)] - g[size_t(i - 1)], h1 = g[size_t(i + 1)] - g[size_t(i)];
          const double h = 0.5 * (h0 + h1);
          D(i - 1, i - 1) = h / h0;
          D(i - 1, i) = -h / h0 - h / h1;
          D(i - 1, i + 1) = h / h1;
        }
        P.matrices[size_t(kS + d)] = D.transpose() * D;
        P.n[size_t(d)] = n[d];
        P.half[size_t(d)] = std::max(V.basis[size_t(d)].degree, 2);
      }
      const double nctrl = double(n[0]) * n[1] * n[2], nsamp = double(m[0]) * m[1] * m[2];
      const double lambda =
          ps[size_t(b)].trilinear ? 0.0 : cfg.fairness * ps[size_t(b)].fairness_factor * nsamp / nctrl;
      P.terms.push_back({1.0, {kG, kG + 1, kG + 2}});
      for (int s = 0; s < 6; ++s) {
        if (!outer[size_t(b)][size_t(s)] || cfg.boundary_weight == 1.0) continue;
        const int d = s / 2;
        PatchStencil::Term t{cfg.boundary_weight - 1.0, {kG, kG + 1, kG + 2}};
        t.factor[size_t(d)] = (side_is_max(s) ? kRhi : kRlo) + d;
        P.terms.push_back(t);
      }
      if (lambda > 0) {
        P.terms.push_back({lambda, {kS, kI + 1, kI + 2}});
        P.terms.push_back({lambda, {kI, kS + 1, kI + 2}});
        P.terms.push_back({lambda, {kI, kI + 1, kS + 2}});
      }
      // Weighted data tensor and its projection (B_u^T x B_v^T x B_w^T) W X.
      Eigen::MatrixX3d X(Eigen::Index(nsamp), 3);
      for (int k = 0; k < m[2]; ++k)
        for (int j = 0; j < m[1]; ++j)
          for (int i = 0; i < m[0]; ++i) {
            int faces = 0;
            const int ijk[3] = {i, j, k};
            for (int s = 0; s < 6; ++s)
              if (outer[size_t(b)][size_t(s)] && ijk[s / 2] == (side_is_max(s) ? m[s / 2] - 1 : 0)) ++faces;
            const double w = 1.0 + (cfg.boundary_weight - 1.0) * faces;
            X.row(i + m[0] * (j + m[1] * k)) = w * pb.mesh->V.row(bl.vertex(i, j, k));
          }
      std::array<int, 3> dims{m[0], m[1], m[2]};
      for (int d = 0; d < 3; ++d) X = tensor_apply(X, dims, d, Bm[d].transpose());
      // Right-hand side: the projection, minus the fixed neighbours' terms.
      auto& R = rhs[size_t(b)];
      for (int k = 0; k < n[2]; ++k)
        for (int j = 0; j < n[1]; ++j)
          for (int i = 0; i < n[0]; ++i) {
            const int lr = V.index(i, j, k);
            const int gr = unknown[size_t(offset[size_t(b)] + lr)];
            if (gr < 0) continue;  // fixed row: no equation
            R.emplace_back(gr, X.row(lr));
            if (nfixed == 0) continue;
            for (int kk = std::max(0, k - P.half[2]); kk <= std::min(n[2] - 1, k + P.half[2]); ++kk)
              for (int jj = std::max(0, j - P.half[1]); jj <= std::min(n[1] - 1, j + P.half[1]); ++jj)
                for (int ii = std::max(0, i - P.half[0]); ii <= std::min(n[0] - 1, i + P.half[0]); ++ii) {
                  const int gc = unknown[size_t(offset[size_t(b)] + V.index(ii, jj, kk))];
                  if (gc >= 0) continue;
                  const double v = P.entry(i, j, k, ii, jj, kk);
                  if (v != 0.0) R.emplace_back(gr, -v * fixed_value.row(-gc - 1));
                }
          }
    });
  Eigen::MatrixX3d solution;
  if (nfree > 0) {
    SymmetricRows K = assemble_normal_matrix(stencil, offset, unknown, nfree);
    Eigen::MatrixX3d F = Eigen::MatrixX3d::Zero(nfree, 3);
    for (const auto& r : rhs)
      for (const auto& e : r) F.row(e.first) += e.second;
    const auto ts = Clock::now();
    // False when the factorisation is predicted not to end before the deadline.
    auto solve_direct = [&] {
      const Eigen::SparseMatrix<double> lower = K.lower();
      CostedLDLT ldlt;
      ldlt.analyzePattern(lower);
      if (deadline.set() && ldlt.multiply_adds() / pb.cfg->factorization_rate > deadline.remaining())
        return false;
      ldlt.factorize(lower);
      if (ldlt.info() != Eigen::Success)
        throw InternalError("fit: least-squares matrix is not positive definite");
      solution = ldlt.solve(F);
      return true;
    };
    bool solved = true;
    if (nfree <= pb.cfg->direct_solver_limit) {
      solved = solve_direct();
    } else {
      // Larger systems: the matrix is a B-spline Gram matrix plus a small
      // fairness term, well conditioned on well-shaped blocks, so
      // Jacobi-preconditioned CG beats the fill-in of a direct factorisation.
      // All three coordinates at once, matrix-vector products parallel over
      // rows. Up to direct_fallback_limit unknowns a CG that stalls (blocks of
      // degenerate shape) hands the system to the factorisation after all.
      const bool fallback = nfree <= pb.cfg->direct_fallback_limit;
      const int cap = fallback ? pb.cfg->cg_iterations_before_direct : 4000;
      // Above the fallback limit an unconverged CG at the cap keeps its last
      // iterate (certification judges the patches); one the deadline stopped
      // does not.
      const ConjugateGradientResult cg = conjugate_gradient_3(K, F, solution, 1e-10, cap, deadline);
      if (report) report->solver_iterations = cg.iterations;
      if (!cg.converged && deadline.expired()) {
        solved = false;
      } else if (fallback && !cg.converged) {
        solved = solve_direct();
        if (report) report->solver_fallback = solved;
      }
    }
    if (report) report->seconds_solve += seconds_since(ts);
    if (!solved) return false;
    if (!solution.allFinite()) throw InternalError("fit: least-squares solve produced non-finite values");
  }
  for (int b = 0; b < nb; ++b) {
    SplineVolume& V = vols[size_t(b)];
    const int cnt = V.count(0) * V.count(1) * V.count(2);
    V.control_points.resize(cnt, 3);
    for (int l = 0; l < cnt; ++l) {
      const int g = unknown[size_t(offset[size_t(b)] + l)];
      V.control_points.row(l) = g >= 0 ? solution.row(g) : fixed_value.row(-g - 1);
    }
  }
  if (report) {
    report->unknowns = nfree;
    report->fixed = nfixed;
    report->samples = std::accumulate(samples.begin(), samples.end(), 0);
  }
  return true;
}

}  // namespace

Multipatch fit_multipatch(const HexMesh& mesh, const BaseComplex& cx, const FitConfig& cfg,
                          const SurfaceMesh* surface, FitReport* report) {
  if (cfg.degree < 1) throw ConfigError("fit: degree must be at least 1");
  if (cfg.spans < 0) throw ConfigError("fit: spans must be non-negative");
  if (!(cfg.cells_per_span > 0)) throw ConfigError("fit: cells per span must be positive");
  if (!(cfg.fairness >= 0)) throw ConfigError("fit: fairness must be non-negative");
  if (!(cfg.boundary_weight >= 1)) throw ConfigError("fit: boundary weight must be at least 1");
  if (cx.blocks.empty()) throw TopologyError("fit: the base complex has no blocks");
  const auto t0 = Clock::now();
  const BlockTopology topo = block_topology(mesh, cx);
  const Problem pb{&mesh, &cx, &topo, &cfg};
  const int nb = int(cx.blocks.size()), nc = int(topo.class_cells.size());

  std::vector<ClassSetting> cls(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    const int cells = topo.class_cells[size_t(c)];
    ClassSetting& s = cls[size_t(c)];
    s.degree = std::min(cfg.degree, cells);
    const int want = cfg.spans > 0 ? cfg.spans : int(std::lround(cells / cfg.cells_per_span));
    s.spans = std::clamp(want, 1, cells + 1 - s.degree);
  }
  std::vector<PatchSetting> ps(static_cast<size_t>(nb));

  FitReport rep;
  Multipatch mp;
  double seconds_certify = 0, seconds_fit = 0;
  CertifySummary sum;
  std::vector<JacobianCertificate> cert(static_cast<size_t>(nb));
  auto certify_patch = [&](int b, const SplineVolume& patch, bool stop_at_failure) {
    CertifyConfig cc = cfg.certify;
    cc.stop_at_failure = stop_at_failure;
    cert[size_t(b)] = certify_jacobian(patch, cc);
  };
  // The last remedy: the patch interpolates its block's hex vertices (degree 1).
  auto make_trilinear = [&](int b) {
    PatchSetting& p = ps[size_t(b)];
    p.level = 5;
    p.trilinear = true;
    for (int d = 0; d < 3; ++d) {
      const int c = topo.edge_class[size_t(b)][size_t(d)];
      ClassSetting& s = cls[size_t(c)];
      s.interpolate = true;
      s.degree = 1;
      s.spans = topo.class_cells[size_t(c)];
    }
  };
  auto complete_certificates = [&](const std::vector<int>& patches) {
    const auto tc = Clock::now();
    tbb::parallel_for(0, int(patches.size()), [&](int i) {
      const int b = patches[size_t(i)];
      certify_patch(b, mp.patches[size_t(b)], false);
    });
    seconds_certify += seconds_since(tc);
  };
  // The previous round's settings and uncertified patches, for a remedy
  // round whose solve the deadline stops.
  std::vector<ClassSetting> cls_before;
  std::vector<PatchSetting> ps_before;
  std::vector<int> bad_before;
  for (int round = 0;; ++round) {
    // Decided before the round, so its certificates are complete when it is the last.
    bool last_round = round >= cfg.max_remedy_rounds || cfg.deadline.expired();
    const auto tf = Clock::now();
    std::vector<SplineVolume> vols = make_volumes(pb, cls);
    const bool solved = solve_global(pb, ps, vols, cfg.deadline, &rep);
    if (!solved && round > 0) {
      // A remedy round's solve did not end by the deadline: the previous
      // round's patches stay, their certificates completed.
      seconds_fit += seconds_since(tf);
      cls = cls_before;
      ps = ps_before;
      complete_certificates(bad_before);
      rep.stopped_at_deadline = true;
      break;
    }
    if (!solved) {
      // No least-squares fit ends by the deadline: every patch interpolates
      // its hexes (no solve: every control point is a hex vertex).
      for (int b = 0; b < nb; ++b) make_trilinear(b);
      vols = make_volumes(pb, cls);
      solve_global(pb, ps, vols, Deadline(), &rep);
      rep.solve_stopped_at_deadline = true;
      last_round = true;
    }
    seconds_fit += seconds_since(tf);
    const auto tc = Clock::now();
    // A patch that will be refitted when it is not certified needs only the
    // verdict: its certification stops at the first uncertified element.
    tbb::parallel_for(0, nb, [&](int b) {
      certify_patch(b, vols[size_t(b)], cfg.remedies && !last_round && ps[size_t(b)].level < 5);
    });
    seconds_certify += seconds_since(tc);
    mp.patches = std::move(vols);
    rep.remedy_rounds = round;
    std::vector<int> bad;
    for (int b = 0; b < nb; ++b)
      if (cert[size_t(b)].status != "certified" && ps[size_t(b)].level < 5) bad.push_back(b);
    rep.stopped_at_deadline = !bad.empty() && cfg.remedies && round < cfg.max_remedy_rounds && last_round;
    if (bad.empty() || !cfg.remedies || last_round) break;
    // A remedy round takes about as long as this one: none starts that the
    // time left cannot hold (CGAL's camel: 127k hexes, 96 patches, 30 s per
    // round, the second started 8 s before the limit). This round is then the
    // last: the certificates it stopped at the first failure are completed.
    if (cfg.deadline.remaining() < seconds_since(tf)) {
      complete_certificates(bad);
      rep.stopped_at_deadline = true;
      break;
    }
    cls_before = cls;
    ps_before = ps;
    bad_before = bad;
    // Next remedy for every uncertified patch; skip levels that change nothing.
    for (int b : bad) {
      PatchSetting& p = ps[size_t(b)];
      for (bool changed = false; !changed && p.level < 5;) {
        ++p.level;
        if (p.level == 1) {
          p.fairness_factor = 10;
          changed = cfg.fairness > 0;
        } else if (p.level == 2) {
          p.fairness_factor = 100;
          changed = cfg.fairness > 0;
        } else if (p.level == 3) {
          for (int d = 0; d < 3; ++d) {
            ClassSetting& s = cls[size_t(topo.edge_class[size_t(b)][size_t(d)])];
            if (!s.interpolate && s.spans > 1) {
              s.spans = std::max(1, s.spans / 2);
              changed = true;
            }
          }
        } else if (p.level == 4) {
          for (int d = 0; d < 3; ++d) {
            ClassSetting& s = cls[size_t(topo.edge_class[size_t(b)][size_t(d)])];
            if (!s.interpolate && s.degree > 2) {
              s.degree = 2;
              const int cells = topo.class_cells[size_t(topo.edge_class[size_t(b)][size_t(d)])];
              s.spans = std::clamp(s.spans, 1, cells + 1 - s.degree);
              changed = true;
            }
          }
        } else {
          make_trilinear(b);
          changed = true;
        }
      }
    }
  }
  mp.interfaces = topo.interfaces;
  mp.boundary = topo.boundary;
  mp.quality.assign(size_t(nb), PatchQuality{});
  for (int b = 0; b < nb; ++b) mp.quality[size_t(b)].remedy = remedy_name(ps[size_t(b)].level);
  measure_multipatch(mp, cert, surface, &sum, cfg.deviation_samples);

  if (report) {
    rep.blocks = nb;
    rep.edge_classes = nc;
    rep.interfaces = int(topo.interfaces.size());
    rep.boundary_faces = int(topo.boundary.size());
    rep.diagonal = bounding_box_diagonal(mesh.V);
    rep.interface_gap = sum.interface_gap;
    rep.deviation_max_rel = sum.deviation_max_rel;
    rep.deviation_rms_rel = sum.deviation_rms_rel;
    rep.min_det_bound = sum.min_det_bound;
    rep.scaled_jacobian_min = sum.scaled_jacobian_min;
    rep.scaled_jacobian_mean = sum.scaled_jacobian_mean;
    rep.certified = sum.certified;
    rep.negative = sum.negative;
    rep.undecided = sum.undecided;
    rep.seconds_fit = seconds_fit;
    rep.seconds_certify = seconds_certify + sum.seconds_certify;
    rep.seconds_measure = sum.seconds_measure;
    rep.patches.resize(size_t(nb));
    for (int b = 0; b < nb; ++b) {
      FitPatchReport& r = rep.patches[size_t(b)];
      for (int d = 0; d < 3; ++d) {
        const KnotVector& kv = mp.patches[size_t(b)].basis[size_t(d)];
        r.degree[size_t(d)] = kv.degree;
        r.controls[size_t(d)] = kv.size();
        r.spans[size_t(d)] = int(breaks(kv).size()) - 1;
        r.edge_class[size_t(d)] = topo.edge_class[size_t(b)][size_t(d)];
      }
      r.status = mp.quality[size_t(b)].status;
      r.remedy = mp.quality[size_t(b)].remedy;
    }
    (void)t0;
    *report = rep;
  }
  return mp;
}

}  // namespace hexsweep
