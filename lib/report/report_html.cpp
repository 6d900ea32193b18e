#include "report/report_html.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "mesh/atomic_file.h"
#include "mesh/error.h"
#include "report/html_text.h"
#include "report/report_page_assets.h"
#include "report/report_viewer_assets.h"
#include "report/svg_charts.h"
#include "report/svg_mesh_view.h"
#include "report/sweep_graph_svg.h"
#include "report/view_data.h"

namespace hexsweep {
namespace {

using html::escape;
using html::format_number;

const char* kNotComputed = "<span class=\"nc\">not computed</span>";

// A headline or table value that the page script checks against the embedded JSON.
std::string checked(const std::string& id, const std::string& key, double value, const std::string& shown,
                    const std::string& cls = "") {
  std::ostringstream s;
  s << "<span";
  if (!id.empty()) s << " id=\"" << escape(id) << '"';
  if (!cls.empty()) s << " class=\"" << escape(cls) << '"';
  s << " data-key=\"" << escape(key) << "\" data-value=\"" << html::exact_number(value) << "\">" << escape(shown)
    << "</span>";
  return s.str();
}

std::string not_computed(const std::string& id) {
  return "<span id=\"" + escape(id) + "\" class=\"nc\">not computed</span>";
}

std::string card(const std::string& label, const std::string& value_html, const std::string& note = "",
                 const std::string& cls = "") {
  std::string s = "<div class=\"card" + (cls.empty() ? "" : " " + cls) + "\"><div class=\"label\">" + escape(label) +
                  "</div><div class=\"value\">" + value_html + "</div>";
  if (!note.empty()) s += "<div class=\"note\">" + note + "</div>";
  return s + "</div>";
}

std::string percent(double rel) { return format_number(100.0 * rel, 3) + " %"; }

std::string row(const std::string& name, const std::string& value_html) {
  return "<tr><th scope=\"row\">" + escape(name) + "</th><td>" + value_html + "</td></tr>";
}

std::string count_text(long long v) { return html::format_count(v); }

std::string status_badge(const std::string& status) {
  std::string cls = "badge";
  if (status == "certified") cls += " good";
  else if (status == "negative") cls += " bad";
  else if (status == "undecided") cls += " warn";
  return "<span class=\"" + cls + "\">" + escape(status) + "</span>";
}

// Relative deviation as a percentage cell; patches without an outer face have none.
std::string deviation_cell(const std::optional<double>& v, bool measured) {
  if (!measured) return "<td data-sort=\"\" class=\"muted\">not computed</td>";
  if (!v) return "<td data-sort=\"\" class=\"muted\">no outer face</td>";
  return "<td data-sort=\"" + html::exact_number(*v) + "\">" + percent(*v) + "</td>";
}

void headline(std::ostringstream& out, const RunReport& r) {
  out << "<section class=\"cards\" aria-label=\"headline numbers\">";
  // `check` shows what the file holds: a spline file has no hexes, a hex mesh no patches.
  const bool no_hex_cards = r.command == "check" && !r.hex && !r.base_complex;
  const bool no_patch_cards = r.command == "check" && !r.patches;
  if (!no_hex_cards) {
  out << card("blocks", r.base_complex ? checked("hl-blocks", "base_complex.components", r.base_complex->components,
                                                 count_text(r.base_complex->components))
                                       : not_computed("hl-blocks"),
              "base-complex components");
  if (r.hex) {
    const HexReport& h = *r.hex;
    out << card("hexes", checked("hl-hexes", "hex.elements", double(h.elements), count_text(h.elements)));
    out << card("min scaled Jacobian",
                checked("hl-sj-min", "hex.scaled_jacobian.min", h.scaled_jacobian.min, format_number(h.scaled_jacobian.min)),
                "hex mesh, Verdict definition", h.scaled_jacobian.min > 0 ? "" : "bad");
    out << card("mean scaled Jacobian", checked("hl-sj-mean", "hex.scaled_jacobian.mean", h.scaled_jacobian.mean,
                                                format_number(h.scaled_jacobian.mean)));
    out << card("inverted hexes", checked("hl-inverted", "hex.inverted", double(h.inverted), count_text(h.inverted)),
                "scaled Jacobian &le; 0", h.inverted == 0 ? "good" : "bad");
    if (h.volume_error)
      out << card("volume error",
                  checked("hl-volume-error", "hex.fidelity.volume_error", *h.volume_error, percent(*h.volume_error)),
                  "|hex &minus; input| / input volume", *h.volume_error <= 0.01 ? "good" : "bad");
    if (h.input_to_hex)
      out << card("input to hex distance",
                  checked("hl-input-to-hex", "hex.fidelity.input_to_hex", *h.input_to_hex, percent(*h.input_to_hex)),
                  "max, of the bounding-box diagonal", *h.input_to_hex <= 0.01 ? "good" : "bad");
    if (!h.ends.empty()) {
      std::string ends;
      for (const HexReport::End& e : h.ends)
        ends += (ends.empty() ? "" : ", ") + e.end + " " + e.style + " (rim " + format_number(e.rim_angle_deg) + "&deg;)";
      out << card("sweep ends", ends, "padded: an end block where the end surface continues the wall smoothly");
    }
  } else {
    out << card("hexes", not_computed("hl-hexes")) << card("min scaled Jacobian", not_computed("hl-sj-min"))
        << card("mean scaled Jacobian", not_computed("hl-sj-mean")) << card("inverted hexes", not_computed("hl-inverted"));
  }
  }
  if (no_patch_cards) {
  } else if (r.patches) {
    const PatchesReport& p = *r.patches;
    const int k = certified_patch_count(p);
    const bool all = p.jacobian.certified_positive && k == p.count && p.count > 0;
    std::string note;
    if (all) note = "det J &gt; 0 proved on every patch (Bernstein bound)";
    else if (p.jacobian.certified_positive) note = "report says certified, but only " + std::to_string(k) + " entries are";
    else if (k == p.count && p.count > 0) note = "all entries certified, but the run did not certify the multipatch";
    else note = "not every patch is proved valid";
    out << card("patches certified",
                checked("hl-patches-certified", "patches.certified", k, std::to_string(k)) + " / " +
                    checked("hl-patches-count", "patches.count", p.count, std::to_string(p.count)),
                note, all ? "good" : "bad");
    if (r.command == "check" && p.interface_gap_max)
      out << card("max interface gap",
                  checked("hl-interface-gap", "patches.interface_gap_max", *p.interface_gap_max,
                          format_number(*p.interface_gap_max)),
                  std::to_string(p.interfaces.size()) + " interfaces, model units");
    if (p.surface_deviation)
      out << card("surface deviation",
                  checked("hl-deviation-max", "patches.surface_deviation.max_rel", p.surface_deviation->max_rel,
                          percent(p.surface_deviation->max_rel)),
                  "max; rms " + checked("hl-deviation-rms", "patches.surface_deviation.rms_rel",
                                        p.surface_deviation->rms_rel, percent(p.surface_deviation->rms_rel)) +
                      " of the bounding-box diagonal");
    else
      out << card("surface deviation", not_computed("hl-deviation-max"));
  } else {
    out << card("patches certified", not_computed("hl-patches-certified"))
        << card("surface deviation", not_computed("hl-deviation-max"));
  }
  out << card("total time",
              r.total_s ? checked("hl-total-time", "timings_s.total", *r.total_s, format_number(*r.total_s) + " s")
                        : not_computed("hl-total-time"));
  out << card("peak memory", r.peak_memory_mb ? checked("hl-peak-memory", "peak_memory_mb", *r.peak_memory_mb,
                                                        format_number(*r.peak_memory_mb) + " MiB")
                                              : not_computed("hl-peak-memory"));
  out << "</section>";
}

void pictures_section(std::ostringstream& out, const ReportPictures& pictures,
                      const ReportHtmlOptions& options) {
  out << "<section><h2>Result</h2>";
  if (pictures.empty()) {
    out << "<p>" << kNotComputed << " (no hex mesh)</p></section>";
    return;
  }
  const DisplayMesh mesh = reduce_for_display(pictures, options.max_display_faces);
  std::set<int> blocks;
  for (Eigen::Index i = 0; i < pictures.quad_block.size(); ++i) blocks.insert(pictures.quad_block(i));
  struct View {
    double az, el;
    const char* name;
  };
  const View views[] = {{35, 25, "front"}, {215, -20, "back, from below"}};
  const std::string what = pictures.block_label == "patch" ? "outer patch faces" : "hex mesh boundary";
  out << "<div class=\"figure-row\">";
  for (const View& v : views) {
    SvgViewOptions o;
    o.azimuth_deg = v.az;
    o.elevation_deg = v.el;
    o.style = SvgViewOptions::Style::blocks;
    o.title = what + " coloured by " + pictures.block_label + ", " + v.name;
    out << "<figure>" << render_mesh_svg(mesh, o) << "<figcaption>" << what << " by " << escape(pictures.block_label) << " (" << v.name
        << ")</figcaption></figure>";
  }
  for (const View& v : views) {
    SvgViewOptions o;
    o.azimuth_deg = v.az;
    o.elevation_deg = v.el;
    o.style = SvgViewOptions::Style::base_complex;
    o.title = std::string("base complex edges, ") + v.name;
    out << "<figure>" << render_mesh_svg(mesh, o) << "<figcaption>base complex: <span class=\"key-block\">block "
        << "edges</span>, <span class=\"key-singular\">singular edges</span>, hidden ones faint (" << v.name
        << ")</figcaption></figure>";
  }
  out << "</div><p class=\"muted\">" << pictures.quads.rows()
      << (pictures.block_label == "patch" ? " quads sampled on the outer faces of " : " boundary quads of ")
      << blocks.size() << " " << escape(pictures.block_label) << (pictures.block_label == "patch" ? "(es)" : "(s)")
      << " reaching the boundary, " << pictures.block_edges.size() << " block-edge polylines, " << pictures.singular_edges.size()
      << " singular polylines";
  if (mesh.source_faces > (long long)mesh.polygons.size() && pictures.quads.rows() > options.max_display_faces)
    out << "; drawn with " << mesh.polygons.size() << " polygons (reduced by vertex clustering for display)";
  out << ". Orthographic views; the longest bounding-box axis runs left to right.</p>";
  out << "</section>";
}

void quality_section(std::ostringstream& out, const RunReport& r) {
  out << "<section><h2>Element quality</h2><div class=\"figure-row\">";
  if (!r.hex && r.command == "check") {
    // A spline file has no hex mesh: nothing to say about hexes.
  } else if (r.hex)
    out << "<figure>"
        << histogram_svg(r.hex->scaled_jacobian.histogram, "hex scaled Jacobian (" + count_text(r.hex->elements) + " hexes)",
                         "scaled Jacobian")
        << "</figure>";
  else
    out << "<figure><p>hex scaled Jacobian: " << kNotComputed << "</p></figure>";
  if (r.patches && r.patches->scaled_jacobian_histogram) {
    out << "<figure>"
        << histogram_svg(*r.patches->scaled_jacobian_histogram, "patch scaled Jacobian at Gauss points",
                         "scaled Jacobian")
        << "</figure>";
  } else if (r.patches && !r.patches->per_patch.empty()) {
    std::vector<double> minima, edges;
    for (const PatchEntry& p : r.patches->per_patch) minima.push_back(p.scaled_min);
    for (int i = -10; i <= 10; ++i) edges.push_back(i / 10.0);
    out << "<figure>"
        << histogram_svg(make_histogram(minima, edges),
                         "per-patch minimum scaled Jacobian (" + std::to_string(minima.size()) + " patches)",
                         "minimum scaled Jacobian of a patch")
        << "</figure>";
  } else {
    out << "<figure><p>patch scaled Jacobian: " << kNotComputed << "</p></figure>";
  }
  out << "</div>";
  if (r.hex && !r.hex->inverted_ids.empty()) {
    out << "<p>Inverted hexes (first " << r.hex->inverted_ids.size() << " ids in hex.vtu): <code>";
    for (size_t i = 0; i < r.hex->inverted_ids.size(); ++i) out << (i ? ", " : "") << r.hex->inverted_ids[i];
    out << "</code></p>";
  }
  if (r.hex && r.hex->folded_inside && *r.hex->folded_inside > 0) {
    out << "<p>" << *r.hex->folded_inside
        << " hexes valid at their corners are not proven valid inside (trilinear det J); first ids in "
           "hex.vtu: <code>";
    for (size_t i = 0; i < r.hex->folded_inside_ids.size(); ++i)
      out << (i ? ", " : "") << r.hex->folded_inside_ids[i];
    out << "</code></p>";
  }
  out << "</section>";
}

std::string worst_point_text(const std::optional<WorstPoint>& w) {
  if (!w) return "";
  auto triple = [](const std::array<double, 3>& a) {
    return "(" + format_number(a[0], 4) + ", " + format_number(a[1], 4) + ", " + format_number(a[2], 4) + ")";
  };
  return escape(w->what) + " " + format_number(w->value, 4) + " at " + triple(w->parameter) + " &rarr; " +
         triple(w->position);
}

const char* kSideNames[] = {"u=0", "u=1", "v=0", "v=1", "w=0", "w=1"};
std::string side_name(int side) { return side >= 0 && side < 6 ? kSideNames[side] : std::to_string(side); }

// Per-interface gaps, largest first; long lists are cut (the JSON keeps all).
void interface_table(std::ostringstream& out, const PatchesReport& p) {
  if (p.interfaces.empty()) return;
  constexpr size_t kMaxRows = 2000;
  std::vector<size_t> order(p.interfaces.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return p.interfaces[a].gap > p.interfaces[b].gap; });
  out << "<h3>Interfaces</h3><p class=\"muted\">" << p.interfaces.size()
      << " interfaces; the gap is the largest distance between the two sides, sampled on both (model units)"
      << (order.size() > kMaxRows ? "; the " + std::to_string(kMaxRows) + " largest are listed" : std::string()) << ".</p>"
      << "<table id=\"interface-table\" class=\"data sortable\"><thead><tr><th data-type=\"num\">patch a</th>"
         "<th class=\"l\">side a</th><th data-type=\"num\">patch b</th><th class=\"l\">side b</th>"
         "<th data-type=\"num\">gap</th></tr></thead><tbody>";
  for (size_t k = 0; k < order.size() && k < kMaxRows; ++k) {
    const InterfaceEntry& f = p.interfaces[order[k]];
    out << "<tr><td>" << f.patch_a << "</td><td class=\"l\">" << side_name(f.side_a) << "</td><td>" << f.patch_b
        << "</td><td class=\"l\">" << side_name(f.side_b) << "</td><td data-sort=\"" << html::exact_number(f.gap)
        << "\">" << format_number(f.gap, 3) << "</td></tr>";
  }
  out << "</tbody></table>";
}

// Blocks of the base complex (hex meshes): size and hex quality per block; rows link to the 3D view.
void block_table(std::ostringstream& out, const RunReport& r, bool link) {
  if (!r.base_complex || r.base_complex->blocks.empty()) return;
  out << "<section><h2>Blocks</h2><p class=\"muted\">Structured blocks of the base complex"
      << (link ? "; click a row to show the block in the 3D view" : "") << ".</p>"
      << "<table id=\"block-table\" class=\"data sortable\"><thead><tr><th data-type=\"num\">block</th>"
         "<th class=\"l\">size</th><th data-type=\"num\">hexes</th><th data-type=\"num\">min SJ</th>"
         "<th data-type=\"num\">mean SJ</th><th data-type=\"num\">inverted</th></tr></thead><tbody>";
  for (const BlockEntry& b : r.base_complex->blocks)
    out << "<tr data-pick=\"" << b.id << "\"><td data-sort=\"" << b.id << "\">" << b.id << "</td><td class=\"l\">"
        << b.size[0] << " &times; " << b.size[1] << " &times; " << b.size[2] << "</td><td>" << b.hexes
        << "</td><td data-sort=\"" << html::exact_number(b.scaled_min) << "\"" << (b.scaled_min > 0 ? "" : " class=\"bad\"")
        << ">" << format_number(b.scaled_min) << "</td><td data-sort=\"" << html::exact_number(b.scaled_mean) << "\">"
        << format_number(b.scaled_mean) << "</td><td>" << b.inverted << "</td></tr>";
  out << "</tbody></table></section>";
}

// The interactive view: canvas, controls, legend, and the geometry as JSON for viewer.js.
void view3d_section(std::ostringstream& out, const RunReport& r, const ReportPictures& pictures,
                    const ReportHtmlOptions& options, const std::string& table_id) {
  if (pictures.empty()) return;
  out << "<section id=\"view3d-section\"><h2>3D view</h2>";
  if (report_viewer_script().empty()) {
    out << "<p class=\"muted\">This hexsweep was built without the interactive 3D view (-DHEXSWEEP_3D_VIEW=OFF); "
           "the pictures below show the result.</p></section>";
    return;
  }
  const DisplayMesh mesh = reduce_for_display(pictures, options.max_view_faces);
  const bool has_value = !mesh.value.empty();
  const bool has_patches = r.patches && !r.patches->per_patch.empty();
  out << "<div class=\"view3d\"><div class=\"view3d-canvas\"><canvas id=\"view3d\" tabindex=\"0\" "
         "aria-label=\"3D view of the boundary faces; drag to orbit, wheel to zoom, right-drag to pan, click to pick\">"
         "</canvas><div id=\"view3d-status\" class=\"muted\">3D view loading (needs JavaScript and WebGL)</div></div>"
      << "<div class=\"view3d-side\"><fieldset><legend>colour by</legend>"
      << "<label><input type=\"radio\" name=\"view3d-colour\" value=\"block\" checked> "
      << escape(pictures.block_label) << "</label>";
  if (has_value)
    out << "<label><input type=\"radio\" name=\"view3d-colour\" value=\"value\"> " << escape(pictures.value_name)
        << "</label>";
  if (has_patches)
    out << "<label><input type=\"radio\" name=\"view3d-colour\" value=\"bound\"> det J lower bound / "
           "certificate</label>";
  out << "</fieldset><fieldset><legend>show</legend>"
         "<label><input type=\"checkbox\" id=\"view3d-block-edges\" checked> "
      << (pictures.block_label == "patch" ? "patch edges" : "block edges")
      << "</label><label><input type=\"checkbox\" id=\"view3d-singular\" checked> singular curves</label>";
  if (has_patches)
    out << "<label><input type=\"checkbox\" id=\"view3d-markers\" checked> worst points of uncertified "
           "patches</label>";
  out << "</fieldset><div id=\"view3d-legend\"></div><p id=\"view3d-picked\" class=\"muted\">Click a face to select its "
      << escape(pictures.block_label) << (table_id.empty() ? "" : " and its table row") << ".</p></div></div>";
  out << "<p class=\"muted\">Drag to orbit, wheel to zoom, right-drag to pan. " << mesh.polygons.size()
      << " faces shown";
  if (mesh.source_faces > (long long)mesh.polygons.size())
    out << " of " << mesh.source_faces << " (reduced by vertex clustering to at most " << options.max_view_faces
        << "; faces of inverted elements kept)";
  out << ". three.js " << escape(report_viewer_three_version()) << ", inlined (licence at the end of the page).</p>";
  std::string data = view_data_json(mesh, pictures, table_id).dump();
  out << "<script type=\"application/json\" id=\"view-data\">" << data << "</script></section>";
}

void patch_table(std::ostringstream& out, const RunReport& r) {
  out << "<section><h2>Patches</h2>";
  if (!r.patches) {
    out << "<p>" << kNotComputed << "</p></section>";
    return;
  }
  const PatchesReport& p = *r.patches;
  out << "<table class=\"summary\"><tbody>";
  out << row("patches", checked("", "patches.count", p.count, std::to_string(p.count)));
  out << row("degree", checked("", "patches.degree", p.degree, std::to_string(p.degree)));
  out << row("every patch certified (det J > 0 proved)",
             p.jacobian.certified_positive ? "<span class=\"badge good\">yes</span>" : "<span class=\"badge bad\">no</span>");
  out << row("min det J lower bound", checked("", "patches.jacobian.min_det_bound", p.jacobian.min_det_bound,
                                              format_number(p.jacobian.min_det_bound)));
  out << row("scaled Jacobian min / mean (Gauss points)",
             checked("", "patches.jacobian.scaled_min", p.jacobian.scaled_min, format_number(p.jacobian.scaled_min)) +
                 " / " +
                 checked("", "patches.jacobian.scaled_mean", p.jacobian.scaled_mean, format_number(p.jacobian.scaled_mean)));
  out << row("max interface gap", p.interface_gap_max ? checked("", "patches.interface_gap_max", *p.interface_gap_max,
                                                                 format_number(*p.interface_gap_max) + " model units")
                                                       : kNotComputed);
  out << "</tbody></table>";
  if (p.per_patch.empty()) {
    out << "<p>per-patch results: " << kNotComputed << "</p></section>";
    return;
  }
  out << "<p class=\"muted\">Click a column heading to sort, a row to show the patch in the 3D view.</p><table id=\"patch-table\" class=\"data sortable\"><thead><tr>"
         "<th data-type=\"num\">patch</th><th class=\"l\">status</th><th data-type=\"num\">min det J bound</th>"
         "<th data-type=\"num\">min SJ</th><th data-type=\"num\">mean SJ</th><th data-type=\"num\">max deviation</th>"
         "<th data-type=\"num\">rms deviation</th><th class=\"l\">degree</th><th class=\"l\">remedy</th>"
         "<th class=\"l\">worst point (u, v, w) &rarr; (x, y, z)</th></tr></thead><tbody>";
  for (const PatchEntry& e : p.per_patch) {
    out << "<tr data-status=\"" << escape(e.status) << "\" data-pick=\"" << e.id << "\"><td data-sort=\"" << e.id << "\">" << e.id
        << "</td><td class=\"l\">" << status_badge(e.status) << "</td>";
    out << "<td data-sort=\"" << html::exact_number(e.min_det_bound) << "\">" << format_number(e.min_det_bound) << "</td>";
    out << "<td data-sort=\"" << html::exact_number(e.scaled_min) << "\"" << (e.scaled_min > 0 ? "" : " class=\"bad\"")
        << ">" << format_number(e.scaled_min) << "</td>";
    out << "<td data-sort=\"" << html::exact_number(e.scaled_mean) << "\">" << format_number(e.scaled_mean) << "</td>";
    const bool measured = p.surface_deviation.has_value();
    out << deviation_cell(e.deviation_max_rel, measured) << deviation_cell(e.deviation_rms_rel, measured);
    out << "<td class=\"l\">" << e.degree[0] << "," << e.degree[1] << "," << e.degree[2] << "</td>";
    out << "<td class=\"l\">" << escape(e.remedy) << "</td><td class=\"l\">" << worst_point_text(e.worst_point)
        << "</td></tr>";
  }
  out << "</tbody></table>";
  interface_table(out, p);
  out << "</section>";
}

void details_section(std::ostringstream& out, const RunReport& r) {
  out << "<section><h2>Run details</h2><div class=\"two-col\"><table class=\"summary\"><tbody>";
  if (r.input) {
    out << row("input file", r.input->file.empty() ? "built-in example" : "<code>" + escape(r.input->file) + "</code>");
    out << row("input vertices / faces", checked("", "input.vertices", double(r.input->vertices), count_text(r.input->vertices)) +
                                             " / " +
                                             checked("", "input.faces", double(r.input->faces), count_text(r.input->faces)));
    out << row("genus", checked("", "input.genus", r.input->genus, std::to_string(r.input->genus)));
    out << row("bounding-box diagonal", checked("", "input.bbox_diagonal", r.input->bbox_diagonal,
                                                format_number(r.input->bbox_diagonal, 4) + " model units"));
    if (const auto& rep = r.input->repairs) {
      // Only the kinds that changed something; the JSON has every count.
      std::string changed;
      for (const auto& [kind, n] : rep->counts)
        if (n > 0) {
          std::string label = kind;
          std::replace(label.begin(), label.end(), '_', ' ');
          changed += (changed.empty() ? "" : ", ") + escape(label) + " " +
                     checked("", "input.repairs." + kind, double(n), count_text(n));
        }
      out << row("repairs (--repair)",
                 rep->total == 0 ? std::string("none needed")
                                 : checked("", "input.repairs.total", double(rep->total), count_text(rep->total)) +
                                       " changes: " + changed);
    }
  } else {
    out << row("input", kNotComputed);
  }
  out << row("tet mesh vertices / tets",
             r.tet ? checked("", "tet.vertices", double(r.tet->vertices), count_text(r.tet->vertices)) + " / " +
                         checked("", "tet.tets", double(r.tet->tets), count_text(r.tet->tets))
                   : std::string(kNotComputed));
  if (r.tet && !r.tet->mesher.empty()) out << row("tets made by", escape(r.tet->mesher));
  out << row("slices", r.slices ? checked("", "slices.count", r.slices->count, std::to_string(r.slices->count)) +
                                      " (" + std::to_string(r.slices->saddles.size()) + " saddles)"
                                : std::string(kNotComputed));
  if (r.base_complex) {
    const BaseComplexReport& b = *r.base_complex;
    out << row("base complex blocks", checked("", "base_complex.components", b.components, std::to_string(b.components)));
    out << row("singular edges / curves / nodes",
               checked("", "base_complex.singular_edges", b.singular_edges, std::to_string(b.singular_edges)) + " / " +
                   checked("", "base_complex.singular_curves", b.singular_curves, std::to_string(b.singular_curves)) +
                   " / " + checked("", "base_complex.singular_nodes", b.singular_nodes, std::to_string(b.singular_nodes)));
  } else {
    out << row("base complex", kNotComputed);
  }
  out << row("resolution U, V, W",
             r.resolution ? std::to_string((*r.resolution)[0]) + ", " + std::to_string((*r.resolution)[1]) + ", " +
                                std::to_string((*r.resolution)[2])
                          : std::string(kNotComputed));
  out << row("spline degree", r.degree ? std::to_string(*r.degree) : std::string(kNotComputed));
  out << row("hexsweep version", escape(r.tool_version.empty() ? "unknown" : r.tool_version));
  std::string cmd;
  for (size_t i = 0; i < r.command_line.size(); ++i) cmd += (i ? " " : "") + r.command_line[i];
  out << row("command line", "<code>" + escape(cmd) + "</code>");
  out << "</tbody></table>";

  if (r.slices && !r.slices->saddles.empty()) {
    out << "<table class=\"data\"><caption>saddles of the sweep "
           "field</caption><thead><tr><th>u</th><th>x</th><th>y</th>"
           "<th>z</th><th class=\"l\">kind</th></tr></thead><tbody>";
    for (const SaddleReport& s : r.slices->saddles)
      out << "<tr><td>" << format_number(s.u, 4) << "</td><td>" << format_number(s.position[0], 4)
          << "</td><td>" << format_number(s.position[1], 4) << "</td><td>" << format_number(s.position[2], 4)
          << "</td><td class=\"l\">"
          << (s.kind.empty() ? std::string("&mdash;")
                             : escape(s.kind) + (s.on_surface ? ", on the surface" : ", inside"))
          << "</td></tr>";
    out << "</tbody></table>";
  }
  out << "</div></section>";
}

void timings_section(std::ostringstream& out, const RunReport& r) {
  out << "<section><h2>Timings</h2>";
  if (r.timings_s.empty() && !r.total_s) {
    out << "<p>" << kNotComputed << "</p></section>";
    return;
  }
  out << "<div class=\"two-col\"><table id=\"timings-table\" class=\"data\"><thead><tr><th class=\"l\">stage</th><th>seconds</th>"
         "<th>share</th></tr></thead><tbody>";
  for (const auto& [name, seconds] : r.timings_s) {
    out << "<tr><td class=\"l\">" << escape(name) << "</td><td>" << checked("", "timings_s." + name, seconds, format_number(seconds))
        << "</td><td>" << (r.total_s && *r.total_s > 0 ? format_number(100.0 * seconds / *r.total_s, 2) + " %" : "")
        << "</td></tr>";
  }
  out << "<tr class=\"total\"><td class=\"l\">total</td><td>"
      << (r.total_s ? checked("", "timings_s.total", *r.total_s, format_number(*r.total_s)) : std::string(kNotComputed))
      << "</td><td></td></tr></tbody></table>";
  out << bar_chart_svg(r.timings_s, "seconds per stage", "s") << "</div></section>";
}

// The automatic constraint search: every candidate with its figures, the winner and why.
void search_section(std::ostringstream& out, const RunReport& r) {
  if (!r.automatic_search) return;
  const SearchReport& a = *r.automatic_search;
  out << "<section id=\"automatic-search\"><h2>Automatic sweep design</h2><p>Kept <b>" << escape(a.winner)
      << "</b>: " << escape(a.reason) << ".</p>";
  if (!a.extremities.empty()) out << "<p class=\"muted\">" << escape(a.extremities) << "</p>";
  out << "<p class=\"muted\">Ranked"
      << (a.screened
              ? " on a run without the global untangler (those marked &ldquo;with the untangler&rdquo; also "
                "ran with it at once; the warnings give both runs' figures)"
              : "")
      << ": fewest inverted hexes, then fewest folded inside, then fidelity (volume error and input&rarr;hex "
         "distance), then fewest blocks, then the highest minimum scaled Jacobian (docs/config.md)"
      << (a.width && *a.width > 1 ? "; " + std::to_string(*a.width) + " candidates ran side by side"
                                  : std::string())
      << ". The run's sweep design is in sweep.json.</p>"
      << "<table id=\"search-table\" class=\"data\"><thead><tr><th class=\"l\">candidate</th><th "
         "class=\"l\">status</th>"
         "<th>inverted</th><th>folded inside</th><th>blocks</th><th>min SJ</th><th>mean SJ</th><th>volume "
         "error</th><th>input&rarr;hex</th>"
         "<th>seconds</th></tr></thead><tbody>";
  auto num = [](const std::optional<double>& x, int digits) { return x ? format_number(*x, digits) : std::string(); };
  auto pct = [](const std::optional<double>& x) { return x ? percent(*x) : std::string(); };
  auto cnt = [](const std::optional<long long>& x) { return x ? count_text(*x) : std::string(); };
  for (const SearchReport::Candidate& c : a.candidates)
    out << "<tr" << (c.label == a.winner ? " class=\"total\"" : "") << "><td class=\"l\">" << escape(c.label)
        << "</td><td class=\"l\">" << escape(c.status) << (c.error.empty() ? "" : ": " + escape(c.error))
        << (c.untangled && *c.untangled ? ", with the untangler" : "") << "</td><td>" << cnt(c.inverted)
        << "</td><td>" << cnt(c.folded_inside) << "</td><td>" << cnt(c.blocks) << "</td><td>"
        << num(c.min_sj, 3) << "</td><td>" << num(c.mean_sj, 3) << "</td><td>" << pct(c.volume_error)
        << "</td><td>" << pct(c.input_to_hex) << "</td><td>" << num(c.seconds, 3) << "</td></tr>";
  out << "</tbody></table></section>";
}

void list_section(std::ostringstream& out, const char* title, const std::vector<std::string>& items, bool code,
                  const char* cls) {
  out << "<section class=\"" << cls << "\"><h2>" << title << "</h2><ul>";
  for (const std::string& s : items) out << "<li>" << (code ? "<code>" : "") << escape(s) << (code ? "</code>" : "") << "</li>";
  out << "</ul></section>";
}

std::string dump_json(const nlohmann::json& j, int indent) {
  return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

// The table the 3D view links to.
std::string linked_table_id(const RunReport& r) {
  return r.patches && !r.patches->per_patch.empty()          ? "patch-table"
         : r.base_complex && !r.base_complex->blocks.empty() ? "block-table"
                                                             : "";
}

}  // namespace

ReportPictureSections render_report_picture_sections(const RunReport& r, const ReportPictures& pictures,
                                                     const ReportHtmlOptions& options) {
  ReportPictureSections s;
  std::ostringstream view3d, figures;
  view3d_section(view3d, r, pictures, options, linked_table_id(r));
  pictures_section(figures, pictures, options);
  s.view3d = view3d.str();
  s.pictures = figures.str();
  s.has_pictures = !pictures.empty();
  return s;
}

std::string render_report_html(const RunReport& r, const ReportPictures& pictures,
                               const ReportHtmlOptions& options) {
  return render_report_html(r, render_report_picture_sections(r, pictures, options));
}

std::string render_report_html(const RunReport& r, const ReportPictureSections& sections) {
  std::ostringstream out;
  const bool check = r.command == "check";
  const std::string name = check ? r.checked_file
                                 : r.input ? (r.input->file.empty() ? "built-in example" : r.input->file) : "hexsweep run";
  const std::string table_id = linked_table_id(r);
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
         "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"
         "<title>hexsweep report: "
      << escape(name) << "</title><style>" << report_page_css() << "</style></head><body>";
  out << "<header><h1>" << (check ? "hexsweep check" : "hexsweep report") << "</h1><p class=\"subtitle\">"
      << escape(name) << (check && !r.checked_format.empty() ? " (" + escape(r.checked_format) + ")" : "")
      << " &middot; hexsweep "
      << escape(r.tool_version.empty() ? "unknown version" : r.tool_version) << "</p></header><main>";
  if (r.error)
    out << "<section class=\"warnings\" id=\"run-error\"><h2>The run stopped: exit " << r.error->code << " ("
        << escape(r.error->name) << ") during " << escape(r.error->stage) << "</h2><p>" << escape(r.error->message)
        << "</p><p>The sections below hold what was computed before; the rest was not computed.</p></section>";
  headline(out, r);
  if (!r.warnings.empty()) list_section(out, "Warnings", r.warnings, false, "warnings");
  out << sections.view3d << sections.pictures;
  quality_section(out, r);
  out << sweep_section_html(r);
  patch_table(out, r);
  block_table(out, r, table_id == "block-table");
  search_section(out, r);
  timings_section(out, r);
  details_section(out, r);
  if (!r.output_files.empty()) list_section(out, "Output files", r.output_files, true, "files");
  out << "</main><footer>Generated by hexsweep. All numbers on this page come from report.json, embedded below; "
         "sections marked &ldquo;not computed&rdquo; were not run.</footer>";
  // Embedded report: "<" escaped so no string can close the script element.
  std::string data = dump_json(to_json(r), -1);
  std::string safe;
  safe.reserve(data.size());
  for (char c : data) safe += c == '<' ? std::string("\\u003c") : std::string(1, c);
  out << "<script type=\"application/json\" id=\"report-data\">" << safe << "</script>";
  out << "<script>" << report_page_script() << "</script>";
  if (!report_viewer_script().empty() && sections.has_pictures) {
    // "</script" cannot occur inside the element: the embedding step checks the bundle for it.
    out << "<script>" << report_viewer_script() << "</script>";
    out << "<footer><details id=\"licences\"><summary>Third-party licence: three.js " << escape(report_viewer_three_version())
        << " (MIT), inlined for the 3D view</summary><pre>" << escape(report_viewer_licence()) << "</pre></details></footer>";
  }
  out << "</body></html>\n";
  return out.str();
}

void write_report_html(const std::string& path, const RunReport& report, const ReportPictures& pictures,
                       const ReportHtmlOptions& options) {
  const std::string page = render_report_html(report, pictures, options);
  write_file_atomically(path, [&](std::ostream& os) { os << page; });
}

void write_report_files(const std::string& dir, const RunReport& report, const ReportPictures& pictures,
                        const ReportHtmlOptions& options) {
  write_report_files(dir, report, render_report_picture_sections(report, pictures, options));
}

void write_report_files(const std::string& dir, const RunReport& report, const ReportPictureSections& sections) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw OutputError(dir, "output folder does not exist");
  const std::string json_text = dump_json(to_json(report), 2) + "\n";
  const std::string page = render_report_html(report, sections);
  write_file_atomically((fs::path(dir) / "report.json").string(), [&](std::ostream& os) { os << json_text; });
  write_file_atomically((fs::path(dir) / "report.html").string(), [&](std::ostream& os) { os << page; });
}

}  // namespace hexsweep
