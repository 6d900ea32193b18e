#pragma once
// Test helper for the batch workflow (workflow/Snakefile, docs/batch.md): a
// private folder with procedural model files and a manifest, a way to run
// Snakemake on it, and readers for what the workflow writes (job.json,
// summary.csv) so tests can hold the summary against each report.json.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "io/write_surface.h"
#include "shapes/procedural.h"

namespace hexsweep::test {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool have_command(const std::string& name) {
  return std::system(("command -v " + name + " >/dev/null 2>&1").c_str()) == 0;
}

// Coarse `hexsweep run` options: each model takes about a second.
inline constexpr const char* kCoarse = "--slices 40 --resolution 8,8,24 --tet-size 0.06 --degree 2";

// One CSV file parsed into header-keyed rows (RFC 4180 quoting, as Python's csv writes).
inline std::vector<std::map<std::string, std::string>> read_csv(const fs::path& p) {
  const std::string text = slurp(p);
  std::vector<std::vector<std::string>> records(1, std::vector<std::string>(1));
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        records.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        records.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      records.back().emplace_back();
    } else if (c == '\n') {
      records.emplace_back(1);
    } else if (c != '\r') {
      records.back().back() += c;
    }
  }
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  std::vector<std::map<std::string, std::string>> rows;
  for (size_t r = 1; r < records.size(); ++r) {
    std::map<std::string, std::string> row;
    for (size_t k = 0; k < records[0].size() && k < records[r].size(); ++k)
      row[records[0][k]] = records[r][k];
    rows.push_back(row);
  }
  return rows;
}

struct WorkflowSandbox {
  fs::path dir;
  explicit WorkflowSandbox(const std::string& name) {
    dir = fs::temp_directory_path() / ("hexsweep_workflow_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~WorkflowSandbox() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  WorkflowSandbox(const WorkflowSandbox&) = delete;
  WorkflowSandbox& operator=(const WorkflowSandbox&) = delete;

  fs::path path(const std::string& name) const { return dir / name; }
  void write(const std::string& name, const std::string& content) const {
    fs::create_directories(path(name).parent_path());
    std::ofstream(path(name), std::ios::binary) << content;
  }
  void surface(const std::string& name, const SurfaceMesh& m) const {
    fs::create_directories(path(name).parent_path());
    write_surface(path(name).string(), m);
  }

  // Three procedural tubes: the built-in twisted U-tube (no input, automatic
  // constraints), a circular and an elliptic cylinder swept along z from
  // their bottom to their top cap (a config: no search over candidates).
  void three_models() const {
    surface("models/cylinder.off", shapes::cylinder(1.0, 4.0, 24));
    surface("models/elliptic.off", shapes::elliptic_cylinder(1.5, 0.8, 4.0, 24));
    write("models/ends.json", R"({"min": [{"halfspace": {"normal": [0, 0, 1], "offset": 0.001}}],)"
                              R"( "max": [{"halfspace": {"normal": [0, 0, -1], "offset": -3.999}}]})");
    const std::string options = std::string("\"") + kCoarse + "\"";  // quoted: it holds commas
    write("models.csv", "name,input,config,options\nutube,,," + options +
                            "\ncylinder,models/cylinder.off,models/ends.json," + options +
                            "\nelliptic,models/elliptic.off,models/ends.json," + options + "\n");
  }

  // The snakemake command line (without redirections) run in the sandbox.
  std::string snakemake_command(const std::string& extra, const std::string& manifest = "models.csv",
                                const std::string& outdir = "out") const {
    return std::string("snakemake -s '") + HEXSWEEP_SOURCE_DIR + "/workflow/Snakefile' " + extra +
           " --config manifest=" + manifest + " outdir=" + outdir + " hexsweep='" + HEXSWEEP_BINARY + "'";
  }

  // Runs snakemake to the end; returns its exit code, its output in `log`.
  int snakemake(const std::string& extra, const std::string& log = "snakemake.log",
                const std::string& manifest = "models.csv", const std::string& outdir = "out") const {
    const std::string cmd = "cd '" + dir.string() + "' && " + snakemake_command(extra, manifest, outdir) +
                            " > '" + path(log).string() + "' 2>&1";
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  nlohmann::json json(const std::string& name) const { return nlohmann::json::parse(slurp(path(name))); }
};

// Checks one summary.csv row against the report.json it was built from:
// every figure is the report's number (written with full precision), and a
// section the run did not compute is an empty cell.
inline void expect_row_matches_report(const std::map<std::string, std::string>& row,
                                      const nlohmann::json& rep) {
  auto number = [&](const std::string& column, const nlohmann::json& value) {
    SCOPED_TRACE(column);
    ASSERT_TRUE(row.count(column));
    if (value.is_null()) {
      EXPECT_EQ(row.at(column), "");
    } else {
      ASSERT_FALSE(row.at(column).empty());
      EXPECT_DOUBLE_EQ(std::stod(row.at(column)), value.get<double>());
    }
  };
  auto at = [&](std::initializer_list<const char*> keys) {
    const nlohmann::json* j = &rep;
    for (const char* k : keys) {
      if (!j->is_object() || !j->contains(k) || (*j)[k].is_null()) return nlohmann::json();
      j = &(*j)[k];
    }
    return *j;
  };
  number("input_faces", at({"input", "faces"}));
  number("tets", at({"tet", "tets"}));
  number("blocks", at({"base_complex", "components"}));
  number("hexes", at({"hex", "elements"}));
  number("sj_min", at({"hex", "scaled_jacobian", "min"}));
  number("sj_mean", at({"hex", "scaled_jacobian", "mean"}));
  number("inverted", at({"hex", "inverted"}));
  number("volume_error", at({"hex", "fidelity", "volume_error"}));
  number("input_to_hex", at({"hex", "fidelity", "input_to_hex"}));
  number("patches_certified", at({"patches", "certified"}));
  number("patches", at({"patches", "count"}));
  number("deviation_max", at({"patches", "surface_deviation", "max_rel"}));
  number("time_s", at({"timings_s", "total"}));
  number("peak_memory_mb", at({"peak_memory_mb"}));
}

}  // namespace hexsweep::test
