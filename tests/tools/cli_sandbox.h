#pragma once
// Test helper: a private temporary folder and a way to run the hexsweep binary
// in it, capturing exit code, stdout and stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/write_surface.h"
#include "mesh/meshes.h"

namespace hexsweep::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct CliSandbox {
  std::filesystem::path dir;
  explicit CliSandbox(const std::string& name) {
    dir = std::filesystem::temp_directory_path() / ("hexsweep_cli_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~CliSandbox() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
  std::string path(const std::string& name) const { return (dir / name).string(); }
  std::string write(const std::string& name, const std::string& content) const {
    std::ofstream(dir / name, std::ios::binary) << content;
    return path(name);
  }
  // Writes `m` in the format of `name`'s extension; returns its path.
  std::string surface(const std::string& name, const SurfaceMesh& m) const {
    write_surface(path(name), m);
    return path(name);
  }
  // Runs `hexsweep <args>` with the sandbox as working directory.
  CliResult run(const std::string& args) const {
    const std::string cmd = "cd '" + dir.string() + "' && " + std::string(HEXSWEEP_BINARY) + " " + args + " > '" +
                            path("stdout") + "' 2> '" + path("stderr") + "'";
    CliResult r;
    const int status = std::system(cmd.c_str());
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir / "stdout");
    r.err = slurp(dir / "stderr");
    return r;
  }
};

}  // namespace hexsweep::test
