// report.html in a real browser: Debian's headless chromium loads the page
// from disk with networking off, must log no console message or script error,
// and the rendered DOM must show the numbers of the report.json written next to it.
// Set HEXSWEEP_REPORT_SAMPLE_DIR to keep the sample report there (for looking at it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "html_checks.h"
#include "report/report_html.h"
#include "sample_report.h"

namespace hexsweep {
namespace {

namespace fs = std::filesystem;

const char* kChromium = "/usr/bin/chromium";

struct Loaded {
  std::string dom, log;
};

Loaded load_in_chromium(const fs::path& page, const fs::path& work) {
  const fs::path profile = work / "profile";
  fs::create_directories(profile);
  const fs::path dom = work / "dom.html", log = work / "chromium.log";
  std::ostringstream cmd;
  cmd << "timeout 90 " << kChromium
      << " --headless --no-sandbox --disable-gpu --disable-quic --no-first-run --disable-background-networking"
         " --disable-component-update --disable-sync --user-data-dir='"
      << profile.string() << "' --enable-logging=stderr --v=0 --dump-dom 'file://" << page.string() << "' > '"
      << dom.string() << "' 2> '" << log.string() << "'";
  const int rc = std::system(cmd.str().c_str());
  EXPECT_EQ(rc, 0) << cmd.str() << "\n" << test::read_text(log.string());
  return {test::read_text(dom.string()), test::read_text(log.string())};
}

// Lines of chromium's log that come from the page: console output or script errors.
std::string page_messages(const std::string& log) {
  std::istringstream in(log);
  std::string line, out;
  while (std::getline(in, line))
    if (line.find("CONSOLE") != std::string::npos || line.find("Uncaught") != std::string::npos ||
        line.find("SyntaxError") != std::string::npos)
      out += line + "\n";
  return out;
}

class ReportChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " not installed";
    const char* keep = std::getenv("HEXSWEEP_REPORT_SAMPLE_DIR");
    keep_ = keep && *keep;
    dir_ = keep_ ? fs::path(keep) : test::temp_dir("chromium");
    fs::create_directories(dir_);
    Eigen::VectorXi blocks;
    const HexMesh mesh = test::swept_u_tube(6, 4, 60, &blocks);
    const auto singular = test::singular_edges_of(mesh);
    pictures_ = report_pictures_from_hex(mesh, blocks, singular);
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
  const Loaded page = load_in_chromium(dir_ / "report.html", dir_);
  EXPECT_EQ(page_messages(page.log), "") << page.log;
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
  EXPECT_NEAR(number("hl-deviation-max") / 100, j["patches"]["surface_deviation"]["max_rel"].get<double>(), 5e-6);
  EXPECT_NEAR(number("hl-total-time"), j["timings_s"]["total"].get<double>(), 5e-3);
  // The per-patch table has a row per patch with its status.
  for (const auto& p : j["patches"]["per_patch"]) {
    const std::string row = "<tr data-status=\"" + p["status"].get<std::string>() + "\"><td data-sort=\"" +
                            std::to_string(p["id"].get<int>()) + "\">";
    EXPECT_NE(page.dom.find(row), std::string::npos) << row;
  }
  // Inline SVG survived parsing: 4 views plus charts.
  size_t svgs = 0;
  for (size_t at = page.dom.find("<svg"); at != std::string::npos; at = page.dom.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 7u);
}

TEST_F(ReportChromium, TamperedValueIsReportedOnTheConsole) {
  // Control experiment: the checks above can fail. Change one shown value only.
  std::string html = render_report_html(report_, pictures_);
  const std::string good = "data-key=\"hex.scaled_jacobian.min\" data-value=\"0.5432\"";
  const size_t at = html.find(good);
  ASSERT_NE(at, std::string::npos);
  html.replace(at, good.size(), "data-key=\"hex.scaled_jacobian.min\" data-value=\"0.6432\"");
  const fs::path path = dir_ / "tampered.html";
  {
    std::ofstream(path.string()) << html;
  }
  const Loaded page = load_in_chromium(path, dir_);
  EXPECT_NE(page_messages(page.log).find("hex.scaled_jacobian.min"), std::string::npos) << page.log;
  EXPECT_NE(page.dom.find("data-check=\"mismatch:hex.scaled_jacobian.min\""), std::string::npos);
  if (!keep_) fs::remove(path);
}

}  // namespace
}  // namespace hexsweep
