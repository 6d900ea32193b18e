#pragma once
// report.html: one self-contained page (inline CSS, SVG and JS, three.js
// inlined for the 3D view; no network, opens from disk) showing a RunReport of
// `hexsweep run` or `hexsweep check`: headline numbers, an interactive 3D view
// linked to the tables (lib/report/viewer), histograms, the per-patch and
// per-block tables, interfaces, timings and static pictures of the result
// (docs/report-html.md).
//
// Every number on the page comes from the RunReport (the page also embeds
// to_json(report) and its script checks that the shown values match it);
// sections the run did not compute say "not computed".
//
// Headline values carry stable ids and data attributes for tests and tools:
//   <span id="hl-sj-min" data-key="hex.scaled_jacobian.min" data-value="0.41234">0.412</span>
// ids: hl-blocks, hl-hexes, hl-sj-min, hl-sj-mean, hl-inverted, hl-patches-certified,
// hl-patches-count, hl-deviation-max, hl-deviation-rms, hl-total-time, hl-peak-memory.
// After the script ran, <body data-check="ok:N"> (N values verified against the
// embedded JSON) or data-check="mismatch:..." plus a console error.
#include <string>

#include "report/report_pictures.h"
#include "report/run_report.h"

namespace hexsweep {

struct ReportHtmlOptions {
  int max_display_faces = 4000;  // SVG picture reduction target (vertex clustering)
  int max_view_faces = 20000;    // 3D view reduction target (docs/report-html.md: page size)
};

std::string render_report_html(const RunReport& report, const ReportPictures& pictures,
                               const ReportHtmlOptions& options = {});

// The page's geometry sections (3D view and pictures: the display reductions
// and SVG views, most of the page's time at large meshes) rendered ahead, so
// a run can draw them while its files are written. They read only the
// report's patches and base_complex (and the pictures): render them once
// those are final; the page from them is byte for byte the one
// render_report_html(report, pictures, options) gives.
struct ReportPictureSections {
  std::string view3d, pictures;
  bool has_pictures = false;  // !pictures.empty() (the page then inlines the viewer)
};
ReportPictureSections render_report_picture_sections(const RunReport& report, const ReportPictures& pictures,
                                                     const ReportHtmlOptions& options = {});
std::string render_report_html(const RunReport& report, const ReportPictureSections& sections);

// Writes the page alone to `path`, atomically (`hexsweep check --html`).
void write_report_html(const std::string& path, const RunReport& report, const ReportPictures& pictures,
                       const ReportHtmlOptions& options = {});

// Writes dir/report.json (2-space indented) and dir/report.html, each atomically
// (lib/mesh/atomic_file.h). `dir` must exist; throws OutputError otherwise.
void write_report_files(const std::string& dir, const RunReport& report, const ReportPictures& pictures,
                        const ReportHtmlOptions& options = {});
void write_report_files(const std::string& dir, const RunReport& report, const ReportPictureSections& sections);

}  // namespace hexsweep
