// `hexsweep run [INPUT] [-c CONFIG] [-o OUTDIR] [--resolution U,V,W] [--degree P]
// [--slices N]`: the whole pipeline (lib/pipeline/run_pipeline.h). Without INPUT
// it runs the built-in twisted U-tube into ./hexsweep-out/. Exit 0 when every hex
// is valid and every patch certified, 5 (quality_failure) when the files were
// written but the report shows inverted hexes or uncertified patches.
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "hexmesh_options.h"
#include "mesh/error.h"
#include "number_validators.h"
#include "pipeline/run_pipeline.h"

namespace hexsweep::cli {
namespace {

void print_summary(const RunResult& r, const std::string& outdir) {
  const RunReport& rep = r.report;
  std::ostringstream s;
  s << std::setprecision(4);
  if (rep.hex && rep.base_complex)
    s << "hex mesh: " << rep.hex->elements << " hexes, " << rep.base_complex->components << " blocks, scaled Jacobian min "
      << rep.hex->scaled_jacobian.min << " mean " << rep.hex->scaled_jacobian.mean << ", inverted " << rep.hex->inverted
      << "\n";
  if (rep.patches) {
    s << "patches: " << certified_patch_count(*rep.patches) << "/" << rep.patches->count
      << " certified det J > 0 (degree " << rep.patches->degree;
    int lowest = rep.patches->degree;
    for (const PatchEntry& e : rep.patches->per_patch)
      for (int d : e.degree) lowest = std::min(lowest, d);
    if (lowest < rep.patches->degree) s << ", lowered to " << lowest << " in some directions, see report.json";
    s << "), scaled Jacobian min "
      << rep.patches->jacobian.scaled_min << " mean " << rep.patches->jacobian.scaled_mean;
    if (rep.patches->surface_deviation)
      s << ", surface deviation max " << 100 * rep.patches->surface_deviation->max_rel << "% rms "
        << 100 * rep.patches->surface_deviation->rms_rel << "% of diagonal";
    s << "\n";
  }
  s << "times:";
  for (const auto& t : rep.timings_s) s << " " << t.first << " " << std::setprecision(3) << t.second << "s";
  if (rep.total_s) s << ", total " << *rep.total_s << "s";
  if (rep.peak_memory_mb) s << ", peak memory " << std::setprecision(4) << *rep.peak_memory_mb << " MB";
  s << "\nwrote " << r.files.size() << " files to " << outdir << "/ (open report.html)\n";
  std::cout << s.str() << std::flush;
}

}  // namespace

void add_run_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto opts = std::make_shared<RunConfig>();
  auto* cmd = app.add_subcommand("run", "Whole pipeline: surface -> hex mesh -> certified spline patches -> IGA files");
  add_hexmesh_options(cmd, *opts);
  cmd->add_option("-o,--output", opts->output_dir, "Output folder (default ./hexsweep-out)");
  cmd->add_option("--degree", opts->degree, "Spline degree per direction (default 3)")->check(CLI::Range(1, 6));
  cmd->add_option("--spans", opts->spans, "Knot spans per edge class (0: from the block resolution)")
      ->check(non_negative_number);
  cmd->callback([opts, &run, &global] {
    run = [opts, &global] {
      auto say = [&global](const std::string& line) {
        if (!global.quiet) std::cerr << "hexsweep: " << line << "\n";
      };
      opts->command_line = global.argv;
      const RunResult r = run_pipeline(*opts, say);
      if (!global.quiet) print_summary(r, opts->output_dir);
      if (!r.quality_ok)
        throw QualityError(r.quality_problem + "; the files were written, see " + opts->output_dir + "/report.html");
    };
  });
}

}  // namespace hexsweep::cli
