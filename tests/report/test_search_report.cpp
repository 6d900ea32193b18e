// report.json `automatic_search` (docs/report-schema.md): written, read back,
// shown on the page; a report without it reads as before.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "report/report_html.h"
#include "report/run_report.h"
#include "sample_report.h"

using namespace hexsweep;

namespace {

RunReport sample() {
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::swept_u_tube(2, 2, 12, &blocks);
  return test::sample_report(mesh, 15, 120);
}

SearchReport sample_search() {
  SearchReport a;
  a.winner = "extremities: min on 1 of 3 (0, 0, -2), max on the other 2";
  a.reason =
      "it fills the shape (volume error and input->hex distance within 5%), the other does not than the next "
      "best";
  a.screened = true;
  a.extremities =
      "3 extremities (24 local maxima of the mean geodesic distance; geodesic diameter 5.08): ...";
  a.width = 2;
  // label, status, error, inverted, folded_inside, blocks, min SJ, mean SJ,
  // volume error, input->hex, seconds
  SearchReport::Candidate won{a.winner, "ranked", "", 0, 0, 22, 0.44, 0.85, 0.029, 0.006, 3.8, {}};
  SearchReport::Candidate lost{"end regions 5%", "ranked", "", 0, 3, 7, 0.47, 0.87, 0.206, 0.24, 2.0, {}};
  SearchReport::Candidate failed{
      "end regions 2%", "failed", "level set 12 has 2 boundary loops", {}, {}, {}, {}, {}, {}, {}, 1.5, {}};
  SearchReport::Candidate skipped{"slabs across principal axis 1 (0, 0, 1)",
                                  "not tried",
                                  "an earlier candidate was good enough",
                                  {},
                                  {},
                                  {},
                                  {},
                                  {},
                                  {},
                                  {},
                                  {},
                                  {}};
  won.untangled = true;  // also run with the untangler at once (automatic_finish)
  lost.untangled = false;
  a.candidates = {won, lost, failed, skipped};
  return a;
}

TEST(SearchReport, RoundTripsAndShowsEveryCandidate) {
  RunReport r = sample();
  r.automatic_search = sample_search();
  const nlohmann::json j = to_json(r);
  const nlohmann::json& a = j["automatic_search"];
  ASSERT_EQ(a["candidates"].size(), 4u);
  EXPECT_EQ(a["candidates"][0]["blocks"], 22);
  EXPECT_EQ(a["candidates"][1]["folded_inside"], 3);
  EXPECT_EQ(a["width"], 2);
  EXPECT_TRUE(a["candidates"][2]["inverted"].is_null());  // failed: no figures, never zeros
  EXPECT_EQ(a["candidates"][2]["error"], "level set 12 has 2 boundary loops");
  EXPECT_TRUE(a["candidates"][3]["seconds"].is_null());
  EXPECT_TRUE(a["candidates"][0]["error"].is_null());
  EXPECT_EQ(a["candidates"][0]["untangled"], true);
  EXPECT_EQ(a["candidates"][1]["untangled"], false);
  EXPECT_TRUE(a["candidates"][2]["untangled"].is_null());
  const RunReport back = report_from_json(j, "report.json");
  ASSERT_TRUE(back.automatic_search);
  EXPECT_EQ(back.automatic_search->winner, r.automatic_search->winner);
  EXPECT_EQ(back.automatic_search->candidates[1].volume_error, 0.206);
  EXPECT_EQ(to_json(back), j);
  const std::string page = render_report_html(r, ReportPictures{}, ReportHtmlOptions{});
  EXPECT_NE(page.find("id=\"automatic-search\""), std::string::npos);
  EXPECT_NE(page.find("2 candidates ran side by side"), std::string::npos);
  EXPECT_NE(page.find("<th>folded inside</th>"), std::string::npos);
  EXPECT_NE(page.find("ranked, with the untangler"), std::string::npos);
  for (const auto& c : r.automatic_search->candidates)
    EXPECT_NE(page.find(c.label), std::string::npos) << c.label;
}

TEST(SearchReport, AbsentOrNullReadsAsNone) {
  RunReport r = sample();
  nlohmann::json j = to_json(r);
  EXPECT_TRUE(j["automatic_search"].is_null());
  j.erase("automatic_search");
  EXPECT_FALSE(report_from_json(j, "old.json").automatic_search);
  // A search written before folded_inside, untangled and width existed reads as unknown.
  RunReport with = sample();
  with.automatic_search = sample_search();
  nlohmann::json old = to_json(with);
  old["automatic_search"].erase("width");
  for (nlohmann::json& c : old["automatic_search"]["candidates"]) {
    c.erase("folded_inside");
    c.erase("untangled");
  }
  const RunReport read = report_from_json(old, "old.json");
  ASSERT_TRUE(read.automatic_search);
  EXPECT_FALSE(read.automatic_search->width);
  EXPECT_FALSE(read.automatic_search->candidates[1].folded_inside);
  EXPECT_FALSE(read.automatic_search->candidates[0].untangled);
  EXPECT_EQ(read.automatic_search->candidates[1].blocks, 7);
  j["automatic_search"] = {{"winner", 3}};
  EXPECT_ANY_THROW(report_from_json(j, "bad.json"));
}

}  // namespace
