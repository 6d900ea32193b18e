// The sweep section of report.html (report/sweep_graph_svg.h) and the
// branching fields of report.json: closures, branch u ranges and saddle kinds
// round-trip, reports without them still read, and the graph draws exactly
// what the report holds (a bar per branch, a connector per event, a loop per
// closure), with an event's branches on neighbouring lanes.
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "report/run_report.h"
#include "report/sweep_graph_svg.h"

namespace hexsweep {
namespace {

// The theta shape's sweep as hexsweep reported it (tests/sweep/test_closed_sweep.cpp):
// two branches from the cuts merge, the middle bar splits into two that end at the cuts.
HexReport::Branching theta_like() {
  HexReport::Branching b;
  auto branch = [](int l0, int l1, double u0, double u1, std::string start, std::string end) {
    HexReport::Branching::Branch x;
    x.first_level = l0, x.last_level = l1, x.u = {u0, u1};
    x.slices = l1 - l0 + 1, x.layers = 30, x.resolution = {4, 13, 1};
    x.start = std::move(start), x.end = std::move(end);
    return x;
  };
  b.branches = {branch(0, 41, 0.0025, 0.2075, "cut cuts[0]", "merge 0"),
                branch(0, 41, 0.0025, 0.2075, "cut cuts[1]", "merge 0"),
                branch(42, 157, 0.213, 0.787, "merge 0", "split 1"),
                branch(158, 199, 0.7925, 0.9975, "split 1", "cut cuts[0]"),
                branch(158, 199, 0.7925, 0.9975, "split 1", "cut cuts[1]")};
  b.events = {{"merge", 0.2102, {0, 1}, {2}, 438, 78, 0}, {"split", 0.7898, {2}, {3, 4}, 292, 52, 0}};
  b.closures = {{"cuts[0]", 3, 0, 0}, {"cuts[1]", 4, 1, 2}};
  return b;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The y of branch k's bar.
double bar_y(const std::string& svg, int k) {
  std::smatch m;
  const std::regex re("<rect class=\"branch\" data-branch=\"" + std::to_string(k) + "\" x=\"[^\"]*\" y=\"([^\"]*)\"");
  if (!std::regex_search(svg, m, re)) return -1;
  return std::stod(m[1]);
}

TEST(SweepGraph, DrawsEveryBranchEventAndClosureWithEventPartsOnNeighbouringLanes) {
  const HexReport::Branching b = theta_like();
  const std::string svg = sweep_graph_svg(b);
  EXPECT_EQ(count(svg, "<rect class=\"branch\""), 5);
  EXPECT_EQ(count(svg, "<g class=\"event\""), 2);
  EXPECT_EQ(count(svg, "<path class=\"closure\" data-cut=\"cuts[0]\""), 1);
  EXPECT_EQ(count(svg, "<path class=\"closure\" data-cut=\"cuts[1]\""), 1);
  EXPECT_NE(svg.find("turned by 2 quarter(s)"), std::string::npos);
  // Lanes: 26 px apart; the two parts of the split on adjacent lanes.
  const double y3 = bar_y(svg, 3), y4 = bar_y(svg, 4);
  ASSERT_GT(y3, 0);
  ASSERT_GT(y4, 0);
  EXPECT_NEAR(std::abs(y3 - y4), 26.0, 1e-6);
  // Every branch on its own lane.
  for (int a = 0; a < 5; ++a)
    for (int c = a + 1; c < 5; ++c) EXPECT_NE(bar_y(svg, a), bar_y(svg, c)) << a << " " << c;
}

TEST(SweepGraph, OlderReportsWithoutUAreDrawnByLevel) {
  HexReport::Branching b = theta_like();
  for (auto& x : b.branches) x.u = {-1, -1};
  b.closures.clear();
  const std::string svg = sweep_graph_svg(b);
  EXPECT_EQ(count(svg, "<rect class=\"branch\""), 5);
  EXPECT_NE(svg.find(">level</text>"), std::string::npos);
  EXPECT_EQ(count(svg, "<path class=\"closure\""), 0);
}

TEST(SweepGraph, SectionOnlyForBranchingSweepsAndItsTablesHoldTheReport) {
  RunReport r;
  EXPECT_EQ(sweep_section_html(r), "");
  r.hex = HexReport{};
  EXPECT_EQ(sweep_section_html(r), "");
  r.hex->branching = theta_like();
  const std::string html = sweep_section_html(r);
  EXPECT_NE(html.find("5 branches, 1 split, 1 merge, closed across 2 cuts"), std::string::npos);
  EXPECT_NE(html.find("<td class=\"l\">cut cuts[1]</td>"), std::string::npos);
  EXPECT_EQ(count(html, "<tr><td class=\"l\">cuts["), 2);  // the closures table
}

TEST(SweepGraph, ClosuresBranchRangesAndSaddleKindsRoundTrip) {
  RunReport r;
  r.slices = SlicesReport{200, {{0.2102, {{-2.45, 0.0, 0.0}}, "merge", true}, {0.5, {{0.0, 0.0, 0.0}}, "split", false}}};
  r.hex = HexReport{};
  r.hex->branching = theta_like();
  const RunReport back = report_from_json(to_json(r));
  ASSERT_TRUE(back.hex && back.hex->branching);
  const auto& b = *back.hex->branching;
  ASSERT_EQ(b.closures.size(), 2u);
  EXPECT_EQ(b.closures[1].cut, "cuts[1]");
  EXPECT_EQ(b.closures[1].from, 4);
  EXPECT_EQ(b.closures[1].to, 1);
  EXPECT_EQ(b.closures[1].rotation, 2);
  EXPECT_EQ(b.branches[3].u[0], 0.7925);
  EXPECT_EQ(b.branches[3].end, "cut cuts[0]");
  ASSERT_EQ(back.slices->saddles.size(), 2u);
  EXPECT_EQ(back.slices->saddles[0].kind, "merge");
  EXPECT_TRUE(back.slices->saddles[0].on_surface);
  EXPECT_FALSE(back.slices->saddles[1].on_surface);
  // A report from before these fields: they read as absent.
  nlohmann::json j = to_json(r);
  j["hex"]["branching"].erase("closures");
  for (auto& x : j["hex"]["branching"]["branches"]) x.erase("u");
  for (auto& s : j["slices"]["saddles"]) s.erase("kind"), s.erase("on_surface");
  const RunReport old = report_from_json(j);
  EXPECT_TRUE(old.hex->branching->closures.empty());
  EXPECT_EQ(old.hex->branching->branches[0].u[0], -1);
  EXPECT_EQ(old.slices->saddles[0].kind, "");
}

}  // namespace
}  // namespace hexsweep
