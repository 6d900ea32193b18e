// bench_robust_shapes [OUTDIR] [--defaults] [--only NAME] [--branching | --cuts]: the procedural shapes of
// the robust sweep core (shapes/swept_solid.h; issue 12), or with --branching those of the generalized sweep
// (splits and merges; issue 13), or with --cuts those of sweeps closed across cuts (issue 15), through the
// whole `hexsweep run` pipeline, each with the config a user would write (flat end face to flat end face, tip
// to tip). Writes OUTDIR/NAME.off and OUTDIR/NAME.json (so the CLI can rerun them), the run into
// OUTDIR/NAME/, and prints one table row per shape from its report: hexes, inverted, scaled Jacobian min /
// mean, hex aspect ratio, volume error, input->hex distance, patches certified, end styles, time. --defaults
// also runs each without a config (the automatic constraint search).
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/write_surface.h"
#include "mesh/error.h"
#include "pipeline/run_pipeline.h"
#include "shapes/robust_shapes.h"

using namespace hexsweep;

int main(int argc, char** argv) {
  const std::string dir = argc > 1 && argv[1][0] != '-' ? argv[1] : "robust-shapes";
  bool defaults = false;
  std::string only;  // --only NAME: just that shape
  bool branching = false, cuts = false;
  for (int i = 1; i < argc; ++i) {
    defaults = defaults || std::string(argv[i]) == "--defaults";
    branching = branching || std::string(argv[i]) == "--branching";
    cuts = cuts || std::string(argv[i]) == "--cuts";
    if (std::string(argv[i]) == "--only" && i + 1 < argc) only = argv[++i];
  }
  std::filesystem::create_directories(dir);
  std::printf(
      "| shape | config | exit | hexes | inverted | SJ min / mean | aspect mean / max | shear mean / max "
      "(deg) | volume error %% | input->hex %% | patches | ends | time s |\n");
  std::printf("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n");
  const std::vector<shapes::RobustShape> list = cuts        ? shapes::cut_shapes()
                                                : branching ? shapes::branching_shapes()
                                                            : shapes::robust_shapes();
  for (const shapes::RobustShape& s : list) {
    if (!only.empty() && s.name != only) continue;
    const std::string off = dir + "/" + s.name + ".off", json = dir + "/" + s.name + ".json";
    write_surface(off, s.surface);
    std::ofstream(json) << s.config_json << "\n";
    for (int pass = 0; pass < (defaults ? 2 : 1); ++pass) {
      RunConfig rc;
      rc.input = off;
      rc.config_file = pass == 0 ? json : "";
      rc.output_dir = dir + "/" + s.name + (pass == 0 ? "" : "-auto");
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const RunResult r = run_pipeline(rc, [](const std::string&) {});
        const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const HexReport& h = *r.report.hex;
        std::string ends;
        for (const auto& e : h.ends) ends += (ends.empty() ? "" : ", ") + e.end + " " + e.style;
        std::printf(
            "| %s | %s | %d | %lld | %lld | %.3f / %.3f | %.2f / %.2f | %.1f / %.1f | %.2f | %.2f | %d / %d "
            "| %s | %.1f |\n",
            s.name.c_str(), pass == 0 ? "config" : "automatic", r.quality_ok ? 0 : 5, h.elements, h.inverted,
            h.scaled_jacobian.min, h.scaled_jacobian.mean, h.shape ? h.shape->aspect_ratio_mean : 0.0,
            h.shape ? h.shape->aspect_ratio_max : 0.0, h.shape ? h.shape->sweep_shear_mean_deg : 0.0,
            h.shape ? h.shape->sweep_shear_max_deg : 0.0, 100 * h.volume_error.value_or(0),
            100 * h.input_to_hex.value_or(0), r.report.patches ? certified_patch_count(*r.report.patches) : 0,
            r.report.patches ? r.report.patches->count : 0, ends.c_str(), secs);
      } catch (const Error& e) {
        std::printf("| %s | %s | %d | — | — | — | — | — | — | — | — | %s | — |\n", s.name.c_str(),
                    pass == 0 ? "config" : "automatic", int(e.code()), e.what());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
