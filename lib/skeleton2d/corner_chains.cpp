#include "skeleton2d/corner_chains.h"

#include <algorithm>
#include <limits>

#include "mesh/error.h"

namespace hexsweep {
namespace {

std::array<double, 4> params(const std::array<BoundaryPoint, 4>& p) {
  return {p[0].s, p[1].s, p[2].s, p[3].s};
}

std::array<BoundaryPoint, 4> shifted(const std::array<BoundaryPoint, 4>& p, int k) {
  std::array<BoundaryPoint, 4> q;
  for (int j = 0; j < 4; ++j) q[size_t(j)] = p[size_t((j + k) % 4)];
  return q;
}

std::array<BoundaryPoint, 4> best_shift(const std::array<BoundaryPoint, 4>& own,
                                        const std::array<BoundaryPoint, 4>& prev) {
  double best = std::numeric_limits<double>::infinity();
  int bk = 0;
  for (int k = 0; k < 4; ++k) {
    double d = 0;
    for (int j = 0; j < 4; ++j) d += (own[size_t((j + k) % 4)].xyz - prev[size_t(j)].xyz).norm();
    if (d < best) best = d, bk = k;
  }
  return shifted(own, bk);
}

// Clamped uniform knot vector for n control points, degree p.
std::vector<double> clamped_knots(int n, int p) {
  std::vector<double> t;
  const int inner = n - p - 1;
  for (int i = 0; i <= p; ++i) t.push_back(0);
  for (int i = 1; i <= inner; ++i) t.push_back(double(i) / (inner + 1));
  for (int i = 0; i <= p; ++i) t.push_back(1);
  return t;
}

Vec3 de_boor(const std::vector<Vec3>& P, const std::vector<double>& t, int p, double x) {
  const int n = int(P.size());
  int k = p;
  while (k < n - 1 && x >= t[size_t(k + 1)]) ++k;
  std::vector<Vec3> d(size_t(p + 1));
  for (int j = 0; j <= p; ++j) d[size_t(j)] = P[size_t(k - p + j)];
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const int i = k - p + j;
      const double den = t[size_t(i + p - r + 1)] - t[size_t(i)];
      const double a = den > 0 ? (x - t[size_t(i)]) / den : 0;
      d[size_t(j)] = (1 - a) * d[size_t(j - 1)] + a * d[size_t(j)];
    }
  return d[size_t(p)];
}

}  // namespace

double chains_total_variation(const std::vector<std::array<BoundaryPoint, 4>>& c) {
  double tv = 0;
  for (size_t i = 1; i < c.size(); ++i)
    for (int j = 0; j < 4; ++j) tv += (c[i][size_t(j)].xyz - c[i - 1][size_t(j)].xyz).norm();
  return tv;
}

double chains_roughness(const std::vector<std::array<BoundaryPoint, 4>>& c) {
  double r = 0;
  for (size_t i = 1; i + 1 < c.size(); ++i)
    for (int j = 0; j < 4; ++j)
      r += (c[i + 1][size_t(j)].xyz - 2 * c[i][size_t(j)].xyz + c[i - 1][size_t(j)].xyz).norm();
  return r;
}

CornerChains match_corner_chains(const std::vector<BoundaryCurve>& curves,
                                 const std::vector<SliceCorners>& corners, const ChainConfig& cfg) {
  if (curves.size() != corners.size() || curves.empty())
    throw InternalError("match_corner_chains: one corner set per slice is needed");
  if (cfg.smoothing_rounds < 0) throw ConfigError("SVDSA rounds must be >= 0");
  const size_t N = curves.size();
  CornerChains out;
  out.raw.resize(N);
  out.matched.resize(N);
  out.rule.resize(N);

  // Slice 0.
  if (cfg.first_corners) {
    const auto& c = curves[0];
    std::array<BoundaryPoint, 4> q;
    for (int j = 0; j < 4; ++j) q[size_t(j)] = closest_point_3d(c, (*cfg.first_corners)[size_t(j)]);
    out.rule[0] = "inherited";
    if (!cyclic_order_ok(c, params(q), 0.5 * cfg.min_gap_ratio * c.length())) {
      // The closest points fold over (a small slice far from the given
      // points): keep the slice's own corners, turned to lie nearest them.
      std::array<BoundaryPoint, 4> given;
      for (int j = 0; j < 4; ++j) given[size_t(j)].xyz = (*cfg.first_corners)[size_t(j)];
      q = best_shift(corners[0].p, given);
      out.rule[0] = "inherited-turn";
    }
    out.raw[0] = out.matched[0] = q;
  } else {
    auto p = corners[0].p;
    if (cfg.long_side_first) {
      const auto& c = curves[0];
      const double even = arc_between(c, p[0].s, p[1].s) + arc_between(c, p[2].s, p[3].s);
      if (even < c.length() - even) p = shifted(p, 1);
    }
    out.raw[0] = out.matched[0] = p;
    out.rule[0] = corners[0].rule;
  }
  for (size_t i = 1; i < N; ++i) {
    const auto& c = curves[i];
    const auto& prev = out.matched[i - 1];
    out.raw[i] = best_shift(corners[i].p, prev);
    bool done = false;
    // Round slices have no corners of their own; elongated ones whose box
    // corners folded only have the arc-length spread, which on a thin lens
    // puts two corners mid-side (a diamond that shears every cell). Both
    // follow the previous slice instead. (Box corners that hold are kept: on
    // a CAD block's rectangular sections they are the section's corners.)
    if (corners[i].lambda < cfg.epsilon || corners[i].rule == "arc-spread") {
      std::array<BoundaryPoint, 4> q;
      for (int j = 0; j < 4; ++j) q[size_t(j)] = closest_point_3d(c, prev[size_t(j)].xyz);
      if (cyclic_order_ok(c, params(q), cfg.min_gap_ratio * c.length())) {
        out.matched[i] = q;
        out.rule[i] = "matched-previous";
        done = true;
      }
    }
    if (!done) {
      out.matched[i] = out.raw[i];
      out.rule[i] = corners[i].rule;
    }
  }

  // SVDSA.
  out.smoothed = out.matched;
  if (N >= 3 && cfg.smoothing_rounds > 0) {
    const int n = int(N);
    const int p = std::min(3, n - 1);
    const std::vector<double> t = clamped_knots(n, p);
    std::vector<double> greville(N);
    for (int i = 0; i < n; ++i) {
      double g = 0;
      for (int k = 1; k <= p; ++k) g += t[size_t(i + k)];
      greville[size_t(i)] = g / p;
    }
    for (int round = 0; round < cfg.smoothing_rounds; ++round) {
      auto next = out.smoothed;
      for (int j = 0; j < 4; ++j) {
        std::vector<Vec3> P(N);
        for (size_t i = 0; i < N; ++i) P[i] = out.smoothed[i][size_t(j)].xyz;
        for (int i = 1; i + 1 < n; ++i)
        {
          const BoundaryCurve& c = curves[size_t(i)];
          // SVDSA moves a corner little per round: search a window around its edge.
          next[size_t(i)][size_t(j)] = closest_point_3d_near(c, de_boor(P, t, p, greville[size_t(i)]),
                                                             out.smoothed[size_t(i)][size_t(j)].edge,
                                                             std::max(8, c.size() / 8));
        }
      }
      for (int i = 1; i + 1 < n; ++i) {
        const auto& c = curves[size_t(i)];
        if (cyclic_order_ok(c, params(next[size_t(i)]), cfg.min_gap_ratio * c.length()))
          out.smoothed[size_t(i)] = next[size_t(i)];
        else
          ++out.order_rejections;
      }
    }
  }
  out.total_variation_before = chains_total_variation(out.matched);
  out.total_variation_after = chains_total_variation(out.smoothed);
  out.roughness_before = chains_roughness(out.matched);
  out.roughness_after = chains_roughness(out.smoothed);
  return out;
}

}  // namespace hexsweep
