#include "sweep/branching_sweep.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <sstream>

#include "mesh/error.h"
#include "skeleton2d/layout_topology.h"
#include "skeleton2d/rotate_layout.h"
#include "sweep/closed_sweep.h"
#include "sweep/conforming_sizes.h"
#include "sweep/layer_sampling.h"
#include "sweep/orient_hexes.h"

namespace hexsweep {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Vec3 centroid(const SliceComponent& s) { return s.V.colwise().mean().transpose(); }

double perimeter(const SliceComponent& s) {
  double p = 0;
  if (s.boundary_loops.empty()) return 0;
  const auto& loop = s.boundary_loops[0];
  for (size_t i = 0; i < loop.size(); ++i) p += (s.V.row(loop[(i + 1) % loop.size()]) - s.V.row(loop[i])).norm();
  return p;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Drops slices at one end of a branch (at_end: the high-u end) while they lie
// closer than `dist` (centroid arc length) to the end slice; keeps `keep`.
void thin_end(std::vector<SliceComponent>& s, double dist, bool at_end, size_t keep) {
  if (s.size() <= keep || !(dist > 0)) return;
  if (at_end) std::reverse(s.begin(), s.end());
  double run = 0;
  size_t cut = 0;
  for (size_t i = 1; i < s.size(); ++i) {
    run += (centroid(s[i]) - centroid(s[i - 1])).norm();
    if (run >= dist) break;
    cut = i;
  }
  cut = std::min(cut, s.size() - keep);
  s.erase(s.begin(), s.begin() + long(cut));
  if (at_end) std::reverse(s.begin(), s.end());
}

std::array<Vec3, 4> corner_xyz(const std::array<BoundaryPoint, 4>& p, int q) {
  std::array<Vec3, 4> out;
  for (int c = 0; c < 4; ++c) out[size_t(c)] = p[size_t((c + q) % 4)].xyz;
  return out;
}

// The boundary point of `curve` nearest to X among those CCW from a to b.
Vec3 nearest_on_arc(const BoundaryCurve& curve, const BoundaryPoint& a, const BoundaryPoint& b, const Vec3& X) {
  const double span = arc_between(curve, a.s, b.s);
  Vec3 best = a.xyz;
  double bd = (a.xyz - X).norm();
  for (int i = 0; i < curve.size(); ++i) {
    if (arc_between(curve, a.s, curve.arc(i)) >= span) continue;
    const Vec3 x = curve.xyz.row(i).transpose();
    if ((x - X).norm() < bd) bd = (x - X).norm(), best = x;
  }
  return best;
}

// How one event is joined: W's numbering turn, the parts in order along W's
// columns with their turns, and (splits) the corners each part starts from.
struct EventPlan {
  int whole = -1;
  int whole_turn = 0;
  std::vector<int> parts;
  std::vector<int> part_turn;
  std::vector<std::array<Vec3, 4>> part_seed;  // split or backward merge: per part (in `parts` order)
  std::array<Vec3, 4> whole_seed;              // merge: W's first corners
};

}  // namespace

std::vector<SweepCut> sweep_cuts(const TetMesh& tets, const std::vector<CutSide>& cuts) {
  std::vector<SweepCut> out;
  for (const CutSide& c : cuts) {
    SweepCut sc{c.where, Eigen::MatrixX3d(Eigen::Index(c.low.size()), 3)};
    for (size_t i = 0; i < c.low.size(); ++i) sc.disk.row(Eigen::Index(i)) = tets.V.row(c.low[i]);
    out.push_back(std::move(sc));
  }
  return out;
}

BranchingSweep branching_sweep(const std::vector<LevelSet>& levels, const TetMesh& tets,
                               const Eigen::VectorXd& u, const SurfaceProjector& projector,
                               const LayoutConfig& layout, const AssembleConfig& assemble,
                               const std::vector<SweepCut>& cuts) {
  auto t0 = Clock::now();
  BranchingSweep out;
  out.summary.structure = sweep_structure(levels, tets, u);
  const double h = layout.target_edge;
  if (!(h > 0)) throw InternalError("branching_sweep: the layout cell size must be set");
  // A branch between two splits (or two merges) too short to hold both
  // junctions (W's arch needs about n_ring cells, the parts half a cell)
  // is absorbed: its two events become one n-way event.
  for (bool joined = true; joined;) {
    joined = false;
    SweepStructure& st = out.summary.structure;
    for (int b = 0; b < int(st.branches.size()) && !joined; ++b) {
      const SweepBranch& br = st.branches[size_t(b)];
      if (br.start_event < 0 || br.end_event < 0) continue;
      if (st.events[size_t(br.start_event)].kind != st.events[size_t(br.end_event)].kind) continue;
      double length = 0;
      Vec3 last = centroid(levels[size_t(br.slices[0][0])].components[size_t(br.slices[0][1])]);
      for (const auto& [l, c] : br.slices) {
        const Vec3 x = centroid(levels[size_t(l)].components[size_t(c)]);
        length += (x - last).norm();
        last = x;
      }
      const auto& mid = br.slices[br.slices.size() / 2];
      const double ring_cells = std::max(1.0, std::round(perimeter(levels[size_t(mid[0])].components[size_t(mid[1])]) / (24 * h)));
      if (length < (ring_cells + 2) * h) {
        join_events_through(st, b);
        joined = true;
      }
    }
  }
  const SweepStructure& S = out.summary.structure;
  const int nb = int(S.branches.size());

  // Closures: per cut, the branch that starts next to its disk and the one
  // that ends next to it (their end slices' centroids nearest to the disk,
  // within the disk's own radius).
  std::vector<int> closure_at_start(size_t(nb), -1), closure_at_end(size_t(nb), -1);
  for (size_t k = 0; k < cuts.size(); ++k) {
    const SweepCut& cut = cuts[k];
    if (cut.disk.rows() == 0) throw InternalError("branching_sweep: " + cut.where + " has no disk");
    const Vec3 middle = cut.disk.colwise().mean().transpose();
    const double radius = (cut.disk.rowwise() - middle.transpose()).rowwise().norm().maxCoeff();
    auto distance = [&](const std::array<int, 2>& lc) {
      const Vec3 x = centroid(levels[size_t(lc[0])].components[size_t(lc[1])]);
      return (cut.disk.rowwise() - x.transpose()).rowwise().norm().minCoeff();
    };
    SweepClosure c;
    c.where = cut.where;
    double d_to = 1e300, d_from = 1e300;
    for (int b = 0; b < nb; ++b) {
      const SweepBranch& br = S.branches[size_t(b)];
      if (br.start_event < 0 && closure_at_start[size_t(b)] < 0) {
        const double d = distance(br.slices.front());
        if (d < d_to) d_to = d, c.to = b;
      }
      if (br.end_event < 0 && closure_at_end[size_t(b)] < 0) {
        const double d = distance(br.slices.back());
        if (d < d_from) d_from = d, c.from = b;
      }
    }
    if (c.to < 0 || c.from < 0 || d_to > radius || d_from > radius)
      throw TopologyError(cut.where + ": no level set " +
                          std::string(c.to < 0 || d_to > radius ? "starts" : "ends") +
                          " next to the cut (the sweep does not run around the handle it opens)");
    if (c.to == c.from)
      throw InternalError("branching_sweep: one branch runs around " + cut.where + " on its own");
    closure_at_start[size_t(c.to)] = int(k);
    closure_at_end[size_t(c.from)] = int(k);
    out.summary.closures.push_back(c);
  }

  // Slices per branch, thinned next to the events.
  out.slices.resize(size_t(nb));
  for (int b = 0; b < nb; ++b)
    for (const auto& [l, c] : S.branches[size_t(b)].slices)
      out.slices[size_t(b)].push_back(levels[size_t(l)].components[size_t(c)]);
  auto branch_name = [&](int b) {
    const auto& s = S.branches[size_t(b)].slices;
    std::ostringstream o;
    o << "branch " << b << " (levels " << s.front()[0] << "-" << s.back()[0] << ")";
    return o.str();
  };
  for (const SweepEvent& e : S.events) {
    const bool split = e.kind == SweepEvent::Kind::split;
    const int w = split ? e.below[0] : e.above[0];
    auto& ws = out.slices[size_t(w)];
    const SliceComponent& at = split ? ws.back() : ws.front();
    const double ring_cells = std::max(1.0, std::round(perimeter(at) / (24 * h)));
    const size_t keep_w = S.branches[size_t(w)].start_event >= 0 && S.branches[size_t(w)].end_event >= 0 ? 3 : 2;
    thin_end(ws, ring_cells * h, split, keep_w);
    for (int p : split ? e.above : e.below) {
      const auto& br = S.branches[size_t(p)];
      thin_end(out.slices[size_t(p)], 0.5 * h, !split, br.start_event >= 0 && br.end_event >= 0 ? 3 : 2);
    }
  }

  // Corners. The layout W that an event cuts keeps its own corners at the
  // event (turned so its columns cross the line of the parts) and the parts
  // inherit theirs from it: at a split the parts start there, at a merge whose
  // parts all come from a minimum the parts end there and are matched
  // backwards from it. Where a merge's parts come out of other events (a
  // handle), their corners are fixed already and W inherits its first corners
  // from them instead. Branches are taken as their sources are ready.
  std::vector<SweepCorners> corners(static_cast<size_t>(nb));
  std::vector<char> done(static_cast<size_t>(nb), 0);
  std::vector<EventPlan> plans(S.events.size());
  std::vector<char> planned(S.events.size(), 0);
  std::vector<char> forward_merge(S.events.size(), 0);
  for (size_t ei = 0; ei < S.events.size(); ++ei) {
    const SweepEvent& e = S.events[ei];
    if (e.kind != SweepEvent::Kind::merge) continue;
    for (int p : e.below) forward_merge[ei] = forward_merge[ei] || S.branches[size_t(p)].start_event >= 0;
  }
  // Split, or merge matched backwards: W's end slice at the event, parts in
  // order along W's columns, each part's corners at the event.
  auto plan_cut = [&](int ei) {
    const SweepEvent& e = S.events[size_t(ei)];
    const bool split = e.kind == SweepEvent::Kind::split;
    EventPlan& P = plans[size_t(ei)];
    P.whole = split ? e.below[0] : e.above[0];
    const SweepCorners& wc = corners[size_t(P.whole)];
    const auto& wp = split ? wc.stats.chains.smoothed.back() : wc.stats.chains.smoothed.front();
    const BoundaryCurve& curve = split ? wc.curves.back() : wc.curves.front();
    const std::vector<int>& others = split ? e.above : e.below;
    std::vector<Vec3> cent;
    for (int p : others) cent.push_back(centroid(split ? out.slices[size_t(p)].front() : out.slices[size_t(p)].back()));
    // W's columns must run across the line of the parts: turn W so its side-0
    // direction is the one along which the parts spread most.
    double best = -1;
    for (int q = 0; q < 2; ++q) {
      const auto c = corner_xyz(wp, q);
      const Vec3 dir = (c[1] + c[2] - c[0] - c[3]).normalized();
      double lo = 1e300, hi = -1e300;
      for (const Vec3& x : cent) lo = std::min(lo, dir.dot(x)), hi = std::max(hi, dir.dot(x));
      if (hi - lo > best) best = hi - lo, P.whole_turn = q;
    }
    const auto c = corner_xyz(wp, P.whole_turn);
    const Vec3 dir = (c[1] + c[2] - c[0] - c[3]).normalized();
    std::vector<int> idx(others.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return dir.dot(cent[size_t(a)]) < dir.dot(cent[size_t(b)]); });
    for (int i : idx) P.parts.push_back(others[size_t(i)]), P.part_turn.push_back(0);
    // Neck ends between consecutive parts, on W's sides 0 and 2.
    std::array<BoundaryPoint, 4> rp;
    for (int k = 0; k < 4; ++k) rp[size_t(k)] = wp[size_t((k + P.whole_turn) % 4)];
    std::vector<Vec3> n0, n1;
    for (size_t m = 0; m + 1 < idx.size(); ++m) {
      const Vec3 mid = 0.5 * (cent[size_t(idx[m])] + cent[size_t(idx[m + 1])]);
      n0.push_back(nearest_on_arc(curve, rp[0], rp[1], mid));
      n1.push_back(nearest_on_arc(curve, rp[2], rp[3], mid));
    }
    const size_t n = idx.size();
    for (size_t m = 0; m < n; ++m)
      P.part_seed.push_back({m == 0 ? c[0] : n0[m - 1], m + 1 == n ? c[1] : n0[m], m + 1 == n ? c[2] : n1[m],
                             m == 0 ? c[3] : n1[m - 1]});
    planned[size_t(ei)] = 1;
  };
  // Merge of parts whose corners are fixed already: W inherits from them.
  auto plan_merge_forward = [&](int ei) {
    const SweepEvent& e = S.events[size_t(ei)];
    EventPlan& P = plans[size_t(ei)];
    P.whole = e.above[0];
    std::vector<Vec3> cent;
    for (int p : e.below) cent.push_back(centroid(out.slices[size_t(p)].back()));
    // Parts in order along the main direction of their centroids.
    Vec3 mean = Vec3::Zero();
    for (const Vec3& x : cent) mean += x / double(cent.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const Vec3& x : cent) C += (x - mean) * (x - mean).transpose();
    Vec3 dir = cent.size() == 2 ? Vec3(cent[1] - cent[0])
                                : Vec3(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvectors().col(2));
    if (!(dir.norm() > 0)) dir = Vec3::UnitX();
    std::vector<int> idx(e.below.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](int a, int b) { return dir.dot(cent[size_t(a)]) < dir.dot(cent[size_t(b)]); });
    const size_t n = idx.size();
    for (size_t m = 0; m < n; ++m) {
      const int b = e.below[size_t(idx[m])];
      const auto& bp = corners[size_t(b)].stats.chains.smoothed.back();
      // The side facing the next part becomes side 1 (the last part: the side
      // facing the previous one becomes side 3).
      const Vec3 towards = m + 1 < n ? cent[size_t(idx[m + 1])] : cent[size_t(idx[m - 1])];
      int side = 0;
      double bd = 1e300;
      for (int k = 0; k < 4; ++k) {
        const double d = (0.5 * (bp[size_t(k)].xyz + bp[size_t((k + 1) % 4)].xyz) - towards).norm();
        if (d < bd) bd = d, side = k;
      }
      const int turn = m + 1 < n ? (side + 3) % 4 : (side + 1) % 4;
      P.parts.push_back(b);
      P.part_turn.push_back(turn);
    }
    const auto first = corner_xyz(corners[size_t(P.parts.front())].stats.chains.smoothed.back(), P.part_turn.front());
    const auto last = corner_xyz(corners[size_t(P.parts.back())].stats.chains.smoothed.back(), P.part_turn.back());
    P.whole_seed = {first[0], last[1], last[2], first[3]};
    planned[size_t(ei)] = 1;
  };
  // Seeds: where a branch's corners come from (start or end), once its sources are done.
  auto ready = [&](int b, std::optional<std::array<Vec3, 4>>& seed, bool& at_end) -> bool {
    const SweepBranch& br = S.branches[size_t(b)];
    seed.reset();
    at_end = false;
    if (br.start_event >= 0) {
      const int ei = br.start_event;
      const SweepEvent& e = S.events[size_t(ei)];
      if (e.kind == SweepEvent::Kind::split) {
        if (!done[size_t(e.below[0])]) return false;
        if (!planned[size_t(ei)]) plan_cut(ei);
        const EventPlan& P = plans[size_t(ei)];
        seed = P.part_seed[size_t(std::find(P.parts.begin(), P.parts.end(), b) - P.parts.begin())];
        return true;
      }
      if (forward_merge[size_t(ei)]) {
        for (int p : e.below)
          if (!done[size_t(p)]) return false;
        if (!planned[size_t(ei)]) plan_merge_forward(ei);
        seed = plans[size_t(ei)].whole_seed;
        return true;
      }
    }
    if (br.end_event >= 0) {
      const int ei = br.end_event;
      const SweepEvent& e = S.events[size_t(ei)];
      if (e.kind == SweepEvent::Kind::merge && !forward_merge[size_t(ei)]) {
        if (!done[size_t(e.above[0])]) return false;
        if (!planned[size_t(ei)]) plan_cut(ei);
        const EventPlan& P = plans[size_t(ei)];
        seed = P.part_seed[size_t(std::find(P.parts.begin(), P.parts.end(), b) - P.parts.begin())];
        at_end = true;
      }
    }
    return true;
  };
  for (int pass = 0, left = nb; left > 0; ++pass) {
    if (pass > nb) throw TopologyError("the branches of this sweep depend on each other in a cycle");
    for (int b = 0; b < nb; ++b) {
      if (done[size_t(b)]) continue;
      std::optional<std::array<Vec3, 4>> seed;
      bool at_end = false;
      if (!ready(b, seed, at_end)) continue;
      LayoutConfig cfg = layout;
      cfg.resolution = LayoutResolution{0, 0, 0};
      cfg.chains.first_corners = seed;
      try {
        if (!at_end) {
          corners[size_t(b)] = match_sweep_corners(out.slices[size_t(b)], cfg);
        } else {
          // Matched from the event backwards, then put back in sweep order.
          std::vector<SliceComponent> rev(out.slices[size_t(b)].rbegin(), out.slices[size_t(b)].rend());
          SweepCorners sc = match_sweep_corners(rev, cfg);
          std::reverse(sc.curves.begin(), sc.curves.end());
          std::reverse(sc.stats.corners.begin(), sc.stats.corners.end());
          std::reverse(sc.stats.medial.begin(), sc.stats.medial.end());
          std::reverse(sc.stats.chains.raw.begin(), sc.stats.chains.raw.end());
          std::reverse(sc.stats.chains.matched.begin(), sc.stats.chains.matched.end());
          std::reverse(sc.stats.chains.smoothed.begin(), sc.stats.chains.smoothed.end());
          std::reverse(sc.stats.chains.rule.begin(), sc.stats.chains.rule.end());
          corners[size_t(b)] = std::move(sc);
        }
      } catch (const TopologyError& err) {
        throw TopologyError(branch_name(b) + ": " + err.what());
      }
      done[size_t(b)] = 1;
      --left;
    }
  }
  for (size_t ei = 0; ei < S.events.size(); ++ei)
    if (!planned[ei]) {
      if (forward_merge[ei]) plan_merge_forward(int(ei));
      else plan_cut(int(ei));
    }

  // Each cut: the quarter turn by which the first layouts of the branch that
  // starts there meet the last ones of the branch that ends there.
  for (SweepClosure& c : out.summary.closures)
    c.rotation = closing_rotation(corner_xyz(corners[size_t(c.to)].stats.chains.smoothed.front(), 0),
                                  corner_xyz(corners[size_t(c.from)].stats.chains.smoothed.back(), 0));

  // One integer problem for all sizes.
  std::vector<SizeTarget> targets(static_cast<size_t>(nb));
  std::vector<double> rings;
  for (int b = 0; b < nb; ++b) {
    std::vector<double> su, sv;
    const auto& sc = corners[size_t(b)];
    for (size_t i = 0; i < sc.curves.size(); ++i) {
      const auto l = side_lengths_3d(sc.curves[i], sc.stats.chains.smoothed[i]);
      su.push_back(0.5 * (l[0] + l[2]));
      sv.push_back(0.5 * (l[1] + l[3]));
    }
    const double a = median(su), c = median(sv), d = std::min(a, c) / 6;
    targets[size_t(b)] = {std::max(1.0, (a - d) / h), std::max(1.0, (c - d) / h), double(sc.curves.size())};
    rings.push_back(d / h);
  }
  // Valence-5 junctions keep one W column between two parts (the bridge).
  const int bridge = assemble.bifurcation == BifurcationStyle::valence5 ? 1 : 0;
  out.summary.bifurcation = bridge > 0 ? "valence5" : "basic";
  std::vector<SizeJunction> sj;
  for (const EventPlan& P : plans) {
    SizeJunction j;
    j.extra_u = bridge * (int(P.parts.size()) - 1);
    j.whole = P.whole;
    j.whole_turned = P.whole_turn % 2 == 1;
    j.parts = P.parts;
    for (int t : P.part_turn) j.part_turned.push_back(char(t % 2 == 1));
    sj.push_back(j);
  }
  // A closure ties two layouts one to one (turned: n_u of one is n_v of the other).
  for (const SweepClosure& c : out.summary.closures) {
    SizeJunction j;
    j.whole = c.from;
    j.parts = {c.to};
    j.part_turned = {char(c.rotation % 2 == 1)};
    sj.push_back(j);
  }
  std::vector<std::array<int, 2>> sizes;
  try {
    sizes = solve_conforming_sizes(targets, sj);
  } catch (const TopologyError& err) {
    if (cuts.empty()) throw;
    throw TopologyError(std::string(err.what()) +
                        ": with cuts, a loop around a cut must get back every cell a split takes off it (a "
                        "part that leaves the loop and ends at a maximum needs another that joins it from a "
                        "minimum); leave such regions out or put them on the loop");
  }
  for (const SizeTarget& t : targets) out.summary.target.push_back({t.u, t.v});
  const int n_ring = layout.resolution.n_ring > 0 ? layout.resolution.n_ring
                                                  : std::max(1, int(std::lround(median(rings))));

  // Layouts per branch.
  out.layouts.resize(size_t(nb));
  out.stats.resize(size_t(nb));
  out.summary.resolution.resize(size_t(nb));
  for (int b = 0; b < nb; ++b) {
    out.summary.resolution[size_t(b)] = LayoutResolution{sizes[size_t(b)][0], sizes[size_t(b)][1], n_ring};
    try {
      out.layouts[size_t(b)] = layouts_from_corners(out.slices[size_t(b)], corners[size_t(b)], out.summary.resolution[size_t(b)], layout);
    } catch (const TopologyError& err) {
      throw TopologyError(branch_name(b) + ": " + err.what());
    }
    out.stats[size_t(b)] = std::move(corners[size_t(b)].stats);
    for (const DroppedSlice& d : out.stats[size_t(b)].dropped)
      out.warnings.push_back(branch_name(b) + ": slice " + std::to_string(d.level) +
                             " left out of the sweep: its layout failed (" + d.reason + ")");
  }
  for (const auto& sl : out.slices) out.summary.slices.push_back(int(sl.size()));
  out.seconds_layouts = seconds_since(t0);
  t0 = Clock::now();

  // Hex layers per branch, then the junctions.
  AssembleConfig ac = assemble;
  ac.n_w = 0;  // every branch its own count from its length
  std::vector<SweepHexes> parts(static_cast<size_t>(nb));
  auto open_at = [&](int b, int end) {
    const SweepBranch& br = S.branches[size_t(b)];
    return end == 0 ? br.start_event >= 0 || closure_at_start[size_t(b)] >= 0
                    : br.end_event >= 0 || closure_at_end[size_t(b)] >= 0;
  };
  for (int b = 0; b < nb; ++b) {
    // A branch that ends at a cut gets the first layout of the branch that
    // starts there as its last (in the chain it is joined from; out.layouts
    // keeps the slices' own).
    std::vector<SliceLayout> chain = out.layouts[size_t(b)];
    if (closure_at_end[size_t(b)] >= 0) {
      const SweepClosure& c = out.summary.closures[size_t(closure_at_end[size_t(b)])];
      append_closing_layout(chain, rotate_layout(out.layouts[size_t(c.to)].front(), c.rotation), ac);
    }
    // This branch's switched ends only (assemble_chain reads the first entry).
    AssembleConfig acb = ac;
    acb.switch_ends.assign(1, size_t(b) < assemble.switch_ends.size() ? assemble.switch_ends[size_t(b)]
                                                                      : std::array<bool, 2>{false, false});
    try {
      parts[size_t(b)] = assemble_chain(std::move(chain), &projector, acb, {open_at(b, 0), open_at(b, 1)});
    } catch (const Error& err) {
      throw TopologyError(branch_name(b) + ": " + err.what());
    }
    out.summary.layers.push_back(parts[size_t(b)].n_w);
  }
  std::vector<Vec3> V;
  std::vector<std::array<int, 8>> H;
  std::vector<int> patch, layer;
  std::vector<int> vertex_offset(static_cast<size_t>(nb)), layer_offset(static_cast<size_t>(nb));
  SweepHexes& R = out.hexes;
  int total_layers = 0;
  for (int b = 0; b < nb; ++b) {
    const SweepHexes& s = parts[size_t(b)];
    vertex_offset[size_t(b)] = int(V.size());
    layer_offset[size_t(b)] = total_layers;
    for (Eigen::Index v = 0; v < s.mesh.V.rows(); ++v) V.push_back(s.mesh.V.row(v).transpose());
    for (Eigen::Index e = 0; e < s.mesh.H.rows(); ++e) {
      std::array<int, 8> hx;
      for (int c = 0; c < 8; ++c) hx[size_t(c)] = s.mesh.H(e, c) + vertex_offset[size_t(b)];
      H.push_back(hx);
      patch.push_back(s.hex_patch[e]);
      layer.push_back(s.hex_layer[e] + total_layers);
    }
    for (int v : s.corner_vertices) R.corner_vertices.push_back(v + vertex_offset[size_t(b)]);
    for (SweepEndZone z : s.end_zones) {
      z.branch = b;
      z.first_layer += total_layers;
      z.last_layer += total_layers;
      R.end_zones.push_back(z);
    }
    total_layers += s.n_w;
    R.sweep_length += s.sweep_length;
    R.cap_ray_misses += s.cap_ray_misses;
  }
  // The mesh vertices of branch b's first (end = 0) or last body layer.
  auto end_layer = [&](int b, bool last, int inward) {
    const SweepHexes& s = parts[size_t(b)];
    const int nv = layout_topology(s.layers.front().resolution).vertex_count;
    const int w = last ? s.body_layers - inward : inward;
    std::vector<int> ids(static_cast<size_t>(nv));
    for (int v = 0; v < nv; ++v) ids[size_t(v)] = vertex_offset[size_t(b)] + w * nv + v;
    return ids;
  };
  auto turned = [&](const std::vector<int>& ids, const LayoutResolution& res, int q) {
    const std::vector<int> map = rotated_vertex_ids(res, q);
    std::vector<int> outv(map.size());
    for (size_t j = 0; j < map.size(); ++j) outv[j] = ids[size_t(map[j])];
    return outv;
  };
  auto turned_res = [](LayoutResolution r, int q) {
    if (q % 2) std::swap(r.n_u, r.n_v);
    return r;
  };
  for (size_t ei = 0; ei < S.events.size(); ++ei) {
    const EventPlan& P = plans[ei];
    const bool split = S.events[ei].kind == SweepEvent::Kind::split;
    JunctionSpec spec;
    const LayoutResolution& wr = out.summary.resolution[size_t(P.whole)];
    spec.whole.resolution = turned_res(wr, P.whole_turn);
    spec.whole.vertex = turned(end_layer(P.whole, split, 0), wr, P.whole_turn);
    spec.whole_inward = turned(end_layer(P.whole, split, 1), wr, P.whole_turn);
    Vec3 cw = Vec3::Zero(), cin = Vec3::Zero();
    for (size_t j = 0; j < spec.whole.vertex.size(); ++j) {
      cw += V[size_t(spec.whole.vertex[j])] / double(spec.whole.vertex.size());
      cin += V[size_t(spec.whole_inward[j])] / double(spec.whole.vertex.size());
    }
    const Vec3 along = (cw - cin).normalized();
    double gap = 0;
    for (size_t m = 0; m < P.parts.size(); ++m) {
      const int b = P.parts[m];
      const LayoutResolution& pr = out.summary.resolution[size_t(b)];
      JunctionLayout part;
      part.resolution = turned_res(pr, P.part_turn[m]);
      part.vertex = turned(end_layer(b, !split, 0), pr, P.part_turn[m]);
      Vec3 cp = Vec3::Zero();
      for (int v : part.vertex) cp += V[size_t(v)] / double(part.vertex.size());
      gap += std::abs((cp - cw).dot(along)) / double(P.parts.size());
      spec.parts.push_back(std::move(part));
    }
    spec.layers = std::max(1, int(std::lround(gap / (h * std::max(1e-6, assemble.layer_scale)))));
    spec.bridge = bridge;
    try {
      const size_t first_patch = out.saddle_patches.size();
      out.summary.junctions.push_back(add_junction(spec, projector, V, H, patch, &out.saddle_patches));
      for (size_t k = first_patch; k < out.saddle_patches.size(); ++k) out.saddle_patches[k].event = int(ei);
    } catch (const InternalError& err) {
      std::ostringstream msg;
      msg << "the " << (split ? "split" : "merge") << " at u = " << S.events[ei].value << " could not be joined ("
          << err.what() << ")";
      throw TopologyError(msg.str());
    }
    layer.resize(H.size(), -1);
  }
  R.mesh.V.resize(Eigen::Index(V.size()), 3);
  for (size_t v = 0; v < V.size(); ++v) R.mesh.V.row(Eigen::Index(v)) = V[v].transpose();
  R.mesh.H.resize(Eigen::Index(H.size()), 8);
  R.hex_patch.resize(Eigen::Index(H.size()));
  R.hex_layer.resize(Eigen::Index(H.size()));
  for (size_t e = 0; e < H.size(); ++e) {
    for (int c = 0; c < 8; ++c) R.mesh.H(Eigen::Index(e), c) = H[e][size_t(c)];
    R.hex_patch[Eigen::Index(e)] = patch[e];
    R.hex_layer[Eigen::Index(e)] = layer[e];
  }
  R.vertex_label = Eigen::MatrixX4i::Constant(R.mesh.V.rows(), 4, -1);
  for (int b = 0; b < nb; ++b) {
    const SweepHexes& s = parts[size_t(b)];
    for (Eigen::Index v = 0; v < s.vertex_label.rows(); ++v) {
      R.vertex_label.row(vertex_offset[size_t(b)] + v) = s.vertex_label.row(v);
      R.vertex_label(vertex_offset[size_t(b)] + v, 3) += layer_offset[size_t(b)];
    }
  }
  R.n_w = total_layers;
  R.body_layers = total_layers;
  // Closures: the last layer of the branch that ends at a cut is merged into
  // the first layer of the branch that starts there; the cut's quads stay a
  // block boundary.
  if (!out.summary.closures.empty()) {
    std::vector<int> from, to;
    std::vector<Eigen::MatrixX4i> seams;
    for (const SweepClosure& c : out.summary.closures) {
      const LayoutResolution& res = out.summary.resolution[size_t(c.to)];
      const std::vector<int> last = end_layer(c.from, true, 0);
      const std::vector<int> first = turned(end_layer(c.to, false, 0), res, c.rotation);
      from.insert(from.end(), last.begin(), last.end());
      to.insert(to.end(), first.begin(), first.end());
      seams.push_back(layout_topology(res).quads.array() + vertex_offset[size_t(c.to)]);
    }
    Eigen::Index rows = 0;
    for (const auto& q : seams) rows += q.rows();
    R.seam_faces.resize(rows, 4);
    rows = 0;
    for (const auto& q : seams) R.seam_faces.middleRows(rows, q.rows()) = q, rows += q.rows();
    const std::vector<int> renumbered = merge_vertices(R, from, to);
    for (SaddlePatch& sp : out.saddle_patches)
      for (Eigen::Index k = 0; k < sp.grid.size(); ++k)
        sp.grid.data()[k] = renumbered[size_t(sp.grid.data()[k])];
    R.closed = true;
    for (const SweepClosure& c : out.summary.closures)
      if (R.seam_rotation == 0)
        R.seam_rotation = c.rotation;  // the first turned one (MFEM: see run_pipeline)
  }
  // Ends: a branch's min / max end, reported per branch.
  for (int b = 0; b < nb; ++b) {
    const SweepHexes& s = parts[size_t(b)];
    for (int end = 0; end < 2; ++end) {
      const int closure = end == 0 ? closure_at_start[size_t(b)] : closure_at_end[size_t(b)];
      if (closure >= 0) {
        std::string& why = R.end_reason[size_t(end)];
        why += (why.empty() ? "" : "; ") + std::string("branch ") + std::to_string(b) + ": closed across " +
               cuts[size_t(closure)].where;
      }
      if (open_at(b, end)) continue;
      R.padded[size_t(end)] = R.padded[size_t(end)] || s.padded[size_t(end)];
      R.rim_angle[size_t(end)] = std::max(R.rim_angle[size_t(end)], s.rim_angle[size_t(end)]);
      std::string& why = R.end_reason[size_t(end)];
      why += (why.empty() ? "" : "; ") + std::string("branch ") + std::to_string(b) + ": " +
             (s.padded[size_t(end)] ? "padded, " : "capped, ") + s.end_reason[size_t(end)];
    }
  }
  out.summary.flipped_hexes = orient_hexes(R.mesh);
  out.seconds_assemble = seconds_since(t0);
  return out;
}

}  // namespace hexsweep
