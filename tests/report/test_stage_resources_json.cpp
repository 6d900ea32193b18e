// report.json `stage_resources`: written and read back; absent in older
// reports (no error); a malformed entry names its key.
#include <gtest/gtest.h>

#include "mesh/error.h"
#include "report/run_report.h"

using namespace hexsweep;

TEST(StageResourcesJson, RoundTripAndOlderReports) {
  RunReport r;
  r.stage_resources.push_back({"fit + certify", 1.5, 2.75, 640.25});
  r.stage_resources.push_back({"export", 0.5, std::nullopt, std::nullopt});
  const nlohmann::json j = to_json(r);
  ASSERT_TRUE(j.contains("stage_resources"));
  EXPECT_EQ(j["stage_resources"][0]["stage"], "fit + certify");
  EXPECT_TRUE(j["stage_resources"][1]["peak_memory_mb"].is_null());
  const RunReport back = report_from_json(j);
  ASSERT_EQ(back.stage_resources.size(), 2u);
  EXPECT_EQ(back.stage_resources[0].stage, "fit + certify");
  EXPECT_EQ(back.stage_resources[0].wall_s, 1.5);
  EXPECT_EQ(*back.stage_resources[0].cpu_s, 2.75);
  EXPECT_EQ(*back.stage_resources[0].peak_memory_mb, 640.25);
  EXPECT_FALSE(back.stage_resources[1].cpu_s.has_value());
  EXPECT_FALSE(back.stage_resources[1].peak_memory_mb.has_value());

  nlohmann::json old = j;
  old.erase("stage_resources");
  EXPECT_TRUE(report_from_json(old).stage_resources.empty());

  nlohmann::json bad = j;
  bad["stage_resources"][1]["wall_s"] = "slow";
  try {
    report_from_json(bad, "r.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stage_resources[1].wall_s"), std::string::npos) << e.what();
  }
}
