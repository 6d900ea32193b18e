#pragma once
// Output folder of a run: every file is written into a private staging folder
// next to the target; commit() moves the files into the target folder only
// after the whole run succeeded, so a failed run never overwrites earlier
// results. The destructor removes the staging folder if commit() never ran.
//
// The staging folder is `.NAME.partial-PID` beside the target NAME. A run that
// is killed (SIGKILL, power loss) cannot remove its own; the next run into the
// same target removes every `.NAME.partial-PID` whose process PID no longer
// exists (remove_stale_staging_folders), so killed runs leave no litter behind
// for long. Folders of live processes (a concurrent run) are left alone.
#include <string>
#include <vector>

namespace hexsweep {

// Removes the staging folders `.NAME.partial-PID` of target NAME whose process
// is gone; returns how many were removed. Never throws.
int remove_stale_staging_folders(const std::string& target);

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
  // Staging folders of dead runs removed when this one was created.
  int stale_folders_removed() const { return stale_removed_; }

 private:
  std::string target_;
  std::string staging_;
  bool committed_ = false;
  int stale_removed_ = 0;
};

}  // namespace hexsweep
