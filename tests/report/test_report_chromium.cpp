// report.html in a real browser: Debian's headless chromium loads the page
// from disk (software WebGL), must log no console message or script error and
// request nothing; the rendered DOM must show the numbers of the report.json
// written next to it, and the 3D view must draw the mesh (pixels read back
// through the page's hook and, independently, a screenshot) with picking
// linked to the patch table both ways.
// Set HEXSWEEP_REPORT_SAMPLE_DIR to keep the sample report there (for looking at it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "chromium.h"
#include "html_checks.h"
#include "report/report_html.h"
#include "report/report_viewer_assets.h"
#include "sample_report.h"

namespace hexsweep {
namespace {

namespace fs = std::filesystem;

class ReportChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!test::have_chromium()) GTEST_SKIP() << test::chromium_binary() << " not installed";
    const char* keep = std::getenv("HEXSWEEP_REPORT_SAMPLE_DIR");
    keep_ = keep && *keep;
    dir_ = keep_ ? fs::path(keep) : test::temp_dir("chromium");
    fs::create_directories(dir_);
    Eigen::VectorXi blocks;
    const HexMesh mesh = test::swept_u_tube(6, 4, 60, &blocks);
    const auto singular = test::singular_edges_of(mesh);
    Eigen::VectorXd value = Eigen::VectorXd::LinSpaced(mesh.H.rows(), 0.2, 1.0);
    pictures_ = report_pictures_from_hex(mesh, blocks, singular, value);
    report_ = test::sample_report(mesh, 15, int(singular.size()));  // fabricated test data
  }
  void TearDown() override {
    if (!keep_ && !dir_.empty()) fs::remove_all(dir_);
  }
  bool keep_ = false;
  fs::path dir_;
  ReportPictures pictures_;
  RunReport report_;
};

TEST_F(ReportChromium, PageShowsReportJsonWithoutConsoleErrors) {
  write_report_files(dir_.string(), report_, pictures_);
  const test::ChromiumRun page = test::run_chromium(dir_ / "report.html", dir_);
  EXPECT_EQ(page.exit_code, 0) << page.log;
  EXPECT_EQ(test::page_messages(page.log), "") << page.log;
  EXPECT_EQ(test::page_requests(page.netlog_path), "");
  ASSERT_NE(page.dom.find("</html>"), std::string::npos) << "no DOM dumped:\n" << page.log;

  // The page script ran to the end and found every shown value equal to the embedded JSON.
  const size_t check = page.dom.find("data-check=\"ok:");
  ASSERT_NE(check, std::string::npos) << "page script did not confirm its values";
  EXPECT_GT(std::atoi(page.dom.c_str() + check + 15), 40);

  // Independently: the DOM shows the numbers of the report.json file on disk.
  const nlohmann::json j = nlohmann::json::parse(test::read_text((dir_ / "report.json").string()));
  auto text = [&](const char* id) { return test::element_text(page.dom, id); };
  auto number = [&](const char* id) { return std::strtod(text(id).c_str(), nullptr); };
  EXPECT_EQ(text("hl-blocks"), std::to_string(j["base_complex"]["components"].get<int>()));
  EXPECT_EQ(text("hl-hexes"), std::to_string(j["hex"]["elements"].get<long long>()));
  EXPECT_EQ(text("hl-inverted"), std::to_string(j["hex"]["inverted"].get<long long>()));
  EXPECT_EQ(text("hl-patches-certified"), std::to_string(j["patches"]["certified"].get<int>()));
  EXPECT_EQ(text("hl-patches-count"), std::to_string(j["patches"]["count"].get<int>()));
  EXPECT_NEAR(number("hl-sj-min"), j["hex"]["scaled_jacobian"]["min"].get<double>(), 5e-4);
  EXPECT_NEAR(number("hl-sj-mean"), j["hex"]["scaled_jacobian"]["mean"].get<double>(), 5e-4);
  EXPECT_NEAR(number("hl-deviation-max") / 100, j["patches"]["surface_deviation"]["max_rel"].get<double>(),
              5e-6);
  EXPECT_NEAR(number("hl-total-time"), j["timings_s"]["total"].get<double>(), 5e-3);
  // The per-patch table has a row per patch with its status.
  for (const auto& p : j["patches"]["per_patch"]) {
    const std::string row = "<tr data-status=\"" + p["status"].get<std::string>() + "\" data-pick=\"" +
                            std::to_string(p["id"].get<int>()) + "\">";
    EXPECT_NE(page.dom.find(row), std::string::npos) << row;
  }
  // Inline SVG survived parsing: 4 views plus charts.
  size_t svgs = 0;
  for (size_t at = page.dom.find("<svg"); at != std::string::npos; at = page.dom.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 7u);
}

TEST_F(ReportChromium, ViewDrawsTheMeshAndPicksLinkToTheTable) {
  if (report_viewer_script().empty()) GTEST_SKIP() << "built with -DHEXSWEEP_3D_VIEW=OFF";
  write_report_files(dir_.string(), report_, pictures_);
  const fs::path probe_page = test::with_probe(dir_ / "report.html", dir_);
  const test::ChromiumRun page = test::run_chromium(probe_page, dir_);
  EXPECT_EQ(test::page_messages(page.log), "") << page.log;
  EXPECT_EQ(test::page_requests(page.netlog_path), "");
  const nlohmann::json probe = test::probe_result(page.dom);
  ASSERT_TRUE(probe.is_object()) << page.log;
  EXPECT_EQ(probe["view"], "ready");
  EXPECT_EQ(probe["resources"], 0) << "the page loaded a resource";
  // The canvas shows the mesh: a good share of non-background pixels in many colours.
  EXPECT_GT(probe["stats"]["non_background"].get<double>(), 0.05) << probe.dump();
  EXPECT_GT(probe["stats"]["colours"].get<int>(), 20) << probe.dump();
  // Every block that reaches the boundary is in the legend, and clicking a face of it
  // selects it and highlights its patch row; clicking the row selects it back.
  std::set<int> shown(pictures_.quad_block.data(), pictures_.quad_block.data() + pictures_.quad_block.size());
  EXPECT_EQ(probe["ids"].get<std::set<int>>(), shown) << probe.dump();
  EXPECT_GE(probe["picks"].size(), 8u) << "too few blocks visible to pick: " << probe.dump();
  for (const auto& p : probe["picks"]) {
    EXPECT_EQ(p[1], p[0]) << "clicked a face of block " << p[0] << ", selected " << p[1];
    EXPECT_EQ(p[2], p[0]) << "clicked a face of block " << p[0] << ", table row " << p[2];
  }
  for (const auto& p : probe["row_picks"]) EXPECT_EQ(p[1], p[0]);
  // Colour legend by value: the range shown is the range of the data (0.2 .. 1 per hex).
  ASSERT_TRUE(probe["value"].is_object());
  EXPECT_GE(probe["value"]["min"].get<double>(), 0.2 - 1e-4);
  EXPECT_LE(probe["value"]["max"].get<double>(), 1.0 + 1e-4);
  EXPECT_EQ(probe["value"]["inverted_faces"], 0);

  // Independent of the hook: a screenshot's canvas area is not blank.
  const std::string png = (dir_ / "shot.png").string();
  const test::ChromiumRun shot = test::run_chromium(dir_ / "report.html", dir_, "screenshot:" + png);
  EXPECT_EQ(shot.exit_code, 0) << shot.log;
  const auto& r = probe["rect"];
  const std::string stats =
      test::png_region_stats(png, int(r[0].get<double>()) + 2, int(r[1].get<double>()) + 2,
                             int(r[2].get<double>()) - 2, int(r[3].get<double>()) - 2, {0xf4, 0xf6, 0xfa});
  ASSERT_EQ(stats.rfind("ok ", 0), 0u) << stats;
  double fraction = 0;
  int colours = 0;
  std::sscanf(stats.c_str(), "ok %lf %d", &fraction, &colours);
  EXPECT_GT(fraction, 0.05) << stats;
  EXPECT_GT(colours, 20) << stats;
}

TEST_F(ReportChromium, TamperedValueIsReportedOnTheConsole) {
  // Control experiment: the checks above can fail. Change one shown value only.
  std::string html = render_report_html(report_, pictures_);
  const std::string good = "data-key=\"hex.scaled_jacobian.min\" data-value=\"0.5432\"";
  const size_t at = html.find(good);
  ASSERT_NE(at, std::string::npos);
  html.replace(at, good.size(), "data-key=\"hex.scaled_jacobian.min\" data-value=\"0.6432\"");
  // ... and let the page ask for something: the net log must show it.
  html.insert(html.rfind("</body>"), "<img src=\"http://127.0.0.1:9/x.png\" alt=\"\">");
  const fs::path path = dir_ / "tampered.html";
  { std::ofstream(path.string()) << html; }
  const test::ChromiumRun page = test::run_chromium(path, dir_);
  EXPECT_NE(test::page_messages(page.log).find("hex.scaled_jacobian.min"), std::string::npos) << page.log;
  EXPECT_NE(page.dom.find("data-check=\"mismatch:hex.scaled_jacobian.min\""), std::string::npos);
  EXPECT_NE(test::page_requests(page.netlog_path).find("127.0.0.1:9/x.png"), std::string::npos);
  if (!keep_) fs::remove(path);
}

}  // namespace
}  // namespace hexsweep
