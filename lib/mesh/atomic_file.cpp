#include "mesh/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "mesh/error.h"

namespace hexsweep {
namespace {

std::string temporary_name_for(const std::string& target) {
  namespace fs = std::filesystem;
  fs::path p(target);
  std::random_device rd;
  const std::string stem = "." + p.filename().string() + ".tmp" + std::to_string(::getpid()) + "_" +
                           std::to_string(rd() % 1000000);
  return (p.parent_path() / stem).string();
}

void rename_over(const std::string& from, const std::string& to) {
  if (std::rename(from.c_str(), to.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(from.c_str());
    throw OutputError(to, "cannot move the finished file into place (" + why + ")");
  }
}

}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool binary) {
  const std::string tmp = temporary_name_for(path);
  {
    std::ofstream out(tmp, binary ? std::ios::out | std::ios::binary | std::ios::trunc
                                  : std::ios::out | std::ios::trunc);
    if (!out) throw OutputError(path, std::string("cannot create file (") + std::strerror(errno) + ")");
    try {
      write(out);
      out.flush();
    } catch (...) {
      out.close();
      std::remove(tmp.c_str());
      throw;
    }
    if (!out) {
      out.close();
      std::remove(tmp.c_str());
      throw OutputError(path, "write failed (disk full?)");
    }
  }
  rename_over(tmp, path);
}

AtomicPath::AtomicPath(const std::string& target) : target_(target), temporary_(temporary_name_for(target)) {}

AtomicPath::~AtomicPath() {
  if (!committed_) std::remove(temporary_.c_str());
}

void AtomicPath::commit() {
  rename_over(temporary_, target_);
  committed_ = true;
}

}  // namespace hexsweep
