#include "optimize/optimize_hex_mesh.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <utility>

#include "optimize/hex_objective.h"
#include "optimize/hex_structure.h"
#include "optimize/snap_features.h"
#include "optimize/untangle_hex_mesh.h"
#include "optimize/vertex_motion.h"
#include "quality/trilinear_jacobian.h"

namespace hexsweep {
namespace {

using Clock = std::chrono::steady_clock;

// Greedy colouring: two vertices of one hex never share a colour, so one colour
// can be moved in parallel without races on any hex.
std::vector<std::vector<int>> colour_vertices(const HexMesh& mesh, const HexStructure& s,
                                              const std::vector<int>& vertices) {
  const int nv = int(mesh.V.rows());
  std::vector<int> colour(size_t(nv), -1);
  std::vector<int> mark;  // mark[c] == v: colour c is taken near v
  std::vector<std::vector<int>> classes;
  for (int v : vertices) {
    for (int h : s.vertex_hexes[size_t(v)])
      for (int c = 0; c < 8; ++c) {
        const int w = mesh.H(h, c);
        const int cw = colour[size_t(w)];
        if (cw >= 0) {
          if (int(mark.size()) <= cw) mark.resize(size_t(cw) + 1, -1);
          mark[size_t(cw)] = v;
        }
      }
    int c = 0;
    while (c < int(mark.size()) && mark[size_t(c)] == v) ++c;
    colour[size_t(v)] = c;
    if (int(classes.size()) <= c) classes.resize(size_t(c) + 1);
    classes[size_t(c)].push_back(v);
  }
  return classes;
}

// Mean length of the mesh edges at v (0 for an isolated vertex).
double mean_edge_at(const Eigen::MatrixX3d& V, const HexStructure& s, int v) {
  double sum = 0;
  for (int w : s.neighbours[size_t(v)]) sum += (V.row(w) - V.row(v)).norm();
  return s.neighbours[size_t(v)].empty() ? 0.0 : sum / double(s.neighbours[size_t(v)].size());
}
double mean_edge_at(const HexMesh& mesh, const HexStructure& s, int v) { return mean_edge_at(mesh.V, s, v); }

// Hexes whose corner scaled Jacobian is at least this are taken as valid
// inside without the trilinear test (27 triple products where the scaled
// Jacobian takes 9).
// The highest corner value of a hex found folded inside, over CGAL's pipe,
// the blade and the kitten, was 0.63.
constexpr double kInteriorCheckBelow = 0.8;

struct Context {
  HexMesh& mesh;
  const HexStructure& s;
  const VertexMotion& motion;
  bool free_singular_curves = true;

  // Starting positions and mean edge lengths (OptimizeConfig::max_travel_edges).
  Eigen::MatrixX3d start;
  std::vector<double> start_edge;
  double max_travel = 0;
  // OptimizeConfig::min_edge_fraction: no move shortens an edge at v below
  // that fraction of its starting length (an edge already shorter may not
  // get shorter still).
  double min_edge_fraction = 0;
  // Count hexes folded inside (quality/trilinear_jacobian.h) in the
  // objective: only in the last phase, see optimize_hex_mesh.
  bool check_inside = false;
  // With check_inside: no move takes the scaled Jacobian of v's hexes below
  // this (the mesh's minimum when the phase starts), unless it was already.
  double inside_floor = 0;
  bool within_reach(int v, const Vec3& p) const {
    if (max_travel > 0 && (p - start.row(v).transpose()).norm() > max_travel * start_edge[size_t(v)])
      return false;
    if (!(min_edge_fraction > 0)) return true;
    const Vec3 cur = mesh.V.row(v).transpose(), p0 = start.row(v).transpose();
    for (int w : s.neighbours[size_t(v)]) {
      const Vec3 x = mesh.V.row(w).transpose();
      const double guard = min_edge_fraction * (p0 - Vec3(start.row(w).transpose())).norm();
      const double after = (p - x).norm();
      if (after < guard && after < (cur - x).norm()) return false;
    }
    return true;
  }

  bool on_boundary(int v) const { return motion.on_boundary(v); }
  Vec3 constrain(int v, const Vec3& p) const { return motion.constrain(v, p); }

  // The corners of hex h with its vertex v moved to p.
  void moved_corners(int h, int v, const Vec3& p, Vec3 (&c)[8]) const {
    for (int k = 0; k < 8; ++k) {
      const int w = mesh.H(h, k);
      c[k] = w == v ? p : Vec3(mesh.V.row(w).transpose());
    }
  }

  // What the pattern search compares for v at p, best first: fewer inverted
  // hexes around v, then (with check_inside) fewer folded inside, then a
  // higher minimum quality, then a higher sum of capped frame qualities
  // (hex_soft_quality). The count comes first because raising the minimum of
  // an inverted hex may fold a neighbour: on the femur at 393k hexes the
  // passes after the untangler turned its 6 inverted into 14.
  struct LocalObjective {
    int inverted = 0;
    int folded_inside = 0;  // positive corners, trilinear det J not proven positive
    double min_quality = 1, soft = 0;
    double corner_min = 1;  // the scaled Jacobian alone (min_quality may be lower with check_inside)
  };
  LocalObjective local_objective(int v, const Vec3& p, double cap) const {
    LocalObjective o;
    for (int h : s.vertex_hexes[size_t(v)]) {
      Vec3 c[8];
      moved_corners(h, v, p, c);
      const double q = hex_quality(c);
      o.inverted += q <= 0;
      double measure = q;
      if (check_inside && q > 0 && q < kInteriorCheckBelow) {
        // A folded hex ranks below every unfolded one, by its smallest
        // Bernstein coefficient of det J (relative): that gives the search a
        // slope towards unfolding, where the count alone is flat.
        const double b = trilinear_jacobian_bernstein_min(c);
        if (b <= 1e-12) {
          ++o.folded_inside;
          measure = b - 1;
        }
      }
      o.min_quality = std::min(o.min_quality, measure);
      o.corner_min = std::min(o.corner_min, q);
      o.soft += hex_soft_quality(c, cap);
    }
    return o;
  }

  // Minimum quality of v's hexes with v placed at p.
  double local_quality(int v, const Vec3& p) const {
    double q = 1.0;
    for (int h : s.vertex_hexes[size_t(v)]) {
      Vec3 c[8];
      moved_corners(h, v, p, c);
      q = std::min(q, hex_quality(c));
    }
    return q;
  }

  Vec3 laplacian_target(int v) const {
    const Vec3 cur = mesh.V.row(v).transpose();
    const std::vector<int>* nb = &s.neighbours[size_t(v)];
    std::vector<int> curve;
    if (s.mobility[size_t(v)] == VertexMobility::surface) nb = &s.boundary_neighbours[size_t(v)];
    if (s.mobility[size_t(v)] == VertexMobility::curve) {
      curve = {s.curve_neighbours[size_t(v)][0], s.curve_neighbours[size_t(v)][1]};
      nb = &curve;
    }
    if (nb->empty()) return cur;
    Vec3 m = Vec3::Zero();
    for (int w : *nb) m += mesh.V.row(w).transpose();
    return m / double(nb->size());
  }

  double mean_edge(int v) const { return mean_edge_at(mesh, s, v); }

  // Pattern search raising v's local minimum quality, lexicographic in
  // LocalObjective: no move adds an inverted hex around v, and none that keeps
  // their count lowers the minimum.
  void optimize_vertex(int v, double cap) const {
    if (s.mobility[size_t(v)] == VertexMobility::fixed) return;
    Vec3 cur = mesh.V.row(v).transpose();
    LocalObjective best = local_objective(v, cur, cap);
    std::vector<Vec3> dirs;
    VertexMobility mobility = s.mobility[size_t(v)];
    // Interior singular curves may move off their initial line here: the curve
    // is a mesh feature (valence), not a geometric one, and the inner corners
    // of upstream layouts often sit where the valence-3 angles cannot reach
    // 120 degrees along the curve alone.
    if (mobility == VertexMobility::curve && free_singular_curves && !on_boundary(v)) mobility = VertexMobility::free;
    switch (mobility) {
      case VertexMobility::free:
        for (int a = 0; a < 3; ++a) {
          dirs.push_back(Vec3::Unit(a));
          dirs.push_back(-Vec3::Unit(a));
        }
        break;
      case VertexMobility::surface: {
        const Vec3 n = motion.boundary_normal(v);
        const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
        for (const Vec3& d : {t1, t2, Vec3((t1 + t2).normalized()), Vec3((t1 - t2).normalized())}) {
          dirs.push_back(d);
          dirs.push_back(-d);
        }
        break;
      }
      case VertexMobility::curve: {
        const Vec3 t = motion.curve_tangent(v);
        dirs = {t, -t};
        break;
      }
      default:
        return;
    }
    const double edge = mean_edge(v);
    double h = 0.2 * edge;
    for (int it = 0; it < 40 && h > 1e-3 * edge; ++it) {
      LocalObjective step_best = best;
      Vec3 step_p = cur;
      auto better = [](const LocalObjective& a, const LocalObjective& b) {
        if (a.inverted != b.inverted) return a.inverted < b.inverted;
        if (a.folded_inside != b.folded_inside) return a.folded_inside < b.folded_inside;
        return a.min_quality > b.min_quality + 1e-12 ||
               (a.min_quality >= b.min_quality && a.soft > b.soft + 1e-12);
      };
      for (const Vec3& d : dirs) {
        const Vec3 p = mobility == VertexMobility::free ? Vec3(cur + h * d) : constrain(v, cur + h * d);
        if (!within_reach(v, p)) continue;
        const LocalObjective q = local_objective(v, p, cap);
        if (check_inside && q.corner_min < inside_floor && q.corner_min < best.corner_min) continue;
        if (better(q, step_best)) {
          step_best = q;
          step_p = p;
        }
      }
      if (better(step_best, best)) {
        best = step_best;
        cur = step_p;
        mesh.V.row(v) = cur.transpose();
      } else {
        h *= 0.5;
      }
    }
  }
};

Eigen::VectorXd all_quality(const HexMesh& mesh) {
  Eigen::VectorXd q(mesh.H.rows());
  tbb::parallel_for(0, int(mesh.H.rows()), [&](int h) { q[h] = hex_quality(mesh, h); });
  return q;
}

// The untangler's figures in the optimiser's result (it ran).
void record_untangle(OptimizeResult& r, int inverted_before, int inverted_after, int steps, int vertices,
                     const std::vector<UntangleRegion>& regions) {
  r.untangle_ran = true;
  r.untangle_inverted_before = inverted_before;
  r.untangle_inverted_after = inverted_after;
  r.untangle_steps = steps;
  r.untangle_vertices = vertices;
  r.untangle_regions = regions;
}

// One round of the phases in the header (1-3b), from the mesh as it is.
// `guard_start`: the positions the travel and edge guards count from; empty:
// the mesh's own once its boundary is on the surface (then stored there, so
// that a later round keeps the first round's guards).
OptimizeResult optimize_round(HexMesh& mesh, const SurfaceProjector* projector, const OptimizeConfig& config,
                              const std::vector<char>* locked, const FeatureCurves* features,
                              Eigen::MatrixX3d& guard_start) {
  OptimizeResult r;
  const int nv = int(mesh.V.rows()), nh = int(mesh.H.rows());
  if (nh == 0) return r;
  HexStructure s = hex_structure(mesh, config.feature_angle, locked);
  {
    const Eigen::VectorXd q0 = all_quality(mesh);
    r.initial_min_quality = q0.minCoeff();
    r.initial_mean_quality = q0.mean();
    r.initial_inverted = int((q0.array() <= 0).count());
  }
  auto t0 = Clock::now();
  // Boundary vertices start on the surface (layouts may sit slightly off it);
  // fixed ones too: they stay where they are afterwards, so they must start right.
  if (config.project_boundary && projector)
    tbb::parallel_for(0, nv, [&](int v) {
      if (!s.boundary_neighbours[size_t(v)].empty())
        mesh.V.row(v) = projector->closest(mesh.V.row(v).transpose()).point.transpose();
    });
  FeatureSnap snap;
  if (features && projector && !features->chains.empty()) {
    snap = snap_to_features(mesh, s, *features);
    for (int v = 0; v < nv; ++v) {
      if (snap.fixed[size_t(v)]) s.mobility[size_t(v)] = VertexMobility::fixed;
      else if (snap.vertex_chain[size_t(v)] >= 0 && s.mobility[size_t(v)] != VertexMobility::fixed) {
        s.mobility[size_t(v)] = VertexMobility::curve;
        s.curve_neighbours[size_t(v)] = snap.path_neighbours[size_t(v)];
      }
    }
    r.feature_corners_snapped = snap.snapped_corners;
    r.feature_corners_missed = snap.missed_corners;
    r.feature_chains_snapped = snap.snapped_chains;
    r.feature_chains_missed = snap.missed_chains;
    r.feature_chains_short = snap.short_chains;
    r.feature_curve_vertices = snap.curve_vertices;
  }
  // Boundary creases of the hex mesh where the input is smooth (a fillet or a
  // rounded edge below the mesh's resolution: no matched input feature chain
  // within two edges) are no constraint: their vertices slide on the surface,
  // so the rim of a cap can settle on the middle of a fillet instead of staying
  // where the end region ends. Chains too short to be matched (snap_features.h)
  // are noise, not creases: on a coarse organic surface (the local femur's
  // dihedral angles reach 52 degrees) such a chain held the crease of a fold
  // in the assembled mesh, and its vertices could not open it. Only when
  // feature detection ran (features given).
  if (features && projector && config.release_smooth_creases)
    for (int v = 0; v < nv; ++v) {
      if (s.mobility[size_t(v)] != VertexMobility::curve || s.boundary_neighbours[size_t(v)].empty()) continue;
      if (!snap.vertex_chain.empty() && snap.vertex_chain[size_t(v)] >= 0) continue;
      const double edge = mean_edge_at(mesh, s, v);
      bool near_crease = false;
      for (int c = 0; c < int(features->chains.size()) && !near_crease; ++c) {
        if (!snap.chain_kept.empty() && !snap.chain_kept[size_t(c)]) continue;
        double d = 0;
        closest_on_chain(*features, c, mesh.V.row(v).transpose(), &d);
        near_crease = d <= 2 * edge;
      }
      if (!near_crease) {
        s.mobility[size_t(v)] = VertexMobility::surface;
        ++r.released_crease_vertices;
      }
    }
  r.singular_edges = s.singular_edge_count;
  r.feature_edges = s.feature_edge_count;
  for (int v = 0; v < nv; ++v) {
    switch (s.mobility[size_t(v)]) {
      case VertexMobility::fixed: ++r.fixed_vertices; break;
      case VertexMobility::curve: ++r.curve_vertices; break;
      case VertexMobility::surface: ++r.surface_vertices; break;
      case VertexMobility::free: ++r.free_vertices; break;
    }
  }
  const VertexMotion motion(mesh, s, projector, features, snap.vertex_chain.empty() ? nullptr : &snap);
  Context ctx{mesh, s, motion, config.free_singular_curves, {}, {}, 0};
  if (guard_start.rows() != mesh.V.rows()) guard_start = mesh.V;
  ctx.start = guard_start;
  ctx.start_edge.resize(size_t(nv));
  tbb::parallel_for(0, nv, [&](int v) { ctx.start_edge[size_t(v)] = mean_edge_at(ctx.start, s, v); });
  ctx.max_travel = config.max_travel_edges;
  ctx.min_edge_fraction = config.min_edge_fraction;

  std::vector<int> movable;
  for (int v = 0; v < nv; ++v)
    if (s.mobility[size_t(v)] != VertexMobility::fixed) movable.push_back(v);
  const std::vector<std::vector<int>> colours = colour_vertices(mesh, s, movable);

  auto out_of_time = [&](const char* phase) {
    if (!config.deadline.expired()) return false;
    if (r.stopped_at_deadline.empty()) r.stopped_at_deadline = phase;
    return true;
  };
  for (int it = 0; it < config.smoothing_iterations && !out_of_time("smoothing"); ++it)
    for (const auto& cls : colours)
      tbb::parallel_for(0, int(cls.size()), [&](int i) {
        const int v = cls[size_t(i)];
        const Vec3 cur = mesh.V.row(v).transpose();
        const Vec3 p = ctx.constrain(v, cur + config.relaxation * (ctx.laplacian_target(v) - cur));
        if (!ctx.within_reach(v, p)) return;
        if (config.smart) {
          const double before = ctx.local_quality(v, cur), after = ctx.local_quality(v, p);
          if (after < std::min(before, config.smart_floor)) return;
        }
        mesh.V.row(v) = p.transpose();
      });
  auto t1 = Clock::now();

  auto optimisation_passes = [&]() {
    // The passes stop when the last `window` of them raised the minimum by
    // less than 1e-3 in all and none brought the bad count clearly below its
    // best (see below).
    // Against the previous pass alone, a minimum creeping up by 1e-4 per
    // pass while the bad count wavered kept all 60 passes going (CGAL's
    // bunny body, capped: 15 s, 8 s with this rule; its worst hexes held by
    // the edge guard), while the blade's padded tip climbs 5e-4 per pass from
    // -0.06 for 45 passes to a state the untangler then clears.
    constexpr int window = 5;
    std::vector<double> mins;  // the minimum after each pass
    int best_bad = std::numeric_limits<int>::max(), since_best_bad = 0;
    for (int pass = 0; pass < config.optimization_passes && !out_of_time("optimisation"); ++pass) {
      const Eigen::VectorXd q = all_quality(mesh);
      // The vertices of bad hexes, and one ring more: a bad hex next to the
      // surface or a cap often needs its neighbours to make room before its
      // own vertices can move. Each vertex asks its own hexes (no two threads
      // write one entry).
      std::vector<char> bad(size_t(nv), 0), active(size_t(nv), 0);
      tbb::parallel_for(0, nv, [&](int v) {
        for (int h : s.vertex_hexes[size_t(v)]) bad[size_t(v)] = bad[size_t(v)] || q[h] < config.target;
      });
      tbb::parallel_for(0, nv, [&](int v) {
        bool on = bad[size_t(v)];
        for (int h : s.vertex_hexes[size_t(v)]) {
          if (on) break;
          if (!(q[h] < 1.5 * config.target)) continue;
          for (int c = 0; c < 8 && !on; ++c) on = bad[size_t(mesh.H(h, c))];
        }
        active[size_t(v)] = on;
      });
      const int count = tbb::parallel_reduce(
          tbb::blocked_range<int>(0, nv), 0,
          [&](const tbb::blocked_range<int>& range, int n) {
            for (int v = range.begin(); v < range.end(); ++v)
              n += active[size_t(v)] && s.mobility[size_t(v)] != VertexMobility::fixed;
            return n;
          },
          [](int a, int b) { return a + b; });
      if (count == 0) break;
      if (mins.empty()) {  // the state before the first pass
        mins.push_back(q.minCoeff());
        best_bad = int((q.array() < config.target).count());
      }
      // A pass over a large mesh with many bad hexes takes seconds (CGAL's
      // dino, 187k hexes: 1.3 s past the limit): it stops at the deadline too,
      // between vertices (the result then depends on the machine's speed, as
      // any time-limited run does).
      for (const auto& cls : colours)
        tbb::parallel_for(0, int(cls.size()), [&](int i) {
          const int v = cls[size_t(i)];
          if (active[size_t(v)] && !config.deadline.expired()) ctx.optimize_vertex(v, config.target);
        });
      if (out_of_time("optimisation")) break;
      const Eigen::VectorXd q1 = all_quality(mesh);
      const double after = q1.minCoeff();
      const int bad_after = int((q1.array() < config.target).count());
      mins.push_back(after);
      // A new low counts as progress when it is at least 1 % below the best
      // so far (any drop below 100): a hopeless screening candidate of CGAL's
      // pipe (13,000 bad hexes, 201 inverted) lost some 50 a pass and kept
      // 33 passes going (51 s; 60 passes when a new rule slowed it further),
      // for a candidate that cannot win.
      if (bad_after < best_bad - std::floor(0.01 * best_bad))
        since_best_bad = 0;
      else
        ++since_best_bad;
      best_bad = std::min(best_bad, bad_after);
      const int n = int(mins.size());
      if (n > window && mins[size_t(n - 1)] < mins[size_t(n - 1 - window)] + 1e-3 && since_best_bad >= window)
        break;
    }
  };
  optimisation_passes();
  // Inversions the local search could not remove: the global barrier
  // untangler (untangle_hex_mesh.h) over all vertices near them, then the
  // local search again to raise the minimum it leaves.
  if (config.untangle) {
    const auto tu = Clock::now();
    const int before = int((all_quality(mesh).array() <= 0).count());
    if (before > 0 && !out_of_time("untangler")) {
      UntangleConfig uc = config.untangle_config;
      uc.deadline = config.deadline;
      const UntangleResult u = untangle_hex_mesh(mesh, s.vertex_hexes, motion, uc);
      if (u.stopped_at_deadline && r.stopped_at_deadline.empty()) r.stopped_at_deadline = "untangler";
      record_untangle(r, u.initial_inverted, u.inverted, u.steps, u.movable_vertices, u.regions);
      optimisation_passes();
    }
    r.seconds_untangle = std::chrono::duration<double>(Clock::now() - tu).count();
  }
  // Hexes valid at every corner whose trilinear map folds inside (a warped
  // face): the scaled Jacobian cannot see them, and the patch that
  // interpolates them fails certification (CGAL's pipe: 3 of 31 patches, one
  // such hex each). Their vertices search again, now counting those hexes
  // right after the inverted ones. Only at the end and only there: in the
  // passes themselves the extra rule held back the blade's padded tip,
  // which climbs out of inversion through such states (0 -> 2 inverted).
  {
    ctx.check_inside = true;
    const Eigen::VectorXd q = all_quality(mesh);
    ctx.inside_floor = q.minCoeff();
    std::vector<int> folded = hexes_folded_inside(mesh, q, kInteriorCheckBelow);
    for (int round = 0; round < config.inside_rounds && !out_of_time("optimisation"); ++round) {
      // The folded hexes' vertices and the vertices of every hex around them:
      // the fold is often held by a neighbour's corner.
      std::vector<char> active(size_t(nv), 0);
      for (int h : folded)
        for (int c = 0; c < 8; ++c)
          for (int g : s.vertex_hexes[size_t(mesh.H(h, c))])
            for (int k = 0; k < 8; ++k) active[size_t(mesh.H(g, k))] = 1;
      int count = 0;
      for (int v = 0; v < nv; ++v)
        count += active[size_t(v)] && s.mobility[size_t(v)] != VertexMobility::fixed;
      if (count == 0) break;
      for (const auto& cls : colours)
        tbb::parallel_for(0, int(cls.size()), [&](int i) {
          const int v = cls[size_t(i)];
          if (active[size_t(v)] && !config.deadline.expired()) ctx.optimize_vertex(v, config.target);
        });
      folded = hexes_folded_inside(mesh, all_quality(mesh), kInteriorCheckBelow);
    }
    r.folded_inside = int(folded.size());
  }
  auto t2 = Clock::now();

  const Eigen::VectorXd q = all_quality(mesh);
  r.min_quality = q.minCoeff();
  r.mean_quality = q.mean();
  for (int h = 0; h < nh; ++h)
    if (q[h] <= 0) r.inverted_hexes.push_back(h);
  r.inverted = int(r.inverted_hexes.size());
  if (projector)
    r.max_boundary_distance = tbb::parallel_reduce(
        tbb::blocked_range<int>(0, nv), 0.0,
        [&](const tbb::blocked_range<int>& range, double m) {
          for (int v = range.begin(); v < range.end(); ++v)
            if (ctx.on_boundary(v)) m = std::max(m, std::sqrt(projector->squared_distance(mesh.V.row(v).transpose())));
          return m;
        },
        [](double a, double b) { return std::max(a, b); });
  r.seconds_smoothing = std::chrono::duration<double>(t1 - t0).count();
  r.seconds_optimization = std::chrono::duration<double>(t2 - t1).count() - r.seconds_untangle;
  return r;
}

// Fewest inverted, then fewest folded inside, then the higher minimum.
bool better_result(const OptimizeResult& a, const OptimizeResult& b) {
  if (a.inverted != b.inverted) return a.inverted < b.inverted;
  if (a.folded_inside != b.folded_inside) return a.folded_inside < b.folded_inside;
  return a.min_quality > b.min_quality;
}

}  // namespace

OptimizeResult optimize_hex_mesh(HexMesh& mesh, const SurfaceProjector* projector,
                                 const OptimizeConfig& config, const std::vector<char>* locked,
                                 const FeatureCurves* features) {
  Eigen::MatrixX3d guard_start;
  OptimizeResult r = optimize_round(mesh, projector, config, locked, features, guard_start);
  r.rounds = 1;
  // Another round from the result when it keeps hexes no patch can
  // interpolate. The first round classified the vertices on the raw mesh,
  // where tangles make boundary creases that hold vertices on curves; a
  // second round classifies them on the untangled mesh (the travel and edge
  // guards still count from the first round's start). The kitten of
  // ../shared at defaults: 1 folded, min SJ 0.029 after one round, 0
  // folded, 0.191 after two (the patch then certifies).
  for (int round = 1;
       round < config.max_rounds && (r.inverted > 0 || r.folded_inside > 0) && !config.deadline.expired();
       ++round) {
    const Eigen::MatrixX3d before = mesh.V;
    OptimizeResult next = optimize_round(mesh, projector, config, locked, features, guard_start);
    if (!better_result(next, r)) {
      mesh.V = before;
      r.rounds = round + 1;
      break;
    }
    // The run's figures: the start of the first round, the end of this one.
    next.initial_inverted = r.initial_inverted;
    next.initial_min_quality = r.initial_min_quality;
    next.initial_mean_quality = r.initial_mean_quality;
    next.seconds_smoothing += r.seconds_smoothing;
    next.seconds_optimization += r.seconds_optimization;
    next.seconds_untangle += r.seconds_untangle;
    if (!next.untangle_ran && r.untangle_ran)  // the first round's untangler is the run's
      record_untangle(next, r.untangle_inverted_before, r.untangle_inverted_after, r.untangle_steps,
                      r.untangle_vertices, r.untangle_regions);
    if (next.stopped_at_deadline.empty()) next.stopped_at_deadline = r.stopped_at_deadline;
    r = std::move(next);
    r.rounds = round + 1;
  }
  return r;
}

}  // namespace hexsweep
