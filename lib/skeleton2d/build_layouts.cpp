#include "skeleton2d/build_layouts.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <array>
#include <mutex>

#include "mesh/error.h"

namespace hexsweep {
namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

std::string slice_name(const SliceComponent& s) {
  return "slice " + std::to_string(s.level) + " (component " + std::to_string(s.component) + ")";
}

// Runs f(i) for i in [0, n) in parallel; rethrows the first error (lowest index).
template <class F>
void parallel_each(size_t n, const std::vector<SliceComponent>& slices, F f) {
  std::vector<std::exception_ptr> err(n);
  tbb::parallel_for(size_t(0), n, [&](size_t i) {
    try {
      f(i);
    } catch (...) {
      err[i] = std::current_exception();
    }
  });
  for (size_t i = 0; i < n; ++i)
    if (err[i]) {
      try {
        std::rethrow_exception(err[i]);
      } catch (const Error& e) {
        if (e.code() == ExitCode::unsupported_topology) throw TopologyError(slice_name(slices[i]) + ": " + e.what());
        throw;
      }
    }
}

}  // namespace

double slice_area(const SliceComponent& s) {
  double A = 0;
  for (int f = 0; f < s.F.rows(); ++f) {
    const Vec3 a = s.V.row(s.F(f, 0)), b = s.V.row(s.F(f, 1)), c = s.V.row(s.F(f, 2));
    A += 0.5 * (b - a).cross(c - a).norm();
  }
  return A;
}

double median_slice_area(const std::vector<SliceComponent>& slices) {
  std::vector<double> all, kept;
  for (const auto& s : slices) all.push_back(slice_area(s));
  if (all.empty()) return 0;
  const double largest = *std::max_element(all.begin(), all.end());
  for (double a : all)
    if (a >= 1e-6 * largest) kept.push_back(a);
  return median(kept);
}

bool can_leave_out(const std::vector<char>& failed) {
  size_t count = 0, run = 0, longest = 0;
  for (char f : failed) {
    run = f ? run + 1 : 0;
    longest = std::max(longest, run);
    count += f != 0;
  }
  return count < failed.size() && count <= failed.size() / 10 && longest <= 3;
}

LayoutResolution choose_layout_resolution(const std::vector<SliceComponent>& slices, double h) {
  std::vector<double> as, bs, areas;
  for (const auto& s : slices) {
    if (s.boundary_loops.empty()) continue;
    double P = 0;
    const double A = slice_area(s);
    const auto& loop = s.boundary_loops[0];
    for (size_t i = 0; i < loop.size(); ++i)
      P += (s.V.row(loop[(i + 1) % loop.size()]) - s.V.row(loop[i])).norm();
    const double disc = P * P / 16 - A;
    const double r = disc > 0 ? std::sqrt(disc) : 0;
    as.push_back(P / 4 + r);
    bs.push_back(P / 4 - r);
    areas.push_back(A);
  }
  if (as.empty()) throw TopologyError("layout resolution: no slices");
  const double a = median(as), b = median(bs);
  if (h <= 0) h = std::sqrt(median(areas)) / 8;
  if (!(h > 0)) throw TopologyError("layout resolution: slices have no area");
  const double d = b / 6;
  LayoutResolution res;
  res.n_u = std::max(1, int(std::lround((a - d) / h)));
  res.n_v = std::max(1, int(std::lround((b - d) / h)));
  res.n_ring = std::max(1, int(std::lround(d / h)));
  if (res.n_v > res.n_u) std::swap(res.n_u, res.n_v);
  return res;
}

std::array<double, 4> side_lengths_3d(const BoundaryCurve& curve, const std::array<BoundaryPoint, 4>& p) {
  std::array<double, 4> out{};
  const int n = curve.size();
  for (int c = 0; c < 4; ++c) {
    const BoundaryPoint& a = p[size_t(c)];
    const BoundaryPoint& b = p[size_t((c + 1) % 4)];
    const double len = arc_between(curve, a.s, b.s);
    Vec3 last = a.xyz;
    double sum = 0;
    // Loop vertices strictly after a (CCW) and before b.
    for (int k = 1; k <= n; ++k) {
      const int i = (a.edge + k) % n;
      double d = curve.arc(i) - a.s;
      if (d < 0) d += curve.length();
      if (d >= len) break;
      const Vec3 x = curve.xyz.row(i).transpose();
      sum += (x - last).norm();
      last = x;
    }
    out[size_t(c)] = sum + (b.xyz - last).norm();
  }
  return out;
}

LayoutResolution resolution_from_corners(const std::vector<BoundaryCurve>& curves,
                                         const std::vector<std::array<BoundaryPoint, 4>>& corners, double h) {
  std::vector<double> su, sv;
  for (size_t i = 0; i < curves.size() && i < corners.size(); ++i) {
    const std::array<double, 4> l = side_lengths_3d(curves[i], corners[i]);
    su.push_back(0.5 * (l[0] + l[2]));
    sv.push_back(0.5 * (l[1] + l[3]));
  }
  if (su.empty() || !(h > 0)) throw TopologyError("layout resolution: no slices or no cell size");
  const double a = median(su), b = median(sv), d = std::min(a, b) / 6;
  LayoutResolution res;
  res.n_u = std::max(1, int(std::lround((a - d) / h)));
  res.n_v = std::max(1, int(std::lround((b - d) / h)));
  res.n_ring = std::max(1, int(std::lround(d / h)));
  return res;
}

SweepCorners match_sweep_corners(const std::vector<SliceComponent>& sweep, const LayoutConfig& cfg) {
  if (sweep.empty()) throw TopologyError("build_layouts: no slices");
  if (!(cfg.chains.epsilon > 0)) throw ConfigError("corner matching epsilon must be > 0");
  const size_t N = sweep.size();
  SweepCorners out;
  LayoutStats& st = out.stats;
  std::vector<BoundaryCurve>& curves = out.curves;

  auto t0 = std::chrono::steady_clock::now();
  curves.resize(N);
  st.corners.resize(N);
  if (cfg.keep_diagnostics) st.medial.resize(N);
  CornerConfig ccfg = cfg.corners;
  ccfg.epsilon = cfg.chains.epsilon;
  parallel_each(N, sweep, [&](size_t i) {
    curves[i] = boundary_curve(sweep[i]);
    st.corners[i] = extract_corners(curves[i], ccfg, cfg.keep_diagnostics ? &st.medial[i] : nullptr);
  });
  st.seconds_corners = seconds_since(t0);

  t0 = std::chrono::steady_clock::now();
  ChainConfig chcfg = cfg.chains;
  // The long pair of sides gets n_u cells: with a given resolution, the pair
  // its n_u >= n_v says; automatically, always.
  const LayoutResolution& given = cfg.resolution;
  chcfg.long_side_first = (given.n_u <= 0 || given.n_v <= 0) || given.n_u >= given.n_v;
  st.chains = match_corner_chains(curves, st.corners, chcfg);
  st.seconds_matching = seconds_since(t0);
  return out;
}

double sweep_cell_size(const std::vector<SliceComponent>& sweep, const LayoutConfig& cfg) {
  if (cfg.target_edge > 0) return cfg.target_edge;
  return std::sqrt(median_slice_area(sweep)) / 8;
}

LayoutResolution sweep_resolution(const std::vector<SliceComponent>& sweep, const SweepCorners& corners,
                                  const LayoutConfig& cfg) {
  if (cfg.resolution.n_u > 0 && cfg.resolution.n_v > 0 && cfg.resolution.n_ring > 0) return cfg.resolution;
  LayoutResolution res = resolution_from_corners(corners.curves, corners.stats.chains.smoothed, sweep_cell_size(sweep, cfg));
  if (cfg.override_u > 0) res.n_u = cfg.override_u;
  if (cfg.override_v > 0) {
    res.n_ring = std::max(1, int(std::lround(double(res.n_ring) * cfg.override_v / std::max(1, res.n_v))));
    res.n_v = cfg.override_v;
  }
  return res;
}

std::vector<SliceLayout> build_layouts(const std::vector<SliceComponent>& sweep, const LayoutConfig& cfg,
                                       LayoutStats* stats) {
  SweepCorners corners = match_sweep_corners(sweep, cfg);
  const LayoutResolution res = sweep_resolution(sweep, corners, cfg);
  std::vector<SliceLayout> layouts = layouts_from_corners(sweep, corners, res, cfg);
  if (stats) *stats = std::move(corners.stats);
  return layouts;
}

std::vector<SliceLayout> layouts_from_corners(const std::vector<SliceComponent>& sweep, SweepCorners& corners,
                                              const LayoutResolution& res, const LayoutConfig& cfg) {
  const size_t N = sweep.size();
  if (corners.curves.size() != N) throw InternalError("layouts_from_corners: corners of another sweep");
  LayoutStats& st = corners.stats;
  const std::vector<BoundaryCurve>& curves = corners.curves;
  st.resolution = res;
  auto t0 = std::chrono::steady_clock::now();

  std::vector<SliceLayout> layouts(N);
  st.slices.resize(N);
  std::vector<std::string> failure(N);
  parallel_each(N, sweep, [&](size_t i) {
    try {
      layouts[i] = five_patch_layout(sweep[i], curves[i], st.chains.smoothed[i], res, cfg.patches, &st.slices[i]);
    } catch (const TopologyError& e) {
      if (!cfg.drop_failed_slices) throw;
      failure[i] = e.what();
      return;
    }
    layouts[i].lambda = st.corners[i].lambda;
    layouts[i].corner_rule = st.chains.rule[i];
  });
  // Carrying layouts between neighbours (transport_layout.h).
  auto carry = [&](size_t to, size_t from) {
    try {
      SliceLayoutInfo info;
      SliceLayout L = transport_layout(layouts[from], sweep[to], curves[to], st.chains.smoothed[to], cfg.patches, &info);
      L.corner_rule = st.chains.rule[to];
      layouts[to] = std::move(L);
      info.inner = InnerStructure{};
      st.slices[to] = std::move(info);
      ++st.transported;
      return true;
    } catch (const TopologyError&) {
      return false;
    }
  };
  if (cfg.mode == LayoutConfig::Mode::transported) {
    // From the successful slice nearest the middle outwards; a failed carry
    // keeps the slice's own layout (if it has one) and restarts from it.
    size_t start = N;
    for (size_t d = 0; d < N && start == N; ++d)
      for (size_t i : {N / 2 - std::min(N / 2, d), std::min(N - 1, N / 2 + d)})
        if (failure[i].empty()) {
          start = i;
          break;
        }
    if (start < N) {
      for (size_t i = start + 1; i < N; ++i)
        if ((failure[i - 1].empty()) && carry(i, i - 1)) failure[i].clear();
      for (size_t i = start; i-- > 0;)
        if ((failure[i + 1].empty()) && carry(i, i + 1)) failure[i].clear();
    }
  } else {
    // Repair: a failed slice next to a good one gets that one carried onto it,
    // growing from both sides until nothing changes.
    for (bool changed = true; changed;) {
      changed = false;
      for (size_t i = 0; i < N; ++i) {
        if (failure[i].empty()) continue;
        for (size_t j : {i - 1, i + 1}) {
          if (j >= N || !failure[j].empty()) continue;
          if (carry(i, j)) {
            failure[i].clear();
            st.repaired.push_back(sweep[i].level);
            changed = true;
            break;
          }
        }
      }
    }
  }
  std::vector<char> lowered(N, 0);
  for (size_t i = 0; i < N; ++i) lowered[i] = failure[i].empty() && layouts[i].contour_lowered;
  {
    std::vector<char> failed_slice(N, 0);
    size_t failed = 0, first = N;
    for (size_t i = 0; i < N; ++i)
      if (!failure[i].empty()) {
        failed_slice[i] = 1;
        ++failed;
        first = std::min(first, i);
      }
    if (failed > 0 && !can_leave_out(failed_slice))
      throw TopologyError(slice_name(sweep[first]) + ": " + failure[first] + " (" + std::to_string(failed) + " of " +
                          std::to_string(N) + " slice layouts failed, too many to leave out)");
    if (failed > 0) {
      std::vector<SliceLayout> kept;
      for (size_t i = 0; i < N; ++i) {
        if (failure[i].empty()) kept.push_back(std::move(layouts[i]));
        else st.dropped.push_back({sweep[i].level, failure[i]});
      }
      layouts = std::move(kept);
    }
  }
  st.seconds_layouts = seconds_since(t0);

  st.min_quad_area_uv = 1e300;
  for (size_t i = 0; i < N; ++i) {
    if (!failure[i].empty()) continue;
    const auto& r = st.chains.rule[i];
    st.two_ends += r == "two-ends";
    st.pca_box += r == "pca-box" || r == "arc-spread";
    st.matched_previous += r == "matched-previous";
    st.contour_lowered += lowered[i];
    st.folded_quads += st.slices[i].folded_quads;
    st.degenerate_quads_3d += st.slices[i].degenerate_quads_3d;
    st.flipped_map_triangles += st.slices[i].flipped_map_triangles;
    st.min_quad_area_uv = std::min(st.min_quad_area_uv, st.slices[i].min_quad_area_uv);
  }
  if (!cfg.keep_diagnostics) {
    for (auto& s : st.slices) s.inner = InnerStructure{};
  }
  return layouts;
}

}  // namespace hexsweep
