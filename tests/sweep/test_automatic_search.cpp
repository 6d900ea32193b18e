// The automatic constraint search (sweep/automatic_candidates.h): candidates
// are screened without the global untangler, the winner's mesh is exactly the
// one its constraints give when run directly, the warnings list every
// candidate and why the winner won, and the search budget stops it early.
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>

#include "field/sweep_config.h"
#include "field/sweep_config_json.h"
#include "shapes/branching.h"
#include "shapes/procedural.h"
#include "sweep/automatic_candidates.h"
#include "sweep/hexmesh_pipeline.h"

namespace hexsweep {
namespace {

HexmeshPipelineConfig coarse() {
  HexmeshPipelineConfig config;
  config.sweep.slices = 30;
  config.tetra.tet_size = 0.06;
  config.cells_across = 6;
  return config;
}

// For a cylinder: no local optimisation, so the screened meshes keep
// inverted hexes; the 5 % and 8 % end regions, no end faces (its flat caps
// would be them).
HexmeshPipelineConfig unoptimised_search() {
  HexmeshPipelineConfig config = coarse();
  config.hex.optimize.optimization_passes = 0;
  config.hex.optimize.smoothing_iterations = 0;
  config.automatic_radii = {0.05, 0.08};
  config.automatic_faces = false;
  return config;
}

// One thread: fewer ways for two runs to differ (see expect_same_mesh).
tbb::global_control one_thread() {
  return tbb::global_control(tbb::global_control::max_allowed_parallelism, 1);
}

// The winner's constraints as a user would give them: the slabs' selectors
// as a config, an end-region radius as the only automatic radius.
HexmeshPipelineResult run_directly(const SurfaceMesh& surface, const HexmeshPipelineConfig& automatic,
                                   const HexmeshPipelineResult& searched) {
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(searched.surface.mesh, automatic);
  for (const AutomaticCandidate& c : candidates)
    if (searched.constraints.description == "automatic: " + c.label) {
      HexmeshPipelineConfig direct = automatic;
      direct.sweep = c.sweep;
      direct.automatic_radii = {c.sweep.automatic_radius};
      direct.automatic_axes = false;
      direct.automatic_faces = false;
      return run_hexmesh_pipeline(surface, "direct", direct);
    }
  ADD_FAILURE() << "no candidate is called " << searched.constraints.description;
  return {};
}

// The same mesh: same hexes, same untangler decision, the same figures, and
// vertices within 1 % of the diagonal. Not bit for bit: the pipeline's
// stages vary in the last digits from run to run (docs/config.md), and a
// mesh the untangler worked on amplifies that.
void expect_same_mesh(const HexStageResult& a, const HexStageResult& b) {
  ASSERT_EQ(a.mesh.H.rows(), b.mesh.H.rows());
  EXPECT_TRUE(a.mesh.H == b.mesh.H);
  const double diagonal = (a.mesh.V.colwise().maxCoeff() - a.mesh.V.colwise().minCoeff()).norm();
  EXPECT_LT((a.mesh.V - b.mesh.V).cwiseAbs().maxCoeff(), 0.01 * diagonal);
  EXPECT_EQ(a.optimization.untangle_ran, b.optimization.untangle_ran);
  EXPECT_NEAR(a.quality.mean, b.quality.mean, 0.01);
}

TEST(AutomaticSearch, WinnerIsWhatItsConstraintsGiveDirectly) {
  const auto threads = one_thread();
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.automatic_radii = {0.02};  // then the three slabs; the first is good enough
  config.automatic_faces = false;   // (EndFacesOfABeam below)
  const HexmeshPipelineResult r = run_hexmesh_pipeline(box, "box", config);
  const std::string& why = r.warnings.back();
  std::cout << why << "\n";
  // Every candidate up to the winner is listed with its figures, and the reason.
  EXPECT_EQ(why.rfind("automatic constraints tried (ranked without the global untangler): ", 0), 0u) << why;
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(r.surface.mesh, config);
  ASSERT_EQ(candidates.size(), 4u);
  EXPECT_NE(why.find(candidates[0].label + ": "), std::string::npos) << why;
  EXPECT_NE(why.find("; kept " + r.constraints.description.substr(11) + ": "), std::string::npos) << why;
  EXPECT_NE(why.find(" inverted, min SJ "), std::string::npos) << why;
  EXPECT_NE(why.find("mean SJ"), std::string::npos) << why;
  EXPECT_EQ(r.hex.quality.inverted, 0);
  expect_same_mesh(r.hex, run_directly(box, config, r).hex);
}

TEST(AutomaticSearch, WinnerWithInvertedHexesIsUntangledAndReproducible) {
  // No local optimisation on a cylinder swept corner to corner: the screened meshes
  // keep inverted hexes, so the winner runs again with the untangler.
  const auto threads = one_thread();
  const SurfaceMesh cylinder = shapes::cylinder(1.0, 4.0, 24);
  HexmeshPipelineConfig config = unoptimised_search();
  config.automatic_axes = false;
  // A short untangler (the path matters here, not how far it gets).
  config.hex.optimize.untangle_config.max_steps = 8;
  config.hex.optimize.untangle_config.max_region_growths = 0;
  const HexmeshPipelineResult r = run_hexmesh_pipeline(cylinder, "cylinder", config);
  const std::string& why = r.warnings.back();
  std::cout << why << "\n";
  if (!r.hex.optimization.untangle_ran) GTEST_SKIP() << "no inverted hex left to untangle: " << why;
  EXPECT_NE(why.find("; run again with the global untangler: "), std::string::npos) << why;
  expect_same_mesh(r.hex, run_directly(cylinder, config, r).hex);
}

TEST(AutomaticSearch, BudgetStopsStartingCandidates) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.automatic_radii = {};  // the three slabs only
  config.automatic_faces = false;
  config.automatic_good_enough = 2;  // unreachable: without a budget, all three run
  config.automatic_budget_seconds = 1e-6;
  config.automatic_width = 1;  // one at a time (side by side, the first wave would run in full)
  const HexmeshPipelineResult r = run_hexmesh_pipeline(box, "box", config);
  const std::string& why = r.warnings.back();
  std::cout << why << "\n";
  EXPECT_NE(why.find("not tried: the search budget of 1e-06 s was used up"), std::string::npos) << why;
  // Candidates ran until the first hex mesh, no further.
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(r.surface.mesh, config);
  EXPECT_EQ(why.find(candidates.back().label), std::string::npos) << why;
}

// The time limit reached while the first candidate starts its hex stage
// (the progress callback waits for it there): that candidate's optimiser
// stops at once with what it has, the mesh is kept, no further candidate is
// started, and the warnings and the search record say so.
TEST(AutomaticSearch, TimeLimitKeepsTheBestSoFarAndStartsNoMoreCandidates) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.automatic_radii = {};  // the three slabs only
  config.automatic_faces = false;
  config.automatic_good_enough = 2;  // unreachable: without a limit, all three run
  config.automatic_width = 1;        // one at a time: the limit is checked between waves
  config.deadline = Deadline::in_seconds(3);
  const Deadline limit = config.deadline;
  bool waited = false;
  config.progress = [&](const std::string& what, int, int) {
    if (what.rfind("hexes", 0) == 0 && !waited) {
      waited = true;
      while (!limit.expired()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  };
  const HexmeshPipelineResult r = run_hexmesh_pipeline(box, "box", config);
  ASSERT_TRUE(waited);
  ASSERT_TRUE(r.search);
  EXPECT_GT(r.hex.mesh.H.rows(), 0);
  EXPECT_EQ(r.hex.optimization.stopped_at_deadline, "smoothing");
  ASSERT_EQ(r.search->candidates.size(), 3u);
  EXPECT_EQ(r.search->candidates[0].status, "ranked");
  for (size_t k = 1; k < 3; ++k) {
    EXPECT_EQ(r.search->candidates[k].status, "not tried");
    EXPECT_EQ(r.search->candidates[k].error, "the time limit was reached");
  }
  EXPECT_EQ(r.search->winner, r.search->candidates[0].label);
  ASSERT_EQ(r.time_limit_notes.size(), 2u);
  EXPECT_NE(r.time_limit_notes[0].find("2 of 3 candidates not tried"), std::string::npos)
      << r.time_limit_notes[0];
  EXPECT_NE(r.time_limit_notes[1].find("the optimiser stopped in its smoothing"), std::string::npos)
      << r.time_limit_notes[1];
  int lines = 0;
  for (const std::string& w : r.warnings) lines += w.rfind("time limit: ", 0) == 0;
  EXPECT_EQ(lines, 2);
}

// Reached before any hex mesh exists: a TimeLimitError naming the stage and
// what to change.
TEST(AutomaticSearch, TimeLimitBeforeAnyHexMeshIsATypedError) {
  const SurfaceMesh box = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.deadline = Deadline::in_seconds(3);
  const Deadline limit = config.deadline;
  config.progress = [&](const std::string& what, int, int) {
    if (what.rfind("slices", 0) == 0)
      while (!limit.expired()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  };
  try {
    run_hexmesh_pipeline(box, "box", config);
    FAIL() << "no TimeLimitError";
  } catch (const TimeLimitError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.code(), ExitCode::time_limit);
    EXPECT_EQ(m.rfind("time limit of 3 s reached after stage slices (before layouts) before a hex mesh "
                      "existed; raise --time-limit",
                      0),
              0u)
        << m;
    EXPECT_NE(m.find("sweep config (-c"), std::string::npos) << m;
  }
}

TEST(AutomaticSearch, ExtremityDesignsComeFirstAndSweepJsonReproducesTheWinnerExactly) {
  const auto threads = one_thread();
  const SurfaceMesh y = shapes::y_shape(0.12);
  HexmeshPipelineConfig config = coarse();
  config.automatic_radii = {0.05};
  config.automatic_axes = false;
  config.automatic_extremity_mins = 1;
  config.automatic_faces = false;    // its flat arm ends would add end-face designs
  config.automatic_good_enough = 2;  // unreachable: every candidate runs and is ranked
  const HexmeshPipelineResult r = run_hexmesh_pipeline(y, "y", config);
  std::cout << r.warnings.back() << "\n";
  // Three extremities (the stem's end and the two tips): min on the first, max on the others.
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(r.surface.mesh, config);
  ASSERT_EQ(candidates.size(), 2u);
  EXPECT_EQ(candidates[0].kind, AutomaticCandidate::Kind::extremities);
  EXPECT_EQ(candidates[0].sweep.min.size(), 1u);
  EXPECT_EQ(candidates[0].sweep.max.size(), 2u);
  EXPECT_EQ(candidates[1].kind, AutomaticCandidate::Kind::end_regions);
  bool listed = false;
  for (const std::string& w : r.warnings)
    listed = listed || w.rfind("automatic search: 3 extremities", 0) == 0;
  EXPECT_TRUE(listed);
  // Every candidate recorded with its figures; the winner is the best by candidate_rank.
  ASSERT_TRUE(r.search);
  ASSERT_EQ(r.search->candidates.size(), 2u);
  EXPECT_EQ("automatic: " + r.search->winner, r.constraints.description);
  for (const CandidateRecord& c : r.search->candidates) {
    EXPECT_EQ(c.status, "ranked") << c.label;
    EXPECT_GT(c.blocks, 0) << c.label;
  }
  // Tip to tip, the third arm is a dead-end bulge the sweep misses; the
  // extremity design sweeps it as a branch and wins on fidelity.
  EXPECT_GT(r.search->candidates[1].volume_error, 0.1);
  EXPECT_EQ(r.search->winner, candidates[0].label);
  // Why: it fills the shape, or (when the tip-to-tip design misses more
  // than the gross-miss bound, candidate_rank) the other misses too much.
  const bool gross = std::max(r.search->candidates[1].volume_error, r.search->candidates[1].input_to_hex) >
                     config.automatic_gross_miss;
  EXPECT_EQ(r.search->reason.rfind(gross ? "the other misses more than" : "it fills the shape", 0), 0u)
      << r.search->reason;
  EXPECT_TRUE(r.branching);
  // The winner's design written as sweep.json and read back: the same mesh, bit for bit.
  const SweepConfig read = parse_sweep_config(sweep_config_json(r.sweep_used, "test"), "sweep.json");
  HexmeshPipelineConfig direct = config;
  direct.sweep = read;
  const HexmeshPipelineResult again = run_hexmesh_pipeline(y, "y again", direct);
  EXPECT_FALSE(again.search);
  ASSERT_EQ(again.hex.mesh.H.rows(), r.hex.mesh.H.rows());
  EXPECT_TRUE(again.hex.mesh.H == r.hex.mesh.H);
  EXPECT_TRUE(again.hex.mesh.V == r.hex.mesh.V);
  EXPECT_EQ(again.hex.quality.inverted, r.hex.quality.inverted);
}

// A beam is a CAD part whose geodesic diameter runs corner to corner: the
// end-face design puts min and max on its two small end faces (not on the
// geodesic discs around the corners, which straddle three faces and their
// creases), comes before the end regions, and is the one kept.
TEST(AutomaticSearch, EndFacesOfABeamComeFirstAndWin) {
  const auto threads = one_thread();
  const SurfaceMesh beam = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  const std::vector<AutomaticCandidate> candidates = automatic_candidates(beam, config);
  ASSERT_FALSE(candidates.empty());
  int faces = 0;
  for (const AutomaticCandidate& c : candidates) faces += c.kind == AutomaticCandidate::Kind::end_faces;
  EXPECT_GE(faces, 1);
  EXPECT_LE(faces, 4);
  const AutomaticCandidate& first = candidates.front();
  ASSERT_EQ(first.kind, AutomaticCandidate::Kind::end_faces);
  ASSERT_EQ(first.sweep.min.size(), 1u);
  ASSERT_EQ(first.sweep.max.size(), 1u);
  EXPECT_EQ(first.sweep.min[0].kind, Selector::Kind::face);
  const double x0 = first.sweep.min[0].center.x(), x1 = first.sweep.max[0].center.x();
  EXPECT_NEAR(std::min(x0, x1), 0.0, 1e-12);
  EXPECT_NEAR(std::max(x0, x1), 3.0, 1e-12);
  const HexmeshPipelineResult r = run_hexmesh_pipeline(beam, "beam", config);
  std::cout << r.warnings.back() << "\n";
  EXPECT_EQ(r.constraints.description, "automatic: " + first.label);
  EXPECT_EQ(r.hex.quality.inverted, 0);
  EXPECT_GT(r.hex.quality.min, 0.5);
  EXPECT_LT(r.hex.fidelity.volume_error, 0.01);
  // A smooth surface has no crease-bounded end face.
  for (const AutomaticCandidate& c : automatic_candidates(shapes::torus(3.0, 1.0, 24), config))
    EXPECT_NE(c.kind, AutomaticCandidate::Kind::end_faces) << c.label;
}

// Candidates side by side (automatic_width) are ranked in the order given as
// if run one at a time: the same candidates ranked with the same figures,
// the same winner, the same mesh. The beam's first candidate (its end faces)
// is good enough, so in a wave of three the other two ran but are discarded
// unranked, and the rest are not tried.
TEST(AutomaticSearch, CandidatesSideBySideKeepTheMeshOfOneAtATime) {
  const tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 2);
  const SurfaceMesh beam = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.automatic_width = 1;
  const HexmeshPipelineResult narrow = run_hexmesh_pipeline(beam, "beam", config);
  config.automatic_width = 3;
  const HexmeshPipelineResult wide = run_hexmesh_pipeline(beam, "beam", config);
  ASSERT_TRUE(narrow.search && wide.search);
  EXPECT_EQ(narrow.search->width, 1);
  EXPECT_EQ(wide.search->width, 3);
  EXPECT_EQ(wide.search->winner, narrow.search->winner);
  EXPECT_EQ(wide.search->reason, narrow.search->reason);
  const std::vector<CandidateRecord>& a = narrow.search->candidates;
  const std::vector<CandidateRecord>& b = wide.search->candidates;
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 4u);
  size_t ranked = 0;
  while (ranked < a.size() && a[ranked].status == "ranked") ++ranked;
  ASSERT_GE(ranked, 1u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].label, b[i].label);
    if (i < ranked) {
      EXPECT_EQ(b[i].status, "ranked");
      EXPECT_EQ(a[i].inverted, b[i].inverted);
      EXPECT_EQ(a[i].folded_inside, b[i].folded_inside);
      EXPECT_EQ(a[i].blocks, b[i].blocks);
      EXPECT_NEAR(a[i].min_sj, b[i].min_sj, 0.01);
    } else {
      EXPECT_EQ(a[i].status, "not tried") << a[i].label;
      // In the good one's wave: run, not ranked.
      const bool same_wave = i < (ranked + 2) / 3 * 3;
      EXPECT_EQ(b[i].status, same_wave ? "not ranked" : "not tried") << b[i].label;
    }
  }
  EXPECT_EQ(a[ranked - 1].label, narrow.search->winner);
  expect_same_mesh(narrow.hex, wide.hex);
  EXPECT_EQ(wide.hex.quality.inverted, 0);
}

}  // namespace
}  // namespace hexsweep

namespace hexsweep {
namespace {

// A valid candidate (no inverted or folded hex, filling the shape) that is
// not good enough stops the search automatic_after_valid candidates later:
// with a good-enough bar no mesh reaches, the beam's end faces (valid) and
// one candidate after them are ranked, the rest not tried, and the reason
// names the rule. With the rule off (-1) every candidate is ranked.
TEST(AutomaticSearch, SearchStopsSoonAfterTheFirstValidCandidate) {
  const auto threads = one_thread();
  const SurfaceMesh beam = shapes::box(Vec3::Zero(), Vec3(3, 1, 1), 6);
  HexmeshPipelineConfig config = coarse();
  config.automatic_good_enough = 2;  // above any scaled Jacobian
  const HexmeshPipelineResult r = run_hexmesh_pipeline(beam, "beam", config);
  ASSERT_TRUE(r.search);
  const std::vector<CandidateRecord>& c = r.search->candidates;
  ASSERT_GE(c.size(), 4u);
  size_t first_valid = c.size();
  for (size_t i = 0; i < c.size() && first_valid == c.size(); ++i)
    if (c[i].status == "ranked" && c[i].inverted == 0 && c[i].folded_inside == 0 &&
        std::max(c[i].volume_error, c[i].input_to_hex) <= config.fidelity_limit)
      first_valid = i;
  ASSERT_LT(first_valid, c.size()) << "the beam has a valid candidate";
  // Then candidates that failed (they do not count), one more ranked, and
  // the rest not tried.
  size_t next_ranked = first_valid + 1;
  while (next_ranked < c.size() && c[next_ranked].status == "failed") ++next_ranked;
  ASSERT_LT(next_ranked + 1, c.size()) << "the beam's first valid candidate should come early";
  EXPECT_EQ(c[next_ranked].status, "ranked");
  for (size_t i = next_ranked + 1; i < c.size(); ++i) {
    EXPECT_EQ(c[i].status, "not tried") << c[i].label;
    EXPECT_NE(c[i].error.find("was valid"), std::string::npos) << c[i].error;
  }
  EXPECT_NE(r.search->reason.find("the first valid one"), std::string::npos) << r.search->reason;
  EXPECT_EQ(r.hex.quality.inverted, 0);

  config.automatic_after_valid = -1;
  const HexmeshPipelineResult all = run_hexmesh_pipeline(beam, "beam", config);
  ASSERT_TRUE(all.search);
  for (const CandidateRecord& k : all.search->candidates) EXPECT_NE(k.status, "not tried") << k.label;
}

// While screening, before any candidate is valid, the first candidate that
// fills the shape but keeps a few inverted or folded hexes runs again at once
// with the full hex stage (automatic_finish): every candidate keeps its
// screened figures (the ranking does not change), the warnings give the full
// run's, and the stop rules judge the full run.
TEST(AutomaticSearch, FirstFillingCandidateWithFewDefectsIsFinishedAtOnce) {
  const auto threads = one_thread();
  const SurfaceMesh cylinder = shapes::cylinder(1.0, 4.0, 24);
  HexmeshPipelineConfig config = unoptimised_search();
  config.automatic_finish_defects = 1000;  // any count, for this test
  config.fidelity_limit = 0.08;            // the coarse end regions miss 5-6 %
  config.automatic_finish = false;
  const HexmeshPipelineResult screened = run_hexmesh_pipeline(cylinder, "cylinder", config);
  ASSERT_TRUE(screened.search);
  const std::vector<CandidateRecord>& a = screened.search->candidates;
  size_t k = a.size();
  for (size_t i = 0; i < a.size() && k == a.size(); ++i) {
    EXPECT_FALSE(a[i].untangled);
    if (a[i].status != "ranked") continue;
    const bool fills = std::max(a[i].volume_error, a[i].input_to_hex) <= config.fidelity_limit;
    if (fills && a[i].inverted + a[i].folded_inside == 0) break;  // valid first: nothing to finish
    if (fills) k = i;
  }
  ASSERT_LT(k, a.size()) << "a candidate must fill the cylinder with inverted or folded hexes: "
                         << screened.warnings.back();

  config.automatic_finish = true;
  const HexmeshPipelineResult r = run_hexmesh_pipeline(cylinder, "cylinder", config);
  ASSERT_TRUE(r.search);
  const std::vector<CandidateRecord>& b = r.search->candidates;
  ASSERT_GT(b.size(), k);
  for (size_t i = 0; i <= k; ++i) {
    EXPECT_EQ(b[i].label, a[i].label);
    EXPECT_EQ(b[i].untangled, i == k) << b[i].label;
    EXPECT_EQ(b[i].inverted, a[i].inverted) << b[i].label;
    EXPECT_EQ(b[i].folded_inside, a[i].folded_inside) << b[i].label;
  }
  for (size_t i = k + 1; i < b.size(); ++i) EXPECT_FALSE(b[i].untangled) << b[i].label;
  const std::string& why = r.warnings.back();
  std::cout << why << "\n";
  EXPECT_NE(why.find(a[k].label + ": " + std::to_string(a[k].inverted) + " inverted"), std::string::npos)
      << why;
  EXPECT_NE(why.find(", with the untangler "), std::string::npos) << why;
  // Kept on its full run: as the screened winner (not run a third time), or
  // against the winner's delivered mesh (measured: the 5 % end regions, 0
  // inverted and min SJ 0.175 finished, over the 8 %'s 0.050).
  if (r.search->winner == a[k].label) {
    EXPECT_TRUE(why.find("; run again with the global untangler: ") == std::string::npos ||
                why.find(a[k].label + ", run with the global untangler at once, kept instead") !=
                    std::string::npos)
        << why;
    EXPECT_NE(r.search->reason.find("run with the global untangler"), std::string::npos) << r.search->reason;
  }
  // The same mesh as its constraints give directly, finished or not.
  expect_same_mesh(r.hex, run_directly(cylinder, config, r).hex);
}

}  // namespace
}  // namespace hexsweep
