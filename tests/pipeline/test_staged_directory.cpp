// The staging folder of `hexsweep run`: a killed run's `.OUT.partial-PID` is
// removed by the next run into OUT; live runs' folders and look-alikes stay.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "pipeline/staged_directory.h"

using namespace hexsweep;
namespace fs = std::filesystem;

namespace {

// A PID that belonged to a process that has ended (and been reaped).
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

}  // namespace

TEST(StagedDirectory, NextRunRemovesStagingFoldersOfDeadRuns) {
  const fs::path dir = fs::temp_directory_path() / ("hexsweep-staging-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path dead = dir / (".out.partial-" + std::to_string(dead_pid()));
  const fs::path live = dir / (".out.partial-" + std::to_string(::getppid()));
  const fs::path other_target = dir / (".other.partial-" + std::to_string(dead_pid()));
  const fs::path not_pid = dir / ".out.partial-abc";
  for (const fs::path& p : {dead, live, other_target, not_pid}) {
    fs::create_directories(p);
    std::ofstream(p / "hex.vtu") << "x";
  }
  {
    StagedDirectory out((dir / "out").string());
    EXPECT_EQ(out.stale_folders_removed(), 1);
    EXPECT_FALSE(fs::exists(dead));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(other_target));
    EXPECT_TRUE(fs::exists(not_pid));
    std::ofstream(out.path("a.txt")) << "a";
    out.commit();
  }
  EXPECT_TRUE(fs::exists(dir / "out" / "a.txt"));
  // Its own staging folder is gone after commit (destructor).
  EXPECT_FALSE(fs::exists(dir / (".out.partial-" + std::to_string(::getpid()))));
  EXPECT_EQ(remove_stale_staging_folders((dir / "out").string()), 0);
  fs::remove_all(dir);
}
