// bench_hexmesh [CELLS_ACROSS] [SLICES]: the built-in twisted U-tube from
// surface to optimised hex mesh through run_hexmesh_pipeline (issue 5 target:
// about 50k hexes in under 10 s on 2 cores). Prints hex count, quality,
// fidelity, per-stage wall times and peak resident memory.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "field/selectors.h"
#include "report/run_report.h"
#include "shapes/procedural.h"
#include "sweep/hexmesh_pipeline.h"

using namespace hexsweep;

int main(int argc, char** argv) {
  HexmeshPipelineConfig config;
  config.cells_across = argc > 1 ? std::atof(argv[1]) : 16.5;
  config.sweep.slices = argc > 2 ? std::atoi(argv[2]) : 200;
  // The two leg ends of the U lie in y = 0 (x < 0: min, x > 0: max).
  Selector lo, hi;
  lo.kind = hi.kind = Selector::Kind::all;
  lo.children = {halfspace_selector({0, 1, 0}, 1e-3), halfspace_selector({1, 0, 0}, 0)};
  hi.children = {halfspace_selector({0, 1, 0}, 1e-3), halfspace_selector({-1, 0, 0}, 0)};
  config.sweep.min = {lo};
  config.sweep.max = {hi};
  const auto t0 = std::chrono::steady_clock::now();
  const HexmeshPipelineResult r = run_hexmesh_pipeline(shapes::twisted_u_tube(), "twisted U-tube", config);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const HexStageResult& h = r.hex;
  std::printf("twisted U-tube: %ld tets, %zu slices, layout %dx%d+%d, %ld hexes (%d layers)\n", long(r.tets.T.rows()),
              r.levels.size(), r.layout_stats.resolution.n_u, r.layout_stats.resolution.n_v,
              r.layout_stats.resolution.n_ring, long(h.mesh.H.rows()), h.sweep.n_w);
  std::printf("scaled Jacobian min %.4f mean %.4f (assembled %.4f / %.4f), inverted %d, blocks %zu\n", h.quality.min,
              h.quality.mean, h.optimization.initial_min_quality, h.optimization.initial_mean_quality,
              h.quality.inverted, h.base_complex.blocks.size());
  std::printf("volume error %.3f%%, input->hex %.4f%% of diagonal, hex->input %.2e\n", 100 * h.fidelity.volume_error,
              100 * h.fidelity.input_to_hex, h.fidelity.hex_to_input);
  for (const auto& t : r.times) std::printf("  %-15s %7.3f s\n", t.stage.c_str(), t.seconds);
  std::printf("total %.3f s (wall %.3f s), peak RSS %.1f MB\n", r.total_seconds(), wall, peak_memory_mb());
  return 0;
}
