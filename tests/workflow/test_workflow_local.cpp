// The batch workflow (workflow/Snakefile) on local cores, as a user runs it:
// three procedural models on 2 cores with a summary that agrees with every
// report.json; a killed run resumed finishes only the missing jobs; bad rows
// get their own exit codes while the others run; a killed job is retried and
// a kill on the last attempt is its result; a broken manifest stops before
// any job with one line naming the file and line.
#include <gtest/gtest.h>

#include <algorithm>

#include "workflow_sandbox.h"

using namespace hexsweep;
using test::WorkflowSandbox;
namespace fs = std::filesystem;

namespace {

bool skip_without_snakemake() { return !test::have_command("snakemake"); }

const char* kNoSnakemake = "snakemake not installed (bash scripts/install-deps.sh --with-test-tools)";

}  // namespace

TEST(WorkflowLocal, ThreeModelsOnTwoCoresAndASummaryThatMatchesEachReport) {
  if (skip_without_snakemake()) GTEST_SKIP() << kNoSnakemake;
  WorkflowSandbox box("local");
  box.three_models();
  ASSERT_EQ(box.snakemake("--cores 2"), 0) << test::slurp(box.path("snakemake.log"));

  const auto rows = test::read_csv(box.path("out/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  const std::vector<std::string> names = {"utube", "cylinder", "elliptic"};
  const std::string page = test::slurp(box.path("out/summary.html"));
  const std::string md = test::slurp(box.path("out/summary.md"));
  for (size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    const auto& row = rows[i];
    EXPECT_EQ(row.at("name"), names[i]);  // manifest order
    const nlohmann::json job = box.json("out/" + names[i] + "/job.json");
    const nlohmann::json rep = box.json("out/" + names[i] + "/report.json");
    EXPECT_EQ(job["report"], "report.json");
    EXPECT_EQ(std::to_string(job["exit_code"].get<int>()), row.at("exit_code"));
    // These tubes mesh cleanly even at the coarse options.
    EXPECT_EQ(job["exit_code"], 0) << job.dump();
    EXPECT_TRUE(job["message"].is_null());
    EXPECT_GT(rep["hex"]["elements"].get<long long>(), 0);
    test::expect_row_matches_report(row, rep);
    EXPECT_EQ(row.at("report"), names[i] + "/report.html");
    EXPECT_NE(page.find("href=\"" + names[i] + "/report.html\""), std::string::npos);
    EXPECT_NE(page.find("data-name=\"" + names[i] + "\""), std::string::npos);
    EXPECT_NE(md.find("| " + names[i] + " | 0 |"), std::string::npos) << md;
    // Each job ran hexsweep with the row's options and one thread, into its folder.
    const auto cmd = job["command"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(cmd.begin(), cmd.end(), "--slices"), cmd.end());
    EXPECT_EQ(*(std::find(cmd.begin(), cmd.end(), "--threads") + 1), "1");
    EXPECT_TRUE(fs::exists(box.path("out/" + names[i] + "/patches.xml")));
  }
  // The histograms are there with all three models: exit code 0 three times.
  EXPECT_NE(page.find("models per exit code"), std::string::npos);
  EXPECT_NE(page.find("<title>0: 3</title>"), std::string::npos) << page;

  // Resumption: a second run has nothing to do and touches nothing.
  const auto before = fs::last_write_time(box.path("out/cylinder/job.json"));
  ASSERT_EQ(box.snakemake("--cores 2", "again.log"), 0);
  EXPECT_NE(test::slurp(box.path("again.log")).find("Nothing to be done"), std::string::npos);
  EXPECT_EQ(fs::last_write_time(box.path("out/cylinder/job.json")), before);
}

TEST(WorkflowLocal, KilledRunResumedFinishesOnlyTheMissingJobs) {
  if (skip_without_snakemake()) GTEST_SKIP() << kNoSnakemake;
  WorkflowSandbox box("resume");
  box.three_models();
  // One job at a time; stop the whole workflow (SIGTERM to its process
  // group, as a scheduler or Ctrl-C would) once the first model is done.
  // A child in its own session and process group (as a batch system or a
  // terminal runs it), so that the stop reaches snakemake and its jobs.
  box.write("first.sh", "exec " + box.snakemake_command("--cores 1") + " > first.log 2>&1\n");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::setsid();
    if (::chdir(box.dir.c_str()) != 0) ::_exit(127);
    ::execl("/bin/sh", "sh", "first.sh", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  auto done = [&] {
    int n = 0;
    for (const char* name : {"utube", "cylinder", "elliptic"})
      n += fs::exists(box.path(std::string("out/") + name + "/job.json"));
    return n;
  };
  // Wait until Snakemake has recorded the first job as finished (its
  // job.json alone may still count as incomplete), then stop it.
  int status = 0;
  bool exited = false;
  for (int i = 0; i < 2400; ++i) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    if (test::slurp(box.path("first.log")).find("1 of 5 steps") != std::string::npos) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_FALSE(exited) << "snakemake ended before it was stopped:\n" << test::slurp(box.path("first.log"));
  ASSERT_EQ(::kill(-pid, SIGTERM), 0);
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  const int finished = done();
  ASSERT_GE(finished, 1);
  ASSERT_LT(finished, 3) << "all jobs finished before the kill";
  EXPECT_FALSE(fs::exists(box.path("out/summary.csv")));
  std::map<std::string, std::string> kept;
  for (const char* name : {"utube", "cylinder", "elliptic"})
    if (fs::exists(box.path(std::string("out/") + name + "/job.json")))
      kept[name] = test::slurp(box.path(std::string("out/") + name + "/job.json"));

  // The same command again: only the missing jobs run.
  ASSERT_EQ(box.snakemake("--cores 1", "resumed.log"), 0) << test::slurp(box.path("resumed.log"));
  const std::string log = test::slurp(box.path("resumed.log"));
  int rerun = 0;
  for (size_t p = log.find("rule run_model:"); p != std::string::npos; p = log.find("rule run_model:", p + 1))
    ++rerun;
  EXPECT_EQ(rerun, 3 - finished) << log;
  for (const auto& [name, text] : kept)
    EXPECT_EQ(test::slurp(box.path("out/" + name + "/job.json")), text) << name << " was redone";
  const auto rows = test::read_csv(box.path("out/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  for (const auto& row : rows)
    EXPECT_EQ(row.at("exit_code"), "0") << row.at("name") << ": " << row.at("message");
}

TEST(WorkflowLocal, BadRowsGetTheirExitCodeAndTheOthersStillRun) {
  if (skip_without_snakemake()) GTEST_SKIP() << kNoSnakemake;
  WorkflowSandbox box("badrows");
  box.surface("cylinder.off", shapes::cylinder(1.0, 4.0, 24));
  box.write("bad.json", R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 0.1}}], "slices": 40})");
  box.write("notes.txt", "not a surface\n");
  box.write("models.csv", std::string("# a comment line\n") + "name,input,config,options\n" +
                              "good,cylinder.off,,\"" + test::kCoarse + "\"\n" +  // quoted: also fine
                              "missing,nope.off,,\n" +                            // model file missing
                              "badconfig,cylinder.off,bad.json,\n" +              // only min given
                              "noconfig,cylinder.off,absent.json,\n" +            // config file missing
                              "notsurface,notes.txt,,\n" +                        // unknown extension
                              "badoption,cylinder.off,,--slices 1\n" +            // outside [2, 100000]
                              "badquote,cylinder.off,,\"--slices \"\"40\"\n");    // unbalanced quote
  // An earlier run's files in a folder whose new run fails: the failure
  // report replaces report.json (it describes the latest run), the rest stays.
  box.write("out/missing/report.json", "{\"earlier\": true}");
  box.write("out/missing/hex.mesh", "earlier");
  ASSERT_EQ(box.snakemake("--cores 2"), 0) << test::slurp(box.path("snakemake.log"));
  const std::map<std::string, int> expected = {{"good", 0},     {"missing", 2},    {"badconfig", 3},
                                               {"noconfig", 3}, {"notsurface", 2}, {"badoption", 1},
                                               {"badquote", 1}};
  const auto rows = test::read_csv(box.path("out/summary.csv"));
  ASSERT_EQ(rows.size(), expected.size());
  for (const auto& row : rows) {
    const std::string& name = row.at("name");
    SCOPED_TRACE(name);
    const nlohmann::json job = box.json("out/" + name + "/job.json");
    EXPECT_EQ(job["exit_code"].get<int>(), expected.at(name)) << job.dump();
    EXPECT_EQ(row.at("exit_code"), std::to_string(expected.at(name)));
    EXPECT_EQ(job["attempt"], 1);  // a documented exit code is a result: never retried
    if (name == "good") {
      test::expect_row_matches_report(row, box.json("out/good/report.json"));
      continue;
    }
    const std::string message = job["message"].get<std::string>();
    if (expected.at(name) == 1) {
      // Refused by the command line (or the workflow): no report, only the code and its line.
      EXPECT_TRUE(job["report"].is_null());
      EXPECT_FALSE(fs::exists(box.path("out/" + name + "/report.json")));
    } else {
      // Exit 2 or 3 from hexsweep: a failure report with the error and what was computed.
      EXPECT_EQ(job["report"], "report.json");
      EXPECT_EQ(job["stale_report"], false);
      const nlohmann::json rep = box.json("out/" + name + "/report.json");
      EXPECT_EQ(rep["error"]["code"], expected.at(name));
      EXPECT_EQ("hexsweep: " + rep["error"]["message"].get<std::string>(), message);
      EXPECT_TRUE(rep["hex"].is_null());
      EXPECT_EQ(row.at("report"), name + "/report.html");
      if (name == "missing") {
        EXPECT_EQ(test::slurp(box.path("out/missing/hex.mesh")), "earlier");
      }
    }
    EXPECT_EQ(row.at("message"), message);
    EXPECT_EQ(message.find('\n'), std::string::npos);
    EXPECT_EQ(row.at("hexes"), "");
    EXPECT_EQ(row.at("sj_min"), "");
    if (expected.at(name) == 1) {
      EXPECT_EQ(row.at("report"), "");
    }
    if (name == "missing") {
      EXPECT_NE(message.find("nope.off"), std::string::npos) << message;
    }
    if (name == "badconfig") {
      EXPECT_NE(message.find("bad.json"), std::string::npos) << message;
    }
    if (name == "noconfig") {
      EXPECT_NE(message.find("absent.json"), std::string::npos) << message;
    }
    if (name == "notsurface") {
      EXPECT_NE(message.find("notes.txt"), std::string::npos) << message;
    }
    if (name == "badquote") {
      EXPECT_NE(message.find("models.csv:9"), std::string::npos) << message;
    }
    // The message is also in the Markdown notes.
    EXPECT_NE(test::slurp(box.path("out/summary.md")).find("- " + name + ": exit "), std::string::npos);
  }
}

TEST(WorkflowLocal, KilledJobIsRetriedWithMoreMemoryAndAKillOnTheLastAttemptIsItsResult) {
  if (skip_without_snakemake()) GTEST_SKIP() << kNoSnakemake;
  WorkflowSandbox box("retry");
  // A hexsweep that is killed (SIGKILL, like the kernel's out-of-memory
  // killer) on its first call per model, or always for the model "doomed".
  box.write("flaky.sh",
            std::string("#!/bin/sh\n") +
                "out=''; prev=''; for a in \"$@\"; do [ \"$prev\" = -o ] && out=$a; prev=$a; done\n" +
                "case \"$out\" in *doomed) kill -9 $$ ;; esac\n" +
                "if [ ! -e \"$out.tried\" ]; then mkdir -p \"$(dirname \"$out\")\"; : > \"$out.tried\"; kill "
                "-9 $$; fi\n" +
                "exec '" + HEXSWEEP_BINARY + "' \"$@\"\n");
  fs::permissions(box.path("flaky.sh"), fs::perms::owner_all);
  box.write("models.csv", "name,input,config,options\nflaky,nope.off,,\ndoomed,nope.off,,\n");
  const std::string cmd =
      "cd '" + box.dir.string() + "' && snakemake -s '" + HEXSWEEP_SOURCE_DIR +
      "/workflow/Snakefile' --cores 2 --config manifest=models.csv outdir=out retries=1 hexsweep=" +
      box.path("flaky.sh").string() + " > snakemake.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::slurp(box.path("snakemake.log"));
  const std::string log = test::slurp(box.path("snakemake.log"));
  // Attempt 2 asks for twice the memory (512 MiB for an absent file).
  EXPECT_NE(log.find("mem_mb=1024"), std::string::npos) << log;
  const nlohmann::json flaky = box.json("out/flaky/job.json");
  EXPECT_EQ(flaky["attempt"], 2);
  EXPECT_EQ(flaky["exit_code"], 2);  // the real run's result: nope.off is missing
  EXPECT_NE(flaky["message"].get<std::string>().find("nope.off: file not found"), std::string::npos);
  const nlohmann::json doomed = box.json("out/doomed/job.json");
  EXPECT_EQ(doomed["attempt"], 2);
  EXPECT_EQ(doomed["exit_code"], 128 + 9);
  EXPECT_EQ(doomed["signal"], 9);
  EXPECT_NE(doomed["message"].get<std::string>().find("killed by SIGKILL"), std::string::npos)
      << doomed.dump();
  const auto rows = test::read_csv(box.path("out/summary.csv"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].at("exit_code"), "137");
  EXPECT_EQ(rows[1].at("attempts"), "2");
}

TEST(WorkflowLocal, BrokenManifestStopsBeforeAnyJobNamingFileAndLine) {
  if (skip_without_snakemake()) GTEST_SKIP() << kNoSnakemake;
  WorkflowSandbox box("manifest");
  // Through the workflow: a name used twice stops it before any job.
  box.write("models.csv", "name,input,config,options\na,,,\nb,,,\na,,,\n");
  EXPECT_NE(box.snakemake("--cores 1"), 0);
  const std::string log = test::slurp(box.path("snakemake.log"));
  EXPECT_NE(log.find("models.csv:4: name 'a' is already used on line 2"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(box.path("out")));
  // No manifest setting, no manifest file: which one.
  EXPECT_NE(box.snakemake("--cores 1", "none.log", ""), 0);
  EXPECT_NE(test::slurp(box.path("none.log")).find("missing --config manifest="), std::string::npos);
  EXPECT_NE(box.snakemake("--cores 1", "nofile.log", "absent.csv"), 0);
  EXPECT_NE(test::slurp(box.path("nofile.log")).find("absent.csv: cannot read the manifest"),
            std::string::npos);

  // The same reader checks a manifest on its own (workflow/scripts/manifest.py,
  // docs/batch.md), one line per problem.
  struct Case {
    std::string csv, message;
  };
  const std::vector<Case> cases = {
      {"name,input,options\na,,\n", "models.csv:1: the header lacks the column(s) config"},
      {"name,input,config,options\n../up,,,\n", "models.csv:2: name '../up' cannot be an output folder name"},
      {"name,input,config,options\nsummary.csv,,,\n", "models.csv:2: name 'summary.csv' cannot be"},
      {"name,input,config,options\na,x.off,,,extra\n", "models.csv:2: 5 fields but the header has 4"},
      {"name,input,config,options\n", "models.csv: the manifest lists no models"},
      {"", "models.csv: empty manifest"},
  };
  const std::string check = "cd '" + box.dir.string() + "' && python3 '" + HEXSWEEP_SOURCE_DIR +
                            "/workflow/scripts/manifest.py' models.csv > check.log 2>&1";
  for (const Case& c : cases) {
    SCOPED_TRACE(c.csv);
    box.write("models.csv", c.csv);
    EXPECT_NE(std::system(check.c_str()), 0);
    const std::string out = test::slurp(box.path("check.log"));
    EXPECT_NE(out.find(c.message), std::string::npos) << out;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  }
  // A good one: one line per model, paths relative to the manifest's folder.
  box.write("models.csv", "# catalogue\nname,input,config,options\nm1,sub/a.off,c.json,--slices 40\nm2,,,\n");
  ASSERT_EQ(std::system(check.c_str()), 0);
  const std::string out = test::slurp(box.path("check.log"));
  EXPECT_NE(out.find("m1\tinput=" + box.path("sub/a.off").string() +
                     "\tconfig=" + box.path("c.json").string() + "\toptions=--slices 40"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("m2\tinput=(built-in U-tube)"), std::string::npos) << out;
}
