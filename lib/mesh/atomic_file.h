#pragma once
// Atomic output: data goes to a temporary file in the target's folder and is
// renamed over the target only after it was written completely. A crash or an
// error never leaves a half-written file and never destroys an existing one.
#include <functional>
#include <ostream>
#include <string>

namespace hexsweep {

// Writes `path` by calling `write(stream)` on a temporary file, then renames.
// Throws OutputError (naming `path`) if the folder is not writable or the stream
// fails; rethrows whatever `write` throws after removing the temporary file.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary = false);

// For libraries that open files themselves (HDF5): gives a temporary path next to
// the target; commit() renames it over the target, the destructor removes it
// if commit() was never called.
class AtomicPath {
 public:
  explicit AtomicPath(const std::string& target);
  ~AtomicPath();
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const std::string& temporary() const { return temporary_; }
  const std::string& target() const { return target_; }
  void commit();

 private:
  std::string target_;
  std::string temporary_;
  bool committed_ = false;
};

}  // namespace hexsweep
