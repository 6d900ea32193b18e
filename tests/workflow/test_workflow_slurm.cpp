// The batch workflow through a real Slurm scheduler: a one-node cluster on
// this machine (scripts/slurm-local-cluster.sh: munged, slurmctld, slurmd on
// localhost from a generated config in a temporary folder), Snakemake's
// Slurm executor with the repository's profile, three procedural models.
// Checks every output and the summary, that each model ran as its own Slurm
// job with the workflow's resource requests, and that the cluster is gone
// afterwards (no daemon left, folder removed).
#include <gtest/gtest.h>
#include <signal.h>

#include <regex>
#include <set>

#include "workflow_sandbox.h"

using namespace hexsweep;
using test::WorkflowSandbox;
namespace fs = std::filesystem;

namespace {

const std::string kClusterScript = std::string(HEXSWEEP_SOURCE_DIR) + "/scripts/slurm-local-cluster.sh";

// Stops the cluster however the test ends.
struct Cluster {
  fs::path dir;
  bool running = false;
  std::vector<pid_t> daemons;
  bool start(const fs::path& log) {
    running = std::system(
                  ("bash '" + kClusterScript + "' start '" + dir.string() + "' > '" + log.string() + "' 2>&1")
                      .c_str()) == 0;
    for (const char* name : {"munged", "slurmctld", "slurmd"})
      if (fs::exists(dir / (std::string(name) + ".pid")))
        daemons.push_back(std::stoi(test::slurp(dir / (std::string(name) + ".pid"))));
    return running;
  }
  int stop() {
    if (!running) return 0;
    running = false;
    return std::system(("bash '" + kClusterScript + "' stop '" + dir.string() + "'").c_str());
  }
  ~Cluster() { stop(); }
};

std::string slurm(const fs::path& conf, const std::string& command) {
  const std::string cmd = "SLURM_CONF='" + conf.string() + "' " + command + " 2>&1";
  std::string out;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    for (size_t n; (n = fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    ::pclose(p);
  }
  return out;
}

}  // namespace

TEST(WorkflowSlurm, OneNodeClusterRunsEveryModelAsASlurmJobAndTheSummary) {
  if (::geteuid() != 0) GTEST_SKIP() << "the one-node Slurm cluster needs root (slurmd)";
  for (const char* tool : {"snakemake", "munged", "slurmctld", "slurmd", "sbatch", "scontrol"})
    if (!test::have_command(tool))
      GTEST_SKIP() << tool << " not installed (bash scripts/install-deps.sh --with-test-tools)";

  WorkflowSandbox box("slurm");
  box.three_models();
  Cluster cluster;
  cluster.dir = box.path("cluster");
  ASSERT_TRUE(cluster.start(box.path("cluster.log"))) << test::slurp(box.path("cluster.log"));
  ASSERT_EQ(cluster.daemons.size(), 3u);
  const fs::path conf = cluster.dir / "slurm.conf";
  EXPECT_NE(slurm(conf, "sinfo -h -o %T").find("idle"), std::string::npos);

  // The documented command, plus faster status polling and a short wait
  // for outputs (one machine, no network file system).
  const std::string profile = std::string(HEXSWEEP_SOURCE_DIR) + "/workflow/profiles/slurm";
  const std::string extra = "--profile '" + profile + "' --max-status-checks-per-second 10 --latency-wait 5";
  // Snakemake 7.21's Slurm executor reads $USER (unset in some CI shells).
  const std::string run = "cd '" + box.dir.string() +
                          "' && export USER=\"${USER:-$(id -un)}\" && SLURM_CONF='" + conf.string() + "' " +
                          box.snakemake_command(extra) + " > slurm-run.log 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << test::slurp(box.path("slurm-run.log"));

  const auto rows = test::read_csv(box.path("out/summary.csv"));
  ASSERT_EQ(rows.size(), 3u);
  std::set<std::string> job_ids;
  for (const auto& row : rows) {
    const std::string& name = row.at("name");
    SCOPED_TRACE(name);
    const nlohmann::json job = box.json("out/" + name + "/job.json");
    EXPECT_EQ(job["exit_code"], 0) << job.dump();
    test::expect_row_matches_report(row, box.json("out/" + name + "/report.json"));
    for (const char* file :
         {"hex.vtu", "patches.xml", "patches.mfem", "patches.h5", "report.html", "hexsweep.log"})
      EXPECT_TRUE(fs::exists(box.path("out/" + name + "/" + file))) << file;
    // It ran inside a Slurm job, with the workflow's requests: 1 CPU, the
    // memory from the model's size (512 MiB + 256 per MiB of input), 60 min.
    ASSERT_TRUE(job["slurm_job_id"].is_string()) << job.dump();
    const std::string id = job["slurm_job_id"].get<std::string>();
    job_ids.insert(id);
    const std::string info = slurm(conf, "scontrol show job " + id);
    EXPECT_NE(info.find("JobState=COMPLETED"), std::string::npos) << info;
    EXPECT_NE(info.find("NumCPUs=1 "), std::string::npos) << info;
    EXPECT_NE(info.find("TimeLimit=01:00:00"), std::string::npos) << info;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(info, m, std::regex("MinMemoryNode=(\\d+)M"))) << info;
    const std::string input = job["input"].get<std::string>();
    const double mib = input.empty() ? 0.0 : double(fs::file_size(input)) / (1 << 20);
    EXPECT_EQ(std::stoi(m[1]), int(512 + 256 * mib));
  }
  EXPECT_EQ(job_ids.size(), 3u);  // one Slurm job per model

  // Shut down: every daemon gone, the folder removed.
  EXPECT_EQ(cluster.stop(), 0);
  EXPECT_FALSE(fs::exists(cluster.dir));
  for (pid_t pid : cluster.daemons) EXPECT_NE(::kill(pid, 0), 0) << "daemon " << pid << " still running";
}
