#pragma once
// CLI11 check for a volume-mesh output path: the extension must be .mesh or
// .vtu (case-insensitive), the formats lib/io/volume_mesh_io.h writes.
#include <CLI/CLI.hpp>
#include <cctype>
#include <filesystem>
#include <string>

#include "mesh/error.h"

namespace hexsweep::cli {

// Throws OutputError (exit 6) when the folder a mesh output goes to does not
// exist, so a typo in -o fails at once instead of after the whole run.
inline void require_output_folder(const std::string& output) {
  const std::filesystem::path folder = std::filesystem::path(output).parent_path();
  std::error_code ec;
  if (!folder.empty() && !std::filesystem::is_directory(folder, ec))
    throw OutputError(output, "the folder " + folder.string() + " does not exist");
}

// `name` is what --help shows for the value, e.g. "OUT.(mesh|vtu)".
inline CLI::Validator mesh_output_validator(const std::string& name) {
  return CLI::Validator(
      [](std::string& p) -> std::string {
        std::string ext = std::filesystem::path(p).extension().string();
        for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
        return ext == ".mesh" || ext == ".vtu" ? "" : "the output must end in .mesh or .vtu";
      },
      name);
}

}  // namespace hexsweep::cli
