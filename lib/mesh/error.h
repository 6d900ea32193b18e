#pragma once
// The small exception hierarchy every stage throws and tools/ catches.
// Each class maps to one documented exit code (docs/exit-codes.md), so a user's
// script can tell "fix your input" from "fix your config" from "our bug".
#include <stdexcept>
#include <string>

namespace hexsweep {

enum class ExitCode : int {
  success = 0,
  usage = 1,                 // bad command line (CLI11 reports it)
  bad_input = 2,             // input file missing, unreadable, malformed or invalid geometry
  bad_config = 3,            // JSON config or option values wrong
  unsupported_topology = 4,  // e.g. a slice with holes, a shape the method cannot sweep
  quality_failure = 5,       // inverted hexes or uncertified patches remain
  output_error = 6,          // an output file could not be written
  internal_error = 7,        // a bug: please report
  time_limit = 8,            // --time-limit reached before any hex mesh existed
};

// Base class: what() is one line meant for the user, without a trailing newline.
class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// Input file problems. The message names the file.
class InputError : public Error {
 public:
  InputError(const std::string& file, const std::string& problem)
      : Error(ExitCode::bad_input, file + ": " + problem), file_(file) {}
  const std::string& file() const { return file_; }

 private:
  std::string file_;
};

class ConfigError : public Error {
 public:
  explicit ConfigError(const std::string& message) : Error(ExitCode::bad_config, message) {}
};

class TopologyError : public Error {
 public:
  explicit TopologyError(const std::string& message)
      : Error(ExitCode::unsupported_topology, message) {}
};

class QualityError : public Error {
 public:
  explicit QualityError(const std::string& message) : Error(ExitCode::quality_failure, message) {}
};

class OutputError : public Error {
 public:
  OutputError(const std::string& file, const std::string& problem)
      : Error(ExitCode::output_error, file + ": " + problem) {}
};

// The run's time limit (mesh/deadline.h) came before a hex mesh existed. The
// message names the stage and what to change.
class TimeLimitError : public Error {
 public:
  explicit TimeLimitError(const std::string& message) : Error(ExitCode::time_limit, message) {}
};

class InternalError : public Error {
 public:
  explicit InternalError(const std::string& message)
      : Error(ExitCode::internal_error, "internal error: " + message) {}
};

}  // namespace hexsweep
