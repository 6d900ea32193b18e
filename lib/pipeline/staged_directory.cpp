#include "pipeline/staged_directory.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "mesh/error.h"

namespace hexsweep {
namespace fs = std::filesystem;

namespace {

// True when no process `pid` exists any more (kill(pid, 0) fails with ESRCH;
// EPERM means it exists but belongs to someone else: keep its folder).
bool process_is_gone(long pid) { return pid > 0 && ::kill(pid_t(pid), 0) != 0 && errno == ESRCH; }

}  // namespace

int remove_stale_staging_folders(const std::string& target) {
  fs::path t = fs::absolute(fs::path(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  const std::string prefix = "." + t.filename().string() + ".partial-";
  std::error_code ec;
  int removed = 0;
  for (fs::directory_iterator it(t.parent_path(), ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || digits.size() > 12 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    if (!it->is_directory(ec) || it->is_symlink(ec)) continue;
    const long pid = std::stol(digits);
    if (pid == long(::getpid()) || !process_is_gone(pid)) continue;
    std::error_code rm;
    fs::remove_all(it->path(), rm);
    if (!rm) ++removed;
  }
  return removed;
}

StagedDirectory::StagedDirectory(const std::string& target) : target_(target) {
  fs::path t = fs::absolute(fs::path(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  staging_ = (t.parent_path() / ("." + t.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
  stale_removed_ = remove_stale_staging_folders(target);
  std::error_code ec;
  fs::remove_all(staging_, ec);
  if (!fs::create_directories(staging_, ec) || ec)
    throw OutputError(target, "cannot create a staging folder next to it (" + ec.message() + ")");
}

StagedDirectory::~StagedDirectory() {
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

std::string StagedDirectory::path(const std::string& name) const { return (fs::path(staging_) / name).string(); }

std::string StagedDirectory::final_path(const std::string& name) const {
  return (fs::path(target_) / name).string();
}

std::vector<std::string> StagedDirectory::commit() {
  std::error_code ec;
  fs::create_directories(target_, ec);
  if (ec || !fs::is_directory(target_)) throw OutputError(target_, "cannot create the output folder");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(staging_)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  std::vector<std::string> moved;
  for (const auto& name : names) {
    fs::rename(fs::path(staging_) / name, fs::path(target_) / name, ec);
    if (ec) throw OutputError(final_path(name), "cannot move the result into place (" + ec.message() + ")");
    moved.push_back(final_path(name));
  }
  committed_ = true;
  return moved;
}

}  // namespace hexsweep
