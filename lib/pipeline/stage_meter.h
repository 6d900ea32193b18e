#pragma once
// Wall time, CPU time and peak memory per pipeline stage, for report.json
// (`stage_resources`) and the scaling benchmark (bench/bench_scaling.sh).
//
// start(name) closes the running stage and opens the next; finish() closes
// the last. Peak memory per stage is the kernel's high-water mark of the
// resident set (VmHWM), reset at each stage start through
// /proc/self/clear_refs ("5", Linux >= 4.0); where the reset is refused the
// per-stage peak stays empty (never a cumulative figure passed off as a
// stage's). A child process that finished during the stage (TetGen) counts
// with its own peak. CPU time is user + system of all threads and of the
// finished children.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "report/run_report.h"

namespace hexsweep {

// Hands heap memory freed so far back to the system (glibc malloc_trim; a
// no-op elsewhere). glibc keeps freed small and medium blocks resident, so
// the garbage of earlier stages otherwise sits under a later stage's peak:
// at 1M hexes about 450 MiB freed by the hex stage stayed resident under the
// fit's matrix. Changes no result.
void release_free_heap();

class StageMeter {
 public:
  void start(const std::string& stage);
  void finish();
  const std::vector<StageResources>& stages() const { return stages_; }
  // Largest peak of all closed stages (empty if none was measured).
  std::optional<double> peak_mb() const;

 private:
  void close();
  bool open_ = false;
  bool reset_ok_ = false;
  StageResources current_;
  std::chrono::steady_clock::time_point wall0_;
  double cpu0_ = 0, child_peak0_ = 0;
  std::vector<StageResources> stages_;
};

}  // namespace hexsweep
