// Temporary check_spline_file until the spline export stage provides the real
// one (it replaces this file): spline files are recognised but not yet checked.
#include "commands.h"
#include "mesh/error.h"

namespace hexsweep::cli {
void check_spline_file(const std::string& path, const std::string&) {
  throw ConfigError(path + ": checking spline files is not yet supported");
}
}  // namespace hexsweep::cli
