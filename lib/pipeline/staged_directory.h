#pragma once
// Output folder of a run: every file is written into a private staging folder
// next to the target; commit() moves the files into the target folder only
// after the whole run succeeded, so a failed run never overwrites earlier
// results. The destructor removes the staging folder if commit() never ran.
#include <string>
#include <vector>

namespace hexsweep {

class StagedDirectory {
 public:
  // Creates the staging folder. Throws OutputError if the parent is not writable.
  explicit StagedDirectory(const std::string& target);
  ~StagedDirectory();
  StagedDirectory(const StagedDirectory&) = delete;
  StagedDirectory& operator=(const StagedDirectory&) = delete;

  // Path of `name` inside the staging folder (write there).
  std::string path(const std::string& name) const;
  // Path `name` will have after commit().
  std::string final_path(const std::string& name) const;
  // Moves every staged file into the target folder (created if missing).
  // Returns the final paths.
  std::vector<std::string> commit();

 private:
  std::string target_;
  std::string staging_;
  bool committed_ = false;
};

}  // namespace hexsweep
