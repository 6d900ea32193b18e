// `hexsweep check FILE [--json OUT] [--html PAGE] [-s SURFACE]`: quality and structure of a hex mesh made by
// any tool (.mesh, .vtk, .vtu): Verdict scaled Jacobian (min, mean, histogram,
// inverted elements) and the base complex (blocks, singular edges, curves and
// nodes). Spline files (.xml .mfem .txt .h5) go to check_spline_file().
// Exit codes: 5 (quality_failure) when any hex has scaled Jacobian <= 0;
// otherwise the code of a base-complex failure (2: non-conforming mesh,
// 4: a block that is not a structured cuboid); 0 when all is well. The report
// is printed (and written) in every one of these cases before exiting.
// --html writes the report page shared with `run` (lib/report/report_html.h).
#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "check_page.h"
#include "commands.h"
#include "io/volume_mesh_io.h"
#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "quality/compute_base_complex.h"
#include "quality/scaled_jacobian.h"
#include "quality/trilinear_jacobian.h"
#include "report/report_blocks.h"
#include "report/report_html.h"
#include "report/report_pictures.h"
#include "report/run_report.h"

namespace hexsweep::cli {

namespace {

std::string lower_extension(const std::string& path) {
  const auto dot = path.find_last_of('.');
  const auto slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

std::string fmt(double v, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string hex_format_name(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".mesh") return "MEDIT hex mesh";
  if (ext == ".vtu") return "VTK XML unstructured grid";
  if (ext == ".vtk") return "legacy VTK hex mesh";
  return "hex mesh";
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void check_hex_file(const std::string& path, const CheckOutputs& outputs) {
  const std::string& json_out = outputs.json;
  const auto t_start = std::chrono::steady_clock::now();
  const HexMesh mesh = read_hex_mesh(path);
  const double read_seconds = seconds_since(t_start);
  const auto t_quality = std::chrono::steady_clock::now();
  const Eigen::VectorXd sj = scaled_jacobians(mesh);
  const QualitySummary q = summarize_quality(sj);
  const double quality_seconds = seconds_since(t_quality);
  RunReport rep;
  rep.command = "check";
  rep.checked_file = path;
  rep.checked_format = hex_format_name(path);
  rep.tool_version = HEXSWEEP_VERSION;
  rep.command_line = outputs.command_line;
  HexReport hx;
  hx.elements = mesh.H.rows();
  hx.scaled_jacobian.min = q.min;
  hx.scaled_jacobian.mean = q.mean;
  hx.scaled_jacobian.histogram.edges = q.bin_edges;
  hx.scaled_jacobian.histogram.counts.assign(q.histogram.begin(), q.histogram.end());
  hx.inverted = q.inverted;
  for (int h : q.worst)
    if (sj[h] <= 0) hx.inverted_ids.push_back(h);
  const std::vector<int> folded = hexes_folded_inside(mesh, sj);
  hx.folded_inside = (long long)folded.size();
  for (size_t k = 0; k < folded.size() && k < 20; ++k) hx.folded_inside_ids.push_back(folded[k]);
  rep.hex = hx;
  Eigen::VectorXi hex_block;
  std::vector<std::array<int, 2>> singular;
  const auto t_bc = std::chrono::steady_clock::now();

  nlohmann::json j;
  j["file"] = path;
  j["hexes"] = mesh.H.rows();
  j["vertices"] = mesh.V.rows();
  nlohmann::json& js = j["scaled_jacobian"];
  js["definition"] =
      "Verdict hex scaled Jacobian (vtkMeshQuality HexScaledJacobian); <= 0 inverted or degenerate";
  js["min"] = q.min;
  js["mean"] = q.mean;
  js["inverted"] = q.inverted;
  js["histogram"] = {{"bin_edges", q.bin_edges}, {"counts", q.histogram}};
  js["worst"] = nlohmann::json::array();
  for (int h : q.worst) js["worst"].push_back({{"hex", h}, {"value", sj[h]}});
  j["folded_inside"] = {{"definition",
                         "valid at the 8 corners, but the trilinear det J is not proven positive inside (a "
                         "non-positive one of its 27 Bernstein coefficients)"},
                        {"count", folded.size()},
                        {"first", hx.folded_inside_ids}};

  std::ostringstream out;
  out << "file: " << path << "\n";
  out << "elements: " << mesh.H.rows() << " hexes, " << mesh.V.rows() << " vertices\n";
  out << "scaled Jacobian (Verdict): min " << fmt(q.min) << ", mean " << fmt(q.mean) << "\n";
  for (size_t b = 0; b < q.histogram.size(); ++b)
    out << "  " << (b == 0 ? "[" : "(") << fmt(q.bin_edges[b], 1) << ", " << fmt(q.bin_edges[b + 1], 1)
        << "]  " << q.histogram[b] << "\n";
  out << "inverted or degenerate (scaled Jacobian <= 0): " << q.inverted;
  if (q.inverted > 0) {
    out << "; worst:";
    for (int h : q.worst)
      if (sj[h] <= 0) out << " " << h << " (" << fmt(sj[h]) << ")";
  }
  out << "\n";
  out << "valid at the corners but not proven valid inside (trilinear det J): " << folded.size();
  if (!folded.empty()) {
    out << "; first:";
    for (long long h : hx.folded_inside_ids) out << " " << h;
  }
  out << "\n";

  std::unique_ptr<Error> failure;
  try {
    const BaseComplex bc = compute_base_complex(mesh);
    std::map<int, int> interior, boundary;
    std::set<int> interior_curves, boundary_curves;
    for (size_t s = 0; s < bc.singular_edges.size(); ++s) {
      const bool on_boundary = bc.singular_edge_boundary[s] != 0;
      ++(on_boundary ? boundary : interior)[bc.singular_edge_valence[s]];
      (on_boundary ? boundary_curves : interior_curves).insert(bc.singular_edge_curve[s]);
    }
    auto total = [](const std::map<int, int>& m) {
      int n = 0;
      for (const auto& kv : m) n += kv.second;
      return n;
    };
    auto by_valence = [](const std::map<int, int>& m) {
      std::string s;
      for (const auto& kv : m)
        s += (s.empty() ? "" : ", ") + std::string("valence ") + std::to_string(kv.first) + ": " +
             std::to_string(kv.second);
      return s.empty() ? std::string() : " (" + s + ")";
    };
    nlohmann::json& jb = j["base_complex"];
    jb["blocks"] = bc.blocks.size();
    jb["block_sizes"] = nlohmann::json::array();
    for (const auto& b : bc.blocks) jb["block_sizes"].push_back({b.a, b.b, b.c});
    jb["singular_edges"] = bc.singular_edges.size();
    nlohmann::json vi = nlohmann::json::object(), vb = nlohmann::json::object();
    for (const auto& kv : interior) vi[std::to_string(kv.first)] = kv.second;
    for (const auto& kv : boundary) vb[std::to_string(kv.first)] = kv.second;
    jb["interior_singular_edges"] = {
        {"count", total(interior)}, {"by_valence", vi}, {"curves", interior_curves.size()}};
    jb["boundary_singular_edges"] = {
        {"count", total(boundary)}, {"by_valence", vb}, {"curves", boundary_curves.size()}};
    jb["singular_curves"] = bc.singular_curves;
    jb["singular_nodes"] = bc.singular_nodes.size();
    jb["seam_sheets"] = bc.seam_sheets;
    jb["definition"] = "docs/base-complex.md";
    BaseComplexReport br;
    br.components = int(bc.blocks.size());
    br.singular_edges = int(bc.singular_edges.size());
    br.singular_curves = bc.singular_curves;
    br.singular_nodes = int(bc.singular_nodes.size());
    br.blocks = block_entries(bc, sj);
    rep.base_complex = br;
    hex_block = bc.hex_block;
    singular = bc.singular_edges;

    out << "base complex: " << bc.blocks.size() << " blocks";
    if (bc.seam_sheets > 0) out << " (" << bc.seam_sheets << " seam sheets cut closed rings)";
    out << "\n";
    out << "  interior singular edges (valence != 4): " << total(interior) << by_valence(interior) << " in "
        << interior_curves.size() << " curves\n";
    out << "  boundary singular edges (valence != 2): " << total(boundary) << by_valence(boundary) << " in "
        << boundary_curves.size() << " curves\n";
    out << "  singular curves: " << bc.singular_curves << ", singular nodes: " << bc.singular_nodes.size()
        << "\n";
    const size_t shown = std::min<size_t>(bc.blocks.size(), 20);
    for (size_t b = 0; b < shown; ++b)
      out << "  block " << b << ": " << bc.blocks[b].a << " x " << bc.blocks[b].b << " x " << bc.blocks[b].c
          << " hexes\n";
    if (shown < bc.blocks.size()) out << "  ... (" << bc.blocks.size() - shown << " more blocks)\n";
  } catch (const Error& e) {
    failure = std::make_unique<Error>(e.code(), e.what());
    j["base_complex"] = {{"error", e.what()}};
    out << "base complex: not computed: " << e.what() << "\n";
    rep.warnings.push_back(std::string("base complex not computed: ") + e.what());
  }
  const double base_complex_seconds = seconds_since(t_bc);

  ExitCode code = ExitCode::success;
  if (q.inverted > 0)
    code = ExitCode::quality_failure;
  else if (failure)
    code = failure->code();
  j["exit_code"] = int(code);
  out << "exit code: " << int(code)
      << (code == ExitCode::quality_failure ? " (inverted or degenerate hexes)"
          : code == ExitCode::success       ? " (valid)"
                                            : " (base complex failed)")
      << "\n";
  std::cout << out.str() << std::flush;
  if (!json_out.empty()) write_file_atomically(json_out, [&](std::ostream& os) { os << j.dump(2) << "\n"; });
  if (!outputs.html.empty()) {
    const auto t_report = std::chrono::steady_clock::now();
    const ReportPictures pictures = report_pictures_from_hex(mesh, hex_block, singular, sj);
    rep.timings_s = {{"read", read_seconds},
                     {"quality", quality_seconds},
                     {"base complex", base_complex_seconds},
                     {"report", seconds_since(t_report)}};
    write_check_page(outputs.html, rep, pictures, t_start, t_report);
  }
  if (code == ExitCode::quality_failure)
    throw QualityError(path + ": " + std::to_string(q.inverted) + " hexes with scaled Jacobian <= 0");
  if (failure) throw Error(failure->code(), failure->what());
}

}  // namespace

void add_check_command(CLI::App& app, Runner& run, const GlobalOptions& global) {
  auto* cmd = app.add_subcommand(
      "check",
      "Quality (Verdict scaled Jacobian) and base complex of a hex mesh (.mesh .vtk .vtu), or a spline file");
  auto input = std::make_shared<std::string>();
  auto outputs = std::make_shared<CheckOutputs>();
  cmd->add_option("FILE", *input, "Hex mesh (.mesh .vtk .vtu) or spline file (.xml .mfem .txt .h5)")
      ->required();
  cmd->add_option("--json", outputs->json, "Also write the report as JSON");
  cmd->add_option("--html", outputs->html,
                  "Also write the report page (self-contained HTML with a 3D view; docs/report-html.md)");
  cmd->add_option(
      "-s,--surface", outputs->surface,
      "Spline files: surface (.off .obj .ply .stl) to measure the outer faces' deviation against");
  cmd->callback([&run, &global, input, outputs] {
    run = [&global, input, outputs] {
      outputs->command_line = global.argv;
      const std::string ext = lower_extension(*input);
      if (ext == ".xml" || ext == ".mfem" || ext == ".txt" || ext == ".h5")
        check_spline_file(*input, *outputs);
      else {
        if (!outputs->surface.empty())
          throw ConfigError("-s/--surface applies to spline files only (" + *input + " is a hex mesh)");
        check_hex_file(*input, *outputs);
      }
    };
  });
}

}  // namespace hexsweep::cli
