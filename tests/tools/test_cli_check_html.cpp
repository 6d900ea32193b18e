// `hexsweep check FILE --html PAGE` on files other tools wrote (MFEM's
// data/beam-hex-nurbs.mesh, G+Smo's fichera_u7p.xml, tests/data/third_party)
// and on a hex mesh: the verdicts in the page, the 3D view in headless
// chromium (drawn, picking linked to the table, the folded patch red when
// coloured by certificate, its worst point marked), no request at load.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_sandbox.h"
#include "report/chromium.h"
#include "report/report_viewer_assets.h"
#include "shapes/procedural.h"

namespace hexsweep::test {
namespace {

namespace fs = std::filesystem;

const std::string kThirdParty = std::string(HEXSWEEP_TEST_DATA_DIR) + "/third_party/";

// MFEM's beam with one control point of patch 0 pushed past its neighbour
// along x: det J < 0 next to that edge (a fold, not a reversed patch).
std::string folded_beam(const CliSandbox& box) {
  std::string text = slurp(kThirdParty + "mfem-beam-hex-nurbs.mfem");
  const size_t at = text.find("\n2 0 0\n");
  EXPECT_NE(at, std::string::npos);
  text.replace(at, 7, "\n3.6 0 0\n");
  return box.write("folded.mfem", text);
}

std::string html_text_of(const std::string& dom, const std::string& id) { return element_text(dom, id); }

struct ViewedPage {
  nlohmann::json probe;
  std::string dom, log, requests;
};

ViewedPage view(const CliSandbox& box, const std::string& page) {
  const fs::path probe_page = with_probe(page, box.dir);
  const ChromiumRun run = run_chromium(probe_page, box.dir);
  return {probe_result(run.dom), run.dom, run.log, page_requests(run.netlog_path)};
}

TEST(CliCheckHtml, CertifiedAndFoldedMfemBeamGiveTheRightVerdictsInThePage) {
  if (!have_chromium()) GTEST_SKIP() << chromium_binary() << " not installed";
  if (report_viewer_script().empty()) GTEST_SKIP() << "built with -DHEXSWEEP_3D_VIEW=OFF";
  CliSandbox box("check_html_beam");
  const CliResult good = box.run("check '" + kThirdParty + "mfem-beam-hex-nurbs.mfem' --html good.html");
  ASSERT_EQ(good.code, 0) << good.err;
  const CliResult bad = box.run("check '" + folded_beam(box) + "' --html bad.html");
  ASSERT_EQ(bad.code, 5) << bad.err;
  EXPECT_NE(bad.err.find("1 patch(es) without a det J > 0 certificate"), std::string::npos) << bad.err;

  for (const char* name : {"good.html", "bad.html"}) {
    const ViewedPage v = view(box, box.path(name));
    SCOPED_TRACE(name);
    EXPECT_EQ(page_messages(v.log), "") << v.log;
    EXPECT_EQ(v.requests, "");
    ASSERT_TRUE(v.probe.is_object()) << v.log;
    EXPECT_EQ(v.probe["view"], "ready");
    EXPECT_EQ(v.probe["resources"], 0);
    EXPECT_NE(v.probe["check"].get<std::string>().rfind("ok:", 0), std::string::npos) << v.probe["check"];
    EXPECT_GT(v.probe["stats"]["non_background"].get<double>(), 0.03) << v.probe.dump();
    EXPECT_EQ(v.probe["ids"], nlohmann::json::array({0, 1}));
    ASSERT_EQ(v.probe["picks"].size(), 2u) << v.probe.dump();
    for (const auto& p : v.probe["picks"]) {
      EXPECT_EQ(p[1], p[0]);
      EXPECT_EQ(p[2], p[0]);
    }
    // Independent of the hook: the screenshot's canvas area is not blank.
    const std::string png = box.path(std::string(name) + ".png");
    const ChromiumRun shot = run_chromium(box.path(name), box.dir, "screenshot:" + png);
    EXPECT_EQ(shot.exit_code, 0) << shot.log;
    const auto& rc = v.probe["rect"];
    const std::string stats =
        png_region_stats(png, int(rc[0].get<double>()) + 2, int(rc[1].get<double>()) + 2,
                         int(rc[2].get<double>()) - 2, int(rc[3].get<double>()) - 2, {0xf4, 0xf6, 0xfa});
    double fraction = 0;
    int colours = 0;
    ASSERT_EQ(std::sscanf(stats.c_str(), "ok %lf %d", &fraction, &colours), 2) << stats;
    EXPECT_GT(fraction, 0.03) << stats;
    EXPECT_GT(colours, 10) << stats;
    EXPECT_EQ(html_text_of(v.dom, "hl-patches-count"), "2");
    const bool folded = std::string(name) == "bad.html";
    EXPECT_EQ(html_text_of(v.dom, "hl-patches-certified"), folded ? "1" : "2");
    EXPECT_NE(v.dom.find(folded ? "data-status=\"negative\" data-pick=\"0\""
                                : "data-status=\"certified\" data-pick=\"0\""),
              std::string::npos);
    EXPECT_NE(v.dom.find("data-status=\"certified\" data-pick=\"1\""), std::string::npos);
    // The uncertified patch's worst point is marked, and coloured by certificate it is red, the other green.
    EXPECT_EQ(v.probe["markers"], folded ? 1 : 0);
    ASSERT_EQ(v.probe["bound_pixels"].size(), 2u);
    for (const auto& bp : v.probe["bound_pixels"]) {
      ASSERT_TRUE(bp[1].is_array()) << v.probe.dump();
      const int r = bp[1][0], g = bp[1][1], b = bp[1][2];
      if (folded && bp[0] == 0)
        EXPECT_TRUE(r > 100 && r > 3 * g && r > 3 * b) << "patch 0 pixel " << bp[1];
      else
        EXPECT_TRUE(g > r && g > b) << "patch " << bp[0] << " pixel " << bp[1];
    }
  }
}

TEST(CliCheckHtml, GismoHexMeshAndSurfaceDeviationPages) {
  CliSandbox box("check_html_files");
  // G+Smo's Fichera corner: no topology in the file, four patches left-handed.
  CliResult r = box.run("check '" + kThirdParty + "gismo-fichera_u7p.xml' --html fichera.html");
  EXPECT_EQ(r.code, 5) << r.err;
  std::string page = slurp(box.path("fichera.html"));
  EXPECT_EQ(python_html_check(box.path("fichera.html")).rfind("ok ", 0), 0u);
  EXPECT_EQ(element_text(page, "hl-patches-certified"), "3");
  EXPECT_EQ(element_text(page, "hl-patches-count"), "7");
  size_t left = 0;
  const std::string cell =
      "<td class=\"l\">reverse one parameter direction (left-handed patch; G+Smo: fixOrientation)</td>";
  for (size_t at = page.find(cell); at != std::string::npos; at = page.find(cell, at + 1)) ++left;
  EXPECT_EQ(left, 4u);
  EXPECT_NE(page.find("interfaces and boundary derived from coinciding corners"), std::string::npos);
  EXPECT_NE(page.find("id=\"interface-table\""), std::string::npos);

  // A hex mesh: the block table links to the view; no patch cards.
  r = box.run("check '" + std::string(HEXSWEEP_TEST_DATA_DIR) + "/two_hexes.vtk' --html hex.html");
  EXPECT_EQ(r.code, 0) << r.err;
  page = slurp(box.path("hex.html"));
  EXPECT_EQ(python_html_check(box.path("hex.html")).rfind("ok ", 0), 0u);
  EXPECT_EQ(element_text(page, "hl-hexes"), "2");
  EXPECT_NE(
      page.find("<tr data-pick=\"0\"><td data-sort=\"0\">0</td><td class=\"l\">2 &times; 1 &times; 1</td>"),
      std::string::npos);
  EXPECT_EQ(page.find("id=\"hl-patches-certified\""), std::string::npos);
  // A hex mesh Gmsh wrote (MEDIT format): three 4 x 4 x 4 blocks in an L.
  r = box.run("check '" + kThirdParty + "gmsh-lshape_hex.mesh' --html gmsh.html");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote gmsh.html"), std::string::npos) << r.out;
  page = slurp(box.path("gmsh.html"));
  EXPECT_EQ(element_text(page, "hl-hexes"), "192");
  EXPECT_EQ(element_text(page, "hl-blocks"), "3");
  for (int b = 0; b < 3; ++b)
    EXPECT_NE(
        page.find("<tr data-pick=\"" + std::to_string(b) + "\"><td data-sort=\"" + std::to_string(b) + "\">" +
                  std::to_string(b) + "</td><td class=\"l\">4 &times; 4 &times; 4</td><td>64</td>"),
        std::string::npos);
  r = box.run("check '" + std::string(HEXSWEEP_TEST_DATA_DIR) + "/two_hexes.vtk' -s x.off");
  EXPECT_EQ(r.code, 3) << r.err;

  // -s: MFEM's beam is the box [0,8] x [0,1] x [0,1]; its outer faces lie on that box.
  const std::string surface = box.surface("beam.off", shapes::box(Vec3(0, 0, 0), Vec3(8, 1, 1), 8));
  r = box.run("check '" + kThirdParty + "mfem-beam-hex-nurbs.mfem' -s '" + surface +
              "' --html dev.html --json dev.json");
  EXPECT_EQ(r.code, 0) << r.err;
  page = slurp(box.path("dev.html"));
  EXPECT_LT(std::strtod(element_text(page, "hl-deviation-max").c_str(), nullptr), 1e-6);
  const nlohmann::json j = nlohmann::json::parse(slurp(box.path("dev.json")));
  EXPECT_LT(j["surface_deviation"]["max_rel"].get<double>(), 1e-8);
  EXPECT_EQ(page.find("not computed</td>"), std::string::npos) << "per-patch deviation cells must be filled";
  r = box.run("check '" + kThirdParty + "mfem-beam-hex-nurbs.mfem' -s '" + box.path("missing.off") + "'");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("missing.off"), std::string::npos);
}

}  // namespace
}  // namespace hexsweep::test
