#include "pipeline/stage_meter.h"

#include <sys/resource.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <algorithm>
#include <fstream>
#include <sstream>

namespace hexsweep {
namespace {

double seconds(const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); }

double cpu_seconds() {
  rusage self{}, children{};
  getrusage(RUSAGE_SELF, &self);
  getrusage(RUSAGE_CHILDREN, &children);
  return seconds(self.ru_utime) + seconds(self.ru_stime) + seconds(children.ru_utime) +
         seconds(children.ru_stime);
}

double child_peak_mb() {
  rusage children{};
  return getrusage(RUSAGE_CHILDREN, &children) == 0 ? double(children.ru_maxrss) / 1024.0 : 0.0;
}

// VmHWM of this process in MiB, or -1.
double high_water_mb() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmHWM:", 0) == 0) {
      std::istringstream in(line.substr(6));
      double kb = 0;
      if (in >> kb) return kb / 1024.0;
    }
  return -1;
}

// Resets VmHWM to the current resident size; false where not allowed.
bool reset_high_water() {
  std::ofstream f("/proc/self/clear_refs");
  if (!f) return false;
  f << "5";
  f.flush();
  return bool(f);
}

}  // namespace

void release_free_heap() {
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

void StageMeter::start(const std::string& stage) {
  close();
  current_ = StageResources{};
  current_.stage = stage;
  reset_ok_ = reset_high_water() && high_water_mb() >= 0;
  child_peak0_ = child_peak_mb();
  cpu0_ = cpu_seconds();
  wall0_ = std::chrono::steady_clock::now();
  open_ = true;
}

void StageMeter::finish() { close(); }

void StageMeter::close() {
  if (!open_) return;
  open_ = false;
  current_.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0_).count();
  current_.cpu_s = cpu_seconds() - cpu0_;
  if (reset_ok_) {
    double peak = high_water_mb();
    const double child = child_peak_mb();
    if (child > child_peak0_) peak = std::max(peak, child);  // a child finished with a new largest peak
    current_.peak_memory_mb = peak;
  }
  stages_.push_back(current_);
}

std::optional<double> StageMeter::peak_mb() const {
  std::optional<double> peak;
  for (const StageResources& s : stages_)
    if (s.peak_memory_mb) peak = std::max(peak.value_or(0.0), *s.peak_memory_mb);
  return peak;
}

}  // namespace hexsweep
