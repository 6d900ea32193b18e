#include "optimize/untangle_hex_mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "optimize/hex_objective.h"
#include "optimize/lbfgs.h"

namespace hexsweep {
namespace {

// Frame k of a hex as coefficients over its 8 nodes: edge vector j of frame k
// is sum_n coef[k][j][n] p_n. Frames 0-7: corner frames (hex_topology);
// frame 8: the principal-axes frame (each axis a sum of 4 edges).
struct FrameTable {
  double coef[9][3][8] = {};
  double scale[9] = {};  // reference length of the frame's edges, in hex edges
  FrameTable() {
    for (int c = 0; c < 8; ++c) {
      for (int j = 0; j < 3; ++j) {
        coef[c][j][hex_topology::corner_frames[c][j]] += 1;
        coef[c][j][c] -= 1;
      }
      scale[c] = 1;
    }
    const int x1[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, x2[8] = {-1, -1, 1, 1, -1, -1, 1, 1},
              x3[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
    for (int n = 0; n < 8; ++n) coef[8][0][n] = x1[n], coef[8][1][n] = x2[n], coef[8][2][n] = x3[n];
    scale[8] = 4;
  }
};
const FrameTable& frames() {
  static const FrameTable t;
  return t;
}

double chi(double d, double eps) { return 0.5 * (d + std::sqrt(eps * eps + d * d)); }

struct Problem {
  HexMesh& mesh;
  const std::vector<std::vector<int>>& vertex_hexes;
  const VertexMotion& motion;
  const UntangleConfig& cfg;
  std::vector<int> hexes;        // hexes in the energy (touching a movable vertex)
  std::vector<double> ref_edge;  // per entry of `hexes`
  std::vector<int> vars;         // movable vertices
  std::vector<int> offset;       // per entry of vars: first unknown
  std::vector<int> dofs;         // per entry of vars
  std::vector<std::array<Vec3, 3>> basis;
  std::vector<int> var_of;       // per mesh vertex: index into vars, -1
  Eigen::MatrixX3d base;         // positions at the start of the step
  std::vector<double> grad_hex;  // 24 per entry of hexes
  double eps = 1;

  void positions(const Eigen::VectorXd& y) {
    for (size_t i = 0; i < vars.size(); ++i) {
      Vec3 p = base.row(vars[i]).transpose();
      for (int k = 0; k < dofs[i]; ++k) p += y[offset[i] + k] * basis[i][size_t(k)];
      mesh.V.row(vars[i]) = p.transpose();
    }
  }

  // Energy of one hex at the current mesh positions; gradient per node into g.
  double hex_energy(size_t e, double* g) const {
    const FrameTable& T = frames();
    Vec3 p[8];
    for (int n = 0; n < 8; ++n) p[n] = mesh.V.row(mesh.H(hexes[e], n)).transpose();
    std::fill(g, g + 24, 0.0);
    double f = 0;
    const double th = cfg.theta;
    for (int k = 0; k < 9; ++k) {
      const double s = T.scale[k] * ref_edge[e];
      Eigen::Matrix3d J;
      for (int j = 0; j < 3; ++j) {
        Vec3 col = Vec3::Zero();
        for (int n = 0; n < 8; ++n)
          if (T.coef[k][j][n] != 0) col += T.coef[k][j][n] * p[n];
        J.col(j) = col / s;
      }
      Eigen::Matrix3d cof;
      cof.col(0) = J.col(1).cross(J.col(2));
      cof.col(1) = J.col(2).cross(J.col(0));
      cof.col(2) = J.col(0).cross(J.col(1));
      const double D = J.col(0).dot(cof.col(0));
      const double root = std::sqrt(eps * eps + D * D);
      const double c = 0.5 * (D + root), dc = 0.5 * (1 + D / root);
      const double gsq = J.squaredNorm();
      const double c23 = std::cbrt(c * c);
      f += (1 - th) * gsq / c23 + th * (D * D + 1) / c;
      const Eigen::Matrix3d dJ = (1 - th) * (2 * J / c23 - gsq * (2.0 / 3.0) * dc / (c23 * c) * cof) +
                                 th * (2 * D / c - (D * D + 1) * dc / (c * c)) * cof;
      // d f / d p_n = sum_j coef[k][j][n] dJ.col(j) / s
      for (int j = 0; j < 3; ++j) {
        const Vec3 gj = dJ.col(j) / s;
        for (int n = 0; n < 8; ++n)
          if (T.coef[k][j][n] != 0)
            for (int a = 0; a < 3; ++a) g[3 * n + a] += T.coef[k][j][n] * gj[a];
      }
    }
    return f;
  }

  double energy(const Eigen::VectorXd& y, Eigen::VectorXd& grad) {
    positions(y);
    // Deterministic split (fixed grain, simple partitioner): a floating-point
    // sum whose order followed the thread schedule made L-BFGS take another
    // path on every run (CGAL u.off: 6 -> 6 inverted in 28 steps on one run,
    // 6 -> 2 in 134 on the next), so no run could be reproduced.
    const double f = tbb::parallel_deterministic_reduce(
        tbb::blocked_range<size_t>(0, hexes.size(), 256), 0.0,
        [&](const tbb::blocked_range<size_t>& r, double acc) {
          for (size_t e = r.begin(); e < r.end(); ++e) acc += hex_energy(e, &grad_hex[24 * e]);
          return acc;
        },
        [](double a, double b) { return a + b; });
    // Gather per vertex in a fixed order (deterministic sums).
    tbb::parallel_for(size_t(0), vars.size(), [&](size_t i) {
      const int v = vars[i];
      Vec3 gv = Vec3::Zero();
      for (int h : vertex_hexes[size_t(v)]) {
        const auto it = std::lower_bound(hexes.begin(), hexes.end(), h);
        if (it == hexes.end() || *it != h) continue;
        const size_t e = size_t(it - hexes.begin());
        for (int n = 0; n < 8; ++n)
          if (mesh.H(h, n) == v)
            gv += Vec3(grad_hex[24 * e + 3 * n], grad_hex[24 * e + 3 * n + 1], grad_hex[24 * e + 3 * n + 2]);
      }
      for (int k = 0; k < dofs[i]; ++k) grad[offset[i] + k] = gv.dot(basis[i][size_t(k)]);
    });
    return f;
  }

  // Smallest frame determinant (in reference units) over the energy's hexes.
  double min_det() const {
    return tbb::parallel_reduce(
        tbb::blocked_range<size_t>(0, hexes.size()), 1e300,
        [&](const tbb::blocked_range<size_t>& r, double m) {
          const FrameTable& T = frames();
          for (size_t e = r.begin(); e < r.end(); ++e) {
            Vec3 p[8];
            for (int n = 0; n < 8; ++n) p[n] = mesh.V.row(mesh.H(hexes[e], n)).transpose();
            for (int k = 0; k < 9; ++k) {
              Eigen::Matrix3d J;
              for (int j = 0; j < 3; ++j) {
                Vec3 col = Vec3::Zero();
                for (int n = 0; n < 8; ++n) col += T.coef[k][j][n] * p[n];
                J.col(j) = col / (T.scale[k] * ref_edge[e]);
              }
              m = std::min(m, J.determinant());
            }
          }
          return m;
        },
        [](double a, double b) { return std::min(a, b); });
  }
};

int count_inverted(const HexMesh& mesh, double* min_q) {
  const int nh = int(mesh.H.rows());
  std::vector<double> q(static_cast<size_t>(nh));
  tbb::parallel_for(0, nh, [&](int h) { q[size_t(h)] = hex_quality(mesh, h); });
  int bad = 0;
  double m = 1;
  for (double x : q) bad += x <= 0, m = std::min(m, x);
  if (min_q) *min_q = m;
  return bad;
}

double mean_edge(const HexMesh& mesh, int h) {
  double s = 0;
  for (const auto& e : hex_topology::edges)
    s += (mesh.V.row(mesh.H(h, e[0])) - mesh.V.row(mesh.H(h, e[1]))).norm();
  return s / 12;
}

}  // namespace

UntangleResult untangle_hex_mesh(HexMesh& mesh, const std::vector<std::vector<int>>& vertex_hexes,
                                 const VertexMotion& motion, const UntangleConfig& cfg) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  UntangleResult r;
  const int nv = int(mesh.V.rows()), nh = int(mesh.H.rows());
  r.initial_inverted = count_inverted(mesh, &r.initial_min_quality);
  r.inverted = r.initial_inverted;
  r.min_quality = r.initial_min_quality;
  if (nh == 0 || r.initial_inverted == 0) return r;

  // Reference edge per hex from the start geometry; a collapsed hex takes the mesh mean.
  std::vector<double> ref(static_cast<size_t>(nh));
  double mean_ref = 0;
  for (int h = 0; h < nh; ++h) mean_ref += (ref[size_t(h)] = mean_edge(mesh, h)) / nh;
  for (double& x : ref)
    if (!(x > 1e-3 * mean_ref)) x = mean_ref;

  // The region: hexes within `rings` hex rings of an inverted hex. Where
  // inversions remain, it grows (x2) around those hexes only, and only while
  // growing helps: on the femur at 393k hexes, 16 inverted hexes went to 6 in
  // a region of 998 vertices, and three more growths around the whole region
  // (to 124k vertices, 82 s) removed none.
  std::vector<char> in_region(size_t(nh), 0);
  auto add_ball_around_inverted = [&](int rings) {
    std::vector<char> ball(size_t(nh), 0);
    tbb::parallel_for(0, nh, [&](int h) { ball[size_t(h)] = hex_quality(mesh, h) <= 0; });
    for (int k = 0; k < rings; ++k) {
      std::vector<char> vmark(size_t(nv), 0);
      for (int h = 0; h < nh; ++h)
        if (ball[size_t(h)])
          for (int n = 0; n < 8; ++n) vmark[size_t(mesh.H(h, n))] = 1;
      for (int v = 0; v < nv; ++v)
        if (vmark[size_t(v)])
          for (int h : vertex_hexes[size_t(v)]) ball[size_t(h)] = 1;
    }
    for (int h = 0; h < nh; ++h) in_region[size_t(h)] = in_region[size_t(h)] || ball[size_t(h)];
  };
  int rings = 3;
  add_ball_around_inverted(rings);
  // The best state seen (fewest inverted, then the highest minimum) is what
  // the untangler returns: putting boundary vertices back onto the surface can
  // fold what a step opened, and a hopeless start must not end worse.
  Eigen::MatrixX3d best_V = mesh.V;
  int best_inverted = r.initial_inverted;
  double best_min = r.initial_min_quality;
  for (int round = 0; round <= cfg.max_region_growths; ++round) {
    const int inverted_at_start = best_inverted;
    Problem P{mesh, vertex_hexes, motion, cfg, {}, {}, {}, {}, {}, {}, std::vector<int>(size_t(nv), -1),
              {},   {},           1};
    // Movable vertices: those of region hexes that may move.
    std::vector<char> vmark(size_t(nv), 0);
    for (int h = 0; h < nh; ++h)
      if (in_region[size_t(h)])
        for (int n = 0; n < 8; ++n) vmark[size_t(mesh.H(h, n))] = 1;
    for (int v = 0; v < nv; ++v)
      if (vmark[size_t(v)]) {
        std::array<Vec3, 3> b;
        if (motion.motion_basis(v, b, cfg.interior_curves_free) > 0) {
          P.var_of[size_t(v)] = int(P.vars.size());
          P.vars.push_back(v);
        }
      }
    // Energy hexes: every hex touching a movable vertex (its quality changes).
    std::vector<char> hmark(size_t(nh), 0);
    for (int v : P.vars)
      for (int h : vertex_hexes[size_t(v)]) hmark[size_t(h)] = 1;
    for (int h = 0; h < nh; ++h)
      if (hmark[size_t(h)]) P.hexes.push_back(h), P.ref_edge.push_back(ref[size_t(h)]);
    P.grad_hex.assign(24 * P.hexes.size(), 0.0);
    P.offset.resize(P.vars.size());
    P.dofs.resize(P.vars.size());
    P.basis.resize(P.vars.size());
    r.movable_vertices = int(P.vars.size());

    double detmin = P.min_det();
    P.eps = detmin > 0 ? 1e-10 : std::sqrt(1e-12 + 0.04 * detmin * detmin);
    int clean_steps = 0, last_gain = 0;
    for (int step = 0; step < cfg.max_steps; ++step) {
      if (cfg.deadline.expired()) {
        r.stopped_at_deadline = true;
        break;
      }
      // Unknowns at the current positions (bases follow the moving mesh).
      int n = 0;
      for (size_t i = 0; i < P.vars.size(); ++i) {
        P.offset[i] = n;
        P.dofs[i] = motion.motion_basis(P.vars[i], P.basis[i], cfg.interior_curves_free);
        n += P.dofs[i];
      }
      r.unknowns = n;
      P.base = mesh.V;
      Eigen::VectorXd y = Eigen::VectorXd::Zero(n), g(n);
      const double E_prev = P.energy(y, g);
      LbfgsConfig lc;
      lc.iterations = cfg.iterations_per_step;
      const LbfgsReport rep = minimize_lbfgs(
          y, [&](const Eigen::VectorXd& x, Eigen::VectorXd& gr) { return P.energy(x, gr); }, lc);
      P.positions(y);
      r.lbfgs_iterations += rep.iterations;
      // Back onto the surface / curves.
      for (int v : P.vars)
        if (motion.mobility(v) != VertexMobility::free)
          mesh.V.row(v) = motion.constrain(v, mesh.V.row(v).transpose()).transpose();
      ++r.steps;
      detmin = P.min_det();
      const double E = rep.energy;
      const double sigma = std::max(1 - E / E_prev, 0.1);
      const double mu = (1 - sigma) * chi(detmin, P.eps);
      P.eps = detmin < mu ? 2 * std::sqrt(mu * (mu - detmin)) : 1e-10;
      r.inverted = count_inverted(mesh, &r.min_quality);
      if (r.inverted < best_inverted || (r.inverted == best_inverted && r.min_quality > best_min)) {
        best_V = mesh.V;
        best_inverted = r.inverted;
        best_min = r.min_quality;
        last_gain = step;
      }
      clean_steps = r.inverted == 0 ? clean_steps + 1 : 0;
      if (clean_steps > 0 && (clean_steps >= cfg.settle_steps || std::abs(E_prev - E) < 1e-5 * std::abs(E)))
        break;
      if (r.inverted > 0 && step - last_gain >= cfg.patience) break;  // no progress at this region size
    }
    r.regions.push_back({int(P.vars.size()), r.steps, best_inverted});
    bool whole = true;
    for (char c : in_region) whole = whole && c;
    // A grown region that removed no inversion is not grown again: the
    // barrier works on the hexes near the inversions, far vertices only add
    // cost (the femur's 12- and 24-ring balls: 77 s, no inversion removed).
    const bool growth_failed = round > 0 && best_inverted >= inverted_at_start;
    if (best_inverted == 0 || whole || r.stopped_at_deadline || growth_failed) break;
    // Inversions left: grow the region around them, from the best state.
    mesh.V = best_V;
    rings *= 2;
    add_ball_around_inverted(rings);
  }
  mesh.V = best_V;
  r.inverted = best_inverted;
  r.min_quality = best_min;
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace hexsweep
