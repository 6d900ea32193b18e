// report.html content: the numbers of the RunReport, escaping, "not computed",
// self-containment and well-formedness (python3 html.parser), atomic files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "html_checks.h"
#include "mesh/error.h"
#include "report/html_text.h"
#include "report/report_html.h"
#include "sample_report.h"

namespace hexsweep {
namespace {

struct Sample {
  HexMesh mesh;
  Eigen::VectorXi blocks;
  ReportPictures pictures;
  RunReport report;
};

Sample make_sample() {
  Sample s;
  s.mesh = test::swept_u_tube(4, 3, 48, &s.blocks);
  const auto singular = test::singular_edges_of(s.mesh);
  s.pictures = report_pictures_from_hex(s.mesh, s.blocks, singular);
  s.report = test::sample_report(s.mesh, 15, int(singular.size()));
  return s;
}

// Reads the number shown in element `id` (text like "0.543", "0.26 %", "7.52 s").
double shown(const std::string& page, const std::string& id) {
  const std::string t = test::element_text(page, id);
  double v = std::strtod(t.c_str(), nullptr);
  if (t.find('%') != std::string::npos) v /= 100;
  return v;
}

TEST(ReportHtml, HeadlineShowsTheReportNumbers) {
  const Sample s = make_sample();
  const std::string page = render_report_html(s.report, s.pictures);
  const RunReport& r = s.report;
  EXPECT_EQ(test::element_text(page, "hl-blocks"), "15");
  EXPECT_EQ(test::element_text(page, "hl-hexes"), std::to_string(r.hex->elements));
  EXPECT_EQ(test::element_text(page, "hl-inverted"), "0");
  EXPECT_EQ(test::element_text(page, "hl-patches-certified"), "14");
  EXPECT_EQ(test::element_text(page, "hl-patches-count"), "15");
  // Rounded for display: within half a unit of the last shown digit.
  EXPECT_NEAR(shown(page, "hl-sj-min"), r.hex->scaled_jacobian.min, 5e-4);
  EXPECT_NEAR(shown(page, "hl-sj-mean"), r.hex->scaled_jacobian.mean, 5e-4);
  EXPECT_NEAR(shown(page, "hl-deviation-max"), r.patches->surface_deviation->max_rel, 5e-6);
  EXPECT_NEAR(shown(page, "hl-deviation-rms"), r.patches->surface_deviation->rms_rel, 5e-6);
  EXPECT_NEAR(shown(page, "hl-total-time"), *r.total_s, 5e-3);
  EXPECT_NEAR(shown(page, "hl-peak-memory"), *r.peak_memory_mb, 0.5);
  // Exact values for tools in data attributes.
  EXPECT_NE(page.find("data-key=\"hex.scaled_jacobian.min\" data-value=\"0.5432\""), std::string::npos);
  // Per-patch table: one row per patch with its status; the undecided one has its remedy.
  size_t rows = 0;
  for (size_t at = page.find("<tr data-status="); at != std::string::npos; at = page.find("<tr data-status=", at + 1))
    ++rows;
  EXPECT_EQ(rows, 15u);
  EXPECT_NE(page.find("<tr data-status=\"undecided\" data-pick=\"7\"><td data-sort=\"7\">7</td><td class=\"l\">"), std::string::npos);
  EXPECT_NE(page.find("knot insertion x2"), std::string::npos);
  EXPECT_NE(page.find("no outer face"), std::string::npos);
  // Every stage is listed, in order.
  size_t last = 0;
  for (const auto& [name, seconds] : r.timings_s) {
    const size_t at = page.find("<tr><td class=\"l\">" + html::escape(name) + "</td>");
    ASSERT_NE(at, std::string::npos) << name;
    EXPECT_GT(at, last) << name;
    last = at;
  }
  // Pictures: 2 block views + 2 base-complex views, plus 2 histograms and the timing chart.
  size_t views = 0;
  for (size_t at = page.find("<svg class=\"view\""); at != std::string::npos; at = page.find("<svg class=\"view\"", at + 1))
    ++views;
  EXPECT_EQ(views, 4u);
  EXPECT_NE(page.find("class=\"singular-edge\""), std::string::npos);
}

TEST(ReportHtml, EscapesEveryString) {
  Sample s = make_sample();
  s.report.input->file = "</script><script>alert(1)</script>.off";
  s.report.warnings = {"<b>bold</b> & \"quoted\""};
  s.report.patches->per_patch[3].remedy = "<img src=x>";
  const std::string page = render_report_html(s.report, s.pictures);
  EXPECT_EQ(page.find("<script>alert(1)"), std::string::npos);
  EXPECT_EQ(page.find("<b>bold</b>"), std::string::npos);
  EXPECT_EQ(page.find("<img"), std::string::npos);
  EXPECT_NE(page.find("&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;"), std::string::npos);
  // The embedded JSON cannot close its script element either.
  EXPECT_NE(page.find("\\u003c/script>\\u003cscript>alert(1)"), std::string::npos);
  EXPECT_EQ(page.find("</script><script>alert"), std::string::npos);
}

TEST(ReportHtml, MissingSectionsSayNotComputed) {
  RunReport r;
  r.tool_version = "0.1.0";
  r.timings_s = {{"validate", 0.01}};
  const std::string page = render_report_html(r, ReportPictures{});
  for (const char* id : {"hl-blocks", "hl-hexes", "hl-sj-min", "hl-sj-mean", "hl-inverted", "hl-patches-certified",
                         "hl-deviation-max", "hl-total-time", "hl-peak-memory"})
    EXPECT_EQ(test::element_text(page, id), "not computed") << id;
  EXPECT_EQ(page.find("data-key=\"hex."), std::string::npos);  // nothing invented
  for (const char* junk : {">NaN", ">nan", ">n/a", ">0<"}) EXPECT_EQ(page.find(junk), std::string::npos) << junk;
}

TEST(ReportHtml, WellFormedAndSelfContained) {
  const std::string py = test::python3();
  if (py.empty()) GTEST_SKIP() << "python3 not found";
  const auto dir = test::temp_dir("wellformed");
  const Sample s = make_sample();
  write_report_files(dir.string(), s.report, s.pictures);
  const std::string result = test::python_html_check((dir / "report.html").string());
  EXPECT_EQ(result.rfind("ok ", 0), 0u) << result;
  // Not computed page too.
  RunReport empty;
  write_report_files(dir.string(), empty, ReportPictures{});
  const std::string result2 = test::python_html_check((dir / "report.html").string());
  EXPECT_EQ(result2.rfind("ok ", 0), 0u) << result2;
  std::filesystem::remove_all(dir);
}

TEST(ReportHtml, WriteReportFiles) {
  const auto dir = test::temp_dir("write");
  const Sample s = make_sample();
  write_report_files(dir.string(), s.report, s.pictures);
  const nlohmann::json j = nlohmann::json::parse(test::read_text((dir / "report.json").string()));
  EXPECT_EQ(j, to_json(s.report));
  const std::string page = test::read_text((dir / "report.html").string());
  EXPECT_EQ(page, render_report_html(s.report, s.pictures));
  EXPECT_LT(page.size(), size_t(3) << 20);  // a few MB at most
  // No temporary files left behind.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 2);
  EXPECT_THROW(write_report_files((dir / "missing").string(), s.report, s.pictures), OutputError);
  std::filesystem::remove_all(dir);
}

// A run draws the pictures while its files are written and the rest of the
// page afterwards, with the timings filled in: the same page as in one go.
TEST(ReportHtml, PictureSectionsRenderedAheadGiveTheSamePage) {
  Sample s = make_sample();
  const ReportPictureSections ahead = render_report_picture_sections(s.report, s.pictures);
  EXPECT_TRUE(ahead.has_pictures);
  EXPECT_NE(ahead.view3d.find("view3d-section"), std::string::npos);
  EXPECT_NE(ahead.pictures.find("<svg"), std::string::npos);
  s.report.timings_s.push_back({"export", 1.25});
  s.report.total_s = 12.5;
  EXPECT_EQ(render_report_html(s.report, ahead), render_report_html(s.report, s.pictures));
  const ReportPictureSections none = render_report_picture_sections(s.report, ReportPictures{});
  EXPECT_FALSE(none.has_pictures);
  EXPECT_EQ(render_report_html(s.report, none), render_report_html(s.report, ReportPictures{}));
}

TEST(HtmlText, FormatNumber) {
  EXPECT_EQ(html::format_number(0.54321), "0.543");
  EXPECT_EQ(html::format_number(7.52), "7.52");
  EXPECT_EQ(html::format_number(1234.6), "1235");
  EXPECT_EQ(html::format_number(-0.0021), "-0.00210");
  EXPECT_EQ(html::format_number(3.2e-15), "3.20e-15");
  EXPECT_EQ(html::format_number(std::nan("")), "n/a");
  EXPECT_EQ(html::exact_number(0.1), "0.1");
  EXPECT_EQ(std::strtod(html::exact_number(1.0 / 3.0).c_str(), nullptr), 1.0 / 3.0);
}

}  // namespace
}  // namespace hexsweep
