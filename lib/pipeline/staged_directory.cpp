#include "pipeline/staged_directory.h"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "mesh/error.h"

namespace hexsweep {
namespace fs = std::filesystem;

StagedDirectory::StagedDirectory(const std::string& target) : target_(target) {
  fs::path t = fs::absolute(fs::path(target)).lexically_normal();
  if (t.filename().empty()) t = t.parent_path();
  staging_ = (t.parent_path() / ("." + t.filename().string() + ".partial-" + std::to_string(::getpid()))).string();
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
