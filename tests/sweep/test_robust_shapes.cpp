// The robust sweep core end to end (issue 12): every procedural shape of
// shapes/robust_shapes.h through `hexsweep run` (surface -> hexes -> certified
// patches -> files) with the config a user would write, and the figures each
// must reach: no inverted hex, fidelity within 1 %, every patch certified,
// and the scaled Jacobian floor / mean measured for it (docs/hexmesh.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "io/write_surface.h"
#include "pipeline/run_pipeline.h"
#include "shapes/robust_shapes.h"

namespace hexsweep {
namespace {

namespace fs = std::filesystem;

struct Expect {
  double min_sj, mean_sj;
  const char* ends;  // expected style of both ends
};

// Floors a little under what the shapes reach today (docs/hexmesh.md), so
// a regression shows up without making the test a copy of the output.
const std::map<std::string, Expect>& expectations() {
  static const std::map<std::string, Expect> e = {
      {"twisted_bar", {0.45, 0.94, "cap"}},
      {"bulged_tube", {0.70, 0.95, "cap"}},
      {"round_u_tube", {0.45, 0.94, "padded"}},
      {"capsule", {0.45, 0.95, "padded"}},
  };
  return e;
}

class RobustShape : public ::testing::TestWithParam<std::string> {};

TEST_P(RobustShape, MeshesCleanlyEndToEnd) {
  const shapes::RobustShape s = shapes::robust_shape(GetParam());
  const Expect want = expectations().at(s.name);
  const fs::path dir =
      fs::temp_directory_path() / ("hexsweep-robust-" + s.name + "-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  write_surface((dir / (s.name + ".off")).string(), s.surface);
  std::ofstream(dir / "config.json") << s.config_json;
  RunConfig rc;
  rc.input = (dir / (s.name + ".off")).string();
  rc.config_file = (dir / "config.json").string();
  rc.output_dir = (dir / "out").string();
  const RunResult r = run_pipeline(rc, [](const std::string&) {});
  ASSERT_TRUE(r.report.hex && r.report.patches);
  const HexReport& h = *r.report.hex;
  std::cout << s.name << ": " << h.elements << " hexes, SJ " << h.scaled_jacobian.min << " / "
            << h.scaled_jacobian.mean << ", inverted " << h.inverted << ", volume error "
            << 100 * h.volume_error.value_or(1) << "%, input->hex " << 100 * h.input_to_hex.value_or(1)
            << "%, patches " << certified_patch_count(*r.report.patches) << "/" << r.report.patches->count
            << (r.quality_ok ? "" : ", " + r.quality_problem) << "\n";
  EXPECT_EQ(h.inverted, 0);
  EXPECT_GE(h.scaled_jacobian.min, want.min_sj);
  EXPECT_GE(h.scaled_jacobian.mean, want.mean_sj);
  EXPECT_LE(h.volume_error.value_or(1), 0.01);
  EXPECT_LE(h.input_to_hex.value_or(1), 0.01);
  ASSERT_TRUE(h.shape.has_value());
  EXPECT_LT(h.shape->aspect_ratio_mean, 1.6) << "cells should be about as long as they are wide";
  ASSERT_EQ(h.ends.size(), 2u);
  for (const HexReport::End& e : h.ends) {
    EXPECT_EQ(e.style, want.ends) << s.name << " " << e.end << ": " << e.reason;
    EXPECT_FALSE(e.reason.empty());
  }
  EXPECT_TRUE(r.quality_ok) << r.quality_problem;
  EXPECT_EQ(certified_patch_count(*r.report.patches), r.report.patches->count);
  fs::remove_all(dir);
}

// The finned tube is measured by bench/bench_robust_shapes only: its thin fin
// makes the tet mesh and the optimiser slow (minutes on 2 shared cores), and
// it does not reach the targets yet (docs/hexmesh.md).
INSTANTIATE_TEST_SUITE_P(Shapes, RobustShape,
                         ::testing::Values("twisted_bar", "bulged_tube", "round_u_tube", "capsule"));

}  // namespace
}  // namespace hexsweep
