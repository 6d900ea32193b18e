// Corners + matching + SVDSA + five-patch layouts for 300 slices of a
// bunny-sized model, with 1 and 2 TBB threads (issue 4: < 5 s).
//
//   bench_skeleton2d [MODEL.off] [SLICES]
//   defaults: /work/shared/data/surfaces/bunny_igl.off, 300.
// Sweep: min = the lowest 2% of the height (the base), max = the top 30%
// (head and ears); the slices used are the first run of levels that are one
// disk each (the body and head below the ears), re-sampled to SLICES levels.
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>

#include "field/harmonic_field.h"
#include "io/read_surface.h"
#include "skeleton2d/build_layouts.h"
#include "slice/extract_slices.h"
#include "slice/flatten.h"
#include "tetra/tetrahedralize.h"

using namespace hexsweep;

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "/work/shared/data/surfaces/bunny_igl.off";
  const int N = argc > 2 ? std::atoi(argv[2]) : 300;
  try {
    SurfaceMesh s = read_surface(path);
    if (enclosed_volume(s) < 0) s.F.col(1).swap(s.F.col(2));
    TetrahedralizeConfig tc;
    const TetMesh tet = tetrahedralize(s, tc);
    const double y0 = s.V.col(1).minCoeff(), y1 = s.V.col(1).maxCoeff(), h = y1 - y0;
    std::vector<int> mn, mx;
    for (int v = 0; v < tet.V.rows(); ++v) {
      if (tet.vertex_surface_triangle(v) < 0) continue;
      if (tet.V(v, 1) <= y0 + 0.02 * h) mn.push_back(v);
      else if (tet.V(v, 1) >= y1 - 0.30 * h) mx.push_back(v);
    }
    const SweepField f = solve_harmonic(tet, mn, mx);
    // First run of single-disk levels.
    std::vector<LevelSet> probe = extract_level_sets(tet, f.u, 200);
    // The longest run of consecutive single-disk levels.
    double u_start = 0, u_stop = 0;
    {
      int best = 0, run = 0;
      double a = 0;
      for (const auto& l : probe) {
        const bool disk = l.components.size() == 1 && l.components[0].is_disk;
        if (!disk) {
          run = 0;
          continue;
        }
        if (run++ == 0) a = l.value;
        if (run > best) best = run, u_start = a, u_stop = l.value;
      }
      std::printf("levels (of 200):");
      for (const auto& l : probe) std::printf("%s", l.components.size() == 1 && l.components[0].is_disk ? "." : std::to_string(l.components.size()).c_str());
      std::printf("\n");
    }
    if (u_stop <= 0) {
      std::printf("%s: the first level is not a single disk\n", path.c_str());
      return 1;
    }
    std::vector<double> values;
    for (int k = 0; k < N; ++k) values.push_back(u_start + (u_stop - u_start) * (k + 0.5) / N);
    std::vector<LevelSet> levels = extract_level_sets(tet, f.u, values);
    flatten_level_sets(levels);
    std::vector<SliceComponent> sweep;
    for (auto& l : levels)
      if (l.components.size() == 1 && l.components[0].is_disk) sweep.push_back(l.components[0]);
    long tris = 0;
    for (const auto& c : sweep) tris += c.F.rows();
    std::printf("model %s: %ld tets, u in [%.3f, %.3f], %zu disk slices (%.0f triangles/slice)\n", path.c_str(),
                long(tet.T.rows()), u_start, u_stop, sweep.size(), double(tris) / std::max<size_t>(1, sweep.size()));
    std::vector<double> areas;
    for (const auto& c : sweep) {
      double a = 0;
      for (int t = 0; t < c.F.rows(); ++t)
        a += 0.5 * (c.V.row(c.F(t, 1)) - c.V.row(c.F(t, 0))).cross(c.V.row(c.F(t, 2)) - c.V.row(c.F(t, 0))).norm();
      areas.push_back(a);
    }
    std::nth_element(areas.begin(), areas.begin() + long(areas.size() / 2), areas.end());
    const double median_area = areas[areas.size() / 2];
    // Default resolution (sqrt(area) / 8) and the hex stage's finer one (sqrt(area) / 12).
    for (double across : {8.0, 12.0})
    for (int threads : {1, 2}) {
      tbb::global_control gc(tbb::global_control::max_allowed_parallelism, size_t(threads));
      LayoutStats st;
      LayoutConfig cfg;
      cfg.keep_diagnostics = false;
      cfg.target_edge = std::sqrt(median_area) / across;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t c0 = std::clock();
      const auto L = build_layouts(sweep, cfg, &st);
      const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
      const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      double convex = 1e300, sine = 1, sine0 = 1;
      int nonconvex = 0;
      for (const auto& si : st.slices) {
        convex = std::min(convex, si.min_corner_cross_uv);
        nonconvex += si.min_corner_cross_uv <= 0;
        sine = std::min(sine, si.min_corner_sine_uv);
        sine0 = std::min(sine0, si.min_corner_sine_before);
      }
      std::printf(
          "threads %d: %.2f s wall, %.2f s CPU (corners %.2f, matching+SVDSA %.2f, layouts %.2f) for %zu slices\n"
          "  resolution %d x %d ring %d; rules two-ends %d pca-box %d matched-previous %d; contour lowered %d\n"
          "  folded quads %d, degenerate 3D quads %d, flipped map triangles %d, min quad uv area %.3g\n"
          "  chain total variation %.4f -> %.4f, roughness %.4f -> %.4f, order rejections %d\n"
          "  min quad corner cross / area %.3f, slices with a non-convex quad %d, min corner sine %.3f (before smoothing %.3f)\n",
          threads, sec, cpu, st.seconds_corners, st.seconds_matching, st.seconds_layouts, L.size(), st.resolution.n_u,
          st.resolution.n_v, st.resolution.n_ring, st.two_ends, st.pca_box, st.matched_previous, st.contour_lowered,
          st.folded_quads, st.degenerate_quads_3d, st.flipped_map_triangles, st.min_quad_area_uv,
          st.chains.total_variation_before, st.chains.total_variation_after, st.chains.roughness_before,
          st.chains.roughness_after, st.chains.order_rejections, convex, nonconvex, sine, sine0);
    }
  } catch (const std::exception& e) {
    std::printf("error: %s\n", e.what());
    return 1;
  }
  return 0;
}
