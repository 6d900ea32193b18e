// report.json: round trip, nulls for what was not computed, schema errors, peak memory.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "mesh/error.h"
#include "report/run_report.h"
#include "sample_report.h"

namespace hexsweep {
namespace {

RunReport sample() {
  Eigen::VectorXi blocks;
  const HexMesh mesh = test::swept_u_tube(2, 2, 12, &blocks);
  return test::sample_report(mesh, 15, 120);
}

TEST(RunReport, RoundTripIsExact) {
  const RunReport r = sample();
  const nlohmann::json j = to_json(r);
  // Through text, as a file would go.
  const RunReport back = report_from_json(nlohmann::json::parse(j.dump(2)));
  EXPECT_EQ(to_json(back), j);

  ASSERT_TRUE(back.hex && back.patches && back.input && back.slices);
  EXPECT_EQ(back.hex->elements, r.hex->elements);
  EXPECT_EQ(back.hex->scaled_jacobian.min, 0.5432);
  EXPECT_EQ(back.hex->scaled_jacobian.histogram.counts, r.hex->scaled_jacobian.histogram.counts);
  EXPECT_EQ(back.input->file, "models/u_tube & <friends>.off");
  ASSERT_TRUE(back.hex->folded_inside);
  EXPECT_EQ(*back.hex->folded_inside, 2);
  EXPECT_EQ(back.hex->folded_inside_ids, (std::vector<long long>{41, 977}));
  ASSERT_TRUE(back.hex->untangle);
  EXPECT_EQ(back.hex->untangle->region_vertices, (std::vector<int>{612, 2411}));
  EXPECT_EQ(back.hex->untangle->seconds, 0.84);
  EXPECT_EQ(back.hex->optimizer_rounds, 2);
  EXPECT_EQ(back.slices->saddles.size(), 1u);
  EXPECT_EQ(back.slices->saddles[0].position[1], 4.6);
  EXPECT_EQ(back.patches->per_patch.size(), 15u);
  EXPECT_FALSE(back.patches->per_patch[0].deviation_max_rel.has_value());  // inner patch: no outer face
  EXPECT_EQ(*back.patches->per_patch[1].deviation_max_rel, 0.0013);
  EXPECT_EQ(back.patches->per_patch[7].status, "undecided");
  // Stage order survives although JSON objects are unordered.
  ASSERT_EQ(back.timings_s.size(), r.timings_s.size());
  for (size_t i = 0; i < r.timings_s.size(); ++i) EXPECT_EQ(back.timings_s[i], r.timings_s[i]);
  EXPECT_EQ(*back.total_s, 7.52);
}

TEST(RunReport, CheckSectionsRoundTrip) {
  // The parts `check` and the 3D view add: command, checked file, blocks, worst points, interfaces.
  RunReport r = sample();
  r.command = "check";
  r.checked_file = "beam.mfem";
  r.checked_format = "MFEM NURBS mesh";
  r.base_complex->blocks = {{0, {{4, 5, 6}}, 120, 0.25, 0.75, 0}, {1, {{1, 2, 3}}, 6, -0.5, 0.125, 2}};
  r.patches->per_patch[7].worst_point =
      WorstPoint{"det J <= 0 (witness)", {{0.5, 0.25, 1}}, {{1.5, -2, 3.25}}, -0.75};
  r.patches->interfaces = {{0, 1, 3, 4, 1.5e-12}, {2, 5, 3, 0, 0.25}};
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["command"], "check");
  EXPECT_EQ(j["checked"]["format"], "MFEM NURBS mesh");
  EXPECT_EQ(j["base_complex"]["blocks"][1]["size"], nlohmann::json::array({1, 2, 3}));
  EXPECT_EQ(j["patches"]["per_patch"][7]["worst_point"]["position"][1], -2.0);
  EXPECT_TRUE(j["patches"]["per_patch"][6]["worst_point"].is_null());
  EXPECT_EQ(j["patches"]["interfaces"][1]["side_a"], 5);
  const RunReport back = report_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(to_json(back), j);
  EXPECT_EQ(back.checked_file, "beam.mfem");
  ASSERT_EQ(back.base_complex->blocks.size(), 2u);
  EXPECT_EQ(back.base_complex->blocks[1].inverted, 2);
  ASSERT_TRUE(back.patches->per_patch[7].worst_point.has_value());
  EXPECT_EQ(back.patches->per_patch[7].worst_point->value, -0.75);
  EXPECT_EQ(back.patches->interfaces[0].gap, 1.5e-12);
  // A report without the new keys (written before them) reads as a run.
  nlohmann::json old = to_json(sample());
  old.erase("command");
  EXPECT_EQ(report_from_json(old).command, "run");
  // A malformed worst point names its key.
  nlohmann::json bad = j;
  bad["patches"]["per_patch"][7]["worst_point"]["position"] = {1, 2};
  try {
    report_from_json(bad);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("worst_point.position"), std::string::npos) << e.what();
  }
}

TEST(RunReport, RepairsMesherAndErrorRoundTrip) {
  RunReport r = sample();
  r.input->repairs = InputReport::Repairs{{{"merged_vertices", 12}, {"duplicate_faces", 1}, {"filled_holes", 0}}, true, 13};
  r.tet->mesher = "CGAL Mesh_3";
  r.tet->notes = {"TetGen failed (x); retried with -Y, radius-edge 2.0"};
  r.error = ReportError{4, "unsupported_topology", "a.off: level set 3 has 2 components", "slices"};
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["input"]["repairs"]["merged_vertices"], 12);
  EXPECT_EQ(j["input"]["repairs"]["filled_holes"], 0);
  EXPECT_EQ(j["input"]["repairs"]["total"], 13);
  EXPECT_EQ(j["input"]["repairs"]["self_intersections_removed"], true);
  EXPECT_EQ(j["tet"]["mesher"], "CGAL Mesh_3");
  EXPECT_EQ(j["tet"]["notes"].size(), 1u);
  EXPECT_EQ(j["error"]["code"], 4);
  EXPECT_EQ(j["error"]["stage"], "slices");
  const RunReport back = report_from_json(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(to_json(back), j);
  ASSERT_TRUE(back.input->repairs && back.error);
  EXPECT_EQ(back.input->repairs->total, 13);
  EXPECT_EQ(back.input->repairs->counts.size(), 3u);
  EXPECT_EQ(back.error->name, "unsupported_topology");
  EXPECT_EQ(back.error->message, "a.off: level set 3 has 2 components");
  // No repair asked, a mesher not recorded (older reports), no error: null.
  const nlohmann::json plain = to_json(sample());
  EXPECT_TRUE(plain["input"]["repairs"].is_null());
  EXPECT_TRUE(plain["error"].is_null());
  nlohmann::json old = plain;
  old["tet"].erase("mesher");
  old["tet"].erase("notes");
  old.erase("error");
  const RunReport o = report_from_json(old);
  EXPECT_TRUE(o.tet->mesher.empty());
  EXPECT_FALSE(o.error.has_value());
  // A malformed count names its key.
  nlohmann::json bad = j;
  bad["input"]["repairs"]["merged_vertices"] = -1;
  try {
    report_from_json(bad);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("input.repairs.merged_vertices"), std::string::npos) << e.what();
  }
}

TEST(RunReport, SchemaKeys) {
  const nlohmann::json j = to_json(sample());
  EXPECT_EQ(j["schema"], "hexsweep-report");
  EXPECT_EQ(j["schema_version"], report_schema_version);
  EXPECT_EQ(j["hex"]["scaled_jacobian"]["histogram"]["edges"].size(),
            j["hex"]["scaled_jacobian"]["histogram"]["counts"].size() + 1);
  EXPECT_EQ(j["patches"]["jacobian"]["certified_positive"], false);
  EXPECT_EQ(j["patches"]["certified"], 14);  // 14 of 15 sample patches are certified
  EXPECT_EQ(j["base_complex"]["components"], 15);
  EXPECT_EQ(j["timings_s"]["certify"], 2.3);
  EXPECT_EQ(j["timings_s"]["total"], 7.52);
  EXPECT_TRUE(j["patches"]["per_patch"][0]["deviation_max_rel"].is_null());
  EXPECT_EQ(j["resolution"], nlohmann::json({8, 4, 60}));
}

TEST(RunReport, NotComputedIsNullNeverZero) {
  RunReport r;
  r.tool_version = "x";
  r.timings_s = {{"validate", 0.5}};
  const nlohmann::json j = to_json(r);
  for (const char* key :
       {"input", "tet", "slices", "hex", "base_complex", "patches", "peak_memory_mb", "resolution", "degree"})
    EXPECT_TRUE(j.at(key).is_null()) << key;
  EXPECT_TRUE(j["timings_s"]["total"].is_null());
  const RunReport back = report_from_json(j);
  EXPECT_FALSE(back.hex || back.patches || back.input || back.total_s || back.peak_memory_mb);
  EXPECT_EQ(back.timings_s.size(), 1u);
}

TEST(RunReport, NonFiniteBecomesNullAndReadsBackAsNaN) {
  RunReport r = sample();
  r.hex->scaled_jacobian.min = std::numeric_limits<double>::quiet_NaN();
  const nlohmann::json j = to_json(r);
  EXPECT_TRUE(j["hex"]["scaled_jacobian"]["min"].is_null());
  EXPECT_TRUE(std::isnan(report_from_json(j).hex->scaled_jacobian.min));
}

TEST(RunReport, SchemaErrorsNameTheKey) {
  nlohmann::json j = to_json(sample());
  auto message = [](const nlohmann::json& bad) -> std::string {
    try {
      report_from_json(bad, "out/report.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  nlohmann::json a = j;
  a["hex"]["elements"] = "many";
  EXPECT_NE(message(a).find("hex.elements"), std::string::npos) << message(a);
  EXPECT_NE(message(a).find("out/report.json"), std::string::npos);
  nlohmann::json b = j;
  b["hex"]["scaled_jacobian"]["histogram"]["counts"].push_back(3);
  EXPECT_NE(message(b).find("hex.scaled_jacobian.histogram"), std::string::npos) << message(b);
  nlohmann::json c = j;
  c["patches"]["per_patch"][2].erase("status");
  EXPECT_NE(message(c).find("patches.per_patch[].status"), std::string::npos) << message(c);
  nlohmann::json d = j;
  d["schema_version"] = report_schema_version + 1;
  EXPECT_NE(message(d).find("schema_version"), std::string::npos);
  EXPECT_NE(message(nlohmann::json::array()).find("not a JSON object"), std::string::npos);
}

TEST(RunReport, ReadReportFile) {
  const auto dir = test::temp_dir("read");
  const RunReport r = sample();
  const std::string good = (dir / "report.json").string(), bad = (dir / "bad.json").string();
  std::ofstream(good) << to_json(r).dump(2);
  std::ofstream(bad) << "{\"hex\": [1, 2,";
  EXPECT_EQ(to_json(read_report_file(good)), to_json(r));
  for (const std::string& path : {bad, (dir / "missing.json").string()}) {
    try {
      read_report_file(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(RunReport, CertifiedCount) {
  PatchesReport p;
  EXPECT_EQ(certified_patch_count(p), 0);
  p.per_patch.resize(3);
  p.per_patch[0].status = "certified";
  p.per_patch[2].status = "certified";
  EXPECT_EQ(certified_patch_count(p), 2);
}

TEST(PeakMemory, GrowsWhenMemoryIsTouched) {
  const double before = peak_memory_mb();
  ASSERT_TRUE(std::isfinite(before));
  EXPECT_GT(before, 1.0);
  // Touch 96 MiB: the high-water mark must rise by most of it.
  // (The fill value is unknown at compile time and every page is read back, so
  // the optimiser cannot drop the allocation.)
  std::vector<char> block(size_t(96) << 20);
  const char value = static_cast<char>(1 + (std::getenv("HEXSWEEP_UNSET_VARIABLE_FOR_TEST") != nullptr));
  std::memset(block.data(), value, block.size());
  volatile long long sum = 0;
  for (size_t i = 0; i < block.size(); i += 4096) sum = sum + block[i];
  const double after = peak_memory_mb();
  EXPECT_EQ(sum, (long long)(block.size() / 4096) * value);
  EXPECT_GE(after, before + 80.0) << before << " -> " << after;
}

}  // namespace
}  // namespace hexsweep
